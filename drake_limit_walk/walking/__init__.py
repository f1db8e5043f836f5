"""The walking controller's laws as plain modules on arrays (no Drake): the block
`systems.walking_controller.WalkingController` holds the ports, caches and state and calls them.

| module | what |
|---|---|
| `config` | `WalkingControllerConfig`: gains and stepping parameters |
| `state` | `SteppingState` (the discrete state by name), `SteppingOutput` (the output port's layout) |
| `input_design` | eqs. 1-6: f_z and the ZMP from the actual COM state, projected into S |
| `stepping` | the stepping state machine, the swing, the landing target (`Stepping`) |
| `reanchoring` | the stored feet re-anchored to the measured ones (ours) |
| `soles` | the sole geometry, a sole's pose fitted to its measured corners |
"""

from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import InputDesign, design
from drake_limit_walk.walking.soles import SoleGeometry, feet_centre, measured_sole_pose
from drake_limit_walk.walking.state import SteppingOutput, SteppingState, stepping_vector, support_foot, swing_foot
from drake_limit_walk.walking.stepping import (
    ControllerPlan,
    PlanTargets,
    Stepping,
    initial_state,
    ramp,
    swing_profile,
)

__all__ = [
    "ControllerPlan",
    "InputDesign",
    "PlanTargets",
    "SoleGeometry",
    "Stepping",
    "SteppingOutput",
    "SteppingState",
    "WalkingControllerConfig",
    "design",
    "feet_centre",
    "initial_state",
    "measured_sole_pose",
    "ramp",
    "stepping_vector",
    "support_foot",
    "swing_foot",
    "swing_profile",
]
