"""The pipeline's written outputs for readers.

=================================  ============================================================
module                             owns
=================================  ============================================================
:mod:`tpjb.report.pipeline`        ``results/report.md``: every figure and table, with a reading
:mod:`tpjb.report.literature`      ``results/validation/``: literature comparisons, figures, tables
=================================  ============================================================
"""
