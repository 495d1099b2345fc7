"""Thickness-averaged film energy equation with oil-injection terms, SUPG on the Q8 film mesh.

Implements docs/theory/energy.md (the reconstruction of the paper's garbled eq. 3; derivation and the
differences from the printed equation in ``docs/theory/energy.md``). Steady form, temperatures in °C:

    ρc_p q·∇T − ∇·(k_c h ∇T) + σ (T − T_inj) + α_w (T − T_w) + α_p (T − T_p) + α_j (T − T_j)
        = μU²/h + h³/(12μ)|∇p|² + (4/3)(μ/h) w² + λ_pw p w + s,          σ = χ (ρc_p w⁺ + 2k_c/h)

with q = (Uh/2 − h³/(12μ) ∂p/∂ȳ, −h³/(12μ) ∂p/∂z̄) the flow per unit width [m²/s],
w = (P_inj − p) ΣF_i/(4 μ_inj l0) the injection velocity into the film [m/s] (paper eq. 4, sign as in
docs/theory/reynolds.md), w⁺ = max(w, 0) (oil draining into a hole, w < 0, leaves at the film temperature and
needs no term), χ the hole indicator, λ_pw the paper's pressure-work switch (default 0: no double
counting, docs/theory/energy.md), α_w an optional film-to-pad heat-transfer coefficient (default 0:
the adiabatic film of the paper), α_p = Nu_p k_c/h and α_j = Nu_j k_c/h the cross-film conduction to
the pad face (nodal temperature T_p) and to the journal (temperature T_j) of the conductive-wall
model (``docs/theory/energy.md`` §7; default Nu = 0, adiabatic) and s an optional extra source
(manufactured solutions).
The transient term ρc_p h ∂T/∂t is part of the derivation but not of the code.

Boundary conditions: T = T_inlet on the *inflow* nodes of the leading edge (q·n < 0), T = T_ambient
(default T_inlet) on inflow nodes of the other edges (reverse flow at the trailing edge, inflow across a
side edge); natural (no diffusive flux) everywhere else, including a leading-edge stretch with reverse
flow (outflow) and the symmetry plane.

Cavitated zones: the pressure field is used as given (Gumbel-clipped or Reynolds-cavitated, p = 0 in
the cavity), so there q = (Uh/2, 0) and Φ = μU²/h, the full-film values. For a striated film of oil
fraction θ both the heat capacity flow and the shear heating scale with θ, so the temperature is
the same as the full-film one; only the flows and the power in the cavity are then overestimated.
A cavitated pressure field is not conservative, and the balance of such a pad misses by the enthalpy
its mass defect carries (``EnergySolution.mass_residual``): on the paper bearing at 4500 rpm with the
holes open at 0 bar, the unloaded pads 1–2 cavitate partly (mass defect 3–5 % of their inflow,
balance −1.0 to −1.6 %); the passive bearing and the injected cases do not.

Discretisation: Galerkin plus streamline-upwind Petrov–Galerkin weighting τ (a·∇N_a) of the full
residual (a = q/h), Brooks–Hughes τ = (h̃/2|a|)(coth Pe − 1/Pe), Pe = |a|h̃/(2κ), κ = k_c/(ρc_p),
h̃ = (element length along a)/2 for the quadratic element, limited by the reaction (τ ← τ/(1 + τσ/ρc_p h)).
The second derivatives in the residual assume affine elements (the film mesh is rectangular).
3 × 3 Gauss points, a composite rule (``hole_subcells``² cells of 3 × 3) in elements meeting a hole.
Assembly vectorised over elements with :class:`tpjb.fem.assembly.Assembler`; one ``splu`` per
:class:`FilmEnergy`; the leading-edge temperature only enters the Dirichlet values, so mixing
iterations re-use the factorisation (:meth:`FilmEnergy.solve`).

All integral outputs carry the mesh's ``area_factor`` (2 for a half model).

Modules (one concept each; everything below is importable from here):

=================  ==========================================================================
``options``        option objects by lifetime: :class:`EnergyOptions` (model, discretisation),
                   :class:`FilmWalls` (wall exchange), :class:`TimeStep`, :class:`SolveStart`
``geometry``       mesh-only quadrature data, cached on the mesh's content
``assembly``       fields at the quadrature points, Galerkin + SUPG element matrices, factorisation
``capturing``      the optional crosswind discontinuity-capturing iteration
``flows``          edge streams, inflow nodes, weak inflow, :class:`BoundaryFlow`
``solution``       :class:`OilThermal`, :class:`EnergySolution` and its balances
``solver``         :class:`FilmEnergy`, the assembled and factorised problem of one pad
=================  ==========================================================================

The injection of a pad at an operating point is :class:`tpjb.film.injection.PadInjection`;
``Injection(centres, diameter, length, pressure, viscosity, temperature_c)`` here builds one from
flat values.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tpjb.film.energy.assembly import xi_coth as _xi_coth
from tpjb.film.energy.flows import INFLOW_BLEND, BoundaryFlow, couette_poiseuille_forward
from tpjb.film.energy.geometry import mesh_geometry as _mesh_geometry
from tpjb.film.energy.options import EnergyOptions, FilmWalls, SolveStart, TimeStep
from tpjb.film.energy.options import as_nodal as _as_nodal
from tpjb.film.energy.solution import EnergySolution, OilThermal
from tpjb.film.energy.solver import FilmEnergy
from tpjb.film.injection import InjectionState, PadInjection
from tpjb.mesh.film import FilmMesh

#: flat constructor of :class:`~tpjb.film.injection.PadInjection`:
#: ``Injection(centres [m], diameter [m], length [m], pressure [Pa], viscosity [Pa s], temperature_c)``
Injection = PadInjection.of

__all__ = ["INFLOW_BLEND", "BoundaryFlow", "EnergyOptions", "EnergySolution", "FilmEnergy", "FilmWalls",
           "Injection", "InjectionState", "OilThermal", "PadInjection", "SolveStart", "TimeStep",
           "couette_poiseuille_forward", "solve_energy", "_as_nodal", "_mesh_geometry", "_xi_coth"]


def solve_energy(mesh: FilmMesh, h: np.ndarray, p: np.ndarray, mu: np.ndarray | float, U: float,
                 oil: OilThermal, T_inlet_c: float, injection: PadInjection | None = None,
                 **options: Any) -> EnergySolution:
    """One-shot convenience: assemble, factorise and solve (keywords as
    :meth:`FilmEnergy.from_keywords`)."""
    return FilmEnergy.from_keywords(mesh, h, p, mu, U, oil, injection, **options).solve(T_inlet_c)
