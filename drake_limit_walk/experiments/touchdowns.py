"""What happens at each touchdown of a walking run: the landing foot and the support after it.

`touchdown_log(plant, logs)` finds every touchdown (the stepping state's step count going up)
and, for the landing foot (the one that was swinging), reports `SETTLE_WINDOW` after the
touchdown (the controller's touchdown is the planned one; the foot meets the floor around it):
its tilt (angle between the sole's normal and the vertical), its highest corner, how many of
its corners are in contact and the area of the support region S (the convex hull of all
corners in contact); and over the
`STANCE_WINDOW`: the fraction of ticks with the designed ZMP outside S (clamped) and the mean
forward COM speed in the heading frame. Contact is the corner's normal force > 1 mN on the
physics robot and the corner within ``contact_height`` of the ground on the kinematic one (the
flags the controller itself sees).

`touchdown_metrics(rows)` folds the log into the run's ``touchdown_*`` metrics (worst case over
the run's touchdowns; None when it has none). The runner writes the log as ``touchdowns.csv``.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from drake_limit_walk.experiments.metrics import corner_contact_flags
from drake_limit_walk.math.com_zmp import convex_hull, polygon_area
from drake_limit_walk.robot.description import SIDES, robot_description
from drake_limit_walk.systems.contact_monitor import corner_order
from drake_limit_walk.walking.state import SteppingOutput

# After touchdown: the window of the foot's landing [s] and of the stance that follows [s].
SETTLE_WINDOW = 0.1
STANCE_WINDOW = 0.5
TOUCHDOWN_COLUMNS = ("t", "foot", "foot_tilt_deg", "highest_corner_m", "corners_in_contact",
                     "support_area_m2", "zmp_clamped_fraction", "forward_speed_mps")


def touchdown_log(plant: MultibodyPlant, logs: dict[str, np.ndarray]) -> list[dict]:
    """One row per touchdown (`TOUCHDOWN_COLUMNS`; ``foot``: "left" | "right")."""
    t = logs["t"]
    steps = logs["stepping_state"]
    k_td = np.flatnonzero(np.diff(steps[:, SteppingOutput.steps]) > 0.5) + 1
    if k_td.size == 0:
        return []
    context = plant.CreateDefaultContext()
    nq = plant.num_positions()
    corners = [plant.GetFrameByName(n) for n in corner_order(plant)]
    robot = robot_description(plant)
    soles = [plant.GetFrameByName(robot.sole_frame_name(side)) for side in SIDES]
    contact = corner_contact_flags(logs)
    com, yaw = logs["com_position"], logs["stepping_state"][:, SteppingOutput.heading]
    rows = []
    for k in k_td:
        support = steps[k - 1, SteppingOutput.support]
        j = 0 if support == -1 else 1  # the foot that was swinging (the controller's rule)
        i = min(int(np.searchsorted(t, t[k] + SETTLE_WINDOW - 1e-9)), len(t) - 1)
        stance = np.flatnonzero((t >= t[k]) & (t <= t[k] + STANCE_WINDOW))
        plant.SetPositions(context, logs["state"][i, :nq])
        R = soles[j].CalcPoseInWorld(context).rotation().matrix()
        tilt = float(np.arccos(np.clip(R[2, 2], -1.0, 1.0)))
        xyz = np.array([f.CalcPoseInWorld(context).translation() for f in corners])
        touching = xyz[contact[i], :2]
        window = max(t[stance[-1]] - t[stance[0]], 1e-9)
        dp = com[stance[-1], :2] - com[stance[0], :2]
        psi = yaw[stance[0]]
        rows.append({
            "t": float(t[k]), "foot": SIDES[j], "foot_tilt_deg": float(np.rad2deg(tilt)),
            "highest_corner_m": float(xyz[4 * j: 4 * j + 4, 2].max()),
            "corners_in_contact": int(contact[i, 4 * j: 4 * j + 4].sum()),
            "support_area_m2": float(polygon_area(convex_hull(touching))) if len(touching) >= 3 else 0.0,
            "zmp_clamped_fraction": float(logs["zmp_outside_support"][stance, 0].mean()),
            "forward_speed_mps": float((np.cos(psi) * dp[0] + np.sin(psi) * dp[1]) / window),
        })
    return rows


def touchdown_metrics(rows: list[dict], after: float = 0.0) -> dict[str, object]:
    """Worst case over the touchdowns at or after ``after`` [s]: largest landing-foot tilt and
    highest corner, fewest landing corners in contact, smallest S, largest ZMP-clamped fraction,
    lowest forward speed; None when there are none."""
    rows = [r for r in rows if r["t"] >= after]
    keys = {"touchdown_foot_tilt_max_deg": ("foot_tilt_deg", max),
            "touchdown_highest_corner_max_m": ("highest_corner_m", max),
            "touchdown_corners_in_contact_min": ("corners_in_contact", min),
            "touchdown_support_area_min_m2": ("support_area_m2", min),
            "touchdown_zmp_clamped_max": ("zmp_clamped_fraction", max),
            "touchdown_forward_speed_min_mps": ("forward_speed_mps", min)}
    return {key: (fold(r[col] for r in rows) if rows else None) for key, (col, fold) in keys.items()}


def touchdowns_csv(rows: list[dict]) -> str:
    """The log as CSV text (a header only when the run had no touchdown)."""
    lines = [",".join(TOUCHDOWN_COLUMNS)]
    lines += [",".join(str(r[c]) for c in TOUCHDOWN_COLUMNS) for r in rows]
    return "\n".join(lines) + "\n"
