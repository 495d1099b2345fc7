"""Coefficient database: bearing solutions over (speed, injection pressure) as xarray/NetCDF.

The database is built from the JSON dictionaries of docs/contracts.md (``result.to_json_dict()`` or a
``tpjb solve --out`` file), so it does not depend on the solver's internals.

=============================  =================================================================
module                         owns
=============================  =================================================================
:mod:`~tpjb.database.schema`   variables, units, long names; the attributes that reproduce a point
:mod:`~tpjb.database.points`   one operating point as a Dataset; solve-and-record
:mod:`~tpjb.database.grid`     many points along ``point``; the speed × pressure grid
:mod:`~tpjb.database.chain`    the pipeline's continuation chains: one pressure's points in one process
:mod:`~tpjb.database.store`    finished points kept across jobs, keyed by a fingerprint of their settings
:mod:`~tpjb.database.artefacts` the pad's modal basis and thermal influence map, checked on reading
:mod:`~tpjb.database.film_mesh` the film mesh of one pad (the mesh stage)
:mod:`~tpjb.database.files`    reading and writing through :mod:`tpjb.io.netcdf`
=============================  =================================================================

Every name of those modules that was public when this was one module is importable from here.
Where ``converged`` is 0 every physical variable is NaN (masked); the raw values of a
non-converged solve are kept with the prefix ``raw_`` only in the point file, for diagnosis.

Global attributes carry what reproduces any point with ``tpjb solve``: ``bearing_file``,
``load_n``, ``load_angle_deg``, ``physics``, ``modes_per_pad``, ``cavitation``, ``mesh`` (JSON),
``viscosity_pa_s`` (JSON, ``null`` for temperature-dependent viscosity), what identifies the
bearing beyond its path (``bearing_sha256`` of the file's contents, ``assembled_clearance_m``,
``pad_clearance_m``), plus the CF attributes ``Conventions``, ``title``, ``source``, ``history``
(no wall-clock time: files are compared by tests), ``config_hash`` and ``tpjb_version``. Every
file carries ``kind``: ``database`` (grid), ``points``, ``solved`` (one point), ``pad_basis``,
``thermal_influence``, ``film_mesh``.
"""

from tpjb.database.artefacts import (
    PAD_BASIS_KIND,
    THERMAL_INFLUENCE_KIND,
    PadFileError,
    check_film_mesh,
    check_inputs,
    modal_dataset,
    pad_basis,
    stamp_inputs,
    thermal_influence,
    thermal_influence_dataset,
    thermal_influence_inputs,
)
from tpjb.database.files import (
    POINT_KEYS,
    PointFileError,
    is_finite_number,
    read,
    read_point,
    unreadable_reason,
    write,
)
from tpjb.database.film_mesh import FILM_MESH_KIND, film_mesh_dataset
from tpjb.database.grid import POINTS_KIND, build, combine_points, failed_points, from_json_files, to_grid
from tpjb.database.points import (
    POINT_KIND,
    _solver,  # noqa: F401 - the workflow test's solver probe
    control_dataarray,
    control_from_json,
    fields_dataarrays,
    point_dataset,
    solve_point_dataset,
)
from tpjb.database.schema import (
    AXES,
    CONVENTIONS,
    KIND,
    REPRO_ATTRS,
    VARIABLE_BY_NAME,
    VARIABLES,
    Variable,
    bearing_attrs,
    config_hash,
    global_attrs,
    solve_command,
)

__all__ = ["AXES", "CONVENTIONS", "FILM_MESH_KIND", "KIND", "PAD_BASIS_KIND", "POINTS_KIND", "POINT_KEYS",
           "POINT_KIND", "REPRO_ATTRS", "THERMAL_INFLUENCE_KIND", "VARIABLES", "VARIABLE_BY_NAME",
           "PadFileError", "PointFileError", "Variable", "bearing_attrs", "build", "check_film_mesh",
           "check_inputs", "combine_points", "config_hash", "control_dataarray", "control_from_json",
           "failed_points", "fields_dataarrays", "film_mesh_dataset", "from_json_files", "global_attrs",
           "is_finite_number", "modal_dataset", "pad_basis", "point_dataset", "read", "read_point",
           "solve_command", "solve_point_dataset", "stamp_inputs", "thermal_influence",
           "thermal_influence_dataset", "thermal_influence_inputs", "to_grid", "unreadable_reason",
           "write"]
