"""ReferenceComIntegrator: eqs. 8-9 exactly, naive and bounded."""

import numpy as np
import pytest

from drake_limit_walk.math.com_zmp import GRAVITY, com_acceleration, vertical_force
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator, ReferenceComIntegratorConfig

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


def test_bounded_turns_a_steady_tracking_offset_into_a_height_error_naive_absorbs_it():
    """The IK's achieved COM sits a steady e = 5.8 um above its target (measured in physics at
    refz 0.28, docs/sweeps.md); closed here with the vertical law (eq. 6) on the actual height,
    10 s. Naive: its own state absorbs the offset and the actual COM settles at refz. Bounded:
    the offset returns every tick after the restart, so the law must ask a = -e / dt^2, which it
    gives only at z - refz = e / (dt^2 g / refz) = 6.6 mm (measured in physics: 6.6 mm).
    Tolerances: 10 um for naive (the offset's size), 2 % for the bounded error (the law's
    damping term is zero only at rest)."""
    refz, e = 0.28, 5.8e-6
    zmp = np.zeros(3)
    predicted = e / (DT**2 * GRAVITY / refz)
    assert predicted == pytest.approx(0.0066, abs=1e-4)
    for mode in ("naive", "bounded"):
        dut = _dut(mode)
        state = np.array([0.0, 0.0, refz, 0.0, 0.0, 0.0])
        p_prev = p = state[:3] + [0.0, 0.0, e]
        for _ in range(2000):
            v = (p - p_prev) / DT
            fz = vertical_force(M, p[2], v[2], refz)
            state = _update(dut, state, p, v, zmp, fz)
            p_prev, p = p, state[:3] + [0.0, 0.0, e]  # the IK meets its target but for e
        if mode == "naive":
            assert abs(p[2] - refz) < 1e-5
        else:
            assert p[2] - refz == pytest.approx(predicted, rel=0.02)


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


def test_a_restart_tolerance_above_the_offset_reaches_refz_and_still_bounds_at_the_limit():
    """``restart_tolerance`` (ours): the bounded integrator goes on from its own state while the
    actual COM is within the tolerance of its last output. 2e-5 m, above the IK's steady 5.8 um
    offset (the test above): the COM settles at refz as with naive (within the offset's size);
    at the limit (p stuck, a = a_lim) the gap passes the tolerance within two ticks, so the
    output stays within the tolerance plus a_lim dt^2 of p (no wind-up) over 100 ticks."""
    config = ReferenceComIntegratorConfig(mode="bounded", restart_tolerance=2e-5)
    refz, e = 0.28, 5.8e-6
    dut = ReferenceComIntegrator(config, mass=M, period=DT, initial_com=[0.0, 0.0, 0.29])
    state = np.array([0.0, 0.0, refz, 0.0, 0.0, 0.0])
    p_prev = p = state[:3] + [0.0, 0.0, e]
    for _ in range(2000):
        v = (p - p_prev) / DT
        state = _update(dut, state, p, v, np.zeros(3), vertical_force(M, p[2], v[2], refz))
        p_prev, p = p, state[:3] + [0.0, 0.0, e]
    assert abs(p[2] - refz) < 1e-5
    p, v = np.array([0.0, 0.0, 0.2923]), np.zeros(3)
    zmp, fz = np.zeros(3), 60.0
    a = com_acceleration(p, zmp, fz, M)
    state = np.concatenate([p, v])
    for _ in range(100):
        state = _update(dut, state, p, v, zmp, fz)
        assert 0.0 < state[2] - p[2] <= config.restart_tolerance + 2 * a[2] * DT**2


def test_a_negative_restart_tolerance_is_refused():
    with pytest.raises(ValueError, match="integrator.restart_tolerance=-1.0 must be a finite number >= 0"):
        ReferenceComIntegratorConfig(restart_tolerance=-1.0).validate()
