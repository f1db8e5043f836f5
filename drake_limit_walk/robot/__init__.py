"""The robot: the ZTK reader, the SDF model generator and the MultibodyPlant builder.

- `ztk`: reads Sugihara's ZTK robot description (`load_ztk`).
- `model_generator`: writes ``models/mighty`` (SDF + meshes) from it.
- `plant`: `AddMightyPlant` / `MakeMightyPlant` (plant, contact, names of joints and frames).
"""

from drake_limit_walk.robot.plant import (
    ARM_JOINTS,
    CORNERS,
    FOOT_SPACING,
    LEG_JOINTS,
    ROOT_BODY,
    SIDES,
    AddMightyPlant,
    ContactConfig,
    MakeMightyPlant,
    MightyHandles,
    RobotConfig,
    actuated_joint_names,
    arm_joint_names,
    corner_frame_names,
    leg_joint_names,
    models_dir,
    nominal_joint_positions,
    sole_frame_name,
)

__all__ = [
    "ARM_JOINTS",
    "CORNERS",
    "FOOT_SPACING",
    "LEG_JOINTS",
    "ROOT_BODY",
    "SIDES",
    "AddMightyPlant",
    "ContactConfig",
    "MakeMightyPlant",
    "MightyHandles",
    "RobotConfig",
    "actuated_joint_names",
    "arm_joint_names",
    "corner_frame_names",
    "leg_joint_names",
    "models_dir",
    "nominal_joint_positions",
    "sole_frame_name",
]
