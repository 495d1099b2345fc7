"""In-plane convergence of the cross-film energy equation on its own energy mesh
(:mod:`tpjb.bearing.energy_mesh`, docs/theory/energy.md §11.1).

One frozen film: the loaded pad (pad 4) of the paper bearing without holes at 9000 rpm, 1918 N,
μ = 0.014 Pa s, its film thickness and pressure from the isothermal Reynolds solution on a 48 × 16
film mesh (the fields mesh); the cross-film energy (4 linear layers, the pad coupled by perfect
contact, paper's pad faces) solved on energy meshes of 6 × 2, 12 × 4, 24 × 8 and 48 × 16 elements
built by :func:`energy_mesh_for`, the fields sampled from the fields mesh's elements.

References and tolerances:
1. Exactness of the sampling: an energy mesh equal to the fields mesh (another object with the same
   nodes) gives the solution of the fields evaluated on their own elements to round-off (1e-9 K).
2. Observed order. Halving the energy mesh's elements, the changes of the heat into the journal and
   of the trailing-edge outflow temperature shrink at an observed order p = log2(|Δ_k|/|Δ_k+1|) of
   at least 0.7: the in-plane discretisation is first order here (measured 0.84–1.04 on these
   meshes; 0.95–0.97 and 0.78–0.94 from 48 to 192 elements), not the Q8 interpolant's third, with
   the largest changes in the pad-face level at the trailing edge (the same with one cubic element
   across, and with inlet, journal and back at one temperature). The pad's metal peak converges more
   slowly on these meshes (changes 0.76, 0.68, 0.46 K; order 0.5–0.8 from 24 to 192 elements):
   its changes are only required to shrink.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tpjb.bearing.energy_mesh import energy_mesh_for
from tpjb.bearing.model import film_mesh_for
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.film.energy import OilThermal
from tpjb.film.energy3d import CrossFilmEnergy
from tpjb.mesh.pad import build_pad_mesh
from tpjb.mesh.transfer import film_transfer
from tpjb.pad import PadConduction

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
RPM, MU, LAYERS = 9000.0, 0.014, 4
T_JOURNAL, T_INLET, T_BACK = 60.0, 55.0, 50.0


@pytest.fixture(scope="module")
def frozen_film():
    """The bearing (48 × 16 film mesh, no holes), its film mesh and pad 4's (h, p) there."""
    b = load_bearing(BEARING)
    b = replace(b, injection=None, mesh=replace(b.mesh, circumferential=48, axial=16, radial=2),
                thermal=replace(b.thermal, film_walls="cross_film"))
    r = solve_point(b, speed_rpm=RPM, load_n=1918.0, physics="isothermal", viscosity_pa_s=MU)
    assert r.converged, r.message
    return b, film_mesh_for(b), r.fields["film_thickness"][3], r.fields["pressure"][3]


def _solve(b, film, pad_mesh, h, p, fields_mesh):
    oil = OilThermal(b.oil.density, b.oil.specific_heat, b.oil.conductivity)
    pad = PadConduction(pad_mesh, b.pad_material.conductivity, dirichlet=("leading", "back"))
    U = RPM * np.pi / 30.0 * b.journal_radius
    return CrossFilmEnergy(film, h, p, MU, U, oil, layers=LAYERS, T_journal_c=T_JOURNAL, pad=pad,
                           T_back_c=T_BACK, fields_mesh=fields_mesh).solve(T_INLET)


def _on_energy_mesh(b, model_film, h, p, counts):
    em = energy_mesh_for(replace(b, thermal=replace(b.thermal, energy_mesh=counts)), model_film)
    assert em is not None and em.film.n_elements == counts[0] * counts[1]
    return em, _solve(b, em.film, em.pad, h, p, model_film)


def test_an_energy_mesh_equal_to_the_fields_mesh_samples_them_exactly(frozen_film):
    b, fm, h, p = frozen_film
    em = energy_mesh_for(replace(b, thermal=replace(b.thermal, energy_mesh=(24, 8, 2))), fm)
    to_em = film_transfer(fm, em.film)
    h_em, p_em = to_em @ h, to_em @ p                      # fields given on the 24 x 8 mesh itself
    own = _solve(b, em.film, em.pad, h_em, p_em, None)
    copy = film_mesh_for(b, circumferential=24, axial=8)   # the same nodes, another object
    sampled = _solve(b, copy, em.pad, h_em, p_em, em.film)
    np.testing.assert_allclose(sampled.T_levels, own.T_levels, rtol=0, atol=1e-9)
    assert sampled.heat_to_journal == pytest.approx(own.heat_to_journal, rel=1e-9)


def test_energy_mesh_converges_in_plane_at_first_order(frozen_film):
    b, fm, h, p = frozen_film
    q = []
    for counts in ((6, 2, 2), (12, 4, 2), (24, 8, 2)):
        em, s = _on_energy_mesh(b, fm, h, p, counts)
        assert abs(s.energy_residual()) < 0.005
        T_model = em.solution_on_model(s).T_levels
        assert T_model.shape == (fm.n_nodes, LAYERS + 1)
        q.append((s.heat_to_journal, s.trailing.T_out_c, s.T_pad_c.max()))
    s = _solve(b, fm, build_pad_mesh(fm, pad_clearance=b.pad_clearance,
                                     assembled_clearance=b.assembled_clearance,
                                     thickness=b.pads.thickness, n_radial=2), h, p, None)
    q.append((s.heat_to_journal, s.trailing.T_out_c, s.T_pad_c.max()))
    d = np.abs(np.diff(np.array(q), axis=0))               # (3 changes, 3 quantities)
    order = np.log2(d[:-1, :2] / d[1:, :2])
    assert np.all(order > 0.7), order
    assert np.all(np.diff(d[:, 2]) < 0), d[:, 2]            # the pad's peak: changes shrink
