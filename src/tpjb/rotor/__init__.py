"""Finite-element rotor dynamics with tilting-pad bearings (paper §3, eq. 10–11; docs/rotor.md).

==============================  ================================================================
module                          owns
==============================  ================================================================
``tpjb.rotor.elements``         Nelson Timoshenko shaft element (M, K, G), rigid disk, κ
``tpjb.rotor.model``            rotor dataclasses, assembly, DOF map, Rayleigh damping, gravity
``tpjb.rotor.statics``          bearing reactions under gravity (statically indeterminate)
``tpjb.rotor.bearings``         bearing models in the rotor (constant, tabulated, full set,
                                solved bearing file, surrogate hook), supports
``tpjb.rotor.system``           global rotor–bearing matrices with pad DOFs, Craig–Bampton
``tpjb.rotor.modal``            damped modes, Campbell with tracking, stability map, Level-I map
``tpjb.rotor.unbalance``        synchronous unbalance response, API 617 figures
``tpjb.rotor.sources``          coefficient sources: database grids and surrogates of the pipeline
``tpjb.rotor.active``           servo-valves, PD/LQR feedback, the closed-loop rotor (import it
                                from its module: it is not loaded with the package)
``tpjb.rotor.riccati``          the LQR's Riccati equation by the Schur method
``tpjb.rotor.onset``            instability onset against cross-coupling, Wachel's estimate
``tpjb.rotor.identify``         modes matched by shape (MAC) across cases
``tpjb.rotor.schedule``         injection-pressure schedule under predictive uncertainty
==============================  ================================================================

Equation of motion: ``M q'' + (D + C_b + Ω G) q' + (K + K_b) q = f`` with node coordinates
``[x, y, α, β]`` (α = −∂y/∂z, β = ∂x/∂z), bearing pad coordinates appended. All SI; no file I/O
here (the rotor file is read by :mod:`tpjb.config.rotor`).
"""

from tpjb.rotor.bearings import (
    CoefficientModel,
    ConstantBearing,
    ExtrapolationWarning,
    FullSetBearing,
    SolvedBearing,
    Support,
    SurrogateBearing,
    TabulatedBearing,
    tilting_pad_set,
    two_by_two,
)
from tpjb.rotor.modal import (
    Campbell,
    LevelOneMap,
    Modes,
    StabilityMap,
    campbell,
    cross_coupling,
    damped_modes,
    level_one,
    stability_map,
)
from tpjb.rotor.model import (
    Disk,
    RayleighDamping,
    Rotor,
    RotorMatrices,
    ShaftLayer,
    assemble,
    rayleigh_damping,
)
from tpjb.rotor.statics import StaticLoads, bearing_reactions
from tpjb.rotor.system import RPM, RotorSystem, SystemMatrices
from tpjb.rotor.unbalance import (
    ApiReport,
    Unbalance,
    UnbalanceResponse,
    api617,
    api_limit_um,
    unbalance_response,
)

__all__ = [
    "ApiReport", "Campbell", "CoefficientModel", "ConstantBearing", "Disk", "ExtrapolationWarning",
    "FullSetBearing", "LevelOneMap", "Modes", "RPM", "RayleighDamping", "Rotor", "RotorMatrices",
    "RotorSystem", "ShaftLayer", "SolvedBearing", "StabilityMap", "StaticLoads", "Support",
    "SurrogateBearing", "SystemMatrices", "TabulatedBearing", "Unbalance", "UnbalanceResponse",
    "api617", "api_limit_um", "assemble", "bearing_reactions", "campbell", "cross_coupling",
    "damped_modes", "level_one", "rayleigh_damping", "stability_map", "tilting_pad_set",
    "two_by_two", "unbalance_response",
]
