"""Aerodynamics of horizontal axis wind turbine rotors: Sections 3.10-3.13 of the book."""
from .drag_and_blade_number import *  # noqa: F401,F403
from . import drag_and_blade_number as _dbn
from .airfoil import *  # noqa: F401,F403
from . import airfoil as _airfoil
from .design import *  # noqa: F401,F403
from . import design as _design
from .bem import *  # noqa: F401,F403
from . import bem as _bem
from .simplified import *  # noqa: F401,F403
from . import simplified as _simplified

__all__ = (list(_dbn.__all__) + list(_airfoil.__all__) + list(_design.__all__)
           + list(_bem.__all__) + list(_simplified.__all__))
# Section 3.13 (NREL Phase VI comparison): Viterna-Corrigan extrapolation, the packaged rotor
# and measurements, dimensional torque and power (attached to wecode.Rotor).
from .viterna import *  # noqa: F401,F403,E402
from .phase_vi import *  # noqa: F401,F403,E402
from .shaft_torque import *  # noqa: F401,F403,E402
from . import viterna as _viterna, phase_vi as _phase_vi, shaft_torque as _shaft_torque  # noqa: E402

__all__ += list(_viterna.__all__) + list(_phase_vi.__all__) + list(_shaft_torque.__all__)
