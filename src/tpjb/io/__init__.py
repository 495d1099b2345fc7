"""Storage at the package's edges: atomic output files (:mod:`tpjb.io.atomic`) and the one
CF-NetCDF writer and reader every NetCDF file goes through (:mod:`tpjb.io.netcdf`)."""
