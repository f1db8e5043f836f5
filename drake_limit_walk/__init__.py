"""drake_limit_walk: a humanoid walking at the limit of its kinematics, as Drake systems.

The blocks of the paper's Fig. 2 (one LeafSystem each, `systems/`), the IK (`ik/`), the robot
(`robot/`), the experiments (`experiments/`), and, here at the top, the builders that wire them:
`MakeWalkingDiagram`, `MakeHoldDiagram`, `MakePhysicsRobot`, `MakeIdealRobot`. See the README
for a tour and docs/ for the decisions.
"""

from drake_limit_walk.built_diagram import BuiltDiagram, read_logs
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.experiments.sweep import DaskEngine, LocalEngine, load_sweep, run_sweep
from drake_limit_walk.hold_diagram import MakeHoldDiagram
from drake_limit_walk.ik.posture import FindComHeightLimits, SetStandingState, SolveStandingPosture
from drake_limit_walk.ik.solver import IkConfig, IkTargets, PrioritizedIkSolver
from drake_limit_walk.robot.description import RobotDescription, load_robot_description, robot_description
from drake_limit_walk.robot.plant import AddMightyPlant, AddRobotPlant, MakeMightyPlant, MakeRobotPlant, RobotConfig
from drake_limit_walk.robot_diagrams import MakeIdealRobot, MakePhysicsRobot
from drake_limit_walk.scenario import Scenario, WalkingConfig
from drake_limit_walk.systems.com_state_estimator import ComStateEstimator
from drake_limit_walk.systems.command_schedule import CommandSchedule, CommandSegment
from drake_limit_walk.systems.contact_monitor import ContactMonitor
from drake_limit_walk.systems.disturbance_source import Disturbance, DisturbanceSource
from drake_limit_walk.systems.ideal_robot import IdealRobot
from drake_limit_walk.systems.joint_servo import JointServo, JointServoConfig
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK
from drake_limit_walk.systems.reference_com_integrator import (
    ReferenceComIntegrator,
    ReferenceComIntegratorConfig,
)
from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator
from drake_limit_walk.systems.task_weight_scheduler import (
    TaskWeightScheduler,
    TaskWeightSchedulerConfig,
)
from drake_limit_walk.systems.tick_recorder import TickRecorder
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer, TorsoStabilizerConfig
from drake_limit_walk.systems.velocity_mitigation import (
    VelocityMitigation,
    VelocityMitigationConfig,
)
from drake_limit_walk.systems.walking_controller import WalkingController, WalkingControllerConfig
from drake_limit_walk.walking_diagram import MakeWalkingDiagram

__all__ = [
    "AddMightyPlant",
    "AddRobotPlant",
    "BuiltDiagram",
    "ComStateEstimator",
    "CommandSchedule",
    "CommandSegment",
    "ContactMonitor",
    "DaskEngine",
    "Disturbance",
    "DisturbanceSource",
    "FindComHeightLimits",
    "IdealRobot",
    "IkConfig",
    "IkTargets",
    "JointServo",
    "JointServoConfig",
    "LocalEngine",
    "MakeHoldDiagram",
    "MakeIdealRobot",
    "MakeMightyPlant",
    "MakeRobotPlant",
    "MakePhysicsRobot",
    "MakeWalkingDiagram",
    "PrioritizedIK",
    "PrioritizedIkSolver",
    "ReferenceComIntegrator",
    "ReferenceComIntegratorConfig",
    "RobotConfig",
    "RobotDescription",
    "Scenario",
    "SetStandingState",
    "SoleCornerEstimator",
    "SolveStandingPosture",
    "TaskWeightScheduler",
    "TaskWeightSchedulerConfig",
    "TickRecorder",
    "TorsoStabilizer",
    "TorsoStabilizerConfig",
    "VelocityMitigation",
    "VelocityMitigationConfig",
    "WalkingConfig",
    "WalkingController",
    "WalkingControllerConfig",
    "load_robot_description",
    "load_scenario",
    "load_sweep",
    "read_logs",
    "run_scenario",
    "robot_description",
    "run_sweep",
]
