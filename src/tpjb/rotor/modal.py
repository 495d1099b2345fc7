"""Damped modes, Campbell diagram with mode tracking, stability map, API 617 Level-I map (PHYSICS.md §7.3).

Eigenproblem in first-order form, ``A z = λ B z`` with ``A = [[0, I], [−K, −(C + ΩG)]]``,
``B = [[I, 0], [0, M]]``; reduced to a standard problem when M is invertible, generalised
otherwise (massless pads; infinite eigenvalues dropped). For ``λ = σ + iω_d`` (ω_d > 0):
damping ratio ``ζ = −σ/|λ|``, log decrement ``δ = −2πσ/ω_d``.

Modes kept: ω_d > 0 (overdamped real roots have no frequency and are dropped) and at least
``min_rotor_fraction`` of the modal kinetic-energy norm ``vᴴ M v`` in the rotor coordinates (pad-
dominated modes are filtered). Whirl at a node with complex amplitudes (X, Y): forward if
``|X + iY| > |X − iY|`` (CCW rotation); a mode is forward when ``Σ_nodes |X + iY|² > Σ |X − iY|²``.

Mode tracking across speeds: the candidates at each speed are matched to the previous speed's
tracked modes by the modal assurance criterion (MAC) of the rotor shapes, with a frequency penalty,
solved as an assignment problem (``scipy.optimize.linear_sum_assignment``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.optimize import linear_sum_assignment

from tpjb.coefficients import BearingCoefficients
from tpjb.rotor.bearings import two_by_two
from tpjb.rotor.system import RPM, RotorSystem, SystemMatrices


@dataclass(frozen=True)
class Modes:
    """Damped modes at one speed, ascending damped frequency.

    Attributes
    ----------
    speed_rpm : spin speed
    eigenvalues : λ [1/s]
    frequencies_hz : ω_d / 2π
    damping_ratios : ζ [-]
    log_decrements : δ [-]
    whirl : "forward" or "backward" per mode
    forward_fraction : Σ|X+iY|² / Σ(|X+iY|² + |X−iY|²) per mode [-]
    shapes : (n_modes, rotor.n_dofs) complex rotor mode shapes (unit norm)
    rotor_fraction : share of the kinetic-energy norm in rotor coordinates
    """

    speed_rpm: float
    eigenvalues: np.ndarray
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    log_decrements: np.ndarray
    whirl: tuple[str, ...]
    forward_fraction: np.ndarray
    shapes: np.ndarray
    rotor_fraction: np.ndarray

    def __len__(self) -> int:
        return len(self.eigenvalues)


def eigen(sm: SystemMatrices) -> tuple[np.ndarray, np.ndarray]:
    """All finite eigenvalues and displacement eigenvectors (columns) of the system at its speed."""
    n = sm.M.shape[0]
    Ct = sm.C + sm.omega * sm.G
    try:
        cho = sla.cho_factor(sm.M)
        MinvK = sla.cho_solve(cho, sm.K)
        MinvC = sla.cho_solve(cho, Ct)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-MinvK, -MinvC]])
        lam, Z = sla.eig(A, check_finite=False, overwrite_a=True)
    except np.linalg.LinAlgError:
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-sm.K, -Ct]])
        B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), sm.M]])
        lam, Z = sla.eig(A, B, check_finite=False)
        ok = np.isfinite(lam)
        lam, Z = lam[ok], Z[:, ok]
    return lam, Z[:n]


def eigen_nearest(sm: SystemMatrices, k: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` eigenvalues of smallest modulus |λ| and their displacement eigenvectors (ARPACK).

    Shift-invert at σ = 0 of the pencil ``A z = λ B z``: ``(A⁻¹B) z = z/λ``, applied with one LU
    factorisation of K per speed (``A⁻¹B v = [−K⁻¹(M v₂ + (C + ΩG) v₁); v₁]``), so it works for a
    singular M. Needs a non-singular K (the rotor on its bearings).
    """
    from scipy.sparse.linalg import LinearOperator, eigs

    n = sm.M.shape[0]
    Ct = sm.C + sm.omega * sm.G
    lu = sla.lu_factor(sm.K, check_finite=False)

    def op(v: np.ndarray) -> np.ndarray:
        v = np.asarray(v).ravel()
        v1, v2 = v[:n], v[n:]
        z1 = -sla.lu_solve(lu, sm.M @ v2 + Ct @ v1, check_finite=False)
        return np.concatenate([z1, v1])

    k = min(int(k), 2 * n - 2)
    mu, Z = eigs(LinearOperator((2 * n, 2 * n), matvec=op, dtype=float), k=k, which="LM",
                 v0=np.ones(2 * n), tol=1e-13)
    ok = np.abs(mu) > 0
    return 1.0 / mu[ok], Z[:n, ok]


def damped_modes(sm: SystemMatrices, n_modes: int | None = 8, min_rotor_fraction: float = 0.5,
                 min_frequency_hz: float = 1e-3, max_frequency_hz: float | None = None,
                 method: str = "dense") -> Modes:
    """Rotor modes of the assembled system at its speed (see module docstring).

    Parameters
    ----------
    sm : assembled system
    n_modes : keep at most this many (lowest damped frequency first); None: all
    min_rotor_fraction : drop modes with less of their kinetic-energy norm in the rotor
    min_frequency_hz, max_frequency_hz : band of damped frequencies kept [Hz]
    method : ``"dense"`` (all eigenvalues, LAPACK) or ``"arpack"`` (:func:`eigen_nearest`: the
        eigenvalues of smallest |λ|, as many as needed for ``n_modes`` rotor modes; fast for big
        models; a very heavily damped mode whose |λ| exceeds that of the n-th mode kept can be
        missed where the dense method would list it by its lower damped frequency)
    """
    if method == "arpack" and n_modes is not None:
        k = 2 * n_modes + 12
        while True:
            lam, V = eigen_nearest(sm, k)
            found = np.count_nonzero(lam.imag > 2 * np.pi * min_frequency_hz)
            if found >= n_modes + 4 or k >= 2 * sm.M.shape[0] - 2:
                break
            k *= 2
    elif method in ("dense", "arpack"):
        lam, V = eigen(sm)
    else:
        raise ValueError(f"method must be 'dense' or 'arpack', got {method!r}")
    keep = lam.imag > 2 * np.pi * min_frequency_hz
    if max_frequency_hz is not None:
        keep &= lam.imag <= 2 * np.pi * max_frequency_hz
    lam, V = lam[keep], V[:, keep]
    nr = sm.n_rotor
    Mr = sm.M[:nr, :nr]
    e_tot = np.sum(V.conj() * (sm.M @ V), axis=0).real
    e_rot = np.sum(V[:nr].conj() * (Mr @ V[:nr]), axis=0).real
    frac = e_rot / e_tot
    keep = frac >= min_rotor_fraction
    lam, V, frac = lam[keep], V[:, keep], frac[keep]
    order = np.argsort(lam.imag)
    if n_modes is not None:
        order = order[:n_modes]
    lam, V, frac = lam[order], V[:, order], frac[order]
    shapes = sm.rotor_shape(V).T                       # (m, n_dofs)
    shapes = shapes / np.linalg.norm(shapes, axis=1, keepdims=True)
    X, Y = shapes[:, 0::4], shapes[:, 1::4]
    fw = np.sum(np.abs(X + 1j * Y) ** 2, axis=1)
    bw = np.sum(np.abs(X - 1j * Y) ** 2, axis=1)
    ffrac = fw / (fw + bw)
    sigma, wd = lam.real, lam.imag
    return Modes(speed_rpm=sm.speed_rpm, eigenvalues=lam, frequencies_hz=wd / (2 * np.pi),
                 damping_ratios=-sigma / np.abs(lam), log_decrements=-2 * np.pi * sigma / wd,
                 whirl=tuple("forward" if f > 0.5 else "backward" for f in ffrac),
                 forward_fraction=ffrac, shapes=shapes, rotor_fraction=frac)


@dataclass(frozen=True)
class Campbell:
    """Tracked modes against speed.

    Attributes
    ----------
    speeds_rpm : (s,)
    frequencies_hz, log_decrements, damping_ratios, forward_fraction : (s, m), column j = mode j
        tracked from the first speed (where modes are in ascending order)
    whirl : (s, m) "forward"/"backward"
    per_speed : the untracked :class:`Modes` at each speed (ascending frequency)
    """

    speeds_rpm: np.ndarray
    frequencies_hz: np.ndarray
    log_decrements: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    whirl: np.ndarray
    per_speed: tuple[Modes, ...]

    def critical_speeds_rpm(self, forward_only: bool = True) -> list[tuple[int, float]]:
        """(mode, speed) where a tracked branch crosses the 1× line f = N/60 (linear interpolation)."""
        out = []
        d = self.frequencies_hz * 60.0 - self.speeds_rpm[:, None]
        for j in range(d.shape[1]):
            for k in range(len(self.speeds_rpm) - 1):
                if d[k, j] > 0 >= d[k + 1, j]:
                    if forward_only and self.forward_fraction[k:k + 2, j].mean() <= 0.5:
                        continue
                    t = d[k, j] / (d[k, j] - d[k + 1, j])
                    out.append((j, float(self.speeds_rpm[k] + t * (self.speeds_rpm[k + 1]
                                                                  - self.speeds_rpm[k]))))
        return sorted(out, key=lambda p: p[1])


def track(modes: Sequence[Modes], n_modes: int, frequency_weight: float = 1.0) -> Campbell:
    """Follow modes from speed to speed (MAC + relative frequency distance assignment)."""
    s = len(modes)
    m = min(n_modes, min(len(md) for md in modes))
    F, D, Z, W = (np.full((s, m), np.nan) for _ in range(4))
    whirl = np.empty((s, m), dtype=object)
    prev_idx = np.arange(m)
    for k, md in enumerate(modes):
        if k == 0:
            idx = prev_idx
        else:
            a = modes[k - 1].shapes[prev_idx]              # (m, n)
            b = md.shapes                                  # (c, n)
            mac = np.abs(a.conj() @ b.T) ** 2               # unit-norm shapes
            fa = modes[k - 1].frequencies_hz[prev_idx][:, None]
            fb = md.frequencies_hz[None, :]
            cost = (1 - mac) + frequency_weight * np.abs(fb - fa) / np.maximum(fa, fb)
            _, cols = linear_sum_assignment(cost)
            idx = cols
        F[k], D[k], Z[k] = md.frequencies_hz[idx], md.log_decrements[idx], md.damping_ratios[idx]
        W[k] = md.forward_fraction[idx]
        whirl[k] = [md.whirl[i] for i in idx]
        prev_idx = idx
    return Campbell(speeds_rpm=np.array([md.speed_rpm for md in modes]), frequencies_hz=F,
                    log_decrements=D, damping_ratios=Z, forward_fraction=W, whirl=whirl,
                    per_speed=tuple(modes))


def campbell(system: RotorSystem, speeds_rpm: Sequence[float], p_inj_bar: float = 0.0,
             n_modes: int = 8, *, reduced: bool = False, spare: int = 4,
             extra: Sequence[tuple[int, BearingCoefficients]] = (), method: str = "dense") -> Campbell:
    """Campbell diagram: damped modes at each speed with the bearings evaluated there.

    ``spare`` extra candidate modes per speed let the tracker follow modes that change order.
    ``method`` as in :func:`damped_modes`.
    With ``reduced=True`` the bearings are condensed synchronously (ω = Ω); PHYSICS.md §6.3
    warns this is approximate for non-synchronous modes.
    """
    modes = [damped_modes(system.matrices(sp, p_inj_bar, reduced=reduced, extra=extra),
                          n_modes + spare, method=method) for sp in speeds_rpm]
    return track(modes, n_modes)


def crossing(x: np.ndarray, y: np.ndarray, level: float = 0.0) -> float | None:
    """First x where y falls through ``level`` (linear interpolation); None if it never does."""
    x, y = np.asarray(x, float), np.asarray(y, float) - level
    if y[0] <= 0:
        return float(x[0])
    for k in range(len(x) - 1):
        if y[k] > 0 >= y[k + 1]:
            return float(x[k] + y[k] / (y[k] - y[k + 1]) * (x[k + 1] - x[k]))
    return None


@dataclass(frozen=True)
class StabilityMap:
    """Least log decrement against speed for each injection pressure.

    Attributes
    ----------
    speeds_rpm : (s,)
    p_inj_bar : (p,)
    least_log_decrement : (p, s) smallest δ among the rotor modes
    least_mode_hz : (p, s) damped frequency of that mode
    onset_speed_rpm : (p,) first speed where δ ≤ 0 (nan if stable over the range)
    """

    speeds_rpm: np.ndarray
    p_inj_bar: np.ndarray
    least_log_decrement: np.ndarray
    least_mode_hz: np.ndarray
    onset_speed_rpm: np.ndarray


def stability_map(system: RotorSystem, speeds_rpm: Sequence[float], p_inj_bar: Sequence[float] = (0.0,),
                  n_modes: int | None = 8, reduced: bool = False,
                  max_frequency_hz: float | None = None) -> StabilityMap:
    """Stability map (PHYSICS.md §7.3): least log decrement vs speed, onset speed per pressure.

    The least log decrement is taken over the rotor modes kept by :func:`damped_modes`: the
    ``n_modes`` lowest and/or those below ``max_frequency_hz``. A frequency ceiling (e.g. twice
    the maximum continuous speed) gives a set of modes that does not change with speed; a mode
    count alone may let a lightly damped high mode drop out where low modes crowd in.
    """
    sp = np.asarray(speeds_rpm, float)
    P = np.asarray(p_inj_bar, float)
    least = np.zeros((P.size, sp.size))
    f = np.zeros_like(least)
    for a, p in enumerate(P):
        for k, s in enumerate(sp):
            md = damped_modes(system.matrices(s, p, reduced=reduced), n_modes,
                              max_frequency_hz=max_frequency_hz)
            j = int(np.argmin(md.log_decrements))
            least[a, k], f[a, k] = md.log_decrements[j], md.frequencies_hz[j]
    onset = np.array([np.nan if (c := crossing(sp, least[a])) is None else c for a in range(P.size)])
    return StabilityMap(speeds_rpm=sp, p_inj_bar=P, least_log_decrement=least, least_mode_hz=f,
                        onset_speed_rpm=onset)


def cross_coupling(q_n_m: float) -> BearingCoefficients:
    """Destabilising cross-coupled stiffness Q for CCW rotation: ``kxy = +Q``, ``kyx = −Q`` [N/m].

    The force ``(−Q y, +Q x)`` does positive work on forward circular whirl.
    """
    return two_by_two(np.array([[0.0, q_n_m], [-q_n_m, 0.0]]), np.zeros((2, 2)))


def _first_forward(md: Modes) -> int:
    fw = np.flatnonzero(np.array(md.whirl) == "forward")
    return int(fw[0]) if fw.size else int(np.argmin(md.log_decrements))


@dataclass(frozen=True)
class LevelOneMap:
    """API 617 Level-I style map: log decrement of the first forward mode against applied Q.

    Attributes
    ----------
    speed_rpm : speed of the analysis (normally the maximum continuous speed)
    node : where Q is applied
    q_n_m : (k,) applied cross-coupled stiffness [N/m]
    log_decrement : (k,) log decrement of the first forward mode
    frequency_hz : (k,) its damped frequency
    q0_n_m : Q at which δ = 0 (nan if not reached)
    """

    speed_rpm: float
    node: int
    q_n_m: np.ndarray
    log_decrement: np.ndarray
    frequency_hz: np.ndarray
    q0_n_m: float


def level_one(system: RotorSystem, speed_rpm: float, node: int, q_n_m: Sequence[float],
              p_inj_bar: float = 0.0, n_modes: int = 8, reduced: bool = False,
              select: Callable[[Modes], int] | None = None) -> LevelOneMap:
    """δ of the first forward mode against a cross-coupled stiffness at ``node`` (ROSS ``run_level1``)."""
    q = np.asarray(q_n_m, float)
    coefs = system.coefficients(speed_rpm, p_inj_bar)
    pick = select or _first_forward
    d, f = np.zeros(q.size), np.zeros(q.size)
    for k, qq in enumerate(q):
        md = damped_modes(system.matrices(speed_rpm, p_inj_bar, reduced=reduced, coefficients=coefs,
                                          extra=[(node, cross_coupling(qq))]), n_modes)
        j = pick(md)
        d[k], f[k] = md.log_decrements[j], md.frequencies_hz[j]
    q0 = crossing(q, d)
    return LevelOneMap(speed_rpm=float(speed_rpm), node=int(node), q_n_m=q, log_decrement=d,
                       frequency_hz=f, q0_n_m=np.nan if q0 is None else q0)


__all__ = ["Modes", "Campbell", "StabilityMap", "LevelOneMap", "eigen", "damped_modes", "track",
           "campbell", "stability_map", "level_one", "cross_coupling", "crossing", "RPM", "eigen_nearest"]
