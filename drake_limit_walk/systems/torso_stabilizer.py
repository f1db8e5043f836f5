"""`TorsoStabilizer`: an ankle strategy that keeps the real torso on the IK's plan.

    desired_joint_positions ──►┌────────────────┐
    ik_positions ─────────────►│ TorsoStabilizer│──► stabilized_joint_positions
    measured_state ───────────►│ (ankles of the │
    stepping_state ───────────►│  stance feet)  │
                               └────────────────┘

Beyond the paper (which was validated in a simplified dynamics environment): in MultibodyPlant
the robot follows the IK's joint angles, but the COM-ZMP model ignores the limbs' momentum and the
servo and the contact are compliant, so the real torso slowly pitches or rolls away from the
plan; the real ZMP then reaches a sole edge, the foot rotates and the robot falls (measured:
walking backward, the real COM ran 1 cm behind the heel of the stance foot in 0.6 s). This block
closes that loop at the ankles, the classic ankle strategy, without touching the kinematic plan
(so the IK's achieved COM stays the saturation the integrator needs):

    e      = rotation vector of R_torso,measured R_torso,plan^T, in the heading frame
    w      = measured torso angular velocity, in the heading frame
    pitch: every stance foot's ankle pitch  -= s_p (k_pitch e_y + d_pitch w_y)
    roll:  the single stance foot's ankle roll -= s_r (k_roll e_x + d_roll w_x)

with s_p, s_r = ±1 each joint's axis sign, read from the model (`ankle_axis_signs`): with the
sole fixed, +d of the joint turns the torso by s d about +y (pitch) or +x (roll). mighty: s_p = +1
for both ankles (flexion +: the toe rises), s_r = -1 left, +1 right (checked in the tests);
JVRC-1's pitch axes are the other way round (s_p = -1). Roll is
corrected in single support only: with both feet down, rolling both ankles alone would fight
the closed chain. Corrections are clipped to ``max_correction``.
Disabled, it passes q_d through.

It runs at the control rate: every period (after the IK's update) it stores the corrected q_d in
its discrete state, which the output reads; the servo, at the plant rate, reads that, so the
plant's steps do not evaluate the controller and the estimators.
"""


import dataclasses as dc
import math

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, LeafSystem

from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.robot.description import SIDES, robot_description
from drake_limit_walk.walking.state import SteppingOutput


@dc.dataclass
class TorsoStabilizerConfig:
    """Gains of the ankle strategy (see the module docstring)."""

    # On/off (off: q_d passes through).
    enabled: bool = True
    # Proportional gains [rad of ankle per rad of torso error].
    k_pitch: float = 0.5
    k_roll: float = 0.5
    # Derivative gains [rad per rad/s].
    d_pitch: float = 0.02
    d_roll: float = 0.02
    # Largest correction of one ankle joint [rad].
    max_correction: float = 0.2

    def validate(self) -> None:
        for f in dc.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool):
                continue
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"stabilizer.{f.name}={v!r} must be a finite number >= 0")


class TorsoStabilizer(LeafSystem):
    """Ankle corrections from the torso's attitude error against the IK's plan.

    Input ports:
        desired_joint_positions: the IK's joint targets, actuator order of ``plant`` [rad].
        ik_positions: the IK solution's full positions (of ``ik_plant``), for the planned torso.
        measured_state: the simulated plant's state [q; v].
        stepping_state: the walking controller's (`SteppingOutput`).
    Output ports:
        stabilized_joint_positions: q_d with the ankle corrections [rad].
    """

    def __init__(self, plant: MultibodyPlant, ik_plant: MultibodyPlant,
                 config: TorsoStabilizerConfig | None = None, *, period: float, offset: float,
                 initial_joint_positions: np.ndarray):
        super().__init__()
        self.config = config or TorsoStabilizerConfig()
        self.config.validate()
        names = [plant.get_joint_actuator(a).joint().name() for a in plant.GetJointActuatorIndices()]
        n = len(names)
        robot = robot_description(plant)
        self._pitch = [names.index(robot.side(s).leg.ankle_pitch) for s in SIDES]
        self._roll = [names.index(robot.side(s).leg.ankle_roll) for s in SIDES]
        self._signs = ankle_axis_signs(plant).tolist()  # [[s_p, s_r] per foot], Python floats for the tick
        root = robot.root_body
        body = plant.GetBodyByName(root)
        self._qb = body.floating_positions_start()
        self._vb = plant.num_positions() + body.floating_velocities_start_in_v()
        self._qb_ik = ik_plant.GetBodyByName(root).floating_positions_start()
        self._q_d = self.DeclareVectorInputPort("desired_joint_positions", n)
        self._q_ik = self.DeclareVectorInputPort("ik_positions", ik_plant.num_positions())
        self._state = self.DeclareVectorInputPort(
            "measured_state", plant.num_positions() + plant.num_velocities())
        self._stepping = self.DeclareVectorInputPort("stepping_state", len(SteppingOutput))
        self._out = self.DeclareDiscreteState(np.asarray(initial_joint_positions, float))
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._update)
        self.DeclareStateOutputPort("stabilized_joint_positions", self._out)

    @staticmethod
    def _rotation(quat_wxyz: np.ndarray) -> np.ndarray:
        w, x, y, z = quat_wxyz / np.linalg.norm(quat_wxyz)
        return np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ])

    def corrections(self, x: np.ndarray, q_ik: np.ndarray, stepping: np.ndarray) -> np.ndarray:
        """(pitch, roll) corrections per foot: array [[dp_left, dr_left], [dp_right, dr_right]],
        from the measured state x, the IK's positions q_ik and the stepping output."""
        cfg = self.config
        out = np.zeros((2, 2))
        if not cfg.enabled:
            return out
        R_plan = self._rotation(q_ik[self._qb_ik : self._qb_ik + 4])
        psi = math.atan2(R_plan[1, 0], R_plan[0, 0])
        c, s = math.cos(psi), math.sin(psi)
        to_heading = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
        R_meas = self._rotation(x[self._qb : self._qb + 4])
        e = to_heading @ rotation_error(R_meas, R_plan)
        w = to_heading @ x[self._vb : self._vb + 3]
        support, swinging = int(stepping[SteppingOutput.support]), stepping[SteppingOutput.swing] > 0.5
        pitch = cfg.k_pitch * e[1] + cfg.d_pitch * w[1]
        roll = cfg.k_roll * e[0] + cfg.d_roll * w[0]
        m = cfg.max_correction
        for i, side in enumerate((+1, -1)):
            stance = not swinging or support == side
            if not stance:
                continue
            s_pitch, s_roll = self._signs[i]
            out[i, 0] = np.clip(-s_pitch * pitch, -m, m)
            if swinging:
                out[i, 1] = np.clip(-s_roll * roll, -m, m)
        return out

    def _update(self, context: Context, discrete_state) -> None:
        q_d = np.array(self._q_d.Eval(context))
        corr = self.corrections(np.asarray(self._state.Eval(context)),
                                np.asarray(self._q_ik.Eval(context)),
                                np.asarray(self._stepping.Eval(context)))
        for i in range(2):
            q_d[self._pitch[i]] += corr[i, 0]
            q_d[self._roll[i]] += corr[i, 1]
        discrete_state.set_value(self._out, q_d)


def ankle_axis_signs(plant: MultibodyPlant) -> np.ndarray:
    """Per foot (left, right): [s_p, s_r], the sign of the torso's turn about +y (ankle pitch)
    and +x (ankle roll) when the joint moves +d with the sole fixed, at the model's zero posture."""
    robot = robot_description(plant)
    context = plant.CreateDefaultContext()
    q = plant.GetPositions(context)  # the zero posture (a plant's defaults may be a posture)
    for j in plant.GetJointIndices():
        if plant.get_joint(j).num_positions() == 1:
            q[plant.get_joint(j).position_start()] = 0.0
    plant.SetPositions(context, q)
    torso = plant.GetBodyByName(robot.root_body).body_frame()
    signs = np.zeros((2, 2))
    for i, side in enumerate(SIDES):
        sole = plant.GetFrameByName(robot.sole_frame_name(side))
        leg = robot.side(side).leg
        for j, (joint, axis) in enumerate(((leg.ankle_pitch, 1), (leg.ankle_roll, 0))):
            R0 = torso.CalcPose(context, sole).rotation().matrix()  # the torso seen from the sole
            plant.GetJointByName(joint).set_angle(context, 1e-3)
            R1 = torso.CalcPose(context, sole).rotation().matrix()
            plant.GetJointByName(joint).set_angle(context, 0.0)
            turn = rotation_error(R1, R0)  # the torso's turn, the sole fixed
            signs[i, j] = 1.0 if turn[axis] > 0 else -1.0
    return signs
