"""CommandSchedule: piecewise-constant commands, segments in order."""

import pytest

from drake_limit_walk.systems.command_schedule import CommandSchedule, CommandSegment


def test_command_schedule_piecewise_constant():
    dut = CommandSchedule([CommandSegment(0.0, 0.0, 0.0, 0.0, 0.3), CommandSegment(1.0, 0.1, 0.0, 0.0, 0.3)])
    ctx = dut.CreateDefaultContext()
    for t, vx in ((0.0, 0.0), (0.999, 0.0), (1.0, 0.1), (5.0, 0.1)):
        ctx.SetTime(t)
        assert dut.GetOutputPort("walking_command").Eval(ctx)[0] == vx
    with pytest.raises(ValueError, match=r"schedule\[2\].start=0.5 must be after schedule\[1\].start=1.0"):
        CommandSchedule([CommandSegment(0.0), CommandSegment(1.0), CommandSegment(0.5)])
