"""ROSS interoperability (the ``ross`` extra: ross-rotordynamics 2.3; docs/ross.md).

Bearings, tpjb → ROSS (``ross.BearingElement``, from a coefficient database at one injection
pressure):

* :func:`to_ross_bearing` — coefficients against speed with ``frequency`` = the speed [rad/s], as
  ROSS evaluates them (``Rotor.run_modal(speed)`` and ``run_campbell`` take the coefficients at
  the rotor speed): the synchronously reduced K, C (default; no mass terms), or with
  ``added_mass=True`` K, C and the pads' added mass M, tangent to the reduced impedance at
  synchronous whirl;
* :func:`to_ross_bearing_at_speed` — one speed, the pad coordinates reduced at each whirl frequency
  of a list: ``frequency`` = the whirl frequency, for ROSS's ``Rotor.A(speed, frequency)`` and
  ``Rotor.transfer_matrix(speed, frequency)``.

Mass terms: the film's own inertia is neglected (Reynolds equation), so the journal block of
``M_full`` is zero; the pads' inertia (tilt inertia about the pivot, modal masses) sits on the pad
coordinates, and condensing them gives the reduced impedance
``Z(ω) = Z_uu − Z_us Z_ss⁻¹ Z_su`` (:meth:`tpjb.coefficients.BearingCoefficients.reduced_impedance`),
whose frequency dependence is the only trace of that inertia at the journal. A K, C with M = 0 at
ω = Ω is exact for synchronous whirl; ``added_mass=True`` keeps that and adds the mass M with
``Re Z ≈ K − ω² M`` tangent at ω = Ω (:func:`synchronous_kcm`), which ROSS's eigenproblem
``K + λC + λ²M`` then uses for modes away from the running speed.

Rotors, ROSS → tpjb and back:

* :func:`rotor_file_from_ross` — a ``ross.Rotor`` (or a file saved by ``Rotor.save``) as the
  data of a tpjb rotor file (docs/rotor_file.md), :func:`write_rotor_file` writes it;
* :func:`to_ross_rotor` — a tpjb rotor file (:class:`tpjb.config.rotor.RotorFile`) whose bearings
  have given coefficients, as a ``ross.Rotor``.

Frames: both use x horizontal, y vertical and ``f = −K q − C q' − M q''``; ROSS numbers nodes
from 0, tpjb rotor files from their first node (1 here): tpjb node = ROSS node + 1.
ROSS is imported inside the functions only.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpjb.units import GPA, MM, RPM

__all__ = ["COEFFICIENTS", "ross_tag", "rotor_file_from_ross", "synchronous_kcm", "to_ross_bearing",
           "to_ross_bearing_at_speed", "to_ross_rotor", "write_rotor_file"]

#: The eight coefficients of a ROSS bearing element and a tpjb rotor file, in this order.
COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
_MASSES = ("mxx", "mxy", "myx", "myy")


def ross_tag(dataset: Any, node: int, p_inj_bar: float) -> str:
    """Default ROSS tag of a bearing exported from ``dataset``: unique per node and pressure."""
    name = str(dataset.attrs.get("bearing_file", "")).rsplit("/", 1)[-1] or "bearing"
    return f"tpjb {name} node {int(node)} {p_inj_bar:g} bar"


def _matrix_kwargs(K: np.ndarray, C: np.ndarray, M: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """``kxx=K[:, 0, 0], ...`` from (n, 2, 2) stacks."""
    out = {}
    for letter, A in (("k", K), ("c", C), ("m", M)):
        if A is None:
            continue
        for i, r in enumerate("xy"):
            for j, c in enumerate("xy"):
                out[f"{letter}{r}{c}"] = np.ascontiguousarray(A[:, i, j], dtype=float)
    return out


def _element(node: int, frequency: np.ndarray, coefficients: dict[str, np.ndarray], tag: str,
             kwargs: dict[str, Any]) -> Any:
    import ross

    kwargs.setdefault("tag", tag)
    return ross.BearingElement(n=int(node), frequency=np.asarray(frequency, float), **coefficients, **kwargs)


def synchronous_kcm(coefficients: Any, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """K, C, M (2×2 each) of the reduced impedance ``Z(ω)`` of a full coefficient set
    (:class:`tpjb.coefficients.BearingCoefficients`), tangent at the whirl frequency ``omega`` > 0:
    ``K − ω² M + iωC = Z(ω)`` at ``omega`` exactly, and ``M = −½ω⁻¹ d Re Z/dω`` there, so that
    ``K − ω² M`` follows the pads' inertia to first order about ``omega``.

    ``dZ/dω`` is analytic: with ``Z'(s) = C + 2sM`` of the full set at ``s = iω``,
    ``dZ_red/ds = Z'_uu − Z'_us X − Y Z'_su + Y Z'_ss X`` (X = Z_ss⁻¹ Z_su, Y = Z_us Z_ss⁻¹).
    """
    w = float(omega)
    if not w > 0:
        raise ValueError(f"omega must be > 0 rad/s, got {omega}")
    keep = coefficients.coupled
    K, C, M = (np.asarray(A)[np.ix_(keep, keep)] for A in (coefficients.K, coefficients.C, coefficients.M))
    s = 1j * w
    Z, dZ = K + s * C + s * s * M, C + 2 * s * M
    u, p = slice(0, 2), slice(2, None)
    Zr, dZr = Z[u, u], dZ[u, u]
    if Z.shape[0] > 2:
        X = np.linalg.solve(Z[p, p], Z[p, u])
        Y = np.linalg.solve(Z[p, p].T, Z[u, p].T).T
        Zr = Zr - Z[u, p] @ X
        dZr = dZr - dZ[u, p] @ X - Y @ dZ[p, u] + Y @ dZ[p, p] @ X
    mass = -np.real(1j * dZr) / (2 * w)                 # dZ/dω = i dZ/ds
    return Zr.real + w * w * mass, Zr.imag / w, mass


def _full_sets(dataset: Any, p_inj_bar: float) -> Any:
    """The database's full coefficient sets at the pressure (:class:`tpjb.rotor.FullSetBearing`)."""
    from tpjb.rotor.sources import rotor_bearing_model

    if "K_full" not in dataset:
        raise ValueError("the database has no full coefficient sets (K_full, C_full, M_full): "
                         "the pad coordinates cannot be reduced at other frequencies")
    return rotor_bearing_model(dataset, p_inj_bar)


def to_ross_bearing(dataset: Any, node: int, p_inj_bar: float, *, added_mass: bool = False,
                    **kwargs: Any) -> Any:
    """A ROSS ``BearingElement`` with coefficients against speed (``frequency`` = speed [rad/s]).

    Parameters
    ----------
    dataset : grid database (:mod:`tpjb.database`), dims ``(speed_rpm, p_inj_bar, row, col)``.
    node : ROSS shaft node number (ROSS numbers nodes from 0).
    p_inj_bar : injection pressure [bar], one of the database's.
    added_mass : False (default): the stored synchronously reduced K, C (pad coordinates condensed
        at whirl = speed), mass terms zero. True: K, C and the added mass M of
        :func:`synchronous_kcm` at whirl = speed (the same impedance at synchronous whirl, and the
        pads' inertia to first order for modes near it; needs the full sets of the database).
    kwargs : passed to ``ross.BearingElement`` (e.g. ``tag``, ``scale_factor``); the default tag
        (:func:`ross_tag`) names the bearing file, the node and the pressure, so that bearings
        exported from one database at different nodes get different tags (ROSS requires it).

    Non-converged points are left out. K [N/m], C [N s/m], M [kg].
    """
    from tpjb.rotor.sources import at_pressure

    if not added_mass:
        sub = at_pressure(dataset, p_inj_bar)
        speeds = sub["speed_rpm"].values.astype(float)
        coefs = _matrix_kwargs(sub["K_reduced"].transpose("speed_rpm", "row", "col").values,
                               sub["C_reduced"].transpose("speed_rpm", "row", "col").values)
    else:
        full = _full_sets(dataset, p_inj_bar)
        speeds = np.asarray(full.speeds_rpm, float)
        fits = [synchronous_kcm(c, s * RPM) for c, s in zip(full.sets, speeds, strict=True)]
        coefs = _matrix_kwargs(*(np.stack([f[k] for f in fits]) for k in range(3)))
    return _element(node, speeds * RPM, coefs, ross_tag(dataset, node, p_inj_bar), kwargs)


def to_ross_bearing_at_speed(dataset: Any, node: int, p_inj_bar: float, speed_rpm: float,
                             whirl_rad_s: Sequence[float], **kwargs: Any) -> Any:
    """A ROSS ``BearingElement`` at one speed whose ``frequency`` is the whirl frequency: the pad
    coordinates reduced at each ``whirl_rad_s`` (≥ 0; 0 gives the static condensation).

    The full set at ``speed_rpm`` is the database's, interpolated linearly between its stored
    speeds at the pressure. Use the element in ROSS with the speed fixed and the frequency free:
    ``rotor.A(speed=Ω, frequency=ω)`` (a mode's eigenvalue with the coefficients at its own
    frequency, iterating ω), ``rotor.transfer_matrix(speed=Ω, frequency=ω)``. The default tag
    adds the speed to :func:`ross_tag`.
    """
    w = np.asarray(whirl_rad_s, float)
    if w.ndim != 1 or w.size < 1 or np.any(w < 0) or not np.all(np.isfinite(w)):
        raise ValueError("whirl_rad_s must be one or more finite frequencies >= 0 rad/s")
    full = _full_sets(dataset, p_inj_bar).coefficients(float(speed_rpm), 0.0, float(p_inj_bar))
    KC = [full.reduced(float(x)) for x in w]
    coefs = _matrix_kwargs(np.stack([k for k, _ in KC]), np.stack([c for _, c in KC]))
    tag = f"{ross_tag(dataset, node, p_inj_bar)} {float(speed_rpm):g} rpm"
    return _element(node, w, coefs, tag, kwargs)


# ----------------------------------------------------------------------------------------------
# rotors


def _load_ross(rotor: Any) -> Any:
    import ross

    if isinstance(rotor, (str, Path)):
        if not Path(rotor).is_file():
            raise FileNotFoundError(2, "no such file", str(rotor))
        return ross.Rotor.load(str(rotor))
    return rotor


def _as_list(values: Any, n: int) -> list[float]:
    a = np.atleast_1d(np.asarray(values, float))
    return [float(a[0])] * n if a.size == 1 else [float(x) for x in a]


def _bearing_entry(b: Any, label: str) -> dict[str, Any]:
    import ross

    if getattr(b, "n_link", None) is not None:
        raise ValueError(f"{label}: linked to node {b.n_link} (a support with its own mass) — the tpjb "
                         "rotor file supports bearings to ground only")
    freq = None if b.frequency is None else np.atleast_1d(np.asarray(b.frequency, float))
    n = 1 if freq is None else freq.size
    masses = [np.asarray(getattr(b, m, 0.0), float) for m in _MASSES]
    if any(np.any(m != 0.0) for m in masses):
        raise ValueError(f"{label}: has mass coefficients (mxx..myy) — the tpjb rotor file has none")
    entry: dict[str, Any] = {"node": int(b.n) + 1, "name": str(b.tag)}
    if isinstance(b, ross.SealElement):
        entry["kind"] = "seal"
    values = {k: _as_list(getattr(b, k), n) for k in COEFFICIENTS}
    if freq is not None and freq.size > 1:
        entry["speeds_rpm"] = [float(f / RPM) for f in freq]
        entry.update(values)
    else:
        entry.update({k: v[0] for k, v in values.items()})
    return entry


def rotor_file_from_ross(rotor: Any, *, speed_range_rpm: Sequence[float] | None = None,
                         name: str | None = None, damping_ratio: float = 1e-6) -> dict[str, Any]:
    """The data of a tpjb rotor file (docs/rotor_file.md) describing a ROSS rotor.

    Parameters
    ----------
    rotor : ``ross.Rotor``, or the path of a file written by ``ross.Rotor.save`` (.toml, .json).
    speed_range_rpm : (min, max) operating range; default the rotor's ``min_w``/``max_w``, else
        the range of its bearings' frequencies.
    name : label (default the rotor's tag).
    damping_ratio : the file's Rayleigh shaft damping ζ (ROSS's shaft elements carry none unless
        their ``alpha``/``beta`` are set; tpjb needs ζ > 0, so a negligible default).

    Shaft elements become Timoshenko elements (tpjb's Nelson element, ROSS's default one) with
    their materials, disks become rigid disks, bearing and seal elements given coefficients
    (against ``speeds_rpm`` when ROSS has them against a frequency array). Refused with a
    ValueError naming the element: tapered elements, elements without shear, rotary inertia or
    gyroscopic terms, point masses, supports linked to another node, bearing mass coefficients.
    """
    rotor = _load_ross(rotor)
    materials: dict[str, dict[str, float]] = {}
    shaft = []
    kinds = {str(e.shear_method_calc) for e in rotor.shaft_elements}
    if len(kinds) != 1 or not kinds <= {"cowper", "hutchinson"}:
        raise ValueError(f"shaft elements: shear_method_calc {sorted(kinds)} — tpjb takes one of "
                         "'cowper', 'hutchinson' for the whole shaft")
    for e in rotor.shaft_elements:
        label = f"shaft element {e.n} ({e.tag})"
        if not math.isclose(e.idl, e.idr) or not math.isclose(e.odl, e.odr):
            raise ValueError(f"{label}: tapered (idl/odl != idr/odr) — split it into uniform elements")
        if not (e.shear_effects and e.rotary_inertia and e.gyroscopic):
            raise ValueError(f"{label}: tpjb's element always has shear, rotary inertia and gyroscopic terms")
        m = e.material
        props = {"youngs_modulus_gpa": float(m.E) / GPA, "shear_modulus_gpa": float(m.G_s) / GPA,
                 "density_kg_m3": float(m.rho)}
        key = str(m.name)
        while key in materials and materials[key] != props:
            key += "_"
        materials[key] = props
        shaft.append({"node": int(e.n) + 1, "length_mm": float(e.L) / MM,
                      "outer_diameter_mm": float(e.odl) / MM, "inner_diameter_mm": float(e.idl) / MM,
                      "material": key})
    if getattr(rotor, "point_mass_elements", None):
        raise ValueError("point mass elements: not in the tpjb rotor file (use a disk without inertia)")
    disks = [{"node": int(d.n) + 1, "name": str(d.tag), "mass_kg": float(d.m),
              "polar_inertia_kg_m2": float(d.Ip), "diametral_inertia_kg_m2": float(d.Id)}
             for d in rotor.disk_elements]
    bearings = [_bearing_entry(b, f"bearing {b.tag}") for b in rotor.bearing_elements]
    data: dict[str, Any] = {"name": str(name or rotor.tag or "ross rotor"),
                            "speed_range_rpm": _speed_range(rotor, speed_range_rpm),
                            "shear_coefficient": kinds.pop(), "damping_ratio": float(damping_ratio),
                            "materials": materials, "shaft": shaft}
    if disks:
        data["disks"] = disks
    data["bearings"] = bearings
    return data


def _speed_range(rotor: Any, given: Sequence[float] | None) -> list[float]:
    if given is not None:
        lo, hi = (float(x) for x in given)
    elif rotor.min_w is not None and rotor.max_w is not None:
        lo, hi = float(rotor.min_w) / RPM, float(rotor.max_w) / RPM
    else:
        freqs = [np.asarray(b.frequency, float) for b in rotor.bearing_elements if b.frequency is not None]
        if not freqs or max(f.max() for f in freqs) <= 0:
            raise ValueError("speed_range_rpm: the ROSS rotor has no min_w/max_w and no bearing "
                             "frequencies; give the operating range")
        positive = [x for f in freqs for x in f if x > 0]
        lo, hi = min(positive) / RPM, max(positive) / RPM
    if not 0 < lo <= hi:
        raise ValueError(f"speed_range_rpm: [{lo}, {hi}] must have 0 < min <= max")
    return [float(lo), float(hi)]


def write_rotor_file(data: Mapping[str, Any], path: str | Path, source: str = "a ROSS rotor") -> None:
    """Write rotor-file data (:func:`rotor_file_from_ross`) as YAML, one line per element."""
    import yaml

    from tpjb.io.atomic import atomic_path

    def flow(x: Any) -> str:
        return yaml.safe_dump(x, default_flow_style=True, width=10_000, sort_keys=False).strip()

    lines = [f"# tpjb rotor file converted from {source} (tpjb.interop.ross; docs/rotor_file.md).",
             "# ROSS node n is node n + 1 here."]
    for key, value in data.items():
        if key in ("shaft", "disks", "bearings", "unbalance"):
            lines.append(f"{key}:")
            lines += [f"  - {flow(v)}" for v in value]
        elif key == "materials":
            lines.append("materials:")
            lines += [f"  {flow({k: v})[1:-1]}" for k, v in value.items()]
        else:
            lines.append(flow({key: value})[1:-1])
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        Path(tmp).write_text("\n".join(lines) + "\n", encoding="utf-8")


def to_ross_rotor(rotor_file: Any, *, material_prefix: str = "tpjb") -> Any:
    """A ``ross.Rotor`` from a tpjb rotor file (:func:`tpjb.config.rotor.load_rotor`'s result).

    Shaft elements (one layer per node; concentric layers are refused), disks and supports with
    given coefficients (constant, or against ``speeds_rpm``) are carried over; the Rayleigh shaft
    damping becomes ROSS's per-element ``alpha``, ``beta`` (on the shaft elements only, not the
    disks). Supports solved from a bearing file or a database are refused: export those with
    :func:`to_ross_bearing` from a database. ROSS node = tpjb node − first node.
    """
    import ross

    from tpjb.rotor import rayleigh_damping

    rot = rotor_file.rotor
    first = rot.first_node
    nodes = [la.node for la in rot.layers]
    if len(set(nodes)) != len(nodes):
        raise ValueError("concentric shaft layers: ROSS takes one section per element")
    damping = rayleigh_damping(rot, zeta=rotor_file.damping_ratio)
    mats: dict[tuple[float, float, float], Any] = {}
    shaft = []
    for la in sorted(rot.layers, key=lambda x: x.node):
        k = (la.youngs_modulus, la.shear_modulus, la.density)
        if k not in mats:
            mats[k] = ross.Material(name=f"{material_prefix}_{la.material or 'material'}_{len(mats)}",
                                    rho=la.density, E=la.youngs_modulus, G_s=la.shear_modulus)
        shaft.append(ross.ShaftElement(L=la.length, idl=la.inner_diameter, odl=la.outer_diameter,
                                       material=mats[k], n=la.node - first,
                                       shear_method_calc=rot.shear_coefficient,
                                       alpha=damping.alpha, beta=damping.beta))
    disks = [ross.DiskElement(n=d.node - first, m=d.mass, Id=d.diametral_inertia, Ip=d.polar_inertia,
                              tag=d.name or None) for d in rot.disks]
    bearings = []
    for i, b in enumerate(rotor_file.bearings):
        if b.K is None:
            raise ValueError(f"bearings[{i}] ({b.name}): solved from a file or a database — export it "
                             "with tpjb.interop.ross.to_ross_bearing from a database instead")
        K, C = np.asarray(b.K, float), np.asarray(b.C, float)
        freq = None if b.speeds_rpm is None else np.asarray(b.speeds_rpm, float) * RPM
        if freq is None:
            K, C = K[None], C[None]
        coefs = _matrix_kwargs(K, C)
        if freq is None:
            coefs = {k: float(v[0]) for k, v in coefs.items()}
        cls = ross.SealElement if b.kind == "seal" else ross.BearingElement
        bearings.append(cls(n=b.node - first, frequency=freq, tag=b.name or f"support {i}", **coefs))
    lo, hi = (x * RPM for x in rotor_file.speed_range_rpm)
    return ross.Rotor(shaft, disks, bearings, min_w=lo, max_w=hi, tag=rotor_file.name or None)
