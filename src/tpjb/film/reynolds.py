"""Modified Reynolds equation with injection, Q8 film mesh (paper eqs. 1, 2, 4; docs/theory/reynolds.md).

Strong form, with a = 3 ΣF_i/(μ_inj l0) (see :mod:`tpjb.film.injection`):

    ∂ȳ(h³/μ ∂ȳp) + ∂z̄(h³/μ ∂z̄p) − a p = 6U ∂ȳh + 12 ∂t h − a P_inj

(+12 ∂t h: the paper prints −12; continuity gives +, docs/theory/reynolds.md). Weak form (w = 0 on the
ambient edges, natural on the symmetry plane):

    ∫ h³/μ ∇w·∇p + ∫ a w p = ∫ 6U h ∂ȳw − ∫ 12 w ∂t h + ∫ a w P_inj.

All pads of a bearing share one mesh and are solved as one block-diagonal system (one factorisation).
Cavitation: ``none`` keeps the full-film (Sommerfeld) solution, negative pressures included (for
verification); ``gumbel`` solves the full-film problem and clips p < 0 in every integral (the
linearisation masks with H(p0), docs/theory/reynolds.md); ``reynolds`` (Swift–Stieber) solves the
complementarity problem p ≥ 0, Kp − f ≥ 0, pᵀ(Kp − f) = 0 by a primal–dual active-set method and
solves the perturbations with p = 0 on the cavitated set.

Perturbation (docs/theory/coefficients.md), for a film-thickness sensitivity g = ∂h/∂q:

    displacement:  ∫ h³/μ ∇w·∇p_q + ∫ a w p_q = ∫ 6U g ∂ȳw − ∫ 3h²g/μ ∇w·∇p0
    velocity:      ∫ h³/μ ∇w·∇p_q̇ + ∫ a w p_q̇ = −∫ 12 w g

Both reuse the factorisation of the static operator.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tpjb.fem import q8
from tpjb.fem.assembly import Assembler, element_gradients
from tpjb.fem.banded import BandedAssembler, BandedCholesky, band_from_flat, band_matvec, band_slot
from tpjb.fem.quadrature import gauss_square
from tpjb.film.injection import HoleIntegrals, InjectionState
from tpjb.mesh.film import FilmMesh

CAVITATION_MODELS = ("gumbel", "reynolds", "none")


@dataclass
class FilmState:
    """Static film solution on all pads, with the factorised operator kept for perturbations.

    Attributes
    ----------
    p : (P, n) nodal pressure used in every integral [Pa] (Gumbel: clipped at 0).
    p_raw : (P, n) pressure solving the linear problem (Gumbel: unclipped; Reynolds: = p).
    mask : (P, n) 1 where the film carries pressure (H(p0) for Gumbel, the active set for Reynolds).
    h : (P, n) nodal film thickness [m]; h_g, mu_g at the Gauss points.
    """

    p: np.ndarray
    p_raw: np.ndarray
    mask: np.ndarray
    h: np.ndarray
    h_g: np.ndarray
    mu_g: np.ndarray
    U: float
    free: np.ndarray              # (n_red,) bool, unknowns not held at p = 0 by cavitation
    factor: BandedCholesky        # of the static operator with the cavitated unknowns decoupled
    Ke: np.ndarray | None         # (P*ne, 8, 8) diffusion element matrices (None: from h_g, mu_g)
    fe: np.ndarray                # (P*ne, 8) Couette element vectors
    injection: InjectionState | None
    active_set_iterations: int = 0
    cache: dict = field(default_factory=dict)


class ReynoldsSystem:
    """The Reynolds problem of ``n_pads`` identical pad films on one mesh.

    Everything that depends on the mesh only — Gauss data, the sparsity pattern, the mass matrix
    and the hole integrals — is computed here once.
    """

    def __init__(self, mesh: FilmMesh, n_pads: int, holes: HoleIntegrals | None = None) -> None:
        self.mesh = mesh
        self.n_pads = int(n_pads)
        pts, wts = gauss_square(3)
        self.N = q8.shape(pts)                                         # (nq, 8)
        self.dN, detJ = element_gradients(mesh.nodes, mesh.conn, q8.shape_derivatives(pts))
        self.wdet = detJ * wts                                         # (ne, nq)
        n, P = mesh.n_nodes, self.n_pads
        free = np.ones(n, dtype=bool)
        free[mesh.dirichlet] = False
        # number the free nodes of a pad along the mesh's short direction (smallest band)
        gi = mesh.grid_index
        ij = np.argwhere(gi >= 0)                                      # (i, j), i-major
        if gi.shape[0] < gi.shape[1]:
            ij = ij[np.lexsort((ij[:, 0], ij[:, 1]))]                  # j-major instead
        ordered = gi[ij[:, 0], ij[:, 1]]
        ordered = ordered[free[ordered]]
        self.free = np.sort(ordered)
        nf = ordered.size
        local_map = -np.ones(n, dtype=np.int64)
        local_map[ordered] = np.arange(nf)
        self.local_map = local_map
        gmap = (local_map[None, :] + nf * np.arange(P)[:, None])
        gmap[:, local_map < 0] = -1
        self.global_map = gmap.ravel()                                 # (P*n,) → system index
        self.n_free = nf
        conn_all = (mesh.conn[None, :, :] + n * np.arange(P)[:, None, None]).reshape(-1, 8)
        self.conn_all = conn_all
        self.band = BandedAssembler(self.global_map[conn_all], P * nf)
        NN = (self.N[:, :, None] * self.N[:, None, :]).reshape(len(wts), 64)
        Me = (self.wdet @ NN).reshape(-1, 8, 8)
        self.mass = Assembler(mesh.conn, n).matrix(Me)                 # ∫ N_a N_b dA, one pad
        # ∇N_a·∇N_b at the Gauss points, so the operator is one batched product per solve
        self._grad_pairs = np.matmul(self.dN, self.dN.transpose(0, 1, 3, 2)).reshape(
            mesh.n_elements, len(wts), 64)
        self._couette = self.wdet[..., None] * self.dN[..., 0]         # (ne, nq, 8)
        ne, nq = mesh.n_elements, len(wts)
        # element-batched operators: (ne, nq·2, 8) nodal → gradient, (ne, nq·8, 8) nodal → ∇N_a·∇p
        self._dN_rows = np.ascontiguousarray(self.dN.transpose(0, 1, 3, 2)).reshape(ne, nq * 2, 8)
        self._pairs_rows = self._grad_pairs.reshape(ne, nq * 8, 8)
        # the operator's upper band straight from the 36 element pairs a ≤ b (a symmetric Ke has
        # each off-diagonal pair twice, and the band keeps one): slots, with a dump for Dirichlet
        a_up, b_up = np.triu_indices(8)
        self._pairs_upper = np.ascontiguousarray(self._grad_pairs.reshape(ne, nq, 8, 8)[:, :, a_up, b_up])
        sys_conn = self.global_map[conn_all]
        r, c = sys_conn[:, a_up], sys_conn[:, b_up]
        lo, hi = np.minimum(r, c), np.maximum(r, c)
        kd, n_sys = self.band.kd, P * nf
        slot = np.where((lo >= 0), band_slot(lo, hi, kd), (kd + 1) * n_sys)        # (P·ne, 36)
        self._upper_slot = slot.reshape(P, ne, 36).transpose(1, 0, 2).ravel()     # (ne, P, 36) order
        self._loads: tuple | None = None                                 # see _sensitivity_loads
        self.holes = holes if holes is not None and holes.hole_elements.size else None
        if self.holes is not None:
            import scipy.sparse as sp

            Fm = self.holes.F_mass.tocoo()
            keep = (local_map[Fm.row] >= 0) & (local_map[Fm.col] >= 0)
            blocks = [sp.coo_matrix((Fm.data[keep], (local_map[Fm.row[keep]] + k * nf,
                                                     local_map[Fm.col[keep]] + k * nf)),
                                    shape=(P * nf, P * nf)) for k in range(P)]
            self._F_band = self.band.band_of(sum(blocks[1:], blocks[0]))
            F_load = np.zeros(nf)
            F_load[local_map[self.free]] = self.holes.F_load[self.free]
            self._F_load_free = np.tile(F_load, P)
            # the columns the holes touch (a few elements per pad): the operator adds only these
            self._F_cols = np.nonzero(np.any(self._F_band != 0.0, axis=0))[0]
            self._F_band_cols = self._F_band[:, self._F_cols]

    # -- interpolation -------------------------------------------------------------------------
    def at_gauss(self, nodal: np.ndarray) -> np.ndarray:
        """Nodal fields (..., P, n) → Gauss-point values (..., P, ne, nq)."""
        return nodal[..., self.mesh.conn] @ self.N.T

    def gradient_at_gauss(self, nodal: np.ndarray) -> np.ndarray:
        """Nodal fields (P, n) → gradients (P, ne, nq, 2) [per m]."""
        return self._per_element(self._dN_rows, nodal).reshape(nodal.shape[0], self.mesh.n_elements, -1, 2)

    def _per_element(self, rows: np.ndarray, nodal: np.ndarray) -> np.ndarray:
        """(P, ne, r) = rows[e] (r, 8) @ nodal[p, conn[e]]: one batched product over the elements."""
        pe = nodal[:, self.mesh.conn].transpose(1, 2, 0)                      # (ne, 8, P)
        return np.matmul(rows, pe).transpose(2, 0, 1)

    def integrate(self, nodal_a: np.ndarray, nodal_b: np.ndarray) -> np.ndarray:
        """∫ a b dA over each pad's modelled film, both nodal (P, n) → (P,) [no area factor]."""
        return np.einsum("pn,pn->p", nodal_a, (self.mass @ nodal_b.T).T)

    # -- static problem ------------------------------------------------------------------------
    def solve(self, h: np.ndarray, mu_g: np.ndarray | float, U: float,
              injection: InjectionState | None = None, cavitation: str = "gumbel",
              p_guess: np.ndarray | None = None, dhdt: np.ndarray | None = None) -> FilmState:
        """Solve the static film problem on all pads.

        Parameters
        ----------
        h : (P, n) nodal film thickness [m], must be positive.
        mu_g : viscosity at the Gauss points (P, ne, nq) or a constant [Pa s].
        U : journal surface speed ΩR [m/s].
        injection : pressure and viscosity of the injected oil, or None without holes.
        cavitation : ``"gumbel"``, ``"reynolds"`` or ``"none"`` (full film).
        p_guess : (P, n) previous solution, to start the active-set iteration.
        dhdt : (P, n) nodal squeeze velocity ∂h/∂t [m/s] (zero when None).
        """
        if cavitation not in CAVITATION_MODELS:
            raise ValueError(f"cavitation must be one of {CAVITATION_MODELS}, got {cavitation!r}")
        if np.min(h) <= 0.0:
            raise FloatingPointError(f"film thickness is not positive (min h = {np.min(h):.3e} m)")
        h_g = self.at_gauss(h)
        mu_g = np.broadcast_to(np.asarray(mu_g, dtype=float), h_g.shape)
        coef = h_g**3 / mu_g * self.wdet                                   # (P, ne, nq)
        fe = (6.0 * U) * np.matmul(h_g[:, :, None, :], self._couette[None]).reshape(-1, 8)
        if dhdt is not None:
            fe = fe - 12.0 * np.einsum("peq,eq,qa->pea", self.at_gauss(dhdt), self.wdet,
                                       self.N).reshape(-1, 8)
        ab = self._operator_band(coef)
        f = self.band.vector(fe)
        if injection is not None and self.holes is not None:
            ab[:, self._F_cols] += injection.reaction * self._F_band_cols
            f = f + injection.reaction * injection.pressure * self._F_load_free
        if cavitation in ("gumbel", "none"):
            free = np.ones(f.size, dtype=bool)
            factor = BandedCholesky(ab, self.n_pads, overwrite=True)     # (ab is not needed again)
            x = factor.solve(f)
            iters = 0
            p_raw = self._expand(x)
            if cavitation == "none":
                p, mask = p_raw, np.ones_like(p_raw)
            else:
                p = np.maximum(p_raw, 0.0)
                mask = (p_raw > 0.0).astype(float)
        else:
            x0 = self._reduce(p_guess) if p_guess is not None else None
            x, free, factor, iters = _active_set(self.band, ab, f, x0, self.n_pads)
            p_raw = self._expand(x)
            p = p_raw
            mask = self._expand(free.astype(float))
        return FilmState(p=p, p_raw=p_raw, mask=mask, h=h, h_g=h_g, mu_g=mu_g, U=U, free=free,
                         factor=factor, Ke=None, fe=fe, injection=injection, active_set_iterations=iters)

    def _operator_band(self, coef: np.ndarray) -> np.ndarray:
        """Upper band (kd+1, n) of ∫ h³/μ ∇w·∇p from ``coef`` = h³/μ |J| w at the Gauss points (P, ne, nq)."""
        up = np.matmul(coef.transpose(1, 0, 2), self._pairs_upper)           # (ne, P, 36)
        kd, n = self.band.kd, self.band.n
        flat = np.bincount(self._upper_slot, weights=up.ravel(), minlength=(kd + 1) * n + 1)   # + dump
        return band_from_flat(flat, kd, n)

    def element_matrices(self, state: FilmState) -> np.ndarray:
        """(P*ne, 8, 8) diffusion element matrices ∫ h³/μ ∇N_a·∇N_b of a state (computed once)."""
        if state.Ke is None:
            coef = state.h_g**3 / state.mu_g * self.wdet
            state.Ke = np.matmul(coef[:, :, None, :], self._grad_pairs[None]).reshape(-1, 8, 8)
        return state.Ke

    # -- perturbations -------------------------------------------------------------------------
    def perturb(self, state: FilmState, g: np.ndarray, velocity: bool = False) -> np.ndarray:
        """Pressure perturbations for sensitivity fields ``g`` (k, P, n) = ∂h/∂q [m per unit q].

        Returns (k, P, n) nodal ∂p/∂q (``velocity=False``) or ∂p/∂q̇ (``velocity=True``), already
        multiplied by the cavitation mask, so that integrals of them are exact derivatives of the
        film forces.
        """
        g_g, couette, squeeze = self._sensitivity_loads(g)
        k = g_g.shape[0]
        if velocity:
            rhs = squeeze.copy()
        else:
            gc = (g_g * self._p0_term(state)).transpose(1, 2, 0, 3)          # (P, ne, k, nq)
            fe = np.matmul(gc, self._p0_grad(state)).transpose(0, 1, 3, 2)   # (P, ne, 8, k)
            rhs = (6.0 * state.U) * couette - self.band.vector(np.ascontiguousarray(fe).reshape(-1, 8, k))
        rhs[~state.free] = 0.0
        x = state.factor.solve(rhs)
        out = np.stack([self._expand(x[:, j]) for j in range(k)])
        return out * state.mask[None]

    def _sensitivity_loads(self, g: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For fields g (k, P, n): their Gauss values (k, P, ne, nq) and the two right-hand sides that
        do not depend on the film, ∫ g ∂ȳw and −∫ 12 w g (n_red, k). Kept for the last ``g`` (a
        model's sensitivity fields, fixed), recomputed for any other array."""
        hit = self._loads
        if hit is not None and hit[0] is g and hit[1].shape[0] == g.shape[0]:
            return hit[1:]
        g_g = self.at_gauss(g)                                            # (k, P, ne, nq)
        k, P, ne, nq = g_g.shape
        # batched over the elements: (ne, k·P, nq) @ (ne, nq, 8)
        couette = np.matmul(g_g.transpose(2, 0, 1, 3).reshape(ne, k * P, nq), self._couette)
        couette = couette.reshape(ne, k, P, 8).transpose(2, 0, 3, 1)        # (P, ne, 8, k)
        squeeze = np.moveaxis(-12.0 * ((g_g * self.wdet) @ self.N), 0, -1)
        loads = [self.band.vector(np.ascontiguousarray(fe).reshape(-1, 8, k)) for fe in (couette, squeeze)]
        self._loads = (g, g_g, *loads)
        return self._loads[1:]

    def load_sensitivity(self, state: FilmState, quantity: str) -> np.ndarray:
        """∂p/∂q (P, n) at fixed film thickness for q = ``"speed"`` (U [m/s]) or ``"injection"``
        (P_inj [Pa]): the static problem is linear in its loads, so each is one solve with the
        factorised operator (masked like :meth:`perturb`; zero without holes for the injection)."""
        if quantity == "speed":
            f = self.band.vector(state.fe) / state.U
        elif quantity == "injection":
            if state.injection is None or self.holes is None:
                return np.zeros_like(state.p)
            f = state.injection.reaction * self._F_load_free
        else:
            raise ValueError(f"quantity must be 'speed' or 'injection', got {quantity!r}")
        f = np.where(state.free, f, 0.0)
        return self._expand(state.factor.solve(f)) * state.mask

    def _p0_term(self, state: FilmState) -> np.ndarray:
        """3h²/μ · |J|w at the Gauss points (P, ne, nq), cached on the state."""
        if state.cache.get("c3") is None:
            state.cache["c3"] = 3.0 * state.h_g**2 / state.mu_g * self.wdet
        return state.cache["c3"]

    def _p0_grad(self, state: FilmState) -> np.ndarray:
        """∇N_a·∇p0 at the Gauss points (P, ne, nq, 8), cached on the state."""
        if state.cache.get("gp0") is None:
            P, ne = state.p_raw.shape[0], self.mesh.n_elements
            state.cache["gp0"] = self._per_element(self._pairs_rows, state.p_raw).reshape(P, ne, -1, 8)
        return state.cache["gp0"]

    # -- post-processing -----------------------------------------------------------------------
    def boundary_outflows(self, state: FilmState) -> dict[str, np.ndarray]:
        """Volume flow out of each pad through its edges [m³/s] (P,), modelled part only.

        From the reactions of the discrete system at the ambient nodes, r = K p − f = −12 ∮ N q·n,
        which makes the discrete mass balance exact: Q_inj = Q_lead + Q_trail + Q_side (all
        outflows; Q_lead is negative where oil enters). Nodes at the corners count with the
        leading/trailing edges.
        """
        P, n = self.n_pads, self.mesh.n_nodes
        pe = state.p_raw.reshape(-1)[self.conn_all]                         # (P*ne, 8)
        re = np.einsum("eab,eb->ea", self.element_matrices(state), pe) - state.fe
        r = np.bincount(self.conn_all.ravel(), weights=re.ravel(), minlength=P * n).reshape(P, n)
        if state.injection is not None and self.holes is not None:
            r += state.injection.reaction * (
                (self.holes.F_mass @ state.p_raw.T).T - state.injection.pressure * self.holes.F_load)
        q = -r / 12.0
        lead, trail = self.mesh.leading, self.mesh.trailing
        side = np.setdiff1d(self.mesh.side, np.concatenate([lead, trail]))
        return {"leading": q[:, lead].sum(axis=1), "trailing": q[:, trail].sum(axis=1),
                "side": q[:, side].sum(axis=1)}

    def injected_flow(self, state: FilmState) -> np.ndarray:
        """∫ w dA per pad [m³/s] (P,), w = (P_inj − p) ΣF/(4 μ_inj l0) (paper eq. 4)."""
        if state.injection is None or self.holes is None:
            return np.zeros(self.n_pads)
        return state.injection.flow(self.holes.F_total, state.p_raw @ self.holes.F_load)

    def shear_power(self, state: FilmState) -> np.ndarray:
        """Power to shear the film, ∫ τ U dA with τ = μU/h + (h/2) ∂ȳp [W] (P,), modelled part."""
        grad = self.gradient_at_gauss(state.p)
        tau = state.mu_g * state.U / state.h_g + 0.5 * state.h_g * grad[..., 0]
        return np.einsum("peq,eq->p", tau * state.U, self.wdet)

    # -- helpers -------------------------------------------------------------------------------
    def _expand(self, x: np.ndarray) -> np.ndarray:
        out = np.zeros(self.n_pads * self.mesh.n_nodes)
        keep = self.global_map >= 0
        out[keep] = x[self.global_map[keep]]
        return out.reshape(self.n_pads, self.mesh.n_nodes)

    def _reduce(self, nodal: np.ndarray) -> np.ndarray:
        keep = self.global_map >= 0
        out = np.zeros(self.n_pads * self.n_free)
        out[self.global_map[keep]] = nodal.reshape(-1)[keep]
        return out


def _active_set(band: BandedAssembler, ab: np.ndarray, f: np.ndarray, x0: np.ndarray | None,
                blocks: int = 1, max_iter: int = 50) -> tuple[np.ndarray, np.ndarray, BandedCholesky, int]:
    """Primal–dual active set for K x − f ≥ 0, x ≥ 0, xᵀ(Kx − f) = 0 (K SPD, banded).

    Returns the solution, the mask of free (pressurised) unknowns, the factorisation of K with the
    cavitated unknowns decoupled, and the number of iterations.
    """
    n = f.size
    free = np.ones(n, dtype=bool) if x0 is None else x0 > 0.0
    if not free.any():
        free[:] = True
    scale = float(np.mean(ab[-1]))
    for it in range(1, max_iter + 1):
        factor = BandedCholesky(band.constrain(ab, ~free), blocks, overwrite=True)
        rhs = np.where(free, f, 0.0)
        x = factor.solve(rhs)
        lam = band_matvec(ab, x) - f
        lam[free] = 0.0
        new_free = (x - lam / scale) > 0.0
        if np.array_equal(new_free, free):
            return x, free, factor, it
        free = new_free
        if not free.any():
            if np.all(f <= 0.0):
                # no pressure anywhere solves the complementarity problem (every pad diverging,
                # e.g. a tilt scan position): p = 0, λ = −f ≥ 0
                factor = BandedCholesky(band.constrain(ab, np.ones(n, dtype=bool)), blocks, overwrite=True)
                return np.zeros(n), free, factor, it
            free = f > 0.0                 # a transient of the iteration: restart from the load
    raise FloatingPointError(f"Reynolds cavitation: active set did not settle in {max_iter} iterations")
