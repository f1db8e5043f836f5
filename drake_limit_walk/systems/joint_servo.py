"""`JointServo`: PD joint control with the torque limits of mighty's DC motors.

    desired_joint_positions ──►┌────────────┐
    desired_joint_velocities ─►│ JointServo │──► actuation
    measured_state ───────────►└────────────┘

Per actuated joint i (actuator order of the plant):

    τ_pd = kp_i (q_d − q) + kd_i (v_d − v)
    τ    = clip(τ_pd, τ_lo(v), τ_hi(v))

with the motor's limits, τ_s = G k V_max / R (the stall torque, the SDF effort limit) and
ω_0 = V_max / (G k) (the no-load speed, the SDF velocity limit):

    τ_hi(v) = min(τ_s,  G k (V_max − G k v) / R) = min(τ_s,  τ_s (1 − v / ω_0))
    τ_lo(v) = max(−τ_s, −G k (V_max + G k v) / R) = max(−τ_s, −τ_s (1 + v / ω_0))

So driving torque (same sign as v) follows the back-EMF line G k (V_max − G k |v|) / R, and
braking torque is capped at the stall torque. This is what a ±V_max H-bridge with a current
limit at stall current delivers. A joint whose actuator has no effort limit is not clipped.

Two implementations of this one law (``JointServoConfig.implementation``):

- ``"plant"`` (ours): MultibodyPlant's own PD controllers on the actuators
  (C++, implicit in the SAP-family solvers, the effort limit = stall torque applied by the plant)
  plus a joint damping b = τ_s / ω_0 = G²k²/R (the motor's back-EMF as a viscous term). The block
  then only turns the targets into the plant's desired state [q_d; v_d'], with the PD's damping
  gain kd' = kd − b and v_d' = kd v_d / kd', so that in the linear range
  kd' (v_d' − v) − b v = kd (v_d − v): the same PD law. Driving saturation is the same line
  τ_s − b v; **what changes**: braking torque may exceed the stall torque by b |v| (a voltage-
  saturated motor without the current limit). Its output reads only the targets (which change
  at the control rate), so Drake caches it between control ticks: no Python at the plant rate.
- ``"python"`` (default): the law above computed here at every plant step (the reference; the
  braking cap at stall included), output ``actuation`` into the plant's actuation input.

Measured (benchmarks/walk_benchmark.py): the "plant" servo is not faster here: SAP's PD
constraints cost about what this block's Python costs at 1 kHz (~7 % of a standing run), so the
default stays the reference law; "plant" is kept, tested, for drake versions or machines where
the balance differs.

Ports by implementation:

- ``plant``: in desired_joint_positions, desired_joint_velocities (optional); out desired_state
  [q_d; v_d'] (to the plant's desired-state input).
- ``python``: in desired_joint_positions, desired_joint_velocities (optional), measured_state;
  out actuation (to the plant's actuation input).

`ConfigurePlantPd` sets the plant's gains and damping (before ``Finalize``; `MakePhysicsRobot`
passes it to `AddRobotPlant`). `desired_joint_velocities` may be left unconnected (zero).
"""


import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, PdControllerGains
from pydrake.systems.framework import BasicVector, Context, LeafSystem, ValueProducer

SERVO_IMPLEMENTATIONS = ("plant", "python")


@dc.dataclass
class JointServoConfig:
    """PD gains. Leg and arm joints share them unless overridden by joint name."""

    # Proportional gain [N m / rad].
    kp: float = 400.0
    # Derivative gain [N m s / rad].
    kd: float = 4.0
    # Per-joint overrides, joint name -> [kp, kd].
    overrides: dict[str, list[float]] = dc.field(default_factory=dict)
    # Apply the motors' torque limits (stall and back-EMF). Off only for diagnosis.
    motor_limits: bool = True
    # "python": this block's torque at every plant step (the reference law) | "plant":
    # MultibodyPlant's PD controllers + back-EMF damping (C++; ours). See the module docstring.
    implementation: str = "python"
    # Walking loop: feed the IK's joint velocities (q_d change per period) to the D term, so the
    # damping does not resist the commanded motion (ours; the hold diagram has none to feed).
    velocity_feedforward: bool = True

    def validate(self, joint_names: list[str] | None = None) -> None:
        if self.implementation not in SERVO_IMPLEMENTATIONS:
            raise ValueError(f"servo.implementation={self.implementation!r} is not one of "
                             f"{SERVO_IMPLEMENTATIONS}")
        for name, value in (("kp", self.kp), ("kd", self.kd)):
            if not np.isfinite(value) or value < 0:
                raise ValueError(f"servo.{name}={value!r} must be a finite number >= 0")
        for joint, gains in self.overrides.items():
            if joint_names is not None and joint not in joint_names:
                raise ValueError(
                    f"servo.overrides: unknown joint {joint!r}; actuated joints are {joint_names}"
                )
            if len(gains) != 2 or not all(np.isfinite(g) and g >= 0 for g in gains):
                raise ValueError(f"servo.overrides[{joint!r}]={gains!r} must be [kp >= 0, kd >= 0]")


class JointServo(LeafSystem):
    """PD servo on every actuated joint with the motors' torque limits.

    Input ports:
        desired_joint_positions: q_d, actuator order [rad].
        desired_joint_velocities: v_d, actuator order [rad/s] (optional; zero if unconnected).
        measured_state: the plant state [q; v].
    Output ports:
        actuation: joint torques, actuator order [N m].
        torque_saturated: 1 where the PD torque was clipped by the motor's limits this step, else 0
            (actuator order; ``implementation == "python"`` only).
    """

    def __init__(self, plant: MultibodyPlant, config: JointServoConfig | None = None):
        super().__init__()
        config = config or JointServoConfig()
        actuators = [plant.get_joint_actuator(a) for a in plant.GetJointActuatorIndices()]
        self.joint_names = [a.joint().name() for a in actuators]
        config.validate(self.joint_names)
        n = len(actuators)
        self._nq = plant.num_positions()
        self._q_index = np.array([a.joint().position_start() for a in actuators], dtype=int)
        self._v_index = np.array([a.joint().velocity_start() for a in actuators], dtype=int)
        # Gains, stall torque [N m] and no-load speed [rad/s] per joint (inf: no limit), and the
        # back-EMF slope b = stall / no-load speed [N m s/rad] (0 where unlimited).
        self.kp, self.kd, self.stall_torque, self.no_load_speed, self.back_emf_damping = (
            _motor_constants(actuators, config))
        self.implementation = config.implementation
        if self.implementation == "plant":
            # The plant PD's damping gain and the v_d scale.
            self.plant_kd, self._v_d_scale = _plant_pd_gains(self.kd, self.back_emf_damping,
                                                             self.joint_names)
        self._desired_q = self.DeclareVectorInputPort("desired_joint_positions", n)
        self._desired_v = self.DeclareVectorInputPort("desired_joint_velocities", n)
        if self.implementation == "python":
            self._state = self.DeclareVectorInputPort(
                "measured_state", plant.num_positions() + plant.num_velocities()
            )
            # The PD torque and its limits once per context, for both outputs (so the log's read of
            # the saturation before a plant step is the evaluation that step's actuation reuses).
            self._torque = self.DeclareCacheEntry(
                "torque_and_limits", ValueProducer(
                    allocate=lambda: AbstractValue.Make((np.zeros(n), np.zeros(n), np.zeros(n))),
                    calc=lambda c, v: v.set_value(self._unclipped_and_limits(c))),
                {self.all_input_ports_ticket()})
            self.DeclareVectorOutputPort("actuation", n, self._calc_actuation, {self._torque.ticket()})
            self.DeclareVectorOutputPort("torque_saturated", n, self._calc_saturated, {self._torque.ticket()})
        else:
            self.DeclareVectorOutputPort(
                "desired_state", 2 * n, self._calc_desired_state,
                prerequisites_of_calc={self._desired_q.ticket(), self._desired_v.ticket()})

    def _calc_desired_state(self, context: Context, output: BasicVector) -> None:
        q_d = self._desired_q.Eval(context)
        v_d = self._desired_v.Eval(context) if self._desired_v.HasValue(context) else 0.0
        output.SetFromVector(np.concatenate([q_d, self._v_d_scale * v_d]))

    def torque_limits(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper torque limits [N m] at joint speeds v [rad/s] (see module docs)."""
        ts, w0 = self.stall_torque, self.no_load_speed
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = np.where(np.isfinite(w0) & (w0 > 0), v / w0, 0.0)
        hi = np.minimum(ts, ts * (1.0 - ratio))
        lo = np.maximum(-ts, -ts * (1.0 + ratio))
        # Unlimited joints: no clip (inf * 0 gives nan above).
        hi = np.where(np.isfinite(ts), hi, np.inf)
        lo = np.where(np.isfinite(ts), lo, -np.inf)
        return lo, hi

    def _unclipped_and_limits(self, context: Context):
        """(the PD torque before the motor's clip, its lower and upper limits) [N m]."""
        x = self._state.Eval(context)
        q = x[self._q_index]
        v = x[self._nq + self._v_index]
        q_d = self._desired_q.Eval(context)
        v_d = self._desired_v.Eval(context) if self._desired_v.HasValue(context) else 0.0
        tau = self.kp * (q_d - q) + self.kd * (v_d - v)
        # The limits of torque_limits(v), inlined: min(ts, ts - slope v), max(-ts, -ts - slope v).
        ts = self.stall_torque
        back_emf = self.back_emf_damping * v
        hi = np.minimum(ts, ts - back_emf)
        lo = np.maximum(-ts, -ts - back_emf)
        return tau, lo, hi

    def _calc_actuation(self, context: Context, output: BasicVector) -> None:
        tau, lo, hi = self._torque.Eval(context)
        output.SetFromVector(np.minimum(np.maximum(tau, lo), hi))

    def _calc_saturated(self, context: Context, output: BasicVector) -> None:
        tau, lo, hi = self._torque.Eval(context)
        output.SetFromVector(((tau > hi) | (tau < lo)).astype(float))


def _motor_constants(actuators, config: JointServoConfig):
    """Per actuator: kp, kd (overrides applied), stall torque, no-load speed, back-EMF slope b."""
    names = [a.joint().name() for a in actuators]
    gains = np.array([config.overrides.get(n, [config.kp, config.kd]) for n in names], float)
    stall = np.array([a.effort_limit() if config.motor_limits else np.inf for a in actuators])
    speed = np.array([abs(a.joint().velocity_upper_limits()[0]) for a in actuators])
    limited = np.isfinite(stall) & np.isfinite(speed) & (speed > 0)
    b = np.where(limited, stall / np.where(limited, speed, 1.0), 0.0)
    return gains[:, 0].copy(), gains[:, 1].copy(), stall, speed, b


def _plant_pd_gains(kd: np.ndarray, b: np.ndarray, joint_names: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(the plant PD's kd' = kd − b, the v_d scale kd / kd')."""
    kd_plant = kd - b
    for name, k, bb in zip(joint_names, kd, b):
        if k > 0 and not k > bb:
            raise ValueError(f"servo kd={k!r} of {name!r} must exceed its motor's back-EMF damping "
                             f"{bb:.3f} N m s/rad for servo.implementation='plant'")
    scale = np.where(kd_plant > 0, kd / np.where(kd_plant > 0, kd_plant, 1.0), 1.0)
    return kd_plant, scale


def ConfigurePlantPd(plant: MultibodyPlant, instance: ModelInstanceIndex,
                     config: JointServoConfig) -> None:
    """Gives every actuator of ``instance`` the PD gains (kp, kd − b) and its joint the damping b.

    Call before ``plant.Finalize()`` (e.g. as `AddRobotPlant`'s ``before_finalize``). With
    ``config.motor_limits`` False the effort limits are lifted and b = 0.
    """
    config.validate()
    # (GetJointActuatorIndices(instance) is empty before Finalize: filter all of them.)
    actuators = [plant.get_joint_actuator(a) for a in plant.GetJointActuatorIndices()
                 if plant.get_joint_actuator(a).model_instance() == instance]
    kp, kd, _, _, b = _motor_constants(actuators, config)
    kd_plant, _ = _plant_pd_gains(kd, b, [a.joint().name() for a in actuators])
    for actuator, p_gain, d_gain, damping in zip(actuators, kp, kd_plant, b):
        actuator.set_controller_gains(PdControllerGains(p=p_gain, d=d_gain))
        if not config.motor_limits:
            actuator.set_effort_limit(np.inf)
        actuator.joint().set_default_damping_vector([damping])
