"""`Scenario`: everything one run needs, as one dataclass loaded from YAML.

A scenario gathers the robot (plant, contact), the servo, the controller and what to record. It is
loaded with Drake's `yaml_load_typed`, so a YAML file names only the fields it changes; unknown
keys, wrong types and out-of-range values are rejected at load with one message naming the field.

Built-in scenarios live in ``drake_limit_walk/scenarios/*.yaml``; `load_scenario(name_or_path)`
takes either a built-in name or a path to a user's YAML file.
"""


import dataclasses as dc
import typing
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_load_typed

from drake_limit_walk.systems.command_schedule import CommandSegment, validate_schedule
from drake_limit_walk.ik.solver import IkConfig
from drake_limit_walk.systems.joint_servo import JointServoConfig
from drake_limit_walk.robot.plant import RobotConfig
from drake_limit_walk.systems.velocity_mitigation import MITIGATION_MODES
from drake_limit_walk.systems.reference_com_integrator import INTEGRATOR_MODES
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizerConfig
from drake_limit_walk.systems.walking_controller import WalkingControllerConfig

SCENARIO_DIR = Path(__file__).resolve().parents[1] / "scenarios"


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
    """The loop of the paper's Fig. 2: every mode is a field (see docs/walking.md)."""

    # Control period of the controller, integrator, mitigation and IK [s].
    period: float = 0.005
    # Reference COM integrator: "naive" (integrates its own state) | "bounded" (eqs. 8-9).
    integrator: str = "bounded"
    # Velocity mitigation: "none" | "gap" (eqs. 10-12) | "recompute" (IK solved again: baseline).
    mitigation: str = "gap"
    # Gap threshold eps_e of eqs. 11-12 [m] (about 0.4 m/s times the period).
    mitigation_epsilon: float = 0.002
    # What dp[k-1] of eq. 10 is: "mitigated" (the target the IK got) | "raw" (the integrator's).
    mitigation_previous: str = "mitigated"
    # Torso speed above which "recompute" solves the IK again [m/s].
    recompute_body_speed: float = 0.4
    # Which COM is the "actual" one for the integrator, mitigation and weights: "ik" (the IK's
    # achieved COM: the kinematic saturation of eq. 7) | "measured" (the simulated robot's).
    actual_com: str = "ik"
    # Robot: "physics" (MultibodyPlant with contact, servo) | "ideal" (state = IK solution).
    robot: str = "physics"
    # Feed the IK's joint velocities (q_d change per period) to the servo's D term, so the
    # damping does not resist the commanded motion (physics robot).
    servo_velocity_feedforward: bool = True
    # Low-priority weight manipulation: gap-scaled COM weight, and its gap threshold [m].
    gap_scaled_com_weight: bool = True
    gap_epsilon: float = 0.005
    # The IK. Its defaults, except the COM's horizontal multipliers, which the walking loop needs
    # (see IkConfig.com_horizontal_multiplier and docs/walking.md).
    ik: IkConfig = dc.field(default_factory=lambda: IkConfig(com_horizontal_multiplier=True))
    # Ankle strategy between the IK and the servo (physics robot; beyond the paper).
    stabilizer: TorsoStabilizerConfig = dc.field(default_factory=TorsoStabilizerConfig)
    controller: WalkingControllerConfig = dc.field(default_factory=WalkingControllerConfig)
    # The command: piecewise-constant segments (start [s], vx, vy [m/s], yaw_rate [rad/s], refz [m]).
    schedule: list[CommandSegment] = dc.field(default_factory=lambda: [CommandSegment()])

    def validate(self) -> None:
        if not np.isfinite(self.period) or not 0.001 <= self.period <= 0.02:
            raise ScenarioError(f"walking.period={self.period!r} must be in [0.001, 0.02] s")
        for name, value, allowed in (
            ("integrator", self.integrator, INTEGRATOR_MODES),
            ("mitigation", self.mitigation, MITIGATION_MODES),
            ("mitigation_previous", self.mitigation_previous, ("mitigated", "raw")),
            ("actual_com", self.actual_com, ACTUAL_COM_MODES),

            ("robot", self.robot, ROBOT_MODES),
        ):
            if value not in allowed:
                raise ScenarioError(f"walking.{name}={value!r} is not one of {allowed}")
        for name in ("mitigation_epsilon", "recompute_body_speed", "gap_epsilon"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise ScenarioError(f"walking.{name}={value!r} must be a positive number")
        try:
            self.ik.validate()
            self.controller.validate()
            self.stabilizer.validate()
            validate_schedule(self.schedule, "walking.schedule")
        except ValueError as e:
            raise ScenarioError(str(e).replace("ik.", "walking.ik.").replace(
                "controller.", "walking.controller.")) from e


@dc.dataclass
class Scenario:
    """One run: robot, servo, controller, duration, recording."""

    # Name used in results and listings.
    name: str = "stand"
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
    walking: WalkingConfig = dc.field(default_factory=WalkingConfig)
    servo: JointServoConfig = dc.field(default_factory=JointServoConfig)
    record: RecordConfig = dc.field(default_factory=RecordConfig)
    # Evaluation window: the last fraction of the run over which mean velocities are taken.
    evaluation_fraction: float = 0.6

    def validate(self) -> None:
        """Raises ScenarioError naming the field, the value and what is allowed."""
        try:
            self.robot.validate()
            self.servo.validate()
        except ValueError as e:
            raise ScenarioError(str(e)) from e
        if not np.isfinite(self.duration) or self.duration <= 0:
            raise ScenarioError(f"duration={self.duration!r} must be a positive number of seconds")
        if not np.isfinite(self.initial_com_height) or not 0.1 < self.initial_com_height < 0.4:
            raise ScenarioError(
                f"initial_com_height={self.initial_com_height!r} must be in (0.1, 0.4) m"
            )
        if self.controller not in CONTROLLERS:
            raise ScenarioError(f"controller={self.controller!r} is not one of {CONTROLLERS}")
        # (A segment starting after the end is allowed: shortened runs never reach it.)
        self.walking.validate()
        r = self.record
        if not np.isfinite(r.log_period) or r.log_period <= 0:
            raise ScenarioError(f"record.log_period={r.log_period!r} must be positive")
        if r.log_period < self.robot.plant.time_step:
            raise ScenarioError(
                f"record.log_period={r.log_period!r} must be >= robot.plant.time_step="
                f"{self.robot.plant.time_step!r}"
            )
        if not np.isfinite(r.replay_fps) or not 1 <= r.replay_fps <= 120:
            raise ScenarioError(f"record.replay_fps={r.replay_fps!r} must be in [1, 120]")
        if not 0 < self.evaluation_fraction <= 1:
            raise ScenarioError(
                f"evaluation_fraction={self.evaluation_fraction!r} must be in (0, 1]"
            )


CONTROLLERS = ("hold", "walking")


def builtin_scenarios() -> list[str]:
    """Names of the bundled scenarios."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def _check_keys(data: object, schema: type, prefix: str = "") -> None:
    """Rejects a key that is not a field of the (nested) dataclass, naming its full path."""
    fields = _schema_fields(schema)
    if not isinstance(data, dict) or fields is None:
        return
    for key, value in data.items():
        if key not in fields:
            where = f" in {prefix[:-1]!r}" if prefix else ""
            raise ScenarioError(
                f"unknown key {prefix + str(key)!r}; allowed keys{where} are {sorted(fields)}"
            )
        ftype = fields[key]
        if _schema_fields(ftype) is not None:
            _check_keys(value, ftype, prefix=f"{prefix}{key}.")
        elif typing.get_origin(ftype) is list and isinstance(value, list):
            (item_type,) = typing.get_args(ftype)
            for i, item in enumerate(value):
                _check_keys(item, item_type, prefix=f"{prefix}{key}[{i}].")


def _schema_fields(schema: object) -> dict[str, object] | None:
    """Field name -> type of a dataclass or of a Drake struct bound with ``__fields__``."""
    if isinstance(schema, type) and dc.is_dataclass(schema):
        return {f.name: f.type for f in dc.fields(schema)}
    if isinstance(schema, type) and hasattr(schema, "__fields__"):
        return {f.name: f.type for f in schema.__fields__}
    return None


def load_scenario_text(text: str, *, source: str = "<string>") -> Scenario:
    """Parses and validates scenario YAML text (fields not given keep their defaults)."""
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as e:
        msg = " ".join(str(e).split())
        raise ScenarioError(f"{source}: malformed YAML: {msg}") from e
    if raw is not None and not isinstance(raw, dict):
        raise ScenarioError(f"{source}: a scenario must be a mapping of keys to values")
    try:
        _check_keys(raw or {}, Scenario)
    except ScenarioError as e:
        raise ScenarioError(f"{source}: {e}") from e
    try:
        scenario = yaml_load_typed(schema=Scenario, data=text)
    except Exception as e:  # yaml errors, unknown fields (RuntimeError), bad types (ValueError)
        msg = " ".join(str(e).split())
        raise ScenarioError(f"{source}: {msg}") from e
    try:
        scenario.validate()
    except ScenarioError as e:
        raise ScenarioError(f"{source}: {e}") from e
    return scenario


def _apply_override(raw: dict, override: str) -> None:
    """Sets ``a.b.c=value`` (value parsed as YAML) in the raw scenario mapping."""
    if "=" not in override:
        raise ScenarioError(f"--set {override!r}: expected KEY=VALUE, e.g. walking.integrator=naive")
    key, text = override.split("=", 1)
    key = key.strip()
    if not key:
        raise ScenarioError(f"--set {override!r}: the key is empty")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ScenarioError(f"--set {override!r}: the value is not valid YAML ({' '.join(str(e).split())})") from e
    parts = key.split(".")
    schema: object = Scenario
    node = raw
    for i, part in enumerate(parts):
        fields = _schema_fields(schema)
        where = ".".join(parts[:i]) or "the scenario"
        if fields is None:
            raise ScenarioError(f"--set {override!r}: {where!r} has no field {part!r}")
        if part not in fields:
            raise ScenarioError(
                f"--set {override!r}: unknown key {'.'.join(parts[: i + 1])!r}; allowed keys in "
                f"{where!r} are {sorted(fields)}")
        if i == len(parts) - 1:
            node[part] = value
        else:
            child = node.get(part)
            if not isinstance(child, dict):
                child = {}
                node[part] = child
            node = child
            schema = fields[part]


def load_scenario(name_or_path: str, overrides: list[str] | tuple[str, ...] = ()) -> Scenario:
    """Loads a built-in scenario by name, or a YAML file by path, then applies overrides.

    Args:
        name_or_path: a built-in name (see `builtin_scenarios`) or a path to a YAML file.
        overrides: ``KEY=VALUE`` strings (dotted keys, YAML values), e.g.
            ``walking.ik.priority=weighted`` or ``walking.schedule=[{start: 0, vx: 0.05}]``.

    Raises:
        ScenarioError: unknown name, missing file, malformed YAML, unknown key or bad value.
    """
    path = _scenario_path(name_or_path)
    text = path.read_text(encoding="utf-8")
    if not overrides:
        return load_scenario_text(text, source=str(name_or_path))
    try:
        raw = yaml.safe_load(text) or {}
    except yaml.YAMLError as e:
        raise ScenarioError(f"{name_or_path}: malformed YAML: {' '.join(str(e).split())}") from e
    for override in overrides:
        _apply_override(raw, override)
    source = f"{name_or_path} with --set {' '.join(overrides)}"
    return load_scenario_text(yaml.safe_dump(raw, sort_keys=False), source=source)


def _scenario_path(name_or_path: str) -> Path:
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.is_file():
            raise ScenarioError(f"scenario file {name_or_path!r} does not exist")
    else:
        path = SCENARIO_DIR / f"{name_or_path}.yaml"
        if not path.is_file():
            raise ScenarioError(
                f"unknown scenario {name_or_path!r}; built-in scenarios are "
                f"{builtin_scenarios()}, or give a path to a .yaml file"
            )
    return path
