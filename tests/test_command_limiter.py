"""CommandLimiter: the reach clip and the rate limit, their reason codes, its place in the diagram."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario
from drake_limit_walk.systems.command_limiter import (
    CLIPPED,
    PASSED,
    RAMPING,
    CommandLimiter,
    CommandLimiterConfig,
    limit,
    reach_messages,
)
from drake_limit_walk.walking_diagram import MakeWalkingDiagram

PERIOD = 0.005


def test_limit_clips_at_the_reach_and_ramps_at_the_rate():
    reach, step = np.array([0.15, 0.06, 0.35]), np.array([0.1, 0.3, 0.5]) * PERIOD
    # From rest, asked (0.3, 0, 0.1): vx clipped to 0.15 but first ramping, yaw too.
    applied, reason = limit(np.array([0.3, 0.0, 0.1]), np.zeros(3), reach, step)
    assert np.allclose(applied, [5e-4, 0.0, 2.5e-3], atol=1e-15)
    assert reason.tolist() == [RAMPING, PASSED, RAMPING]
    # At the reach already: clipped (the robot cannot), not ramping.
    applied, reason = limit(np.array([0.3, 0.0, 0.1]), np.array([0.15, 0.0, 0.1]), reach, step)
    assert np.allclose(applied, [0.15, 0.0, 0.1], atol=1e-15)
    assert reason.tolist() == [CLIPPED, PASSED, PASSED]
    # vx and vy together: on the line |vx| / 0.15 + |vy| / 0.06 = 1, in the asked direction.
    asked = np.array([0.12, 0.05, 0.0])
    applied, reason = limit(asked, np.array([0.1, 0.04, 0.0]), reach, np.full(3, 1.0))
    assert applied[0] / 0.15 + applied[1] / 0.06 == pytest.approx(1.0, abs=1e-12)
    assert applied[1] / applied[0] == pytest.approx(0.05 / 0.12, abs=1e-12)
    assert reason.tolist() == [CLIPPED, CLIPPED, PASSED]
    # Within half a step of the asked value: reached this tick, passed.
    applied, reason = limit(np.array([0.1, 0.0, 0.0]), np.array([0.1 - 2e-4, 0.0, 0.0]), reach, step)
    assert applied[0] == pytest.approx(0.1, abs=1e-15) and reason[0] == PASSED
    # A stop passes at once (the controller's stopping law takes one more step).
    applied, reason = limit(np.zeros(3), np.array([0.15, 0.06, 0.3]), reach, step)
    assert applied.tolist() == [0.0, 0.0, 0.0] and reason.tolist() == [PASSED] * 3


def test_walking_and_turning_share_a_reach():
    """|vx| / 0.15 + |yaw| / 0.75 <= 1 along the asked direction (measured: (+-0.12, 0.3) fell
    after 5-11 s with the ZMP outside S on 2-7 % of ticks, (-0.10, 0.3) walked); (0.12, 0.15) is
    on the line and (0.08, 0.3) inside, so they pass."""
    reach, step = np.array([0.15, 0.06, 0.3]), np.full(3, 1.0)
    for vx, yaw in ((-0.12, 0.3), (-0.12, -0.3), (0.12, 0.3), (0.1, -0.3)):
        asked = np.array([vx, 0.0, yaw])
        applied, reason = limit(asked, asked, reach, step, 0.75)
        assert abs(applied[0]) / 0.15 + abs(applied[2]) / 0.75 == pytest.approx(1.0, abs=1e-12)
        assert applied[2] / applied[0] == pytest.approx(yaw / vx, abs=1e-12)
        assert reason.tolist() == [CLIPPED, PASSED, CLIPPED]
    for asked in ([0.12, 0.0, 0.15], [-0.12, 0.0, -0.15], [0.08, 0.0, 0.3], [0.0, 0.0, 0.3]):
        applied, reason = limit(np.array(asked), np.array(asked), reach, step, 0.75)
        assert applied.tolist() == pytest.approx(asked, abs=1e-15) and reason.tolist() == [PASSED] * 3
    assert CommandLimiterConfig().turn_yaw_rate == 0.75


def test_the_build_time_warning_names_every_axis_the_reach_clips_shared_ones_too():
    """One line per segment and clipped axis with what the controller follows: a per-axis clip
    (vx 0.2 -> 0.15), the walk-turn share ((0.12, 0.3) -> (0.1, 0.25), neither above its own
    reach), and nothing for a command inside every reach."""
    schedule = load_scenario("walk_forward", [
        "walking.schedule=[{start: 0.0, vx: 0.2}, {start: 1.0, vx: 0.12, yaw_rate: 0.3},"
        " {start: 2.0, vx: 0.1, yaw_rate: 0.2}]"]).walking.schedule
    lines = reach_messages(schedule, CommandLimiterConfig())
    assert len(lines) == 3, lines
    assert lines[0].startswith("walking.schedule[0].vx=0.2 is beyond the robot's reach 0.15 m/s (")
    assert lines[0].endswith("the controller follows 0.15")
    assert lines[1].startswith("walking.schedule[1].vx=0.12 ") and "shared" in lines[1]
    assert lines[1].endswith("follows 0.1")
    assert lines[2].startswith("walking.schedule[1].yaw_rate=0.3 ") and lines[2].endswith("follows 0.25")


def test_block_ramps_in_time_and_passes_refz():
    """Asked vx 0.2 from rest: vx reaches the 0.15 reach after 0.15 / 0.1 = 1.5 s (the default
    forward acceleration; within one tick), then reports clipped; refz passes unchanged."""
    dut = CommandLimiter(CommandLimiterConfig(), period=PERIOD)
    context = dut.CreateDefaultContext()
    dut.GetInputPort("walking_command").FixValue(context, [0.2, 0.0, 0.0, 0.22])
    sim = Simulator(dut, context)
    out, reason = dut.GetOutputPort("limited_command"), dut.GetOutputPort("limit_reason")
    sim.AdvanceTo(0.75)
    assert out.Eval(context)[0] == pytest.approx(0.075, abs=0.1 * PERIOD + 1e-12)
    assert out.Eval(context)[3] == 0.22 and reason.Eval(context)[0] == RAMPING
    sim.AdvanceTo(1.5 + 2 * PERIOD)
    assert out.Eval(context)[0] == pytest.approx(0.15, abs=1e-12)
    assert reason.Eval(context).tolist() == [CLIPPED, PASSED, PASSED]


@pytest.mark.parametrize("override, message", [
    ("walking.command_limits.max_forward_speed=0", r"command_limits.max_forward_speed=0.0 must be a positive number"),
    ("walking.command_limits.max_yaw_acceleration=-1", r"command_limits.max_yaw_acceleration=-1.0 must be a positive"),
])
def test_bad_limits_are_refused_at_load(override, message):
    with pytest.raises(ScenarioError, match=message):
        load_scenario("walk_forward", [override])


def test_in_the_walking_diagram_and_left_out_by_the_paper_preset():
    built = MakeWalkingDiagram(load_scenario("walk_forward", ["walking.robot=ideal"]), log=False)
    assert built.diagram.HasSubsystemNamed("command_limiter")
    paper = MakeWalkingDiagram(load_scenario("walk_forward", ["preset=paper"]), log=False)
    assert not paper.diagram.HasSubsystemNamed("command_limiter")


def test_refz_ramps_at_its_rate_and_starts_as_asked():
    """max_height_rate 0.05 m/s at a 5 ms tick: refz moves 0.25 mm a tick towards the asked one;
    the first asked refz is taken at initialization (no ramp from 0), and 0 passes refz as is."""
    from pydrake.systems.analysis import Simulator

    from drake_limit_walk.systems.command_limiter import CommandLimiter, CommandLimiterConfig

    dut = CommandLimiter(CommandLimiterConfig(max_height_rate=0.05), period=0.005)
    context = dut.CreateDefaultContext()
    dut.GetInputPort("walking_command").FixValue(context, [0.0, 0.0, 0.0, 0.30])
    simulator = Simulator(dut, context)
    simulator.Initialize()
    assert dut.GetOutputPort("limited_command").Eval(context)[3] == pytest.approx(0.30, abs=1e-15)
    dut.GetInputPort("walking_command").FixValue(context, [0.0, 0.0, 0.0, 0.20])
    simulator.AdvanceTo(0.5 - 1e-9)  # 100 updates after the change (t = 0 .. 0.495) ...
    # ... and the output is one step ahead of the state (the step it will store next): 101 steps.
    assert dut.GetOutputPort("limited_command").Eval(context)[3] == pytest.approx(0.30 - 101 * 0.05 * 0.005,
                                                                                 abs=1e-12)
    simulator.AdvanceTo(3.0)
    assert dut.GetOutputPort("limited_command").Eval(context)[3] == pytest.approx(0.20, abs=1e-12)
    off = CommandLimiter(CommandLimiterConfig(max_height_rate=0.0), period=0.005)
    ctx = off.CreateDefaultContext()
    off.GetInputPort("walking_command").FixValue(ctx, [0.0, 0.0, 0.0, 0.20])
    assert off.GetOutputPort("limited_command").Eval(ctx)[3] == 0.20
