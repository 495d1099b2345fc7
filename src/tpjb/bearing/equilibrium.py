"""Static equilibrium of journal and pads by damped Newton–Raphson (paper §3 steps 2–4;
docs/theory/equilibrium.md).

Residual of the generalised balance, R(X) = Q_film(X) + F_ext − K_struct X, with F_ext the load on
the journal and K_struct the pads' structural modal stiffness (zero for the tilt of a frictionless
pivot). The Jacobian is −(K_film + K_struct), K_film from the perturbation solutions that reuse the
factorised Reynolds operator, so each Newton step costs one factorisation.

The tilts start on the physical root of each pad's moment, and unloaded pads follow the rule
δ₀(e) in place of their zero moment, re-examined at every step (:mod:`tpjb.bearing.pad_states`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from tpjb.bearing.film_conditions import FilmConditions, film_state
from tpjb.bearing.model import BearingModel
from tpjb.bearing.pad_states import (
    PadSet,
    crossing,
    near_onset,
    onset_pads,
    reexamine,
    start_tilts,
    unloaded_tilt,
)
from tpjb.film.reynolds import FilmState

__all__ = ["Equilibrium", "FilmConditions", "film_state", "load_vector", "solve_equilibrium", "start_tilts",
           "tangent", "unloaded_tilt"]

log = logging.getLogger(__name__)

#: a scaled residual at round-off: no polishing step below it (:meth:`_Newton.polish`)
ROUND_OFF = 1e-13
#: the message of a solve stopped at its trust radius (``solve_equilibrium(trust=...)``)
LEFT_TRUST = "stopped: the iterate left the start's trust region"
#: a scaled residual below which the Newton step is trusted to tell a pad that unloads
NEWTON_BASIN = 1e-2
#: ``coefficients=False``: the largest distance (in coordinate scales) from X at which the last
#: Newton stiffness is returned as ``K_film`` instead of a fresh evaluation (:func:`_finish`)
JACOBIAN_REACH = 1e-3
#: ... provided the stability and uniqueness checks are at least this far (relative to the
#: stiffness' size) from changing their verdict (:func:`_verdict_margin`)
VERDICT_MARGIN = 0.1


@dataclass
class Equilibrium:
    """Converged (or not) static state."""

    X: np.ndarray
    state: FilmState
    converged: bool
    iterations: int
    residual: float                       # max |R_i| / scale_i at the end
    message: str
    K_film: np.ndarray | None = None      # film stiffness at X (coefficients=False: see solve_equilibrium)
    C_film: np.ndarray | None = None
    unloaded: np.ndarray | None = None    # (P,) bool: pads that carry no pressure (tilt δ₀)


def load_vector(model: BearingModel, load: float, load_angle: float) -> np.ndarray:
    """F_ext: the load [N] acting on the journal in direction ``load_angle`` [rad] from +x."""
    F = np.zeros(model.n_coords)
    F[0], F[1] = load * np.cos(load_angle), load * np.sin(load_angle)
    return F


@dataclass
class _Newton:
    """The fixed data of one Newton solve (scales, load, structural stiffness, pad bookkeeping) and
    its evaluations: the balance R(X), the scaled residual norm, the step and the line search."""

    model: BearingModel
    cond: FilmConditions
    F_ext: np.ndarray
    Ks: np.ndarray                        # structural stiffness (n_coords, n_coords)
    scale_x: np.ndarray                   # coordinate scales (C_b, C_b/R_piv)
    scale_r: np.ndarray                   # residual scales (load W in coordinate units)
    pads: PadSet
    has_tilt: bool

    @classmethod
    def setup(cls, model: BearingModel, cond: FilmConditions, load: float, load_angle: float) -> _Newton:
        scale_x = model.coordinate_scales()
        W = max(load, 1e-3 * _film_force_scale(model, cond))
        scale_r = W * model.bearing.assembled_clearance / scale_x
        m = model.modes.count
        has_tilt = m > 0 and model.modes.names[0] == "tilt"
        tilt_idx = 2 + m * np.arange(model.n_pads)
        pads = PadSet(model, tilt_idx, np.zeros(model.n_pads, dtype=bool),
                       scale_r[tilt_idx] / scale_x[tilt_idx] if has_tilt else np.zeros(model.n_pads))
        return cls(model, cond, load_vector(model, load, load_angle), np.diag(model.structural_stiffness),
                   scale_x, scale_r, pads, has_tilt)

    def start(self, X0: np.ndarray | None, load_angle: float, scan_tilts: bool) -> np.ndarray:
        """The first iterate: ``X0`` (default: 0.3 C_b along the load), its tilts bracketed
        (``scan_tilts``) or as given; the pads at or below δ₀ start unloaded."""
        model = self.model
        if X0 is None:
            Cb = model.bearing.assembled_clearance
            X0 = np.zeros(model.n_coords)
            X0[0], X0[1] = 0.3 * Cb * np.cos(load_angle), 0.3 * Cb * np.sin(load_angle)
        X = np.array(X0, dtype=float)
        if scan_tilts and self.has_tilt:
            X, self.pads.unloaded = start_tilts(model, X, self.cond)
        elif self.has_tilt:
            d0, _ = unloaded_tilt(model, X)
            self.pads.unloaded = X[self.pads.tilt_idx] <= d0 + 1e-9 * self.tilt_scale
        return X

    @property
    def tiny(self) -> float:
        """A numerically zero pivot moment (in residual units)."""
        return 1e-9 * float(self.scale_r[self.pads.tilt_idx[0]]) if self.has_tilt else 0.0

    @property
    def tilt_scale(self) -> np.ndarray:
        """Scales of the tilts (P,); empty without tilting pads."""
        return self.scale_x[self.pads.tilt_idx] if self.has_tilt else np.zeros(0)

    def balance(self, X: np.ndarray, p_guess: np.ndarray | None = None) -> tuple[FilmState, np.ndarray]:
        st = film_state(self.model, X, self.cond, p_guess=p_guess)
        return st, self.model.forces(st) + self.F_ext - self.Ks @ X

    def norm(self, X: np.ndarray, R: np.ndarray) -> float:
        """max |R_i| / scale_i with the rule rows of the unloaded pads."""
        return float(np.max(np.abs(self.pads.residual(X, R) / self.scale_r)))

    def step(self, X: np.ndarray, R: np.ndarray, K: np.ndarray) -> np.ndarray:
        """The Newton step J⁻¹ R (film stiffness ``K``): the minimum-norm step of the scaled system,
        so that a direction without stiffness (a continuum of equilibria) is left where it is
        instead of being thrown out by a near-zero pivot. Raises LinAlgError."""
        J = self.pads.jacobian(X, K + self.Ks)
        A = J * (self.scale_x[None, :] / self.scale_r[:, None])
        y, *_ = np.linalg.lstsq(A, self.pads.residual(X, R) / self.scale_r, rcond=1e-10)
        return y * self.scale_x

    def line_search(self, X: np.ndarray, dX: np.ndarray, lam: float, state: FilmState, rnorm: float,
                    tol: float) -> tuple[float, tuple | None]:
        """Backtracking on λ until the residual decreases and the film stays open; returns λ and
        (X, state, R, residual norm) of the accepted step, or None after 12 halvings."""
        for _ in range(12):
            Xn = X + lam * dX
            if np.min(self.model.film_thickness(Xn, self.cond.extra_thickness)) > 0.0:
                try:
                    sn, Rn = self.balance(Xn, state.p)
                except FloatingPointError:
                    sn = None
                if sn is not None:
                    rn = self.norm(Xn, Rn)
                    if rn < (1.0 - 1e-4 * lam) * rnorm or rn < tol:
                        return lam, (Xn, sn, Rn, rn)
            lam *= 0.5
        return lam, None

    def polish(self, X: np.ndarray, state: FilmState, R: np.ndarray, rnorm: float,
               K_at: tuple | None) -> tuple:
        """One more Newton step from a converged state, with the last stiffness (evaluated here if
        there is none): the error falls from the tolerance to round-off (quadratically, or by the
        stiffness change of the last step), so that a point reached from different starts — by
        continuation or from scratch — is the same point to round-off, not to the tolerance, in X
        and in the coefficients evaluated there. Kept only if the residual falls; returns (X,
        state, R, residual norm, K_at)."""
        if K_at is None:
            K_at = (self.model.film_stiffness(state), X.copy(), state.mask, state)
        try:
            Xn = X + self.step(X, R, K_at[0])
            sn, Rn = self.balance(Xn, state.p)
        except (np.linalg.LinAlgError, FloatingPointError):
            return X, state, R, rnorm, K_at
        rn = self.norm(Xn, Rn)
        return (Xn, sn, Rn, rn, K_at) if rn < rnorm else (X, state, R, rnorm, K_at)

    def unstable(self, X: np.ndarray, state: FilmState, K_at: tuple | None) -> tuple[np.ndarray, tuple]:
        """Loaded pads (P,) bool with a negative tilt stiffness, from the last stiffness (evaluated
        here if there is none; a neighbouring iterate's has the same signs), and the stiffness."""
        if K_at is None:
            K_at = (self.model.film_stiffness(state), X.copy(), state.mask, state)
        return ~self.pads.unloaded & (np.diag(K_at[0] + self.Ks)[self.pads.tilt_idx] < 0.0), K_at

    def unload(self, which: np.ndarray, X: np.ndarray, R: np.ndarray, it: int, why: str) -> float:
        """Hand the tilt rows of pads ``which`` over to the unloaded rule; the new residual norm."""
        self.pads.unloaded |= which
        log.debug("newton %d: pad(s) %s %s", it, np.nonzero(which)[0] + 1, why)
        return self.norm(X, R)


def solve_equilibrium(model: BearingModel, cond: FilmConditions, *, load: float, load_angle: float,
                      X0: np.ndarray | None = None, scan_tilts: bool = True, tol: float = 1e-9,
                      max_iter: int = 40, max_rescans: int = 2, coefficients: bool = True,
                      jacobian: np.ndarray | None = None, polish: bool = True,
                      trust: float | None = None) -> Equilibrium:
    """Newton–Raphson on X with backtracking; never raises on non-convergence (flag + message).

    Every step re-examines each pad (see the module docstring): unloaded pads follow the rule
    δ₀(e) (:func:`unloaded_tilt`) in place of their zero pivot moment, are named in the message and
    in ``Equilibrium.unloaded``, and return to the moment balance as soon as they can carry
    pressure. When the line search stalls the loaded tilts are re-bracketed at the current journal
    position. ``coefficients=False`` skips the damping matrix at the end (inner solves of the THD
    loop), and ``K_film`` is then the Newton stiffness: the last one evaluated if that was at most
    :data:`JACOBIAN_REACH` coordinate scales from X on the same cavitation mask and the stability
    checks are :data:`VERDICT_MARGIN` from another verdict with it (accurate to the tolerance, for
    those checks and the next solve's first step, not a coefficient — ``model.film_stiffness(
    eq.state)`` evaluates that), else a fresh one. ``jacobian``: a film
    stiffness (n_coords, n_coords) [N/m] for the first Newton step instead of evaluating it at ``X0``
    — the outer THD loop passes the previous equilibrium's, which differs only by the viscosity
    update (a modified Newton step; the later steps evaluate it afresh). ``polish``: one more
    Newton step once converged (:meth:`_Newton.polish`: the same point to round-off from any start;
    off for a start that another level finishes). ``trust``: largest distance of an iterate from the
    start, in coordinate scales (C_b, C_b/R_piv); beyond it the solve stops, not converged, with the
    message :data:`LEFT_TRUST` (continuation: a state that far from the prediction is rejected
    anyway, so its Newton iterations are not spent).
    """
    nw = _Newton.setup(model, cond, load, load_angle)
    pads, has_tilt, tilt_scale = nw.pads, nw.has_tilt, nw.tilt_scale
    X = nw.start(X0, load_angle, scan_tilts)
    releases = np.zeros(model.n_pads, dtype=int)
    X_start = X.copy()
    state, R, rnorm = None, np.zeros(model.n_coords), np.inf
    try:
        state, R = nw.balance(X)
        rnorm = nw.norm(X, R)
        message = "maximum number of Newton iterations reached"
    except FloatingPointError as err:
        message = f"film closes at the start: {err}"
    converged = False
    rescans = small = it = 0
    K_at: tuple | None = None           # (K, X, mask, state) of the last stiffness
    tried = np.zeros(model.n_pads, dtype=bool)   # near-onset pads already tried unloaded
    flipped = np.zeros(model.n_pads, dtype=bool)  # pads unloaded from an unstable root

    def outside(Xc: np.ndarray) -> bool:
        return trust is not None and float(np.max(np.abs((Xc - X_start) / nw.scale_x))) > trust

    for it in range(1, max_iter + 1 if state is not None else 1):
        if outside(X):
            message = f"{LEFT_TRUST} ({trust:g} clearances)"
            break
        changed = None
        if has_tilt:
            # release probes (pad films alone) at the start of a scanned solve and where Newton
            # would stop (a restart from a neighbour's state only there); the loaded → unloaded
            # test is every step
            probe = (it == 1 and scan_tilts) or rnorm < tol
            changed = reexamine(model, X, cond, state, pads, releases, nw.tiny, probe=probe)
            if changed is not None:
                if outside(changed):      # (X, state stay the last consistent pair)
                    message = f"{LEFT_TRUST} ({trust:g} clearances)"
                    break
                X = changed
                try:
                    state, R = nw.balance(X)
                except FloatingPointError as err:
                    message = f"film closes after re-bracketing a pad: {err}"
                    break
        rnorm = nw.norm(X, R)
        if rnorm < tol:
            if has_tilt:
                # a loaded pad on an unstable root of its moment (e.g. a restart whose lightly
                # loaded pad lost its stable root): unloaded once, so that its stable state — δ₀,
                # or a stable root the release probe brackets — is found
                bad, K_at = nw.unstable(X, state, K_at)
                bad &= ~flipped
                if bad.any():
                    flipped |= bad
                    rnorm = nw.unload(bad, X, R, it, "on an unstable root: unloaded")
                    continue
            converged, message = True, "converged"
            break
        if it == 1 and jacobian is not None and rescans == 0 and changed is None:
            K = jacobian
        elif not (K_at is not None and K_at[3] is state):       # (a pad crossed: same state again)
            K = model.film_stiffness(state)
            K_at = (K, X.copy(), state.mask, state)
        try:
            dX = nw.step(X, R, K)
        except np.linalg.LinAlgError:
            message = "singular Jacobian (a fully cavitated pad?)"
            break
        step_norm = float(np.max(np.abs(dX / nw.scale_x)))
        lam = min(1.0, 0.5 / step_norm) if step_norm > 0 else 1.0   # at most half a clearance
        if has_tilt:
            # within Newton's basin (residual below NEWTON_BASIN) any loaded pad that the step takes
            # below δ₀ has no loaded root there; farther out only the pads near onset
            cross = crossing(model, X, X + lam * dX, pads, tilt_scale,
                             near=np.inf if rnorm < NEWTON_BASIN else 0.01)
            if lam < 1.0 and not scan_tilts:
                # a restart (a neighbour's state) whose Newton step exceeds half a clearance: a pad
                # near onset has lost its tilt stiffness; try it unloaded before any line search
                cross |= near_onset(model, X, pads, tilt_scale) & ~tried
                tried |= cross
            if cross.any():
                # a lightly loaded pad whose step takes it below δ₀ unloads here (continuously: its
                # film pressure vanishes at δ₀); the next step follows its rule instead
                rnorm = nw.unload(cross, X, R, it, "unload")
                continue
        lam, accepted = nw.line_search(X, dX, lam, state, rnorm, tol)
        # two tiny accepted steps in a row: a tilt root is drifting towards a fold — re-bracket
        small = small + 1 if (accepted and lam < 0.07) else 0
        if not accepted and has_tilt:
            # a loaded pad just above δ₀ has almost no tilt stiffness (its film barely carries
            # pressure) and can throw the step out: try it unloaded before re-bracketing the tilts
            near = near_onset(model, X, pads, tilt_scale) & ~tried
            if near.any():
                tried |= near
                rnorm = nw.unload(near, X, R, it, "near onset unloaded (line search failed)")
                continue
        if not accepted or (small >= 2 and has_tilt and rescans < max_rescans):
            small = 0
            if has_tilt and rescans < max_rescans:
                rescans += 1
                X, pads.unloaded = start_tilts(model, X, cond)
                try:
                    state, R = nw.balance(X)
                except FloatingPointError as err:
                    message = f"film closes after re-bracketing the tilts: {err}"
                    break
                rnorm = nw.norm(X, R)
                log.debug("newton %d: line search stalled, tilts re-bracketed", it)
                continue
            message = "line search failed (no step reduced the residual)"
            break
        X, state, R, rnorm = accepted
        log.debug("newton %d: residual %.3e step %.3e lambda %.3g", it, rnorm, step_norm, lam)
    else:
        if state is not None and rnorm < tol:
            converged, message = True, "converged"
    if state is None:
        return Equilibrium(X=X, state=None, converged=False, iterations=0, residual=float("inf"),
                           message=message, unloaded=pads.unloaded.copy())
    if converged and polish and rnorm > ROUND_OFF:
        X, state, R, rnorm, K_at = nw.polish(X, state, R, rnorm, K_at)
    return _finish(nw, X, state, K_at, it, rnorm, converged, message, coefficients)


def _finish(nw: _Newton, X: np.ndarray, state: FilmState, K_at: tuple | None, it: int, rnorm: float,
            converged: bool, message: str, coefficients: bool) -> Equilibrium:
    """The :class:`Equilibrium` at the last state: its stiffness and damping, the stability and
    uniqueness checks (:func:`_check_solution`) and the names of the unloaded pads."""
    model = nw.model
    # the last Newton stiffness stands for the converged one (to round-off) when it was evaluated
    # less than 1e-11 clearances away and the cavitation boundary did not move; without the
    # coefficients, as the Newton stiffness, within the converged step (JACOBIAN_REACH)
    reach = 1e-11 if coefficients else JACOBIAN_REACH
    unloaded, tilt_idx = nw.pads.unloaded, nw.pads.tilt_idx if nw.has_tilt else None
    fresh = (K_at is None or not np.array_equal(K_at[2], state.mask)
             or float(np.max(np.abs((X - K_at[1]) / nw.scale_x))) > reach
             or (not coefficients and converged
                 and _verdict_margin(nw, K_at[0] + nw.Ks, unloaded, tilt_idx) < VERDICT_MARGIN))
    K = model.film_stiffness(state) if fresh else K_at[0]
    C = model.film_damping(state) if coefficients else None
    if converged:
        converged, message = _check_solution(model, X, K + nw.Ks, unloaded, tilt_idx)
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
    pads = PadSet(model, tilt_idx, unloaded, np.ones(model.n_pads))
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
        # both eigenvalues of the condensed 2×2 stiffness with a positive real part (trace and
        # determinant positive), else the journal diverges from the state under a static push
        Kjj = _condensed_journal(Kt, zero_rows)
        if Kjj is not None and (np.trace(Kjj) < 0.0 or np.linalg.det(Kjj) < 0.0):
            return False, ("reached an unstable equilibrium: the journal's static stiffness (pads "
                           "condensed) has an eigenvalue with a negative real part")
        return True, "converged"
    onset = onset_pads(model, X, unloaded) if tilt_idx is not None else []
    if onset:
        return False, (f"no unique linearisation: pad(s) {onset} are at the onset of loading (their "
                       f"film is parallel to the journal), where the film force is not differentiable")
    return False, (f"no unique equilibrium: the film has no static stiffness along "
                   f"({weak[0]:+.3f}, {weak[1]:+.3f}): the journal is free to move that way")


def _verdict_margin(nw: _Newton, Kt: np.ndarray, unloaded: np.ndarray, tilt_idx: np.ndarray | None) -> float:
    """How far the checks of :func:`_check_solution` on the stiffness ``Kt`` are from another
    verdict, relative to its size: the smallest loaded tilt stiffness over the largest entry of its
    row (coordinates scaled, see :class:`_Newton`), and the condensed journal stiffness' smallest
    singular value and smallest |real part| of an eigenvalue over its largest singular value.
    A stiffness that is off by a small fraction ε of its size gives the same verdicts if this
    exceeds ε (0 where the checks cannot be done)."""
    margins = [np.inf]
    if tilt_idx is not None and (~unloaded).any():
        A = Kt * (nw.scale_x[None, :] / nw.scale_r[:, None])
        rows = tilt_idx[~unloaded]
        size = np.abs(A[rows]).max(axis=1)
        margins.append(float(np.min(np.abs(A[rows, rows]) / np.where(size > 0.0, size, np.inf))))
    Kjj = _condensed_journal(Kt, np.nonzero(np.all(Kt[2:] == 0.0, axis=1))[0] + 2)
    if Kjj is None:
        return 0.0
    sv = np.linalg.svd(Kjj, compute_uv=False)
    if not sv[0] > 0.0:
        return 0.0
    margins += [sv[-1] / sv[0], float(np.min(np.abs(np.linalg.eigvals(Kjj).real))) / sv[0]]
    return float(min(margins))


def _soft_direction(K: np.ndarray, drop: np.ndarray, ratio: float = 1e-6) -> np.ndarray | None:
    """Unit journal direction (2,) in which the statically condensed stiffness vanishes, else None.

    The pad coordinates (all but the ``drop``ped rows of unloaded pads) are condensed out at zero
    frequency: K_jj − K_jp K_pp⁻¹ K_pj. A smallest singular value below ``ratio`` times the largest
    means the load is carried only by pads whose forces are parallel (e.g. a load-on-pad bearing
    whose other pads carry nothing): the equilibrium is a continuum, not a point.
    """
    Kjj = _condensed_journal(K, drop)
    if Kjj is None:
        return None
    _, sv, vt = np.linalg.svd(Kjj)
    if sv[0] > 0.0 and sv[-1] < ratio * sv[0]:
        v = vt[-1]
        return v * np.sign(v[np.argmax(np.abs(v))])
    return None


def _condensed_journal(K: np.ndarray, drop: np.ndarray) -> np.ndarray | None:
    """K_jj − K_jp K_pp⁻¹ K_pj (2, 2): the journal stiffness with the pad coordinates (all but the
    ``drop``ped rows) condensed out at zero frequency; None if K_pp is singular."""
    keep = np.setdiff1d(np.arange(2, K.shape[0]), drop)
    if not keep.size:
        return K[:2, :2]
    try:
        return K[:2, :2] - K[:2, keep] @ np.linalg.solve(K[np.ix_(keep, keep)], K[keep, :2])
    except np.linalg.LinAlgError:
        return None


def _film_force_scale(model: BearingModel, cond: FilmConditions) -> float:
    """μ U L R²/C² — the hydrodynamic force scale [N], used when the load is zero."""
    b = model.bearing
    mu = float(np.mean(cond.viscosity))
    return mu * cond.surface_speed * b.pads.width * b.journal_radius**2 / b.assembled_clearance**2
