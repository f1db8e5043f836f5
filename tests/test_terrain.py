"""Terrain (ours): from YAML into the plant, its heights, bad specs at the edge, the contact
flags from the corners' forces, and the stepping's ground laws (refz over the feet, landings at
the stance foot's height, level footholds on a known terrain)."""

import math

import numpy as np
import pytest
from pydrake.geometry import Box, Role
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.experiments.cli import main
from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario
from drake_limit_walk.robot.plant import AddRobotPlant, foot_outlines
from drake_limit_walk.robot.terrain import (
    RoughFloor,
    TerrainBox,
    TerrainConfig,
    TerrainMap,
    box_top,
    rough_board_heights,
)
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import design
from drake_limit_walk.walking.soles import SoleGeometry
from drake_limit_walk.walking.state import SteppingState
from drake_limit_walk.walking.stepping import FOOTHOLD_OUTLINE_MARGIN, FOOTHOLD_TOLERANCE, Stepping


def _world_boxes(scenario):
    """(name, top height, centre, size) of every collision box on the world body of the plant."""
    builder = DiagramBuilder()
    handles = AddRobotPlant(builder, scenario.robot, terrain=scenario.terrain)
    inspector = handles.scene_graph.model_inspector()
    out = []
    for gid in handles.plant.GetCollisionGeometriesForBody(handles.plant.world_body()):
        shape = inspector.GetShape(gid)
        assert isinstance(shape, Box)
        X = inspector.GetPoseInFrame(gid)
        top = X.translation()[2] + 0.5 * shape.height()  # (flat boxes: no rotation)
        out.append((inspector.GetName(gid), top, X.translation(), (shape.width(), shape.depth(), shape.height())))
    visual = [gid for gid in inspector.GetGeometries(inspector.world_frame_id(), Role.kIllustration)]
    return out, len(visual)


def test_stairs_from_yaml_into_the_plant():
    """walk_stairs_down: the ground 4.5 cm down and three boxes (platform at 0, steps at -1.5 and
    -3 cm) become four collision and four illustration boxes; each top is the YAML's to 1e-12 m,
    and the height map agrees under each."""
    scenario = load_scenario("walk_stairs_down")
    boxes, n_visual = _world_boxes(scenario)
    tops = {name.split("::")[-1]: top for name, top, _, _ in boxes}
    assert set(tops) == {"ground", "terrain_box_0", "terrain_box_1", "terrain_box_2"}
    assert n_visual == 4
    expected = {"ground": -0.045, "terrain_box_0": 0.0, "terrain_box_1": -0.015, "terrain_box_2": -0.03}
    for name, z in expected.items():
        assert tops[name] == pytest.approx(z, abs=1e-12)
    heights = TerrainMap(scenario.terrain)
    for x, z in ((0.0, 0.0), (0.34, 0.0), (0.40, -0.015), (0.55, -0.03), (0.70, -0.045)):
        assert heights.height_at(x, 0.0) == pytest.approx(z, abs=1e-12)


def test_flat_floor_is_one_ground_box():
    boxes, n_visual = _world_boxes(load_scenario("walk_forward"))
    assert [(n.split("::")[-1], t) for n, t, _, _ in boxes] == [("ground", 0.0)] and n_visual == 1


def test_rough_floor_is_seeded_and_cut_into_the_ground():
    """walk_rough: 20 x 6 boards of 10 cm, their tops the seed's draw in +/-1 cm (the same draw
    twice, another for seed 1), and four ground strips around them: 124 boxes in the plant."""
    scenario = load_scenario("walk_rough")
    r = scenario.terrain.rough
    heights = rough_board_heights(r)
    assert heights.shape == (20, 6)
    assert np.array_equal(heights, rough_board_heights(r))
    assert not np.array_equal(heights, rough_board_heights(RoughFloor(**{**vars(r), "seed": 1})))
    assert np.abs(heights).max() <= r.height_range and np.ptp(heights) > r.height_range  # spread over both signs
    boxes, n_visual = _world_boxes(scenario)
    assert len(boxes) == 124 and n_visual == 124
    tops = {n.split("::")[-1]: t for n, t, _, _ in boxes}
    assert tops["rough_board_3_2"] == pytest.approx(heights[3, 2], abs=1e-12)
    assert all(tops[f"ground_{s}"] == 0.0 for s in ("back", "front", "left", "right"))
    # The board under (x, y) is the map's height there; the start stays on the floor.
    m = TerrainMap(scenario.terrain)
    assert m.height_at(0.15 + 0.35, -0.3 + 0.25) == pytest.approx(heights[3, 2], abs=1e-12)
    assert m.height_at(0.0, 0.0) == 0.0


def test_a_slope_box_rises_at_its_pitch():
    """walk_slope's first ramp: pitch -0.05236 rad (3 deg), so the top face rises tan(3 deg) per
    metre from z = 0 at x = 0.3 m (to 0.1 mm: the box is placed to 4 decimals)."""
    m = TerrainMap(load_scenario("walk_slope").terrain)
    for x in (0.35, 0.45, 0.55):
        assert m.height_at(x, 0.0) == pytest.approx((x - 0.3) * math.tan(0.05236), abs=1e-4)
    assert m.height_at(0.7, 0.2) == pytest.approx(0.0157, abs=1e-4)  # the landing


@pytest.mark.parametrize("override,message", [
    ("terrain.boxes=[{size: [0.2, -0.1, 0.02]}]", "terrain.boxes[0].size=[0.2, -0.1, 0.02] must be positive"),
    ("terrain.boxes=[{centre: [0.4, 0.0]}]", "terrain.boxes[0].centre=[0.4, 0.0] must be 3 finite numbers"),
    ("terrain.boxes=[{pitch: 0.5}]", "terrain.boxes[0].pitch=0.5 must be within +/-0.349 rad"),
    ("terrain.boxes=[{centre: [0.05, 0.0, 0.01]}]", "the ground under the robot's start"),
    ("terrain.boxes=[{height: 0.02}]", "unknown key 'terrain.boxes[0].height'"),
    ("terrain.rough.board_size=0.01", "terrain.rough.board_size=0.01 must be 0 (none) or in [0.02, 0.5] m"),
    ("terrain.rough={board_size: 0.02, length: 9.0, width: 9.0}", "at most 2000"),
    ("terrain.ground_z=0.1", "terrain.ground_z=0.1 must be in [-0.2, 0] m"),
])
def test_bad_terrain_exits_2_with_one_line(override, message, capsys):
    with pytest.raises(SystemExit) as info:
        raise SystemExit(main(["run", "walk_step_up", "--set", override]))
    assert info.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_terrain_needs_force_sensing_and_the_physics_robot():
    with pytest.raises(ScenarioError, match="terrain needs robot.contact_sensing=force"):
        load_scenario("walk_step_up", ["robot.contact_sensing=height"])
    with pytest.raises(ScenarioError, match="the ideal robot .* has no contact"):
        load_scenario("walk_step_up", ["walking.robot=ideal"])
    with pytest.raises(ScenarioError, match="contact_sensing='force' needs contact forces"):
        load_scenario("walk_forward", ["walking.robot=ideal", "robot.contact_sensing=force"])


# --- The stepping's ground laws (Drake-free) ---------------------------------------------------

SOLES = SoleGeometry.from_corner_offsets([np.array([[0.0564, s * 0.036, 0.0] for s in (1, -1)]
                                                   + [[-0.0426, s * 0.036, 0.0] for s in (1, -1)])] * 2)


def _swinging(support: int, left_z: float, right_z: float, target_x: float) -> SteppingState:
    x = SteppingState.Zero()
    x.left_y, x.right_y = 0.042, -0.042
    x.left_z, x.right_z = left_z, right_z
    x.support, x.swing, x.t_switch = float(support), 1.0, 1.0
    x.target_x, x.target_y = target_x, -0.042 if support == 1 else 0.042
    return x


def test_a_landing_is_planned_at_the_stance_foot_height():
    """Not told the terrain, the swing lands where the support foot stands: 2 cm down after a
    step down (the right foot swings from -0.02 while the left stands at -0.02); the flat floor
    is z = 0 to the bit."""
    stepping = Stepping(WalkingControllerConfig(), 0.005, SOLES)
    assert stepping.landing_z(_swinging(+1, -0.02, 0.0, 0.1)) == -0.02
    assert stepping.landing_z(_swinging(-1, 0.0, -0.02, 0.1)) == -0.02
    assert stepping.landing_z(_swinging(+1, 0.0, 0.0, 0.1)) == 0.0


def test_refz_is_measured_over_the_stored_feet():
    """com_height_reference "feet": with both feet stored 2 cm down, the vertical law asks the
    force it asks over z = 0 with refz 2 cm lower (exactly); "world" ignores the feet."""
    x = _swinging(0, -0.02, -0.02, 0.0)
    x.swing = 0.0
    corners = np.array([[px, py, -0.02] for py in (0.078, 0.006, -0.006, -0.078) for px in (0.0564, -0.0426)])
    contact = np.ones(8)
    p, v = np.array([0.0, 0.0, 0.27]), np.zeros(3)
    # (The height error unsaturated, so that the force grows with it.)
    feet = design(WalkingControllerConfig(max_height_error=0), 5.5, 9.81, x[:], np.array([0, 0, 0, 0.30]),
                  p, v, corners, contact)
    world = design(WalkingControllerConfig(com_height_reference="world", max_height_error=0), 5.5, 9.81, x[:],
                   np.array([0, 0, 0, 0.28]), p, v, corners, contact)
    assert feet.fz == pytest.approx(world.fz, rel=1e-12)
    also_world = design(WalkingControllerConfig(com_height_reference="world", max_height_error=0), 5.5, 9.81,
                        x[:], np.array([0, 0, 0, 0.30]), p, v, corners, contact)
    assert also_world.fz > feet.fz  # (0.30 over z = 0 is 2 cm higher than 0.30 over the feet)


def _step_down_terrain() -> TerrainMap:
    return TerrainMap(TerrainConfig(ground_z=-0.02, boxes=[
        load_scenario("walk_step_down").terrain.boxes[0]]))  # the platform ends at x = 0.35


def test_a_known_edge_moves_the_landing_to_a_level_foothold():
    """Told the terrain, a landing target whose sole would straddle the platform's edge at
    x = 0.35 moves forward (away from the support foot) to the first level foothold: the heel's
    margin past the edge, so its corners differ by at most FOOTHOLD_TOLERANCE, and it is planned
    at the lower floor."""
    terrain = _step_down_terrain()
    stepping = Stepping(WalkingControllerConfig(), 0.005, SOLES, terrain)
    origin = np.array([0.34, -0.042])
    heights = stepping._ground_under(1, [origin], [0.0])[0][0]
    assert max(heights) - min(heights) == pytest.approx(0.02)  # straddles
    moved, level = stepping._level_foothold(1, origin, 0.0, 0.0, np.array([0.29, 0.042]))
    heights = stepping._ground_under(1, [moved], [0.0])[0][0]
    assert max(heights) - min(heights) <= FOOTHOLD_TOLERANCE and level == pytest.approx(-0.02)
    assert moved[0] > 0.35 + 0.0426 and moved[0] - origin[0] <= 0.10 and moved[1] == origin[1]
    x = _swinging(+1, 0.0, 0.0, moved[0])
    assert stepping.landing_z(x) == pytest.approx(-0.02)
    # Unknown, the same target is planned at the support foot's height.
    assert Stepping(WalkingControllerConfig(), 0.005, SOLES).landing_z(x) == 0.0


def test_a_known_step_up_swing_rises_before_its_apex():
    """Told the terrain, a swing up a 2 cm step is at the step's height plus the swing height by
    mid-swing, and earlier if its sole reaches the step before (the toes clear the edge whatever
    its place: here, from x = 0 with the told swing's horizontal lead, by phase 0.25), then
    descends step_height only."""
    terrain = TerrainMap(TerrainConfig(boxes=[load_scenario("walk_step_up").terrain.boxes[0]]))
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, 0.005, SOLES, terrain)
    x = _swinging(+1, 0.0, 0.0, 0.40)  # lands on the step (x >= 0.35)
    zs = {}
    for phase in (0.25, 0.5, 0.75, 1.0):
        x.phase = phase
        zs[phase] = stepping.targets(1.2, x[:]).feet[6 + 2]
    assert zs[0.5] == pytest.approx(0.02 + cfg.step_height)
    assert zs[0.25] > 0.02  # already over the step's height
    assert zs[0.75] == pytest.approx(0.02 + 0.5 * cfg.step_height)
    assert zs[1.0] == pytest.approx(0.02)


def test_a_known_step_down_swing_keeps_clear_of_the_edge():
    """Told the terrain, a swing from the platform (x = 0.29 m) to the lower floor (x = 0.40 m,
    2 cm down) stays above the platform while any of its sole is over it: at phase 0.5 (the
    horizontal motion led by terrain_swing_lead, the sole over the edge) the planned sole is
    above the platform; at touchdown (the descent done) it is at the lower floor."""
    terrain = _step_down_terrain()
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, 0.005, SOLES, terrain)
    x = _swinging(+1, 0.0, 0.0, 0.40)
    x.swing0_x, x.swing0_y = 0.29, -0.042
    x.phase = 0.5
    feet = stepping.targets(1.2, x[:]).feet
    sole_x = feet[6]
    assert sole_x - 0.0426 - 0.003 < 0.35 < sole_x  # the heel (and its margin) still over the platform
    assert feet[8] >= 0.0
    without = Stepping(cfg, 0.005, SOLES)  # (the same swing, not told: planned to its stance height)
    assert without.targets(1.2, x[:]).feet[8] == pytest.approx(cfg.step_height)
    x.phase, x.swing_z = 1.0, -0.02  # (the last tick's height: the descent done)
    assert stepping.targets(1.2, x[:]).feet[8] == pytest.approx(-0.02)


def test_the_replay_draws_the_terrain():
    """The replay's Meshcat scene has each terrain box (the stairs' three) and the ground."""
    from drake_limit_walk.experiments.replay import make_replay_html
    from drake_limit_walk.experiments.runner import make_meshcat
    from drake_limit_walk.ik.posture import SolveStandingPosture
    from drake_limit_walk.robot.plant import MakeRobotPlant

    scenario = load_scenario("walk_stairs_down")
    q0 = SolveStandingPosture(MakeRobotPlant(scenario.robot), scenario.initial_com_height)
    meshcat = make_meshcat()
    html = make_replay_html(scenario.robot, np.array([0.0, 0.1]), np.vstack([q0, q0]), fps=10,
                            meshcat=meshcat, terrain=scenario.terrain)
    assert html.startswith("<!DOCTYPE html>") or "<html" in html[:200]
    for name in ("ground", "terrain_box_0", "terrain_box_1", "terrain_box_2"):
        assert meshcat.HasPath(f"/drake/visualizer/{name}_visual"), name
    assert not meshcat.HasPath("/drake/visualizer/terrain_box_3_visual")


# A sole 0.10 m long whose ankle box (10.7 mm above the sole, as mighty's) reaches 1.4 cm behind
# its heel corners: the box's 8 vertices in the sole frame.
BOX = np.array([[bx, by, bz] for bx in (-0.054, 0.06) for by in (-0.037, 0.037) for bz in (0.0107, 0.0757)])
SOLES_WITH_BOX = SoleGeometry.from_corner_offsets([SOLES.corner_offsets[0], SOLES.corner_offsets[1]],
                                                  [BOX, BOX])


def test_mightys_foot_outline_is_its_ankle_box_and_shank_from_the_model():
    """The told-terrain footholds read each leg's collision boxes in its sole frame: mighty's
    ankle box spans x -0.058..0.058 m (the heel corners are at -0.0426: it reaches 1.5 cm
    behind them) with its bottom 10.7 mm above the sole; the shank box is higher (3.9 cm)."""
    left, right = foot_outlines()
    for outline in (left, right):
        assert outline.shape == (16, 3)  # two boxes, 8 vertices each
        assert outline[:, 0].min() == pytest.approx(-0.058, abs=1e-4)
        assert outline[:, 0].max() == pytest.approx(0.058, abs=1e-4)
        assert sorted(set(np.round(outline[:, 2], 4)))[:2] == [pytest.approx(0.0107, abs=2e-4),
                                                               pytest.approx(0.0387, abs=2e-4)]


def test_a_foothold_keeps_the_ankle_box_off_the_platform():
    """Past a 2 cm step down, a sole whose corners (with their 3 mm margin) clear the edge still
    has its box over the platform until the box's back vertex (with its margin) is past the
    edge: no foothold there; 1 cm further on, a foothold at the lower floor. Without the box
    (the corners only), the nearer sole is a foothold too."""
    terrain = _step_down_terrain()
    with_box = Stepping(WalkingControllerConfig(), 0.005, SOLES_WITH_BOX, terrain)
    corners_only = Stepping(WalkingControllerConfig(), 0.005, SOLES, terrain)
    near = np.array([0.35 + 0.0426 + 0.005, -0.042])  # heel corner 5 mm past the edge
    assert corners_only.foothold_height(1, near, 0.0) == pytest.approx(-0.02)
    assert with_box.foothold_height(1, near, 0.0) is None
    far = np.array([0.35 + 0.054 + FOOTHOLD_OUTLINE_MARGIN + 0.005, -0.042])
    assert with_box.foothold_height(1, far, 0.0) == pytest.approx(-0.02)


def test_a_ramp_is_a_foothold_up_to_the_largest_tilt_and_a_straddled_edge_is_not():
    """Told walk_slope's 3 deg ramp (up from x = 0.3 m): a sole on it spans 5.5 mm (its 0.105 m
    with the margins), more than FOOTHOLD_TOLERANCE, so with level footholds only
    (terrain_max_foothold_tilt 0) it is no foothold; by default (5 deg) it is one, level at the
    highest ground under it, the toe's margin: 0.0564 + 0.003 m past the origin, up the ramp.
    A 5 mm step straddled is no foothold at any tilt (its ground is no plane), nor a 7 deg ramp
    at the default."""
    config = load_scenario("walk_slope").terrain
    pitch = -config.boxes[0].pitch  # 0.05236 rad, 3 deg
    terrain = TerrainMap(config)
    origin = np.array([0.425, -0.042])
    level_only = Stepping(WalkingControllerConfig(terrain_max_foothold_tilt=0.0), 0.005, SOLES_WITH_BOX, terrain)
    sloped = Stepping(WalkingControllerConfig(), 0.005, SOLES_WITH_BOX, terrain)
    assert level_only.foothold_height(1, origin, 0.0) is None
    tilt, _ = sloped.foothold_slope(1, origin, 0.0)
    assert tilt == pytest.approx(pitch, abs=1e-9)  # a plane to rounding
    toe_x = origin[0] + 0.0564 + 0.003
    # (the ramp's top passes through z = 0 at x = 0.3 m, 1e-4 m of its box's centring)
    assert sloped.foothold_height(1, origin, 0.0) == pytest.approx(math.tan(pitch) * (toe_x - 0.3),
                                                                    abs=2e-4)
    step = TerrainMap(TerrainConfig(boxes=[TerrainBox(centre=[0.6, 0.0, 0.0025], size=[0.4, 1.0, 0.005])]))
    straddling = Stepping(WalkingControllerConfig(terrain_max_foothold_tilt=0.5), 0.005, SOLES, step)
    assert straddling.foothold_slope(1, np.array([0.40, -0.042]), 0.0) is None  # the edge at x = 0.4
    assert straddling.foothold_height(1, np.array([0.40, -0.042]), 0.0) is None
    assert straddling.foothold_height(1, np.array([0.50, -0.042]), 0.0) == pytest.approx(0.005)
    steep = TerrainMap(TerrainConfig(boxes=[TerrainBox(centre=[0.5, 0.0, 0.0], size=[0.4, 1.0, 0.02],
                                                       pitch=-math.radians(7.0))]))
    on_steep = np.array([0.5, -0.042])
    assert Stepping(WalkingControllerConfig(), 0.005, SOLES, steep).foothold_height(1, on_steep, 0.0) is None
    assert Stepping(WalkingControllerConfig(terrain_max_foothold_tilt=math.radians(8.0)), 0.005, SOLES,
                    steep).foothold_height(1, on_steep, 0.0) is not None


def test_a_committed_level_keeps_the_landing_on_it_and_an_edge_ahead_pulls_a_level_landing_to_it():
    """Told a step down at x = 0.35: a landing estimate on the platform 3 cm before the toe would
    reach the edge is moved to the last foothold before the edge (FOOTHOLD_SNAP 4 cm), so that
    the step over the edge is only as long as the foot; an estimate straddling the edge, on the
    committed platform level, goes back onto the platform, and uncommitted it goes past the
    edge (the foothold behind would be a step shorter than FOOTHOLD_MIN_STEP)."""
    terrain = _step_down_terrain()
    stepping = Stepping(WalkingControllerConfig(), 0.005, SOLES_WITH_BOX, terrain)
    support = np.array([0.25, 0.042])
    level_estimate = np.array([0.26, -0.042])  # toe at 0.32 (+ margins): 3 cm before the edge
    snapped, z = stepping._level_foothold(1, level_estimate, 0.0, 0.0, support)
    assert z == pytest.approx(0.0) and snapped[0] > level_estimate[0]
    assert stepping.foothold_height(1, snapped, 0.0) == pytest.approx(0.0)
    assert stepping.foothold_height(1, snapped + [0.005, 0.0], 0.0) is None  # the next one straddles
    straddle = np.array([0.33, -0.042])
    back, z_back = stepping._level_foothold(1, straddle, 0.0, 0.0, support, level=0.0)
    assert z_back == pytest.approx(0.0) and back[0] <= 0.35 - 0.0564 - 0.003
    ahead, z_ahead = stepping._level_foothold(1, straddle, 0.0, 0.0, np.array([0.29, 0.042]))
    assert z_ahead == pytest.approx(-0.02) and ahead[0] > 0.35 + 0.054


def test_a_told_step_down_swing_descends_smoothly_as_its_target_moves_past_the_edge():
    """The swing over a 2 cm step down, its target moving forward past the edge (as a landing
    estimate does, 2.5 mm a tick) while the phase runs: the planned sole never drops faster than
    terrain_descent_speed (0.15 m/s: 0.75 mm a 5 ms tick), never comes below the platform while
    the box is over it, and reaches the lower floor. (Before the rate limit and the edge phases,
    the target dropped 1.6 cm in one tick when the heel passed the edge: docs/terrain.md.)"""
    terrain = _step_down_terrain()
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, 0.005, SOLES_WITH_BOX, terrain)
    x = _swinging(+1, 0.0, 0.0, 0.40)
    x.left_x, x.right_x = 0.29, 0.24
    x.swing0_x, x.swing0_y = 0.24, -0.042
    x.foothold_set, x.foothold_z = 1.0, -0.02
    zs = []
    for k in range(121):  # 0.6 s: past phase 1, the descent rate-limited
        x.phase = min(k / 100, 1.0)
        x.target_x = min(0.40 + 0.0025 * k, 0.43)
        foot = stepping.targets(1.0 + 0.005 * k, x[:]).feet[6:12]
        z = foot[2]
        zs.append(z)
        x.swing_z = z
        if foot[0] - 0.054 < 0.35:  # the box's back still over the platform: its bottom above it
            assert z + 0.0107 > 0.0
    drops = -np.diff(zs)
    assert drops.max() <= cfg.terrain_descent_speed * 0.005 + 1e-12
    assert zs[-1] == pytest.approx(-0.02, abs=1e-3)



def test_the_height_maps_index_answers_as_a_scan_of_every_box():
    """`TerrainMap` reads only the boxes over a query's cell (and the large ground boxes): on the
    rough floor (124 boxes), the stairs and the slope, 2000 random points give the same height,
    to the bit, as a scan of every box's top face (`box_top`)."""
    for name in ("walk_rough", "walk_stairs_down", "walk_slope"):
        terrain = TerrainMap(load_scenario(name).terrain)
        points = np.random.default_rng(0).uniform([-0.5, -0.5], [2.5, 0.5], size=(2000, 2))
        for x, y in points:
            tops = [z for box in terrain._boxes if (z := box_top(*box, x, y)) is not None]
            assert terrain.height_at(x, y) == (float(max(tops)) if tops else terrain._ground_z)


def test_a_told_swing_starts_its_rate_limit_from_the_foot_it_lifts():
    """The told descent's rate limit reads the last swing tick's height (``swing_z``). At a
    lift-off it starts from the lifted foot: after a swing that landed 2 cm up a step, the
    trailing foot lifting from the lower floor is planned near the lower floor on its first
    ticks, not dragged up to the last swing's 2 cm."""
    from drake_limit_walk.walking.state import FOOT
    from drake_limit_walk.walking.stepping import _lift_off

    terrain = TerrainMap(TerrainConfig(boxes=[load_scenario("walk_step_up").terrain.boxes[0]]))
    stepping = Stepping(WalkingControllerConfig(), 0.005, SOLES_WITH_BOX, terrain)
    x = SteppingState.Zero()
    x[FOOT[0]] = [0.42, 0.042, 0.02, 0.0]  # the left landed on the step
    x[FOOT[1]] = [0.27, -0.042, 0.0, 0.0]  # the right still on the floor (its ankle box short of the riser)
    x.swing_z = 0.02  # the last swing's (the left's) final height
    x.walking = 1.0

    class Plan:
        weights = np.ones(2)

    _lift_off(x, +1, Plan(), 2.0)  # the left supports: the right lifts
    assert x.swing_z == 0.0
    x.target_x, x.target_y = 0.47, -0.042
    x.phase = 0.02
    z = stepping.targets(2.01, x[:]).feet[6 + 2]
    assert z < 0.005  # still near the floor it lifted from
