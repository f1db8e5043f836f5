"""The blocks of the paper's Fig. 2, one LeafSystem per module, and the robot-side estimators.

| Fig. 2 block | module |
|---|---|
| command (vx, vy, yaw rate, refz) | `command_schedule` |
| reach and rate limits on the command (ours) | `command_limiter` |
| input design + stepping (eqs. 1-6) | `walking_controller` (laws: `drake_limit_walk.walking`) |
| reference COM integrator (eqs. 8-9) | `reference_com_integrator` |
| velocity mitigation (eqs. 10-12) | `velocity_mitigation` |
| weight manipulation | `task_weight_scheduler` |
| prioritized IK | `prioritized_ik` |
| joint servo | `joint_servo` |
| robot (kinematic) | `ideal_robot` |
| ankle strategy (ours, physics only) | `torso_stabilizer` |
| estimators | `com_state_estimator`, `sole_corner_estimator`, `contact_monitor` |
"""

from drake_limit_walk.systems.com_state_estimator import ComStateEstimator
from drake_limit_walk.systems.command_limiter import CommandLimiter, CommandLimiterConfig
from drake_limit_walk.systems.command_schedule import CommandSchedule, CommandSegment
from drake_limit_walk.systems.contact_monitor import ContactMonitor
from drake_limit_walk.systems.ideal_robot import IdealRobot
from drake_limit_walk.systems.joint_servo import JointServo, JointServoConfig
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator
from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightScheduler
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer, TorsoStabilizerConfig
from drake_limit_walk.systems.velocity_mitigation import VelocityMitigation
from drake_limit_walk.systems.walking_controller import WalkingController, WalkingControllerConfig

__all__ = [
    "ComStateEstimator",
    "CommandLimiter",
    "CommandLimiterConfig",
    "CommandSchedule",
    "CommandSegment",
    "ContactMonitor",
    "IdealRobot",
    "JointServo",
    "JointServoConfig",
    "PrioritizedIK",
    "ReferenceComIntegrator",
    "SoleCornerEstimator",
    "TaskWeightScheduler",
    "TorsoStabilizer",
    "TorsoStabilizerConfig",
    "VelocityMitigation",
    "WalkingController",
    "WalkingControllerConfig",
]
