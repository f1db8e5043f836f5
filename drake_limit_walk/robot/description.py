"""`RobotDescription`: what the package needs to know of a humanoid beyond its model file.

One YAML file per robot, ``robot.yaml`` beside its model (``models/<name>/robot.yaml``), loaded
with Drake's `yaml_load_typed` into the dataclasses below. It names the parts of the model the
controller, the IK and the metrics use by their role, so no block names a robot:

- ``name``: the robot's name (``robot.name`` in a scenario), which is also the name of its model
  instance in the plant (the SDF ``<model name>`` or the URDF ``<robot name>``);
- ``model`` (and optionally ``fixed_arms_model``: the same robot with its arm joints welded),
  file names in the description's folder;
- ``root_body``: the floating base (the torso the stabilizer and the IK's torso task hold);
- per side (``left``, ``right``): the six leg joints by role (hip pitch, roll, yaw, knee, ankle
  pitch, roll: the IK's leg columns, the knee the stretched-knee metrics read), the arm joints,
  the sole frame (x forward, z up, on the sole plane), its four corner frames (front-left,
  front-right, back-left, back-right: the contact tasks, the support region, the contact flags)
  and the leg's collision geometries that ``robot.self_collision: legs`` lets touch the other
  leg's;
- ``standing_seed``: the bent-knee guess the standing-posture solver starts from, as factors of
  the knee angle for the hip and ankle pitch (their signs are the model's axis conventions);
- ``com_height_bounds``: the COM heights a scenario may ask for (``initial_com_height``,
  ``refz``): bounds that catch a typo, in the robot's size;
- ``size_scaling`` (ours): ``froude`` derives the robot's sizes from its model (the package's
  mighty-sized defaults scaled by its COM height and mass: `robot.sizes`); ``none`` (the
  default) keeps the package's;
- ``scenario_defaults`` (ours): ``KEY=VALUE`` overrides under any scenario that names the robot,
  over the derived sizes (what is not a size, e.g. the servo's implementation).

Everything else is derived from the model when a plant is built (`DescribedRobot`): the foot
spacing (the sole frames' lateral distance in the model's zero posture), the mass; the COM-height
workspace is `ik.posture.FindComHeightLimits`'s.

`robot_description(plant)` returns the description of the robot a plant holds, found by its
model instance's name among the bundled robots (``models/*/robot.yaml``) and any loaded with
`load_robot_description(path)`; a bad description raises `RobotDescriptionError` naming the
file, the field and what is allowed.
"""

import dataclasses as dc
import difflib
import os
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed
from pydrake.multibody.plant import MultibodyPlant

SIDES = ("left", "right")
# The six leg joints, in the order `RobotDescription.leg_joint_names` returns them.
LEG_ROLES = ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")
CORNERS = ("fl", "fr", "bl", "br")
# What ``size_scaling`` may be (`robot.sizes`).
SIZE_SCALINGS = ("none", "froude")
DESCRIPTION_FILE = "robot.yaml"


class RobotDescriptionError(ValueError):
    """A robot description that cannot be used: the message names the file and the field."""


@dc.dataclass
class LegJoints:
    """A leg's six joints by role (joint names in the model)."""

    hip_pitch: str = ""
    hip_roll: str = ""
    hip_yaw: str = ""
    knee: str = ""
    ankle_pitch: str = ""
    ankle_roll: str = ""


@dc.dataclass
class SideDescription:
    """One side's names in the model."""

    leg: LegJoints = dc.field(default_factory=LegJoints)
    # Arm joints (held at the nominal posture; welded by the fixed-arms model).
    arm: list[str] = dc.field(default_factory=list)
    # The sole frame: on the sole plane, x forward, z up.
    sole: str = ""
    # The four sole-corner frames: front-left, front-right, back-left, back-right.
    corners: list[str] = dc.field(default_factory=list)
    # Collision geometries of this leg that may touch the other leg's (``self_collision: legs``).
    leg_collision: list[str] = dc.field(default_factory=list)


@dc.dataclass
class StandingSeed:
    """The standing-posture solvers' initial guess (`ik.posture`): a bent knee, the torso upright."""

    # Hip pitch, knee and ankle pitch as factors of the guess's knee angle [-] (signs: the
    # model's joint axes).
    hip_pitch: float = 0.5
    knee: float = 1.0
    ankle_pitch: float = 0.5
    # `SolveStandingPosture`: the root body this far above the COM target [m].
    base_above_com: float = 0.06
    # `FindComHeightLimits`: the root body's height and the COM's x and height [m].
    base_height: float = 0.30
    com_x: float = 0.03
    com_height: float = 0.25


@dc.dataclass
class ComHeightBounds:
    """The COM heights a scenario may ask of the robot (bounds that catch a typo, not limits of
    the controller: refz may be out of reach, that is the point) [m]."""

    # ``initial_com_height``: open interval.
    initial: list[float] = dc.field(default_factory=lambda: [0.1, 0.4])
    # ``walking.schedule[*].refz``: closed interval.
    refz: list[float] = dc.field(default_factory=lambda: [0.05, 0.6])


@dc.dataclass
class RobotDescription:
    """A robot's ``robot.yaml`` (see the module docstring). ``folder``: where it was read."""

    # The robot's name: the scenario's ``robot.name`` and the model instance's name.
    name: str = ""
    # The model file (SDF or URDF) in the description's folder.
    model: str = ""
    # The same robot with its arm joints welded (``robot.arms: fixed``); empty: not available.
    fixed_arms_model: str = ""
    # The floating base body.
    root_body: str = ""
    left: SideDescription = dc.field(default_factory=SideDescription)
    right: SideDescription = dc.field(default_factory=SideDescription)
    standing_seed: StandingSeed = dc.field(default_factory=StandingSeed)
    com_height_bounds: ComHeightBounds = dc.field(default_factory=ComHeightBounds)
    # "froude": the package's mighty-sized defaults scaled to this model (`robot.sizes`, ours);
    # "none": the package's defaults as they are (mighty's own).
    size_scaling: str = "none"
    # The robot's own scenario defaults (ours), ``KEY=VALUE`` like ``--set``, over the derived
    # sizes. Applied under a scenario that names the robot (the method preset and the
    # scenario's own fields go over them). Empty for mighty.
    scenario_defaults: list[str] = dc.field(default_factory=list)
    folder: str = ""

    def side(self, side: str) -> SideDescription:
        if side not in SIDES:
            raise ValueError(f"side={side!r} is not one of {SIDES}")
        return self.left if side == "left" else self.right

    def leg_joint_names(self, side: str) -> list[str]:
        """A leg's six joint names by role: hip pitch, roll, yaw, knee, ankle pitch, roll."""
        leg = self.side(side).leg
        return [getattr(leg, role) for role in LEG_ROLES]

    def knee_joint_name(self, side: str) -> str:
        return self.side(side).leg.knee

    def arm_joint_names(self, side: str) -> list[str]:
        return list(self.side(side).arm)

    def sole_frame_name(self, side: str) -> str:
        return self.side(side).sole

    def corner_frame_names(self, side: str) -> list[str]:
        """The four sole-corner frames of one foot: front-left, front-right, back-left, back-right."""
        return list(self.side(side).corners)

    def leg_collision_names(self, side: str) -> list[str]:
        return list(self.side(side).leg_collision)

    def model_file(self, arms: str = "servoed") -> Path:
        """The model file for ``robot.arms`` ("servoed" | "fixed")."""
        if arms == "fixed":
            if not self.fixed_arms_model:
                raise RobotDescriptionError(
                    f"robot {self.name!r} has no fixed-arms model (its {DESCRIPTION_FILE} sets no "
                    "fixed_arms_model): use robot.arms=servoed")
            return Path(self.folder) / self.fixed_arms_model
        return Path(self.folder) / self.model

    def _where(self) -> str:
        return str(Path(self.folder) / DESCRIPTION_FILE)

    def validate(self) -> None:
        """Checks the fields that need no model; raises `RobotDescriptionError` naming one."""
        where = self._where()
        for field in ("name", "model", "root_body"):
            if not getattr(self, field):
                raise RobotDescriptionError(f"{where}: {field} is empty; it must name the robot's {field}")
        for side in SIDES:
            s = self.side(side)
            for role in LEG_ROLES:
                if not getattr(s.leg, role):
                    raise RobotDescriptionError(f"{where}: {side}.leg.{role} is empty; it must name a joint")
            if not s.sole:
                raise RobotDescriptionError(f"{where}: {side}.sole is empty; it must name the sole frame")
            if len(s.corners) != len(CORNERS):
                raise RobotDescriptionError(
                    f"{where}: {side}.corners has {len(s.corners)} frames; it must list 4 "
                    "(front-left, front-right, back-left, back-right)")
        for field in ("initial", "refz"):
            b = getattr(self.com_height_bounds, field)
            if len(b) != 2 or not 0 < b[0] < b[1]:
                raise RobotDescriptionError(f"{where}: com_height_bounds.{field}={b!r} must be [low, high] "
                                            "with 0 < low < high [m]")
        if self.size_scaling not in SIZE_SCALINGS:
            raise RobotDescriptionError(f"{where}: size_scaling={self.size_scaling!r} is not one of "
                                        f"{SIZE_SCALINGS}")
        seed = self.standing_seed
        if seed.knee == 0:
            raise RobotDescriptionError(f"{where}: standing_seed.knee is 0; the seed is a bent knee")

    def check_model(self, plant: MultibodyPlant, arms: str = "servoed") -> None:
        """Checks every name against a finalized plant holding the robot (``arms`` "fixed": the
        fixed-arms model, whose arm joints are welded); raises `RobotDescriptionError` naming the
        field and the model's nearest names."""
        where = self._where()
        instance = plant.GetModelInstanceByName(self.name)
        if not plant.HasBodyNamed(self.root_body, instance):
            raise RobotDescriptionError(f"{where}: root_body={self.root_body!r} is not a body of the model")
        joints = {plant.get_joint(j).name() for j in plant.GetJointIndices(instance)}
        frames = {plant.get_frame(f).name() for f in plant.GetFrameIndices(instance)}
        for side in SIDES:
            s = self.side(side)
            named = [(f"{side}.leg.{r}", getattr(s.leg, r), joints, "joint") for r in LEG_ROLES]
            if arms == "servoed":
                named += [(f"{side}.arm[{i}]", n, joints, "joint") for i, n in enumerate(s.arm)]
            named += [(f"{side}.sole", s.sole, frames, "frame")]
            named += [(f"{side}.corners[{i}]", n, frames, "frame") for i, n in enumerate(s.corners)]
            for field, name, names, kind in named:
                if name not in names:
                    raise RobotDescriptionError(
                        f"{where}: {field}={name!r} is not a {kind} of the model {self.model!r}"
                        f"{_nearest(name, names)}")


def _nearest(name: str, names: set[str]) -> str:
    close = difflib.get_close_matches(name, sorted(names), n=3)
    return f" (nearest: {', '.join(close)})" if close else ""


def models_dir() -> Path:
    """Folder holding the bundled models (``models/`` of the repository, or an override).

    ``DRAKE_LIMIT_WALK_MODELS`` overrides it; otherwise the copy installed beside the package
    (a wheel) or the repository's ``models/`` (an editable install) is used.
    """
    env = os.environ.get("DRAKE_LIMIT_WALK_MODELS")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[1]  # the drake_limit_walk package folder
    for candidate in (here / "models", here.parent / "models"):
        if (candidate / "mighty" / DESCRIPTION_FILE).is_file():
            return candidate
    return here.parent / "models"


_LOADED: dict[str, RobotDescription] = {}  # by name: what `robot_description(plant)` finds
_READ: dict[tuple[str, int], RobotDescription] = {}  # by (file, modification time)


def load_robot_description(path: str | Path) -> RobotDescription:
    """Reads and validates a ``robot.yaml`` (a file, or a folder holding one); remembers it by
    name for `robot_description`."""
    path = Path(path)
    if path.is_dir():
        path = path / DESCRIPTION_FILE
    if not path.is_file():
        raise RobotDescriptionError(f"robot description {str(path)!r} does not exist")
    key = (str(path.resolve()), path.stat().st_mtime_ns)  # read (and its model checked) once per version
    if key in _READ:
        _LOADED[_READ[key].name] = _READ[key]
        return _READ[key]
    try:
        description = yaml_load_typed(schema=RobotDescription, filename=str(path))
    except Exception as e:  # Drake's parser: unknown key, wrong type
        raise RobotDescriptionError(f"{path}: {str(e).splitlines()[0]}") from e
    description.folder = str(path.parent.resolve())
    description.validate()
    _check_against_model(description)
    _LOADED[description.name] = description
    _READ[key] = description
    return description


def _check_against_model(description: RobotDescription) -> None:
    """Parses the description's model(s) into a bare plant and checks every name
    (`RobotDescription.check_model`), so a wrong name fails at load, not inside a block."""
    from pydrake.multibody.parsing import Parser

    for arms in ("servoed", "fixed") if description.fixed_arms_model else ("servoed",):
        model = description.model_file(arms)
        field = "model" if arms == "servoed" else "fixed_arms_model"
        if not model.is_file():
            raise RobotDescriptionError(f"{description._where()}: {field}={model.name!r} is not a file in "
                                        f"{description.folder}")
        plant = MultibodyPlant(0.0)
        try:
            Parser(plant).AddModels(str(model))
        except Exception as e:  # Drake's parser: its message
            raise RobotDescriptionError(f"{description._where()}: {field}={model.name!r} could not be parsed: "
                                        f"{str(e).splitlines()[0]}") from e
        if not plant.HasModelInstanceNamed(description.name):
            raise RobotDescriptionError(f"{description._where()}: name={description.name!r} is not the name of the "
                                        f"model in {model.name!r}")
        plant.Finalize()
        description.check_model(plant, arms)


def bundled_robots() -> list[str]:
    """Names of the robots bundled in ``models/`` (folders with a ``robot.yaml``)."""
    return sorted(p.parent.name for p in models_dir().glob(f"*/{DESCRIPTION_FILE}"))


def description_by_name(name: str) -> RobotDescription:
    """The description of a bundled (or already loaded) robot."""
    if name in _LOADED:
        return _LOADED[name]
    if name not in bundled_robots():
        raise RobotDescriptionError(f"robot.name={name!r} is not one of the bundled robots {bundled_robots()} "
                                    "(or set robot.description to a robot.yaml)")
    return load_robot_description(models_dir() / name)


def robot_description(plant: MultibodyPlant) -> RobotDescription:
    """The description of the (one) described robot ``plant`` holds, by its model instance name."""
    candidates = set(bundled_robots()) | set(_LOADED)
    found = [n for n in sorted(candidates) if plant.HasModelInstanceNamed(n)]
    if len(found) != 1:
        raise RobotDescriptionError(
            f"the plant holds {len(found)} described robots {found}; expected one of {sorted(candidates)}")
    return description_by_name(found[0])
