"""Element assembly of the thickness-averaged film energy equation: fields at the quadrature
points, Galerkin + SUPG element matrices, and the factorisation (docs/theory/energy.md §2, §5).

    ρc_p q·∇T − ∇·(k_c h ∇T) + σ (T − T_inj) + α (T − T_w) = Φ + λ_pw p w + s,
    σ = χ (ρc_p w⁺ + 2k_c/h),  α = α_w + α_p + α_j (+ ρc_p h/Δt for a time step)

SUPG weighting τ (a·∇N_a) of the full residual, a = q/h, Brooks–Hughes τ = (h̃/2|a|)(coth Pe − 1/Pe),
Pe = |a|h̃/(2κ), κ = k_c/(ρc_p), h̃ = (element length along a)/2 for the quadratic element, limited by
the reaction (τ ← τ/(1 + τσ/ρc_p h)). Everything is vectorised over the elements of a group.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from tpjb.film.energy.options import FilmWalls, TimeStep
from tpjb.film.energy.solution import OilThermal
from tpjb.film.injection import PadInjection

Fields = dict[str, np.ndarray]


@dataclass(frozen=True)
class FrozenFilm:
    """The film the energy equation is solved on (nodal, from the Reynolds solution).

    Attributes
    ----------
    h : film thickness [m]. p : pressure [Pa]. p_inj : pressure in the orifice law [Pa].
    log_mu : ln μ [ln(Pa s)] (interpolated between nodes). U : journal surface speed [m/s].
    """

    h: np.ndarray
    p: np.ndarray
    p_inj: np.ndarray
    log_mu: np.ndarray
    U: float


def gauss_fields(base: Fields, film: FrozenFilm, oil: OilThermal, injection: PadInjection | None,
                 walls: FilmWalls, step: TimeStep | None,
                 source: Callable[[np.ndarray, np.ndarray], np.ndarray] | None) -> Fields:
    """Coefficients and sources at the quadrature points of one element group (``base`` from
    :func:`tpjb.film.energy.geometry.mesh_geometry`); ``walls`` and ``step`` hold nodal values.

    The nodal fields reach the points in one gather and one matrix product, their gradients in one
    batched product with the group's stacked shape-function gradients."""
    conn, N, xq = base["conn"], base["N"], base["xq"]
    ne, nq = base["wdet"].shape
    U = film.U
    nodal = [film.h, film.p, film.log_mu, walls.wall_htc, walls.T_wall_c, walls.T_pad_c,
             film.p_inj if injection is not None else None,
             step.T_previous_c if step is not None else None]
    used = [v for v in nodal if v is not None]
    at = iter(np.stack(used)[:, conn] @ N.T)                # (k, ne, nq)
    hq, pq, log_muq, alpha_w, T_wall, Tp = (next(at) for _ in range(6))
    grads = (base["dNt"] @ np.stack([film.h[conn], film.p[conn]], axis=-1)).reshape(ne, nq, 2, 2)
    gh, gp = grads[..., 0], grads[..., 1]
    muq = np.exp(log_muq)
    c = hq**3 / (12.0 * muq)
    q = np.stack([0.5 * U * hq - c * gp[..., 0], -c * gp[..., 1]], axis=-1)
    if injection is not None:
        w = injection.state.velocity(next(at), base["F"])
        chi = base["chi"]
        T_inj = injection.temperature_c
    else:
        w = np.zeros_like(hq)
        chi = np.zeros_like(hq)
        T_inj = 0.0
    wplus = np.maximum(w, 0.0)
    k = oil.conductivity
    sigma_inj = chi * (oil.rho_cp * wplus + 2.0 * k / hq)
    alpha_p = walls.pad_nusselt * k / hq
    alpha_j = walls.journal_nusselt * k / hq
    if step is not None:
        alpha_t = oil.rho_cp * hq / step.dt
        T_prev = next(at)
    else:
        alpha_t = np.zeros_like(hq)
        T_prev = np.zeros_like(hq)
    alpha = alpha_w + alpha_p + alpha_j + alpha_t
    alphaT = alpha_w * T_wall + alpha_p * Tp + alpha_j * walls.T_journal_c + alpha_t * T_prev
    Tw = alphaT / np.where(alpha > 0.0, alpha, 1.0)        # effective wall temperature
    phi_shear = muq * U**2 / hq
    phi_pois = c * (gp[..., 0] ** 2 + gp[..., 1] ** 2)
    phi_jet = (4.0 / 3.0) * muq / hq * w**2
    s = source(xq[..., 0], xq[..., 1]) if source is not None else np.zeros_like(hq)
    return dict(elems=base["elems"], N=N, dN=base["dN"], dNx=base["dNx"], dNz=base["dNz"],
                wdet=base["wdet"], lap=base["lap"], Jinv=base["Jinv"], affine=base.get("affine"),
                xq=xq, h=hq, gh=gh,
                p=pq, gp=gp, mu=muq, q=q, w=w, chi=chi, T_inj=np.asarray(T_inj),
                sigma_inj=sigma_inj, alpha=alpha, Tw=Tw, alpha_j=alpha_j, alpha_p=alpha_p,
                alpha_t=alpha_t, T_prev=T_prev,
                phi_shear=phi_shear, phi_pois=phi_pois,
                phi_jet=phi_jet, s=s)


def source_density(g: Fields, pressure_work: float) -> np.ndarray:
    """Right-hand side at the quadrature points [W/m²]: Φ + λ_pw p w + σ T_inj + α T_w + s."""
    return (g["phi_shear"] + g["phi_pois"] + g["phi_jet"] + pressure_work * g["p"] * g["w"]
            + g["sigma_inj"] * g["T_inj"] + g["alpha"] * g["Tw"] + g["s"])


def element_system(g: Fields, oil: OilThermal, pressure_work: float,
                   stabilisation: str) -> tuple[np.ndarray, np.ndarray]:
    """Element matrices (e, 8, 8) and load vectors (e, 8) of one group: Galerkin convection,
    conduction and reaction, plus the SUPG terms when ``stabilisation == "supg"``; for rectangular
    elements (``g["affine"]``) by :func:`affine_element_system`."""
    if g.get("affine") is not None:
        return affine_element_system(g, oil, pressure_work, stabilisation)
    rc, k = oil.rho_cp, oil.conductivity
    N, wdet, hq, q = g["N"], g["wdet"], g["h"], g["q"]
    dNx, dNz = g["dNx"], g["dNz"]
    sigma = g["sigma_inj"] + g["alpha"]
    src = source_density(g, pressure_work)
    adv = rc * (q[..., 0:1] * dNx + q[..., 1:2] * dNz)   # ρc_p q·∇N_b (e, q, b)
    reaction = sigma[..., None] * N[None]                              # σ N_b (e, q, b)
    # Galerkin: convection and reaction, conduction (batched matrix products over elements)
    Ke = (N.T[None] * wdet[:, None, :]) @ (adv + reaction)
    kw = (k * hq * wdet)[:, None, :]
    Ke += (np.swapaxes(dNx, 1, 2) * kw) @ dNx + (np.swapaxes(dNz, 1, 2) * kw) @ dNz
    fe = (src * wdet) @ N
    if stabilisation == "supg":
        tau = supg_tau(g, sigma, oil)
        a = q / hq[..., None]
        wa = a[..., 0:1] * dNx + a[..., 1:2] * dNz                     # a·∇N_a (e, q, a)
        # strong operator on N_b: ρc q·∇N_b − k h ∇²N_b − k ∇h·∇N_b + σ N_b
        Lb = (adv - k * hq[..., None] * g["lap"]
              - k * (g["gh"][..., 0:1] * dNx + g["gh"][..., 1:2] * dNz) + reaction)
        tw = (tau * wdet)[..., None]
        Ke += np.swapaxes(wa * tw, 1, 2) @ Lb
        fe += ((tau * src * wdet)[:, None, :] @ wa)[:, 0]
    return Ke, fe


def affine_element_system(g: Fields, oil: OilThermal, pressure_work: float,
                          stabilisation: str) -> tuple[np.ndarray, np.ndarray]:
    """:func:`element_system` for rectangular elements: ∇N = (i_y ∂_ξN, i_z ∂_ηN) with i_y, i_z
    constant per element, so every term is a point coefficient times a fixed reference product
    (:func:`tpjb.film.energy.geometry.affine_products`) and the element matrices of the group are
    one matrix product (e, 15 nq) @ (15 nq, 64)."""
    rc, k = oil.rho_cp, oil.conductivity
    aff = g["affine"]
    iy, iz = aff["iy"][:, None], aff["iz"][:, None]
    wdet, hq, q, gh = g["wdet"], g["h"], g["q"], g["gh"]
    sigma = g["sigma_inj"] + g["alpha"]
    src = source_density(g, pressure_work) * wdet
    khw = k * hq * wdet
    coef = [rc * q[..., 0] * iy * wdet, rc * q[..., 1] * iz * wdet, sigma * wdet, khw * iy**2, khw * iz**2]
    load = [src]
    nq = wdet.shape[1]
    if stabilisation == "supg":
        tau = supg_tau(g, sigma, oil)
        tw = tau * wdet
        a_y, a_z = q[..., 0] / hq * iy, q[..., 1] / hq * iz      # a·∇N_a = a_y ∂_ξN_a + a_z ∂_ηN_a
        # strong operator L N_b = b_y ∂_ξN_b + b_z ∂_ηN_b − k h (i_y² N_ξξ + i_z² N_ηη) + σ N_b
        trial = [(rc * q[..., 0] - k * gh[..., 0]) * iy, (rc * q[..., 1] - k * gh[..., 1]) * iz,
                 -k * hq * iy**2, -k * hq * iz**2, sigma]
        coef += [tw * a * t for a in (a_y, a_z) for t in trial]
        load += [tau * a_y * src, tau * a_z * src]
    else:
        load += [np.zeros_like(src)] * 2
    Ke = (np.concatenate(coef, axis=1) @ aff["products"][:len(coef) * nq]).reshape(-1, 8, 8)
    return Ke, np.concatenate(load, axis=1) @ aff["loads"]


def supg_tau(g: Fields, sigma: np.ndarray, oil: OilThermal) -> np.ndarray:
    """Brooks–Hughes τ [s m²/m² per (ρc_p h)] at the quadrature points, limited by the reaction σ."""
    rc, k = oil.rho_cp, oil.conductivity
    a = g["q"] / g["h"][..., None]
    amag = np.sqrt(a[..., 0] ** 2 + a[..., 1] ** 2)
    inv = 1.0 / np.maximum(amag, 1e-300)
    sx, sz = a[..., 0] * inv, a[..., 1] * inv
    # element length along the streamline, 2/max(|s·∇ξ|, |s·∇η|), halved for the quadratic element
    Jinv = g["Jinv"]
    sgrad = np.maximum(np.abs(sx * Jinv[..., 0, 0] + sz * Jinv[..., 0, 1]),
                       np.abs(sx * Jinv[..., 1, 0] + sz * Jinv[..., 1, 1]))
    length = 2.0 / np.maximum(sgrad, 1e-300)
    ht = 0.5 * length
    kappa = k / rc
    pe = amag * ht / (2.0 * kappa)
    tau = np.where(amag > 0, ht / (2.0 * np.maximum(amag, 1e-300)) * xi_coth(pe), ht**2 / (12 * kappa))
    return tau / (1.0 + tau * sigma / (rc * g["h"]))


def xi_coth(pe: np.ndarray) -> np.ndarray:
    """coth(Pe) − 1/Pe, stable for small and large Pe."""
    out = np.empty_like(pe)
    small = pe < 1e-3
    out[small] = pe[small] / 3.0
    big = ~small
    pb = pe[big]
    out[big] = np.where(pb > 30.0, 1.0, 1.0 / np.tanh(np.minimum(pb, 30.0))) - 1.0 / pb
    return out


def factorise(A: sp.spmatrix):
    """SuperLU factors of the energy operator. Its sparsity pattern is symmetric (it is the mesh's)
    and the operator is close to diagonally dominant, so minimum degree on A + Aᵀ with diagonal
    pivoting preferred (threshold 0.1) fills about 20 % less than the default column ordering and
    factorises about 30 % faster on the paper mesh (4.0 against 5.7 ms, scaled residuals ~1e-17)."""
    return spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.1,
                     options={"SymmetricMode": True})

