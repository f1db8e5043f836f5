"""Loading a `Scenario` (the schema: `drake_limit_walk.scenario`) from YAML, with overrides.

A scenario is loaded with Drake's `yaml_load_typed`, so a YAML file names only the fields it
changes; unknown keys, wrong types, unknown presets and out-of-range values are rejected at load
with one message naming the field. ``--set KEY=VALUE`` overrides and the method presets
(`presets.PRESETS`) are applied here.

Built-in scenarios live in ``drake_limit_walk/scenarios/*.yaml``; `load_scenario(name_or_path)`
takes either a built-in name or a path to a user's YAML file.
"""


import dataclasses as dc
import re
import typing
from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

from drake_limit_walk.experiments.presets import PRESETS
from drake_limit_walk.robot.plant import RobotConfig
from drake_limit_walk.robot.sizes import derived_size_defaults
from drake_limit_walk.scenario import (  # noqa: F401 (the schema, re-exported where loading lives)
    ACTUAL_COM_MODES,
    CONTROLLERS,
    ROBOT_MODES,
    RecordConfig,
    Scenario,
    ScenarioError,
    WalkingConfig,
)

SCENARIO_DIR = Path(__file__).resolve().parents[1] / "scenarios"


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


def load_scenario_text(text: str, *, source: str = "<string>", robot: RobotConfig | None = None,
                       validate: bool = True) -> Scenario:
    """Parses and validates scenario YAML text (fields not given keep their defaults).

    The layers, each over the one before: the defaults, the robot's sizes derived from its model
    (`robot.sizes`; mighty has none) and its description's ``scenario_defaults``, the method
    preset, the text's fields.
    ``robot``: the robot whose defaults to take (None: the one the text names). ``validate``
    False leaves the validation to the caller (overrides still to come).
    """
    check = _validated if validate else (lambda scenario, where: scenario)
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
    plain = None  # the text over the plain defaults: the scenario itself when nothing goes under it
    if robot is None:
        plain = _load_typed(text, source)
        robot = plain.robot
    defaults = _robot_defaults(robot, source)
    if not preset:
        if defaults is None:
            return check(plain if plain is not None else _load_typed(text, source), source)
        return check(_load_typed(text, source, defaults=defaults), source)
    # The preset first (its overrides on the defaults), then the file's own fields on top.
    defaults = _apply(defaults or Scenario(), [f"preset={preset}"], source)
    return check(_load_typed(text, source, defaults=defaults), source)


def _robot_defaults(robot: RobotConfig, source: str) -> Scenario | None:
    """The defaults with the robot's derived sizes and ``scenario_defaults`` applied (None: it has
    neither)."""
    try:
        description = robot.robot_description()
        overrides = derived_size_defaults(description) + list(description.scenario_defaults)
    except ValueError as e:
        raise ScenarioError(f"{source}: {e}") from e
    if not overrides:
        return None
    base = Scenario()
    base.robot.name, base.robot.description = robot.name, robot.description
    return _apply(base, overrides, f"{source}: robot {robot.name!r}'s sizes and scenario_defaults")


def _load_typed(text: str, where: str, defaults: Scenario | None = None) -> Scenario:
    """Drake's typed loader; its errors (bad types: RuntimeError, ValueError) on one line."""
    try:
        if defaults is None:
            return yaml_load_typed(schema=Scenario, data=text)
        return yaml_load_typed(schema=Scenario, data=text, defaults=defaults)
    except Exception as e:
        raise ScenarioError(f"{where}: {' '.join(str(e).split())}") from e


def _validated(scenario: Scenario, where: str) -> Scenario:
    if scenario.preset and scenario.preset not in PRESETS:
        raise ScenarioError(f"{where}: preset={scenario.preset!r} is not one of {sorted(PRESETS)} (or '' for none)")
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
    text = path.read_text(encoding="utf-8")
    if not overrides:
        return load_scenario_text(text, source=str(name_or_path))
    # Validated once, with the overrides (which may choose the robot whose bounds apply).
    scenario = load_scenario_text(text, source=str(name_or_path), validate=False)
    applied = _apply(scenario, overrides, str(name_or_path))
    robot = applied.robot
    if (robot.name, robot.description) != (scenario.robot.name, scenario.robot.description):
        # --set chose another robot: its defaults go under the file, as if the file named it.
        scenario = load_scenario_text(text, source=str(name_or_path), robot=robot, validate=False)
        return apply_overrides(scenario, overrides, source=str(name_or_path))
    return _validated(applied, f"{name_or_path} with --set {' '.join(overrides)}")


def _scenario_path(name_or_path: str) -> Path:
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.is_file():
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
