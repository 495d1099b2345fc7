"""The cross-film energy equation on its own in-plane mesh (:mod:`tpjb.bearing.energy_mesh`).

References:
1. Observed convergence: refining the energy mesh towards the film mesh, the ETHD point's pad
   metal temperature approaches that of the energy equation solved on the film mesh itself (the
   error does not grow from the coarser to the finer energy mesh, and the finer one is within the
   film mesh's own in-plane discretisation error: 1 K, 0.5 K on the mean film temperature,
   0.5 µm on h_min).
2. Conservation: the energy mesh evaluates the Reynolds solution's own flow, so each pad's mass
   defect (a cavitated film's, docs/theory/energy.md §11) is the film mesh's, and each pad's heat
   balance misses by the film mesh solution's own miss within 0.5 %; the journal takes no net heat.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from tpjb.bearing.energy_mesh import default_energy_counts, energy_mesh_for
from tpjb.bearing.model import film_mesh_for
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.config.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"


def _bearing(mesh=(16, 4, 2), energy_mesh=None):
    b = load_bearing(BEARING)
    b = replace(b, mesh=replace(b.mesh, circumferential=mesh[0], axial=mesh[1], radial=mesh[2]))
    return replace(b, thermal=replace(b.thermal, film_walls="cross_film", energy_mesh=energy_mesh))


def test_default_energy_mesh_caps_the_film_mesh_and_the_film_mesh_itself_is_none():
    b = load_bearing(BEARING)
    assert default_energy_counts(b) == (25, 8, 2)
    small = _bearing(mesh=(20, 6, 2))
    assert default_energy_counts(small) == (20, 6, 2) and energy_mesh_for(small, film_mesh_for(small)) is None
    em = energy_mesh_for(b, film_mesh_for(b))
    assert em is not None and em.film.n_elements < film_mesh_for(b).n_elements / 3
    same = replace(b, thermal=replace(b.thermal, energy_mesh=(50, 16, 4)))
    assert energy_mesh_for(same, film_mesh_for(same)) is None


def test_energy_mesh_key_is_checked(tmp_path):
    data = yaml.safe_load(BEARING.read_text())
    data.setdefault("thermal", {})["energy_mesh"] = {"circumferential": 20, "axial": 6, "radial": 1}
    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(data))
    assert load_bearing(good).thermal.energy_mesh == (20, 6, 1)
    data["thermal"]["energy_mesh"] = {"circumferential": 20, "axial": 1, "radial": 1}
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=r"thermal\.energy_mesh\.axial"):
        load_bearing(bad)


def _solve(b):
    r = solve_point(b, speed_rpm=9000.0, load_n=1918.0, p_inj_bar=20.0, physics="ethd", modes_per_pad=1)
    assert r.converged, r.message
    return r


@pytest.mark.filterwarnings("ignore")
def test_energy_mesh_converges_to_the_film_mesh_solution_and_conserves_heat():
    ref = _solve(_bearing(energy_mesh=(16, 4, 2)))          # 64 elements: the film mesh itself
    res_ref = np.array(ref.thermal["energy_residual"])
    errs = []
    for em in ((8, 2, 1), (12, 3, 1)):                       # 36 and 48 elements
        r = _solve(_bearing(energy_mesh=em))
        errs.append((abs(r.T_pad_max_c - ref.T_pad_max_c), abs(r.T_mean_c - ref.T_mean_c),
                     abs(r.h_min - ref.h_min)))
        th = r.thermal
        # the same flow (sampled from the film mesh): the same mass defect, and the balance misses
        # by what the film mesh's own solution misses (the coarse Reynolds mesh's, 1-3 %) + 0.5 %
        assert np.allclose(th["mass_residual_m3_s"], ref.thermal["mass_residual_m3_s"], rtol=0.05)
        assert np.all(np.abs(np.array(th["energy_residual"]) - res_ref) < 0.005)
        # the result states its convergence criteria, and the last iteration meets them
        cv = th["convergence"]
        last = cv["last_iteration"]
        assert cv["reason"].startswith("converged")
        assert last["temperature_rms_k"] < cv["tol_temperature_rms_k"]
        assert last["temperature_max_k"] < cv["tol_temperature_max_k"]
        assert last["position"] < cv["tol_position"] and last["walls_k"] < cv["tol_temperature_max_k"]
        # the journal temperature is relaxed with the film's: no net heat to the loop's tolerance
        assert abs(sum(th["heat_film_to_journal_w"])) < 1e-4 * sum(th["dissipation_w"])
    coarse, fine = errs
    assert fine[0] <= coarse[0] and fine[0] < 1.0
    assert fine[1] < 0.5 and fine[2] < 0.5e-6
