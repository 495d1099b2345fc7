"""The averaged film energy problem of one pad, assembled and factorised once for a frozen film
(h, p, μ): :class:`FilmEnergy` (docs/theory/energy.md).

The leading-edge temperature only enters the Dirichlet values (strong inflow) or the inflow load
(weak inflow), so the groove-mixing iterations re-use the factorisation (:meth:`FilmEnergy.solve`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import scipy.sparse as sp

from tpjb.film.energy.assembly import FrozenFilm, element_system, factorise, gauss_fields
from tpjb.film.energy.capturing import dc_iterate, dc_setup
from tpjb.film.energy.flows import (
    BoundaryFlow,
    edge_flow,
    edge_streams,
    inflow_nodes,
    nodal_flux,
    weak_inflow,
)
from tpjb.film.energy.geometry import mesh_geometry
from tpjb.film.energy.options import (
    EnergyOptions,
    FilmWalls,
    SolveStart,
    TimeStep,
    as_nodal,
    split_keywords,
)
from tpjb.film.energy.solution import EnergySolution, OilThermal
from tpjb.film.injection import PadInjection
from tpjb.mesh.film import FilmMesh


class FilmEnergy:
    """Assembled, factorised energy equation of one pad for a frozen film (h, p, μ).

    Parameters
    ----------
    mesh : Q8 film mesh of the pad.
    h : (n_nodes,) film thickness [m] (> 0).
    p : (n_nodes,) film pressure [Pa] (cavitated zones p = 0, see :mod:`tpjb.film.energy`).
    mu : viscosity [Pa s], scalar or (n_nodes,); ln μ is interpolated between nodes (exact for the
        exponential law applied to the interpolated temperature).
    U : journal surface speed ΩR [m/s].
    oil : thermal properties.
    injection : holes of this pad at the operating point (:class:`~tpjb.film.injection.PadInjection`),
        or None.
    options : model and discretisation (:class:`~tpjb.film.energy.options.EnergyOptions`).
    walls : heat exchange with pad and journal (:class:`~tpjb.film.energy.options.FilmWalls`;
        default adiabatic).
    step : one implicit-Euler step of the transient equation (:class:`TimeStep`), None = steady.
        The outer THD loop uses it as pseudo-time continuation
        (:func:`tpjb.bearing.thermal.thermal_equilibrium`).
    start : first guess and inflow hint from a previous solve (:class:`SolveStart`).
    p_injection : (n_nodes,) pressure [Pa] used in the orifice law w (default ``p``). With Gumbel
        pass the *unclipped* solution: the orifice conductance is so large (π d0⁴/(128 μ_inj l0)
        ≈ 1.5e-7 m³/(s Pa) for the paper's hole) that clipping a few kPa of suction in a hole at
        low P_inj changes the injected flow by 1e-4 m³/s, and only the unclipped field satisfies the
        Reynolds mass balance Q_inj = Q_out.
    source : optional extra source s(y, z) [W/m²] evaluated at quadrature points (manufactured
        solutions).

    The flat keywords of earlier versions (``stabilisation=``, ``pad_nusselt=``, ``time_step=`` …)
    are accepted by :meth:`from_keywords`. Options in detail:

    - ``backflow_tolerance`` (strong inflow): leading-edge nodes whose reverse flow is weaker than
      this fraction of the Couette flow Uh/2 still get T_inlet (0: strictly inflow nodes only; 0.05
      pins the temperature at a stagnation point on the leading edge, where the averaged equation
      has q → 0 and no well-defined temperature). ``leading_hint`` restricts it to the nodes
      prescribed in a previous solve (hysteresis), so the inflow set does not flip.
    - ``discontinuity_capturing`` C_dc ≥ 0 (:mod:`tpjb.film.energy.capturing`); 0 keeps the linear
      SUPG scheme. With C_dc > 0 each :meth:`solve` is a Picard iteration, started from
      ``T_guess`` if given, then from the previous solve's result.
    - ``two_stream`` (weak inflow on the circumferential edges): ``"inflow"`` two streams where the
      net flow enters, blended continuously to the net flow where it leaves
      (:data:`~tpjb.film.energy.flows.INFLOW_BLEND`); True two streams everywhere (an exchange on
      an outflow boundary: the first element row wiggles); False the net flow, upwinded
      (docs/theory/energy.md §4).
    - ``inflow``: ``"weak"`` the inflow temperature enters as the upwind enthalpy flux
      ∫ ρc_p max(−q·n, 0) (T − T_in) N_a ds on every edge, which fades continuously as q·n → 0, so
      the discrete balance holds without Dirichlet reactions; ``"strong"`` T = T_in at the nodes
      with q·n < 0.
    """

    def __init__(self, mesh: FilmMesh, h: np.ndarray, p: np.ndarray, mu: np.ndarray | float,
                 U: float, oil: OilThermal, injection: PadInjection | None = None, *,
                 options: EnergyOptions | None = None, walls: FilmWalls | None = None,
                 step: TimeStep | None = None, start: SolveStart | None = None,
                 p_injection: np.ndarray | None = None,
                 source: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None) -> None:
        opt = EnergyOptions() if options is None else options
        start = SolveStart() if start is None else start
        n = mesh.n_nodes
        self.mesh, self.oil, self.options = mesh, oil, opt
        self.inflow, self.two_stream = opt.inflow, opt.two_stream
        self.h = as_nodal(h, n, "h")
        self.p = as_nodal(p, n, "p")
        p_inj = self.p if p_injection is None else as_nodal(p_injection, n, "p_injection")
        mu_n = as_nodal(mu, n, "mu")
        if np.any(self.h <= 0.0):
            raise ValueError(f"film thickness must be positive; min h = {self.h.min():.3e} m")
        if np.any(mu_n <= 0.0):
            raise ValueError("viscosity must be positive")
        self.film = FrozenFilm(self.h, self.p, p_inj, np.log(mu_n), float(U))
        self.U = self.film.U
        self.walls = (FilmWalls() if walls is None else walls).nodal(n)
        self.step = (None if step is None
                     else TimeStep(step.dt, as_nodal(step.T_previous_c, n, "T_previous_c")))
        self.T_journal = self.walls.T_journal_c
        self.source = source
        self.T_ambient_c = opt.T_ambient_c
        self.c_dc = float(opt.discontinuity_capturing)
        self.dc_info: dict[str, float] = {}
        self._dc_last = None if start.T_guess is None else np.array(start.T_guess, dtype=float)
        if injection is not None and not np.atleast_2d(injection.centres).size:
            injection = None
        self.injection = injection
        geo = mesh_geometry(mesh, injection, opt.hole_subcells)
        self.asm = geo["asm"]

        # quadrature groups: plain 3×3 elements and composite-rule hole elements
        self.groups: list[dict[str, np.ndarray]] = []
        Ke = np.zeros((mesh.n_elements, 8, 8))
        fe = np.zeros((mesh.n_elements, 8))
        for base in geo["groups"]:
            g = gauss_fields(base, self.film, oil, injection, self.walls, self.step, source)
            Ke[base["elems"]], fe[base["elems"]] = element_system(g, oil, opt.pressure_work,
                                                                  opt.stabilisation)
            if self.c_dc > 0.0:
                dc_setup(g, oil, self.c_dc, opt.pressure_work)
            self.groups.append(g)
        self.f = self.asm.vector(fe)
        for elems, Be in self._boundary_setup(geo, start.leading_hint):
            Ke[elems] += Be
        # the mesh's pattern is symmetric: the CSR arrays of Kᵀ are the CSC arrays of K
        KT = self.asm.matrix(np.swapaxes(Ke, 1, 2))
        self._K_csc = sp.csc_matrix((KT.data, KT.indices, KT.indptr), shape=KT.shape)
        self._K_csr: sp.csr_matrix | None = None
        free = np.ones(n, dtype=bool)
        free[self.dirichlet] = False
        self.free = np.nonzero(free)[0]
        if self.dirichlet.size:
            self._Kfd = self.K[self.free][:, self.dirichlet]
            self._lu = factorise(self.K[self.free][:, self.free])
        else:                          # weak inflow: every node is free, no copies
            self._Kfd = sp.csr_matrix((n, 0))
            self._lu = factorise(self._K_csc)
        if self.inflow == "weak":      # T = x_f + T_in x_lead + T_amb x_other: mixing needs no solve
            X = self._lu.solve(np.column_stack([self.f, self._b_inflow["leading"],
                                                self._b_inflow["other"]]))
            self._x = {"f": X[:, 0], "leading": X[:, 1], "other": X[:, 2]}

    @property
    def K(self) -> sp.csr_matrix:
        """The assembled operator (n, n) [W/K] (CSR; weak inflow: with the boundary term)."""
        if self._K_csr is None:
            self._K_csr = self._K_csc.tocsr()
        return self._K_csr

    @classmethod
    def from_keywords(cls, mesh: FilmMesh, h: np.ndarray, p: np.ndarray, mu: np.ndarray | float,
                      U: float, oil: OilThermal, injection: PadInjection | None = None,
                      **keywords: Any) -> FilmEnergy:
        """The problem from flat keywords: the fields of :class:`EnergyOptions`, :class:`FilmWalls`
        and :class:`SolveStart`, ``time_step`` [s] and ``T_previous_c`` (a :class:`TimeStep`),
        ``p_injection`` and ``source`` (see the class)."""
        return cls(mesh, h, p, mu, U, oil, injection, **split_keywords(keywords))

    # ------------------------------------------------------------------ boundaries
    def _boundary_setup(self, geo: dict, leading_hint: np.ndarray | None) -> list:
        """Edge streams, nodal q, the inflow (Dirichlet) node sets and, for weak inflow, its inflow
        loads; returns the weak inflow's element blocks (elements, (e, 8, 8)) to add to K."""
        film, mesh, opt = self.film, self.mesh, self.options
        weak = self.inflow == "weak"
        self._edges = edge_streams(geo["edges"], film.h, film.p, film.log_mu, film.U,
                                   self.two_stream if weak else False)
        self.q_nodal = nodal_flux(mesh, geo["node_dNt"], geo["node_count"], film.h, film.p,
                                  film.log_mu, film.U)
        n = mesh.n_nodes
        if weak:
            blocks, self._b_inflow = weak_inflow(self._edges, geo["edges"], self.oil.rho_cp, n)
            none = np.zeros(0, dtype=np.int64)
            self.dirichlet_leading = self.dirichlet_other = self.dirichlet = none
            return blocks
        hint = None if leading_hint is None else np.asarray(leading_hint)
        self.dirichlet_leading, self.dirichlet_other = inflow_nodes(
            mesh, self.q_nodal, film.h, film.U, float(opt.backflow_tolerance), hint)
        self.dirichlet = np.concatenate([self.dirichlet_leading, self.dirichlet_other]).astype(np.int64)
        self._b_inflow = {"leading": np.zeros(n), "other": np.zeros(n)}
        return []

    def _edge_flow(self, name: str, T: np.ndarray, T_in: float | None = None) -> BoundaryFlow:
        return edge_flow(self._edges[name], T, self.mesh.area_factor, T_in)

    # ------------------------------------------------------------------ wall coupling
    def pad_coupling_matrix(self) -> sp.csr_matrix:
        """Galerkin matrix M_p = ∫ α_p N_a N_b dA (n, n) of the film-to-pad conduction [W/K] of the
        modelled film (no area factor): the pad receives M_p (T − T_p) at its face nodes, exactly
        what the film loses (SUPG terms sum to zero over all test functions)."""
        Me = np.zeros((self.mesh.n_elements, 8, 8))
        for g in self.groups:
            Me[g["elems"]] = np.einsum("eq,qa,qb->eab", g["alpha_p"] * g["wdet"], g["N"], g["N"])
        return self.asm.matrix(Me).tocsr()

    def journal_weights(self) -> np.ndarray:
        """w_a = ∫ α_j N_a dA (n,) [W/K] (no area factor): the film loses Σ_a w_a T_a − T_j Σ w_a to
        the journal, so a journal in thermal equilibrium has T_j = Σ w·T / Σ w over all pads."""
        fe = np.zeros((self.mesh.n_elements, 8))
        for g in self.groups:
            fe[g["elems"]] = (g["alpha_j"] * g["wdet"]) @ g["N"]
        return self.asm.vector(fe)

    # ------------------------------------------------------------------ solve
    def solve(self, T_inlet_c: float) -> EnergySolution:
        """Temperature field for leading-edge (inflow) temperature ``T_inlet_c`` [°C]."""
        n = self.mesh.n_nodes
        T = np.empty(n)
        T_amb = float(T_inlet_c) if self.T_ambient_c is None else float(self.T_ambient_c)
        T[self.dirichlet_leading] = T_inlet_c
        T[self.dirichlet_other] = T_amb
        Td = T[self.dirichlet].copy()
        rhs = self.f + T_inlet_c * self._b_inflow["leading"] + T_amb * self._b_inflow["other"]
        if self.c_dc > 0.0 and self._dc_last is not None:
            T[self.free] = self._dc_last[self.free]       # warm start of the Picard iteration
        elif self.inflow == "weak":
            T = self._x["f"] + T_inlet_c * self._x["leading"] + T_amb * self._x["other"]
        else:
            T[self.free] = self._lu.solve(rhs[self.free] - self._Kfd @ Td)
        if self.c_dc > 0.0:
            opt = self.options
            T, self.dc_info = dc_iterate(T, Td, rhs, groups=self.groups, conn=self.mesh.conn,
                                         K=self.K, asm=self.asm, free=self.free,
                                         dirichlet=self.dirichlet, oil=self.oil,
                                         iterations=int(opt.dc_iterations),
                                         tolerance=float(opt.dc_tolerance))
            self._dc_last = T.copy()
        return self._post(T, float(T_inlet_c), T_amb)

    def _post(self, T: np.ndarray, T_inlet_c: float, T_amb: float) -> EnergySolution:
        af = self.mesh.area_factor
        k = self.oil.conductivity
        acc = dict.fromkeys(("inj", "drain", "drainT", "shear", "pois", "jet", "pw", "shaft",
                             "flow_work", "holes", "pad", "journal", "stored", "src", "area",
                             "Tarea"), 0.0)
        for g in self.groups:
            Tq = T[self.mesh.conn[g["elems"]]] @ g["N"].T
            wd = g["wdet"]
            w = g["w"]
            acc["inj"] += np.sum(np.maximum(w, 0.0) * wd)
            acc["drain"] += np.sum(np.maximum(-w, 0.0) * wd)
            acc["drainT"] += np.sum(np.maximum(-w, 0.0) * Tq * wd)
            acc["shear"] += np.sum(g["phi_shear"] * wd)
            acc["pois"] += np.sum(g["phi_pois"] * wd)
            acc["jet"] += np.sum(g["phi_jet"] * wd)
            acc["pw"] += np.sum(self.options.pressure_work * g["p"] * w * wd)
            acc["flow_work"] += np.sum(g["p"] * w * wd)
            tau_j = g["mu"] * self.U / g["h"] + 0.5 * g["h"] * g["gp"][..., 0]
            acc["shaft"] += np.sum(tau_j * self.U * wd)
            acc["holes"] += np.sum(g["chi"] * 2.0 * k / g["h"] * (Tq - g["T_inj"]) * wd)
            a_j, a_t = g["alpha_j"], g["alpha_t"]
            q_j = a_j * (Tq - self.T_journal)
            q_t = a_t * (Tq - g["T_prev"])
            acc["journal"] += np.sum(q_j * wd)
            acc["stored"] += np.sum(q_t * wd)
            acc["pad"] += np.sum((g["alpha"] * (Tq - g["Tw"]) - q_j - q_t) * wd)
            acc["src"] += np.sum(g["s"] * wd)
            acc["area"] += np.sum(wd)
            acc["Tarea"] += np.sum(Tq * wd)
        parts = {"shear": af * acc["shear"], "poiseuille": af * acc["pois"], "jet": af * acc["jet"]}
        weak = self.inflow == "weak"
        inj = self.injection
        return EnergySolution(
            T_c=T, T_inlet_c=T_inlet_c, dirichlet=self.dirichlet,
            leading=self._edge_flow("leading", T, T_inlet_c if weak else None),
            trailing=self._edge_flow("trailing", T, T_amb if weak else None),
            side=self._edge_flow("side", T, T_amb if weak else None),
            injected_flow=af * acc["inj"], drained_flow=af * acc["drain"],
            T_drain_c=acc["drainT"] / acc["drain"] if acc["drain"] > 0 else float("nan"),
            T_inj_c=inj.temperature_c if inj is not None else float("nan"),
            dissipation=sum(parts.values()), dissipation_parts=parts,
            pressure_work=af * acc["pw"], shaft_power=af * acc["shaft"],
            flow_work=af * acc["flow_work"], heat_to_holes=af * acc["holes"],
            heat_to_pad=af * acc["pad"], extra_source=af * acc["src"],
            heat_to_journal=af * acc["journal"], heat_stored=af * acc["stored"],
            T_max_c=float(T.max()), T_mean_c=float(acc["Tarea"] / acc["area"]),
            area_factor=af, rho_cp=self.oil.rho_cp)

