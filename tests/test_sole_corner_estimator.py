"""SoleCornerEstimator: corner heights and contact flags from the state."""

import numpy as np

from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator


def test_sole_corner_estimator_heights_and_contact(kin):
    plant, q = kin
    dut = SoleCornerEstimator(plant)
    ctx = dut.CreateDefaultContext()
    x = np.concatenate([q, np.zeros(plant.num_velocities())])
    dut.GetInputPort("measured_state").FixValue(ctx, x)
    p = dut.GetOutputPort("sole_corner_positions").Eval(ctx).reshape(8, 3)
    assert np.abs(p[:, 2]).max() < 1e-6
    assert dut.GetOutputPort("sole_corner_contact").Eval(ctx).tolist() == [1.0] * 8
    x[6] += 0.002  # lift the robot 2 mm
    dut.GetInputPort("measured_state").FixValue(ctx, x)
    assert dut.GetOutputPort("sole_corner_contact").Eval(ctx).tolist() == [0.0] * 8
