"""Pad states of the equilibrium: the tilt start and the loaded/unloaded complementarity of the
tilt rows (docs/theory/equilibrium.md).

Tilt start: the pivot moment M(δ) of an offset pad has two roots, an unstable one near the
parallel film and the physical one; scanning δ downward from the tilt that nearly closes the
trailing edge brackets the physical root, refined by regula falsi. All pads are scanned at once.

Unloaded pads: a pad whose film carries no pressure takes the tilt δ₀(e) at which its film just
stops converging anywhere on the arc (:func:`unloaded_tilt`, closed form from the pad-frame film
thickness). The pad state is a complementarity condition re-examined at every Newton step
(:func:`reexamine`): a loaded pad whose tilt falls to δ₀ or whose film loses all pressure becomes
unloaded; an unloaded pad whose film, opened slightly above δ₀, would push its tilt up (it can carry
pressure) is re-bracketed and loaded again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.bearing.film_conditions import FilmConditions, film_state
from tpjb.bearing.model import BearingModel
from tpjb.film.reynolds import FilmState


def unloaded_tilt(model: BearingModel, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tilt δ₀ [rad] of a pad that carries no pressure, and its gradient ∂δ₀/∂(e_x, e_y) [rad/m].

    With a = e_rad + C_p − C_b and b = e_tan + δ R_piv the rigid film is
    h = C_p − a cos φ − b sin φ, and ∂h/∂φ = a sin φ − b cos φ ≥ 0 on the whole arc φ_le ≤ φ ≤ φ_te
    (no converging film, so no hydrodynamic pressure) for b ≤ min(a tan φ_le, a tan φ_te). δ₀ is the
    largest such tilt: the film just stops converging, parallel at the leading edge (a > 0) or at
    the trailing edge (a < 0). It is continuous in e and, for a centrally pivoted pad, mirror
    symmetric. Returns (P,) and (P, 2).
    """
    b = model.bearing
    tp = np.asarray(b.pads.pivot_angles)
    phi = model.geom.phi
    t_le, t_te = np.tan(phi.min(axis=1)), np.tan(phi.max(axis=1))
    ep = np.stack([np.cos(tp), np.sin(tp)], axis=1)
    et = np.stack([-np.sin(tp), np.cos(tp)], axis=1)
    a = ep @ X[:2] + b.pad_clearance - b.assembled_clearance
    t = np.where(a > 0.0, t_le, t_te)
    Rp = b.pivot_radius
    delta0 = (a * t - et @ X[:2]) / Rp
    grad = (t[:, None] * ep - et) / Rp
    return delta0, grad


def _pad_moments(model: BearingModel, X: np.ndarray, tilt_idx: np.ndarray, tilts: np.ndarray,
                 cond: FilmConditions, pads: np.ndarray | None = None) -> np.ndarray:
    """Pivot moments (P,) [N m] with the tilts set to ``tilts``; NaN where the film closes.

    ``pads`` (P,) bool: evaluate only these (each pad solved alone), NaN elsewhere.
    """
    Xj = np.array(X, dtype=float)
    Xj[tilt_idx] = tilts
    try:
        if pads is not None and not np.all(pads):
            h = model.film_thickness(Xj, cond.extra_thickness)
            return model.pad_moments(h, cond.viscosity, cond.surface_speed, cond.injection,
                                     cond.cavitation, pads)
        return model.forces(film_state(model, Xj, cond))[tilt_idx]
    except FloatingPointError:
        return np.full(tilt_idx.size, np.nan)


def start_tilts(model: BearingModel, X: np.ndarray, cond: FilmConditions, n_scan: int = 14,
                n_refine: int = 8, pads: np.ndarray | None = None,
                lowest: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Set the tilts in X (of ``pads``, a (P,) mask; default all) to the physical root of the moment.

    The scan runs down from the tilt that nearly closes the trailing edge and takes the first stable
    root (the highest); ``lowest`` takes the last one instead — the stable root nearest to the
    unloaded tilt, the one a pad that starts to carry pressure moves to continuously.

    The journal and bending coordinates stay as given. Returns the new X and a boolean mask of
    the *unloaded* pads among ``pads``, whose moment has no stable root (it only tends to zero as
    the film becomes divergent and carries no pressure); their tilt is set to the unloaded-pad rule
    δ₀ (:func:`unloaded_tilt`). A scan tilt at which the film would close counts as no root.
    """
    X = np.array(X, dtype=float)
    m = model.modes.count
    if m == 0 or model.modes.names[0] != "tilt":
        return X, np.zeros(model.n_pads, dtype=bool)
    P = model.n_pads
    sel = np.ones(P, dtype=bool) if pads is None else np.asarray(pads, dtype=bool)
    b = model.bearing
    Cb = b.assembled_clearance
    tilt_idx = 2 + m * np.arange(P)
    g_tilt = model.modes.fields[0]
    X0 = X.copy()
    X0[tilt_idx] = 0.0
    h0 = model.film_thickness(X0, cond.extra_thickness)         # (P, n) without tilt
    # tilt that brings the thinnest trailing-side film to 0.05 C_b (g_tilt < 0 on the trailing side)
    trailing = g_tilt < 0.0
    with np.errstate(divide="ignore"):
        close = np.min(np.where(trailing[None], (h0 - 0.05 * Cb) / -g_tilt[None], np.inf), axis=1)
    e_tan = -X[0] * np.sin(np.asarray(b.pads.pivot_angles)) + X[1] * np.cos(np.asarray(b.pads.pivot_angles))
    flat = -e_tan / b.pivot_radius
    low = flat - 0.5 * np.abs(close - flat)
    # the leading side must stay open too: limit the lowest tilt accordingly
    leading = g_tilt > 0.0
    with np.errstate(divide="ignore"):
        open_lim = np.max(np.where(leading[None], -(h0 - 0.05 * Cb) / g_tilt[None], -np.inf), axis=1)
    low = np.maximum(low, open_lim)
    keep = X[tilt_idx]
    # the flat tilt (film parallel to the journal) is a node of the scan: a lightly loaded pad's
    # stable root lies just above it, in a window narrower than the scan step
    n_up = max(2, (2 * n_scan) // 3)
    s_up = np.linspace(0.0, 1.0, n_up)
    s_dn = np.linspace(0.0, 1.0, n_scan - n_up + 1)[1:]
    low = np.minimum(low, flat)
    grid = np.concatenate([close[None, :] + (flat - close)[None, :] * s_up[:, None],
                           flat[None, :] + (low - flat)[None, :] * s_dn[:, None]])
    grid = np.where(sel[None, :], grid, keep[None, :])
    moments = np.array([_pad_moments(model, X, tilt_idx, grid[j], cond, sel) for j in range(n_scan)])
    lo, hi = grid[-1].copy(), grid[-1].copy()
    m_lo, m_hi = np.zeros(P), np.zeros(P)
    found = np.zeros(P, dtype=bool)
    finite = moments[np.isfinite(moments)]
    tiny = 1e-10 * float(np.max(np.abs(finite))) if finite.size and np.any(finite) else 0.0
    for k in np.nonzero(sel)[0]:
        # a sign change between numerically zero moments (a pad without pressure) is no root
        with np.errstate(invalid="ignore"):
            s = np.nonzero((moments[:-1, k] < -tiny) & (moments[1:, k] > tiny))[0]
        if s.size:
            j = s[-1] if lowest else s[0]
            hi[k], lo[k] = grid[j, k], grid[j + 1, k]
            m_hi[k], m_lo[k] = moments[j, k], moments[j + 1, k]
            found[k] = True
    last_neg = np.zeros(P, dtype=bool)
    delta = lo.copy()
    for it in range(n_refine if found.any() else 0):
        delta = np.where(found, hi - m_hi * (lo - hi) / np.where(found, m_lo - m_hi, 1.0), lo)
        if it == n_refine - 1:
            break
        mk = _pad_moments(model, X, tilt_idx, np.where(found, delta, keep), cond, found)
        if not np.all(np.isfinite(mk[found])):
            break
        neg = mk < 0.0
        same = neg == last_neg if it else np.zeros(P, dtype=bool)
        # Illinois: when the same end is replaced twice, halve the value kept at the other end
        m_lo = np.where(found & neg & same, 0.5 * m_lo, m_lo)
        m_hi = np.where(found & ~neg & same, 0.5 * m_hi, m_hi)
        hi, m_hi = np.where(found & neg, delta, hi), np.where(found & neg, mk, m_hi)
        lo, m_lo = np.where(found & ~neg, delta, lo), np.where(found & ~neg, mk, m_lo)
        last_neg = neg
    delta0, _ = unloaded_tilt(model, X)
    X[tilt_idx] = np.where(found, delta, np.where(sel, delta0, keep))
    return X, sel & ~found


@dataclass
class PadSet:
    """Complementarity bookkeeping of the tilt rows: which pads are unloaded, and their rule."""

    model: BearingModel
    tilt_idx: np.ndarray
    unloaded: np.ndarray
    row_scale: np.ndarray                 # residual units per rad of tilt error, (P,)

    def residual(self, X: np.ndarray, R: np.ndarray) -> np.ndarray:
        """R with the tilt rows of unloaded pads replaced by the rule δ₀(e) − δ (scaled)."""
        if not self.unloaded.any():
            return R
        d0, _ = unloaded_tilt(self.model, X)
        Re = R.copy()
        u = self.unloaded
        Re[self.tilt_idx[u]] = self.row_scale[u] * (d0[u] - X[self.tilt_idx[u]])
        return Re

    def jacobian(self, X: np.ndarray, J: np.ndarray) -> np.ndarray:
        """−∂R/∂X with the rule rows of unloaded pads (their film rows are zero anyway)."""
        if not self.unloaded.any():
            return J
        _, grad = unloaded_tilt(self.model, X)
        Je = J.copy()
        for k in np.nonzero(self.unloaded)[0]:
            i = self.tilt_idx[k]
            Je[i] = 0.0
            Je[i, i] = self.row_scale[k]
            Je[i, :2] = -self.row_scale[k] * grad[k]
        return Je


def _release_probe(model: BearingModel, X: np.ndarray, cond: FilmConditions, pads: PadSet,
                   tiny: float) -> np.ndarray:
    """Unloaded pads that can carry pressure.

    Probe: the tilt at which the pad's film is parallel to the journal (e_tan + δ R_piv = 0, at
    or above δ₀), where the film converges over the half of the arc on the journal's side of the
    pad's thinnest point. A pad whose moment there pushes its tilt up (M > 0: pressure ahead of
    the pivot) leaves δ₀ for a stable root above it and is loaded; one whose moment pushes it down
    (or is zero) stays at δ₀, a stable state.
    """
    u = pads.unloaded
    tp = np.asarray(model.bearing.pads.pivot_angles)
    flat = (np.sin(tp) * X[0] - np.cos(tp) * X[1]) / model.bearing.pivot_radius
    # a pad at the onset of loading (film parallel to the journal) carries no pressure to first
    # order either way: it stays at δ₀ (= the flat tilt there)
    onset = np.zeros_like(u)
    onset[[k - 1 for k in onset_pads(model, X, u)]] = True
    u = u & ~onset
    M = _pad_moments(model, X, pads.tilt_idx, np.where(u, flat, X[pads.tilt_idx]), cond, u)
    with np.errstate(invalid="ignore"):
        return u & (M > tiny)


def reexamine(model: BearingModel, X: np.ndarray, cond: FilmConditions, state: FilmState, pads: PadSet,
               releases: np.ndarray, tiny: float, max_releases: int = 3,
               probe: bool = True) -> np.ndarray | None:
    """One complementarity pass over the pads; returns the new X when a released pad was re-bracketed.

    Loaded → unloaded: the film of the pad has no pressure (so a zero tilt row of K) or its tilt lies
    below δ₀. Unloaded → loaded (when ``probe``): :func:`_release_probe`; the tilt is re-bracketed on the
    stable root of its moment (at most ``max_releases`` times per pad, so a pad cannot cycle).
    """
    idx = pads.tilt_idx
    d0, _ = unloaded_tilt(model, X)
    scale = model.coordinate_scales()[idx]
    dead = np.all(state.p == 0.0, axis=1) | (X[idx] < d0 - 1e-9 * scale)
    newly = dead & ~pads.unloaded
    pads.unloaded = pads.unloaded | dead
    candidates = pads.unloaded & ~newly & (releases < max_releases)
    if not (probe and candidates.any()):
        return None
    probe = PadSet(model, idx, candidates, pads.row_scale)
    release = _release_probe(model, X, cond, probe, tiny)
    if not release.any():
        return None
    releases += release
    Xn, still = start_tilts(model, X, cond, pads=release, lowest=True)
    releases[still] = max_releases            # no stable root above δ₀: do not probe it again
    pads.unloaded = (pads.unloaded & ~release) | still
    return Xn


def near_onset(model: BearingModel, X: np.ndarray, pads: PadSet, scale: np.ndarray,
                near: float = 0.01) -> np.ndarray:
    """Loaded pads (P,) bool whose tilt lies less than ``near`` tilt scales above δ₀ at X."""
    d0, _ = unloaded_tilt(model, X)
    return ~pads.unloaded & (X[pads.tilt_idx] - d0 < near * scale)


def crossing(model: BearingModel, X: np.ndarray, Xn: np.ndarray, pads: PadSet,
              scale: np.ndarray, near: float = 0.01) -> np.ndarray:
    """Loaded pads (P,) bool near onset at X (:func:`near_onset`, within ``near`` tilt scales of δ₀;
    ``np.inf``: every loaded pad) that a step to Xn takes below δ₀.

    A loaded root that reaches δ₀ as the operating point moves is the onset of unloading: the pad's
    pressure vanishes there continuously, and its moment balance hands over to the rule δ₀(e).
    """
    d0n, _ = unloaded_tilt(model, Xn)
    return near_onset(model, X, pads, scale, near) & (Xn[pads.tilt_idx] < d0n)


def onset_pads(model: BearingModel, X: np.ndarray, unloaded: np.ndarray) -> list[int]:
    """Pads (1-based) whose film is exactly parallel to the journal (a = e_rad + C_p − C_b ≈ 0)."""
    b = model.bearing
    tp = np.asarray(b.pads.pivot_angles)
    a = np.cos(tp) * X[0] + np.sin(tp) * X[1] + b.pad_clearance - b.assembled_clearance
    return [int(k) + 1 for k in np.nonzero(np.abs(a) < 1e-6 * b.assembled_clearance)[0]]
