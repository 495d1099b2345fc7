"""Static equilibrium of journal and pads by damped Newton–Raphson (paper §3 steps 2–4;
docs/theory/equilibrium.md).

Residual of the generalised balance, R(X) = Q_film(X) + F_ext − K_struct X, with F_ext the load on
the journal and K_struct the pads' structural modal stiffness (zero for the tilt of a frictionless
pivot). The Jacobian is −(K_film + K_struct), K_film from the perturbation solutions that reuse the
factorised Reynolds operator, so each Newton step costs one factorisation.

Tilt start: the pivot moment M(δ) of an offset pad has two roots, an unstable one near the
parallel film and the physical one; scanning δ downward from the tilt that nearly closes the
trailing edge brackets the physical root, refined by regula falsi. All pads are scanned at once.

Unloaded pads (docs/theory/equilibrium.md): a pad whose film carries no pressure takes the tilt
δ₀(e) at which its film just stops converging anywhere on the arc (:func:`unloaded_tilt`, closed
form from the pad-frame film thickness). The pad state is a complementarity condition re-examined at
every Newton step: a loaded pad whose tilt falls to δ₀ or whose film loses all pressure becomes
unloaded; an unloaded pad whose film, opened slightly above δ₀, would push its tilt up (it can carry
pressure) is re-bracketed and loaded again.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from tpjb.bearing.model import BearingModel
from tpjb.film.reynolds import FilmState, InjectionState

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class FilmConditions:
    """Everything the film needs besides the coordinates: speed, viscosity, injection, cavitation."""

    surface_speed: float                  # U = ΩR [m/s]
    viscosity: np.ndarray | float         # μ at the Gauss points (P, ne, nq) or constant [Pa s]
    injection: InjectionState | None
    cavitation: str = "gumbel"
    extra_thickness: np.ndarray | None = None   # (P, n) thermal distortion − shaft growth [m]


@dataclass
class Equilibrium:
    """Converged (or not) static state."""

    X: np.ndarray
    state: FilmState
    converged: bool
    iterations: int
    residual: float                       # max |R_i| / scale_i at the end
    message: str
    K_film: np.ndarray | None = None
    C_film: np.ndarray | None = None
    unloaded: np.ndarray | None = None    # (P,) bool: pads that carry no pressure (tilt δ₀)


def load_vector(model: BearingModel, load: float, load_angle: float) -> np.ndarray:
    """F_ext: the load [N] acting on the journal in direction ``load_angle`` [rad] from +x."""
    F = np.zeros(model.n_coords)
    F[0], F[1] = load * np.cos(load_angle), load * np.sin(load_angle)
    return F


def film_state(model: BearingModel, X: np.ndarray, cond: FilmConditions,
               p_guess: np.ndarray | None = None) -> FilmState:
    h = model.film_thickness(X, cond.extra_thickness)
    return model.reynolds.solve(h, cond.viscosity, cond.surface_speed, cond.injection,
                                cond.cavitation, p_guess=p_guess)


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
class _PadSet:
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


def _release_probe(model: BearingModel, X: np.ndarray, cond: FilmConditions, pads: _PadSet,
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
    onset[[k - 1 for k in _onset_pads(model, X, u)]] = True
    u = u & ~onset
    M = _pad_moments(model, X, pads.tilt_idx, np.where(u, flat, X[pads.tilt_idx]), cond, u)
    with np.errstate(invalid="ignore"):
        return u & (M > tiny)


def solve_equilibrium(model: BearingModel, cond: FilmConditions, *, load: float, load_angle: float,
                      X0: np.ndarray | None = None, scan_tilts: bool = True, tol: float = 1e-9,
                      max_iter: int = 40, max_rescans: int = 2, coefficients: bool = True,
                      jacobian: np.ndarray | None = None) -> Equilibrium:
    """Newton–Raphson on X with backtracking; never raises on non-convergence (flag + message).

    Every step re-examines each pad (see the module docstring): unloaded pads follow the rule
    δ₀(e) (:func:`unloaded_tilt`) in place of their zero pivot moment, are named in the message and
    in ``Equilibrium.unloaded``, and return to the moment balance as soon as they can carry
    pressure. When the line search stalls the loaded tilts are re-bracketed at the current journal
    position. ``coefficients=False`` skips the damping matrix at the end (inner solves of the THD
    loop); the stiffness is always computed (it checks the tilt stability). ``jacobian``: a film
    stiffness (n_coords, n_coords) [N/m] for the first Newton step instead of evaluating it at ``X0``
    — the outer THD loop passes the previous equilibrium's, which differs only by the viscosity
    update (a modified Newton step; the later steps evaluate it afresh).
    """
    Cb = model.bearing.assembled_clearance
    F_ext = load_vector(model, load, load_angle)
    scale_x = model.coordinate_scales()
    W = max(load, 1e-3 * _film_force_scale(model, cond))
    scale_r = W * Cb / scale_x
    Ks = np.diag(model.structural_stiffness)
    m = model.modes.count
    has_tilt = m > 0 and model.modes.names[0] == "tilt"
    tilt_idx = 2 + m * np.arange(model.n_pads)
    if X0 is None:
        X0 = np.zeros(model.n_coords)
        X0[0], X0[1] = 0.3 * Cb * np.cos(load_angle), 0.3 * Cb * np.sin(load_angle)
    X = np.array(X0, dtype=float)
    pads = _PadSet(model, tilt_idx, np.zeros(model.n_pads, dtype=bool),
                   scale_r[tilt_idx] / scale_x[tilt_idx] if has_tilt else np.zeros(model.n_pads))
    if scan_tilts and has_tilt:
        X, pads.unloaded = start_tilts(model, X, cond)
    elif has_tilt:
        d0, _ = unloaded_tilt(model, X)
        pads.unloaded = X[tilt_idx] <= d0 + 1e-9 * scale_x[tilt_idx]
    tiny = 1e-9 * float(scale_r[tilt_idx[0]]) if has_tilt else 0.0
    releases = np.zeros(model.n_pads, dtype=int)

    def balance(Xc: np.ndarray, p_guess: np.ndarray | None = None) -> tuple[FilmState, np.ndarray]:
        st = film_state(model, Xc, cond, p_guess=p_guess)
        return st, model.forces(st) + F_ext - Ks @ Xc

    state = None
    R = Re = np.zeros(model.n_coords)
    try:
        state, R = balance(X)
    except FloatingPointError as err:
        message = f"film closes at the start: {err}"
    rnorm = np.inf
    if state is not None:
        Re = pads.residual(X, R)
        rnorm = float(np.max(np.abs(Re / scale_r)))
        message = "maximum number of Newton iterations reached"
    converged = False
    rescans = 0
    small = 0
    it = 0
    K_at: tuple | None = None           # (K, X, mask, state) of the last stiffness
    tried = np.zeros(model.n_pads, dtype=bool)   # near-onset pads already tried unloaded
    for it in range(1, max_iter + 1 if state is not None else 1):
        changed = None
        if has_tilt:
            # release probes (pad films alone) at the start of a scanned solve and where Newton
            # would stop (a restart from a neighbour's state only there); the loaded → unloaded
            # test is every step
            probe = (it == 1 and scan_tilts) or rnorm < tol
            changed = _reexamine(model, X, cond, state, pads, releases, tiny, probe=probe)
            if changed is not None:
                X = changed
                try:
                    state, R = balance(X)
                except FloatingPointError as err:
                    message = f"film closes after re-bracketing a pad: {err}"
                    break
        Re = pads.residual(X, R)
        rnorm = float(np.max(np.abs(Re / scale_r)))
        if rnorm < tol:
            converged = True
            message = "converged"
            break
        if it == 1 and jacobian is not None and rescans == 0 and changed is None:
            K = jacobian
        elif not (K_at is not None and K_at[3] is state):       # (a pad crossed: same state again)
            K = model.film_stiffness(state)
            K_at = (K, X.copy(), state.mask, state)
        J = pads.jacobian(X, K + Ks)
        # minimum-norm step of the scaled system: a direction without stiffness (a continuum of
        # equilibria) is left where it is instead of being thrown out by a near-zero pivot
        A = J * (scale_x[None, :] / scale_r[:, None])
        try:
            y, *_ = np.linalg.lstsq(A, Re / scale_r, rcond=1e-10)
        except np.linalg.LinAlgError:
            message = "singular Jacobian (a fully cavitated pad?)"
            break
        dX = y * scale_x
        step_norm = float(np.max(np.abs(dX / scale_x)))
        lam = min(1.0, 0.5 / step_norm) if step_norm > 0 else 1.0   # at most half a clearance
        if has_tilt:
            cross = _crossing(model, X, X + lam * dX, pads, scale_x[tilt_idx])
            if lam < 1.0 and not scan_tilts:
                # a restart (a neighbour's state) whose Newton step exceeds half a clearance: a pad
                # near onset has lost its tilt stiffness; try it unloaded before any line search
                cross |= _near_onset(model, X, pads, scale_x[tilt_idx]) & ~tried
                tried |= cross
            if cross.any():
                # a lightly loaded pad whose step takes it below δ₀ unloads here (continuously: its
                # film pressure vanishes at δ₀); the next step follows its rule instead
                pads.unloaded |= cross
                Re = pads.residual(X, R)
                rnorm = float(np.max(np.abs(Re / scale_r)))
                log.debug("newton %d: pad(s) %s unload", it, np.nonzero(cross)[0] + 1)
                continue
        accepted = False
        for _ in range(12):
            Xn = X + lam * dX
            if np.min(model.film_thickness(Xn, cond.extra_thickness)) > 0.0:
                try:
                    sn, Rn = balance(Xn, state.p)
                except FloatingPointError:
                    sn = None
                if sn is not None:
                    rn = float(np.max(np.abs(pads.residual(Xn, Rn) / scale_r)))
                    if rn < (1.0 - 1e-4 * lam) * rnorm or rn < tol:
                        accepted = True
                        break
            lam *= 0.5
        # two tiny accepted steps in a row: a tilt root is drifting towards a fold — re-bracket
        small = small + 1 if (accepted and lam < 0.07) else 0
        if not accepted and has_tilt:
            # a loaded pad just above δ₀ has almost no tilt stiffness (its film barely carries
            # pressure) and can throw the step out: try it unloaded before re-bracketing the tilts
            near = _near_onset(model, X, pads, scale_x[tilt_idx]) & ~tried
            if near.any():
                tried |= near
                pads.unloaded |= near
                Re = pads.residual(X, R)
                rnorm = float(np.max(np.abs(Re / scale_r)))
                log.debug("newton %d: line search failed, pad(s) %s near onset unloaded", it,
                          np.nonzero(near)[0] + 1)
                continue
        if not accepted or (small >= 2 and has_tilt and rescans < max_rescans):
            small = 0
            if has_tilt and rescans < max_rescans:
                rescans += 1
                X, pads.unloaded = start_tilts(model, X, cond)
                try:
                    state, R = balance(X)
                except FloatingPointError as err:
                    message = f"film closes after re-bracketing the tilts: {err}"
                    break
                rnorm = float(np.max(np.abs(pads.residual(X, R) / scale_r)))
                log.debug("newton %d: line search stalled, tilts re-bracketed", it)
                continue
            message = "line search failed (no step reduced the residual)"
            break
        X, state, R, rnorm = Xn, sn, Rn, rn
        log.debug("newton %d: residual %.3e step %.3e lambda %.3g", it, rnorm, step_norm, lam)
    else:
        if state is not None and rnorm < tol:
            converged, message = True, "converged"
    if state is None:
        return Equilibrium(X=X, state=None, converged=False, iterations=0, residual=float("inf"),
                           message=message, unloaded=pads.unloaded.copy())
    # the last Newton stiffness stands for the converged one (to ~1e-6 relative) when the last step
    # was below 1e-6 clearances
    # and the cavitation boundary did not move: one perturbation solve fewer
    fresh = (K_at is None or not np.array_equal(K_at[2], state.mask)
             or float(np.max(np.abs((X - K_at[1]) / scale_x))) > 1e-6)
    K = model.film_stiffness(state) if fresh else K_at[0]
    C = model.film_damping(state) if coefficients else None
    unloaded = pads.unloaded
    if converged:
        converged, message = _check_solution(model, X, K + Ks, unloaded, tilt_idx if has_tilt else None)
    if unloaded.any():
        names = ", ".join(str(int(k) + 1) for k in np.nonzero(unloaded)[0])
        message += f"; unloaded pad(s) {names}: no film pressure, tilt at which the film stops converging"
    return Equilibrium(X=X, state=state, converged=converged, iterations=it, residual=rnorm,
                       message=message, K_film=K, C_film=C, unloaded=unloaded.copy())


def tangent(model: BearingModel, eq: Equilibrium, load_angle: float) -> dict[str, np.ndarray]:
    """Exact derivatives of a converged equilibrium along its operating quantities (continuation).

    From R(X, q) = 0: dX/dq = J⁻¹ ∂R/∂q, J the Newton Jacobian at the solution (unloaded pads on their
    rule δ₀(e), which does not depend on q). ∂R/∂q at fixed X: the film's load sensitivities
    (:meth:`~tpjb.film.reynolds.ReynoldsSystem.load_sensitivity`) for the surface speed U [m/s] and
    the injection pressure [Pa], the load direction for the load W [N]. Isothermal films only (a
    constant viscosity). Returns {"speed", "injection", "load"}: (n_coords,) [coordinate per unit].
    """
    scale_x = model.coordinate_scales()
    m = model.modes.count
    tilt_idx = 2 + m * np.arange(model.n_pads)
    unloaded = eq.unloaded if eq.unloaded is not None else np.zeros(model.n_pads, dtype=bool)
    pads = _PadSet(model, tilt_idx, unloaded, np.ones(model.n_pads))
    J = pads.jacobian(eq.X, eq.K_film + np.diag(model.structural_stiffness)) * scale_x[None, :]
    rows = np.max(np.abs(J), axis=1)
    rows[rows == 0.0] = 1.0
    rhs = {q: model.forces_of(model.reynolds.load_sensitivity(eq.state, q)) for q in ("speed", "injection")}
    rhs["load"] = load_vector(model, 1.0, load_angle)
    out = {}
    for q, dR in rhs.items():
        dR = dR.copy()
        if m and model.modes.names[0] == "tilt":
            dR[tilt_idx[unloaded]] = 0.0
        y, *_ = np.linalg.lstsq(J / rows[:, None], dR / rows, rcond=1e-10)
        out[q] = y * scale_x
    return out


def _check_solution(model: BearingModel, X: np.ndarray, Kt: np.ndarray, unloaded: np.ndarray,
                    tilt_idx: np.ndarray | None) -> tuple[bool, str]:
    """A converged state is a physical, unique one: stable loaded tilts, a journal with stiffness.

    ``Kt`` film + structural stiffness at X; ``tilt_idx`` None for pads without a tilt. Returns
    (converged, message).
    """
    if tilt_idx is not None:
        kdd = np.diag(Kt)[tilt_idx]
        if np.any(kdd[~unloaded] < 0.0):
            bad = [int(k) + 1 for k in np.nonzero((kdd < 0.0) & ~unloaded)[0]]
            return False, f"reached an unstable tilt equilibrium of pad(s) {bad} (negative tilt stiffness)"
    zero_rows = np.nonzero(np.all(Kt[2:] == 0.0, axis=1))[0] + 2
    weak = _soft_direction(Kt, zero_rows)
    if weak is None:
        return True, "converged"
    onset = _onset_pads(model, X, unloaded) if tilt_idx is not None else []
    if onset:
        return False, (f"no unique linearisation: pad(s) {onset} are at the onset of loading (their "
                       f"film is parallel to the journal), where the film force is not differentiable")
    return False, (f"no unique equilibrium: the film has no static stiffness along "
                   f"({weak[0]:+.3f}, {weak[1]:+.3f}): the journal is free to move that way")


def _reexamine(model: BearingModel, X: np.ndarray, cond: FilmConditions, state: FilmState, pads: _PadSet,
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
    probe = _PadSet(model, idx, candidates, pads.row_scale)
    release = _release_probe(model, X, cond, probe, tiny)
    if not release.any():
        return None
    releases += release
    Xn, still = start_tilts(model, X, cond, pads=release, lowest=True)
    releases[still] = max_releases            # no stable root above δ₀: do not probe it again
    pads.unloaded = (pads.unloaded & ~release) | still
    return Xn


def _near_onset(model: BearingModel, X: np.ndarray, pads: _PadSet, scale: np.ndarray,
                near: float = 0.01) -> np.ndarray:
    """Loaded pads (P,) bool whose tilt lies less than ``near`` tilt scales above δ₀ at X."""
    d0, _ = unloaded_tilt(model, X)
    return ~pads.unloaded & (X[pads.tilt_idx] - d0 < near * scale)


def _crossing(model: BearingModel, X: np.ndarray, Xn: np.ndarray, pads: _PadSet,
              scale: np.ndarray) -> np.ndarray:
    """Loaded pads (P,) bool near onset at X (:func:`_near_onset`) that a step to Xn takes below δ₀.

    A loaded root that reaches δ₀ as the operating point moves is the onset of unloading: the pad's
    pressure vanishes there continuously, and its moment balance hands over to the rule δ₀(e).
    """
    d0n, _ = unloaded_tilt(model, Xn)
    return _near_onset(model, X, pads, scale) & (Xn[pads.tilt_idx] < d0n)


def _onset_pads(model: BearingModel, X: np.ndarray, unloaded: np.ndarray) -> list[int]:
    """Pads (1-based) whose film is exactly parallel to the journal (a = e_rad + C_p − C_b ≈ 0)."""
    b = model.bearing
    tp = np.asarray(b.pads.pivot_angles)
    a = np.cos(tp) * X[0] + np.sin(tp) * X[1] + b.pad_clearance - b.assembled_clearance
    return [int(k) + 1 for k in np.nonzero(np.abs(a) < 1e-6 * b.assembled_clearance)[0]]


def _soft_direction(K: np.ndarray, drop: np.ndarray, ratio: float = 1e-6) -> np.ndarray | None:
    """Unit journal direction (2,) in which the statically condensed stiffness vanishes, else None.

    The pad coordinates (all but the ``drop``ped rows of unloaded pads) are condensed out at zero
    frequency: K_jj − K_jp K_pp⁻¹ K_pj. A smallest singular value below ``ratio`` times the largest
    means the load is carried only by pads whose forces are parallel (e.g. a load-on-pad bearing
    whose other pads carry nothing): the equilibrium is a continuum, not a point.
    """
    keep = np.setdiff1d(np.arange(2, K.shape[0]), drop)
    Kjj = K[:2, :2]
    if keep.size:
        try:
            Kjj = Kjj - K[:2, keep] @ np.linalg.solve(K[np.ix_(keep, keep)], K[keep, :2])
        except np.linalg.LinAlgError:
            return None
    _, sv, vt = np.linalg.svd(Kjj)
    if sv[0] > 0.0 and sv[-1] < ratio * sv[0]:
        v = vt[-1]
        return v * np.sign(v[np.argmax(np.abs(v))])
    return None


def _film_force_scale(model: BearingModel, cond: FilmConditions) -> float:
    """μ U L R²/C² — the hydrodynamic force scale [N], used when the load is zero."""
    b = model.bearing
    mu = float(np.mean(cond.viscosity))
    return mu * cond.surface_speed * b.pads.width * b.journal_radius**2 / b.assembled_clearance**2
