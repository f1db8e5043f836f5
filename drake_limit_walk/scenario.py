"""`Scenario`: everything one run needs, as one dataclass (the builders' input).

A scenario gathers the robot (plant, contact), the ground (`terrain`), the servo, the walking loop's blocks (one config
each, `WalkingConfig`) and what to record. `validate()` rejects an out-of-range value with one
message naming the field, the value and what is allowed. Loading one from YAML (built-ins, files,
``--set`` overrides, presets) is `experiments.scenario.load_scenario`'s job, above the builders.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.analysis import SimulatorConfig

from drake_limit_walk.ik.config import IkConfig
from drake_limit_walk.robot.plant import RobotConfig
from drake_limit_walk.robot.terrain import TerrainConfig
from drake_limit_walk.systems.command_limiter import CommandLimiterConfig
from drake_limit_walk.systems.command_schedule import REFZ_RANGE, CommandSegment, validate_schedule
from drake_limit_walk.systems.disturbance_source import Disturbance
from drake_limit_walk.systems.joint_servo import JointServoConfig
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegratorConfig
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightSchedulerConfig
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizerConfig
from drake_limit_walk.systems.velocity_mitigation import VelocityMitigationConfig
from drake_limit_walk.walking.balance import BalanceFeedbackConfig
from drake_limit_walk.walking.config import WalkingControllerConfig


class ScenarioError(ValueError):
    """A scenario could not be loaded: the message says what is wrong and what is allowed."""


@dc.dataclass
class RecordConfig:
    """What a run records."""

    # Period of the time-series log [s].
    log_period: float = 0.005
    # Write a Meshcat replay (replay.html).
    replay: bool = True
    # Frame rate of the replay [1/s]; lower keeps replay.html small.
    replay_fps: float = 30.0


ACTUAL_COM_MODES = ("ik", "measured")
ROBOT_MODES = ("physics", "ideal")


@dc.dataclass
class WalkingConfig:
    """The loop of the paper's Fig. 2: one config per block, every mode a field (docs/walking.md)."""

    # Control period of the controller, integrator, mitigation and IK [s].
    period: float = 0.005
    # g of the COM-ZMP model (eq. 3) in the controller's vertical law and the integrator
    # [m/s^2] (the paper: 9.8; ours 9.81, Drake's; the plant's own gravity is Drake's 9.81).
    gravity: float = 9.81
    # Which COM is the "actual" one for the integrator, mitigation and weights: "ik" (the IK's
    # achieved COM: the kinematic saturation of eq. 7) | "measured" (the simulated robot's).
    actual_com: str = "ik"
    # Robot: "physics" (MultibodyPlant with contact, servo) | "ideal" (state = IK solution).
    robot: str = "physics"
    # The reference COM integrator (eqs. 8-9): naive or bounded.
    integrator: ReferenceComIntegratorConfig = dc.field(
        default_factory=ReferenceComIntegratorConfig)
    # The velocity mitigation (eqs. 10-12), or the recompute baseline.
    mitigation: VelocityMitigationConfig = dc.field(default_factory=VelocityMitigationConfig)
    # The low-priority weight manipulation (gap-scaled COM weight).
    task_weights: TaskWeightSchedulerConfig = dc.field(default_factory=TaskWeightSchedulerConfig)
    # The IK. Its defaults, except the COM's horizontal multipliers, which the walking loop needs
    # (see IkConfig.com_horizontal_multiplier and docs/walking.md).
    ik: IkConfig = dc.field(default_factory=lambda: IkConfig(com_horizontal_multiplier=True))
    # Ankle strategy between the IK and the servo (physics robot; beyond the paper).
    stabilizer: TorsoStabilizerConfig = dc.field(default_factory=TorsoStabilizerConfig)
    controller: WalkingControllerConfig = dc.field(default_factory=WalkingControllerConfig)
    # The measured COM in the controller's laws, the integrator keeping the IK's (ours; physics
    # robot; off by default and in the paper preset).
    balance: BalanceFeedbackConfig = dc.field(default_factory=BalanceFeedbackConfig)
    # Reach and rate limits on the command, with the reason logged (ours; the paper preset
    # leaves it out).
    command_limits: CommandLimiterConfig = dc.field(default_factory=CommandLimiterConfig)
    # The command: piecewise-constant segments (start [s], vx, vy [m/s], yaw_rate [rad/s], refz [m]).
    schedule: list[CommandSegment] = dc.field(default_factory=lambda: [CommandSegment()])

    def validate(self, refz_range: tuple[float, float] = REFZ_RANGE) -> None:
        """Raises ScenarioError naming the field, the value and what is allowed (``refz_range``:
        the robot's typo bounds on refz, its description's ``com_height_bounds.refz``) [m]."""
        if not np.isfinite(self.period) or not 0.001 <= self.period <= 0.02:
            raise ScenarioError(f"walking.period={self.period!r} must be in [0.001, 0.02] s")
        if not np.isfinite(self.gravity) or not 9.0 <= self.gravity <= 10.5:
            raise ScenarioError(f"walking.gravity={self.gravity!r} must be in [9.0, 10.5] m/s^2")
        for name, value, allowed in (
            ("actual_com", self.actual_com, ACTUAL_COM_MODES),
            ("robot", self.robot, ROBOT_MODES),
        ):
            if value not in allowed:
                raise ScenarioError(f"walking.{name}={value!r} is not one of {allowed}")
        if self.balance.enabled and self.actual_com != "ik":
            raise ScenarioError("walking.balance.enabled needs walking.actual_com='ik' (it adds the measured "
                                f"COM's deviation to the IK's), not {self.actual_com!r}")
        for block in (self.integrator, self.mitigation, self.task_weights, self.ik,
                      self.controller, self.stabilizer, self.command_limits, self.balance):
            try:
                block.validate()
            except ValueError as e:
                raise ScenarioError(f"walking.{e}") from e
        try:
            validate_schedule(self.schedule, "walking.schedule", refz_range)
        except ValueError as e:
            raise ScenarioError(str(e)) from e


@dc.dataclass
class Scenario:
    """One run: robot, servo, controller, duration, recording."""

    # Name used in results and listings.
    name: str = "stand"
    # A method preset applied before this scenario's own fields when the scenario is loaded:
    # "" (none) | "paper" | "proposed" | "conventional" | ... (`experiments.presets.PRESETS`;
    # docs/paper_setting.md). The builders do not read it: a loaded scenario has it applied.
    preset: str = ""
    # One-line description.
    description: str = ""
    # Simulated time [s].
    duration: float = 5.0
    # COM height of the initial standing posture [m] (soles flat, torso upright).
    initial_com_height: float = 0.27
    # "hold": the servo holds the initial posture (no walking controller);
    # "walking": the loop of the paper's Fig. 2 (see `walking`).
    controller: str = "hold"
    robot: RobotConfig = dc.field(default_factory=RobotConfig)
    # The ground (ours, beyond the paper's flat floor): boxes, a rough floor, whether the
    # controller is told it (`robot.terrain`). Flat by default.
    terrain: TerrainConfig = dc.field(default_factory=TerrainConfig)
    walking: WalkingConfig = dc.field(default_factory=WalkingConfig)
    servo: JointServoConfig = dc.field(default_factory=JointServoConfig)
    record: RecordConfig = dc.field(default_factory=RecordConfig)
    # Drake's simulator settings (applied with ApplySimulatorConfig; the plant is discrete, so
    # the integrator settings matter only for continuous blocks, of which there are none).
    simulator: SimulatorConfig = dc.field(default_factory=SimulatorConfig)
    # Evaluation window: the last fraction of the run over which mean velocities are taken.
    evaluation_fraction: float = 0.6
    # Pushes on the physics robot (ours, beyond the paper): see `Disturbance`.
    disturbances: list[Disturbance] = dc.field(default_factory=list)
    # Stop simulating once the robot has fallen (torso tilt beyond 30 degrees, checked every
    # 0.1 s of simulated time); the metrics then cover the time simulated. Ours: sweeps use it
    # so a fallen point does not cost a whole run.
    stop_on_fall: bool = False

    def validate(self) -> None:
        """Raises ScenarioError naming the field, the value and what is allowed."""
        try:
            self.robot.validate()
            self.servo.validate()
            self.terrain.validate()
        except ValueError as e:
            raise ScenarioError(str(e)) from e
        if not self.terrain.flat:
            if self.controller == "walking" and self.walking.robot != "physics":
                raise ScenarioError("terrain is ground for the physics robot; the ideal robot (walking.robot="
                                    f"{self.walking.robot!r}) has no contact: set walking.robot=physics or "
                                    "remove the terrain")
            if self.robot.contact_sensing != "force":  # (checked before the ideal robot's below)
                raise ScenarioError("terrain needs robot.contact_sensing=force: the 'height' flags take the "
                                    "floor to be z = 0")
        if not np.isfinite(self.duration) or self.duration <= 0:
            raise ScenarioError(f"duration={self.duration!r} must be a positive number of seconds")
        bounds = self.robot.robot_description().com_height_bounds
        lo, hi = bounds.initial
        if not np.isfinite(self.initial_com_height) or not lo < self.initial_com_height < hi:
            raise ScenarioError(
                f"initial_com_height={self.initial_com_height!r} must be in ({lo:g}, {hi:g}) m"
                f" for robot {self.robot.name!r}"
            )
        if self.controller not in CONTROLLERS:
            raise ScenarioError(f"controller={self.controller!r} is not one of {CONTROLLERS}")
        if self.controller == "walking" and self.walking.robot == "ideal" and self.robot.contact_sensing != "height":
            raise ScenarioError("robot.contact_sensing='force' needs contact forces; the ideal robot (walking.robot="
                                "'ideal') has none: set robot.contact_sensing=height")
        # (A segment starting after the end is allowed: shortened runs never reach it.)
        self.walking.validate(tuple(bounds.refz))
        r = self.record
        if not np.isfinite(r.log_period) or r.log_period <= 0:
            raise ScenarioError(f"record.log_period={r.log_period!r} must be positive")
        if r.log_period < self.robot.plant.time_step:
            raise ScenarioError(
                f"record.log_period={r.log_period!r} must be >= robot.plant.time_step="
                f"{self.robot.plant.time_step!r}"
            )
        ticks = r.log_period / self.walking.period
        if self.controller == "walking" and ticks > 1 and abs(ticks - round(ticks)) > 1e-6:
            raise ScenarioError(
                f"record.log_period={r.log_period!r} must be a whole multiple of walking.period="
                f"{self.walking.period!r} (the walking loop logs whole control ticks), or at most one tick")
        if not np.isfinite(r.replay_fps) or not 1 <= r.replay_fps <= 120:
            raise ScenarioError(f"record.replay_fps={r.replay_fps!r} must be in [1, 120]")
        sim = self.simulator
        for name, value, ok in (
            ("target_realtime_rate", sim.target_realtime_rate, sim.target_realtime_rate >= 0),
            ("max_step_size", sim.max_step_size, sim.max_step_size > 0),
            ("accuracy", sim.accuracy, sim.accuracy > 0),
        ):
            if not (np.isfinite(value) and ok):
                raise ScenarioError(f"simulator.{name}={value!r} must be a finite number "
                                    f"{'>= 0' if name == 'target_realtime_rate' else '> 0'}")
        for i, d in enumerate(self.disturbances):
            try:
                d.validate(f"disturbances[{i}]")
            except ValueError as e:
                raise ScenarioError(str(e)) from e
        if self.disturbances and (self.controller == "walking" and self.walking.robot != "physics"):
            raise ScenarioError("disturbances act on the physics robot only; with walking.robot="
                                f"{self.walking.robot!r} remove them or set walking.robot=physics")
        if not 0 < self.evaluation_fraction <= 1:
            raise ScenarioError(
                f"evaluation_fraction={self.evaluation_fraction!r} must be in (0, 1]"
            )


CONTROLLERS = ("hold", "walking")
