"""The batched thermal distortion of several pads equals the one-pad solves (same factorisation)."""

import numpy as np

from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad.thermal import PadThermalModel


def test_batched_distortion_equals_single_solves():
    film = build_film_mesh(radius=0.0508, arc=np.radians(60), width=0.04445, offset=0.6,
                           n_circumferential=8, n_axial=3, half=True)
    mesh = build_pad_mesh(film, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=0.010312,
                          n_radial=1)
    model = PadThermalModel(mesh, 200e9, 0.3, 1.2e-5, 50.0)
    rng = np.random.default_rng(3)
    T = 50 + 30 * rng.random((3, mesh.n_nodes))
    batched = model.radial_film_many(T)
    single = np.stack([model.solve(t).radial_film for t in T])
    assert np.allclose(batched, single, rtol=0, atol=1e-12 * np.abs(single).max())
