"""The walking diagram: wiring, one tick of eqs. 8-12 in order, the two "actual COM" choices,
the ideal robot, bad input, and a push the ZMP cannot absorb."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_limit_walk.built_diagram import read_logs
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario, load_scenario_text
from drake_limit_walk.math.com_zmp import com_acceleration
from drake_limit_walk.systems.velocity_mitigation import mitigate
from drake_limit_walk.walking_diagram import STAGE_OFFSET, MakeWalkingDiagram


def _scenario(robot="ideal", **walking):
    sc = load_scenario("walk_forward")
    sc.walking.robot = robot
    for k, v in walking.items():
        setattr(sc.walking, k, v)
    return sc


def test_graph_reads_like_fig2():
    """Every block of Fig. 2 is a named system and the loop is closed through the IK's state."""
    built = MakeWalkingDiagram(_scenario(robot="physics"))
    dot = built.diagram.GetGraphvizString()
    for name in ("command_schedule", "walking_controller", "reference_com_integrator",
                 "velocity_mitigation", "task_weights", "prioritized_ik", "torso_stabilizer",
                 "joint_servo", "plant", "com_state_estimator", "sole_corner_estimator"):
        assert name in dot, name
    ik = built.GetSubsystemByName("prioritized_ik")
    for i in range(ik.num_output_ports()):
        for j in range(ik.num_input_ports()):
            assert not ik.HasDirectFeedthrough(j, i)


def test_one_tick_applies_eqs_8_to_12_in_order():
    """Tick k: the integrator uses p[k-1] (the IK's achieved COM before the tick) and the
    controller's inputs, then the mitigation uses the new dp[k], its stored dp*[k-1] and still
    p[k-1]: exactly eqs. 8-9 then 10-12, with no extra tick of delay."""
    sc = _scenario()
    built = MakeWalkingDiagram(sc)
    sim = Simulator(built.diagram)
    ctx = sim.get_mutable_context()
    sim.Initialize()
    dt = sc.walking.period
    integ = built.GetSubsystemByName("reference_com_integrator")
    mit = built.GetSubsystemByName("velocity_mitigation")
    ik = built.GetSubsystemByName("prioritized_ik")
    ctrl = built.GetSubsystemByName("walking_controller")
    for k in (40, 120):  # standing up, and walking
        sim.AdvanceTo(k * dt - 1e-6)
        ic, mc, kc, cc = (s.GetMyContextFromRoot(ctx) for s in (integ, mit, ik, ctrl))
        dp_star_prev = mc.get_discrete_state(0).value().copy()
        p_prev = ik.GetOutputPort("achieved_com_position").Eval(kc).copy()
        v_prev = ik.GetOutputPort("achieved_com_velocity").Eval(kc).copy()
        zmp = ctrl.GetOutputPort("zmp").Eval(cc).copy()
        fz = ctrl.GetOutputPort("vertical_force").Eval(cc)[0]
        sim.AdvanceTo(k * dt + 0.5 * STAGE_OFFSET)  # after stage 0, before stage 1
        x_new = integ.GetMyContextFromRoot(ctx).get_discrete_state(0).value()
        a = com_acceleration(p_prev, zmp, fz, integ.mass)
        dv = v_prev + a * dt
        assert np.allclose(x_new, np.concatenate([p_prev + dv * dt, dv]), atol=1e-12)
        # The IK has not moved yet at this instant.
        assert np.allclose(ik.GetOutputPort("achieved_com_position").Eval(ik.GetMyContextFromRoot(ctx)), p_prev)
        sim.AdvanceTo(k * dt + 1.5 * STAGE_OFFSET)  # after stage 1
        stored = mit.GetMyContextFromRoot(ctx).get_discrete_state(0).value()
        expected, _ = mitigate(x_new[:3], dp_star_prev, p_prev, mit.epsilon, mit.guard)
        assert np.allclose(stored, expected, atol=1e-12)


def test_actual_com_both_ways_ideal_robot():
    """With a perfect servo the measured COM is the IK's: both choices walk the same (4 s)."""
    runs = {}
    for actual in ("ik", "measured"):
        sc = _scenario(actual_com=actual)
        sc.duration = 4.0
        runs[actual] = run_scenario(sc, progress=False).metrics
    for m in runs.values():
        assert m["fell"] is False and m["steps_taken"] >= 5
    assert runs["ik"]["mean_velocity_x_mps"] == pytest.approx(runs["measured"]["mean_velocity_x_mps"], abs=0.01)


@pytest.mark.physics
def test_actual_com_measured_fails_in_physics_ik_stands():
    """In physics the default ("ik") stands at the limit; restarting the integrator from the
    *measured* COM does not: each tick the reference restarts where the real robot sagged to,
    so the servo's tracking error is integrated into the plan (measured: a fall within 1 s
    even standing). This is why "ik" is the default (docs/walking.md)."""
    out = {}
    for actual in ("ik", "measured"):
        sc = load_scenario("stand_limit")
        sc.duration = 2.0
        sc.walking.actual_com = actual
        out[actual] = run_scenario(sc, progress=False).metrics
    assert out["ik"]["fell"] is False
    assert out["measured"]["fell"] is True and out["measured"]["fall_time_s"] < 1.5


def test_ideal_robot_follows_the_ik_exactly():
    """The ideal robot's state is the IK solution (one stage later): measured COM = achieved."""
    sc = _scenario()
    sc.duration = 1.0
    r = run_scenario(sc, progress=False)
    assert np.allclose(r.logs["com_position"][5:], r.logs["achieved_com"][5:], atol=1e-9)
    assert "corner_forces" not in r.logs  # no contact model at all


@pytest.mark.physics
def test_a_push_the_zmp_cannot_absorb_is_logged_not_a_crash():
    """A 0.6 m/s sideways shove at t = 0 (initial torso velocity): the designed ZMP leaves S,
    is projected (logged as saturation) and the simulation runs to the end without an error."""
    sc = load_scenario("stand_limit")
    sc.duration = 1.5
    built = MakeWalkingDiagram(sc)
    sim = Simulator(built.diagram)
    ctx = sim.get_mutable_context()
    plant = built.plant
    pc = plant.GetMyMutableContextFromRoot(ctx)
    v = plant.GetVelocities(pc)
    v[3:6] = [0.0, 0.6, 0.0]  # floating base: angular then translational velocity
    plant.SetVelocities(pc, v)
    sim.Initialize()
    sim.AdvanceTo(sc.duration)
    logs = read_logs(built, ctx)
    assert logs["zmp_outside_support"].max() == 1.0
    assert np.all(np.isfinite(logs["zmp"]))


@pytest.mark.parametrize(
    "text,message",
    [
        ("walking: {schedule: [{start: 0, refz: 0}]}", r"walking.schedule\[0\].refz=0.0 must be positive"),
        ("walking: {schedule: [{start: 0, refz: -0.3}]}", r"refz=-0.3 must be positive"),
        ("walking: {schedule: [{start: 0, vx: .nan}]}", r"walking.schedule\[0\].vx=nan must be a finite number"),
        ("walking: {schedule: [{start: 0, vx: 3.0}]}", r"walking.schedule\[0\].vx=3.0 is outside \[-0.5, 0.5\]"),
        ("walking: {schedule: [{start: 0}, {start: 2}, {start: 1}]}", r"walking.schedule\[2\].start=1.0 must be after"),
        ("walking: {schedule: [{start: 1}]}", r"walking.schedule\[0\].start=1.0 must be 0"),
        ("walking: {integrator: {mode: windup}}",
         r"walking.integrator.mode='windup' is not one of \('naive', 'bounded'\)"),
        ("walking: {mitigation: {mode: fast}}", r"walking.mitigation.mode='fast' is not one of"),
        ("walking: {actual_com: guess}", r"walking.actual_com='guess' is not one of \('ik', 'measured'\)"),
        ("walking: {ik: {foot_task: toes}}", r"walking.ik.foot_task='toes' is not one of"),
        ("walking: {robot: cardboard}", r"walking.robot='cardboard' is not one of \('physics', 'ideal'\)"),
    ],
)
def test_bad_walking_input_is_one_clear_error_at_load(text, message):
    with pytest.raises(ScenarioError, match=message):
        load_scenario_text("controller: walking\n" + text)


def test_scenario_yaml_round_trip():
    """Every built-in scenario dumps to YAML (the results folder's scenario.yaml) and loads back
    to an equal scenario."""
    from pydrake.common.yaml import yaml_dump_typed

    from drake_limit_walk.experiments.scenario import builtin_scenarios

    for name in builtin_scenarios():
        sc = load_scenario(name)
        again = load_scenario_text(yaml_dump_typed(sc), source=name)
        assert yaml_dump_typed(again) == yaml_dump_typed(sc)


def test_recompute_baseline_counts_its_extra_solves():
    """The Tanaka et al. baseline ("recompute") solves the IK again when the torso moves faster
    than its threshold; the gap mitigation never does (one solve per tick by construction).

    Ideal robot, walk_forward, 2.5 s. With the default 0.4 m/s threshold the baseline never
    triggers in this walk (the torso moves at ~0.1-0.2 m/s); at 0.08 m/s it does. Measured:
    1.5 solves per tick, and the walk slows to 0.036 m/s over the last 1.5 s (the intermediate
    targets hold the COM back), where the gap method walks at 0.1 m/s with 1.0 solve per tick.
    """
    out = {}
    for mitigation, speed in (("gap", 0.4), ("recompute", 0.4), ("recompute", 0.08)):
        sc = _scenario()
        sc.walking.mitigation.mode, sc.walking.mitigation.recompute_body_speed = mitigation, speed
        sc.duration = 2.5
        r = run_scenario(sc, progress=False)
        out[mitigation, speed] = (float(r.logs["ik_solves"][1:, 0].mean()), r.metrics)
    assert out["gap", 0.4][0] == 1.0
    assert out["recompute", 0.4][0] == 1.0
    solves, m = out["recompute", 0.08]
    assert solves > 1.05
    assert m["mean_velocity_x_mps"] < out["gap", 0.4][1]["mean_velocity_x_mps"]
