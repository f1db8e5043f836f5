"""ReferenceComIntegrator: eqs. 8-9 exactly, naive and bounded."""

import numpy as np
import pytest

from drake_limit_walk.math.com_zmp import com_acceleration
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator

M, DT = 5.531, 0.005


def _dut(mode):
    return ReferenceComIntegrator(mode, mass=M, period=DT, initial_com=[0.0, 0.0, 0.29])


def _update(dut, state, p, v, zmp, fz):
    context = dut.CreateDefaultContext()
    context.SetDiscreteState(0, np.asarray(state, float))
    dut.GetInputPort("zmp").FixValue(context, zmp)
    dut.GetInputPort("vertical_force").FixValue(context, [fz])
    dut.GetInputPort("actual_com_position").FixValue(context, p)
    dut.GetInputPort("actual_com_velocity").FixValue(context, v)
    return dut.EvalUniquePeriodicDiscreteUpdate(context).get_vector(0).value()


@pytest.mark.parametrize("mode", ["naive", "bounded"])
def test_eqs_8_9_exactly(mode):
    """bounded: dv = v + a dt, dp = p + dv dt (eqs. 8-9); naive: from its own dp, dv. In both, a
    is the COM-ZMP model's acceleration at the actual COM (the controller's state)."""
    dut = _dut(mode)
    state = np.array([0.01, 0.002, 0.295, 0.1, -0.02, 0.05])
    p, v = np.array([0.008, 0.001, 0.2923]), np.array([0.09, -0.01, 0.0])
    zmp, fz = np.array([0.0, 0.01, 0.0]), 58.0
    a = com_acceleration(p, zmp, fz, M)
    base_p, base_v = (state[:3], state[3:]) if mode == "naive" else (p, v)
    dv = base_v + a * DT
    dp = base_p + dv * DT
    out = _update(dut, state, p, v, zmp, fz)
    assert np.allclose(out, np.concatenate([dp, dv]), atol=1e-15)


def test_bounded_stays_at_the_limit_naive_winds_up():
    """At the limit (p stuck, v = 0, a = a_lim), 100 ticks: bounded dp = p_lim + a_lim dt^2 every
    tick (eq. 9); naive dp grows like a_lim t^2 / 2."""
    p, v = np.array([0.0, 0.0, 0.2923]), np.zeros(3)
    zmp, fz = np.array([0.0, 0.0, 0.0]), 60.0
    a = com_acceleration(p, zmp, fz, M)
    for mode in ("bounded", "naive"):
        dut = _dut(mode)
        state = np.concatenate([p, v])
        for _ in range(100):
            state = _update(dut, state, p, v, zmp, fz)
        if mode == "bounded":
            assert np.allclose(state[:3], p + a * DT**2, atol=1e-15)
        else:
            t = 100 * DT
            assert state[2] - p[2] == pytest.approx(a[2] * t * (t + DT) / 2, rel=1e-9)


def test_outputs_read_state_only():
    dut = _dut("bounded")
    for i in range(dut.num_output_ports()):
        for j in range(dut.num_input_ports()):
            assert not dut.HasDirectFeedthrough(j, i)


def test_bad_mode_and_nan_input():
    with pytest.raises(ValueError, match="integrator.mode=.semi. is not one of"):
        ReferenceComIntegrator("semi", mass=M, period=DT, initial_com=[0, 0, 0.29])
    with pytest.raises(ValueError, match="not finite"):
        _update(_dut("bounded"), np.zeros(6), [0, 0, 0.29], [0, 0, 0], [np.nan, 0, 0], 50.0)
