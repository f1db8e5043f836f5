"""A robot's sizes, derived from its model: the package's mighty-sized defaults scaled to it (ours).

The blocks name no robot, but many of the package's defaults are sizes, and they are mighty's
(the paper's robot: a 0.29 m COM, 5.5 kg). A description that says ``size_scaling: froude``
gets them scaled to its own model when a scenario names it; nothing is written by hand:

- ``lambda`` = the COM's height above the soles at the model's zero posture, over mighty's
  (the model files, parsed at load; JVRC-1: 0.8812 / 0.2930 = 3.007);
- ``mu`` = the model's mass over mighty's (JVRC-1: 62.36 / 5.531 = 11.27).

Froude scaling (the same walk at the same g, in the robot's size): lengths x lambda, speeds x
sqrt(lambda), times x sqrt(lambda), yaw rates / sqrt(lambda), yaw accelerations / lambda,
linear accelerations (g's) unchanged; forces x mu (the contact threshold stays the same
fraction of the weight); the servo's stiffness (a torque per radian: m g L) x mu lambda, its
damping x mu lambda sqrt(lambda). The walking foot distance is the model's sole spacing, and the
smallest lateral separation keeps mighty's margin below it, scaled. `SIZE_RULES` is the list;
a field not in it is not a size (gains in [-], switches) or is kept at mighty's on purpose (the
torso stabilizer's derivative gains: a time, measured worse scaled; docs/robots.md).

`derived_size_defaults(description)` returns the scaled values as ``KEY=VALUE`` overrides, the
form of the description's own ``scenario_defaults``, which go over them. mighty is the reference
(lambda = mu = 1): it gets none, so its runs do not move.
"""

from __future__ import annotations

__all__ = ["KIND_EXPONENTS", "REFERENCE_ROBOT", "SIZE_RULES", "SIZE_SCALINGS", "ModelSize", "SizeScale",
           "derived_size_defaults", "derived_sizes", "model_size", "size_scale"]

import dataclasses as dc
import math
from pathlib import Path

from drake_limit_walk.robot.description import SIDES, SIZE_SCALINGS, RobotDescription, description_by_name

# The robot the package's defaults are sized for.
REFERENCE_ROBOT = "mighty"

# (scenario key, kind). Kinds: the exponents below; "foot_distance" and "foot_separation" are the
# model's sole spacing and that less mighty's margin, scaled.
SIZE_RULES: tuple[tuple[str, str], ...] = (
    ("initial_com_height", "length"),
    ("walking.controller.max_height_error", "length"),
    ("walking.controller.step_height", "length"),
    ("walking.controller.max_step_length", "length"),
    ("walking.controller.start_kick", "length"),
    ("walking.controller.touchdown_early_margin", "length"),
    ("walking.controller.touchdown_search_depth", "length"),
    ("walking.controller.terrain_crossing_shift", "length"),
    ("walking.controller.terrain_crossing_margin", "length"),
    ("walking.controller.recovery_step_deadband", "length"),
    ("walking.controller.standing_step_threshold", "length"),
    ("walking.mitigation.epsilon", "length"),
    ("walking.task_weights.gap_epsilon", "length"),
    ("walking.ik.com_multiplier_limit", "length"),
    ("walking.ik.multiplier_limit", "length"),
    ("walking.ik.foot_tolerance", "length"),
    ("walking.controller.foot_distance", "foot_distance"),
    ("walking.controller.min_foot_separation", "foot_separation"),
    ("walking.controller.max_target_speed", "speed"),
    ("walking.controller.touchdown_search_speed", "speed"),
    ("walking.controller.terrain_descent_speed", "speed"),
    ("walking.controller.terrain_crossing_speed", "speed"),
    ("walking.controller.terrain_crossing_static_speed", "speed"),
    ("walking.mitigation.recompute_body_speed", "speed"),
    ("walking.command_limits.max_forward_speed", "speed"),
    ("walking.command_limits.max_sideward_speed", "speed"),
    ("walking.command_limits.max_height_rate", "speed"),
    ("walking.controller.contact_ramp_duration", "time"),
    ("walking.controller.min_swing_time", "time"),
    ("walking.controller.min_double_support_time", "time"),
    ("walking.controller.reanchor_time", "time"),
    ("walking.controller.standing_step_time", "time"),
    ("walking.controller.standing_step_rest", "time"),
    ("walking.balance.time_constant", "time"),
    ("walking.controller.max_target_yaw_speed", "yaw_rate"),
    ("walking.command_limits.max_yaw_rate", "yaw_rate"),
    ("walking.command_limits.turn_yaw_rate", "yaw_rate"),
    ("walking.command_limits.max_yaw_acceleration", "yaw_acceleration"),
    ("robot.contact_force", "force"),
    ("servo.kp", "stiffness"),
    ("servo.kd", "damping"),
)
# Each kind's factor as (exponent of lambda, exponent of mu).
KIND_EXPONENTS = {
    "length": (1.0, 0.0),
    "speed": (0.5, 0.0),
    "time": (0.5, 0.0),
    "yaw_rate": (-0.5, 0.0),
    "yaw_acceleration": (-1.0, 0.0),
    "force": (0.0, 1.0),
    "stiffness": (1.0, 1.0),
    "damping": (1.5, 1.0),
}


@dc.dataclass(frozen=True)
class ModelSize:
    """What the scaling reads of a model at its zero posture."""

    # The COM's height above the mean of the two sole frames [m].
    com_height: float
    # The total mass [kg].
    mass: float
    # The lateral distance between the sole frames [m], to the nanometre (`ik.posture.foot_spacing`).
    foot_spacing: float


@dc.dataclass(frozen=True)
class SizeScale:
    """A robot against the reference: ``length`` (lambda) and ``mass`` (mu) ratios, and its model."""

    length: float
    mass: float
    model: ModelSize
    reference: ModelSize

    def factor(self, kind: str) -> float:
        a, b = KIND_EXPONENTS[kind]
        return self.length ** a * self.mass ** b


_SIZES: dict[tuple[str, int], ModelSize] = {}


def model_size(description: RobotDescription) -> ModelSize:
    """The COM height, mass and sole spacing of the description's model at its zero posture
    (parsed into a bare plant; remembered per file version)."""
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    path = Path(description.model_file())
    key = (str(path.resolve()), path.stat().st_mtime_ns)
    if key not in _SIZES:
        plant = MultibodyPlant(0.0)
        Parser(plant).AddModels(str(path))
        plant.Finalize()
        context = plant.CreateDefaultContext()
        soles = [plant.GetFrameByName(description.sole_frame_name(s)).CalcPoseInWorld(context).translation()
                 for s in SIDES]
        com = plant.CalcCenterOfMassPositionInWorld(context)
        _SIZES[key] = ModelSize(
            com_height=float(com[2] - 0.5 * (soles[0][2] + soles[1][2])),
            mass=float(plant.CalcTotalMass(context)),
            foot_spacing=round(float(soles[0][1] - soles[1][1]), 9),
        )
    return _SIZES[key]


def size_scale(description: RobotDescription) -> SizeScale:
    """The description's model against the reference robot's (`REFERENCE_ROBOT`)."""
    own, ref = model_size(description), model_size(description_by_name(REFERENCE_ROBOT))
    return SizeScale(length=own.com_height / ref.com_height, mass=own.mass / ref.mass, model=own,
                     reference=ref)


def _defaults(keys) -> dict[str, float]:
    """The package's default of each scenario key (one `Scenario` read for all of them)."""
    from drake_limit_walk.scenario import Scenario

    scenario, out = Scenario(), {}
    for key in keys:
        value = scenario
        for part in key.split("."):
            value = getattr(value, part)
        out[key] = float(value)
    return out


def derived_sizes(description: RobotDescription) -> list[tuple[str, str, float, float]]:
    """(key, kind, the package's default, the robot's value) for every rule of `SIZE_RULES`."""
    scale = size_scale(description)
    spacing = scale.model.foot_spacing
    defaults = _defaults(key for key, _ in SIZE_RULES)
    margin = defaults["walking.controller.foot_distance"] - defaults["walking.controller.min_foot_separation"]
    out = []
    for key, kind in SIZE_RULES:
        default = defaults[key]
        if kind == "foot_distance":
            value = spacing
        elif kind == "foot_separation":
            value = spacing - margin * scale.length
        else:
            value = default * scale.factor(kind)
        out.append((key, kind, default, float(value)))
    return out


def derived_size_defaults(description: RobotDescription) -> list[str]:
    """The robot's sizes as ``KEY=VALUE`` overrides (none for ``size_scaling: none``, as the
    reference robot's description says)."""
    if description.size_scaling == "none":
        return []
    out = []
    for key, _, _, value in derived_sizes(description):
        if not math.isfinite(value) or value <= 0:
            raise ValueError(f"{description.name}: the derived {key}={value!r} is not a positive size "
                             "(is the model's COM above its soles at the zero posture?)")
        out.append(f"{key}={_yaml_float(value)}")
    return out


def _yaml_float(value: float) -> str:
    """A float YAML 1.1 reads back as one (``1e-05`` would read as a string), to the bit."""
    text = repr(value)
    mantissa, e, exponent = text.partition("e")
    return f"{mantissa}.0e{exponent}" if e and "." not in mantissa else text


# How each kind is read in the docs' table.
KIND_TEXT = {
    "length": "x lambda",
    "speed": "x sqrt(lambda)",
    "time": "x sqrt(lambda)",
    "yaw_rate": "/ sqrt(lambda)",
    "yaw_acceleration": "/ lambda",
    "force": "x mu",
    "stiffness": "x mu lambda",
    "damping": "x mu lambda sqrt(lambda)",
    "foot_distance": "the model's sole spacing",
    "foot_separation": "the sole spacing less mighty's margin x lambda",
}


def size_table_markdown(description: RobotDescription) -> str:
    """The derived sizes as a markdown table (docs/robots.md shows JVRC-1's; a test keeps the two
    the same): the key, the rule, the package's (mighty's) value and the robot's, to 4 digits."""
    scale = size_scale(description)
    lines = [f"lambda = {scale.model.com_height:.4f} / {scale.reference.com_height:.4f} m = {scale.length:.4f}, "
             f"mu = {scale.model.mass:.2f} / {scale.reference.mass:.3f} kg = {scale.mass:.3f}.", "",
             f"| field | rule | {REFERENCE_ROBOT} (the package's default) | {description.name} |",
             "|---|---|---|---|"]
    for key, kind, default, value in derived_sizes(description):
        lines.append(f"| `{key}` | {KIND_TEXT[kind]} | {default:.4g} | {value:.4g} |")
    return "\n".join(lines)
