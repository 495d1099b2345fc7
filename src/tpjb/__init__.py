"""tpjb — tilting-pad journal bearings with controllable lubrication.

An elasto-thermo-hydrodynamic (ETHD) model of a tilting-pad journal bearing with oil injection
through holes in the pads (Cerda Varela & Santos 2012), coupled to a Nelson finite-element rotor.
Everything inside is SI; configuration files may use rpm, bar, degC, mm, um, deg (suffixes in the
key names), converted once in :mod:`tpjb.config`.

=========================  =====================================================================
module                     owns
=========================  =====================================================================
``tpjb.config``            typed, validated input (frozen dataclasses), unit conversion
``tpjb.units``             the unit factors (rpm, bar, kPa, mm, µm …) and the pipeline's point keys
``tpjb.fem``               Gauss rules, Q8 and Hex20 shape functions, vectorised sparse assembly
``tpjb.mesh``              structured film (Q8) and pad (Hex20) meshes, hole locations
``tpjb.film.reynolds``     modified Reynolds equation (injection, cavitation), linearisation
``tpjb.film.energy``       film energy equation with injection terms, SUPG
``tpjb.pad``               pad elasticity, eigenmodes, pseudo-modal basis, heat conduction
``tpjb.bearing``           assembled TPJB: film thickness, equilibrium, THD/ETHD loop, results
``tpjb.coefficients``      full and frequency-reduced dynamic coefficients
``tpjb.io``                atomic output files; the one CF-NetCDF writer and reader (``kind``)
``tpjb.database``          xarray/NetCDF coefficient database: schema, points, grid, pad files
``tpjb.surrogate``         Gaussian-process surrogate of the database
``tpjb.rotor``             Nelson shaft elements, disks, bearings, Campbell, stability, unbalance
``tpjb.validation``        comparisons with published tables; which is compared how (``compare``)
``tpjb.plots``             matplotlib figures
``tpjb.stages``            the pipeline's rotor, active and figure stages as library functions
``tpjb.report``            the pipeline's report and literature summary
``tpjb.cli``               the ``tpjb`` command line
=========================  =====================================================================
"""

__version__ = "0.1.0"
