"""The user cache of pad data (:mod:`tpjb.cache`): the pad basis and the energy mesh's pad
distortion map.

References: a fingerprint is a hash of the inputs, so it must change with every input the pad data
depend on and with nothing else; an entry read back equals the object written (the pad basis
field by field, the distortion map entry by entry); a corrupt or truncated entry is rebuilt and
replaced; two processes filling one entry at once leave a complete, readable entry (atomic rename),
also for the real pad data.
"""

import multiprocessing as mp
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tpjb import cache
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 6, "axial": 2, "radial": 1}


@pytest.fixture
def user_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    cache.enable(True)
    yield tmp_path / "tpjb"
    cache.enable(False)


def _key(b, n=2):
    return cache.fingerprint("pad-basis", cache.pad_basis_inputs(b, n))


def test_fingerprint_changes_with_every_pad_input_and_only_those():
    b = load_bearing(BEARING, mesh=MESH)
    k0 = _key(b)
    assert _key(b) == k0
    changed = [
        replace(b, pads=replace(b.pads, thickness=b.pads.thickness * 1.001)),
        replace(b, pads=replace(b.pads, offset=b.pads.offset + 1e-6)),
        replace(b, pad_material=replace(b.pad_material, youngs_modulus=b.pad_material.youngs_modulus * 1.01)),
        replace(b, pad_material=replace(b.pad_material, density=b.pad_material.density + 1.0)),
        replace(b, mesh=replace(b.mesh, radial=b.mesh.radial + 1)),
        replace(b, assembled_clearance=b.assembled_clearance * 1.0001),
        replace(b, journal_radius=b.journal_radius + 1e-7),
    ]
    keys = [_key(c) for c in changed] + [_key(b, 3)]
    assert k0 not in keys and len(set(keys)) == len(keys)
    # the oil and the operating conditions do not enter the pad's basis
    assert _key(replace(b, oil=replace(b.oil, supply_temperature_c=b.oil.supply_temperature_c + 5))) == k0
    assert cache.cache_dir().name == "tpjb"


def _build_basis(b):
    from tpjb.bearing import flexible

    flexible._BASES.clear()
    return flexible.pad_basis_for(b, 2)


def test_entry_round_trip_and_corrupt_entry_rebuilt(user_cache):
    b = load_bearing(BEARING, mesh=MESH)
    first = _build_basis(b)
    entries = list(user_cache.glob("pad-basis-*.npz"))
    assert len(entries) == 1
    again = _build_basis(b)                  # read from the entry
    assert again.equals(first)
    entries[0].write_bytes(b"not a numpy file")
    rebuilt = _build_basis(b)                # rebuilt: the same pad (the eigensolver's start vector
    np.testing.assert_allclose(rebuilt.frequencies_hz[1:], first.frequencies_hz[1:], rtol=1e-8)
    np.testing.assert_allclose(rebuilt.modal_mass, first.modal_mass, rtol=1e-8)   # is random)
    from tpjb.pad import PadBasis

    assert PadBasis.from_npz(entries[0]).equals(rebuilt)   # and the entry replaced by it
    data = entries[0].read_bytes()
    entries[0].write_bytes(data[: len(data) // 2])          # truncated: rebuilt too
    again = _build_basis(b)
    np.testing.assert_allclose(again.modal_stiffness[1:], rebuilt.modal_stiffness[1:], rtol=1e-8)
    assert PadBasis.from_npz(entries[0]).equals(again)


def _energy_key(b):
    from tpjb.bearing.thermoelastic import BearingThermalGrowth

    pad = BearingThermalGrowth(b).energy_mesh().pad
    return cache.fingerprint("energy-pad-distortion", cache.energy_pad_inputs(b, pad))


def test_distortion_map_fingerprint_changes_with_every_input_and_only_those():
    b = load_bearing(BEARING, mesh={"circumferential": 12, "axial": 4, "radial": 2})
    b = replace(b, thermal=replace(b.thermal, energy_mesh=(6, 2, 1)))
    k0 = _energy_key(b)
    mat, th = b.pad_material, b.thermal
    changed = [
        replace(b, pads=replace(b.pads, thickness=b.pads.thickness * 1.001)),
        replace(b, pads=replace(b.pads, arc=b.pads.arc * 0.999)),
        replace(b, pad_material=replace(mat, youngs_modulus=mat.youngs_modulus * 1.01)),
        replace(b, pad_material=replace(mat, poisson_ratio=mat.poisson_ratio + 0.01)),
        replace(b, pad_material=replace(mat, expansion=mat.expansion * 1.01)),
        replace(b, thermal=replace(th, energy_mesh=(8, 2, 1))),
        replace(b, thermal=replace(th, energy_mesh=(6, 2, 2))),
        replace(b, mesh=replace(b.mesh, circumferential=14)),
        replace(b, assembled_clearance=b.assembled_clearance * 1.0001),
        replace(b, injection=replace(b.injection, diameter=b.injection.diameter * 1.1)),
    ]
    keys = [_energy_key(c) for c in changed]
    assert k0 not in keys and len(set(keys)) == len(keys)
    # operating conditions and the oil do not enter the pad's elasticity
    assert _energy_key(replace(b, oil=replace(b.oil, supply_temperature_c=55.0))) == k0
    assert _energy_key(replace(b, thermal=replace(th, cross_film_layers=4))) == k0


def _distortion(b):
    from tpjb.bearing.thermoelastic import BearingThermalGrowth

    return BearingThermalGrowth(b).energy_distortion()


def test_distortion_map_entry_equals_the_factorised_model_and_corrupt_entry_rebuilt(user_cache):
    """The cached map applied to temperature fields = the factorised model's direct solves (the
    adjoint and the direct product of the same linear operator: round-off), before and after an
    entry is corrupted."""
    from tpjb.pad.thermal import DistortionMap

    b = load_bearing(BEARING, mesh={"circumferential": 12, "axial": 4, "radial": 2})
    b = replace(b, thermal=replace(b.thermal, energy_mesh=(6, 2, 1)))
    built = _distortion(b)
    assert isinstance(built, DistortionMap)
    entries = list(user_cache.glob("energy-pad-distortion-*.npy"))
    assert len(entries) == 1
    cache.enable(False)
    direct = _distortion(b)                         # the factorised model (cache off)
    cache.enable(True)
    rng = np.random.default_rng(7)
    T = 50.0 + 30.0 * rng.random((3, built.matrix.shape[1]))
    ref = direct.radial_film_increments(T - direct.T_ref)
    scale = np.abs(ref).max()
    np.testing.assert_allclose(built.radial_film_many(T), ref, rtol=0, atol=1e-10 * scale)
    read = _distortion(b)                           # read back from the entry
    np.testing.assert_array_equal(np.asarray(read.matrix), built.matrix)
    for bad in (b"garbage", entries[0].read_bytes()[:1000]):     # foreign and truncated entries
        entries[0].write_bytes(bad)
        again = _distortion(b)
        np.testing.assert_allclose(again.radial_film_many(T), ref, rtol=0, atol=1e-10 * scale)
        assert DistortionMap.from_npy(entries[0], 50.0, built.matrix.shape).matrix.shape == built.matrix.shape


def _writer(args):
    root, i = args
    import os

    os.environ["XDG_CACHE_HOME"] = root
    from tpjb import cache as c

    c.enable(True)
    text = ("x" * 200_000) + str(i)
    return c.cached("probe", {"same": 1}, lambda: text, lambda t, p: Path(p).write_text(t),
                    lambda p: Path(p).read_text(), suffix=".txt")


def test_large_distortion_map_is_not_cached(user_cache, monkeypatch):
    """Above ``DISTORTION_MAP_MAX_ENTRIES`` the factorised model is used and nothing is written."""
    from tpjb.bearing import thermoelastic
    from tpjb.pad.thermal import PadThermalModel

    monkeypatch.setattr(thermoelastic, "DISTORTION_MAP_MAX_ENTRIES", 10)
    b = load_bearing(BEARING, mesh={"circumferential": 12, "axial": 4, "radial": 2})
    b = replace(b, thermal=replace(b.thermal, energy_mesh=(6, 2, 1)))
    assert isinstance(_distortion(b), PadThermalModel)
    assert not list(user_cache.glob("energy-pad-distortion-*"))


def _basis_writer(args):
    root, mesh = args
    import os

    os.environ["XDG_CACHE_HOME"] = root
    from tpjb import cache as c
    from tpjb.bearing.flexible import pad_basis_for
    from tpjb.config import load_bearing as load

    c.enable(True)
    return pad_basis_for(load(BEARING, mesh=mesh), 2).modal_stiffness.tolist()


def test_concurrent_pad_basis_writers_leave_a_readable_entry(tmp_path):
    """Processes building one pad basis at once: one readable entry, no temporaries, and every
    process got the same pad (its modal stiffnesses)."""
    with mp.get_context("spawn").Pool(3) as pool:
        out = pool.map(_basis_writer, [(str(tmp_path), MESH)] * 3)
    files = list((tmp_path / "tpjb").glob("pad-basis-*.npz"))
    assert len(files) == 1 and not list((tmp_path / "tpjb").glob(".pad-basis-*"))
    from tpjb.pad import PadBasis

    entry = PadBasis.from_npz(files[0])
    for k in out:
        np.testing.assert_allclose(k[1:], entry.modal_stiffness[1:], rtol=1e-8)


def test_concurrent_writers_leave_a_complete_entry(tmp_path):
    with mp.get_context("spawn").Pool(4) as pool:
        out = pool.map(_writer, [(str(tmp_path), i) for i in range(8)])
    files = list((tmp_path / "tpjb").glob("probe-*.txt"))
    assert len(files) == 1 and not list((tmp_path / "tpjb").glob(".probe-*"))   # no temporaries left
    text = files[0].read_text()
    assert len(text) == 200_001 and text[:-1] == "x" * 200_000     # one writer's complete content
    assert all(len(t) == 200_001 for t in out)


def test_cache_off_by_default_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert not cache.enabled()
    assert cache.cached("probe", {}, lambda: 1, lambda o, p: None, lambda p: 2) == 1
    assert not (tmp_path / "tpjb").exists()


def test_solve_help_names_the_cache_and_its_switch(capsys):
    from tpjb.cli import main

    try:
        rc = main(["solve", "--help"])
    except SystemExit as stop:       # argparse's own exit, or the CLI's boundary returning 0
        rc = stop.code
    assert rc in (0, None)
    out = " ".join(capsys.readouterr().out.split())
    assert "--no-cache" in out and "~/.cache/tpjb" in out and "XDG_CACHE_HOME" in out


def test_solve_fills_reads_and_skips_the_cache(tmp_path):
    """``tpjb solve --physics ethd``: the first call writes both pad entries, a repeated call reads
    them and gives the same point (the same arithmetic: equal to round-off), ``--no-cache`` writes
    nothing and agrees within the loop's tolerances (1e-4 of C_b, 0.05 K: its pad distortion comes
    from the factorised model's warm-started solves instead of the explicit map)."""
    import json
    import os
    import subprocess
    import sys

    bearing = tmp_path / "b.yaml"                   # an energy mesh coarser than the film mesh
    energy_mesh = "  energy_mesh: {circumferential: 6, axial: 2, radial: 1}\n"
    bearing.write_text(BEARING.read_text().replace("  mixing: supply\n", "  mixing: supply\n" + energy_mesh))

    def run(root, *extra):
        env = {**os.environ, "XDG_CACHE_HOME": str(root)}
        p = subprocess.run([sys.executable, "-m", "tpjb.cli", "solve", str(bearing), "--speed-rpm", "6000",
                            "--load-n", "1918", "--p-inj-bar", "20", "--physics", "ethd",
                            "--mesh-circumferential", "12", "--mesh-axial", "4", "--mesh-radial", "2",
                            *extra], capture_output=True, text=True, env=env)
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)

    first = run(tmp_path / "a")
    names = sorted(f.name.split("-")[0] for f in (tmp_path / "a/tpjb").iterdir())
    assert names == ["energy", "pad"]
    again = run(tmp_path / "a")
    assert abs(again["h_min_m"] - first["h_min_m"]) <= 1e-9 * first["h_min_m"]
    assert abs(again["T_max_c"] - first["T_max_c"]) <= 1e-9 * first["T_max_c"]
    off = run(tmp_path / "b", "--no-cache")
    assert not (tmp_path / "b").exists()
    assert abs(off["h_min_m"] - first["h_min_m"]) <= 1e-4 * 102e-6
    assert abs(off["T_max_c"] - first["T_max_c"]) < 0.05
