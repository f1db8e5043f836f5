"""VelocityMitigation: eqs. 10-12 exactly, the guard at |de| ~ 0, the stored dp[k-1]."""

import numpy as np
import pytest

from drake_limit_walk.systems.velocity_mitigation import (
    VelocityMitigation,
    VelocityMitigationConfig,
    limit_lead,
    mitigate,
)

EPS = 0.002


def test_eqs_10_12():
    """dp* = p[k-1] + (dp[k] - dp[k-1]) + eps de/|de| when |de + (dp[k] - dp[k-1])| > eps."""
    dp_prev, p_prev = np.array([0.0, 0.0, 0.30]), np.array([0.0, 0.0, 0.292])
    dp = np.array([0.001, 0.0, 0.3005])
    de = dp_prev - p_prev
    expected = p_prev + (dp - dp_prev) + EPS * de / np.linalg.norm(de)
    out, active = mitigate(dp, dp_prev, p_prev, EPS, 1e-9)
    assert active and np.allclose(out, expected, atol=1e-15)
    # Small gap: untouched.
    out, active = mitigate(np.array([0.0, 0.0, 0.2921]), np.array([0.0, 0.0, 0.292]), p_prev, EPS, 1e-9)
    assert not active and np.allclose(out, [0.0, 0.0, 0.2921])


def test_guard_when_the_gap_vanishes():
    """|de| < guard: the direction of eq. 12 is undefined; the gap term is dropped."""
    p_prev = np.array([0.0, 0.0, 0.29])
    dp_prev = p_prev.copy()  # no gap
    dp = p_prev + [0.005, 0.0, 0.0]  # a fast desired step, > eps
    out, active = mitigate(dp, dp_prev, p_prev, EPS, 1e-9)
    assert active and np.all(np.isfinite(out))
    assert np.allclose(out, p_prev + (dp - dp_prev))


@pytest.mark.parametrize("previous", ["mitigated", "raw"])
def test_block_stores_previous_and_outputs(previous):
    dut = VelocityMitigation(VelocityMitigationConfig("gap", epsilon=EPS, previous=previous), period=0.005)
    context = dut.CreateDefaultContext()
    dp_prev, p_prev = np.array([0.0, 0.0, 0.30]), np.array([0.0, 0.0, 0.292])
    dp = np.array([0.0, 0.0, 0.3003])
    context.SetDiscreteState(0, dp_prev)
    dut.GetInputPort("desired_com_position").FixValue(context, dp)
    dut.GetInputPort("actual_com_position").FixValue(context, p_prev)
    out = dut.GetOutputPort("mitigated_com_position").Eval(context)
    expected, _ = mitigate(dp, dp_prev, p_prev, EPS, 1e-9)
    assert np.allclose(out, expected)
    assert dut.GetOutputPort("mitigation_active").Eval(context)[0] == 1.0
    stored = dut.EvalUniquePeriodicDiscreteUpdate(context).get_vector(0).value()
    assert np.allclose(stored, expected if previous == "mitigated" else dp)


def test_none_passes_through_and_bad_modes():
    dut = VelocityMitigation(VelocityMitigationConfig("none", epsilon=EPS), period=0.005)
    context = dut.CreateDefaultContext()
    dut.GetInputPort("desired_com_position").FixValue(context, [1.0, 2.0, 3.0])
    dut.GetInputPort("actual_com_position").FixValue(context, [0.0, 0.0, 0.0])
    assert np.allclose(dut.GetOutputPort("mitigated_com_position").Eval(context), [1, 2, 3])
    with pytest.raises(ValueError, match="mitigation.mode=.fast. is not one of"):
        VelocityMitigation(VelocityMitigationConfig("fast", epsilon=EPS), period=0.005)
    with pytest.raises(ValueError, match="mitigation.epsilon=0 must be a positive number"):
        VelocityMitigation(VelocityMitigationConfig("gap", epsilon=0), period=0.005)


def test_literal_eq_12_behind_a_bounded_integrator_counts_the_gap_twice():
    """docs/mitigation.md's example, number by number: the COM at its limit p[k-1]; the previous
    target 10 mm ahead (de[k-1] = +10 mm); the bounded integrator restarts from p[k-1] with
    dv dt = +2.5 mm, so dp[k] = p[k-1] + 2.5 mm. Eq. 11: |de + dp[k] - dp[k-1]| = |dp[k] - p[k-1]|
    = 2.5 mm > eps 2 mm, so it acts; eq. 12: p[k-1] + (-7.5 mm) + 2 mm = p[k-1] - 5.5 mm, behind
    the actual COM. The lead form gives p[k-1] + 2 mm. (1e-12: float rounding only.)"""
    p_prev = np.array([0.0, 0.0, 0.2923])
    up = np.array([0.0, 0.0, 1.0])
    dp_prev = p_prev + 0.010 * up
    dp = p_prev + 0.0025 * up
    out, active = mitigate(dp, dp_prev, p_prev, 0.002, 1e-9)
    assert active
    np.testing.assert_allclose(out - p_prev, -0.0055 * up, atol=1e-12)
    lead, acted = limit_lead(dp, p_prev, 0.002)
    assert acted
    np.testing.assert_allclose(lead - p_prev, 0.002 * up, atol=1e-12)
    # Below eps/dt (here 1.5 mm per tick) neither acts on a bounded integrator's target.
    slow = p_prev + 0.0015 * up
    assert not mitigate(slow, p_prev + 0.0015 * up, p_prev, 0.002, 1e-9)[1]
    assert not limit_lead(slow, p_prev, 0.002)[1]


def test_the_lead_mode_in_the_block_bounds_the_target_to_eps_of_the_actual_com():
    dut = VelocityMitigation(VelocityMitigationConfig(mode="lead", epsilon=0.002), period=0.005)
    context = dut.CreateDefaultContext()
    dut.GetInputPort("desired_com_position").FixValue(context, [0.05, 0.0, 0.30])  # 5 cm ahead
    dut.GetInputPort("actual_com_position").FixValue(context, [0.0, 0.0, 0.30])
    out = dut.GetOutputPort("mitigated_com_position").Eval(context)
    np.testing.assert_allclose(out, [0.002, 0.0, 0.30], atol=1e-12)
    assert dut.GetOutputPort("mitigation_active").Eval(context)[0] == 1.0


def _run_block_behind_a_winding_up_integrator(previous: str, wind_up: list[float]) -> list[float]:
    """The block ticked against a COM stuck at its limit p = 0 while the naive integrator's dp
    runs away (dp[k] = W[k] along z): the lead |dp*[k] - p[k-1]| the IK gets each tick, read
    from the ``target_lead`` port after each update."""
    dut = VelocityMitigation(VelocityMitigationConfig("gap", epsilon=EPS, previous=previous), period=0.005)
    context = dut.CreateDefaultContext()
    context.SetDiscreteState(0, [0.0, 0.0, wind_up[0]])  # dp[-1] (the initialization event's)
    dut.GetInputPort("actual_com_position").FixValue(context, np.zeros(3))
    leads = []
    for w in wind_up[1:]:
        dut.GetInputPort("desired_com_position").FixValue(context, [0.0, 0.0, w])
        context.SetDiscreteState(dut.EvalUniquePeriodicDiscreteUpdate(context))
        leads.append(float(dut.GetOutputPort("target_lead").Eval(context)[0]))
    return leads


def test_the_two_readings_of_eq_10_behind_a_winding_up_integrator():
    """docs/mitigation.md's worked example, number by number: the actual COM stuck at p = 0 (its
    limit), the naive integrator's desired COM winding up 100, 110, 120, 130 mm (W[k], 10 mm a
    tick), eps_e 2 mm.
    - raw (dp[k-1] = the integrator's output, the symbol eq. 10 writes): eq. 12 gives
      dp*[k] = p + (dp[k] - dp[k-1]) + eps = 10 + 2 = 12 mm every tick: eps plus one increment.
    - mitigated (dp[k-1] = dp*[k-1]): L[k] = W[k] - L[k-1] + eps, from L[-1] = W[-1] = 100 mm:
      110 - 100 + 2 = 12, 120 - 12 + 2 = 110, 130 - 110 + 2 = 22 mm: it swings about W/2 and
      follows the wind-up. (1e-12 m: float rounding only.)"""
    wind_up = [0.100, 0.110, 0.120, 0.130]
    np.testing.assert_allclose(_run_block_behind_a_winding_up_integrator("raw", wind_up),
                               [0.012, 0.012, 0.012], atol=1e-12)
    np.testing.assert_allclose(_run_block_behind_a_winding_up_integrator("mitigated", wind_up),
                               [0.012, 0.110, 0.022], atol=1e-12)


def test_the_default_reading_is_the_symbol_eq_10_writes():
    """Eq. 10 writes dp[k-1], the desired position (eq. 7), not eq. 12's dp*: `raw`."""
    assert VelocityMitigationConfig().previous == "raw"
    with pytest.raises(ValueError, match=r"mitigation.previous='last' is not one of \('mitigated', 'raw'\)"):
        VelocityMitigation(VelocityMitigationConfig("gap", previous="last"), period=0.005)
