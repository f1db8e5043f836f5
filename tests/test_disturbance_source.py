"""DisturbanceSource: pushes as externally applied spatial forces, in the world or heading frame."""

import numpy as np
import pytest
from pydrake.math import RotationMatrix

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario
from drake_limit_walk.systems.disturbance_source import Disturbance, DisturbanceSource


def _forces(dut, ctx, t):
    ctx.SetTime(t)
    return dut.GetOutputPort("applied_spatial_forces").Eval(ctx), dut.GetOutputPort("push_force").Eval(ctx)


def test_pushes_act_in_their_window_in_their_frame_and_add_up(kin):
    plant, q = kin
    pushes = [Disturbance(start=1.0, duration=0.1, magnitude=10.0, direction_deg=90.0, frame="heading"),
              Disturbance(start=1.05, duration=0.1, force=[0.0, 0.0, -3.0], frame="world",
                          body="left_foot", point=[0.01, 0.0, 0.0])]
    dut = DisturbanceSource(plant, pushes)
    ctx = dut.CreateDefaultContext()
    x = np.concatenate([q, np.zeros(plant.num_velocities())])
    yaw = 0.7
    x[:4] = RotationMatrix.MakeZRotation(yaw).ToQuaternion().wxyz()  # the torso turned by 0.7 rad
    dut.GetInputPort("state").FixValue(ctx, x)
    for t in (0.0, 0.999, 1.16, 5.0):  # outside every window: nothing
        applied, total = _forces(dut, ctx, t)
        assert applied == [] and np.all(total == 0), t
    applied, total = _forces(dut, ctx, 1.0)  # the first push only: 10 N to the robot's left
    assert len(applied) == 1
    left = np.array([-np.sin(yaw), np.cos(yaw), 0.0])  # heading frame +y, in the world
    np.testing.assert_allclose(applied[0].F_Bq_W.translational(), 10.0 * left, atol=1e-12)
    np.testing.assert_allclose(applied[0].F_Bq_W.rotational(), 0.0)
    assert applied[0].body_index == plant.GetBodyByName("body").index()
    applied, total = _forces(dut, ctx, 1.07)  # both: they add up in push_force
    assert len(applied) == 2
    np.testing.assert_allclose(total, 10.0 * left + [0.0, 0.0, -3.0], atol=1e-12)
    assert applied[1].body_index == plant.GetBodyByName("left_foot").index()
    np.testing.assert_allclose(applied[1].p_BoBq_B, [0.01, 0.0, 0.0])


def test_a_push_by_impulse_is_its_force_over_its_duration():
    push = Disturbance(duration=0.08, impulse=0.8, direction_deg=180.0)
    np.testing.assert_allclose(push.force_in_frame(), [-10.0, 0.0, 0.0], atol=1e-12)


def test_bad_disturbances_are_named_at_load():
    for value, words in (
        ("[{start: 1, duration: 0, magnitude: 5}]", "duration=0"),
        ("[{magnitude: -5}]", "magnitude=-5"),
        ("[{magnitude: 5, force: [1, 0, 0]}]", "not both"),
        ("[{force: [1, 0]}]", "3 finite numbers"),
        ("[{frame: body}]", "frame='body'"),
        ("[{impulse: -0.5}]", "impulse=-0.5 must be >= 0"),
        ("[{impulse: 0.5, magnitude: 5}]", "not two of them"),
    ):
        with pytest.raises(ScenarioError, match=words.replace("[", r"\[")):
            load_scenario("walk_forward", [f"disturbances={value}"])
    with pytest.raises(ScenarioError, match="physics robot only"):
        load_scenario("walk_forward", ["walking.robot=ideal", "disturbances=[{magnitude: 5}]"])


@pytest.mark.physics
def test_a_downward_push_on_the_standing_robot_loads_the_soles_by_its_force():
    """20 N straight down on the torso for 0.3 s while the servo holds the standing posture:
    the soles' normal forces rise from m g to m g + 20 N. Tolerance 0.5 N: the compliant
    contact and servo settle within 0.1 s; the mean over the last 0.15 s of the push is taken."""
    scenario = load_scenario("stand", ["duration=1.0", "record.replay=false",
                                       "disturbances=[{start: 0.5, duration: 0.3, force: [0, 0, -20], frame: world}]"])
    r = run_scenario(scenario, progress=False)
    t, forces = r.logs["t"], r.logs["corner_forces"].sum(axis=1)
    before = forces[(t > 0.3) & (t < 0.5)].mean()
    during = forces[(t > 0.65) & (t < 0.8)].mean()
    plant = r.built.plant
    mg = plant.CalcTotalMass(plant.CreateDefaultContext()) * 9.81
    assert before == pytest.approx(mg, rel=0.01)
    assert during - before == pytest.approx(20.0, abs=0.5)
    assert r.metrics["push_peak_force_n"] == pytest.approx(20.0)
    assert r.metrics["push_impulse_ns"] == pytest.approx(6.0, rel=0.02)
    assert r.metrics["fell"] is False


@pytest.mark.physics
def test_a_push_by_impulse_on_the_standing_robot_reports_its_impulse_and_effect():
    """0.3 N s forward on the standing robot's torso over 0.1 s: the logged push is 3 N for 0.1 s
    (the impulse to 1e-9), and the measured COM's velocity change over it is positive but far
    below a free body's impulse / m = 0.054 m/s, because the soles' friction holds the feet
    (measured 0.0018 m/s)."""
    scenario = load_scenario("stand", ["duration=2.0", "record.replay=false",
                                       "disturbances=[{start: 1.0, duration: 0.1, impulse: 0.3}]"])
    m = run_scenario(scenario, progress=False).metrics
    assert m["push_impulse_ns"] == pytest.approx(0.3, rel=1e-9)
    assert m["push_peak_force_n"] == pytest.approx(3.0, rel=1e-9)
    assert 0.0 < m["push_velocity_change_mps"] < 0.3 / 5.53
    assert m["fell"] is False
