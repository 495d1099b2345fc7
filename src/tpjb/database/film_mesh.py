"""The film mesh of one pad as a NetCDF dataset (the pipeline's mesh stage).

The mesh is the solver's own (:func:`tpjb.bearing.model.film_mesh_for`: pad offset, pivot line and
hole refinement as the solver builds them), so the file describes the nodes the pad basis and the
solution fields refer to.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__
from tpjb.io.netcdf import CONVENTIONS

#: ``kind`` attribute of a film mesh file.
FILM_MESH_KIND = "film_mesh"


def film_mesh_dataset(bearing: Any) -> xr.Dataset:
    """The Q8 film mesh of one pad (``tpjb.bearing.model.film_mesh_for(bearing)``).

    Variables: ``node_y``, ``node_z`` [m] (pad-local circumferential and axial), ``connectivity``
    (element, 8), edge node lists as index variables. Attributes: bearing name, element counts,
    hole centres and diameter.
    """
    from tpjb.bearing.model import film_mesh_for

    pads, inj = bearing.pads, bearing.injection
    holes = [tuple(c) for c in bearing.hole_centres()] if inj is not None else []
    mesh = film_mesh_for(bearing)
    ds = xr.Dataset(
        {"node_y": (("node",), mesh.nodes[:, 0], {"units": "m", "long_name": "circumferential coordinate "
                                                  "from the leading edge (R theta)"}),
         "node_z": (("node",), mesh.nodes[:, 1], {"units": "m", "long_name": "axial coordinate from the "
                                                  "pad mid-plane"}),
         "connectivity": (("element", "element_node"), mesh.conn.astype(np.int32),
                          {"long_name": "Q8 element connectivity (0-based node indices)"}),
         **{f"{edge}_nodes": ((f"{edge}_node",), np.asarray(getattr(mesh, edge), dtype=np.int32),
                              {"long_name": f"nodes on the {edge} edge"})
            for edge in ("leading", "trailing", "side", "symmetry")}},
    )
    ds.attrs = {"Conventions": CONVENTIONS, "title": "tpjb film mesh of one pad",
                "source": f"tpjb {__version__} tpjb.bearing.model.film_mesh_for", "bearing": bearing.name,
                "n_elements": int(mesh.n_elements), "n_nodes": int(mesh.n_nodes),
                "half_symmetry": int(mesh.half), "pad_count": int(pads.count),
                "hole_centres_m": json.dumps([[float(v) for v in h] for h in holes]),
                "hole_diameter_m": float(inj.diameter) if inj is not None else 0.0,
                "tpjb_version": __version__, "kind": FILM_MESH_KIND}
    return ds
