"""Containers of the film energy equations: the oil's thermal properties and one pad's solution with
its global balances (docs/theory/energy.md §6, docs/verification.md)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tpjb.film.energy.flows import BoundaryFlow


@dataclass(frozen=True)
class OilThermal:
    """Thermal properties of the oil.

    Attributes
    ----------
    density : ρ [kg/m³]. specific_heat : c_p [J/(kg K)]. conductivity : k_c [W/(m K)].
    """

    density: float
    specific_heat: float
    conductivity: float

    @property
    def rho_cp(self) -> float:
        """Volumetric heat capacity ρ c_p [J/(m³ K)]."""
        return self.density * self.specific_heat


@dataclass(frozen=True)
class EnergySolution:
    """Temperature field of one pad's film and its post-processing (all integrals ×area_factor).

    Attributes
    ----------
    T_c : (n_nodes,) nodal temperature [°C].
    T_inlet_c : leading-edge (mixing) temperature applied [°C].
    dirichlet : node indices where T was prescribed (inflow nodes).
    leading, trailing, side : :class:`BoundaryFlow` at ȳ = 0, ȳ = Rα0 and the axial edge(s).
    injected_flow : ∫ w⁺ dA [m³/s] entering through the holes; drained_flow : ∫ −w⁻ dA [m³/s] leaving.
    T_drain_c : flux-weighted film temperature of the drained oil [°C] (NaN if none).
    T_inj_c : injection temperature [°C] (NaN without holes).
    dissipation : ∫ Φ dA [W], Φ = μU²/h + h³/(12μ)|∇p|² + (4/3)(μ/h)w²;
    dissipation_parts : dict of the three parts [W] (``shear``, ``poiseuille``, ``jet``).
    pressure_work : ∫ λ_pw p w dA [W] (0 by default).
    shaft_power : ∫ τ_j U dA [W], τ_j = μU/h + (h/2) ∂p/∂ȳ.
    flow_work : ∫ p w dA [W] (the injection's flow work; ∫Φ = P_shaft + ∫ p w for the Reynolds
        condition, docs/verification.md).
    heat_to_holes : ∫ χ (2k_c/h)(T − T_inj) dA [W], conduction into the orifice oil.
    heat_to_pad : ∫ α_w (T − T_w) + α_p (T − T_p) dA [W] (0 for the adiabatic film).
    heat_to_journal : ∫ α_j (T − T_j) dA [W] (0 for the adiabatic film).
    heat_stored : ∫ ρc_p h (T − T_prev)/Δt dA [W] of a time step (0 when steady).
    extra_source : ∫ s dA [W].
    T_max_c, T_mean_c : nodal maximum and area mean [°C].
    area_factor : the mesh's area factor already applied.
    """

    T_c: np.ndarray
    T_inlet_c: float
    dirichlet: np.ndarray
    leading: BoundaryFlow
    trailing: BoundaryFlow
    side: BoundaryFlow
    injected_flow: float
    drained_flow: float
    T_drain_c: float
    T_inj_c: float
    dissipation: float
    dissipation_parts: dict[str, float]
    pressure_work: float
    shaft_power: float
    flow_work: float
    heat_to_holes: float
    heat_to_pad: float
    extra_source: float
    heat_to_journal: float
    heat_stored: float
    T_max_c: float
    T_mean_c: float
    area_factor: float
    rho_cp: float = field(repr=False)

    def convected_heat(self, T_ref_c: float | None = None) -> float:
        """Net enthalpy carried out by all flows [W] relative to ``T_ref_c`` (default T_inlet).

        Edges (outflow minus inflow), oil drained into holes, minus oil injected at T_inj.
        """
        Tr = self.T_inlet_c if T_ref_c is None else float(T_ref_c)
        H = sum(b.heat_out(self.rho_cp, Tr) for b in (self.leading, self.trailing, self.side))
        if self.drained_flow > 0:
            H += self.rho_cp * self.drained_flow * (self.T_drain_c - Tr)
        if self.injected_flow > 0:
            H -= self.rho_cp * self.injected_flow * (self.T_inj_c - Tr)
        return H

    def mass_residual(self) -> float:
        """Net outflow − net injection [m³/s]; zero for an exactly conservative pressure field."""
        edges = sum(b.net_outflow for b in (self.leading, self.trailing, self.side))
        return edges - (self.injected_flow - self.drained_flow)

    def energy_residual(self, T_ref_c: float | None = None) -> float:
        """Relative global balance (sources − sinks)/∫Φ:
        Φ + pressure work + s = convected + holes + pad + journal + stored."""
        src = self.dissipation + self.pressure_work + self.extra_source
        sink = (self.convected_heat(T_ref_c) + self.heat_to_holes + self.heat_to_pad
                + self.heat_to_journal + self.heat_stored)
        return (src - sink) / self.dissipation
