"""Thermal growth of pads and shaft for the ETHD loop (paper §2.4, eqs. 8–9; PHYSICS.md §1.4, §3.6).

Per pad, from the film temperature on its face and the mixing temperature at its leading edge:

1. 3-D steady conduction in the pad (:class:`tpjb.pad.conduction.PadConduction`): film temperature on
   the film face, mixing temperature on the leading-edge face, supply temperature on the back (the
   paper's conditions), trailing edge, sides and symmetry plane adiabatic;
2. thermal distortion from ε = α_p (T − T_ref) with the tilt removed
   (:class:`tpjb.pad.thermal.PadThermalModel`): its outward radial film-face displacement enters h.

Shaft: ΔR_sh = α_sh R (T_shaft − T_ref) with T_shaft the area-mean film temperature, reducing h
everywhere. T_ref is the bearing file's ``thermal.reference_temperature_c`` (default: the supply
temperature, so C_b is the gap at supply temperature).

Both factorisations depend only on the mesh, the material and the boundary-condition pattern: they are
built once per bearing and reused for every temperature field of every pad.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.bearing.model import film_mesh_for
from tpjb.config.bearing import Bearing
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad.thermal import PadThermoElastic, shaft_thermal_growth


@dataclass(frozen=True)
class ThermalGrowth:
    """Film-thickness change from heat, per pad (P, n) [m], and what produced it."""

    extra_thickness: np.ndarray        # u_r,pad − ΔR_shaft at the film nodes [m]
    pad_radial: np.ndarray             # (P, n) outward radial thermal displacement of the pad face [m]
    shaft_growth: float                # ΔR_shaft [m]
    shaft_temperature_c: float
    pad_max_temperature_c: np.ndarray  # (P,) maximum temperature in each pad solid [°C]
    heat_into_pads_w: np.ndarray       # (P,) heat conducted from the film into each (full) pad [W]


class BearingThermalGrowth:
    """The bearing's pad, meshed on its film mesh, with factorised conduction and distortion."""

    def __init__(self, bearing: Bearing, robin: dict[str, float] | None = None) -> None:
        self.bearing = bearing
        self.mesh = build_pad_mesh(film_mesh_for(bearing), pad_clearance=bearing.pad_clearance,
                                   assembled_clearance=bearing.assembled_clearance,
                                   thickness=bearing.pads.thickness, n_radial=bearing.mesh.radial)
        mat = bearing.pad_material
        t_ref = bearing.thermal.reference_temperature_c
        self.T_ref = bearing.oil.supply_temperature_c if t_ref is None else t_ref
        self.robin = dict(robin or {})
        self.pads = PadThermoElastic(self.mesh, mat.conductivity, mat.youngs_modulus, mat.poisson_ratio,
                                     mat.expansion, self.T_ref, robin=self.robin)

    def growth(self, T_film: np.ndarray, T_mix: np.ndarray, T_shaft: float) -> ThermalGrowth:
        """Thermal film-thickness change for film temperatures (P, n) and mixing temperatures (P,) [°C]."""
        b = self.bearing
        Ts = b.oil.supply_temperature_c
        st = self.pads.solve(T_film, T_mix, Ts, ambient=dict.fromkeys(self.robin, Ts))
        dR = shaft_thermal_growth(b.journal_radius, b.thermal.shaft_expansion, T_shaft, self.T_ref)
        return ThermalGrowth(extra_thickness=st.radial_film - dR, pad_radial=st.radial_film,
                             shaft_growth=dR, shaft_temperature_c=float(T_shaft),
                             pad_max_temperature_c=st.pad_max_temperature,
                             heat_into_pads_w=st.heat_from_film)
