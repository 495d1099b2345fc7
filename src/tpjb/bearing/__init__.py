"""The assembled tilting-/fixed-pad bearing.

=========================  ====================================================================
module                     owns
=========================  ====================================================================
``geometry``               film thickness of the rigid pads, sensitivities, pad inertia
``model``                  the discrete bearing: coordinates, forces, film coefficients
``film_conditions``        the film conditions of a solve and the film state at given coordinates
``pad_states``             tilt start (bracketing) and loaded/unloaded pad complementarity
``equilibrium``            Newton–Raphson static equilibrium
``flexible``               the Hex20 pseudo-modal basis as pad coordinates
``thermal``                THD outer loop (energy equation, mixing, viscosity)
``thermoelastic``          pad conduction, thermal distortion and shaft growth for ETHD
``ethd``                   the ETHD driver
``point``                  operating point, result object, cached models, two-level equilibrium
``continuation``           sequences of operating points from the neighbour's state
``control``                control coefficients: film forces per unit injection pressure of each pad
``solve``                  ``solve_point``: one operating point, user units in, results out
=========================  ====================================================================
"""

from tpjb.bearing.point import BearingResult, OperatingPoint
from tpjb.bearing.solve import solve_point

__all__ = ["BearingResult", "OperatingPoint", "solve_point"]
