# Software of every rule, for `snakemake --sw-deployment-method conda` (e.g. on a cluster without the
# project's venv). The default runs (`make run`) use the venv instead and ignore this file.
# Installs tpjb itself from the repository (two levels above this file) with its runtime dependencies.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - numpy>=1.26
  - scipy>=1.11
  - pyyaml>=6.0
  - xarray>=2024.1
  - netcdf4>=1.6.5
  - scikit-learn>=1.4
  - matplotlib>=3.8
  - pip
  - pip:
      - -e ../..
