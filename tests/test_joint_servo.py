"""JointServo: PD law, motor torque limits (stall and back-EMF), and a step in a knee target."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput

from drake_limit_walk.robot.plant import (
    AddRobotPlant,
    RobotConfig,
    actuated_joint_names,
    nominal_joint_positions,
)
from drake_limit_walk.systems.joint_servo import JointServo, JointServoConfig


@pytest.fixture
def dut(plant):
    return JointServo(plant, JointServoConfig(kp=100.0, kd=2.0))


def _eval(dut, plant, q_err, v, v_d=None, port="actuation"):
    context = dut.CreateDefaultContext()
    n = plant.num_actuators()
    q_d = nominal_joint_positions(plant)
    x = plant.GetPositionsAndVelocities(plant.CreateDefaultContext())
    x = x.copy()
    q_index = [plant.GetJointByName(j).position_start() for j in dut.joint_names]
    v_index = [plant.num_positions() + plant.GetJointByName(j).velocity_start() for j in dut.joint_names]
    x[q_index] = q_d - q_err
    x[v_index] = v
    dut.GetInputPort("desired_joint_positions").FixValue(context, q_d)
    if v_d is not None:
        dut.GetInputPort("desired_joint_velocities").FixValue(context, v_d)
    dut.GetInputPort("measured_state").FixValue(context, x)
    assert n == len(dut.joint_names)
    return dut.GetOutputPort(port).Eval(context)


def test_pd_law_inside_limits(dut, plant):
    """Small errors: tau = kp (q_d - q) + kd (v_d - v) exactly (to 1e-12)."""
    n = plant.num_actuators()
    rng = np.random.default_rng(0)
    e, v, vd = rng.uniform(-1e-3, 1e-3, n), rng.uniform(-0.01, 0.01, n), rng.uniform(-0.01, 0.01, n)
    tau = _eval(dut, plant, e, v, vd)
    assert np.allclose(tau, 100.0 * e + 2.0 * (vd - v), atol=1e-12)


def test_saturates_at_stall_torque_with_sign(dut, plant):
    """At rest, a large error gives exactly +- the stall torque G k V / R, with the error's sign."""
    n = plant.num_actuators()
    stall = dut.stall_torque
    assert np.all(np.isfinite(stall)) and np.all(stall > 0)
    tau = _eval(dut, plant, np.full(n, 1.0), np.zeros(n))
    assert np.allclose(tau, stall)
    tau = _eval(dut, plant, np.full(n, -1.0), np.zeros(n))
    assert np.allclose(tau, -stall)


def test_saturation_output_flags_exactly_the_clipped_joints(dut, plant):
    """torque_saturated is 1 where the PD torque was clipped (stall or back-EMF line), else 0:
    small errors clip nothing; a 1 rad error at rest clips every joint; driving at 0.5 w0 a
    torque above the halved limit is clipped, one just below it is not."""
    n = plant.num_actuators()
    assert not _eval(dut, plant, np.full(n, 1e-4), np.zeros(n), port="torque_saturated").any()
    assert _eval(dut, plant, np.full(n, 1.0), np.zeros(n), port="torque_saturated").all()
    w = 0.5 * dut.no_load_speed
    limit = 0.5 * dut.stall_torque  # (kd w adds -2 w; the error supplies the rest)
    over = (limit * 1.01 + 2.0 * w) / 100.0
    under = (limit * 0.99 + 2.0 * w) / 100.0
    assert _eval(dut, plant, over, w, port="torque_saturated").all()
    assert not _eval(dut, plant, under, w, port="torque_saturated").any()


def test_back_emf_limits_driving_torque(dut, plant):
    """Moving at speed w in the driving direction: |tau| = G k (V - G k |w|) / R = stall (1 - w/w0).

    Braking (torque against the motion) stays capped at the stall torque.
    """
    n = plant.num_actuators()
    w0 = dut.no_load_speed
    w = 0.5 * w0
    # Joint moving at +w with the target far ahead (+): driving torque is halved.
    tau = _eval(dut, plant, np.full(n, 10.0), w)
    assert np.allclose(tau, dut.stall_torque * 0.5)
    # Moving at -w with the target ahead (+): braking, capped at stall.
    tau = _eval(dut, plant, np.full(n, 10.0), -w)
    assert np.allclose(tau, dut.stall_torque)
    # Faster than the no-load speed: the motor cannot drive at all (tau <= 0 in that direction).
    tau = _eval(dut, plant, np.full(n, 10.0), 1.2 * w0)
    assert np.all(tau <= 1e-12)
    # Knee motor numbers (RE-max24-belt): G k = 3.612 N m/A, V/(G k) = 6.645 rad/s.
    i = dut.joint_names.index("left_knee_flexion_joint")
    assert w0[i] == pytest.approx(24.0 / (120 * 3.01e-2), rel=1e-6)


def test_unknown_override_joint_is_clear_error(plant):
    with pytest.raises(ValueError, match="servo.overrides: unknown joint 'left_knee'"):
        JointServo(plant, JointServoConfig(overrides={"left_knee": [1.0, 0.1]}))


def test_knee_step_response_on_a_hanging_robot():
    """Knee target steps 20 -> 50 deg on the robot hung in the air (torso welded at 0.6 m).

    Measured with the default gains (kp 400 N m/rad, kd 4 N m s/rad) at the 1 ms plant step:
    10-90 % rise time 77 ms (the knee motor saturates at its 6.62 N m stall torque during the
    step), overshoot 0.8 %, steady error 0.08 deg (the shin's weight over kp). Bounds below
    leave room for integration details, not for a different behaviour.
    """
    builder = DiagramBuilder()
    robot = AddRobotPlant(builder, RobotConfig(welded_base_height=0.6))
    plant = robot.plant
    names = actuated_joint_names(plant)
    i = names.index("left_knee_flexion_joint")
    q_d = nominal_joint_positions(plant)
    q_d[i] = np.deg2rad(50)
    servo = builder.AddSystem(JointServo(plant, JointServoConfig()))
    source = builder.AddSystem(ConstantVectorSource(q_d))
    builder.Connect(source.get_output_port(), servo.GetInputPort("desired_joint_positions"))
    builder.Connect(plant.get_state_output_port(), servo.GetInputPort("measured_state"))
    builder.Connect(servo.GetOutputPort("actuation"), plant.get_actuation_input_port())
    state_log = LogVectorOutput(plant.get_state_output_port(), builder, 1e-3)
    tau_log = LogVectorOutput(servo.GetOutputPort("actuation"), builder, 1e-3)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    knee = plant.GetJointByName("left_knee_flexion_joint")
    knee.set_angle(plant_context, np.deg2rad(20))
    simulator.AdvanceTo(1.0)
    log = state_log.FindLog(context)
    t = log.sample_times()
    q = np.rad2deg(log.data()[knee.position_start()])
    r = (q - 20.0) / 30.0
    rise = t[np.argmax(r >= 0.9)] - t[np.argmax(r >= 0.1)]
    overshoot = (r.max() - 1.0) * 100
    tau = tau_log.FindLog(context).data()[i]
    assert 0.05 < rise < 0.10
    assert overshoot < 1.5
    assert abs(q[-1] - 50.0) < 0.3
    # The motor saturated: the servo never asked more than the stall torque.
    assert np.abs(tau).max() == pytest.approx(servo.stall_torque[i], rel=1e-9)


def test_plant_pd_servo_keeps_the_step_response():
    """servo.implementation="plant": the same knee step through MultibodyPlant's PD controllers
    (gains kp, kd - b; back-EMF as joint damping b = stall torque / no-load speed).

    Same bounds as the reference test above (rise 50-100 ms, overshoot < 1.5 %, steady error
    < 0.3 deg), and the two knee trajectories within 1 deg of each other at every millisecond
    (measured: see the module docstring of joint_servo; only braking beyond stall differs).
    """
    from drake_limit_walk.systems.joint_servo import ConfigurePlantPd

    trajectories = {}
    for implementation in ("python", "plant"):
        config = JointServoConfig(implementation=implementation)
        builder = DiagramBuilder()
        robot = AddRobotPlant(
            builder, RobotConfig(welded_base_height=0.6),
            before_finalize=(lambda p, inst: ConfigurePlantPd(p, inst, config))
            if implementation == "plant" else None)
        plant = robot.plant
        names = actuated_joint_names(plant)
        i = names.index("left_knee_flexion_joint")
        q_d = nominal_joint_positions(plant)
        q_d[i] = np.deg2rad(50)
        servo = builder.AddSystem(JointServo(plant, config))
        source = builder.AddSystem(ConstantVectorSource(q_d))
        builder.Connect(source.get_output_port(), servo.GetInputPort("desired_joint_positions"))
        if implementation == "plant":
            builder.Connect(servo.GetOutputPort("desired_state"),
                            plant.get_desired_state_input_port(robot.model_instance))
        else:
            builder.Connect(plant.get_state_output_port(), servo.GetInputPort("measured_state"))
            builder.Connect(servo.GetOutputPort("actuation"), plant.get_actuation_input_port())
        state_log = LogVectorOutput(plant.get_state_output_port(), builder, 1e-3)
        diagram = builder.Build()
        simulator = Simulator(diagram)
        context = simulator.get_mutable_context()
        knee = plant.GetJointByName("left_knee_flexion_joint")
        knee.set_angle(plant.GetMyMutableContextFromRoot(context), np.deg2rad(20))
        simulator.AdvanceTo(1.0)
        log = state_log.FindLog(context)
        trajectories[implementation] = (log.sample_times(), np.rad2deg(log.data()[knee.position_start()]))
    t, q = trajectories["plant"]
    r = (q - 20.0) / 30.0
    rise = t[np.argmax(r >= 0.9)] - t[np.argmax(r >= 0.1)]
    assert 0.05 < rise < 0.10
    assert (r.max() - 1.0) * 100 < 1.5
    assert abs(q[-1] - 50.0) < 0.3
    assert np.abs(q - trajectories["python"][1]).max() < 1.0
