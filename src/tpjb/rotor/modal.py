"""Damped modes, Campbell diagram with mode tracking, stability map, API 617 Level-I map (docs/rotor.md).

Eigenproblem in first-order form, ``A z = λ B z`` with ``A = [[0, I], [−K, −(C + ΩG)]]``,
``B = [[I, 0], [0, M]]``; reduced to a standard problem when M is invertible, generalised
otherwise (massless pads; infinite eigenvalues dropped). For ``λ = σ + iω_d`` (ω_d > 0):
damping ratio ``ζ = −σ/|λ|``, log decrement ``δ = −2πσ/ω_d``.

Modes kept: ω_d > 0 (overdamped real roots have no frequency and are dropped) and at least
``min_rotor_fraction`` of the modal kinetic-energy norm ``vᴴ M v`` in the rotor coordinates (pad-
dominated modes are filtered). Whirl at a node with complex amplitudes (X, Y): the forward
(CCW) part is ``X + iY``, the backward part ``X − iY``; a mode's forward fraction is
``Σ_nodes |X + iY|² / Σ (|X + iY|² + |X − iY|²)``, and its whirl is ``forward`` above
``0.5 + WHIRL_BAND``, ``backward`` below ``0.5 − WHIRL_BAND`` and ``mixed`` in between (nearly
straight-line orbits, e.g. the two members of a pair split by anisotropic bearings).

Order of the modes: ascending damped frequency, except within a cluster of near-degenerate modes
(damped frequencies within ``PAIR_RTOL`` of each other, chained), which is ordered by descending
forward fraction, so that which member of a pair comes first does not depend on round-off. An
exactly degenerate eigenvalue (|Δλ| ≤ ``DEGENERATE_RTOL`` |λ|, e.g. an isotropic rotor at rest) has
no unique eigenvectors; its eigenspace is rotated onto the combinations of extreme forward
fraction (circular forward and backward orbits where they exist). Truncation to ``n_modes`` keeps
a cluster whole.

Mode tracking across speeds: the candidates at each speed are matched to the previous speed's
tracked modes by the modal assurance criterion (MAC) of the rotor shapes, with a frequency penalty,
solved as an assignment problem (``scipy.optimize.linear_sum_assignment``). The two members of a
pair have orthogonal shapes (MAC 0 between circular forward and backward orbits, and between the
two straight-line orbits of a split pair), so both keep their own branch.

Critical speeds: where a tracked branch crosses the 1× line; backward branches are left out,
forward and mixed ones kept (a mixed mode is excited by unbalance through its forward part).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.sparse.linalg import ArpackError

from tpjb.coefficients import BearingCoefficients
from tpjb.rotor.bearings import two_by_two
from tpjb.rotor.system import RPM, RotorSystem, SystemMatrices

#: Half-width of the band of forward fractions around 0.5 classified as ``mixed`` whirl.
WHIRL_BAND = 0.05
#: Relative spread of damped frequencies within which modes form a near-degenerate cluster.
PAIR_RTOL = 1e-3
#: Relative distance of eigenvalues below which they are taken as one degenerate eigenvalue (the
#: round-off of the low eigenvalues of a stiff model with light masses reaches ~1e-6).
DEGENERATE_RTOL = 1e-5
#: Damping ratio above which a 1× crossing is not a critical speed in the API 617 sense: its
#: amplification factor 1/(2ζ) is below 2.5 (critically damped).
API_MAX_DAMPING_RATIO = 0.2
#: First-order size (2 × coordinates) from which :func:`damped_modes` (``method="auto"``) solves for
#: the eigenvalues of smallest |λ| (ARPACK) instead of all of them (LAPACK); below it dense is faster.
NEAREST_FROM = 160
#: Radius of the disc of eigenvalues ARPACK must fill, in units of the highest damped frequency kept.
COMPLETE_RADIUS = 2.5
#: Smallest pivot of the LU of K, relative to the largest, below which K counts as singular.
SINGULAR_RTOL = 1e-13


def whirl_of(forward_fraction: float) -> str:
    """``forward``, ``backward`` or ``mixed`` for a forward fraction (see the module docstring)."""
    if forward_fraction > 0.5 + WHIRL_BAND:
        return "forward"
    if forward_fraction < 0.5 - WHIRL_BAND:
        return "backward"
    return "mixed"


@dataclass(frozen=True)
class Modes:
    """Damped modes at one speed, ascending damped frequency (a near-degenerate cluster forward first).

    Attributes
    ----------
    speed_rpm : spin speed
    eigenvalues : λ [1/s]
    frequencies_hz : ω_d / 2π
    damping_ratios : ζ [-]
    log_decrements : δ [-]
    whirl : "forward", "backward" or "mixed" per mode (:func:`whirl_of`)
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
    singular M. Needs a non-singular K (the rotor on its bearings): ``LinAlgError`` otherwise.
    """
    from scipy.sparse.linalg import LinearOperator, eigs

    n = sm.M.shape[0]
    Ct = sm.C + sm.omega * sm.G
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sla.LinAlgWarning)     # singular K: told below
        lu = sla.lu_factor(sm.K, check_finite=False)
    pivots = np.abs(np.diag(lu[0]))
    if not pivots.min() > SINGULAR_RTOL * pivots.max():
        raise np.linalg.LinAlgError("K is singular (a free rotor?): no shift-invert at 0")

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
                 method: str = "auto") -> Modes:
    """Rotor modes of the assembled system at its speed (see module docstring).

    Parameters
    ----------
    sm : assembled system
    n_modes : keep this many (lowest damped frequency first), and the partner of a near-degenerate
        pair the limit would split (so one more); None: all
    min_rotor_fraction : drop modes with less of their kinetic-energy norm in the rotor
    min_frequency_hz, max_frequency_hz : band of damped frequencies kept [Hz]
    method : ``"dense"`` (all eigenvalues, LAPACK), ``"arpack"`` (:func:`eigen_nearest`: the
        eigenvalues of smallest |λ|, as many as the modes kept need, see below) or ``"auto"``
        (ARPACK for a first-order size of :data:`NEAREST_FROM` or more when ``n_modes`` or
        ``max_frequency_hz`` bounds the modes kept, else dense). ARPACK finds every eigenvalue
        inside a disc |λ| ≤ R, R grown until it is :data:`COMPLETE_RADIUS` times the highest damped
        frequency kept: the modes kept are the dense method's unless one with a lower damped
        frequency is damped beyond ζ = √(1 − 1/COMPLETE_RADIUS²) ≈ 0.92 (outside the disc).
    """
    if method not in ("auto", "dense", "arpack"):
        raise ValueError(f"method must be 'auto', 'dense' or 'arpack', got {method!r}")
    bounded = n_modes is not None or max_frequency_hz is not None
    if method == "auto":
        method = "arpack" if bounded and 2 * sm.M.shape[0] >= NEAREST_FROM else "dense"
    if method == "arpack" and bounded:
        return _nearest_modes(sm, n_modes, min_rotor_fraction, min_frequency_hz, max_frequency_hz)
    lam, V = eigen(sm)
    return modes_from_eigen(sm, *_band(lam, V, min_frequency_hz, max_frequency_hz), n_modes,
                            min_rotor_fraction)


def _band(lam: np.ndarray, V: np.ndarray, min_frequency_hz: float,
          max_frequency_hz: float | None) -> tuple[np.ndarray, np.ndarray]:
    """The eigenpairs with damped frequencies in the band (min, max] [Hz]."""
    keep = lam.imag > 2 * np.pi * min_frequency_hz
    if max_frequency_hz is not None:
        keep &= lam.imag <= 2 * np.pi * max_frequency_hz
    return lam[keep], V[:, keep]


def _nearest_modes(sm: SystemMatrices, n_modes: int | None, min_rotor_fraction: float,
                   min_frequency_hz: float, max_frequency_hz: float | None) -> Modes:
    """:func:`damped_modes` by :func:`nearest_modes` on :func:`eigen_nearest`, :func:`eigen` the
    fallback."""
    return nearest_modes(sm, lambda k: eigen_nearest(sm, k), lambda: eigen(sm), 2 * sm.M.shape[0],
                         n_modes, min_rotor_fraction, min_frequency_hz, max_frequency_hz)


def nearest_modes(sm: SystemMatrices, nearest: Callable[[int], tuple[np.ndarray, np.ndarray]],
                  dense: Callable[[], tuple[np.ndarray, np.ndarray]], size: int, n_modes: int | None,
                  min_rotor_fraction: float = 0.5, min_frequency_hz: float = 1e-3,
                  max_frequency_hz: float | None = None) -> Modes:
    """:func:`modes_from_eigen` of the ``k`` eigenvalues of smallest |λ| (``nearest(k)``: eigenvalues
    and displacement vectors), ``k`` doubled until they fill a disc of :data:`COMPLETE_RADIUS` times
    the highest damped frequency kept; ``dense()`` (all of them) when ``k`` nears the problem's
    ``size`` or ``nearest`` fails (``LinAlgError``, ``ArpackError``)."""
    k = 4 * (n_modes or 8) + 12
    w_max = np.inf if max_frequency_hz is None else 2 * np.pi * max_frequency_hz
    while k < size - 2:
        try:
            lam, V = nearest(k)
        except (np.linalg.LinAlgError, ArpackError):
            break
        md = modes_from_eigen(sm, *_band(lam, V, min_frequency_hz, max_frequency_hz), n_modes,
                              min_rotor_fraction)
        full = n_modes is not None and len(md) >= n_modes
        top = min(float(md.eigenvalues.imag.max()), w_max) if full else w_max
        if np.abs(lam).max() >= COMPLETE_RADIUS * top:
            return md
        k *= 2
    lam, V = dense()
    return modes_from_eigen(sm, *_band(lam, V, min_frequency_hz, max_frequency_hz), n_modes,
                            min_rotor_fraction)


def truncate(md: Modes, n_modes: int) -> Modes:
    """The first ``n_modes`` of ``md`` without splitting a near-degenerate cluster: the modes
    :func:`damped_modes` keeps with ``n_modes`` when ``md`` came from it with more."""
    k = _whole_clusters(np.sort(md.frequencies_hz), n_modes)
    return Modes(speed_rpm=md.speed_rpm, eigenvalues=md.eigenvalues[:k],
                 frequencies_hz=md.frequencies_hz[:k], damping_ratios=md.damping_ratios[:k],
                 log_decrements=md.log_decrements[:k], whirl=md.whirl[:k],
                 forward_fraction=md.forward_fraction[:k], shapes=md.shapes[:k],
                 rotor_fraction=md.rotor_fraction[:k])


def modes_from_eigen(sm: SystemMatrices, lam: np.ndarray, V: np.ndarray, n_modes: int | None = 8,
                     min_rotor_fraction: float = 0.5) -> Modes:
    """:class:`Modes` from eigenvalues ``lam`` (k,) and their displacement vectors ``V`` (n, k) of
    ``sm`` (e.g. the displacement part of a closed-loop state vector): filtered by the rotor's share
    of the kinetic-energy norm, ordered, pairs kept whole and whirl classified as in
    :func:`damped_modes`."""
    nr = sm.n_rotor
    e_tot = np.sum(V.conj() * (sm.M @ V), axis=0).real
    e_rot = np.sum(V[:nr].conj() * (sm.M[:nr, :nr] @ V[:nr]), axis=0).real
    frac = e_rot / np.where(e_tot > 0, e_tot, 1.0)
    keep = (frac >= min_rotor_fraction) & (e_tot > 0)
    lam, V, frac = lam[keep], V[:, keep], frac[keep]
    order = np.argsort(lam.imag, kind="stable")
    lam, V, frac = lam[order], V[:, order], frac[order]
    lam, V = _canonical_degenerate(sm, lam, V)
    ffrac = forward_fraction(sm.rotor_shape(V).T)
    order = _pair_order(lam.imag, ffrac)
    if n_modes is not None:
        order = order[:_whole_clusters(lam.imag[order], n_modes)]
    lam, V, frac, ffrac = lam[order], V[:, order], frac[order], ffrac[order]
    shapes = sm.rotor_shape(V).T                       # (m, n_dofs)
    shapes = shapes / np.linalg.norm(shapes, axis=1, keepdims=True)
    sigma, wd = lam.real, lam.imag
    return Modes(speed_rpm=sm.speed_rpm, eigenvalues=lam, frequencies_hz=wd / (2 * np.pi),
                 damping_ratios=-sigma / np.abs(lam), log_decrements=-2 * np.pi * sigma / wd,
                 whirl=tuple(whirl_of(f) for f in ffrac), forward_fraction=ffrac, shapes=shapes,
                 rotor_fraction=frac)


def forward_fraction(shapes: np.ndarray) -> np.ndarray:
    """Forward fraction of rotor shapes (rows; DOFs x, y, θx, θy per node) [-]."""
    X, Y = shapes[:, 0::4], shapes[:, 1::4]
    fw = np.sum(np.abs(X + 1j * Y) ** 2, axis=1)
    bw = np.sum(np.abs(X - 1j * Y) ** 2, axis=1)
    return fw / np.maximum(fw + bw, np.finfo(float).tiny)


def _clusters(wd: np.ndarray) -> list[np.ndarray]:
    """Index groups of ascending frequencies ``wd`` chained by relative gaps ≤ PAIR_RTOL."""
    if wd.size == 0:
        return []
    cut = np.flatnonzero(np.diff(wd) > PAIR_RTOL * np.abs(wd[1:])) + 1
    return np.split(np.arange(wd.size), cut)


def _pair_order(wd: np.ndarray, ffrac: np.ndarray) -> np.ndarray:
    """Order of modes sorted by frequency ``wd``: clusters by frequency, forward first within."""
    return np.concatenate([g[np.argsort(-ffrac[g], kind="stable")] for g in _clusters(wd)] or
                          [np.zeros(0, int)]).astype(int)


def _whole_clusters(wd_ordered: np.ndarray, n: int) -> int:
    """How many of the ordered modes to keep for at least ``n`` without splitting a cluster."""
    kept = 0
    for g in _clusters(np.sort(wd_ordered)):
        if kept >= n:
            break
        kept += g.size
    return min(kept, wd_ordered.size) if n > 0 else 0


def _canonical_degenerate(sm: SystemMatrices, lam: np.ndarray,
                          V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotate the eigenvectors of each degenerate eigenvalue onto extreme forward fractions.

    ``lam`` ascending in imaginary part. Within a group of eigenvalues equal to
    ``DEGENERATE_RTOL``, any combination of the eigenvectors is one; the combinations that make the
    forward fraction stationary solve the Hermitian pencil ``F c = μ (F + B) c`` with F, B the
    forward and backward energy matrices of the rotor shapes. Their eigenvalue is the group's mean.
    """
    lam, V = lam.copy(), V.copy()
    k = 0
    while k < lam.size:
        j = k + 1
        while j < lam.size and abs(lam[j] - lam[k]) <= DEGENERATE_RTOL * abs(lam[k]):
            j += 1
        if j - k > 1:
            S = sm.rotor_shape(V[:, k:j])                    # (n_dofs, g)
            P, Q = S[0::4] + 1j * S[1::4], S[0::4] - 1j * S[1::4]
            F, B = P.conj().T @ P, Q.conj().T @ Q
            try:
                _, C = sla.eigh(F, F + B)
            except np.linalg.LinAlgError:                   # no translation in the group
                k = j
                continue
            V[:, k:j] = V[:, k:j] @ C[:, ::-1]
            lam[k:j] = lam[k:j].mean()
        k = j
    return lam, V


@dataclass(frozen=True)
class Critical:
    """One crossing of a tracked branch with the 1× line.

    Attributes
    ----------
    mode : tracked branch (column of :class:`Campbell`)
    speed_rpm : crossing speed (linear interpolation) [rpm]
    forward_fraction, log_decrement, damping_ratio : interpolated at the crossing [-]
    whirl : :func:`whirl_of` the forward fraction
    """

    mode: int
    speed_rpm: float
    forward_fraction: float
    log_decrement: float
    damping_ratio: float
    whirl: str


@dataclass(frozen=True)
class Campbell:
    """Tracked modes against speed.

    Attributes
    ----------
    speeds_rpm : (s,)
    frequencies_hz, log_decrements, damping_ratios, forward_fraction : (s, m), column j = mode j
        tracked from the first speed (where modes are in the order of :func:`damped_modes`)
    whirl : (s, m) "forward"/"backward"/"mixed"
    per_speed : the untracked :class:`Modes` at each speed
    """

    speeds_rpm: np.ndarray
    frequencies_hz: np.ndarray
    log_decrements: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    whirl: np.ndarray
    per_speed: tuple[Modes, ...]

    def criticals(self) -> list[Critical]:
        """Every crossing of a tracked branch with the 1× line f = N/60, ascending speed."""
        out = []
        d = self.frequencies_hz * 60.0 - self.speeds_rpm[:, None]
        for j in range(d.shape[1]):
            for k in range(len(self.speeds_rpm) - 1):
                if d[k, j] > 0 >= d[k + 1, j]:
                    t = d[k, j] / (d[k, j] - d[k + 1, j])
                    s0, s1 = self.speeds_rpm[k:k + 2]
                    ff0, ff1 = self.forward_fraction[k:k + 2, j]
                    d0, d1 = self.log_decrements[k:k + 2, j]
                    z0, z1 = self.damping_ratios[k:k + 2, j]
                    ff = float(ff0 + t * (ff1 - ff0))
                    out.append(Critical(j, float(s0 + t * (s1 - s0)), ff, float(d0 + t * (d1 - d0)),
                                        float(z0 + t * (z1 - z0)), whirl_of(ff)))
        return sorted(out, key=lambda c: c.speed_rpm)

    def critical_speeds_rpm(self, forward_only: bool = True,
                            max_damping_ratio: float | None = None) -> list[tuple[int, float]]:
        """(mode, speed) of the 1× crossings; ``forward_only`` leaves out backward whirl (forward
        and mixed crossings are critical speeds: unbalance excites a mixed mode);
        ``max_damping_ratio`` (e.g. :data:`API_MAX_DAMPING_RATIO`) leaves out critically damped
        crossings."""
        return [(c.mode, c.speed_rpm) for c in self.criticals()
                if not (forward_only and c.whirl == "backward")
                and (max_damping_ratio is None or c.damping_ratio <= max_damping_ratio)]


def track(modes: Sequence[Modes], n_modes: int, frequency_weight: float = 1.0) -> Campbell:
    """Follow modes from speed to speed by shape (MAC) with a relative-frequency penalty.

    The cost of continuing branch i with candidate j is ``(1 − MAC_ij) + w |Δf|/f``, minimised
    over all branches at once (assignment problem), so both members of a pair keep their branch:
    their shapes are orthogonal to each other. The branches are the first speed's first
    ``n_modes`` modes (a near-degenerate cluster is not split: one more branch if needed).
    """
    s = len(modes)
    m = min(_whole_clusters(np.sort(modes[0].frequencies_hz), n_modes), min(len(md) for md in modes))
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
            from scipy.optimize import linear_sum_assignment  # lazy: start-up time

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
             extra: Sequence[tuple[int, BearingCoefficients]] = (), method: str = "auto") -> Campbell:
    """Campbell diagram: damped modes at each speed with the bearings evaluated there.

    ``spare`` extra candidate modes per speed let the tracker follow modes that change order.
    ``method`` as in :func:`damped_modes`.
    With ``reduced=True`` the bearings are condensed synchronously (ω = Ω); docs/theory/coefficients.md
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
    """Stability map (docs/rotor.md): least log decrement vs speed, onset speed per pressure.

    The least log decrement is taken over the rotor modes kept by :func:`damped_modes`: the
    ``n_modes`` lowest and/or those below ``max_frequency_hz``. A frequency ceiling (e.g. twice
    the maximum continuous speed) gives a set of modes that does not change with speed; a mode
    count alone may let a lightly damped high mode drop out where low modes crowd in.
    """
    sp = np.asarray(speeds_rpm, float)
    P = np.asarray(p_inj_bar, float)
    return least_damped(sp, P, [[damped_modes(system.matrices(s, p, reduced=reduced), n_modes,
                                              max_frequency_hz=max_frequency_hz) for s in sp] for p in P])


def least_damped(speeds_rpm: np.ndarray, p_inj_bar: np.ndarray,
                 modes: Sequence[Sequence[Modes]]) -> StabilityMap:
    """The :class:`StabilityMap` of modes already solved: ``modes[a][k]`` at pressure a, speed k."""
    least = np.array([[np.min(md.log_decrements) for md in row] for row in modes])
    f = np.array([[md.frequencies_hz[int(np.argmin(md.log_decrements))] for md in row] for row in modes])
    onset = np.array([np.nan if (c := crossing(speeds_rpm, least[a])) is None else c
                      for a in range(p_inj_bar.size)])
    return StabilityMap(speeds_rpm=speeds_rpm, p_inj_bar=p_inj_bar, least_log_decrement=least,
                        least_mode_hz=f, onset_speed_rpm=onset)


def campbell_and_stability(system: RotorSystem, speeds_rpm: Sequence[float], p_inj_bar: float = 0.0,
                           n_modes: int = 8, *, reduced: bool = False, spare: int = 4
                           ) -> tuple[Campbell, StabilityMap]:
    """:func:`campbell` and :func:`stability_map` at one pressure from one eigenproblem per speed: the
    stability map's modes are the Campbell candidates' first ``n_modes`` (:func:`truncate`)."""
    sp = np.asarray(speeds_rpm, float)
    modes = [damped_modes(system.matrices(s, p_inj_bar, reduced=reduced), n_modes + spare) for s in sp]
    return track(modes, n_modes), least_damped(sp, np.array([float(p_inj_bar)]),
                                               [[truncate(md, n_modes) for md in modes]])


def cross_coupling(q_n_m: float) -> BearingCoefficients:
    """Destabilising cross-coupled stiffness Q for CCW rotation: ``kxy = +Q``, ``kyx = −Q`` [N/m].

    The force ``(−Q y, +Q x)`` does positive work on forward circular whirl.
    """
    return two_by_two(np.array([[0.0, q_n_m], [-q_n_m, 0.0]]), np.zeros((2, 2)))


def _first_forward(md: Modes) -> int:
    """The lowest mode that is not backward (forward, or mixed where a pair is split)."""
    fw = np.flatnonzero(np.array(md.whirl) != "backward")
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


__all__ = ["Modes", "Campbell", "Critical", "whirl_of", "forward_fraction", "WHIRL_BAND",
           "API_MAX_DAMPING_RATIO", "StabilityMap", "LevelOneMap", "eigen", "damped_modes", "track",
           "campbell", "stability_map", "level_one", "cross_coupling", "crossing", "RPM", "eigen_nearest",
           "truncate", "NEAREST_FROM", "COMPLETE_RADIUS", "least_damped", "campbell_and_stability",
           "nearest_modes"]
