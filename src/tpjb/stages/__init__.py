"""The pipeline's stages as library functions: each workflow script unpacks Snakemake's objects,
calls one of these and writes what it returns.

=============================  ===============================================================
module                         stages
=============================  ===============================================================
:mod:`tpjb.stages.rotor`       static loads, onset map, physical modes compared, sensitivity
:mod:`tpjb.stages.active`      injection schedule, closed loop
:mod:`tpjb.stages.figures`     the paper's figure counterparts and the mode shapes
=============================  ===============================================================
"""
