"""Film energy equation resolved across the film thickness (option ``thermal.film_walls:
cross_film``; docs/theory/energy.md §11).

The thickness-averaged equation (:mod:`tpjb.film.energy`) carries one temperature per point of the
film. Here T(ȳ, z̄, ξ) also varies across the film, ξ = x̄/h from the journal (ξ = 0) to the pad
(ξ = 1). In the mapped coordinates, per unit film area, steady, with the in-plane conduction dropped
(k_c h ∂²T/∂ȳ² is ~1e-6 of the advection):

    ρc_p h (u ∂T/∂ȳ + w ∂T/∂z̄) + ρc_p (h ω) ∂T/∂ξ − (k_c/h) ∂²T/∂ξ² = (μ/h) (u_ξ² + w_ξ²)

with the Reynolds velocity profiles of a viscosity uniform across the film (μ at the local mean
temperature), u = U(1 − ξ) + G ξ(1 − ξ), w = G_z ξ(1 − ξ), G = −h² ∂p/∂ȳ/(2μ), G_z = −h² ∂p/∂z̄/(2μ),
and the cross-film velocity of the mapped continuity equation integrated from the journal, which
with the Reynolds equation ∇·q = w_inj becomes

    h ω(ξ) = −[U ∂h/∂ȳ ξ(1 − ξ)² + w_inj ξ² (3 − 2ξ)]     (0 at the journal, −w_inj at the pad).

Boundary conditions: the journal temperature T_j at ξ = 0 (isothermal journal). At ξ = 1 either an
adiabatic face, or — with ``pad`` — perfect thermal contact with the pad: the film's top level *is*
the pad mesh's film face (the same nodes), and the pad's 3-D conduction matrix (paper eq. 8) is
assembled into the same system, with the paper's other pad conditions (mixing temperature on the
leading-edge face, supply temperature on the back, the rest adiabatic). One monolithic solve per pad
and outer iteration therefore gives film and pad temperatures with continuous temperature and heat
flux; no partitioned film–pad iteration (a Dirichlet–Neumann exchange of nodal reactions is unstable
at the element scale). Over a hole the injected oil enters at T_inj through the upwind flux
ρc_p w⁺ (T − T_inj). On every edge, at every ξ, the upwind inflow flux ρc_p h max(−u·n, 0)
(T − T_in) — each layer of the velocity profile enters or leaves on its own, so counter-flow at a
leading edge needs no decision.

Discretisation: the Q8 film mesh times ``layers`` linear elements across (16-node elements),
SUPG along the full velocity (u, w, dξ/dt = ω) with
τ = [(2|a|/h̃)² + (2|ω|/Δξ)² + (4κ/(hΔξ)²)²]^(−1/2) (the cross-film conduction limits τ where the
velocity vanishes, at the pad face), 3 × 3 × 2 Gauss points (composite rules in hole elements, as
the averaged equation). The inlet, ambient and journal temperatures enter linearly, so one solve
of four unit loads (three where the ambient is the inlet temperature; the supply temperature on
the pad backs is part of the constant load) serves the mixing iteration and the journal balance by
superposition; the sparse system and those solves (fixed pattern, elimination order, the previous
outer iteration's factorisation reused by GMRES) are :mod:`tpjb.film.cross_film_system`'s.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from tpjb.film.cross_film_elements import layer_system
from tpjb.film.cross_film_system import CrossFilmPattern, cross_film_pattern, unit_responses
from tpjb.film.energy import BoundaryFlow, EnergySolution, Injection, OilThermal, _as_nodal, _mesh_geometry
from tpjb.film.energy.geometry import field_samplers
from tpjb.mesh.film import FilmMesh
from tpjb.pad.linalg import SparseFactor

_SAMPLERS: dict[tuple[int, int], tuple] = {}


def _samplers(source: FilmMesh, conn: np.ndarray, xq: np.ndarray) -> tuple:
    """:func:`field_samplers` of ``source`` at the points ``xq`` of the elements ``conn`` — an array
    of the cached mesh quadrature data, whose identity stands for its points (so an outer iteration
    does not hash them again; the entries hold both objects, the last 64 kept)."""
    key = (id(source), id(conn))
    hit = _SAMPLERS.get(key)
    if hit is None or hit[0] is not source or hit[1] is not conn:
        hit = (source, conn, field_samplers(source, xq.reshape(-1, 2)))
        if len(_SAMPLERS) >= 64:
            _SAMPLERS.pop(next(iter(_SAMPLERS)))
        _SAMPLERS[key] = hit
    return hit[2]


def _padded(v: np.ndarray, n: int) -> np.ndarray:
    """``v`` extended by zeros to length ``n``."""
    return np.concatenate([v, np.zeros(n - v.size)])


class CrossFilmRule:
    """Finite elements across the film, ξ ∈ [0, 1]: ``layers`` equal elements of polynomial order
    ``order`` with Lagrange shape functions on Gauss–Lobatto points (order 1: linear layers), and
    Gauss–Legendre quadrature with order + 1 points per element (exact for the mass and conduction
    terms of the element; the shear and the quadratic velocity profiles are of low degree in ξ).

    Attributes
    ----------
    xi : (n_levels,) the levels from the journal (0) to the pad face (1).
    element_levels : (layers, order + 1) level indices of each element.
    points : list over elements of (ξ_s, w_s, L (ns, q + 1), dL/dξ (ns, q + 1)).
    second : (ns, q + 1) d²L/dξ² at the points (for the SUPG residual of order ≥ 2).
    weights : (n_levels,) ∫₀¹ ℓ_j dξ, the thickness-average weights of the nodal levels.
    spacing : Δξ of the nodal levels inside an element (1 / (layers · order)).
    """

    def __init__(self, layers: int, order: int = 1) -> None:
        if layers < 1 or order < 1 or layers * order < 2:
            raise ValueError(f"cross-film layers ({layers}) and order ({order}) must be >= 1 with "
                             "layers * order >= 2")
        self.layers, self.order = int(layers), int(order)
        q = self.order
        if q == 1:
            loc = np.array([0.0, 1.0])
        else:   # Gauss–Lobatto: the ends and the roots of P_q'
            inner = np.polynomial.legendre.Legendre.basis(q).deriv().roots()
            loc = 0.5 * (np.concatenate([[-1.0], np.sort(inner.real), [1.0]]) + 1.0)
        self.local = loc
        he = 1.0 / self.layers
        self.n_levels = self.layers * q + 1
        self.element_levels = np.arange(self.layers)[:, None] * q + np.arange(q + 1)[None, :]
        self.xi = np.concatenate([e * he + he * loc[:-1] for e in range(self.layers)] + [[1.0]])
        gx, gw = np.polynomial.legendre.leggauss(q + 1)
        gx, gw = 0.5 * (gx + 1.0), 0.5 * gw
        L, dL, d2L = _lagrange(loc, gx)
        self.points = [((e + gx) * he, gw * he, L, dL / he) for e in range(self.layers)]
        self.second = d2L / he**2                       # d²ℓ/dξ² at the points (same in every element)
        self.weights = np.zeros(self.n_levels)
        for e, (_, w, Le, _) in enumerate(self.points):
            self.weights[self.element_levels[e]] += w @ Le
        self.spacing = he / q


@functools.lru_cache(maxsize=16)
def _cross_film_rule(layers: int, order: int) -> CrossFilmRule:
    """The rule of ``layers`` elements of ``order`` (built once; read-only)."""
    return CrossFilmRule(layers, order)


def _lagrange(nodes: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lagrange basis on ``nodes``, its first and second derivatives at ``x``: (len(x), len(nodes))."""
    m = nodes.size
    out = np.zeros((3, x.size, m))
    for j in range(m):
        c = np.polynomial.Polynomial.fit(nodes, np.eye(m)[j], m - 1, domain=[0.0, 1.0], window=[0.0, 1.0])
        out[0, :, j], out[1, :, j], out[2, :, j] = c(x), c.deriv(1)(x), c.deriv(2)(x)
    return out[0], out[1], out[2]


@dataclass(frozen=True)
class CrossFilmSolution(EnergySolution):
    """:class:`EnergySolution` of the cross-film model: ``T_c`` is the thickness-averaged temperature
    (for the viscosity), ``T_levels`` (n_nodes, layers + 1) the field from journal to pad, ``T_wall_c``
    the pad-face temperature (level ``layers``), ``journal_heat_slope`` d(heat_to_journal)/dT_j [W/K],
    ``T_pad_c`` the pad's nodal temperatures (with a coupled pad)."""

    T_levels: np.ndarray = field(default=None, repr=False)
    T_wall_c: np.ndarray = field(default=None, repr=False)
    journal_heat_slope: float = 0.0
    T_pad_c: np.ndarray | None = field(default=None, repr=False)


class CrossFilmEnergy:
    """Assembled, factorised cross-film energy equation of one pad for a frozen film (h, p, μ).

    Parameters
    ----------
    mesh, h, p, mu, U, oil, injection, p_injection, hole_subcells : as
        :class:`tpjb.film.energy.FilmEnergy` (μ nodal or scalar; it sets the velocity profiles).
    layers, order : elements across the film and their polynomial order (:class:`CrossFilmRule`;
        ``layers × order`` ≥ 2): 8 linear elements (8, 1) or one quartic (1, 4), etc.
    T_journal_c : journal temperature [°C] at ξ = 0.
    pad : the pad's conduction model (:class:`tpjb.pad.conduction.PadConduction` on the pad mesh
        built on this film mesh; its film face must not be Dirichlet: the paper's ``leading`` and
        ``back`` faces, or Robin faces) for perfect contact at ξ = 1, or None for an adiabatic pad face.
    T_back_c : back-face temperature of a Dirichlet back and ambient temperature of Robin faces [°C]
        (the supply temperature) when ``pad`` is given.
    T_ambient_c : temperature of oil entering across trailing or side edges (default the inlet's).
    fields_mesh : the film mesh of the same pad on which ``h``, ``p``, ``mu`` and ``p_injection``
        are given (default ``mesh``): they are then evaluated, with their gradients, at this
        mesh's quadrature points by that mesh's elements (:mod:`tpjb.mesh.transfer`), so the
        flow that carries the heat is the one of the Reynolds solution on its own mesh.
    reuse : the same pad's problem of an earlier outer iteration (same mesh, rule and pad): its
        factorisation preconditions GMRES on all unit loads at once (one block back-substitution
        per iteration), started from the least-residual combination of that pad's last
        ``KRYLOV_HISTORY`` solutions, where that is cheaper than a factorisation: at most
        ``KRYLOV_SHARE`` × (factorisation cost / block back-substitution cost, estimated from the
        factor's fill: :func:`tpjb.film.cross_film_system.factor_to_solve_cost`) iterations, and at
        most ``KRYLOV_MAXITER`` (:func:`tpjb.film.cross_film_system.unit_responses`); a fresh
        factorisation is made when GMRES does not reach its tolerance (``KRYLOV_FORCING`` times
        its start's residual, at least ``KRYLOV_RTOL``) within that budget.
        ``krylov_iterations`` records the iterations (0: factorised).
    """

    #: relative residual of the preconditioned GMRES solves with a reused factorisation (a floor:
    #: ``KRYLOV_FORCING`` usually stops them earlier)
    KRYLOV_RTOL = 1e-8
    #: GMRES iterations before a fresh factorisation is made instead
    KRYLOV_MAXITER = 12
    #: the share of a factorisation's measured time that GMRES may spend instead (a fresh
    #: factorisation also preconditions the next outer iterations better)
    KRYLOV_SHARE = 0.5
    #: earlier outer iterations' solutions of a pad kept for the GMRES start
    KRYLOV_HISTORY = 3
    #: GMRES stops where it has reduced the residual of its start by this factor, if that is above
    #: ``KRYLOV_RTOL``: an inexact-Newton forcing term. The start (the least-residual combination of
    #: the pad's earlier solutions) is off by about this outer iteration's update; stopped at 3 % of
    #: its residual, the solution's error is 5–18 % of the update (measured on the paper bearing at
    #: 4500 rpm / 40 bar, 0.4 with 0.1), which the outer iteration, contracting its own error by
    #: 0.1–0.2 per iteration, removes at about that rate: the same outer iterations at the six
    #: benchmark points as with 1e-4 and 43–78 block back-substitutions and 5–6 factorisations per
    #: point instead of 96–155 and 6–10 (docs/theory/energy.md §11)
    KRYLOV_FORCING = 0.03
    #: with a coupled pad, factorise in single precision (:class:`tpjb.pad.linalg.SparseFactor`
    #: ``single``; 0.56× the factorisation time on the paper's energy mesh, 41 against 73 ms) and let
    #: GMRES correct the rounding (2–3 iterations from a fresh factorisation; with a reused one the
    #: iterations are set by the change of the matrix, the same as with double-precision factors);
    #: its cheaper factorisation also shortens the GMRES budget (:func:`factor_to_solve_cost`)
    SINGLE_PRECISION_LU = True

    def __init__(self, mesh: FilmMesh, h: np.ndarray, p: np.ndarray, mu: np.ndarray | float,
                 U: float, oil: OilThermal, injection: Injection | None = None, *, layers: int = 8,
                 order: int = 1, T_journal_c: float = 0.0, pad=None, T_back_c: float = 0.0,
                 p_injection: np.ndarray | None = None, hole_subcells: int = 4,
                 T_ambient_c: float | None = None, reuse: CrossFilmEnergy | None = None,
                 fields_mesh: FilmMesh | None = None) -> None:
        self.rule = _cross_film_rule(int(layers), int(order))
        self._src = mesh if fields_mesh is None else fields_mesh
        n = self._src.n_nodes
        self.mesh, self.oil, self.U, self.M = mesh, oil, float(U), self.rule.n_levels - 1
        self.h = _as_nodal(h, n, "h")
        if np.any(self.h <= 0.0):
            raise ValueError(f"film thickness must be positive; min h = {self.h.min():.3e} m")
        self.p = _as_nodal(p, n, "p")
        self.p_inj = self.p if p_injection is None else _as_nodal(p_injection, n, "p_injection")
        mu_n = _as_nodal(mu, n, "mu")
        if np.any(mu_n <= 0.0):
            raise ValueError("viscosity must be positive")
        self.log_mu = np.log(mu_n)
        if injection is not None and not np.atleast_2d(injection.centres).size:
            injection = None
        self.injection = injection
        self.T_journal = float(T_journal_c)
        self.pad = pad
        self.T_ambient_c = T_ambient_c
        M = self.M
        n = mesh.n_nodes
        self.n_dof = n * (M + 1)
        geo = _mesh_geometry(mesh, injection, hole_subcells)
        self._groups = [(g, self._profiles(g)) for g in geo["groups"]]   # fields at the points
        blocks, loads = [], []  # (dofs, element matrices) and (dofs, element loads)
        self._acc = []          # per group: what the post-processing integrates
        for g, pr in self._groups:
            Ke, fe, info = self._group_system(g, pr)
            dofs = self._layer_dofs(g["conn"])                     # (ne, layers, 8 (q + 1))
            blocks.append((dofs, Ke))
            loads.append((dofs, fe))
            self._acc.append(info)
        # hole inflow at the pad face (ξ = 1): ρc_p w⁺ (T − T_inj); upwind inflow on the edges
        blocks += self._hole_inflow()
        edges, self._b = self._edge_inflow(geo)
        blocks += edges
        # perfect contact with the pad: the pad's non-face nodes appended, its conduction added
        rule_key = (self.rule.layers, self.rule.order, injection is not None)
        pattern = cross_film_pattern(geo, rule_key, pad, lambda: CrossFilmPattern(
            n, M + 1, [d for d, _ in blocks], pad))
        self.n_tot = n_tot = pattern.n_tot
        data = pattern.assemble(np.concatenate([v.ravel() for _, v in blocks]))
        K, Kfd = pattern.matrix(data), pattern.matrix(data, "fd_csr")
        f = np.bincount(np.concatenate([d.ravel() for d, _ in loads]),
                        weights=np.concatenate([v.ravel() for _, v in loads]), minlength=n_tot)
        self._b = {key: _padded(v, n_tot) for key, v in self._b.items()}
        if pad is not None:
            self._gmap = pattern.gmap
            # Robin faces exchange with the ambient at T_back_c (the supply temperature)
            self._robin_K = pattern.robin_K
            self._robin_f = pattern.robin_load * float(T_back_c)
            f[self._gmap] += self._robin_f
        self.K, self.f = K, f
        free, fixed, unit = pattern.free, pattern.fixed, pattern.unit
        T_back = float(T_back_c)
        const = unit("back") * T_back
        rhs = {"f": f[free] + self._b["hole"][free] - Kfd @ const,
               "leading": self._b["leading"][free] - Kfd @ unit("leading"),
               "other": self._b["other"][free],
               "journal": -(Kfd @ unit("journal"))}
        if T_ambient_c is None:      # ambient = inlet temperature: one unit load for both
            rhs["leading"] = rhs["leading"] + rhs.pop("other")
        self._x = unit_responses(pattern.matrix(data, "ff_csr"), rhs, pattern,
                                 lambda: self._factorise(pattern.matrix(data, "ff_csc")),
                                 getattr(reuse, "_x", None), rtol=self.KRYLOV_RTOL,
                                 maxiter=self.KRYLOV_MAXITER, share=self.KRYLOV_SHARE,
                                 keep=self.KRYLOV_HISTORY, forcing=self.KRYLOV_FORCING)
        self._free, self._fixed, self._fixed_sets = free, fixed, pattern.fixed_sets
        self._unit, self._T_back = unit, T_back
        self._slope = None

    @property
    def _lu(self) -> SparseFactor:
        """The factorisation that solved (or preconditioned) this problem's unit loads."""
        return self._x.lu

    @property
    def krylov_iterations(self) -> int:
        """GMRES iterations of the unit loads (0: a fresh factorisation)."""
        return self._x.krylov_iterations

    def _factorise(self, Kff: sp.csc_matrix) -> SparseFactor:
        """Sparse LU of the free block, its unknowns in the pattern's elimination order (with a coupled
        pad: the pad grid's nested dissection, each film column after its pad-face node; a small pivot
        threshold keeps that order, residual 6e-14 measured); without a pad SuperLU's minimum
        degree on AᵀA + A (3× faster than COLAMD with 8 layers). In single precision with
        refinement where ``SINGLE_PRECISION_LU``."""
        if self.pad is None:
            return SparseFactor(Kff, None, pivot=0.1)
        return SparseFactor(Kff, ordered=True, pivot=0.1, single=self.SINGLE_PRECISION_LU)

    # ------------------------------------------------------------------ assembly
    def _layer_dofs(self, conn: np.ndarray) -> np.ndarray:
        """(ne, layers, 8 (q + 1)) dofs of the 3-D elements: index a + 8 j = node a at the element's
        level j."""
        n = self.mesh.n_nodes
        lev = self.rule.element_levels                               # (layers, q + 1)
        d = conn[:, None, None, :] + n * lev[None, :, :, None]      # (ne, layers, q + 1, 8)
        return d.reshape(conn.shape[0], lev.shape[0], -1)

    def _profiles(self, g: dict) -> dict:
        """In-plane fields at the group's quadrature points (ne, nq)."""
        hq, hy, py, pz, mu, pinj = self._sample(g["conn"], g["N"], g["dN"], g["xq"])
        inj = self.injection
        if inj is not None:
            w = inj.state.velocity(pinj, g["F"])
        else:
            w = np.zeros_like(hq)
        return dict(h=hq, hy=hy, G=-hq**2 * py / (2 * mu), Gz=-hq**2 * pz / (2 * mu), mu=mu, w=w)

    def _sample(self, conn: np.ndarray, N: np.ndarray, dN: np.ndarray, xq: np.ndarray):
        """h, ∂h/∂ȳ, ∂p/∂ȳ, ∂p/∂z̄, μ (log-interpolated) and the injection's p at the points of
        elements ``conn`` (shape functions N (nq, 8), gradients dN (ne, nq, 8, 2), points xq
        (ne, nq, 2)); from the fields' own mesh where that is another one."""
        if self._src is self.mesh:
            he, pe = self.h[conn], self.p[conn]
            gh = np.einsum("eqad,ea->eqd", dN, he)
            gp = np.einsum("eqad,ea->eqd", dN, pe)
            return (he @ N.T, gh[..., 0], gp[..., 0], gp[..., 1], np.exp(self.log_mu[conn] @ N.T),
                    self.p_inj[conn] @ N.T)
        shape = xq.shape[:-1]
        A, Ay, Az = _samplers(self._src, conn, xq)
        v = A @ np.column_stack([self.h, self.log_mu, self.p_inj])
        vy = Ay @ np.column_stack([self.h, self.p])
        return tuple(a.reshape(shape) for a in (v[:, 0], vy[:, 0], vy[:, 1], Az @ self.p,
                                                np.exp(v[:, 1]), v[:, 2]))

    def _group_system(self, g: dict, pr: dict):
        """Element matrices (ne, layers, nd, nd) and loads (ne, layers, nd) of one quadrature group,
        nd = 8 (q + 1): Galerkin advection, cross-film conduction and SUPG, all layers and
        cross-film points at once (:func:`tpjb.film.cross_film_elements.layer_system`: point
        coefficients times the fixed reference products of the shape functions).

        The operator L_b = ρc_p (h a·∇ + hω ∂_ξ) applied to N_a ℓ_i gives the SUPG weight
        τ (a·∇ + ω ∂_ξ)(N_a ℓ_i) = τ/(ρc_p h) L_b, so the test functions are N_a ℓ_i w_q + S L_b
        with S = τ w_q/(ρc_p h)."""
        oil, U = self.oil, self.U
        rc, k = oil.rho_cp, oil.conductivity
        wdet, Jinv = g["wdet"], g["Jinv"]
        rule = self.rule
        # point fields (ns, L, ne, nq): cross-film point s of layer l, in-plane point q of element e
        xi = np.array([p[0] for p in rule.points]).T[:, :, None, None]    # (ns, L, 1, 1)
        wx = np.array([p[1] for p in rule.points]).T[:, :, None, None]
        h, G, Gz, mu, hy, w = (pr[key][None, None] for key in ("h", "G", "Gz", "mu", "hy", "w"))
        u = U * (1.0 - xi) + G * xi * (1.0 - xi)
        wv = Gz * xi * (1.0 - xi)
        uxi = -U + G * (1.0 - 2.0 * xi)
        wxi = Gz * (1.0 - 2.0 * xi)
        hom = -(U * hy * xi * (1.0 - xi) ** 2 + w * xi**2 * (3.0 - 2.0 * xi))
        phi = mu / h * (uxi**2 + wxi**2)                                   # h Φ per unit area and ξ
        wq = wdet[None, None] * wx
        # contravariant velocity a·∇ξ̂_D (ξ̂ the element's reference coordinates)
        J = Jinv[None, None]                                               # (1, 1, ne, nq, D, d)
        v0 = u * J[..., 0, 0] + wv * J[..., 0, 1]
        v1 = u * J[..., 1, 0] + wv * J[..., 1, 1]
        # SUPG τ with the full (ȳ, z̄, ξ) velocity: 2|a|/h̃ = 2 max_D |a·∇ξ̂_D| (h̃ half the
        # streamline length across the element), 2|ω|/Δξ across the layer and the cross-film conduction
        stream = 2.0 * np.maximum(np.abs(v0), np.abs(v1))
        om = hom / h                                                       # dξ/dt [1/s]
        dxi = rule.spacing
        tau = 1.0 / np.sqrt(stream**2 + (2.0 * om / dxi) ** 2 + (4.0 * (k / rc) / (h * dxi) ** 2) ** 2)
        rch = rc * h
        Ke, fe = layer_system(g["N"], g["dNr"], rule.points[0][2], rule.points[0][3],
                              rule.second if rule.order > 1 else None, wq=wq,
                              A=(rch * v0, rch * v1), B=rc * hom, S=tau / rch * wq, kh=k / h, phi=phi)
        tau_j = pr["mu"] * (U - pr["G"]) / pr["h"]                         # journal shear stress at ξ = 0
        acc = dict(diss=float(np.sum(phi * wq)), shaft=float(np.sum(tau_j * U * wdet)))
        return Ke, fe, acc

    def _hole_inflow(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """ρc_p w⁺ N_a N_b at the pad-face level (ξ = 1) over the holes, as (dofs, element
        matrices) per group, and its load ρc_p w⁺ T_inj (``_b_hole``)."""
        n, M, rc = self.mesh.n_nodes, self.M, self.oil.rho_cp
        self._b_hole = np.zeros(self.n_dof)
        self._inj = self._drain = 0.0
        if self.injection is None:
            return []
        blocks, dofs_all, loads = [], [], []
        for g, pr in self._groups:
            wp = np.maximum(pr["w"], 0.0)
            self._inj += float(np.sum(wp * g["wdet"]))
            self._drain += float(np.sum(np.maximum(-pr["w"], 0.0) * g["wdet"]))
            Me = rc * np.einsum("eq,qa,qb->eab", wp * g["wdet"], g["N"], g["N"])
            dofs = g["conn"] + M * n
            blocks.append((dofs, Me))
            dofs_all.append(dofs.ravel())
            loads.append((rc * self.injection.temperature_c * (wp * g["wdet"]) @ g["N"]).ravel())
        self._b_hole = np.bincount(np.concatenate(dofs_all), weights=np.concatenate(loads),
                                   minlength=self.n_dof)
        return blocks

    def _edge_inflow(self, geo: dict):
        """Upwind inflow flux on the edges at every ξ: (dofs, element matrices) per edge group and
        the unit-temperature loads (all layers and cross-film points of an edge at once)."""
        U, rc = self.U, self.oil.rho_cp
        rule = self.rule
        xi = np.array([p[0] for p in rule.points])[None, None]             # (1, 1, L, ns)
        wx = np.array([p[1] for p in rule.points])[None, None]
        Ls = rule.points[0][2]                                             # (ns, nl): every layer
        blocks = []
        parts = {"leading": ([], []), "other": ([], [])}     # (dofs, loads) of each unit load
        self._edges = {}
        for name, lst in geo["edges"].items():
            key = "leading" if name == "leading" else "other"
            self._edges[name] = []
            for e in lst:
                conn, Ne, ax = e["conn"], e["N"], e["ax"]
                xq = np.einsum("qa,ead->eqd", Ne, self.mesh.nodes[conn])
                hq, _, py, pz, mu, _ = self._sample(conn, Ne, e["dN"], xq)
                Gn = (-hq**2 * (py if ax == 0 else pz) / (2 * mu))[..., None, None]
                un = ((U * (1 - xi) if ax == 0 else 0.0) + Gn * xi * (1 - xi)) * e["sign"]
                scale = (hq * e["dl"])[..., None, None] * wx                  # (ne, nq, L, ns)
                q_in, q_out = np.maximum(-un, 0.0) * scale, np.maximum(un, 0.0) * scale
                nq, ns = Ne.shape[0], Ls.shape[0]
                Nl = np.einsum("qa,si->qsia", Ne, Ls).reshape(nq, ns, -1)   # (nq, ns, nd)
                nd = Nl.shape[-1]
                dofs = self._layer_dofs(conn)                                # (ne, L, nd)
                W = q_in.transpose(0, 2, 1, 3)[..., None] * Nl               # (ne, L, nq, ns, nd)
                Be = rc * np.matmul(np.swapaxes(W.reshape(*W.shape[:2], nq * ns, nd), -1, -2),
                                    Nl.reshape(nq * ns, nd))
                blocks.append((dofs, Be))
                parts[key][0].append(dofs.ravel())
                parts[key][1].append((rc * W.sum(axis=(2, 3))).ravel())
                self._edges[name].append((dofs, Nl, q_out, q_in))
        b = {key: np.bincount(np.concatenate(d), weights=np.concatenate(v), minlength=self.n_dof)
             if d else np.zeros(self.n_dof) for key, (d, v) in parts.items()}
        b["hole"] = self._b_hole
        return blocks, b

    # ------------------------------------------------------------------ solve
    def solve(self, T_inlet_c: float) -> CrossFilmSolution:
        """Temperature field for the leading-edge (groove) temperature ``T_inlet_c`` [°C]."""
        T_amb = float(T_inlet_c) if self.T_ambient_c is None else float(self.T_ambient_c)
        x = self._x
        T = np.empty(self.n_tot)
        T[self._fixed] = (self._unit("journal") * self.T_journal + self._unit("back") * self._T_back
                          + self._unit("leading") * T_inlet_c)
        T[self._free] = x["f"] + T_inlet_c * x["leading"] + self.T_journal * x["journal"]
        if "other" in x:
            T[self._free] += T_amb * x["other"]
        # heat into journal and pad = −(reactions at their fixed dofs); the journal's slope in T_j
        rhs_full = self.f + self._b["hole"] + T_inlet_c * self._b["leading"] + T_amb * self._b["other"]
        r = self.K @ T - rhs_full
        fs = self._fixed_sets
        q_j = float(-r[fs["journal"]].sum())
        q_p = float(-sum(r[fs[nm]].sum() for nm in fs if nm != "journal"))
        if self.pad is not None:                      # heat leaving through Robin faces
            Tp = T[self._gmap]
            q_p += float(np.sum(self._robin_K @ Tp - self._robin_f))
        return self._post(T, float(T_inlet_c), T_amb, q_j, self._journal_slope(), q_p)

    def _journal_slope(self) -> float:
        """d(heat into the journal)/dT_j [W/K] (independent of the inlet temperature)."""
        if self._slope is None:
            fs = self._fixed_sets
            Tj1 = np.zeros(self.n_tot)
            Tj1[fs["journal"]] = 1.0
            Tj1[self._free] = self._x["journal"]
            self._slope = float(-(self.K @ Tj1)[fs["journal"]].sum())
        return self._slope

    def _post(self, T, T_inlet_c, T_amb, q_j, slope, q_p) -> CrossFilmSolution:
        n, M, rc = self.mesh.n_nodes, self.M, self.oil.rho_cp
        levels = T[:self.n_dof].reshape(M + 1, n).T                 # (n, M + 1)
        T_pad = T[self._gmap] if self.pad is not None else None
        T_mean = levels @ self.rule.weights
        af = self.mesh.area_factor
        flows = {}
        for name, lst in self._edges.items():
            out = inn = hout = 0.0
            T_in = T_inlet_c if name == "leading" else T_amb
            for d, Nl, q_out, q_in in lst:
                Tq = np.einsum("elA,qsA->eqls", T[d], Nl)            # (ne, nq, L, ns)
                out += float(q_out.sum())
                inn += float(q_in.sum())
                hout += float(np.sum(q_out * Tq))
            flows[name] = BoundaryFlow(outflow=af * out, inflow=af * inn,
                                       T_out_c=hout / out if out > 0 else float("nan"),
                                       T_in_c=T_in if inn > 0 else float("nan"))
        diss = af * sum(a["diss"] for a in self._acc)
        shaft = af * sum(a["shaft"] for a in self._acc)
        inj = self.injection
        T_wall = levels[:, -1].copy()
        return CrossFilmSolution(
            T_c=T_mean, T_inlet_c=T_inlet_c, dirichlet=np.zeros(0, dtype=np.int64),
            leading=flows["leading"], trailing=flows["trailing"], side=flows["side"],
            injected_flow=af * self._inj, drained_flow=af * self._drain,
            T_drain_c=float(np.nan if self._drain == 0 else self._drain_temperature(T_wall)),
            T_inj_c=inj.temperature_c if inj is not None else float("nan"),
            dissipation=diss, dissipation_parts={"shear_and_poiseuille": diss, "jet": 0.0},
            pressure_work=0.0, shaft_power=shaft, flow_work=0.0, heat_to_holes=0.0,
            heat_to_pad=af * q_p, extra_source=0.0,
            heat_to_journal=af * q_j, heat_stored=0.0,
            T_max_c=float(levels.max()), T_mean_c=self._area_mean(T_mean), area_factor=af,
            rho_cp=rc, T_levels=levels, T_wall_c=T_wall, journal_heat_slope=af * slope,
            T_pad_c=T_pad)

    def _area_mean(self, T: np.ndarray) -> float:
        """Area mean [°C] of a nodal field over the pad's film (the averaged model's T_mean)."""
        num = den = 0.0
        for g, _ in self._groups:
            num += float(np.sum(g["wdet"] * (T[g["conn"]] @ g["N"].T)))
            den += float(np.sum(g["wdet"]))
        return num / den

    def _drain_temperature(self, T_wall: np.ndarray) -> float:
        """Oil draining into a hole leaves at the pad-face temperature (flux-weighted)."""
        num = den = 0.0
        for g, pr in self._groups:
            wm = np.maximum(-pr["w"], 0.0) * g["wdet"]
            num += float(np.sum(wm * (T_wall[g["conn"]] @ g["N"].T)))
            den += float(np.sum(wm))
        return num / den if den > 0 else float("nan")
