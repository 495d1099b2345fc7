"""Control coefficients of an actively lubricated bearing: the linear sensitivity of the film forces to
each pad's injection pressure.

The injection enters the modified Reynolds equation as the reaction term a p and the source a P_inj
over the holes, a = 3 ΣF_i/(μ_inj l0) (:mod:`tpjb.film.reynolds`). The static operator does not
depend on P_inj, so at fixed coordinates (fixed film thickness, viscosity and cavitation set) the
pressure is affine in every pad's injection pressure, and its derivative solves the static operator
— already factorised at the equilibrium — with the hole source of that pad alone:

    ∫ h³/μ ∇w·∇(∂p/∂P_k) + ∫ a w ∂p/∂P_k = ∫ a w   on pad k,   ∂p/∂P_k = 0 on the other pads,

multiplied by the cavitation mask like the displacement and velocity perturbations. The control
coefficients are the generalised film forces of these fields,

    B[i, k] = ∂Q_i/∂P_inj,k = ∫ (∂p/∂P_k) g_i dA     [N/Pa for the journal, N m/Pa for tilts],

with Q the film force on the journal and the generalised forces on the pad coordinates
(:mod:`tpjb.bearing.model`), rows in ``dofs`` order, one column per pad.

At a fixed load the static balance R(X, P) = Q(X, P) + F_ext − K_s X = 0 gives
dR = −(K_film + K_s) dX + B dP = 0, hence the *equilibrium* sensitivity

    ∂X/∂P = K⁻¹ B,   K = K_film + K_s (the full stiffness, pad equations included),

which is the "−K⁻¹ B" of the usual f = f0 − K q + B P form written with B = ∂Q/∂P.

Every solver result with injection holes carries its control coefficients
(``BearingResult.control``, from :func:`result_control` where the result is assembled), computed at
its own converged film state — for ``thd`` and ``ethd`` at the converged viscosity field and the
thermally and elastically deformed film thickness of the last equilibrium, with the temperatures
frozen: the same state and the same perturbation convention as the thermal model's K and C (the
temperature, viscosity, thermal growth and distortion do not respond to the perturbation; the
elastic pad coordinates are rows of B like the tilts). They enter the result's JSON as
``B_inj_full``, ``B_inj_dofs``, ``B_inj_pads`` and ``dX_dp_inj_full``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from tpjb.bearing.equilibrium import FilmConditions, film_state
from tpjb.bearing.model import BearingModel
from tpjb.film.reynolds import FilmState


@dataclass(frozen=True)
class ControlCoefficients:
    """Sensitivity of a bearing's film forces to each pad's injection pressure.

    Attributes
    ----------
    dofs : coordinate names, ``("x", "y", "pad1_tilt", ...)`` (rows of ``B``).
    B : (n_dofs, n_pads) ∂Q_i/∂P_inj,k at fixed coordinates [N/Pa; N m/Pa for tilts; N/Pa for
        bending modes].
    K : (n_dofs, n_dofs) full static stiffness K_film + K_s at the same point [N/m ...].
    """

    dofs: tuple[str, ...]
    B: np.ndarray
    K: np.ndarray

    @property
    def n_pads(self) -> int:
        return int(self.B.shape[1])

    @property
    def journal(self) -> np.ndarray:
        """(2, n_pads) journal-force rows of ``B`` [N/Pa]."""
        return self.B[:2]

    def equilibrium_sensitivity(self) -> np.ndarray:
        """∂X/∂P_inj,k at fixed load, (n_dofs, n_pads) [m/Pa; rad/Pa for tilts]: K⁻¹ B.

        Pads whose tilt row of K is zero (unloaded, frozen tilt) are kept at their tilt.
        """
        act = ~np.all(self.K == 0.0, axis=1)
        out = np.zeros_like(self.B)
        out[act] = np.linalg.solve(self.K[np.ix_(act, act)], self.B[act])
        return out

    def condensed(self) -> tuple[np.ndarray, np.ndarray]:
        """The statically condensed 2×2 stiffness and 2×n_pads control matrix of the journal.

        Eliminating the pad coordinates at zero frequency (pad equations K_ss s + K_su u = B_s P):
        K_red = K_uu − K_us K_ss⁻¹ K_su, B_red = B_u − K_us K_ss⁻¹ B_s [N/m, N/Pa].
        """
        K, B = self.K, self.B
        s = np.arange(2, K.shape[0])
        s = s[~np.all(K[s] == 0.0, axis=1)]
        if s.size == 0:
            return K[:2, :2].copy(), B[:2].copy()
        Kss = K[np.ix_(s, s)]
        Kus = K[:2][:, s]
        Kred = K[:2, :2] - Kus @ np.linalg.solve(Kss, K[s][:, :2])
        Bred = B[:2] - Kus @ np.linalg.solve(Kss, B[s])
        return Kred, Bred

    def mirrored(self, signs: np.ndarray) -> ControlCoefficients:
        """The coefficients in a mirrored frame, coordinate i multiplied by ``signs[i]`` (±1; a
        clockwise bearing solved as its mirror image: y → −y, tilt → −tilt)."""
        S = np.asarray(signs, dtype=float)
        return ControlCoefficients(dofs=self.dofs, B=S[:, None] * self.B, K=S[:, None] * self.K * S[None, :])

    def to_json_dict(self) -> dict[str, Any]:
        """JSON keys: ``B_inj_full`` (rows ``dofs``, columns pads) [N/Pa, N m/Pa] and the names."""
        return {"B_inj_full": self.B.tolist(), "B_inj_dofs": list(self.dofs),
                "B_inj_pads": [f"pad{k + 1}" for k in range(self.n_pads)],
                "dX_dp_inj_full": self.equilibrium_sensitivity().tolist()}


def pressure_sensitivity(model: BearingModel, state: FilmState) -> np.ndarray:
    """∂p/∂P_inj,k nodal fields (n_pads, n_pads, n_nodes) [Pa/Pa]: [k] is the field of pad k's pressure.

    Solves the static operator of ``state`` (its factorisation, with the cavitated unknowns of a
    Reynolds solution held at zero) with the hole source of one pad at a time, then applies the
    cavitation mask. Zero when the bearing has no holes.
    """
    rs = model.reynolds
    P, n = rs.n_pads, rs.mesh.n_nodes
    out = np.zeros((P, P, n))
    if rs.holes is None or state.injection is None:
        return out
    a = state.injection.reaction
    nf = rs.n_free
    nodes = rs.free                                             # free nodes of one pad
    rhs = np.zeros((P * nf, P))
    for k in range(P):
        rhs[rs.local_map[nodes] + k * nf, k] = a * rs.holes.F_load[nodes]
    rhs[~state.free] = 0.0
    x = state.factor.solve(rhs)
    keep = rs.global_map >= 0
    for k in range(P):
        field = np.zeros(P * n)
        field[keep] = x[rs.global_map[keep], k]
        out[k] = field.reshape(P, n) * state.mask
    return out


def injection_sensitivity(model: BearingModel, state: FilmState,
                          K_film: np.ndarray | None = None) -> ControlCoefficients:
    """Control coefficients B = ∂Q/∂P_inj (one column per pad) at a static film state.

    Parameters
    ----------
    model : the discrete bearing (:class:`~tpjb.bearing.model.BearingModel`).
    state : the film state at the point, e.g. ``Equilibrium.state`` or
        :func:`tpjb.bearing.equilibrium.film_state` at the equilibrium coordinates.
    K_film : film stiffness at the same state (computed when None) [N/m ...].
    """
    dp = pressure_sensitivity(model, state)
    B = np.stack([model.forces_of(dp[k]) for k in range(model.n_pads)], axis=1)
    Kf = model.film_stiffness(state) if K_film is None else np.asarray(K_film, dtype=float)
    return ControlCoefficients(dofs=model.dofs, B=B, K=Kf + np.diag(model.structural_stiffness))


def result_control(model: BearingModel, state: FilmState | None, K_film: np.ndarray | None,
                   signs: np.ndarray) -> ControlCoefficients | None:
    """The control coefficients a solver result carries (None without injection holes or film state).

    ``state`` and ``K_film`` are the film state and film stiffness the result's K and C come from
    (isothermal: the equilibrium; THD/ETHD: the last equilibrium of the thermal loop, viscosity and
    film deformation frozen); ``signs`` maps the solver's frame to the result's
    (:meth:`ControlCoefficients.mirrored`).
    """
    if state is None or state.injection is None or model.reynolds.holes is None:
        return None
    return injection_sensitivity(model, state, K_film).mirrored(signs)


def film_state_pad_pressures(model: BearingModel, X: np.ndarray, cond: FilmConditions,
                             pressures: np.ndarray) -> FilmState:
    """Film state with a different injection pressure on each pad (``pressures`` (n_pads,) [Pa]).

    The pads' films are uncoupled (one block per pad), so each pad's field is taken from a solve at
    its own pressure; the static operator, hence the factorisation, does not depend on P_inj. Only
    for ``gumbel`` and ``none`` cavitation (the Reynolds active set would differ per pressure).
    """
    if cond.injection is None:
        raise ValueError("film_state_pad_pressures: the film conditions have no injection")
    if cond.cavitation == "reynolds":
        raise ValueError("film_state_pad_pressures: per-pad pressures need 'gumbel' or 'none' cavitation")
    pressures = np.asarray(pressures, dtype=float)
    if pressures.shape != (model.n_pads,):
        raise ValueError(f"pressures has shape {pressures.shape}, expected ({model.n_pads},)")
    base = None
    p, p_raw, mask = None, None, None
    for value in np.unique(pressures):
        inj = replace(cond.injection, pressure=float(value))      # the same orifice at this pressure
        st = film_state(model, X, replace(cond, injection=inj))
        if base is None:
            base, p, p_raw, mask = st, st.p.copy(), st.p_raw.copy(), st.mask.copy()
        sel = pressures == value
        p[sel], p_raw[sel], mask[sel] = st.p[sel], st.p_raw[sel], st.mask[sel]
    return replace(base, p=p, p_raw=p_raw, mask=mask, cache={})


def control_coefficients(result, *, viscosity_pa_s: float | None = None, basis=None) -> ControlCoefficients:
    """Control coefficients at the equilibrium of a :func:`tpjb.bearing.solve.solve_point` result, in
    the result's frame (clockwise bearings mirrored back: y → −y, tilt → −tilt).

    A result that carries them (``result.control``, every physics: computed at its own film state)
    returns those, and ``viscosity_pa_s`` and ``basis`` are not used. Otherwise (an isothermal result
    built elsewhere) the film state is rebuilt at the result's coordinates with the viscosity
    ``viscosity_pa_s`` (default μ(T_supply), as ``solve_point``); a thermal result without them is
    refused (its viscosity field is not kept).
    """
    from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis
    from tpjb.bearing.point import bearing_model, mirrored

    b = result.bearing
    if b.injection is None:
        raise ValueError("control_coefficients: the bearing has no injection holes")
    if getattr(result, "control", None) is not None:
        return result.control
    if result.physics != "isothermal":
        raise ValueError(f"control_coefficients: physics {result.physics!r} results carry no film state; "
                         "only isothermal results can be rebuilt")
    m = int(result.pad_coordinates.shape[1]) if result.pad_coordinates.ndim == 2 else 0
    modes = None
    if b.pads.type == "tilting" and (m > 1 or basis is not None):
        modes = pad_modes_from_basis(b, basis or pad_basis_for(b, m), m)
    solved, sign = (mirrored(b), -1.0) if b.rotation == "cw" else (b, 1.0)
    model = bearing_model(solved, "fine", modes)
    S = np.ones(model.n_coords)
    if sign < 0:
        S[1] = -1.0
        S[[i for i, nm in enumerate(model.dofs) if nm.endswith("_tilt")]] = -1.0
    X = S * np.concatenate([result.journal_position, np.ravel(result.pad_coordinates)])
    mu = (float(b.oil.viscosity(b.oil.supply_temperature_c)) if viscosity_pa_s is None
          else float(viscosity_pa_s))
    inj = b.injection_state(result.operating.injection_pressure)
    cond = FilmConditions(surface_speed=result.operating.speed * b.journal_radius, viscosity=mu,
                          injection=inj, cavitation=result.cavitation)
    return injection_sensitivity(model, film_state(model, X, cond)).mirrored(S)
