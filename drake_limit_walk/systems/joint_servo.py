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

The block is direct-feedthrough and stateless; the plant samples its output every plant step,
so it runs at the plant rate. `desired_joint_velocities` may be left unconnected (zero).
"""


import dataclasses as dc

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, LeafSystem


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
    # Walking loop: feed the IK's joint velocities (q_d change per period) to the D term, so the
    # damping does not resist the commanded motion (ours; the hold diagram has none to feed).
    velocity_feedforward: bool = True

    def validate(self, joint_names: list[str] | None = None) -> None:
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
        self.kp = np.full(n, config.kp)
        self.kd = np.full(n, config.kd)
        for i, name in enumerate(self.joint_names):
            if name in config.overrides:
                self.kp[i], self.kd[i] = config.overrides[name]
        # Stall torque [N m] and no-load speed [rad/s] per joint (inf: no limit).
        self.stall_torque = np.array(
            [a.effort_limit() if config.motor_limits else np.inf for a in actuators]
        )
        self.no_load_speed = np.array(
            [abs(a.joint().velocity_upper_limits()[0]) for a in actuators]
        )
        # Precomputed for the hot path (evaluated every plant step).
        limited = np.isfinite(self.stall_torque) & np.isfinite(self.no_load_speed) & (self.no_load_speed > 0)
        self._limited = limited
        self._stall = np.where(np.isfinite(self.stall_torque), self.stall_torque, np.inf)
        self._slope = np.where(limited, self.stall_torque / np.where(limited, self.no_load_speed, 1.0), 0.0)
        self._desired_q = self.DeclareVectorInputPort("desired_joint_positions", n)
        self._desired_v = self.DeclareVectorInputPort("desired_joint_velocities", n)
        self._state = self.DeclareVectorInputPort(
            "measured_state", plant.num_positions() + plant.num_velocities()
        )
        self.DeclareVectorOutputPort("actuation", n, self._calc_actuation)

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

    def _calc_actuation(self, context: Context, output: BasicVector) -> None:
        x = self._state.Eval(context)
        q = x[self._q_index]
        v = x[self._nq + self._v_index]
        q_d = self._desired_q.Eval(context)
        v_d = self._desired_v.Eval(context) if self._desired_v.HasValue(context) else 0.0
        tau = self.kp * (q_d - q) + self.kd * (v_d - v)
        # The limits of torque_limits(v), inlined: min(ts, ts - slope v), max(-ts, -ts - slope v).
        back_emf = self._slope * v
        hi = np.minimum(self._stall, self._stall - back_emf)
        lo = np.maximum(-self._stall, -self._stall - back_emf)
        output.SetFromVector(np.minimum(np.maximum(tau, lo), hi))
