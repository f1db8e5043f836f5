"""Trajectory-free stepping: the stepping state machine, the swing and the landing target.

Desired velocity and referential height in, steps out: no footstep plan, no COM trajectory. The
stepping follows the lateral oscillation of the input design: a foot lifts when the ZMP crosses
the other foot's inner edge moving outward (`math.com_zmp.step_phase`), swings while the phase
runs 0 -> 1, and lands at the capture point predicted for touchdown, x* = x + x' t_rem + x' / zeta
(`Stepping.landing_target`). All four corners of the swing foot move together (the sole stays
flat), up to ``step_height``.

Frames: commands are in the heading frame H (world rotated by the heading psi, which integrates
the yaw-rate command). The lateral centre (the reference point c) is re-centred between the two
soles at every touchdown; while walking it moves with the commanded velocity.

Sideward walking [ours]: the lateral centre drifts at v_y and the oscillator regulates y' - v_y;
the swing lands v_y T / 2 ahead (``sideward_landing_lead``) in a stance widened with |v_y|
(``sideward_width_gain``). Turning [ours]: the swing foot lands with the yaw the heading will have
at touchdown, its rate limited by ``max_target_yaw_speed``; the torso follows the heading.
Re-anchoring [ours]: `reanchoring`.

Touchdown [ours: ``touchdown: contact``, the paper preset ``clock``]: the swing ends on the clock
(phase 1) or, detected, on contact: early when the sole meets the ground while still planned
above it, late (the target goes on downward, a bounded search) when it has not met it at phase
1; the foot is then stored at the height found, so the next step starts from the ground as it
is. A swing that carries the robot (touching while the support sole does not) lands at once
(``touchdown_unloaded_support``). ``swing_horizontal_lead`` (ours, 0 by default) ends the
horizontal motion before the vertical one, so that an early touchdown lands where the step was
aimed; ``early_touchdown_lead``
(ours, 0.1) does so only on the swing after a touchdown that came early (the ground found above
the plan), so a plan that keeps aiming below the ground lands where it aims.

Ground [ours]: a swing is planned to land at the support foot's stored height (the ground as
the last touchdown found it; z = 0 on the flat floor). Told the terrain (a `terrain` height map,
``terrain.known: true``):
- a foothold (`Stepping.foothold_height`) has its corners within ``FOOTHOLD_TOLERANCE`` in
  height, or its ground one plane tilted at most ``terrain_max_foothold_tilt`` (a ramp: the
  sole lands level on its highest point, as an untold sole meets it), and its leg's collision
  boxes (`SoleGeometry.outline`, from the model) above the ground under them: a sole that
  clears an edge with its corners can still land its ankle box on it;
- a landing estimate that is no foothold moves along the heading to the nearest one
  (``FOOTHOLD_SEARCH`` either way; a much shorter step than the estimate only if no longer one
  exists, ``FOOTHOLD_MIN_STEP``), and a level one with an edge within ``FOOTHOLD_SNAP`` ahead
  moves to that edge, so that the step over it is only as long as the foot;
- each swing keeps the level (height) of its first foothold (the state's ``foothold_z``), so
  that a moving estimate cannot flip its landing from one side of an edge to the other;
- the swing's horizontal motion leads (``terrain_swing_lead``); it rises before its sole
  reaches higher ground and descends only after the sole (and its boxes) has left it
  (`_edge_phases`), ``step_height`` above both heights, never closer than
  ``FOOTHOLD_CLEARANCE`` to the ground under it, and never faster than
  ``terrain_descent_speed``, slowing to the landing height (``TERRAIN_LANDING_TIME``); the late
  touchdown's search starts once it has arrived;
- the crossing (``terrain_crossing``): a swing whose foothold lies beyond the capture point's
  landing and whose step is longer than ``max_step_length`` (the step over an edge) runs on its
  own clock at ``terrain_crossing_speed`` while the lateral law holds the COM over the support
  sole, and the double support after it lasts until the capture point is over the new sole
  (`Stepping._start_crossing`, `Stepping._end_crossing`; the input design's lateral law reads
  the state's ``crossing``);
- the static crossing (``terrain_crossing_mode: static``, ours): the laws bring the COM to rest
  over the support sole along both axes and lower it to the height at which the straight legs
  reach the step (`walking.legs.crossing_com_height`, from the model's legs); the swing waits at
  CROSSING_GATE until the COM is there (`Stepping._crossing_ready`); after its touchdown the
  hold point moves to the new sole in CROSSING_TRANSFER_TIME, then the trailing foot swings to
  land beside the new sole (``crossing`` 3, `Stepping._end_static_crossing`), the COM still held
  low, and its touchdown resumes the walk with the start-up kick.

Stopping: when the command returns to zero the sagittal law regulates to c and the oscillator
becomes a regulator; a swing in progress finishes, then c is the middle of the soles, so the
robot stops over its feet.

Recovery steps [ours]: walking, a swing's landing moves by a gain x the robot's capture-point
offset from the laws' COM's beyond a dead band (``recovery_step_*``); standing, the robot's
capture point more than ``standing_step_threshold`` from c along the heading lifts the unloaded
foot at once, on its own clock (``standing_step_time``), to land at the capture point predicted
for touchdown, c moving with the step (``_standing_step_side``, docs/balance.md).

`Stepping.targets` gives the IK's targets at time t from the state (a function of t and the
state only); `Stepping.plan_from` adds to an `InputDesign` the stepping estimates the update
needs; `Stepping.next_state` is the update, once a tick.
"""

from __future__ import annotations

import dataclasses as dc
import math
from typing import NamedTuple

import numpy as np

from drake_limit_walk.math import com_zmp
from drake_limit_walk.walking import input_design, reanchoring
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import InputDesign
from drake_limit_walk.walking.legs import LegGeometry, crossing_com_height
from drake_limit_walk.walking.soles import SoleGeometry, feet_centre, rot, sole_centre
from drake_limit_walk.walking.state import (
    FEET,
    FOOT,
    RAMP_TIME,
    RAMP_WEIGHT,
    SWING0,
    TARGET,
    C,
    SteppingState,
    support_foot,
    swing_foot,
)


class PlanTargets(NamedTuple):
    """The IK's targets at one instant: a function of the time and the stepping state only."""

    feet: np.ndarray  # [x y z roll pitch yaw] of the left and right sole frames [m, rad]
    torso: np.ndarray  # [0, 0, heading] [rad]
    weights: np.ndarray  # per-foot contact weight factors [-]


@dc.dataclass
class ControllerPlan(InputDesign):
    """What the controller outputs at one instant, and what its state update needs: the input
    design's fields, the stepping estimates and the IK's targets."""

    # Per support side (+1 left, -1 right): its `com_zmp.StepPhase`, or None outside it.
    phase_info: dict = dc.field(default_factory=dict)
    omega: float = 0.0  # the lateral oscillation frequency [1/s]
    # The swing foot's landing estimate (x, y, yaw), world; None when no foot swings.
    landing_estimate: np.ndarray | None = None
    # Told the terrain: the landing estimate's foothold height [m]; None: none found, or not told.
    landing_level: float | None = None
    # Told the terrain: how far the foothold moved the landing estimate forward along the
    # heading [m] (0: not told, or no foot swings).
    foothold_shift: float = 0.0
    # The robot's capture point (the balance block's COM), heading frame [m]: the standing
    # step's trigger and landing; None: none.
    capture_point: np.ndarray | None = None
    phase: float = 0.0  # the swing phase in use
    feet: np.ndarray = dc.field(default_factory=lambda: np.zeros(12))  # foot pose targets
    torso: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # torso rpy target
    weights: np.ndarray = dc.field(default_factory=lambda: np.ones(2))  # foot contact weights


def swing_profile(phase: float) -> tuple[float, float]:
    """(horizontal fraction, height fraction) of the swing at phase in [0, 1]: a cycloid, with
    zero velocity at lift-off and touchdown."""
    phase = min(max(phase, 0.0), 1.0)
    return phase - math.sin(2 * math.pi * phase) / (2 * math.pi), (1 - math.cos(2 * math.pi * phase)) / 2


def dead_band(value: float, width: float) -> float:
    """value less width towards 0, and 0 within width of it (continuous)."""
    return math.copysign(max(abs(value) - width, 0.0), value)


def ramp(w_from: float, w_to: float, elapsed: float, duration: float) -> float:
    """Raised-cosine ramp from w_from to w_to over duration."""
    s = min(max(elapsed / duration, 0.0), 1.0) if duration > 0 else 1.0
    return w_from + (w_to - w_from) * (1 - math.cos(math.pi * s)) / 2


def initial_state(feet: np.ndarray, soles: SoleGeometry) -> SteppingState:
    """Standing in double support on the foot poses ``feet`` (2 x 6: x y z roll pitch yaw per
    sole frame), c between them, the heading their mean yaw."""
    feet = np.asarray(feet, float).reshape(2, 6)
    x = SteppingState.Zero()
    for i in range(2):
        x[FOOT[i]] = [feet[i, 0], feet[i, 1], feet[i, 2], feet[i, 5]]
        setattr(x, RAMP_WEIGHT[i], 1.0)
    x.t_switch = -1.0
    x.t_touchdown = -1.0
    x.heading = 0.5 * (feet[0, 5] + feet[1, 5])
    x.c_x, x.c_y = feet_centre(soles, x)
    return x


# Known terrain: the largest height difference under one landing sole's corners [m], how far a
# straddling landing target is moved to find a level foothold, and in what increments [m] (ours:
# 0.15 m, beyond the longest step over an edge, the foot's collision length plus margins).
FOOTHOLD_TOLERANCE = 0.003
FOOTHOLD_SEARCH = 0.15
FOOTHOLD_INCREMENT = 0.005
# Margin around the sole corners inside which the ground is read for a foothold [m] (ours: the
# corner spheres' 2 mm radius and 1 mm more: a step across an edge spans the sole's 0.099 m and
# twice the margin, which max_step_length's 0.10 m nearly allows).
FOOTHOLD_MARGIN = 0.003
# Known terrain: the swing sole stays this far (times the swing's height fraction, so 0 at
# touchdown) above the highest ground under it on its way [m] (ours).
FOOTHOLD_CLEARANCE = 0.005
# Known terrain: the phase grid on which a swing's path is checked for edges, the earliest phase
# by which it has risen and the latest at which it starts its descent (ours).
SWING_GRID = 40
MIN_RISE_END = 0.2
MAX_DESCENT_START = 0.9
# Known terrain: a foothold behind the landing estimate (a shorter step) is taken only if its step
# from the support sole along the heading is at least this fraction of max_step_length (ours: the
# step over an edge from a sole at the edge has its only level foothold behind at the support).
FOOTHOLD_MIN_STEP = 0.25
# Known terrain: how far ahead of a level landing an edge pulls it to the edge (`_snap_to_edge`),
# and the horizontal margin around the leg's collision boxes (the sole lands within a few mm of
# its target) [m] (ours).
FOOTHOLD_SNAP = 0.04
# Known terrain: the time constant of a swing's last approach to its landing height [s] (ours).
TERRAIN_LANDING_TIME = 0.03
# Known terrain: the late touchdown's search starts once the swing is this close to its plan [m].
TERRAIN_ARRIVAL = 0.001
FOOTHOLD_OUTLINE_MARGIN = 0.008
# Known terrain: a sole whose ground spans more than FOOTHOLD_TOLERANCE is a foothold on a slope
# when the ground at a grid of FOOTHOLD_PLANE_GRID points (along x across, within its corners and
# margin) is one plane within this residual [m] and tilted at most terrain_max_foothold_tilt (ours:
# a plane fits a ramp to rounding; a straddled edge of 3 mm or more leaves residuals above 0.5 mm).
FOOTHOLD_PLANE_RESIDUAL = 0.0005
FOOTHOLD_PLANE_GRID = (5, 3)
# Standing step: feet farther apart than this along the heading are staggered [m] (ours).
STAGGER = 0.01
# Known terrain, the crossing swing: where the lateral law holds the COM, as a fraction of the
# way from the support sole's centre to its inner edge [-] (ours: midway; 0 and 1 measured worse,
# docs/terrain.md).
CROSSING_HOLD = 0.5
# Known terrain: the longest double support after a crossing swing [s] (ours: the told step down
# at 0.05 m/s has not brought its capture point over the new sole's centre by then, and walks on).
CROSSING_DOUBLE_SUPPORT = 2.0
# The static crossing (ours): the phase at which its swing waits for the COM's descent (the foot
# lifted, still over the support's ground), how long it waits at least before a COM that has
# stopped descending (slower than CROSSING_STALL_SPEED) lets it go on, and the COM speed below
# which the COM counts as at rest over its hold point, and how near to it [-, s, m/s, m/s, m].
CROSSING_GATE = 0.2
CROSSING_MIN_WAIT = 0.5
CROSSING_STALL_SPEED = 0.002
CROSSING_REST_SPEED = 0.03
CROSSING_REST_DISTANCE = 0.005
# The static crossing (ours): the time over which the COM's hold point moves from the support
# sole's to the new sole's after the swing (a cycloid, so the COM follows it at rest) [s].
CROSSING_TRANSFER_TIME = 1.0


class Stepping:
    """The stepping laws for one robot: its config, control period [s], sole geometry and, when
    the controller is told the terrain, its height map (an object with ``heights_at(xy)``, the
    heights at k x 2 points at once, as `robot.terrain.TerrainMap`) and, for the static
    crossing, its legs' geometry (`walking.legs.LegGeometry`)."""

    def __init__(self, config: WalkingControllerConfig, period: float, soles: SoleGeometry,
                 terrain=None, legs: LegGeometry | None = None):
        self.config, self.period, self.soles, self.terrain, self.legs = config, period, soles, terrain, legs
        # Each foot's corners pushed out by the margin, in the sole frame (xy).
        self._foothold_points = []
        for o in soles.corner_offsets:
            centre = o[:, :2].mean(axis=0)
            d = o[:, :2] - centre
            self._foothold_points.append(centre + d + FOOTHOLD_MARGIN * np.sign(d))
        # Each foot's slope test points: a grid over that rectangle, and its plane-fit matrix.
        self._plane_points, self._plane_fit = [], []
        for pts in self._foothold_points:
            gx = np.linspace(pts[:, 0].min(), pts[:, 0].max(), FOOTHOLD_PLANE_GRID[0])
            gy = np.linspace(pts[:, 1].min(), pts[:, 1].max(), FOOTHOLD_PLANE_GRID[1])
            grid = np.array([(a, b) for a in gx for b in gy])
            self._plane_points.append(grid)
            self._plane_fit.append(np.column_stack([np.ones(len(grid)), grid - grid.mean(axis=0)]))
        # Each foot's collision-box vertices pushed out horizontally by the outline margin.
        self._outline = []
        for o in soles.outline:
            o = np.array(o, float)
            if len(o):
                d = o[:, :2] - soles.center
                o[:, :2] += FOOTHOLD_OUTLINE_MARGIN * np.sign(d)
            self._outline.append(o)
        # The landing target's largest change per tick: x, y [m] and yaw [rad].
        self._target_step = np.array([config.max_target_speed, config.max_target_speed,
                                      config.max_target_yaw_speed]) * period

    def targets(self, t: float, x) -> PlanTargets:
        """The foot poses, torso and contact weights at time t from the stepping state x: the
        landed feet, and the swing foot along its profile (phase and landing target of the
        state, advanced once per tick by `next_state`)."""
        cfg = self.config
        x = SteppingState(x)
        feet = x[FEET].reshape(2, 4)
        support = int(x.support)
        swinging = x.swing > 0.5
        poses = np.zeros((2, 6))
        for i in range(2):
            poses[i] = [feet[i, 0], feet[i, 1], feet[i, 2], 0.0, 0.0, feet[i, 3]]
        if swinging:
            j = swing_foot(support)
            x0 = x[SWING0]
            target = x[TARGET]
            fh, fz_frac = swing_profile(x.phase)
            # The horizontal motion may lead the vertical one (swing_horizontal_lead, ours), so
            # that the foot is over its target for the last part of the descent.
            lead = cfg.swing_horizontal_lead
            if x.touchdown_dz > cfg.touchdown_early_margin:  # the last touchdown came early (ours)
                lead = max(lead, cfg.early_touchdown_lead)
            z0 = feet[j, 2]
            z_land = self.landing_z(x)
            if self.terrain is not None:
                lead = max(lead, cfg.terrain_swing_lead)  # told the terrain (ours)
            f_xy = swing_profile(x.phase / (1.0 - lead))[0] if lead else fh
            xy = x0[:2] + (target[:2] - x0[:2]) * f_xy
            yaw = x0[2] + (target[2] - x0[2]) * f_xy
            # From the lift-off height (the stored pose) to the planned landing height, the apex
            # step_height above that line (on the flat floor both are 0: step_height x fz_frac).
            if self.terrain is None:
                z = cfg.step_height * fz_frac + (z0 + (z_land - z0) * fh)
            else:
                # Told the terrain: up to the higher height before the sole reaches higher ground,
                # at the apex at the latest; down to the lower after the sole has left the higher
                # ground, after the apex at the earliest (`_edge_phases`).
                p_up, p_down = self._edge_phases(j, x0, target, lead, z0, z_land)
                if x.phase < p_up:
                    q = 0.5 * x.phase / p_up
                elif x.phase < p_down:
                    q = 0.5
                else:
                    q = 0.5 + 0.5 * (x.phase - p_down) / (1.0 - p_down)
                fz_q = (1 - math.cos(2 * math.pi * q)) / 2
                if q < 0.5:
                    base = z0 + max(z_land - z0, 0.0) * fz_q
                else:
                    base = z_land + max(z0 - z_land, 0.0) * fz_q
                z = cfg.step_height * fz_q + base
                # Never through the terrain under the sole on its way (an edge it passes over).
                z = max(z, self._clearance(j, xy, yaw) + FOOTHOLD_CLEARANCE * fz_q)
                # Descending no faster than terrain_descent_speed from the last tick's height (ours:
                # the descent's start moves with the landing target, and a jump of the swing
                # foot's target pulls the IK's COM down with it).
                if x.phase > 0.0:
                    # (and slowing down to the landing height, time constant TERRAIN_LANDING_TIME)
                    speed = min(cfg.terrain_descent_speed, max(x.swing_z - z_land, 0.0) / TERRAIN_LANDING_TIME)
                    z = max(z, x.swing_z - speed * self.period)
            z -= x.swing_depth  # the late touchdown's search below the plan
            poses[j] = [xy[0], xy[1], z, 0.0, 0.0, yaw]
        weights = np.zeros(2)
        for i in range(2):
            stance = not (swinging and i == swing_foot(support))
            target = 1.0 if stance else cfg.swing_foot_weight
            w_from, t_switch = getattr(x, RAMP_WEIGHT[i]), getattr(x, RAMP_TIME[i])
            duration = cfg.contact_ramp_duration if cfg.contact_ramp else 0.0
            weights[i] = ramp(w_from, target, t - t_switch, duration) if t_switch > -1e9 else target
        return PlanTargets(poses.reshape(-1), np.array([0.0, 0.0, x.heading]), weights)

    def plan_from(self, t: float, x, d: InputDesign, targets: PlanTargets,
                  capture_offset_H: np.ndarray | None = None,
                  capture_point_H: np.ndarray | None = None) -> ControllerPlan:
        """The plan from the input design ``d`` and the targets at time t: adds the stepping
        estimates (the phase of single support, the landing target) the state update needs.
        ``capture_offset_H``: the recovery step's offset, ``capture_point_H`` the robot's capture
        point, heading frame (`landing_target`)."""
        cfg = self.config
        x = SteppingState(x)
        R, c_H, v_H, zeta, walking = d.R, d.c_H, d.v_H, d.zeta, d.walking
        _, vy, yaw_rate, _ = d.command
        v_yd = vy if walking else 0.0
        # Stepping: the phase of single support from the lateral state (heading frame).
        omega = zeta * math.sqrt(cfg.q_y1 * cfg.q_y2)
        u = d.designed_H[1] - c_H[1]
        w = (1 + cfg.q_y1 * cfg.q_y2) * (v_H[1] - v_yd) / omega
        feet = x[FEET].reshape(2, 4)
        feet_H_y = [(R.T @ sole_centre(self.soles, feet[i]))[1] for i in range(2)]
        support = int(x.support)
        swinging = x.swing > 0.5
        phase_info = {}
        for i, side in enumerate((+1, -1)):
            # Offset of this foot's inner edge from the lateral centre, positive.
            u_in = side * (feet_H_y[i] - c_H[1]) - self.soles.half_width
            phase_info[side] = com_zmp.step_phase(u, w, max(u_in, 1e-4), side)
        # The swing uses the phase and the landing target of the state (advanced once per tick
        # by next_state); the estimates here feed that update.
        landing_estimate, landing_level, foothold_shift = None, None, 0.0
        if swinging:
            info = phase_info[support]
            if x.standing_step > 0.5:  # the standing step's phase runs on its own clock
                t_rem = (1.0 - x.phase) * cfg.standing_step_time
            else:
                t_rem = info.remaining / omega if info is not None else 0.0
            landing_estimate = self.landing_target(
                x, support, d.p_H, v_H, c_H, zeta, t_rem, v_yd, yaw_rate if walking else 0.0, R, t,
                capture_offset_H, capture_point_H)
            if x.crossing > 2.5:  # a static crossing's trailing foot: beside the new sole
                sup = x[FOOT[support_foot(support)]]
                landing_estimate = np.array([*self._beside(sup, support), sup[3]])
            if self.terrain is not None:
                # Told the terrain: to a foothold, on the level this swing committed to if it has.
                level = float(x.foothold_z) if x.foothold_set > 0.5 else None
                sup = x[FOOT[support_foot(support)]]
                origin, landing_level = self._level_foothold(
                    swing_foot(support), landing_estimate[:2], landing_estimate[2], x.heading, sup[:2], level)
                foothold_shift = float((R.T @ (origin[:2] - landing_estimate[:2]))[0])
                landing_estimate = np.array([origin[0], origin[1], landing_estimate[2]])
        # Every field given (no default factories run): the design's, then the stepping's.
        return ControllerPlan(
            **vars(d), phase_info=phase_info, omega=omega, landing_estimate=landing_estimate,
            landing_level=landing_level, foothold_shift=foothold_shift,
            capture_point=capture_point_H, phase=x.phase, feet=targets.feet, torso=targets.torso,
            weights=targets.weights)

    def stance_width(self, vy: float, zeta: float) -> float:
        """Lateral distance between the sole centres the stepping aims at (`input_design.stance_width`) [m]."""
        return input_design.stance_width(self.config, vy, zeta)

    def landing_z(self, x: SteppingState) -> float:
        """The planned landing height of the swing of state x [m]: ``landing_height`` if it
        lifted off at or after ``landing_height_time`` (the abrupt-change experiments; on the
        flat floor with 0 and 0 the plan is z = 0), else the support foot's stored height (the
        ground as the last touchdown found it: the controller is not told the terrain)."""
        cfg = self.config
        if cfg.landing_height != 0.0 and x.t_switch >= cfg.landing_height_time - 1e-9:
            return cfg.landing_height
        support = int(x.support)
        if self.terrain is not None and support != 0:
            if x.foothold_set > 0.5:
                return float(x.foothold_z)  # the level this swing committed to
            target = x[TARGET]
            return self._clearance(swing_foot(support), target[:2], target[2])
        return float(x[FOOT[support_foot(support)]][2])

    def _edge_phases(self, foot: int, x0: np.ndarray, target: np.ndarray, lead: float, z0: float,
                     z_land: float) -> tuple[float, float]:
        """When a told swing must be at its full height (ours): (p_up, p_down), the phases by
        which it has risen (the first at which the ground under the sole on its path is above the
        lift-off height, at most the apex 0.5) and after which it descends (the last at which that
        ground is above the landing height, at least 0.5), on a grid of SWING_GRID phases; (0.5,
        0.5) on level ground (the profile of the flat floor)."""
        phases = np.linspace(0.0, 1.0, SWING_GRID + 1)
        fractions = [swing_profile(p / (1.0 - lead))[0] if lead else swing_profile(p)[0] for p in phases]
        _, under = self._ground_under(foot, [x0[:2] + (target[:2] - x0[:2]) * f for f in fractions],
                                      [x0[2] + (target[2] - x0[2]) * f for f in fractions])
        p_up, p_down = 0.5, 0.5
        for p, u in zip(phases, under):
            if u > z0 + FOOTHOLD_TOLERANCE:
                p_up = min(p_up, p)
            if u > z_land + FOOTHOLD_TOLERANCE:
                p_down = max(p_down, min(p + 1.0 / SWING_GRID, MAX_DESCENT_START))
        return max(p_up, MIN_RISE_END), p_down

    def _clearance(self, foot: int, origin, yaw: float) -> float:
        """The lowest height of the sole frame at (origin, yaw) that clears the terrain [m]: above
        the ground under its corners (with the margin) and under each vertex of its leg's
        collision boxes (`SoleGeometry.outline`), by the vertex's height above the sole."""
        return float(self._ground_under(foot, [origin], [yaw])[1][0])

    def _ground_under(self, foot: int, origins, yaws) -> tuple[np.ndarray, np.ndarray]:
        """At each sole frame (origins[i], yaws[i]), in one terrain query: the ground's heights
        under its corners pushed out by the margin (one row a frame) and its clearance
        (`_clearance`) [m]."""
        outline = self._outline[foot] if self._outline else None
        if outline is not None and not len(outline):
            outline = None
        pts = []
        for origin, yaw in zip(origins, yaws):
            pts.append(np.asarray(origin)[:2] + self._foothold_points[foot] @ rot(yaw).T)
            if outline is not None:
                pts.append(np.asarray(origin)[:2] + outline[:, :2] @ rot(yaw).T)
        per = len(self._foothold_points[foot]) + (len(outline) if outline is not None else 0)
        h = self.terrain.heights_at(np.concatenate(pts)).reshape(len(origins), per)
        n = len(self._foothold_points[foot])
        z = h[:, :n].max(axis=1)
        if outline is not None:
            z = np.maximum(z, (h[:, n:] - outline[:, 2] + FOOTHOLD_MARGIN).max(axis=1))
        return h[:, :n], z

    def foothold_height(self, foot: int, origin, yaw: float) -> float | None:
        """The height a sole frame lands at on the terrain at (origin, yaw) [m] when that is a
        foothold: its corners (with the margin) within FOOTHOLD_TOLERANCE in height, or on one
        plane tilted at most terrain_max_foothold_tilt (`foothold_slope`), and its leg's collision
        boxes clear of the ground; else None. The sole lands level at its ground's highest point."""
        corners, clearance = self._ground_under(foot, [origin], [yaw])
        heights = corners[0]
        z = float(heights.max())
        if z - float(heights.min()) > FOOTHOLD_TOLERANCE:
            slope = self.foothold_slope(foot, origin, yaw)
            if slope is None or slope[0] > self.config.terrain_max_foothold_tilt:
                return None
            z = max(z, slope[1])
        if float(clearance[0]) > z + 1e-12:
            return None
        return z

    def foothold_slope(self, foot: int, origin, yaw: float) -> tuple[float, float] | None:
        """The ground under a sole frame at (origin, yaw) as one plane (ours): (its tilt [rad], the
        highest ground at the grid points [m]) when the terrain at the FOOTHOLD_PLANE_GRID points
        within the sole's corners and margin fits a plane within FOOTHOLD_PLANE_RESIDUAL; else
        None (an edge or a board's side under the sole)."""
        pts = np.asarray(origin)[:2] + self._plane_points[foot] @ rot(yaw).T
        h = self.terrain.heights_at(pts)
        coef, *_ = np.linalg.lstsq(self._plane_fit[foot], h, rcond=None)
        if np.max(np.abs(self._plane_fit[foot] @ coef - h)) > FOOTHOLD_PLANE_RESIDUAL:
            return None
        return math.atan(math.hypot(coef[1], coef[2])), float(h.max())

    def _level_foothold(self, foot: int, origin: np.ndarray, yaw: float, heading: float,
                        support_xy: np.ndarray, level: float | None = None) -> tuple[np.ndarray, float | None]:
        """``origin`` moved along the heading to a foothold (`foothold_height`), and its height:
        unchanged if it is one; on the committed ``level`` the nearest at that height; else the
        nearest either way, but a foothold behind (a shorter step) only if its step from the
        support sole is at least FOOTHOLD_MIN_STEP x max_step_length when one ahead exists (a
        longer step than the capture point asks still stops the COM, a much shorter one does
        not). Within FOOTHOLD_SEARCH; none: (origin, None)."""
        along = rot(heading)[:, 0]
        forward = 1.0 if float(np.dot(origin - support_xy, along)) >= 0.0 else -1.0
        n = int(round(FOOTHOLD_SEARCH / FOOTHOLD_INCREMENT))
        found = {}  # sign -> (candidate, height), the nearest each way
        for k in range(n + 1):
            for sign in ((1.0,) if k == 0 else (forward, -forward)):
                if sign in found:
                    continue
                candidate = origin + sign * k * FOOTHOLD_INCREMENT * along
                z = self.foothold_height(foot, candidate, yaw)
                if z is None or (level is not None and abs(z - level) > FOOTHOLD_TOLERANCE):
                    continue
                if k == 0:
                    return self._snap_to_edge(foot, origin, yaw, along * forward, support_xy, z), z
                found[sign] = (candidate, z)
            if len(found) == 2 or (found and level is not None):
                break
        if not found:
            return origin, None
        if level is not None or len(found) == 1:
            return next(iter(found.values()))
        ahead, behind = found[forward], found[-forward]
        step_behind = forward * float(np.dot(behind[0] - support_xy, along))
        if step_behind < FOOTHOLD_MIN_STEP * self.config.max_step_length:
            return ahead
        d_ahead = float(np.linalg.norm(ahead[0] - origin))
        d_behind = float(np.linalg.norm(behind[0] - origin))
        return ahead if d_ahead <= d_behind else behind

    def _snap_to_edge(self, foot: int, origin: np.ndarray, yaw: float, ahead: np.ndarray, support_xy: np.ndarray,
                      z: float) -> np.ndarray:
        """A foothold ``origin`` at height z moved ahead (unit vector ``ahead``) to the last foothold
        at that height before an edge within FOOTHOLD_SNAP, if there is one and the step from the
        support sole stays within max_step_length (ours): the step before an edge ends at it, so
        that the step over it is only as long as the foot; else ``origin``."""
        n = int(round(FOOTHOLD_SNAP / FOOTHOLD_INCREMENT))
        last = origin
        for k in range(1, n + 1):
            candidate = origin + k * FOOTHOLD_INCREMENT * ahead
            other = self.foothold_height(foot, candidate, yaw)
            if other is None or abs(other - z) > FOOTHOLD_TOLERANCE:
                return last if float(np.dot(last - support_xy, ahead)) <= self.config.max_step_length else origin
            last = candidate
        return origin

    def landing_target(self, x: SteppingState, support: int, p_H, v_H, c_H, zeta: float, t_rem: float,
                       vy: float, yaw_rate: float, R: np.ndarray, t: float,
                       capture_offset_H: np.ndarray | None = None,
                       capture_point_H: np.ndarray | None = None) -> np.ndarray:
        """Where the swing foot's sole frame lands: (x, y, yaw), world. Heading-frame COM state
        p_H, v_H and centre c_H; t_rem the predicted time to touchdown [s]; capture_offset_H the
        measured capture point's offset for the recovery step, capture_point_H the robot's capture
        point for the standing step (heading frame [m]; None: none)."""
        cfg = self.config
        sup = x[FOOT[support_foot(support)]]
        sup_H = R.T @ sole_centre(self.soles, sup)
        standing = x.standing_step > 0.5
        # The recovery step's offset (ours): what exceeds the dead band, per axis.
        offset = (None if capture_offset_H is None
                  else [dead_band(float(d), cfg.recovery_step_deadband) for d in capture_offset_H])
        if standing and capture_point_H is not None:
            # The standing step (ours): the robot's capture point xi, predicted to touchdown
            # with the ZMP at the support sole's nearest point along the heading (the LIP's
            # xi(t) = zmp + (xi - zmp) e^(zeta t)).
            xi = float(capture_point_H[0])
            zmp = min(max(xi, sup_H[0] - self.soles.half_length), sup_H[0] + self.soles.half_length)
            x_star = zmp + (xi - zmp) * math.exp(zeta * t_rem)
        else:
            # Capture point at touchdown, along the heading.
            x_star = p_H[0] + v_H[0] * t_rem + v_H[0] / zeta
        if offset is not None and not standing:  # bounded below like any landing
            x_star += cfg.recovery_step_sagittal_gain * offset[0]
        x_star = float(min(max(x_star, sup_H[0] - cfg.max_step_length), sup_H[0] + cfg.max_step_length))
        # Lateral: the swing foot lands on its side of the centre, where the centre will be, and
        # at least min_foot_separation from the support foot (side -support).
        # Sideward [ours]: each touchdown re-centres c between the feet, and the support foot
        # landed one step time T earlier, when c was vy T behind; landing vy T / 2 ahead puts the
        # new middle of the feet where c is, so the re-centring takes nothing back (without it c
        # kept half its drift: measured 39-56 % of vy). T is this step's, from the last
        # touchdown to the predicted one. The stance widens with |vy| (stance_width) so the
        # trailing foot, which closes by vy T, still lands min_foot_separation away; one width
        # for both feet (a width from each step's own T made the feet's mean offset from c
        # differ and lost 14 %: trailing steps ~0.64 s, leading ~0.46 s at vy 0.05). With vy = 0
        # this is c + vy t_rem - support foot_distance / 2 to the bit.
        step_time = (t - x.t_touchdown) + t_rem if x.t_touchdown > -1.0 and cfg.sideward_landing_lead else 0.0
        y_star = c_H[1] + vy * (t_rem + step_time / 2) - support * self.stance_width(vy, zeta) / 2
        if offset is not None:
            y_star += cfg.recovery_step_lateral_gain * offset[1]
        yaw = x.heading + yaw_rate * t_rem
        # A sole turned by d_yaw against the support sole swings its heel or toe in by
        # half-length x |sin d_yaw| (ours; measured without it: the soles 1-2 mm through each
        # other at 0.3 rad/s on the kinematic robot, where the feet differ by up to 0.24 rad).
        separation = cfg.min_foot_separation + (self.soles.half_length * abs(math.sin(yaw - sup[3]))
                                                if cfg.yaw_aware_separation else 0.0)
        if -support * (y_star - sup_H[1]) < separation:
            y_star = sup_H[1] - support * separation
        centre_W = R @ np.array([x_star, y_star])
        # Sole frame origin = sole centre minus the centre's offset (rotated by the foot yaw).
        origin = centre_W - rot(yaw) @ self.soles.center
        return np.array([origin[0], origin[1], yaw])

    def next_state(self, t: float, x, plan: ControllerPlan, contact: np.ndarray) -> np.ndarray:
        """The stepping state after this tick (lift-off, touchdown, heading, centre), from the
        plan at time t and the 8 corner contact flags."""
        cfg = self.config
        x = SteppingState(np.array(x, dtype=float))
        vx, vy, yaw_rate, _ = plan.command
        walking = plan.walking
        was_walking = x.walking > 0.5
        x.kick = 1.0 if (walking and not was_walking) else 0.0
        x.walking = float(walking)
        if plan.commanded:
            x.stopping = 0.0
        elif was_walking and not plan.stopping:
            x.stopping = 1.0  # the command just stopped: one more touchdown, then stand
            walking = True
        R = plan.R
        if walking:
            x.heading += yaw_rate * self.period
            x[C] += R @ np.array([vx, vy]) * self.period
        support = int(x.support)
        swinging = x.swing > 0.5
        since = t - x.t_switch
        if swinging:
            info = plan.phase_info[support]
            j = swing_foot(support)
            x.swing_z = plan.feet[6 * j + 2] + x.swing_depth  # this tick's height, before the search
            landed = self._detected_touchdown(x, plan, contact, j)
            if landed is None:
                if x.standing_step > 0.5:  # the standing step: on its own clock
                    x.phase = min(x.phase + self.period / cfg.standing_step_time, 1.0)
                else:
                    # Monotone, rate-limited phase: the estimate when single support goes on; once
                    # the ZMP has left it, run out at the fastest rate so the foot lands smoothly.
                    rate = self.period / cfg.min_swing_time
                    if x.crossing < 0.5 and self.terrain is not None and cfg.terrain_crossing:
                        self._start_crossing(x, plan, support)
                    if x.crossing > 0.5:  # a told crossing swing: on its own clock
                        if x.crossing_ready < 0.5 and cfg.terrain_crossing_mode == "static":
                            x.crossing_ready = float(self._crossing_ready(t, x, plan))
                        if x.crossing_ready > 0.5 or x.phase < CROSSING_GATE:
                            x.phase = min(x.phase + min(rate, x.crossing_rate), 1.0)
                    else:
                        estimate = info.phase if info is not None else 1.0
                        x.phase = min(max(estimate, x.phase), x.phase + rate, 1.0)
                if plan.landing_level is not None and x.foothold_set < 0.5:
                    # Told the terrain: the swing keeps the level of its first foothold (ours).
                    x.foothold_set, x.foothold_z = 1.0, plan.landing_level
                target = x[TARGET]
                if x.swing_depth == 0.0:
                    # Landing target: towards the capture-point estimate at a bounded speed (held
                    # while a late touchdown searches downward).
                    step = self._target_step
                    target += np.clip(plan.landing_estimate - target, -step, step)
                    x[TARGET] = target
                if x.phase >= 1.0 - 1e-9:
                    landed = self._late_touchdown(x, plan, contact, j, target)
            if landed is not None:
                self._touch_down(t, x, plan, contact, support, landed)
        elif x.crossing > 1.5:
            if cfg.terrain_crossing_mode == "static":
                self._end_static_crossing(t, x, plan)
            else:
                self._end_crossing(t, x, plan)
        elif walking and since >= cfg.min_double_support_time:
            if x.crossing_block != 0.0 and plan.phase_info[int(x.crossing_block)] is None:
                x.crossing_block = 0.0
            for side in (+1, -1):
                info = plan.phase_info[side]
                if side == x.crossing_block:
                    continue  # (after a crossing: its support does not lift the crossed foot again)
                if info is not None and info.phase < 0.5 and _touches(contact, support_foot(side)):
                    _lift_off(x, side, plan, t)
                    break
        elif since >= cfg.min_double_support_time and (side := self._standing_step_side(t, x, plan, contact)):
            x.standing_step = 1.0
            _lift_off(x, side, plan, t)
        if cfg.reanchor_time > 0:
            reanchoring.apply(x, min(1.0, self.period / cfg.reanchor_time))
        if x.walking < 0.5 and x.stopping < 0.5 and x.swing < 0.5:
            # Standing: regulate to the middle of the soles.
            x[C] = feet_centre(self.soles, x)
        elif x.standing_step > 0.5:
            # A standing step: to the middle of the soles as they will be (the support sole and
            # the swing foot's landing target), so the COM follows the step.
            landed = SteppingState(x[:].copy())
            landed[FOOT[swing_foot(int(x.support))]] = [x.target_x, x.target_y, 0.0, x.target_yaw]
            x[C] = feet_centre(self.soles, landed)
        return x[:]

    def _start_crossing(self, x: SteppingState, plan: ControllerPlan, support: int) -> None:
        """Told the terrain: make the swing a crossing swing (``x.crossing``) when its foothold
        lies more than ``terrain_crossing_shift`` beyond the capture point's landing along the
        heading and its step from the support sole is longer than ``max_step_length``: the step
        over an edge, which the oscillation's timing would land late and in a hurry (ours;
        docs/terrain.md). Its phase then runs on its own clock, the foot's horizontal motion at
        ``terrain_crossing_speed`` on average, and the lateral law holds the COM over the
        support sole, CROSSING_HOLD of the way from its centre to its inner edge. A static
        crossing starts only up to CROSSING_GATE of the swing, where it waits: a foothold that
        moves later is landed by the told swing as it is (stopping the foot mid-swing with the
        COM under way toppled `walk_rough`, docs/terrain.md)."""
        cfg = self.config
        sup = x[FOOT[support_foot(support)]]
        step = float((plan.R.T @ (plan.landing_estimate[:2] - sup[:2]))[0])
        if plan.foothold_shift <= cfg.terrain_crossing_shift or step <= cfg.max_step_length:
            return
        if cfg.terrain_crossing_mode == "static" and x.phase > CROSSING_GATE:
            return  # too late to wait with the foot lifted: the COM is on its way (a told swing)
        travel = float(np.linalg.norm(plan.landing_estimate[:2] - x[SWING0][:2]))
        x.crossing = 1.0
        x.hold_x, x.hold_y = self._hold_point(x, support, plan.R)
        x.crossing_ready = 1.0
        if cfg.terrain_crossing_mode != "static":
            x.crossing_rate = self._crossing_rate(cfg.terrain_crossing_speed, travel)
        else:
            if self.legs is None:
                raise ValueError("a static crossing (controller.terrain_crossing_mode: static) needs the "
                                 "legs' geometry: Stepping(..., legs=LegGeometry(...))")
            x.crossing_rate = self._crossing_rate(cfg.terrain_crossing_static_speed, travel)
            reach = float(np.linalg.norm(plan.landing_estimate[:2] - sup[:2]))
            level = plan.landing_level if plan.landing_level is not None else float(sup[2])
            x.crossing_z = crossing_com_height(self.legs, float(sup[2]), level, reach)
            x.crossing_ready = 0.0

    def _crossing_rate(self, speed: float, travel: float) -> float:
        """A crossing swing's phase per tick: its foot's horizontal motion (1 - the swing's lead
        of its phase) over ``travel`` [m] at ``speed`` [m/s] on average."""
        lead = max(self.config.swing_horizontal_lead, self.config.terrain_swing_lead)
        return self.period * speed * (1.0 - lead) / travel

    def _beside(self, sole: np.ndarray, side: int) -> np.ndarray:
        """Where the other foot stands beside the sole pose ``sole`` (x, y, z, yaw) of support side
        ``side`` (+1 left, -1 right): foot_distance inward of it (world xy)."""
        return sole[:2] + rot(sole[3]) @ np.array([0.0, -side * self.config.foot_distance])

    def _hold_point(self, x: SteppingState, side: int, R: np.ndarray) -> np.ndarray:
        """Where a crossing holds the COM over the sole of support side ``side`` (world xy):
        CROSSING_HOLD of the way from its centre to its inner edge."""
        inward = R @ np.array([0.0, -side * CROSSING_HOLD * self.soles.half_width])
        return sole_centre(self.soles, x[FOOT[support_foot(side)]]) + inward

    def _crossing_ready(self, t: float, x: SteppingState, plan: ControllerPlan) -> bool:
        """Whether a static crossing's swing may travel on from CROSSING_GATE: the COM at rest
        (slower than CROSSING_REST_SPEED horizontally) and within ``terrain_crossing_margin`` of
        the crossing's height, or, CROSSING_MIN_WAIT after lift-off, no longer descending (a COM
        the legs cannot lower further: the swing goes on as a dynamic crossing would)."""
        if float(np.hypot(*plan.v_H)) >= CROSSING_REST_SPEED:
            return False
        low = plan.com_z <= x.crossing_z - self.config.terrain_crossing_margin
        stalled = t - x.t_switch >= CROSSING_MIN_WAIT and plan.com_vz > -CROSSING_STALL_SPEED
        return low or stalled

    def _end_static_crossing(self, t: float, x: SteppingState, plan: ControllerPlan) -> None:
        """The double support after a static crossing's swing: once the COM is at rest over the
        new sole's hold point (within CROSSING_REST_DISTANCE, slower than CROSSING_REST_SPEED), or
        after CROSSING_DOUBLE_SUPPORT, the trailing foot lifts (``x.crossing`` 2 -> 3) to land
        beside the new sole on its own clock (`plan_from`), the COM held; a stopped walk ends the
        crossing instead (ours)."""
        cfg = self.config
        trailing = int(x.crossing_block)  # the support side of the crossing swing
        if not plan.walking:
            x.crossing = x.crossing_block = 0.0
            return
        # The hold point moves from the support sole's to the new sole's in CROSSING_TRANSFER_TIME.
        f = swing_profile(min((t - x.t_touchdown) / CROSSING_TRANSFER_TIME, 1.0))[0]
        x.hold_x, x.hold_y = ((1.0 - f) * self._hold_point(x, trailing, plan.R)
                              + f * self._hold_point(x, -trailing, plan.R))
        hold_H = plan.R.T @ np.array([x.hold_x, x.hold_y])
        at_rest = (f >= 1.0 and float(np.hypot(*(plan.p_H - hold_H))) < CROSSING_REST_DISTANCE
                   and float(np.hypot(*plan.v_H)) < CROSSING_REST_SPEED)
        if not (at_rest or t - x.t_touchdown >= CROSSING_DOUBLE_SUPPORT):
            return
        beside = self._beside(x[FOOT[swing_foot(trailing)]], -trailing)  # beside the new sole
        travel = max(float(np.linalg.norm(beside - x[FOOT[support_foot(trailing)]][:2])), 1e-3)
        _lift_off(x, -trailing, plan, t)
        x.crossing, x.crossing_ready, x.crossing_block = 3.0, 1.0, 0.0
        x.crossing_rate = self._crossing_rate(cfg.terrain_crossing_static_speed, travel)

    def _end_crossing(self, t: float, x: SteppingState, plan: ControllerPlan) -> None:
        """The double support after a crossing swing ends (``x.crossing`` 2 -> 0) once the
        capture point (the laws' COM, x + x' / zeta along the heading) has passed the new sole's
        centre, or after CROSSING_DOUBLE_SUPPORT (the legs' reach can stop the COM short of it),
        or when the walk has stopped; the oscillation then restarts with the start-up kick,
        mirrored so that the trailing foot lifts first (ours)."""
        trailing = int(x.crossing_block)  # the support side of the crossing: the trailing foot's
        centre_H = plan.R.T @ sole_centre(self.soles, x[FOOT[swing_foot(trailing)]])
        if (not plan.walking or t - x.t_touchdown >= CROSSING_DOUBLE_SUPPORT
                or plan.p_H[0] + plan.v_H[0] / plan.zeta >= centre_H[0]):
            x.crossing = 0.0
            x.kick = -float(trailing)

    def _standing_step_side(self, t: float, x: SteppingState, plan: ControllerPlan, contact: np.ndarray) -> int:
        """The support side (+1 left, -1 right) of a standing recovery step to start now, else 0:
        standing (no walking command, not stopping, ``standing_step_rest`` after the last
        touchdown), the robot's capture point more than ``standing_step_threshold`` from c along
        the heading; the foot on the side the capture point does not lean to swings (the right on
        a tie), if the other sole touches; with the feet apart along the heading (more than
        ``STAGGER``), the one farther from the capture point."""
        cfg = self.config
        if (cfg.standing_step_threshold <= 0 or plan.capture_point is None or plan.walking or x.walking > 0.5
                or x.stopping > 0.5 or (x.t_touchdown > -1.0 and t - x.t_touchdown < cfg.standing_step_rest)):
            return 0
        offset = np.asarray(plan.capture_point, float) - plan.c_H
        if abs(float(offset[0])) <= cfg.standing_step_threshold:
            return 0
        ahead = [(plan.R.T @ sole_centre(self.soles, x[FOOT[i]]))[0] for i in range(2)]
        if abs(ahead[0] - ahead[1]) > STAGGER:
            # The foot behind along the offset swings: left (0) behind -> the right supports (-1).
            behind = 0 if (ahead[0] - ahead[1]) * float(offset[0]) < 0 else 1
            side = -1 if behind == 0 else 1
        else:
            side = 1 if float(offset[1]) >= 0.0 else -1
        return side if _touches(contact, support_foot(side)) else 0

    def _found_height(self, contact: np.ndarray, corners: np.ndarray, foot: int) -> float | None:
        """The sole frame's height from the foot's corners in contact (their mean z less their
        mean offset z in the sole frame) [m]; None when none touches."""
        touching = contact[4 * foot : 4 * foot + 4]
        if not touching.any():
            return None
        zs = corners[4 * foot : 4 * foot + 4, 2][touching]
        return float(zs.mean() - self.soles.corner_offsets[foot][touching, 2].mean())

    def _detected_touchdown(self, x: SteppingState, plan: ControllerPlan, contact: np.ndarray,
                            foot: int) -> np.ndarray | None:
        """An early touchdown (``touchdown: contact``): the swing foot's pose (x, y, z, yaw) where
        it is, at the height found, when enough of its corners touch while it is still planned
        above its landing height, or (``touchdown_unloaded_support``, ours) when any of them
        touches while no corner of the support sole does: the robot stands on the swing foot
        already (on time, at the planned height, as the clock would); else None."""
        cfg = self.config
        if cfg.touchdown != "contact" or x.phase < cfg.touchdown_min_phase or x.swing_depth > 0.0:
            return None
        carried = (cfg.touchdown_unloaded_support and _touches(contact, foot)
                   and not _touches(contact, support_foot(int(x.support))))
        if not carried and contact[4 * foot : 4 * foot + 4].sum() < cfg.touchdown_corners:
            return None
        planned = plan.feet[6 * foot : 6 * foot + 6]
        z_plan = self.landing_z(x)
        on_time = planned[2] - z_plan <= cfg.touchdown_early_margin
        if on_time and not carried:
            return None  # on time: the clock lands it
        # (a carried swing on time: where the clock would store it, only sooner)
        z = z_plan if on_time else self._found_height(contact, plan.corners, foot)
        return np.array([planned[0], planned[1], z, planned[5]])

    def _late_touchdown(self, x: SteppingState, plan: ControllerPlan, contact: np.ndarray, foot: int,
                        target: np.ndarray) -> np.ndarray | None:
        """At phase 1: the landed pose (x, y, z, yaw), at the planned height (on time, or nothing
        found within the search) or, after a search, at the height found; None while a late
        touchdown (``touchdown: contact``, no corner of the swing sole in contact) still
        searches downward, one tick deeper."""
        cfg = self.config
        z = self.landing_z(x)
        if cfg.touchdown == "contact":
            if not _touches(contact, foot):
                if self.terrain is not None and x.swing_depth == 0.0 and x.swing_z > z + TERRAIN_ARRIVAL:
                    return None  # told the terrain: still descending to the plan (rate-limited)
                if x.swing_depth < cfg.touchdown_search_depth:
                    x.swing_depth = min(x.swing_depth + cfg.touchdown_search_speed * self.period,
                                        cfg.touchdown_search_depth)
                    return None
            elif x.swing_depth > 0.0:
                z = self._found_height(contact, plan.corners, foot)
        return np.array([target[0], target[1], z, target[2]])

    def _touch_down(self, t: float, x: SteppingState, plan: ControllerPlan, contact: np.ndarray,
                    support: int, pose: np.ndarray) -> None:
        """End the swing of the foot opposite ``support`` at ``pose`` (x, y, z, yaw)."""
        cfg = self.config
        j = swing_foot(support)
        x.touchdown_dz = pose[2] - self.landing_z(x)
        x.swing_depth = 0.0
        if x.crossing > 2.5:  # a static crossing's trailing foot: the walk resumes (ours)
            x.crossing = x.crossing_block = 0.0
            x.kick = 1.0
        else:
            x.crossing_block = float(support) if x.crossing > 0.5 else 0.0
            x.crossing = 2.0 if x.crossing > 0.5 else 0.0
        x.standing_step = 0.0
        x[FOOT[j]] = pose
        x.swing, x.support, x.steps = 0.0, 0.0, x.steps + 1
        x.phase = 1.0
        _switch_ramp(x, j, plan.weights[j], t)
        x.t_switch = x.t_touchdown = t
        if cfg.reanchor_time > 0:
            reanchoring.start(x, self.soles, support_foot(support), plan.corners, contact)
        R = plan.R
        centre = feet_centre(self.soles, x)
        # Re-centre the lateral centre between the feet; the standing x too if stopped.
        c_H = R.T @ centre
        old_H = R.T @ x[C]
        stop_now = x.stopping > 0.5
        x[C] = R @ np.array([c_H[0] if stop_now else old_H[0], c_H[1]])
        if stop_now:
            x.stopping = 0.0
            x.walking = 0.0


def _touches(contact: np.ndarray, foot: int) -> bool:
    """Whether any of foot's 4 corners (0 left, 1 right) is in contact (8 flags)."""
    return bool(contact[4 * foot : 4 * foot + 4].any())


def _lift_off(x: SteppingState, side: int, plan: ControllerPlan, t: float) -> None:
    """Start the swing of the foot opposite support side ``side`` at time t."""
    j = swing_foot(side)
    x.swing, x.support, x.phase = 1.0, float(side), 0.0
    x.foothold_set = x.foothold_z = 0.0
    foot = x[FOOT[j]]
    x.swing_z = foot[2]  # (the descent's rate limit starts from the lifted foot, not the last swing)
    x[SWING0] = [foot[0], foot[1], foot[3]]
    # The landing target starts where the foot is and moves to the estimate.
    x[TARGET] = [foot[0], foot[1], foot[3]]
    _switch_ramp(x, j, plan.weights[j], t)
    x.t_switch = t


def _switch_ramp(x: SteppingState, foot: int, current_weight: float, t: float) -> None:
    setattr(x, RAMP_WEIGHT[foot], current_weight)
    setattr(x, RAMP_TIME[foot], t)
