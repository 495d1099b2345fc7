"""Crosswind discontinuity-capturing diffusion of the film energy equation (optional, Codina 1993
type; docs/theory/energy.md §5): κ_dc = ½ max(0, C_dc − 1/Pe) h̃ |R|/(ρc_p h |∇T|) across the
streamlines, R the strong residual. Nonlinear in T, so a solve with it is a relaxed Picard
iteration that re-factorises the operator every step."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from tpjb.fem.assembly import Assembler
from tpjb.film.energy.assembly import Fields, source_density
from tpjb.film.energy.solution import OilThermal


def dc_setup(g: Fields, oil: OilThermal, c_dc: float, pressure_work: float) -> None:
    """Add to the group ``g`` the arrays of the crosswind diffusion: the strong operator ``dc_L``,
    the source ``dc_src``, the crosswind projector ``dc_P``, the length ``dc_len`` and the factor
    ``dc_alpha`` = max(0, C_dc − 1/Pe)."""
    rc, k = oil.rho_cp, oil.conductivity
    N, dN, hq, q = g["N"], g["dN"], g["h"], g["q"]
    sigma = g["sigma_inj"] + g["alpha"]
    adv = rc * np.einsum("eqd,eqbd->eqb", q, dN)
    Lb = adv - k * hq[..., None] * g["lap"] - k * np.einsum("eqd,eqbd->eqb", g["gh"], dN)
    g["dc_L"] = Lb + sigma[..., None] * N[None, :, :]
    g["dc_src"] = source_density(g, pressure_work)
    a = q / hq[..., None]
    amag = np.linalg.norm(a, axis=-1)
    shat = a / np.maximum(amag, 1e-300)[..., None]
    g["dc_P"] = np.eye(2)[None, None] - np.einsum("eqi,eqj->eqij", shat, shat)
    sgrad = np.abs(np.einsum("eqd,eqDd->eqD", shat, g["Jinv"]))
    # crosswind length: the element size across the streamline, halved (quadratic element)
    cw = np.stack([-shat[..., 1], shat[..., 0]], -1)
    cgrad = np.abs(np.einsum("eqd,eqDd->eqD", cw, g["Jinv"]))
    g["dc_len"] = 1.0 / np.maximum(cgrad.max(axis=-1), 1e-300)
    ht = 1.0 / np.maximum(sgrad.max(axis=-1), 1e-300)
    pe = amag * ht / (2.0 * k / rc)
    g["dc_alpha"] = np.maximum(0.0, c_dc - 1.0 / np.maximum(pe, 1e-300))


def dc_iterate(T: np.ndarray, Td: np.ndarray, rhs: np.ndarray, *, groups: list[Fields], conn: np.ndarray,
               K: sp.csr_matrix, asm: Assembler, free: np.ndarray, dirichlet: np.ndarray, oil: OilThermal,
               iterations: int, tolerance: float) -> tuple[np.ndarray, dict[str, float]]:
    """Picard iteration (relaxed by ½) of the operator ``K`` plus the crosswind diffusion, from
    ``T`` [°C] with Dirichlet values ``Td``, until max |ΔT| < ``tolerance`` [K] or ``iterations``.

    Returns the field and ``{"iterations", "last_change_k"}``.
    """
    rc = oil.rho_cp
    n_it, dmax = 0, np.inf
    for n_it in range(1, iterations + 1):  # noqa: B007 (count reported below)
        Ke = np.zeros((conn.shape[0], 8, 8))
        for g in groups:
            Te = T[conn[g["elems"]]]
            R = np.einsum("eqb,eb->eq", g["dc_L"], Te) - g["dc_src"]
            gT = np.einsum("eqad,ea->eqd", g["dN"], Te)
            gn = np.sqrt(np.einsum("eqi,eqij,eqj->eq", gT, g["dc_P"], gT))
            gfull = np.linalg.norm(gT, axis=-1)
            kdc = 0.5 * g["dc_alpha"] * g["dc_len"] * np.abs(R) / (rc * g["h"]) \
                / np.maximum(gfull, 1e-12)
            kdc = np.where(gn > 0, kdc, 0.0)
            Ke[g["elems"]] = np.einsum("eq,eqad,eqij,eqbj->eab", rc * g["h"] * kdc * g["wdet"],
                                       g["dN"], g["dc_P"], g["dN"])
        Kdc = asm.matrix(Ke)
        A = (K + Kdc).tocsr()
        Aff = A[free][:, free].tocsc()
        Afd = A[free][:, dirichlet]
        Tn = T.copy()
        Tn[free] = spla.spsolve(Aff, rhs[free] - Afd @ Td)
        Tn = 0.5 * (T + Tn)
        dmax = float(np.abs(Tn - T).max())
        T = Tn
        if dmax < tolerance:
            break
    return T, {"iterations": float(n_it), "last_change_k": dmax}
