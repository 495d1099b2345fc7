"""Option objects of the film energy equation (:mod:`tpjb.film.energy.options`): the flat keywords
map onto them one to one, and every bad value is refused with the field's name."""

import numpy as np
import pytest

from tpjb.film.energy import EnergyOptions, FilmEnergy, FilmWalls, OilThermal, SolveStart, TimeStep
from tpjb.film.energy.options import split_keywords
from tpjb.mesh.film import build_film_mesh


def test_keywords_are_sorted_by_lifetime():
    hint = np.array([0, 1])
    kw = split_keywords(dict(stabilisation="none", inflow="strong", backflow_tolerance=0.05, two_stream=False,
                             pad_nusselt=6.0, T_pad_c=60.0, time_step=1e-3, T_previous_c=55.0,
                             T_guess=None, leading_hint=hint, p_injection=None))
    assert kw["options"] == EnergyOptions(stabilisation="none", inflow="strong", backflow_tolerance=0.05,
                                          two_stream=False)
    assert kw["walls"] == FilmWalls(pad_nusselt=6.0, T_pad_c=60.0)
    assert kw["step"] == TimeStep(1e-3, 55.0)
    assert kw["start"].leading_hint is hint and kw["p_injection"] is None
    assert split_keywords({})["step"] is None


@pytest.mark.parametrize(("make", "msg"), [
    (lambda: EnergyOptions(stabilisation="upwind"), "stabilisation"),
    (lambda: EnergyOptions(inflow="dirichlet"), "inflow"),
    (lambda: EnergyOptions(two_stream="both"), "two_stream"),
    (lambda: FilmWalls(pad_nusselt=-1.0), "Nusselt"),
    (lambda: TimeStep(0.0), "time_step"),
    (lambda: split_keywords({"relaxation": 0.5}), "relaxation"),
])
def test_bad_options_name_the_field(make, msg):
    with pytest.raises((ValueError, TypeError), match=msg):
        make()


def test_option_objects_and_keywords_build_the_same_problem():
    m = build_film_mesh(radius=0.05, arc=1.0, width=0.04, offset=0.6, n_circumferential=8, n_axial=3,
                        half=True, holes=[], hole_diameter=0.0)
    h = np.full(m.n_nodes, 50e-6)
    oil = OilThermal(860.0, 1950.0, 0.13)
    a = FilmEnergy(m, h, np.zeros(m.n_nodes), 0.02, 20.0, oil, options=EnergyOptions(inflow="strong"),
                   walls=FilmWalls(journal_nusselt=6.0, T_journal_c=52.0), start=SolveStart())
    b = FilmEnergy.from_keywords(m, h, np.zeros(m.n_nodes), 0.02, 20.0, oil, inflow="strong",
                                 journal_nusselt=6.0, T_journal_c=52.0)
    np.testing.assert_array_equal(a.solve(50.0).T_c, b.solve(50.0).T_c)
