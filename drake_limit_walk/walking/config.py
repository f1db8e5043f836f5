"""`WalkingControllerConfig`: the gains and stepping parameters of the walking controller (no Drake)."""

import dataclasses as dc

import numpy as np

# The support regions S the ZMP can be projected into (``support_region``).
SUPPORT_REGIONS = ("corners", "soles")
# How a swing ends (``touchdown``).
TOUCHDOWN_MODES = ("clock", "contact")
# How a told crossing holds the COM (``terrain_crossing_mode``).
CROSSING_MODES = ("dynamic", "static")
# What refz is measured from (``com_height_reference``).
COM_HEIGHT_REFERENCES = ("world", "feet")


@dc.dataclass
class WalkingControllerConfig:
    """Gains and stepping parameters of the walking controller (scenario key ``walking.controller``;
    defaults for a 0.3 m COM robot). Units in each comment; [ours] marks what the paper does not
    have (docs/paper_setting.md lists them)."""

    # Sagittal gains: q_x1 standing, q_x1 walking (0: velocity regulation only), q_x2 [-].
    q_x1_stand: float = 1.0
    q_x1_walk: float = 0.0
    q_x2: float = 1.0
    # Lateral gains q_y1, q_y2 and the morphing sharpness k_r [-].
    q_y1: float = 1.0
    q_y2: float = 1.0
    k_r: float = 1.0
    # Vertical gains q_z1, q_z2 [-].
    q_z1: float = 1.0
    q_z2: float = 1.0
    # Saturation of the vertical law's height error [m] (ours; 0: off, the law as is; the paper
    # preset sets 0). Below reach (refz 0.20, the legs hold the COM at 0.226-0.230 m) the law
    # kept asking f_z = 0.82-0.88 mg, so the model's zeta^2 = f_z / (m z) was 12-18 % low and the
    # horizontal ZMP saturated: backward 0.1 m/s and turning while walking fell (crouched sweep:
    # 6 of 24 commands walked). Saturated at 1 cm (f_z >= 0.95 mg at refz 0.20) all 24 walk,
    # the COM still at its lowest (0.222 m). Within 1 cm of refz (e.g. 0.292 m under 0.30) the
    # law is unchanged.
    max_height_error: float = 0.01
    # What the referential COM height refz is measured from [ours: "feet"; the paper preset:
    # "world"]: "world", z = 0 (the paper's flat floor); "feet", the mean height of the two
    # stored feet (where the last touchdowns found the ground), so walking down a step lowers
    # the COM with it and up a step raises it. On the flat floor the two are the same to the
    # bit (the stored feet are at z = 0).
    com_height_reference: str = "feet"
    # The support region S the ZMP is projected into [ours: "soles"; the paper preset: "corners"]:
    # "corners", the convex hull of the sole corners in contact (the reading of eq. 5 that the
    # paper's section 4 supports: a tilted foot "yields an irregular support region"); "soles",
    # of every corner of each sole that has a corner in contact, so a sole touching on its toes
    # or one edge (a landing on a robot tilted by a push, a sole rolled onto its toes) counts
    # whole. With "corners" such a landing makes S the toe line in front of the COM, and the plan
    # drives the COM backward off it (measured: walk_forward at refz 0.30, 0.1 s pushes of
    # 6-12 N, 11 of 48 recovered with "corners", 43 with "soles"; on the built-in walks the two
    # are the same to the bit but for walk_sideward, 0.84 of the command either way;
    # docs/balance.md).
    support_region: str = "soles"
    # Lateral distance between the sole centres while walking [m] (the model's 0.084).
    foot_distance: float = 0.084
    # Swing apex height of all four corners [m].
    step_height: float = 0.015
    # Smallest lateral distance between the sole centres at landing, heading frame [m] (ours):
    # 0.080 = the soles' 0.076 m collision width (corner spheres at +-0.036 m, radius 2 mm) plus
    # 4 mm. Without it a sideward walk lands the trailing foot vy x (step time) closer than
    # foot_distance, through the other foot (measured: 15 mm interpenetration at vy 0.05).
    min_foot_separation: float = 0.080
    # Sideward stance [ours]: while vy != 0 the soles land min_foot_separation + gain |vy| T
    # apart around c (T = pi / omega, the nominal step time) [-]. The trailing foot lands
    # min_foot_separation away without the clip below when gain >= 1 + the leading/trailing step
    # time difference over T (measured 0.46 / 0.64 s at vy 0.05: gain >= 1.33).
    sideward_width_gain: float = 1.5
    # Sideward oscillation width [ours; the paper preset: False]: the lateral oscillator's limit
    # cycle (`com_zmp.lateral_zmp`, its ZMP swinging between the feet, y_ref +- d/2) takes d of
    # the stance walked (`input_design.stance_width`), so that its ZMP still crosses the inner
    # edges of the widened sideward stance; False: d = foot_distance, as the paper's oscillator.
    # The same at vy = 0. Measured on JVRC-1 (docs/robots.md), whose soles are narrow for its
    # stance: with d = foot_distance at vy 0.087 m/s the ZMP reached the inner edges of its
    # 0.30 m stance only as the COM drifted (double supports of 0.5-1 s, 2.65x the command).
    sideward_oscillation_width: bool = True
    # Sideward landing lead [ours]: the swing lands vy T / 2 ahead of where c will be (see
    # `_landing_target`); False: at c + vy t_rem only.
    sideward_landing_lead: bool = True
    # Yaw-aware separation [ours]: the landing keeps min_foot_separation plus half the sole's
    # length x |sin(yaw difference)| from the support sole; False: min_foot_separation only.
    yaw_aware_separation: bool = True
    # Longest step from the support foot, along the heading [m] (a sanity cap).
    max_step_length: float = 0.10
    # Foot-task weight factor of a swinging foot (stance = 1) [-].
    swing_foot_weight: float = 0.3
    # Raised-cosine ramp of the foot weights at lift-off and touchdown (False: switch at once).
    contact_ramp: bool = True
    # Ramp duration [s].
    contact_ramp_duration: float = 0.08
    # Lateral ZMP offset of the first walking tick, starting the oscillation [m].
    start_kick: float = 2e-3
    # Shortest swing and shortest double support [s] (debounce). The swing phase never runs
    # faster than 1 / min_swing_time, and only forward.
    min_swing_time: float = 0.15
    min_double_support_time: float = 0.02
    # Fastest change of the landing target during a swing [m/s] (the capture point moves with
    # the COM state; this keeps the swing foot's path smooth).
    max_target_speed: float = 0.5
    # Fastest change of the landing target's yaw during a swing [rad/s] (ours). The yaw had the
    # 0.5 limit of max_target_speed before; at 0.3 rad/s the feet then landed 0.3 rad behind the
    # heading, the lag grew with each step and the IK jumped to a crouched posture at 2.5 s
    # (kinematic robot, measured).
    max_target_yaw_speed: float = 2.0
    # A foot target that jumps (ours, for the abrupt-change scenarios): swings that lift off at
    # or after landing_height_time [s] land at z = landing_height [m] instead of 0. On the flat
    # floor of the physics robot, -h is a floor h higher than planned (the foot meets it early
    # and the target stays h below it), +h a floor h lower (the foot stops h above it).
    landing_height: float = 0.0
    landing_height_time: float = 0.0
    # The swing's horizontal lead [ours; 0: the horizontal and the vertical profiles both end at
    # phase 1]: the foot's horizontal motion completes at phase 1 - lead, the last part of the
    # descent is vertical, so an early touchdown lands where the step was aimed [-, in [0, 0.5)].
    swing_horizontal_lead: float = 0.0
    # The horizontal lead of a swing after an early touchdown [ours, 0: none]: when the last
    # touchdown found the ground more than touchdown_early_margin above its plan, the next swing
    # ends its horizontal motion this early (as swing_horizontal_lead), so that a plan that
    # keeps aiming below the ground lands where it aims [-, in [0, 0.5)].
    early_touchdown_lead: float = 0.1
    # The horizontal lead of every swing when the controller is told the terrain (ours; the
    # terrain's ``known: true`` only): the sole passes an edge earlier, so that its descent after
    # the edge is slower [-, in [0, 0.5)].
    terrain_swing_lead: float = 0.3
    # The fastest descent of a swing when the controller is told the terrain [m/s] (ours).
    terrain_descent_speed: float = 0.15
    # Told the terrain, the crossing (ours; docs/terrain.md): a swing whose foothold lies more
    # than terrain_crossing_shift [m] beyond the capture point's landing along the heading, a
    # step longer than max_step_length (the step over an edge), swings on its own clock, its
    # foot at terrain_crossing_speed [m/s] on average, while the lateral law holds the COM over
    # the support sole; the double support after it lasts until the capture point is over the
    # new sole (`Stepping._start_crossing`, `_end_crossing`). False: the oscillation times it,
    # as every other swing.
    terrain_crossing: bool = True
    terrain_crossing_shift: float = 0.02
    terrain_crossing_speed: float = 0.25
    # How a told crossing holds the COM (ours; docs/terrain.md, "The static crossing"; static
    # walks 26 of the told step map's 28 runs at 20 s, dynamic 9, none at refz 0.30):
    # "dynamic": the lateral law holds it over the support sole while the sagittal walk goes on;
    # the double support after the swing lasts until the capture point is over the new sole.
    # "static": the laws bring it to rest over the support sole (both axes) and lower it to
    # where the straight legs reach the step (`walking.legs.crossing_com_height`, less twice
    # terrain_crossing_margin [m]), and the swing travels only once the COM is within
    # terrain_crossing_margin of that height (or has stopped descending); after it the COM goes
    # to rest over the new sole and the trailing foot is set beside it in the same way (its own
    # clock, the COM held low), then the walk resumes. Its two swings move their foot at
    # terrain_crossing_static_speed [m/s] on average (the told step down at refz 0.30 walks at
    # 0.1-0.2, falls at 0.25; the three told built-ins walk with the margin at 2.5, 5 and 7.5 mm:
    # docs/terrain.md).
    terrain_crossing_mode: str = "static"
    terrain_crossing_margin: float = 0.005
    terrain_crossing_static_speed: float = 0.15
    # Told the terrain, the steepest ground a foothold may be on [rad] (ours): a sole whose ground
    # spans more than the level tolerance is still a foothold when that ground is one plane
    # (within FOOTHOLD_PLANE_RESIDUAL) tilted at most this much; the sole lands level on its
    # highest point. 0: level footholds only (a 3 deg ramp then has none).
    terrain_max_foothold_tilt: float = 0.0873
    # Touchdown detection [ours; the paper preset: "clock"]. "clock": the swing ends when its
    # phase reaches 1 and the foot is stored where it was planned. "contact": an early contact
    # (phase >= touchdown_min_phase, at least touchdown_corners of the swing sole's corners in
    # contact while the planned foot is still more than touchdown_early_margin above its landing
    # height) ends the swing where it is; a swing that reaches phase 1 with no corner in contact
    # goes on downward at touchdown_search_speed, up to touchdown_search_depth below the plan,
    # until a corner touches (none: it lands as planned). Early or late, the foot is stored at
    # the height its corners found; on time, as planned, so on the flat floor the two modes are
    # the same (measured: the built-in walks identical to the bit). 3 corners, not 2: a robot
    # tilted by a push grazes the floor with the swing sole's edge, and ending that swing early
    # topples it (walk_forward at refz 0.30, 8 N x 0.1 s to the left at 4.2 s: recovered with 3,
    # falls with 2); a sole meeting a higher floor flat touches with all 4.
    touchdown: str = "contact"
    touchdown_min_phase: float = 0.5  # [-]
    touchdown_corners: int = 3  # of the sole's 4
    touchdown_early_margin: float = 0.003  # [m]
    touchdown_search_depth: float = 0.03  # [m]
    touchdown_search_speed: float = 0.1  # [m/s]
    # Touchdown on a swing that carries the robot [ours, "contact" only]: a swing foot that
    # touches (any corner, phase >= touchdown_min_phase) while no corner of the support sole does
    # lands now, where it is: on time (planned within touchdown_early_margin of its landing
    # height) at the planned height, as the clock would, else at the height found (docs/robots.md,
    # "Terrain on JVRC-1": its swing at phase 0.98 carried it on two toe corners while the clock
    # waited; stored at the toes' height, the untold 3 deg ramp of walk_slope fell at 6.18 s).
    touchdown_unloaded_support: bool = True
    # Re-anchoring to the measured feet [ours; 0: off, the paper preset]: at every touchdown the
    # rigid motion that takes the support foot's stored pose (where the IK holds it) to its
    # measured one (from the sole corners) is applied to the stored feet, the swing, c and the
    # heading, as a first-order approach with this time constant [s] (module docstring).
    reanchor_time: float = 0.5
    # Recovery step [ours; the lateral gain 0.75 by default, 0 in the paper preset]: a swing's
    # landing target moves by these gains x the offset of the robot's measured capture point
    # from the one of the COM the laws read (`walking.balance.capture_point_offset`, heading
    # frame) beyond the dead band, along the heading and across it, before the landing's bounds
    # (max_step_length and min_foot_separation from the support foot). The measured state comes
    # from the balance block (`walking.balance`, added for it in physics; its gains serve both);
    # on the kinematic robot there is none, and with ``actual_com: measured`` the laws read it
    # already: no offset either way. Measured (docs/balance.md, the table
    # `pushes_recovery`): with it every 1 N s push is recovered in every direction and phase at
    # refz 0.30 and 0.25, where without it two cells held 0.8 N s; a sagittal gain moved cells
    # both ways and is left at 0.
    recovery_step_sagittal_gain: float = 0.0
    recovery_step_lateral_gain: float = 0.75
    # The offset's dead band, per axis [m] (ours): the gains act on what exceeds it, so the
    # gait's own deviation (the measured capture point within 7.5 mm of the IK COM's on an
    # undisturbed walk_forward at refz 0.30) moves no landing, and a push's (3-5 cm) does.
    # Without it the built-in walks kept their tracking but lost stretched knees (walk_forward
    # 0.74 -> 0.62 of stance ticks, start_walk_stop 0.72 -> 0.47); with it, every built-in that
    # walks or stands is the same to the bit.
    recovery_step_deadband: float = 0.01
    # Standing recovery step [ours; 0: off, the paper preset]: standing (no walking command, no
    # swing), when the robot's capture point (of the balance block's COM) is more than this from
    # c, the standing reference, along the heading [m], the foot on the side it does not lean
    # to lifts at once (its own timing, not the lateral oscillator's) and lands at the capture
    # point predicted for its touchdown (`Stepping.landing_target`); the robot then stands on
    # the feet where they landed. Why 4 cm: stand_limit pushed forward for 0.1 s, the offset
    # peaked at 3.4 cm for 1.5 N s, which the ankles held, and passed 5 cm within 0.1 s for
    # 2 N s, which fell (docs/balance.md). From c, not from the IK COM's capture point: the IK's
    # velocity jumps at its reach (jvrc1_stand_limit, conventional: 2.5 mm in one tick) tripped
    # that one. Lateral offsets take no standing step: the foot that could catch them is the
    # loaded one.
    standing_step_threshold: float = 0.04
    # The standing step's swing time [s] (ours): its phase runs on this clock.
    standing_step_time: float = 0.25
    # No standing step within this time of the last touchdown [s] (ours): the balance block's
    # slow part (time constant 0.5 s) takes up the offset the robot holds after a step, and its
    # return then reads as an offset the other way (measured: a second step, backward, that
    # toppled the robot after a 2 N s forward push).
    standing_step_rest: float = 1.0

    def recovery_step_on(self) -> bool:
        """Whether the recovery step acts, walking (either gain above 0) or standing."""
        return (self.recovery_step_sagittal_gain > 0 or self.recovery_step_lateral_gain > 0
                or self.standing_step_threshold > 0)

    def validate(self) -> None:
        for f in dc.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, (bool, str)):
                continue
            if not np.isfinite(v):
                raise ValueError(f"controller.{f.name}={v!r} must be finite")
        for name in ("q_x2", "q_y1", "q_y2", "q_z1", "q_z2", "foot_distance", "max_step_length",
                     "contact_ramp_duration", "max_target_speed", "terrain_descent_speed",
                     "terrain_crossing_speed", "terrain_crossing_static_speed",
                     "max_target_yaw_speed", "standing_step_time"):
            if not getattr(self, name) > 0:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be positive")
        for name in ("q_x1_stand", "q_x1_walk", "k_r", "step_height", "start_kick", "sideward_width_gain",
                     "min_foot_separation",
                     "max_height_error", "reanchor_time",
                     "recovery_step_sagittal_gain", "recovery_step_lateral_gain", "recovery_step_deadband",
                     "standing_step_threshold", "standing_step_rest", "terrain_max_foothold_tilt",
                     "terrain_crossing_shift", "terrain_crossing_margin",
                     "min_swing_time", "min_double_support_time"):
            if getattr(self, name) < 0:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be >= 0")
        if self.support_region not in SUPPORT_REGIONS:
            raise ValueError(f"controller.support_region={self.support_region!r} must be one of "
                             f"{', '.join(SUPPORT_REGIONS)}")
        if self.com_height_reference not in COM_HEIGHT_REFERENCES:
            raise ValueError(f"controller.com_height_reference={self.com_height_reference!r} must be one of "
                             f"{', '.join(COM_HEIGHT_REFERENCES)}")
        if self.terrain_crossing_mode not in CROSSING_MODES:
            raise ValueError(f"controller.terrain_crossing_mode={self.terrain_crossing_mode!r} must be one of "
                             f"{', '.join(CROSSING_MODES)}")
        if self.touchdown not in TOUCHDOWN_MODES:
            raise ValueError(f"controller.touchdown={self.touchdown!r} must be one of {', '.join(TOUCHDOWN_MODES)}")
        for name in ("swing_horizontal_lead", "early_touchdown_lead", "terrain_swing_lead"):
            if not 0 <= getattr(self, name) < 0.5:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be in [0, 0.5)")
        if not 0 <= self.touchdown_min_phase <= 1:
            raise ValueError(f"controller.touchdown_min_phase={self.touchdown_min_phase!r} must be in [0, 1]")
        if self.touchdown_corners not in (1, 2, 3, 4):
            raise ValueError(f"controller.touchdown_corners={self.touchdown_corners!r} must be 1, 2, 3 or 4")
        for name in ("touchdown_early_margin", "touchdown_search_depth", "touchdown_search_speed"):
            if getattr(self, name) < 0:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be >= 0 [m, m/s]")
        if not 0 <= self.swing_foot_weight <= 1:
            raise ValueError(f"controller.swing_foot_weight={self.swing_foot_weight!r} must be in [0, 1]")
