"""Pad structure and heat: Hex20 elasticity, eigenmodes and pseudo-modal basis, heat conduction and
thermal distortion (paper §2.3–2.4, eq. 6–9; docs/pads.md). See ``docs/pads.md``.

=====================  =========================================================================
module                 owns
=====================  =========================================================================
``elasticity``         K_s, M_s; line-pivot / symmetry constraints; consistent film-pressure loads
``modes``              shift-invert eigenmodes; tilt + bending pseudo-modal basis (modelled part)
``basis``              ``PadBasis`` (full-pad values, NetCDF and .npz files) and ``build_pad_basis``
``conduction``         steady 3D conduction with Dirichlet/Robin faces, face heat flows
``thermal``            thermal distortion with the tilt removed (factorised, or an explicit map);
                       shaft thermal growth
``linalg``             nested-dissection sparse LU reused across solves
=====================  =========================================================================

The pad mesh itself is :func:`tpjb.mesh.pad.build_pad_mesh`.
"""

from tpjb.pad.basis import PadBasis, build_pad_basis
from tpjb.pad.conduction import PadConduction, PadTemperature
from tpjb.pad.modes import PadModes, pseudo_modal_basis
from tpjb.pad.thermal import (
    DistortionMap,
    PadThermalModel,
    PadThermalState,
    PadThermoElastic,
    ThermalDistortion,
    shaft_thermal_growth,
)

__all__ = ["DistortionMap", "PadBasis", "PadConduction", "PadModes", "PadTemperature", "PadThermalModel",
           "PadThermalState", "PadThermoElastic", "ThermalDistortion", "build_pad_basis",
           "pseudo_modal_basis", "shaft_thermal_growth"]
