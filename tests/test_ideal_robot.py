"""IdealRobot: the state is the IK solution, v by finite difference."""

import numpy as np
import pytest

from drake_limit_walk.systems.ideal_robot import IdealRobot


def test_ideal_robot_copies_and_differentiates(kin):
    plant, q = kin
    dut = IdealRobot(plant, period=0.005, offset=0.0, initial_positions=q)
    ctx = dut.CreateDefaultContext()
    q2 = q.copy()
    q2[4] += 0.001  # torso 1 mm forward
    dut.GetInputPort("ik_positions").FixValue(ctx, q2)
    x = dut.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).value()
    nq = plant.num_positions()
    assert np.allclose(x[:nq], q2)
    assert x[nq + 3] == pytest.approx(0.2)  # 1 mm / 5 ms
    assert np.abs(np.delete(x[nq:], 3)).max() < 1e-9
