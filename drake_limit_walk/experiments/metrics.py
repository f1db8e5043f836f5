"""Metrics of one run (``metrics.json``, a stable interface) and derived time series.

`derived_series(plant, logs)` adds kinematic series computed from the logged plant state:
sole-corner heights, torso tilt and yaw, knee angles. `compute_metrics` turns the logs into the
keys listed in ``docs/architecture.md`` (SI units); a key that does not apply to a run (e.g. the IK's
cost in a servo-only run) is ``None`` (``null`` in JSON), never left out.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from drake_limit_walk.ik.config import IkConfig
from drake_limit_walk.ik.posture import stretched_knee_angles
from drake_limit_walk.math.com_zmp import convex_hull, polygon_margin
from drake_limit_walk.robot.description import SIDES, robot_description
from drake_limit_walk.systems.command_limiter import AXES as LIMITED_AXES
from drake_limit_walk.systems.command_limiter import CLIPPED, RAMPING
from drake_limit_walk.systems.contact_monitor import corner_order
from drake_limit_walk.walking.state import SteppingOutput

# Torso tilt beyond which a run counts as fallen [rad].
FALL_TILT = np.deg2rad(30.0)
# Normal force above which a geometry counts as touching the ground [N].
CONTACT_FORCE_THRESHOLD = 1e-3
# A centre of pressure at least this far inside the support polygon counts as inside, not on an
# edge (a sole pivoting on an edge puts it within the corner spheres' contact spread) [m].
COP_EDGE_MARGIN = 1e-3
# A knee within this of its most stretched angle under the IK's default knee bound counts as
# stretched [rad], either side (`ik.posture.stretched_knee_angles`: mighty's 0 deg limit, 2.53 deg
# from its straight leg, which its knee never passes; JVRC-1's straight leg at 9.34 deg plus the
# bound's 2.5 deg margin, so a JVRC-1 knee folded back past its straight leg, at 0 deg under
# ``ik.knee_bound: joint``, is not stretched).
STRETCHED_KNEE = np.deg2rad(3.0)

METRIC_KEYS = (
    "fell",
    "fall_time_s",
    "duration_s",
    "distance_x_m",
    "distance_y_m",
    "yaw_change_rad",
    "mean_velocity_x_mps",
    "mean_velocity_y_mps",
    "mean_yaw_rate_radps",
    "mean_forward_velocity_mps",
    "mean_sideward_velocity_mps",
    "commanded_forward_velocity_mps",
    "commanded_sideward_velocity_mps",
    "commanded_yaw_rate_radps",
    "forward_tracking_ratio",
    "sideward_tracking_ratio",
    "yaw_tracking_ratio",
    "tracked_yaw_rate_radps",
    "tracking_window_start_s",
    "tracking_window_end_s",
    "com_height_mean_m",
    "com_height_min_m",
    "com_height_max_m",
    "com_max_displacement_m",
    "stance_knee_min_deg",
    "stretched_knee_fraction",
    "stretched_knee_min_stance_fraction",
    "torso_tilt_max_deg",
    "min_leg_distance_m",
    "self_contact_time_s",
    "corners_in_contact_min",
    "max_com_gap_m",
    "max_com_gap_z_m",
    "max_foot_task_error_m",
    "zmp_outside_support_fraction",
    "cop_inside_fraction",
    "cop_margin_median_m",
    "cop_margin_min_m",
    "steps_taken",
    "ik_solves_per_tick_mean",
    "ik_time_per_tick_median_ms",
    "mitigation_active_fraction",
    "mitigation_lead_median_m",
    "mitigation_lead_max_m",
    "command_clipped_fraction",
    "command_clipped_axes",
    "command_ramping_fraction",
    "touchdown_foot_tilt_max_deg",
    "touchdown_highest_corner_max_m",
    "touchdown_corners_in_contact_min",
    "touchdown_support_area_min_m2",
    "touchdown_zmp_clamped_max",
    "touchdown_forward_speed_min_mps",
    "peak_joint_speed_radps",
    "servo_saturation_fraction",
    "push_start_s",
    "push_peak_force_n",
    "push_impulse_ns",
    "push_velocity_change_mps",
    "push_phase",
    "push_max_tilt_deg",
    "push_recovery_time_s",
    "push_recovery_steps",
    "push_recovered",
    "wall_time_s",
    "real_time_factor",
)


def derived_series(plant: MultibodyPlant, logs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Kinematic series from the logged state: corner positions and heights [m], torso tilt/yaw
    [rad], knees [rad] and their bends from the most stretched knee [rad], and the largest
    actuated-joint speed at each sample [rad/s] (the ideal robot's state velocity is its finite
    difference of IK solutions)."""
    context = plant.CreateDefaultContext()
    nq = plant.num_positions()
    corners = [plant.GetFrameByName(n) for n in corner_order(plant)]
    robot = robot_description(plant)
    body = plant.GetBodyByName(robot.root_body)
    knees = [plant.GetJointByName(robot.knee_joint_name(s)) for s in SIDES]
    actuated = [plant.get_joint_actuator(a).joint().velocity_start() for a in plant.GetJointActuatorIndices()]
    n = len(logs["t"])
    corner_p = np.zeros((n, 8, 3))
    tilt = np.zeros(n)
    yaw = np.zeros(n)
    knee = np.zeros((n, 2))
    for k in range(n):
        plant.SetPositions(context, logs["state"][k, :nq])
        for i, frame in enumerate(corners):
            corner_p[k, i] = frame.CalcPoseInWorld(context).translation()
        R = plant.EvalBodyPoseInWorld(context, body).rotation().matrix()
        tilt[k] = np.arccos(np.clip(R[2, 2], -1.0, 1.0))
        yaw[k] = np.arctan2(R[1, 0], R[0, 0])
        knee[k] = [j.get_angle(context) for j in knees]
    joint_speed = np.abs(logs["state"][:, nq + np.array(actuated, dtype=int)]).max(axis=1)
    out = {"corner_heights": corner_p[:, :, 2], "torso_tilt": tilt, "torso_yaw": yaw, "knee_angles": knee,
           "knee_bends": knee - stretched_knee_angles(plant, IkConfig().knee_straight_margin),
           "joint_speed_max": joint_speed}
    if "corner_forces" in logs:
        out["cop"], out["cop_margin"] = centre_of_pressure(corner_p, logs["corner_forces"])
    return out


def centre_of_pressure(corners: np.ndarray, forces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The measured centre of pressure and its margin in the support polygon, per sample.

    corners: (n, 8, 3) sole-corner positions [m]; forces: (n, 8) their normal forces [N] (the
    corner spheres are the soles' only contact geometry, so the CoP is the force-weighted mean of
    the corners, in x-y). The support polygon is the convex hull of all four corners of every
    foot carrying load (> CONTACT_FORCE_THRESHOLD on any corner); the margin is the CoP's signed
    distance to its edge [m] (> 0 inside, ~0 when the load sits on an edge or corner: the sole
    pivoting). NaN where nothing carries load. Returns ((n, 2) CoP, (n,) margin).
    """
    n = len(forces)
    cop = np.full((n, 2), np.nan)
    margin = np.full(n, np.nan)
    for k in range(n):
        f = np.clip(forces[k], 0.0, None)
        total = f.sum()
        loaded = [i for i in range(2) if (f[4 * i:4 * i + 4] > CONTACT_FORCE_THRESHOLD).any()]
        if total <= CONTACT_FORCE_THRESHOLD or not loaded:
            continue
        cop[k] = f @ corners[k, :, :2] / total
        hull = convex_hull(np.concatenate([corners[k, 4 * i:4 * i + 4, :2] for i in loaded]))
        margin[k] = polygon_margin(cop[k], hull)
    return cop, margin


def corner_contact_flags(logs: dict[str, np.ndarray]) -> np.ndarray:
    """Which of the 8 sole corners touch the ground at each sample: normal force above
    CONTACT_FORCE_THRESHOLD (physics), else the kinematic flags the controller sees (ideal robot)."""
    if "corner_forces" in logs:
        return logs["corner_forces"] > CONTACT_FORCE_THRESHOLD
    return logs["corner_contact"] > 0.5


def stance_flags(contact: np.ndarray) -> np.ndarray:
    """(n, 2): each foot in stance, all four of its corners in contact, from (n, 8) corner flags
    (`corner_contact_flags`)."""
    return np.stack([contact[:, 4 * i : 4 * i + 4].all(axis=1) for i in range(2)], axis=1)


def _window_start(t: np.ndarray, fraction: float) -> int:
    t0 = t[-1] - fraction * (t[-1] - t[0])
    return int(np.searchsorted(t, t0))


def _stance_intervals(stance: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) index ranges where a boolean series is True."""
    out, start = [], None
    for k, s in enumerate(stance):
        if s and start is None:
            start = k
        elif not s and start is not None:
            out.append((start, k))
            start = None
    if start is not None:
        out.append((start, len(stance)))
    return out


# Shortest single support counted as a stance by `stretched_knee_min_stance_fraction` [s]:
# shorter intervals are contact flickers (a corner bouncing at touchdown), not stances.
MIN_STANCE_DURATION = 0.2


def stretched_knee_min_stance_fraction(t: np.ndarray, stance: np.ndarray,
                                       bends: np.ndarray) -> float | None:
    """Smallest, over the complete single-support stances of either leg (both ends inside the
    log, at least MIN_STANCE_DURATION long), of the fraction of that stance's ticks with the
    stance knee within 3 deg of its most stretched angle (STRETCHED_KNEE)."""
    fractions = []
    for leg in range(2):
        single = stance[:, leg] & ~stance[:, 1 - leg]
        for a, b in _stance_intervals(single):
            if a == 0 or b == len(single) or t[b - 1] - t[a] < MIN_STANCE_DURATION:
                continue  # incomplete at the ends, or a flicker
            fractions.append(float(np.mean(np.abs(bends[a:b, leg]) <= STRETCHED_KNEE)))
    return min(fractions) if fractions else None


# Two feet stand on one level when their corners' mean heights differ by less than this [m] (the
# corner spheres sink about 0.3 mm under load; the terrain built-ins' steps are 1-3 cm), and
# `level_stretched_knee_fractions` reports levels rounded to LEVEL_BIN [m].
LEVEL_TOLERANCE = 0.003
LEVEL_BIN = 0.005


def level_stretched_knee_fractions(stance: np.ndarray, corner_heights: np.ndarray, bends: np.ndarray,
                                   skip: np.ndarray | None = None) -> dict[float, tuple[int, float]]:
    """Stretched stance knees on the level parts of a terrain run (ours; docs/terrain.md).

    stance: (n, 2) each foot in stance (all four corners loaded); corner_heights: (n, 8) [m];
    bends: (n, 2) knee bends from the most stretched angle [rad]; skip: (n,) ticks to leave out
    (a crossing under way: the logged ``SteppingOutput.crossing`` > 0.5). Each foot's level is
    the mean height of its corners at its latest stance, held while it swings; a tick is on a
    level part when both feet's levels agree within LEVEL_TOLERANCE and it is not skipped, so an
    edge's crossing (one foot above, one below; the static crossing's crouch before and after,
    when skipped) is left out.
    Returns {level [m] (rounded to LEVEL_BIN): (stance ticks on it, fraction with the knee within
    STRETCHED_KNEE)}, levels ascending; a tick with both feet in stance counts twice, as in
    ``stretched_knee_fraction``.
    """
    level = np.full(2, np.nan)
    counts: dict[float, list[int]] = {}
    for k in range(len(stance)):
        for leg in range(2):
            if stance[k, leg]:
                level[leg] = corner_heights[k, 4 * leg:4 * leg + 4].mean()
        if np.isnan(level).any() or abs(level[0] - level[1]) >= LEVEL_TOLERANCE:
            continue
        if skip is not None and skip[k]:
            continue
        ticks = counts.setdefault(round(LEVEL_BIN * round(level.mean() / LEVEL_BIN), 6), [0, 0])
        for leg in np.flatnonzero(stance[k]):
            ticks[0] += 1
            ticks[1] += int(abs(bends[k, leg]) <= STRETCHED_KNEE)
    return {key: (n, stretched / n) for key, (n, stretched) in sorted(counts.items())}


# Commands smaller than this do not get a tracking ratio (achieved / commanded) [m/s, rad/s].
MIN_COMMAND_FOR_RATIO = 1e-3


def stride_window(stepping: np.ndarray | None, k0: int, n: int) -> tuple[int, int]:
    """Samples [ka, kb] spanning whole strides inside the evaluation window k0..n-1.

    From the first touchdown at or after k0 to the last touchdown of the same foot (an even
    number of steps later), so the COM's sway is at the same phase at both ends: a mean velocity
    from the endpoints then has no sway in it. Measured why: over a 6 s window, the lateral sway
    (+-2 cm at vy 0.025) moved the endpoint mean of a sideward walk by up to 25 % of the command
    while the lateral centre and the feet advanced at 99 % of it. Without a full stride in the
    window (standing, a fall, too few steps) it is the whole window (k0, n-1).
    """
    if stepping is None or n - k0 < 2:
        return k0, n - 1
    steps = stepping[:, SteppingOutput.steps]
    touchdowns = k0 + np.nonzero(np.diff(steps[k0:]) > 0)[0] + 1
    if len(touchdowns) < 3:
        return k0, n - 1
    first = touchdowns[0]
    same_foot = touchdowns[(steps[touchdowns] - steps[first]) % 2 == 0]
    return (int(first), int(same_foot[-1])) if same_foot[-1] > first else (k0, n - 1)


def heading_frame_velocities(t: np.ndarray, com: np.ndarray, yaw: np.ndarray, k0: int,
                             k1: int | None = None) -> np.ndarray:
    """Mean [forward, sideward] COM velocity over samples k0..k1 in the heading frame [m/s].

    Each COM increment is rotated by minus the torso yaw (unwrapped) at its midpoint and the
    increments are summed, so a walk around a circle at a steady speed gives that speed forward
    and ~0 sideward, where the world-frame mean of a circle is ~0 in both.
    """
    k1 = len(t) - 1 if k1 is None else k1
    dp = np.diff(com[k0 : k1 + 1, :2], axis=0)
    psi = 0.5 * (yaw[k0:k1] + yaw[k0 + 1 : k1 + 1])
    c, s = np.cos(psi), np.sin(psi)
    local = np.stack([c * dp[:, 0] + s * dp[:, 1], -s * dp[:, 0] + c * dp[:, 1]], axis=1)
    return local.sum(axis=0) / max(t[k1] - t[k0], 1e-9)


def tracking_metrics(command: np.ndarray, achieved: tuple[float, float, float]) -> dict[str, object]:
    """Commanded (time-mean of the logged command [vx, vy, yaw_rate, refz] over the window) and
    achieved ÷ commanded per axis (``achieved``: forward, sideward [m/s], yaw rate [rad/s]); a
    ratio is None where the command is below MIN_COMMAND_FOR_RATIO."""
    commanded = command[:, :3].mean(axis=0)

    def ratio(i):
        return float(achieved[i] / commanded[i]) if abs(commanded[i]) >= MIN_COMMAND_FOR_RATIO else None

    return {
        "commanded_forward_velocity_mps": float(commanded[0]),
        "commanded_sideward_velocity_mps": float(commanded[1]),
        "commanded_yaw_rate_radps": float(commanded[2]),
        "forward_tracking_ratio": ratio(0),
        "sideward_tracking_ratio": ratio(1),
        "yaw_tracking_ratio": ratio(2),
    }


# Push recovery: the torso tilt must come back within this of its largest value in the second
# before the push [rad], and stay there for at least PUSH_CALM_TIME until the end of the run [s].
PUSH_TILT_MARGIN = np.deg2rad(1.0)
PUSH_CALM_TIME = 1.0


def push_metrics(logs: dict[str, np.ndarray], tilt: np.ndarray, fell: bool) -> dict[str, object]:
    """Push and recovery keys from the logged ``push_force`` (all pushes taken as one event).

    ``push_phase`` is the stepping controller's swing phase at the push's start (0 at lift-off,
    1 at touchdown; walking runs). Recovered: the first sample after the push from which the
    torso tilt stays within PUSH_TILT_MARGIN of its largest value in the second before the push,
    at least PUSH_CALM_TIME before the end; time and steps are counted from the push's start.
    None when the robot fell or never settled.
    """
    t = logs["t"]
    force = np.linalg.norm(logs["push_force"], axis=1)
    on = np.flatnonzero(force > 0)
    if on.size == 0:
        return {}
    k_start, k_end = int(on[0]), int(on[-1])
    dt = np.diff(t, prepend=t[0])
    before = (t >= t[k_start] - 1.0) & (t < t[k_start])
    baseline = tilt[before].max() if before.any() else tilt[k_start]
    calm = tilt <= baseline + PUSH_TILT_MARGIN
    # last_unsettled: the last sample (after the push) where the tilt is outside the margin.
    after = np.arange(len(t)) > k_end
    unsettled = np.flatnonzero(after & ~calm)
    k_rec = (int(unsettled[-1]) + 1) if unsettled.size else k_end + 1
    recovered = not fell and k_rec < len(t) and t[-1] - t[k_rec] >= PUSH_CALM_TIME
    steps = logs.get("stepping_state")
    return {
        "push_start_s": float(t[k_start]),
        "push_peak_force_n": float(force.max()),
        "push_impulse_ns": float(np.sum(force * dt)),
        # The measured COM's horizontal velocity change over the push [m/s] (the push's effect:
        # impulse / mass for a free body; the contact forces and the controller act too).
        "push_velocity_change_mps": float(np.linalg.norm(
            logs["com_velocity"][min(k_end + 1, len(t) - 1), :2] - logs["com_velocity"][k_start, :2]))
        if "com_velocity" in logs else None,
        "push_phase": float(steps[k_start, SteppingOutput.phase]) if steps is not None else None,
        "push_max_tilt_deg": float(np.rad2deg(tilt[k_start:].max())),
        "push_recovery_time_s": float(t[k_rec] - t[k_start]) if recovered else None,
        "push_recovery_steps": (int(steps[k_rec, SteppingOutput.steps] - steps[k_start, SteppingOutput.steps])
                                if recovered and steps is not None else None),
        # Survived: no fall and settled (a run that ends while still tipping is not a success).
        "push_recovered": bool(recovered),
    }


def controller_metrics(logs: dict[str, np.ndarray]) -> dict[str, object]:
    """Keys that only the walking loop has (integrator gap, IK cost, ZMP saturation, steps)."""
    gap = logs["desired_com"] - logs["actual_com"]
    # The lead of the target the IK got at tick k over p[k-1] (logged on the row after tick k).
    lead = logs["mitigation_target_lead"][:, 0] if "mitigation_target_lead" in logs else np.zeros(0)
    return {
        "max_com_gap_m": float(np.linalg.norm(gap, axis=1).max()),
        "max_com_gap_z_m": float(np.abs(gap[:, 2]).max()),
        "max_foot_task_error_m": float(logs["ik_residuals"][:, :2].max()),
        "zmp_outside_support_fraction": float(logs["zmp_outside_support"][1:, 0].mean()),
        "steps_taken": int(logs["stepping_state"][-1, SteppingOutput.steps]),
        "ik_solves_per_tick_mean": float(logs["ik_solves"][1:, 0].mean()),
        "ik_time_per_tick_median_ms": float(np.median(logs["ik_wall_time"][1:, 0]) * 1e3),
        # Eq. 11 triggered (modes gap and lead; 0 for none and recompute).
        "mitigation_active_fraction": float(logs["mitigation_active"][1:, 0].mean()),
        # The IK's COM target's lead over the actual COM it was mitigated against, ||dp*[k] - p[k-1]||.
        "mitigation_lead_median_m": float(np.median(lead[1:])) if len(lead) > 1 else None,
        "mitigation_lead_max_m": float(lead[1:].max()) if len(lead) > 1 else None,
        **command_limit_metrics(logs),
    }


def command_limit_metrics(logs: dict[str, np.ndarray]) -> dict[str, object]:
    """How much of the run the command limiter changed the asked command, and on which axes
    it clipped at the robot's reach (``None`` without the limiter, e.g. the paper preset)."""
    reason = logs.get("command_limit_reason")
    if reason is None or len(reason) < 2:
        return {"command_clipped_fraction": None, "command_clipped_axes": None,
                "command_ramping_fraction": None}
    reason = np.rint(reason[1:]).astype(int)
    clipped = reason == CLIPPED
    return {
        "command_clipped_fraction": float(clipped.any(axis=1).mean()),
        "command_clipped_axes": ",".join(a for a, hit in zip(LIMITED_AXES, clipped.any(axis=0)) if hit) or None,
        "command_ramping_fraction": float((reason == RAMPING).any(axis=1).mean()),
    }


def compute_metrics(
    logs: dict[str, np.ndarray],
    series: dict[str, np.ndarray],
    *,
    evaluation_fraction: float,
    wall_time_s: float,
    duration_s: float | None = None,
    controller: dict[str, object] | None = None,
    stopped_fallen_at: float | None = None,
) -> dict[str, object]:
    """The run's metrics (see the module docstring); ``controller`` adds controller keys.

    Physics runs have contact forces (``corner_forces``, ``non_sole_force``); the ideal robot has
    none, so its corner contact comes from the kinematic flags (``corner_contact``) and a fall is
    a torso tilt beyond 30 degrees only.
    """
    t = logs["t"]
    com = logs["com_position"]
    tilt = series["torso_tilt"]
    in_contact = corner_contact_flags(logs)
    other = logs["non_sole_force"][:, 0] if "corner_forces" in logs else np.zeros(len(t))
    fallen = (other > CONTACT_FORCE_THRESHOLD) | (tilt > FALL_TILT)
    fall_index = int(np.argmax(fallen)) if fallen.any() else None
    # A simulation stopped on a fall (``stopped_fallen_at``, its time [s]) whose logs end a tick
    # before the tilt crossed FALL_TILT fell there all the same.
    fall_time = None if fall_index is None else float(t[fall_index])
    if fall_time is None and stopped_fallen_at is not None:
        fall_time = float(stopped_fallen_at)
    yaw = np.unwrap(series["torso_yaw"])
    k0 = _window_start(t, evaluation_fraction)
    window = max(t[-1] - t[k0], 1e-9)
    # The tracking keys (heading-frame velocities, yaw rate, commanded, ratios) use whole strides.
    ka, kb = stride_window(logs.get("stepping_state"), k0, len(t))
    forward, sideward = heading_frame_velocities(t, com, yaw, ka, kb)
    stance = stance_flags(in_contact)
    knees = series["knee_angles"]
    stance_knees = knees[stance]
    stance_bends = series["knee_bends"][stance]
    m: dict[str, object] = {key: None for key in METRIC_KEYS}
    m.update(
        fell=fall_time is not None,
        fall_time_s=fall_time,
        duration_s=float(t[-1] - t[0] if duration_s is None else duration_s),
        distance_x_m=float(com[-1, 0] - com[0, 0]),
        distance_y_m=float(com[-1, 1] - com[0, 1]),
        yaw_change_rad=float(yaw[-1] - yaw[0]),
        mean_velocity_x_mps=float((com[-1, 0] - com[k0, 0]) / window),
        mean_velocity_y_mps=float((com[-1, 1] - com[k0, 1]) / window),
        mean_yaw_rate_radps=float((yaw[-1] - yaw[k0]) / window),
        mean_forward_velocity_mps=float(forward),
        mean_sideward_velocity_mps=float(sideward),
        com_height_mean_m=float(com[:, 2].mean()),
        com_height_min_m=float(com[:, 2].min()),
        com_height_max_m=float(com[:, 2].max()),
        com_max_displacement_m=float(np.linalg.norm(com - com[0], axis=1).max()),
        stance_knee_min_deg=float(np.rad2deg(stance_knees.min())) if stance_knees.size else None,
        stretched_knee_fraction=(
            float(np.mean(np.abs(stance_bends) <= STRETCHED_KNEE)) if stance_bends.size else None
        ),
        stretched_knee_min_stance_fraction=stretched_knee_min_stance_fraction(t, stance, series["knee_bends"]),
        torso_tilt_max_deg=float(np.rad2deg(tilt.max())),
        peak_joint_speed_radps=float(series["joint_speed_max"][1:].max()) if len(t) > 1 else None,
        # The legs' closest approach (negative: interpenetration, possible with self-collision
        # off) and, with it on, how long they touched [s].
        min_leg_distance_m=float(series["leg_distance"].min()) if "leg_distance" in series else None,
        self_contact_time_s=(float(np.sum((logs["self_contact_force"][:, 0] > CONTACT_FORCE_THRESHOLD)
                                          * np.diff(t, prepend=t[0])))
                             if "self_contact_force" in logs else None),
        # Any motor at its torque limit (stall or back-EMF line) at a logged sample (physics,
        # python servo).
        servo_saturation_fraction=(float(logs["servo_saturation"][1:].any(axis=1).mean())
                                   if "servo_saturation" in logs and len(t) > 1 else None),
        corners_in_contact_min=int(in_contact[1:].sum(axis=1).min()) if len(t) > 1 else None,
        wall_time_s=float(wall_time_s),
        real_time_factor=(
            float((t[-1] - t[0] if duration_s is None else duration_s) / wall_time_s)
            if wall_time_s > 0 else None
        ),
    )
    if "cop_margin" in series:
        # Until the fall (after it, the robot lies on other geometry).
        margin = series["cop_margin"][1:(fall_index if fall_index is not None else len(t))]
        margin = margin[np.isfinite(margin)]
        if margin.size:
            m.update(cop_inside_fraction=float(np.mean(margin >= COP_EDGE_MARGIN)),
                     cop_margin_median_m=float(np.median(margin)), cop_margin_min_m=float(margin.min()))
    if "push_force" in logs:
        m.update(push_metrics(logs, tilt, bool(m["fell"])))
    if "command" in logs:
        stride_yaw_rate = (yaw[kb] - yaw[ka]) / max(t[kb] - t[ka], 1e-9)
        m.update(tracking_metrics(logs["command"][ka : kb + 1], (forward, sideward, stride_yaw_rate)))
        m.update(tracked_yaw_rate_radps=float(stride_yaw_rate),
                 tracking_window_start_s=float(t[ka]), tracking_window_end_s=float(t[kb]))
    if controller:
        unknown = set(controller) - set(METRIC_KEYS)
        if unknown:
            raise KeyError(f"controller metrics {sorted(unknown)} are not metric keys")
        m.update(controller)
    return m
