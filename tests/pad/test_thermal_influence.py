"""The pad's thermal influence map (``tpjb.pad.thermal.ThermalInfluence``) against the factorised
conduction + distortion solves it replaces (reference: those direct solves, to round-off)."""

import numpy as np
import pytest

from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad.thermal import PadThermoElastic


def _mesh():
    film = build_film_mesh(radius=0.0508, arc=np.radians(60), width=0.04445, offset=0.6,
                           n_circumferential=8, n_axial=3, half=True)
    return build_pad_mesh(film, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=0.010312,
                          n_radial=2)


def _model(mesh, robin=None):
    return PadThermoElastic(mesh, 50.0, 200e9, 0.3, 1.2e-5, 50.0, robin=robin)


@pytest.mark.parametrize("robin", [None, {"back": 80.0, "trailing": 80.0, "side": 80.0}],
                         ids=["paper faces", "convective faces"])
def test_influence_map_reproduces_the_direct_solves(robin):
    mesh = _mesh()
    direct, mapped = _model(mesh, robin), _model(mesh, robin)
    mapped.use_influence(mapped.influence())
    rng = np.random.default_rng(11)
    n = len(mesh.film_to_pad)
    Tf = 50.0 + 25.0 * rng.random((3, n))
    Tl = 50.0 + 5.0 * rng.random(3)
    ambient = dict.fromkeys(robin, 47.0) if robin else None
    a = direct.solve(Tf, Tl, 48.0, ambient=ambient)
    b = mapped.solve(Tf, Tl, 48.0, ambient=ambient)
    scale = np.abs(a.radial_film).max()
    assert scale > 1e-7                                        # micrometres of distortion
    np.testing.assert_allclose(b.radial_film, a.radial_film, rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(b.heat_from_film, a.heat_from_film)
    # a uniform field at T_ref everywhere distorts nothing; a uniform rise expands freely
    Tref = np.full((1, n), 50.0)
    amb = dict.fromkeys(robin, 50.0) if robin else None
    assert np.abs(mapped.solve(Tref, 50.0, 50.0, ambient=amb).radial_film).max() < 1e-12 * scale


def test_the_map_spares_the_elastic_factorisation_and_refuses_another_pad():
    mesh = _mesh()
    builder = _model(mesh)
    inf = builder.influence()
    user = _model(mesh)
    user.use_influence(inf)
    user.solve(np.full((2, len(mesh.film_to_pad)), 60.0), 55.0, 50.0)
    assert not user.has_distortion
    other = PadThermoElastic(mesh, 50.0, 200e9, 0.3, 1.1e-5, 50.0)        # another α_p
    with pytest.raises(ValueError, match="thermal_influence: built for another pad model"):
        other.use_influence(inf)
