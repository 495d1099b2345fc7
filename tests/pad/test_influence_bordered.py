"""The influence map from the bordered factorisation (``tpjb.pad.influence``) against its independent
reference: for a few film nodes, the direct solve of the same problem — the pad conduction with a unit
temperature at that film node (its own factorisation, ``PadConduction.fields_many``) and then the
thermo-elastic distortion of that field with the tilt removed (the elastic factorisation,
``PadThermalModel.radial_film_increments``). Both are exact to round-off, so they agree to ~1e-10 of
the column's size; the face vectors likewise against unit face temperatures."""

import numpy as np
import pytest

from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh, nested_dissection, nested_dissection_blocks
from tpjb.pad.influence import film_radial_matrix
from tpjb.pad.modes import film_radial
from tpjb.pad.thermal import PadThermoElastic

MATERIAL = dict(conductivity=50.0, youngs_modulus=200e9, poisson_ratio=0.3, expansion=1.2e-5,
                reference_temperature=40.0)


def _mesh(half=True, pivot_width=0.0):
    film = build_film_mesh(radius=0.0508, arc=np.radians(60), width=0.04445, offset=0.6,
                           n_circumferential=10, n_axial=4, half=half)
    return build_pad_mesh(film, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=0.010312,
                          n_radial=2, pivot_width=pivot_width)


def _direct_columns(model: PadThermoElastic, nodes: np.ndarray) -> np.ndarray:
    """(n_film, len(nodes)): u_r per unit temperature of each film node in ``nodes``, other boundary
    temperatures zero, by the factorised conduction and distortion."""
    c = model.conduction
    n = len(model.mesh.film_to_pad)
    E = np.zeros((len(nodes), n))
    E[np.arange(len(nodes)), nodes] = 1.0
    T = c.fields_many(film=E, leading=0.0 if "leading" in c.dirichlet else None,
                      back=0.0 if "back" in c.dirichlet else None, ambient=dict.fromkeys(c.robin, 0.0))
    return model.distortion.radial_film_increments(T).T


def _direct_face(model: PadThermoElastic, face: str) -> np.ndarray:
    c = model.conduction
    n = len(model.mesh.film_to_pad)
    if face == "uniform":
        return model.distortion.radial_film_increments(np.ones((1, model.mesh.n_nodes)))[0]
    kw = {"leading": 0.0 if "leading" in c.dirichlet else None,
          "back": 0.0 if "back" in c.dirichlet else None, "ambient": dict.fromkeys(c.robin, 0.0)}
    if face == "ambient":
        kw["ambient"] = dict.fromkeys(c.robin, 1.0)
    else:
        kw[face] = 1.0
    return model.distortion.radial_film_increments(c.fields_many(film=np.zeros((1, n)), **kw))[0]


CASES = {
    "paper faces": dict(mesh={}, robin=None),
    "convective faces": dict(mesh={}, robin={"back": 80.0, "trailing": 80.0, "side": 80.0}),
    "pivot strip": dict(mesh={"pivot_width": 0.004}, robin=None),
    "full pad": dict(mesh={"half": False}, robin={"leading": 300.0}),
}


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_bordered_map_equals_the_direct_solves(case):
    mesh = _mesh(**CASES[case]["mesh"])
    robin = CASES[case]["robin"]
    model = PadThermoElastic(mesh, **MATERIAL, robin=robin)
    inf = model.influence()
    n = len(mesh.film_to_pad)
    nodes = np.array([0, n // 3, n // 2 + 1, n - 1])
    ref = _direct_columns(model, nodes)
    scale = np.abs(ref).max()
    assert scale > 1e-10                                        # 0.1 nm/K and more
    np.testing.assert_allclose(inf.film[:, nodes], ref, rtol=0, atol=1e-10 * scale)
    for face in ("leading", "back", "ambient", "uniform"):
        kinds = {"leading": "leading", "back": "back"}
        if face in kinds and kinds[face] not in model.conduction.dirichlet or (
                face == "ambient" and not model.conduction.robin):
            assert not np.any(getattr(inf, face))              # not a face of that kind: zeros
            continue
        ref_face = _direct_face(model, face)
        np.testing.assert_allclose(getattr(inf, face), ref_face, rtol=0,
                                   atol=1e-10 * np.abs(ref_face).max())


def test_the_map_is_not_symmetric_and_needs_no_elastic_factorisation():
    """S maps temperatures to displacements (no reciprocity makes it symmetric), so the whole matrix
    is built; building it factorises neither model on its own."""
    model = PadThermoElastic(_mesh(), **MATERIAL)
    inf = model.influence()
    assert not model.has_distortion
    asym = np.abs(inf.film - inf.film.T).max() / np.abs(inf.film).max()
    assert asym > 1e-3


def test_film_radial_matrix_is_film_radial():
    mesh = _mesh()
    u = np.random.default_rng(3).standard_normal(3 * mesh.n_nodes)
    np.testing.assert_allclose(film_radial_matrix(mesh) @ u, film_radial(mesh, u), rtol=1e-14, atol=0)


def test_nested_dissection_blocks_partition_the_nodes_in_its_order():
    mesh = _mesh()
    blocks = nested_dissection_blocks(mesh.grid_index)
    order = np.concatenate(blocks)
    np.testing.assert_array_equal(order, nested_dissection(mesh.grid_index))
    np.testing.assert_array_equal(np.sort(order), np.arange(mesh.n_nodes))
