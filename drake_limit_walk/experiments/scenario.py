"""`Scenario`: everything one run needs, as one dataclass loaded from YAML.

A scenario gathers the robot (plant, contact), the servo, the controller and what to record. It is
loaded with Drake's `yaml_load_typed`, so a YAML file names only the fields it changes; unknown
keys, wrong types and out-of-range values are rejected at load with one message naming the field.

Built-in scenarios live in ``drake_limit_walk/scenarios/*.yaml``; `load_scenario(name_or_path)`
takes either a built-in name or a path to a user's YAML file.
"""


import dataclasses as dc
import re
import typing
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.systems.analysis import SimulatorConfig

from drake_limit_walk.experiments.presets import PRESETS
from drake_limit_walk.ik.solver import IkConfig
from drake_limit_walk.robot.plant import RobotConfig
from drake_limit_walk.systems.command_limiter import CommandLimiterConfig
from drake_limit_walk.systems.command_schedule import CommandSegment, validate_schedule
from drake_limit_walk.systems.disturbance_source import Disturbance
from drake_limit_walk.systems.joint_servo import JointServoConfig
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegratorConfig
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightSchedulerConfig
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizerConfig
from drake_limit_walk.systems.velocity_mitigation import VelocityMitigationConfig
from drake_limit_walk.walking.config import WalkingControllerConfig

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
    # Reach and rate limits on the command, with the reason logged (ours; the paper preset
    # leaves it out).
    command_limits: CommandLimiterConfig = dc.field(default_factory=CommandLimiterConfig)
    # The command: piecewise-constant segments (start [s], vx, vy [m/s], yaw_rate [rad/s], refz [m]).
    schedule: list[CommandSegment] = dc.field(default_factory=lambda: [CommandSegment()])

    def validate(self) -> None:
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
        for block in (self.integrator, self.mitigation, self.task_weights, self.ik,
                      self.controller, self.stabilizer, self.command_limits):
            try:
                block.validate()
            except ValueError as e:
                raise ScenarioError(f"walking.{e}") from e
        try:
            validate_schedule(self.schedule, "walking.schedule")
        except ValueError as e:
            raise ScenarioError(str(e)) from e


@dc.dataclass
class Scenario:
    """One run: robot, servo, controller, duration, recording."""

    # Name used in results and listings.
    name: str = "stand"
    # A method preset applied before this scenario's own fields: "" (none) | "paper" |
    # "proposed" | "conventional" (`presets.PRESETS`; docs/paper_setting.md).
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
        except ValueError as e:
            raise ScenarioError(str(e)) from e
        if not np.isfinite(self.duration) or self.duration <= 0:
            raise ScenarioError(f"duration={self.duration!r} must be a positive number of seconds")
        if not np.isfinite(self.initial_com_height) or not 0.1 < self.initial_com_height < 0.4:
            raise ScenarioError(
                f"initial_com_height={self.initial_com_height!r} must be in (0.1, 0.4) m"
            )
        if self.preset and self.preset not in PRESETS:
            raise ScenarioError(f"preset={self.preset!r} is not one of {sorted(PRESETS)} (or '' for none)")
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


def builtin_scenarios() -> list[str]:
    """Names of the bundled scenarios."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def _check_keys(data: object, schema: type, prefix: str = "") -> None:
    """Rejects a key that is not a field of the (nested) dataclass, naming its full path."""
    fields = _schema_fields(schema)
    if fields is None:
        return
    if not isinstance(data, dict):
        where = repr(prefix[:-1]) if prefix else "the scenario"
        raise ScenarioError(
            f"{where} must be a mapping of {schema.__name__}'s fields {sorted(fields)}, "
            f"not {data!r}; e.g. {prefix[:-1] or 'walking'}: {{{next(iter(fields))}: ...}}")
    for key, value in data.items():
        if key not in fields:
            where = f" in {prefix[:-1]!r}" if prefix else ""
            raise ScenarioError(
                f"unknown key {prefix + str(key)!r}; allowed keys{where} are {sorted(fields)}"
            )
        ftype = fields[key]
        if _schema_fields(ftype) is not None:
            _check_keys(value, ftype, prefix=f"{prefix}{key}.")
        elif typing.get_origin(ftype) is list:
            (item_type,) = typing.get_args(ftype)
            if not isinstance(value, list):
                raise ScenarioError(
                    f"{prefix + str(key)!r} must be a list, not {value!r}"
                    + (f"; e.g. {_example(item_type)}" if _schema_fields(item_type) else ""))
            for i, item in enumerate(value):
                _check_keys(item, item_type, prefix=f"{prefix}{key}[{i}].")


def _example(item_type: type) -> str:
    """A one-item YAML list of ``item_type`` at its defaults, e.g. for an error message."""
    text = yaml_dump_typed(item_type()).strip().replace("\n", ", ")
    return f"[{{{text}}}]"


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
    preset = (raw or {}).get("preset") or ""
    if preset and preset not in PRESETS:
        raise ScenarioError(f"{source}: preset={preset!r} is not one of {sorted(PRESETS)} (or '' for none)")
    if not preset:
        return _validated(_load_typed(text, source), source)
    # The preset first (its overrides on the defaults), then the file's own fields on top.
    defaults = _apply(Scenario(), [f"preset={preset}"], source)
    return _validated(_load_typed(text, source, defaults=defaults), source)


def _load_typed(text: str, where: str, defaults: Scenario | None = None) -> Scenario:
    """Drake's typed loader; its errors (bad types: RuntimeError, ValueError) on one line."""
    try:
        if defaults is None:
            return yaml_load_typed(schema=Scenario, data=text)
        return yaml_load_typed(schema=Scenario, data=text, defaults=defaults)
    except Exception as e:
        raise ScenarioError(f"{where}: {' '.join(str(e).split())}") from e


def _validated(scenario: Scenario, where: str) -> Scenario:
    try:
        scenario.validate()
    except ScenarioError as e:
        raise ScenarioError(f"{where}: {e}") from e
    return scenario


_KEY_PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$")


def _parse_key(override: str, key: str) -> list[tuple[str, int | None]]:
    """``walking.schedule[0].vx`` -> [("walking", None), ("schedule", 0), ("vx", None)]."""
    parts = []
    for part in key.split("."):
        match = _KEY_PART.match(part.strip())
        if not match:
            raise ScenarioError(
                f"--set {override!r}: {part!r} is not a field name or NAME[INDEX] "
                "(e.g. walking.integrator.mode or walking.schedule[0].vx)")
        parts.append((match[1], None if match[2] is None else int(match[2])))
    return parts


def _override_snippet(override: str, scenario: Scenario) -> dict:
    """``a.b.c=value`` -> ``{a: {b: {c: value}}}`` (the value parsed as YAML).

    A list item is addressed by index, ``walking.schedule[0].vx=0.15``: the snippet then carries
    the whole list (the scenario's current items, with that one field changed), because a list
    is replaced whole when loaded.
    """
    if "=" not in override:
        raise ScenarioError(f"--set {override!r}: expected KEY=VALUE, e.g. walking.integrator.mode=naive")
    key, text = override.split("=", 1)
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise ScenarioError(f"--set {override!r}: the key is empty or has an empty part")
    parts = _parse_key(override, key)
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ScenarioError(f"--set {override!r}: the value is not valid YAML ({' '.join(str(e).split())})") from e
    first = next((i for i, (_, index) in enumerate(parts) if index is not None), None)
    if first is not None:
        value = _set_in_list(override, yaml.safe_load(yaml_dump_typed(scenario)), parts, first, value)
        parts = parts[:first + 1]
    for name, _ in reversed(parts):
        value = {name: value}
    return value


def _set_in_list(override: str, data: dict, parts: list, first: int, value: object) -> list:
    """The whole list named by ``parts[first]`` (found in ``data``), with ``value`` set at the path."""
    node: object = data
    path = ""
    for depth, (name, index) in enumerate(parts):
        path += ("." if path else "") + name
        if not isinstance(node, dict):
            raise ScenarioError(f"--set {override!r}: {path.rsplit('.', 1)[0]!r} has no fields")
        if depth == len(parts) - 1 and index is None:
            node[name] = value  # an unknown name is reported by _check_keys with the allowed ones
            break
        if index is None:
            node = node.setdefault(name, {})
            continue
        if name not in node:
            raise ScenarioError(f"--set {override!r}: {path!r} is not a field of the scenario")
        items = node[name]
        if not isinstance(items, list):
            raise ScenarioError(f"--set {override!r}: {path!r} is not a list, so it takes no [{index}]")
        if index >= len(items):
            raise ScenarioError(
                f"--set {override!r}: {path}[{index}] is past the end; {path!r} has {len(items)} "
                f"item(s), indices 0..{len(items) - 1}" if items else
                f"--set {override!r}: {path!r} is empty; set the whole list instead")
        path += f"[{index}]"
        if depth == len(parts) - 1:
            items[index] = value
            break
        node = items[index]
    outer = data
    for name, _ in parts[:first]:
        outer = outer[name]
    return outer[parts[first][0]]


def apply_overrides(scenario: Scenario, overrides: list[str] | tuple[str, ...], *,
                    source: str = "<scenario>") -> Scenario:
    """A new scenario: ``scenario`` with each ``KEY=VALUE`` merged in, then validated.

    Each override becomes a YAML snippet ``{a: {b: value}}`` loaded with Drake's
    ``yaml_load_typed(..., defaults=scenario)`` (hardware_sim's way): fields it does not name
    keep their values, a list (e.g. ``walking.schedule``) is replaced whole. The snippet's keys
    are checked first, so an unknown key is named with its full path and the allowed keys.
    """
    return _validated(_apply(scenario, overrides, source), f"{source} with --set {' '.join(overrides)}")


def _apply(scenario: Scenario, overrides, source: str) -> Scenario:
    """`apply_overrides` without the final validation; ``preset=NAME`` expands in place."""
    result = scenario
    for override in overrides:
        key, _, value = override.partition("=")
        if key.strip() == "preset":
            name = yaml.safe_load(value) if value.strip() else ""
            if name and name not in PRESETS:
                raise ScenarioError(f"--set {override!r}: preset {name!r} is not one of {sorted(PRESETS)}")
            if name:
                result = _apply(result, PRESETS[name], f"{source} preset {name}")
        snippet = _override_snippet(override, result)
        try:
            _check_keys(snippet, Scenario)
        except ScenarioError as e:
            raise ScenarioError(f"--set {override!r}: {e}") from e
        result = _load_typed(yaml.safe_dump(snippet), f"--set {override!r}", defaults=result)
    return result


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
    scenario = load_scenario_text(path.read_text(encoding="utf-8"), source=str(name_or_path))
    if not overrides:
        return scenario
    return apply_overrides(scenario, overrides, source=str(name_or_path))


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
