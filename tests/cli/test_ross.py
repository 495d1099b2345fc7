"""ROSS interoperability (tpjb.interop.ross, ``tpjb rotor import-ross``) against ROSS itself.

ROSS is in the lock and ``make test`` installs it; ``make test`` sets ``TPJB_REQUIRE_ROSS=1`` so that
a missing ROSS fails these tests instead of skipping them.

References: ROSS's own modal analysis of the same rotor (an independent finite-element code: its
Timoshenko element and assembly), closed-form limits of the pad condensation, and the low-frequency
expansion of a one-coordinate condensation. The tpjb and ROSS shaft elements are the same
Timoshenko beam on the same mesh, so their natural frequencies differ only by the damping each
side adds: the imported file's Rayleigh ζ = 1e-6 and ROSS's per-element α, β on the way back
(measured 2e-8 relative); compared to 1e-6.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tpjb.cli import main
from tpjb.coefficients import BearingCoefficients
from tpjb.config.rotor import load_rotor
from tpjb.interop import ross as ir
from tpjb.rotor import RotorSystem, damped_modes
from tpjb.units import RPM

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
SPEEDS_RPM = (4000.0, 6000.0, 8000.0)
#: relative agreement of tpjb's and ROSS's natural frequencies on the same mesh (module docstring)
SAME_MESH_RTOL = 1e-6


@pytest.fixture(scope="module")
def rs():
    if os.environ.get("TPJB_REQUIRE_ROSS"):
        import ross
        return ross
    return pytest.importorskip("ross")


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    """A real database: the paper's bearing, isothermal 0.014 Pa s, coarse mesh, three speeds."""
    tmp = tmp_path_factory.mktemp("ross_db")
    rc = main(["-q", "sweep", str(BEARING), "--speeds-rpm", ",".join(f"{s:g}" for s in SPEEDS_RPM),
               "--p-inj-bar", "0", "--load-n", "1918", "--viscosity-pa-s", "0.014",
               "--mesh-circumferential", "20", "--mesh-axial", "6", "--out", str(tmp / "db.nc")])
    assert rc == 0
    return xr.load_dataset(tmp / "db.nc")


def _shaft(rs, n_elements=10, length=1.0, diameter=0.1):
    steel = rs.Material(name="steel_tpjb_ross_test", rho=7850.0, E=2.1e11, G_s=8.1e10)
    return [rs.ShaftElement(L=length / n_elements, idl=0.0, odl=diameter, material=steel, n=i)
            for i in range(n_elements)]


def _lateral_hz(rs_rotor, speed_rad_s, n):
    """ROSS's first ``n`` lateral damped natural frequencies [Hz] (its axial and torsional modes left out)."""
    modal = rs_rotor.run_modal(speed_rad_s, num_modes=4 * n + 12)
    wd = np.asarray(modal.wd, float)
    lateral = [w for w, s in zip(wd, modal.shapes, strict=False) if s.mode_type == "Lateral" and w > 1e-3]
    return np.sort(lateral)[:n] / (2 * np.pi)


def _tpjb_hz(rotor_file, speed_rpm, n):
    system = RotorSystem(rotor_file.rotor, rotor_file.supports(), zeta=rotor_file.damping_ratio)
    return np.sort(damped_modes(system.matrices(speed_rpm), n_modes=n).frequencies_hz)[:n]


def test_two_bearings_from_one_database_in_a_ross_rotor(rs, database, tmp_path):
    """Two bearings exported from one database get distinct default tags, build a ROSS rotor and run
    a Campbell; at each stored speed ROSS's lateral frequencies are tpjb's for the same rotor read
    back from ROSS (bearings as coefficient tables: the database's reduced sets)."""
    brgs = [ir.to_ross_bearing(database, node=n, p_inj_bar=0.0) for n in (0, 10)]
    assert brgs[0].tag != brgs[1].tag and "node 0" in brgs[0].tag and "node 10" in brgs[1].tag
    rotor = rs.Rotor(_shaft(rs), [rs.DiskElement(n=5, m=100.0, Id=0.5, Ip=1.0)], brgs)
    speeds = np.array(SPEEDS_RPM) * RPM
    camp = rotor.run_campbell(speeds, frequencies=6)
    assert np.asarray(camp.wd).shape[0] == len(SPEEDS_RPM) and np.all(np.isfinite(camp.wd))
    ir.write_rotor_file(ir.rotor_file_from_ross(rotor), tmp_path / "rotor.yaml")
    rf = load_rotor(tmp_path / "rotor.yaml")
    for b in rf.bearings:
        np.testing.assert_allclose(b.speeds_rpm, SPEEDS_RPM)
    for s in SPEEDS_RPM:
        np.testing.assert_allclose(_tpjb_hz(rf, s, 4), _lateral_hz(rotor, s * RPM, 4), rtol=SAME_MESH_RTOL)


def test_round_trip_ross_tpjb_ross(rs, tmp_path):
    """ROSS rotor → ``tpjb rotor import-ross`` → tpjb rotor file → ROSS rotor: the natural frequencies of
    tpjb's model and of the rotor built back agree with ROSS's own for the original, with speed-dependent
    bearings (three speeds: ROSS interpolates them by a parabola, tpjb linearly; compared at a stored
    speed) and a seal."""
    steel = rs.Material(name="steel_tpjb_round_trip", rho=7810.0, E=211e9, G_s=81.2e9)
    shaft = [rs.ShaftElement(L=0.25, idl=0.0, odl=0.05, material=steel, n=i) for i in range(6)]
    disks = [rs.DiskElement.from_geometry(n=2, material=steel, width=0.07, i_d=0.05, o_d=0.28),
             rs.DiskElement.from_geometry(n=4, material=steel, width=0.07, i_d=0.05, o_d=0.35)]
    w = np.array([200.0, 500.0, 800.0])
    brgs = [rs.BearingElement(n=0, frequency=w, kxx=[1.0e6, 1.2e6, 1.5e6], kyy=[8e5, 9e5, 1.1e6],
                              kxy=[1e5, 1.5e5, 2e5], kyx=[-1e5, -1.5e5, -2e5], cxx=[300, 250, 200],
                              cyy=[400, 300, 250], tag="drive end"),
             rs.BearingElement(n=6, kxx=1e6, kyy=8e5, cxx=1e2, cyy=1.5e2, tag="free end"),
             rs.SealElement(n=3, kxx=2e5, kxy=5e4, kyx=-5e4, kyy=2e5, cxx=50, cyy=50, tag="seal")]
    original = rs.Rotor(shaft, disks, brgs, min_w=100.0, max_w=900.0)
    original.save(tmp_path / "rotor.toml")
    assert main(["-q", "rotor", "import-ross", str(tmp_path / "rotor.toml"), "--out",
                 str(tmp_path / "rotor.yaml")]) == 0
    rf = load_rotor(tmp_path / "rotor.yaml")
    assert {b.name: (b.kind, b.node) for b in rf.bearings} == {
        "drive end": ("bearing", 1), "free end": ("bearing", 7), "seal": ("seal", 4)}
    back = ir.to_ross_rotor(rf)
    speed = 500.0
    reference = _lateral_hz(original, speed, 6)
    assert reference[0] > 1.0
    np.testing.assert_allclose(_tpjb_hz(rf, speed / RPM, 6), reference, rtol=SAME_MESH_RTOL)
    np.testing.assert_allclose(_lateral_hz(back, speed, 6), reference, rtol=SAME_MESH_RTOL)


def test_import_refuses_what_the_rotor_file_cannot_hold(rs, tmp_path, capsys):
    steel = rs.Material(name="steel_tpjb_tapered", rho=7850.0, E=2.1e11, G_s=8.1e10)
    shaft = [rs.ShaftElement(L=0.2, idl=0.0, odl=0.05, odr=0.06 if i == 1 else 0.05, material=steel, n=i)
             for i in range(3)]
    brgs = [rs.BearingElement(n=0, kxx=1e6, cxx=0.0), rs.BearingElement(n=3, kxx=1e6, cxx=0.0)]
    rs.Rotor(shaft, [], brgs, min_w=10.0, max_w=100.0).save(tmp_path / "tapered.toml")
    out = ["--out", str(tmp_path / "r.yaml")]
    assert main(["rotor", "import-ross", str(tmp_path / "tapered.toml"), *out]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "tapered" in err and "shaft element 1" in err
    assert main(["rotor", "import-ross", str(tmp_path / "missing.toml"), *out]) == 2
    assert not (tmp_path / "r.yaml").exists()


def test_frequency_dependent_bearing_limits(rs, database):
    """The pad coordinates reduced at each whirl frequency at one stored speed: at ω = 0 the static
    condensation K_uu − K_us K_ss⁻¹ K_su; at ω = Ω the solver's stored synchronous set; for ω → ∞ the
    pads held by their inertia, K_uu − C_us M_ss⁻¹ C_su and C_uu (the O(1/ω) rest: 1e-4 at
    ω_∞ = 1e4 times the pads' fastest rate, max(Ω, C_ss/M_ss, √(K_ss/M_ss)), so compared to 1e-3)."""
    speed = SPEEDS_RPM[1]
    omega = speed * RPM
    pt = database.sel(speed_rpm=speed, p_inj_bar=0.0)
    K, C, M = (pt[f"{k}_full"].transpose("dof_row", "dof_col").values for k in "KCM")
    loaded = np.abs(K).sum(axis=0) > 0         # unloaded pads carry nothing and are dropped
    K, C, M = (A[np.ix_(loaded, loaded)] for A in (K, C, M))
    u, s = slice(0, 2), slice(2, None)
    m_ss = np.diag(M[s, s])
    w_inf = 1e4 * max(omega, np.max(np.diag(C[s, s]) / m_ss), np.sqrt(np.max(np.diag(K[s, s]) / m_ss)))
    brg = ir.to_ross_bearing_at_speed(database, node=2, p_inj_bar=0.0, speed_rpm=speed,
                                      whirl_rad_s=[0.0, omega, w_inf])
    assert brg.n == 2 and f"{speed:g} rpm" in brg.tag
    k_static = K[u, u] - K[u, s] @ np.linalg.solve(K[s, s], K[s, u])
    k_inf = K[u, u] - C[u, s] @ np.linalg.solve(M[s, s], C[s, u])
    got_k = np.array([[brg.kxx, brg.kxy], [brg.kyx, brg.kyy]], float).transpose(2, 0, 1)
    got_c = np.array([[brg.cxx, brg.cxy], [brg.cyx, brg.cyy]], float).transpose(2, 0, 1)
    scale_k = np.abs(np.diag(k_static)).max()
    np.testing.assert_allclose(got_k[0], k_static, atol=1e-9 * scale_k)
    np.testing.assert_allclose(got_k[1], pt["K_reduced"].values, atol=1e-9 * scale_k)
    np.testing.assert_allclose(got_c[1], pt["C_reduced"].values, atol=1e-9 * np.abs(np.diag(C)).max())
    np.testing.assert_allclose(got_k[2], k_inf, atol=1e-3 * scale_k)
    np.testing.assert_allclose(got_c[2], C[u, u], atol=1e-3 * np.abs(np.diag(C[u, u])).max())
    # in a ROSS rotor at that speed: the system matrix takes the coefficients at the whirl frequency
    rotor = rs.Rotor(_shaft(rs), [], [brg, ir.to_ross_bearing(database, node=10, p_inj_bar=0.0)])
    assert np.all(np.isfinite(rotor.A(speed=omega, frequency=0.5 * omega)))


def test_added_mass_of_a_one_coordinate_condensation():
    """A journal coupled by stiffness a (2-vector) to one pad coordinate k_s, m_s: Re Z(ω) =
    K_uu − a aᵀ/(k_s − ω² m_s), so the tangent at Ω has M = a aᵀ m_s/(k_s − Ω² m_s)² (d/dω² of Re Z),
    K = Re Z(Ω) + Ω² M and C = C_uu (the coupling has no damping)."""
    a = np.array([3e6, -1e6])
    k_s, m_s, omega = 4e6, 1e-2, 800.0                 # pad frequency 2e4 rad/s
    K = np.zeros((3, 3))
    K[:2, :2] = [[5e7, 1e6], [2e6, 6e7]]
    K[:2, 2] = K[2, :2] = a
    K[2, 2] = k_s
    C = np.zeros((3, 3))
    C[:2, :2] = [[1e4, 0.0], [0.0, 2e4]]
    M = np.zeros((3, 3))
    M[2, 2] = m_s
    kk, cc, mm = ir.synchronous_kcm(BearingCoefficients(dofs=("x", "y", "pad1_tilt"), K=K, C=C, M=M), omega)
    aa = np.outer(a, a)
    d = k_s - omega**2 * m_s
    m_ref = aa * m_s / d**2
    np.testing.assert_allclose(mm, m_ref, rtol=1e-12, atol=1e-12 * np.abs(m_ref).max())
    np.testing.assert_allclose(kk, K[:2, :2] - aa / d + omega**2 * m_ref, rtol=1e-12, atol=1e-3)
    np.testing.assert_allclose(cc, C[:2, :2], rtol=1e-12, atol=1e-9)


def test_added_mass_export_from_the_database(rs, database):
    """``added_mass=True``: at synchronous whirl K − Ω²M + iΩC is the solver's stored reduced set
    (to round-off), and M is −½Ω⁻¹ d Re Z/dω against a central difference of the reduced impedance
    (step 1e-3 Ω: truncation ~1e-6 relative, compared to 1e-4 of the largest term); the ROSS rotor with
    these elements runs a Campbell."""
    brg = ir.to_ross_bearing(database, node=0, p_inj_bar=0.0, added_mass=True)
    full = ir._full_sets(database, 0.0)
    for i, speed in enumerate(SPEEDS_RPM):
        omega = speed * RPM
        pt = database.sel(speed_rpm=speed, p_inj_bar=0.0)
        k = np.array([[brg.kxx[i], brg.kxy[i]], [brg.kyx[i], brg.kyy[i]]], float)
        c = np.array([[brg.cxx[i], brg.cxy[i]], [brg.cyx[i], brg.cyy[i]]], float)
        m = np.array([[brg.mxx[i], brg.mxy[i]], [brg.myx[i], brg.myy[i]]], float)
        scale = np.abs(np.diag(pt["K_reduced"].values)).max()
        np.testing.assert_allclose(k - omega**2 * m, pt["K_reduced"].values, atol=1e-9 * scale)
        c_ref = pt["C_reduced"].values
        np.testing.assert_allclose(c, c_ref, atol=1e-9 * np.abs(c_ref).max())
        h = 1e-3 * omega
        dre = (full.sets[i].reduced_impedance(1j * (omega + h)).real
               - full.sets[i].reduced_impedance(1j * (omega - h)).real) / (2 * h)
        np.testing.assert_allclose(m, -dre / (2 * omega), atol=1e-4 * np.abs(m).max())
        assert np.abs(m).max() > 0
    rotor = rs.Rotor(_shaft(rs), [], [brg, ir.to_ross_bearing(database, node=10, p_inj_bar=0.0,
                                                               added_mass=True)])
    assert np.all(np.isfinite(rotor.run_campbell(np.array(SPEEDS_RPM) * RPM, frequencies=4).wd))


def test_the_ross_page_runs(rs, database, tmp_path):
    """The ``python`` blocks of docs/ross.md, in order, as one script beside the test database."""
    import re
    import subprocess
    import sys

    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "docs/ross.md").read_text(), re.S)
    assert len(blocks) >= 2
    (tmp_path / "results/sweep").mkdir(parents=True)
    database.to_netcdf(tmp_path / "results/sweep/db.nc")
    path = os.pathsep.join(p for p in (str(ROOT / "src"), os.environ.get("PYTHONPATH", "")) if p)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONPATH": path}
    out = subprocess.run([sys.executable, "-c", "\n".join(blocks)], cwd=tmp_path, capture_output=True,
                         text=True, env=env, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    assert "first mode at 6000 rpm" in out.stdout
