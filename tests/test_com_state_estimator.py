"""ComStateEstimator: exact COM position and velocity of the plant state."""

import numpy as np
import pytest

from drake_limit_walk.systems.com_state_estimator import ComStateEstimator


@pytest.fixture
def dut(plant):
    return ComStateEstimator(plant)


def _random_state(plant, rng):
    context = plant.CreateDefaultContext()
    q = plant.GetPositions(context)
    q[4:] += rng.uniform(-0.3, 0.3, plant.num_positions() - 4)
    q[:4] = rng.normal(size=4)
    q[:4] /= np.linalg.norm(q[:4])
    v = rng.uniform(-1, 1, plant.num_velocities())
    plant.SetPositions(context, q)
    plant.SetVelocities(context, v)
    return context, q, v


def test_position_matches_plant(dut, plant):
    rng = np.random.default_rng(1)
    for _ in range(5):
        pc, q, v = _random_state(plant, rng)
        context = dut.CreateDefaultContext()
        dut.GetInputPort("measured_state").FixValue(context, np.concatenate([q, v]))
        p = dut.GetOutputPort("measured_com_position").Eval(context)
        assert np.allclose(p, plant.CalcCenterOfMassPositionInWorld(pc), atol=1e-14)


def test_velocity_matches_finite_difference(dut, plant):
    """v_Cm equals (p(q + h qdot) - p(q - h qdot)) / 2h to 1e-7 m/s (central difference, h = 1e-6)."""
    rng = np.random.default_rng(2)
    h = 1e-6
    for _ in range(5):
        pc, q, v = _random_state(plant, rng)
        qdot = plant.MapVelocityToQDot(pc, v)
        context = dut.CreateDefaultContext()
        dut.GetInputPort("measured_state").FixValue(context, np.concatenate([q, v]))
        vel = dut.GetOutputPort("measured_com_velocity").Eval(context)
        scratch = plant.CreateDefaultContext()

        def com(qq):
            qq = qq.copy()
            qq[:4] /= np.linalg.norm(qq[:4])
            plant.SetPositions(scratch, qq)
            return plant.CalcCenterOfMassPositionInWorld(scratch)

        fd = (com(q + h * qdot) - com(q - h * qdot)) / (2 * h)
        assert np.allclose(vel, fd, atol=1e-7)


def test_output_follows_input_change(dut, plant):
    """The cached scratch context is invalidated when the input changes."""
    rng = np.random.default_rng(3)
    context = dut.CreateDefaultContext()
    pc1, q1, v1 = _random_state(plant, rng)
    dut.GetInputPort("measured_state").FixValue(context, np.concatenate([q1, v1]))
    p1 = dut.GetOutputPort("measured_com_position").Eval(context).copy()
    pc2, q2, v2 = _random_state(plant, rng)
    dut.GetInputPort("measured_state").FixValue(context, np.concatenate([q2, v2]))
    p2 = dut.GetOutputPort("measured_com_position").Eval(context)
    assert np.allclose(p2, plant.CalcCenterOfMassPositionInWorld(pc2))
    assert not np.allclose(p1, p2)
