"""TaskWeightScheduler: the gap-scaled COM weight and the feet's contact factors."""

import numpy as np

from drake_limit_walk.systems.task_weight_scheduler import TaskWeightScheduler, TaskWeightSchedulerConfig


def test_gap_scaled_com_weight():
    """w_com = w0 min(1, eps^2 / |gap|^2); feet weights = foot weight x contact factors."""
    dut = TaskWeightScheduler(TaskWeightSchedulerConfig(gap_scaling=True, gap_epsilon=0.005),
                              base_weights=[1.0, 1.0, 0.1, 0.1, 1e-8])
    ctx = dut.CreateDefaultContext()
    dut.GetInputPort("foot_contact_weights").FixValue(ctx, [1.0, 0.3])
    for gap, expected in ((0.001, 0.1), (0.01, 0.1 * 0.25), (0.05, 0.1 * 0.01)):
        dut.GetInputPort("desired_com_position").FixValue(ctx, [gap, 0.0, 0.3])
        dut.GetInputPort("actual_com_position").FixValue(ctx, [0.0, 0.0, 0.3])
        assert np.allclose(dut.GetOutputPort("task_weights").Eval(ctx), [1.0, 0.3, expected, 0.1, 1e-8])
