"""Bad input gets a ConfigError that names the field, the value and what is allowed."""

import copy

import pytest
import yaml

from tpjb.bearing.solve import solve_point
from tpjb.config import ConfigError, bearing_from_dict, load_bearing

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


@pytest.fixture(scope="module")
def paper_dict():
    with open(PAPER) as fh:
        return yaml.safe_load(fh)


def test_paper_bearing_in_si(paper_dict):
    b = bearing_from_dict(paper_dict)
    assert b.journal_radius == pytest.approx(0.0508)
    assert b.pad_clearance == pytest.approx(121e-6)
    assert b.preload == pytest.approx(1 - 102 / 121)
    assert b.oil.beta == pytest.approx(0.034657359, rel=1e-8)
    assert b.oil.viscosity(60.0) == pytest.approx(0.014, rel=1e-12)
    assert b.pivot_radius == pytest.approx(0.061214)


def _set(d, path, value):
    keys = path.split(".")
    for k in keys[:-1]:
        d = d[k]
    if value is _DELETE:
        del d[keys[-1]]
    else:
        d[keys[-1]] = value


_DELETE = object()

BAD = [
    ("colour", "blue", "colour", "unknown key"),
    ("pads.colour", "blue", "pads.colour", "unknown key"),
    ("journal_radius_mm", _DELETE, "journal_radius_mm", "missing"),
    ("journal_radius_mm", "fifty", "journal_radius_mm", "number"),
    ("journal_radius_mm", "-5e1", "journal_radius_mm", "(0, 5000]"),
    ("assembled_clearance_um", -102, "assembled_clearance_um", "(0, 10000]"),
    ("assembled_clearance_um", 0, "assembled_clearance_um", "(0, 10000]"),
    ("pads.pad_radius_mm", 50.7, "pads.pad_radius_mm", "C_p"),
    ("pads.pad_radius_mm", 50.85, "pads.pad_radius_mm", "preload"),
    ("pads.offset", 1.0, "pads.offset", "(0, 1)"),
    ("pads.offset", 0.0, "pads.offset", "(0, 1)"),
    ("pads.arc_deg", 0, "pads.arc_deg", "(0, 360]"),
    ("pads.arc_deg", 80, "pads.arc_deg", "overlap"),
    ("pads.pivot_angles_deg", [60, 132], "pads.pivot_angles_deg", "list of 5"),
    ("pads.type", "rocking", "pads.type", "one of"),
    ("injection.diameter_mm", 0, "injection.diameter_mm", "(0, 1000]"),
    ("injection.positions", [[0.02, 0.0]], "injection.positions[0]", "leaves the pad"),
    ("injection.positions", [[0.5, 21.0]], "injection.positions[0]", "leaves the pad"),
    ("oil.viscosity_points", [[40, -0.028], [80, 0.007]], "oil.viscosity_points[0][1]", "(0, 10000]"),
    ("oil.viscosity_points", [[40, 0.007], [80, 0.028]], "oil.viscosity_points", "fall"),
    ("oil.viscosity_points", [[40, 0.028]], "oil.viscosity_points", "2 to 1000"),
    ("pad_material.poisson_ratio", 0.5, "pad_material.poisson_ratio", "(-1, 0.5)"),
    ("mesh.axial", 1, "mesh.axial", "integer"),
    ("rotation", "sideways", "rotation", "one of"),
    ("thermal.film_walls", "porous", "thermal.film_walls", "one of"),
    ("thermal.inflow_streams", "three", "thermal.inflow_streams", "one of"),
    ("thermal.pad_convection_w_m2k", -5.0, "thermal.pad_convection_w_m2k", "[0, 1e+07]"),
    ("thermal.pad_convection_faces", ["film"], "thermal.pad_convection_faces", "distinct faces"),
]


@pytest.mark.parametrize("path,value,field,allowed", BAD, ids=[f"{b[0]}={b[1]}" for b in BAD])
def test_bad_bearing_field_is_named(paper_dict, path, value, field, allowed):
    d = copy.deepcopy(paper_dict)
    _set(d, path, value)
    with pytest.raises(ConfigError) as info:
        bearing_from_dict(d)
    assert info.value.field == field
    assert allowed in str(info.value)


@pytest.mark.parametrize("kw,field", [
    ({"speed_rpm": float("nan")}, "speed_rpm"),
    ({"speed_rpm": 0.0}, "speed_rpm"),
    ({"load_n": float("inf")}, "load_n"),
    ({"p_inj_bar": -1.0}, "p_inj_bar"),
    ({"physics": "magic"}, "physics"),
    ({"cavitation": "elrod"}, "cavitation"),
    ({"viscosity_pa_s": 0.0}, "viscosity_pa_s"),
])
def test_bad_operating_point_is_named(kw, field):
    b = load_bearing(PAPER, mesh={"circumferential": 12, "axial": 4})
    args = {"speed_rpm": 9000, "load_n": 1918, **kw}
    with pytest.raises(ConfigError) as info:
        solve_point(b, **args)
    assert info.value.field == field


def test_yaml_exponent_without_sign_is_a_number(paper_dict):
    """PyYAML reads 2e11 as a string (YAML 1.1); the loader still takes it as the number."""
    d = copy.deepcopy(paper_dict)
    d["oil"]["supply_flow_m3_s"] = "3.75e-4"
    d["pad_material"]["youngs_modulus_gpa"] = "2e2"
    b = bearing_from_dict(d)
    assert b.pad_material.youngs_modulus == 2e11 and b.oil.supply_flow == 3.75e-4


def test_missing_file_and_bad_mesh_override(tmp_path):
    with pytest.raises(FileNotFoundError):
        load_bearing(tmp_path / "nope.yaml")
    with pytest.raises(ConfigError) as info:
        load_bearing(PAPER, mesh={"circumferentail": 10})
    assert info.value.field == "mesh.circumferentail"


def test_convective_pads_need_a_wall_model_that_supports_them(paper_dict):
    """thermal.pad_convection_w_m2k with film_walls: conductive is refused with the field named."""
    from tpjb.bearing.ethd import solve_point_ethd

    d = copy.deepcopy(paper_dict)
    d["thermal"].update({"film_walls": "conductive", "pad_convection_w_m2k": 50.0})
    d["mesh"].update({"circumferential": 8, "axial": 2, "radial": 1})
    b = bearing_from_dict(d)
    assert b.thermal.pad_convection == 50.0 and b.thermal.pad_convection_faces == ("back", "trailing", "side")
    with pytest.raises(ConfigError) as info:
        solve_point_ethd(b, speed_rpm=4500.0, load_n=1918.0, modes_per_pad=1)
    assert info.value.field == "thermal.pad_convection_w_m2k"


def test_inflow_streams_reaches_the_energy_equation(paper_dict):
    """thermal.inflow_streams: two gives the same THD point as energy_options={"two_stream": True}
    on the default file (an independent route to the same FilmEnergy), and differs from the
    default (two streams only where the net flow enters) at 40 bar, where a hole's backflow leaves
    through a leading edge."""
    from tpjb.bearing.thermal import solve_point_thd

    d = copy.deepcopy(paper_dict)
    d["mesh"].update({"circumferential": 12, "axial": 4})
    default = bearing_from_dict(copy.deepcopy(d))
    d["thermal"]["inflow_streams"] = "two"
    two = bearing_from_dict(d)
    assert default.thermal.inflow_streams == "two_where_entering" and two.thermal.inflow_streams == "two"
    kw = dict(speed_rpm=9000.0, load_n=1918.0, p_inj_bar=40.0)
    r_file = solve_point_thd(two, **kw)
    r_opt = solve_point_thd(default, energy_options={"two_stream": True}, **kw)
    r_default = solve_point_thd(default, **kw)
    assert r_file.converged and r_opt.converged and r_default.converged
    assert r_file.T_max_c == r_opt.T_max_c and r_file.h_min == r_opt.h_min
    flows = [r.thermal["flow_leading_m3_s"] for r in (r_file, r_default)]
    assert flows[0] != flows[1]
