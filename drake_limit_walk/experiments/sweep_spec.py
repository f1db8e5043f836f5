"""A sweep spec: a base scenario, axes over its fields, and the points it expands to.

A sweep spec (YAML; built-ins in ``drake_limit_walk/sweeps/``) names a base scenario, overrides
for every point (``set``, the ``--set`` form), and ``axes``: dotted scenario keys (as ``--set``,
list items by index, e.g. ``walking.schedule[0].vx``) or ``method`` (a preset of
`presets.PRESETS`: paper, proposed, conventional), each with a list of values or a range
``{low, high, num}``. ``sampling: grid`` takes every combination; ``random`` draws ``samples``
points (a range uniformly, a list by choice) from ``seed``. Every point's scenario is built and
validated by `expand`, before anything runs, so a bad key or value stops the sweep at once with
one message. A point's id is a hash of its seed and its scenario as run.
"""

from __future__ import annotations

import copy
import dataclasses as dc
import hashlib
import itertools
import re
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_dump_typed

from drake_limit_walk.experiments.metrics import METRIC_KEYS
from drake_limit_walk.experiments.presets import PRESETS
from drake_limit_walk.experiments.scenario import ScenarioError, apply_overrides, load_scenario

SWEEP_DIR = Path(__file__).resolve().parents[1] / "sweeps"
METHOD_AXIS = "method"
# An axis over base scenarios (built-in names or YAML paths): each point starts from its own.
SCENARIO_AXIS = "scenario"
STATUSES = ("ok", "failed", "timeout")
# Columns that depend on the machine and its load, not on the point: left out when tables from
# two engines are compared (everything else must be identical, the runs being deterministic).
TIMING_COLUMNS = ("started_at", "point_wall_time_s", "wall_time_s", "real_time_factor",
                  "ik_time_per_tick_median_ms")
# Environment of every point's process: one BLAS/OpenMP thread (the engine runs points in
# parallel; threaded BLAS inside each would oversubscribe the cores).
PINNED_THREADS = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                                         "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")}
SPEC_KEYS = ("name", "description", "base", "set", "axes", "sampling", "samples", "seed",
             "timeout_s", "quick", "maps")
MAP_KEYS = ("x", "y", "panels", "metrics", "marks", "success")
# What counts as a success in the survival table: walked (no fall), or recovered from the push.
SUCCESS_KEYS = ("fell", "push_recovered")


class SweepError(ValueError):
    """A sweep spec or option is wrong: the message says what and what is allowed."""


@dc.dataclass
class MapsConfig:
    """Which success maps to draw: metric over (x, y), one panel per value of ``panels``."""

    x: str = ""
    y: str = ""
    # One panel per value of this axis (default: the method axis, if the sweep has one).
    panels: str = ""
    metrics: list[str] = dc.field(default_factory=lambda: ["fell", "forward_tracking_ratio", "max_com_gap_m",
                                                           "com_height_mean_m", "zmp_outside_support_fraction"])
    # Operating points to mark: {x, y, label}.
    marks: list[dict] = dc.field(default_factory=list)
    # Success in survival.md: "fell" (no fall) | "push_recovered" (no fall and settled).
    success: str = "fell"


@dc.dataclass
class SweepSpec:
    name: str
    base: str
    axes: dict[str, list]
    # Axis name -> the scenario keys it sets (a plain axis: [its name]).
    links: dict[str, list[str]] = dc.field(default_factory=dict)
    # Option axes: axis name -> {value label -> the overrides it applies}.
    options: dict[str, dict[str, list[str]]] = dc.field(default_factory=dict)
    description: str = ""
    set: list[str] = dc.field(default_factory=list)
    sampling: str = "grid"
    samples: int = 0
    seed: int = 0
    timeout_s: float = 900.0
    quick: dict = dc.field(default_factory=dict)
    maps: MapsConfig = dc.field(default_factory=MapsConfig)
    source: str = "<spec>"
    text: str = ""


@dc.dataclass
class Point:
    """One run of a sweep: its axis values and the scenario text the worker builds."""

    index: int
    axes: dict
    seed: int
    scenario_yaml: str
    # sha1 of the seed and the scenario (its name blanked), 16 hex digits: the key of a finished row.
    id: str


def _point_id(seed: int, scenario_yaml: str) -> str:
    return hashlib.sha1(f"{seed}\n{scenario_yaml}".encode()).hexdigest()[:16]


# ------------------------------------------------------------------------------------------
# Specs


def builtin_sweeps() -> list[str]:
    return sorted(p.stem for p in SWEEP_DIR.glob("*.yaml"))


def load_sweep(name_or_path: str) -> SweepSpec:
    """A built-in sweep by name, or a YAML file by path; raises SweepError on any bad field."""
    path = Path(name_or_path)
    if not (path.suffix in (".yaml", ".yml") or path.is_file()):
        path = SWEEP_DIR / f"{name_or_path}.yaml"
        if not path.is_file():
            raise SweepError(f"unknown sweep {name_or_path!r}; built-in sweeps are {builtin_sweeps()}, "
                             "or give a path to a .yaml file")
    elif not path.is_file():
        raise SweepError(f"sweep file {name_or_path!r} does not exist")
    return parse_sweep(path.read_text(encoding="utf-8"), source=str(name_or_path), folder=path.parent)


def _type_error(where: str, value, expected: str) -> SweepError:
    return SweepError(f"{where}={value!r} must be {expected}")


def parse_sweep(text: str, *, source: str = "<spec>", folder: Path | None = None) -> SweepSpec:
    """Parses and checks a sweep spec (its points are checked by `expand`)."""
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise SweepError(f"{source}: malformed YAML: {' '.join(str(e).split())}") from e
    if not isinstance(raw, dict):
        raise SweepError(f"{source}: a sweep must be a mapping with keys {list(SPEC_KEYS)}")
    unknown = sorted(set(raw) - set(SPEC_KEYS))
    if unknown:
        raise SweepError(f"{source}: unknown key {unknown[0]!r}; allowed keys are {sorted(SPEC_KEYS)}")
    for key in ("name", "axes"):
        if key not in raw:
            raise SweepError(f"{source}: {key!r} is missing (a sweep needs name, base and axes)")
    has_scenario_axis = isinstance(raw["axes"], dict) and SCENARIO_AXIS in raw["axes"]
    if "base" in raw and has_scenario_axis:
        raise SweepError(f"{source}: give either 'base' or a {SCENARIO_AXIS!r} axis, not both")
    if "base" not in raw and not has_scenario_axis:
        raise SweepError(f"{source}: 'base' is missing (a sweep needs name, base and axes; or a "
                         f"{SCENARIO_AXIS!r} axis of base scenarios instead of base)")
    name, base = raw["name"], raw.get("base", "")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise _type_error(f"{source}: name", name, "letters, digits, '_', '-' or '.'")
    if not isinstance(base, str):
        raise _type_error(f"{source}: base", base, "a built-in scenario name or a YAML path")
    if folder is not None and base and (folder / base).is_file():
        base = str(folder / base)
    overrides = raw.get("set", []) or []
    if not isinstance(overrides, list) or not all(isinstance(o, str) for o in overrides):
        raise _type_error(f"{source}: set", overrides, "a list of 'KEY=VALUE' strings")
    sampling = raw.get("sampling", "grid")
    if sampling not in ("grid", "random"):
        raise _type_error(f"{source}: sampling", sampling, "'grid' or 'random'")
    samples, seed = raw.get("samples", 0), raw.get("seed", 0)
    for key, value in (("samples", samples), ("seed", seed)):
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise _type_error(f"{source}: {key}", value, "an integer >= 0")
    if sampling == "random" and samples < 1:
        raise SweepError(f"{source}: sampling 'random' needs samples >= 1")
    timeout = raw.get("timeout_s", 900.0)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not 0 < timeout < float("inf"):
        raise _type_error(f"{source}: timeout_s", timeout, "a positive number of seconds")
    axes, links, options = _check_axes(raw["axes"], f"{source}: axes", sampling)
    if has_scenario_axis and folder is not None:
        axes[SCENARIO_AXIS] = [str(folder / v) if (folder / v).is_file() else v for v in axes[SCENARIO_AXIS]]
    quick = raw.get("quick", {}) or {}
    if not isinstance(quick, dict) or set(quick) - {"set", "axes", "samples"}:
        raise _type_error(f"{source}: quick", quick, "a mapping with keys set, axes and/or samples")
    if "axes" in quick:
        extra = sorted(set(_check_axes(quick["axes"], f"{source}: quick.axes", sampling)[0]) - set(axes))
        if extra:
            raise SweepError(f"{source}: quick.axes names {extra[0]!r}, which is not an axis of the sweep")
    maps_raw = raw.get("maps", {}) or {}
    if not isinstance(maps_raw, dict) or set(maps_raw) - set(MAP_KEYS):
        raise _type_error(f"{source}: maps", maps_raw, f"a mapping with keys {list(MAP_KEYS)}")
    maps = MapsConfig(**maps_raw)
    if "panels" not in maps_raw and METHOD_AXIS in axes:
        maps.panels = METHOD_AXIS
    for key in ("x", "y", "panels"):
        value = getattr(maps, key)
        if value and value not in axes:
            raise SweepError(f"{source}: maps.{key}={value!r} is not an axis; axes are {list(axes)}")
    if maps.success not in SUCCESS_KEYS:
        raise SweepError(f"{source}: maps.success={maps.success!r} is not one of {list(SUCCESS_KEYS)}")
    bad = [m for m in maps.metrics if m not in METRIC_KEYS]
    if bad:
        raise SweepError(f"{source}: maps.metrics has {bad[0]!r}, not a metric; see metrics.METRIC_KEYS")
    return SweepSpec(name=name, base=base, axes=axes, links=links, options=options,
                     description=str(raw.get("description", "")),
                     set=overrides, sampling=sampling, samples=samples, seed=seed,
                     timeout_s=float(timeout), quick=quick, maps=maps, source=source, text=text)


def _check_axes(axes, where: str, sampling: str):
    """(axis name -> its values, axis name -> the scenario keys it sets, option axis name ->
    {label -> overrides}). An axis is ``KEY: VALUES``; to set several keys to the same value,
    ``NAME: {keys: [...], values: VALUES}``; to apply a named list of overrides per value,
    ``NAME: {options: {LABEL: [KEY=VALUE, ...], ...}}``; VALUES is a list or a range
    ``{low, high, num}``. ``method`` takes presets and ``scenario`` base scenarios."""
    if not isinstance(axes, dict) or not axes:
        raise SweepError(f"{where} must be a non-empty mapping of KEY: [values] (e.g. "
                         "walking.schedule[0].vx: [0.0, 0.1])")
    out, links, options = {}, {}, {}
    for key, values in axes.items():
        if not isinstance(key, str) or not key:
            raise SweepError(f"{where}: {key!r} is not a scenario key")
        keys = [key]
        if isinstance(values, dict) and "options" in values:
            bundles = values["options"]
            if set(values) != {"options"} or not isinstance(bundles, dict) or not bundles or not all(
                    isinstance(label, str) and isinstance(o, list) and all(isinstance(x, str) for x in o)
                    for label, o in bundles.items()):
                raise SweepError(f"{where}.{key}: an option axis is {{options: {{LABEL: [KEY=VALUE, ...], "
                                 f"...}}}}, not {values!r}")
            out[key], links[key], options[key] = list(bundles), [], {k: list(v) for k, v in bundles.items()}
            continue
        if isinstance(values, dict) and "keys" in values:
            if set(values) != {"keys", "values"} or not isinstance(values["keys"], list) or not values["keys"] \
                    or not all(isinstance(k, str) and k for k in values["keys"]):
                raise SweepError(f"{where}.{key}: a linked axis is {{keys: [KEY, ...], values: [...]}}, "
                                 f"not {values!r}")
            keys, values = list(values["keys"]), values["values"]
        if isinstance(values, dict):
            if set(values) - {"low", "high", "num"} or not {"low", "high"} <= set(values):
                raise SweepError(f"{where}.{key}: a range is {{low: A, high: B, num: N}}, not {values!r}")
            low, high = values["low"], values["high"]
            if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (low, high)) \
                    or not low <= high:
                raise SweepError(f"{where}.{key}: low and high must be numbers with low <= high, not {values!r}")
            if sampling == "grid":
                num = values.get("num")
                if not isinstance(num, int) or num < 1:
                    raise SweepError(f"{where}.{key}: a grid range needs num >= 1, not {values.get('num')!r}")
                values = [float(v) for v in np.round(np.linspace(low, high, num), 12)]
            else:
                values = {"low": float(low), "high": float(high)}
        elif isinstance(values, list):
            if not values:
                raise SweepError(f"{where}.{key} is empty: give at least one value")
        else:
            raise SweepError(f"{where}.{key}={values!r} must be a list of values or {{low, high, num}}")
        if key == METHOD_AXIS:
            if not isinstance(values, list) or keys != [key]:
                raise SweepError(f"{where}.{key} must be a list of presets {sorted(PRESETS)}")
            for value in values:
                if value not in PRESETS:
                    raise SweepError(f"{where}.{key}: {value!r} is not a method; methods are {sorted(PRESETS)}")
        if key == SCENARIO_AXIS and (not isinstance(values, list) or keys != [key]
                                     or not all(isinstance(v, str) and v for v in values)):
            raise SweepError(f"{where}.{key} must be a list of scenario names or YAML paths")
        out[key] = values
        links[key] = keys
    return out, links, options


def with_quick(spec: SweepSpec) -> SweepSpec:
    """The spec at its ``quick`` size: its axes replaced, its ``set`` extended, its samples."""
    if not spec.quick:
        raise SweepError(f"{spec.source}: this sweep has no 'quick' size")
    axes = dict(spec.axes)
    if "axes" in spec.quick:
        quick_axes, _, quick_options = _check_axes(spec.quick["axes"], f"{spec.source}: quick.axes",
                                                   spec.sampling)
        for key, values in quick_axes.items():
            if key in spec.options and (key in quick_options or set(values) - set(spec.options[key])):
                raise SweepError(f"{spec.source}: quick.axes.{key} must list options of the sweep's "
                                 f"{key!r} axis {list(spec.options[key])}")
        axes.update(quick_axes)
    return dc.replace(spec, name=f"{spec.name}-quick", axes=axes,
                      set=list(spec.set) + list(spec.quick.get("set", [])),
                      samples=int(spec.quick.get("samples", spec.samples)))


def _axis_overrides(spec: SweepSpec, axis: str, value) -> list[str]:
    if axis in spec.options:
        return list(spec.options[axis][value])
    keys = spec.links.get(axis, [axis])
    if keys == [METHOD_AXIS]:
        return [f"preset={value}"]  # (recorded in the point's scenario as its preset)
    text = yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()
    return [f"{key}={text}" for key in keys]


def expand(spec: SweepSpec) -> list[Point]:
    """Every point of the spec, each scenario built and validated (SweepError on the first bad one)."""
    bases = {}
    for name in spec.axes.get(SCENARIO_AXIS, [spec.base]):
        try:
            bases[name] = load_scenario(name, spec.set)
        except ScenarioError as e:
            raise SweepError(f"{spec.source}: base {name!r} with set {spec.set}: {e}") from e
    keys = list(spec.axes)
    if spec.sampling == "grid":
        combos = list(itertools.product(*(spec.axes[k] for k in keys)))
    else:
        rng = np.random.default_rng(spec.seed)
        combos = []
        for _ in range(spec.samples):
            combo = []
            for k in keys:
                v = spec.axes[k]
                combo.append(float(rng.uniform(v["low"], v["high"])) if isinstance(v, dict)
                             else v[int(rng.integers(len(v)))])
            combos.append(tuple(combo))
    # The method preset and the option axes first (in axis order): a plain axis may then change
    # a field they also set. The scenario axis picks the base.
    order = sorted((i for i in range(len(keys)) if keys[i] != SCENARIO_AXIS),
                   key=lambda i: not (keys[i] == METHOD_AXIS or keys[i] in spec.options))
    points, seen = [], set()
    for index, combo in enumerate(combos):
        values = dict(zip(keys, combo))
        base_name = values.get(SCENARIO_AXIS, spec.base)
        overrides = [o for i in order for o in _axis_overrides(spec, keys[i], combo[i])]
        try:
            scenario = apply_overrides(bases[base_name], overrides, source=f"{base_name} (point {index})")
            if scenario is bases[base_name]:  # (no override: the point must not rename its base)
                scenario = copy.deepcopy(scenario)
        except ScenarioError as e:
            raise SweepError(f"{spec.source}: point {index} {dict(zip(keys, combo))}: {e}") from e
        # The point's id hashes the scenario as run except its name (cosmetic), so a renamed
        # spec with the same points reuses their rows.
        scenario.name = ""
        point_id = _point_id(spec.seed + index, yaml_dump_typed(scenario))
        scenario.name = f"{spec.name}-{index:04d}"
        point = Point(index=index, axes=dict(zip(keys, combo)), seed=spec.seed + index,
                      scenario_yaml=yaml_dump_typed(scenario), id=point_id)
        if point.id not in seen:  # (a random draw can repeat a point)
            seen.add(point.id)
            points.append(point)
    return points

