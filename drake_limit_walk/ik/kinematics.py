"""The IK's kinematics backends: Drake's, and the same tree evaluated in compiled code (ours).

The LM iteration asks for the same few things at every step: the sole poses, the whole-body COM,
the torso attitude, the Jacobians of the sole corners and of the COM. With Drake's bindings each
is one or more Python -> C++ calls (SetPositions, EvalBodyPoseInWorld, CalcJacobian*), about
80 us an iteration on these machines, most of it call overhead, not arithmetic. Two backends
with one interface serve the tasks (`drake_limit_walk.ik.tasks`):

- `DrakeKinematics`: the plant's own functions on a scratch context (the reference).
- `TreeKinematics` (ours, the default, `IkConfig.kinematics = "compiled"`): the plant's
  kinematic tree read once from the `MultibodyPlant` at construction (every body's parent, its
  joint's fixed frames X_PF and X_CM, the revolute axes, masses and COMs) and evaluated by
  numba-compiled kernels: the forward kinematics of every body in one call (~2 us), the Jacobians
  of points and of the COM from the bodies' world poses and the joints' world axes and origins.
  No kinematics is written by hand per robot: any tree of revolute and weld joints under one
  quaternion floating base works, and ``tests/test_ik_kinematics.py`` checks poses, the COM and
  every Jacobian against Drake's at random configurations (to 1e-12).

Conventions (Drake's): positions q and velocities v in the plant's order; the floating base's
velocities are its angular velocity and its origin's velocity, both in the world frame, so a
point Q of body B moves, per unit of each IK variable, by w x (p_Q - p_Bo) (base angular),
the unit vector (base translational), a_j x (p_Q - o_j) (revolute joint j with world axis a_j
through o_j, when B is j's child or below it). The COM's Jacobian column of joint j is
(M_j / M) a_j x (c_j - o_j), with M_j and c_j the mass and COM of the subtree j moves.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex, JacobianWrtVariable

from drake_limit_walk.ik.config import KINEMATICS_BACKENDS

__all__ = ["KINEMATICS_BACKENDS", "DrakeKinematics", "TreeKinematics", "make_kinematics"]


# Joint kinds of the compiled tree.
_WELD, _REVOLUTE, _FLOATING = 0, 1, 2
# Column kinds of the IK's variables.
_BASE_ANGULAR, _BASE_TRANSLATIONAL, _JOINT = 0, 1, 2


class DrakeKinematics:
    """The reference backend: Drake's functions on a scratch context of ``plant``."""

    def __init__(self, plant: MultibodyPlant, columns: np.ndarray):
        self.plant = plant
        self.context = plant.CreateDefaultContext()
        self.columns = np.asarray(columns)
        self._world = plant.world_frame()
        self._zero3 = np.zeros(3)

    def body(self, body):
        """A handle of ``body`` for `pose` and `origin_spatial_jacobian`."""
        return body

    def point_set(self, body, p_BQ: np.ndarray):
        """A handle of the points p_BQ (3 x n, body frame) of ``body`` for `points_jacobian`."""
        return body.body_frame(), np.array(p_BQ, float)

    def set_positions(self, q: np.ndarray) -> None:
        self.plant.SetPositions(self.context, q)

    def positions(self) -> np.ndarray:
        return self.plant.GetPositions(self.context)

    def pose(self, body) -> np.ndarray:
        """X_WB as a 3 x 4 array [R p]."""
        return self.plant.EvalBodyPoseInWorld(self.context, body).GetAsMatrix34()

    def com(self) -> np.ndarray:
        return self.plant.CalcCenterOfMassPositionInWorld(self.context)

    def points_jacobian(self, points, out: np.ndarray) -> None:
        """Translational Jacobian of a `point_set` into ``out`` (3n x cols), rows point by point
        (x, y, z of point 0, then point 1, ...)."""
        frame, p_BQ = points
        J = self.plant.CalcJacobianTranslationalVelocity(
            self.context, JacobianWrtVariable.kV, frame, p_BQ, self._world, self._world)
        out[:] = J[:, self.columns]

    def origin_spatial_jacobian(self, body, out: np.ndarray) -> None:
        """Spatial Jacobian of the body origin (rows: angular 3, translational 3) into ``out``."""
        J = self.plant.CalcJacobianSpatialVelocity(
            self.context, JacobianWrtVariable.kV, body.body_frame(), self._zero3, self._world,
            self._world)
        out[:] = J[:, self.columns]

    def com_jacobian(self, out: np.ndarray) -> None:
        J = self.plant.CalcJacobianCenterOfMassTranslationalVelocity(
            self.context, JacobianWrtVariable.kV, self._world, self._world)
        out[:] = J[:, self.columns]


class TreeKinematics:
    """The plant's tree in compiled kernels (ours; see the module docstring). Same interface as
    `DrakeKinematics`; ``set_positions`` evaluates every body's pose and the COM at once."""

    def __init__(self, plant: MultibodyPlant, columns: np.ndarray):
        self.plant = plant
        self.columns = np.asarray(columns)
        context = plant.CreateDefaultContext()
        # Bodies in topological order (parents first); row 0 is the world.
        order = _topological_bodies(plant)
        row = {int(b): i for i, b in enumerate(order)}
        n = len(order)
        self._row = row
        self._parent = np.zeros(n, np.int64)
        self._kind = np.zeros(n, np.int64)
        self._q_start = np.zeros(n, np.int64)
        self._X_PF = np.zeros((n, 3, 4))
        self._X_MC = np.zeros((n, 3, 4))
        self._axis = np.zeros((n, 3))
        self._mass = np.zeros(n)
        self._p_BBcm = np.zeros((n, 3))
        joint_of_child = {}
        for index in plant.GetJointIndices():
            joint = plant.get_joint(index)
            joint_of_child[int(joint.child_body().index())] = joint
        v_of_row = {}
        for i, b in enumerate(order[1:], start=1):
            body = plant.get_body(b)
            joint = joint_of_child[int(b)]
            kind = {"weld": _WELD, "revolute": _REVOLUTE, "quaternion_floating": _FLOATING}.get(
                joint.type_name())
            if kind is None:
                raise ValueError(f"joint {joint.name()!r} is a {joint.type_name()} joint; the compiled "
                                 "IK kinematics handles weld, revolute and quaternion_floating "
                                 "(use ik.kinematics=drake)")
            self._parent[i] = row[int(joint.parent_body().index())]
            self._kind[i] = kind
            self._q_start[i] = joint.position_start()
            self._X_PF[i] = joint.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix34()
            self._X_MC[i] = joint.frame_on_child().GetFixedPoseInBodyFrame().inverse().GetAsMatrix34()
            if kind == _REVOLUTE:
                self._axis[i] = joint.revolute_axis()
            if kind != _WELD:
                v_of_row[joint.velocity_start()] = (kind, i)
            self._mass[i] = body.get_mass(context)
            self._p_BBcm[i] = body.CalcCenterOfMassInBodyFrame(context)
        self._total_mass = float(self._mass.sum())
        # ancestor[j, b]: body row b is row j or below it (row j's joint moves b).
        self._ancestor = np.zeros((n, n), np.bool_)
        for b in range(1, n):
            a = b
            while a > 0:
                self._ancestor[a, b] = True
                a = self._parent[a]
        # The IK's columns: which kind of variable each is, and of which body.
        self._col_kind = np.zeros(len(self.columns), np.int64)
        self._col_axis = np.zeros(len(self.columns), np.int64)
        self._col_row = np.zeros(len(self.columns), np.int64)
        floating = {start: i for start, (kind, i) in v_of_row.items() if kind == _FLOATING}
        for c, v in enumerate(self.columns.tolist()):
            for start, i in floating.items():
                if start <= v < start + 6:
                    k = v - start
                    self._col_kind[c] = _BASE_ANGULAR if k < 3 else _BASE_TRANSLATIONAL
                    self._col_axis[c], self._col_row[c] = k % 3, i
                    break
            else:
                if v not in v_of_row:
                    raise ValueError(f"velocity {v} is not a revolute joint or a floating base's")
                self._col_kind[c], self._col_row[c] = _JOINT, v_of_row[v][1]
        self._R = np.zeros((n, 3, 3))
        self._p = np.zeros((n, 3))
        self._a = np.zeros((n, 3))  # world axis of each row's joint
        self._o = np.zeros((n, 3))  # world origin of each row's joint
        self._c = np.zeros((n, 3))  # world COM of each body
        self._subtree = np.zeros((n, 4))  # sum of m c (3) and m over each row's subtree
        self._q = np.zeros(plant.num_positions())
        self._com = np.zeros(3)
        self._pose34 = np.zeros((n, 3, 4))
        self.set_positions(plant.GetPositions(context))

    def body(self, body) -> int:
        """A handle of ``body`` (its row in the tree)."""
        return self._row[int(body.index())]

    def point_set(self, body, p_BQ: np.ndarray):
        """A handle of the points p_BQ (3 x n, body frame) of ``body``."""
        return self.body(body), np.ascontiguousarray(np.asarray(p_BQ, float).T)

    def set_positions(self, q: np.ndarray) -> None:
        self._q[:] = q
        _forward(self._q, self._parent, self._kind, self._q_start, self._X_PF, self._X_MC,
                 self._axis, self._mass, self._p_BBcm, self._R, self._p, self._a, self._o,
                 self._c, self._subtree, self._com, self._pose34)

    def positions(self) -> np.ndarray:
        return self._q

    def pose(self, body: int) -> np.ndarray:
        """X_WB as a 3 x 4 array [R p] (a view, valid until the next `set_positions`)."""
        return self._pose34[body]

    def com(self) -> np.ndarray:
        return self._com

    def points_jacobian(self, points, out: np.ndarray) -> None:
        row, p_BQ = points
        _points_jacobian(row, p_BQ, self._R, self._p, self._a, self._o, self._ancestor,
                         self._col_kind, self._col_axis, self._col_row, out)

    def origin_spatial_jacobian(self, body: int, out: np.ndarray) -> None:
        _origin_spatial_jacobian(body, self._p, self._a, self._o, self._ancestor, self._col_kind,
                                 self._col_axis, self._col_row, out)

    def com_jacobian(self, out: np.ndarray) -> None:
        _com_jacobian(self._com, self._total_mass, self._p, self._a, self._o, self._subtree,
                      self._col_kind, self._col_axis, self._col_row, out)


def make_kinematics(backend: str, plant: MultibodyPlant, columns: np.ndarray):
    """The backend named ``backend`` (one of `KINEMATICS_BACKENDS`)."""
    if backend == "compiled":
        return TreeKinematics(plant, columns)
    if backend == "drake":
        return DrakeKinematics(plant, columns)
    raise ValueError(f"kinematics={backend!r} must be one of {KINEMATICS_BACKENDS}")


def _topological_bodies(plant: MultibodyPlant) -> list[BodyIndex]:
    """Every body, parents before children (the world first)."""
    children: dict[int, list] = {}
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        children.setdefault(int(joint.parent_body().index()), []).append(joint.child_body().index())
    order, stack = [], [plant.world_body().index()]
    while stack:
        b = stack.pop(0)
        order.append(b)
        stack.extend(children.get(int(b), []))
    if len(order) != plant.num_bodies():
        raise ValueError("the plant's bodies do not form one tree under the world")
    return order


# ---------------------------------------------------------------------------------------------
# Compiled kernels (no Python objects inside; arrays in, arrays out).

@njit(cache=True)
def _mm(A, B, out):  # pragma: no cover - compiled
    """out = A[:3, :3] @ B[:3, :3] (explicit loops: no BLAS call for 3 x 3)."""
    for r in range(3):
        for k in range(3):
            out[r, k] = A[r, 0] * B[0, k] + A[r, 1] * B[1, k] + A[r, 2] * B[2, k]


@njit(cache=True)
def _mv(A, x, out):  # pragma: no cover - compiled
    """out = A[:3, :3] @ x."""
    for r in range(3):
        out[r] = A[r, 0] * x[0] + A[r, 1] * x[1] + A[r, 2] * x[2]


@njit(cache=True)
def _forward(q, parent, kind, q_start, X_PF, X_MC, axis, mass, p_BBcm, R, p, a, o, c, subtree,
             com, pose34):  # pragma: no cover - compiled
    n = parent.shape[0]
    R_WF = np.zeros((3, 3))
    R_FM = np.zeros((3, 3))
    R_WM = np.zeros((3, 3))
    t3 = np.zeros(3)
    p_FM = np.zeros(3)
    for k in range(3):
        for m in range(3):
            R[0, k, m] = 1.0 if k == m else 0.0
        p[0, k] = 0.0
    for i in range(1, n):
        P = parent[i]
        # X_WF = X_WP X_PF
        _mm(R[P], X_PF[i], R_WF)
        _mv(R[P], X_PF[i, :, 3], t3)
        for k in range(3):
            o[i, k] = p[P, k] + t3[k]
        # X_FM(q)
        for k in range(3):
            p_FM[k] = 0.0
            for m in range(3):
                R_FM[k, m] = 1.0 if k == m else 0.0
        if kind[i] == _REVOLUTE:
            x, y, z = axis[i, 0], axis[i, 1], axis[i, 2]
            th = q[q_start[i]]
            s, ct = np.sin(th), np.cos(th)
            t = 1.0 - ct
            R_FM[0, 0] = ct + t * x * x
            R_FM[0, 1] = t * x * y - s * z
            R_FM[0, 2] = t * x * z + s * y
            R_FM[1, 0] = t * x * y + s * z
            R_FM[1, 1] = ct + t * y * y
            R_FM[1, 2] = t * y * z - s * x
            R_FM[2, 0] = t * x * z - s * y
            R_FM[2, 1] = t * y * z + s * x
            R_FM[2, 2] = ct + t * z * z
        elif kind[i] == _FLOATING:
            j = q_start[i]
            w, x, y, z = q[j], q[j + 1], q[j + 2], q[j + 3]
            s = 2.0 / (w * w + x * x + y * y + z * z)
            R_FM[0, 0] = 1.0 - s * (y * y + z * z)
            R_FM[0, 1] = s * (x * y - w * z)
            R_FM[0, 2] = s * (x * z + w * y)
            R_FM[1, 0] = s * (x * y + w * z)
            R_FM[1, 1] = 1.0 - s * (x * x + z * z)
            R_FM[1, 2] = s * (y * z - w * x)
            R_FM[2, 0] = s * (x * z - w * y)
            R_FM[2, 1] = s * (y * z + w * x)
            R_FM[2, 2] = 1.0 - s * (x * x + y * y)
            p_FM[0], p_FM[1], p_FM[2] = q[j + 4], q[j + 5], q[j + 6]
        _mv(R_WF, axis[i], a[i])
        # X_WM = X_WF X_FM, then X_WC = X_WM X_MC.
        _mm(R_WF, R_FM, R_WM)
        _mv(R_WF, p_FM, t3)
        for k in range(3):
            t3[k] += o[i, k]
        _mm(R_WM, X_MC[i], R[i])
        _mv(R_WM, X_MC[i, :, 3], p[i])
        for k in range(3):
            p[i, k] += t3[k]
        _mv(R[i], p_BBcm[i], c[i])
        for k in range(3):
            c[i, k] += p[i, k]
            for m in range(3):
                pose34[i, k, m] = R[i, k, m]
            pose34[i, k, 3] = p[i, k]
    # Subtree sums of m c and m (children come after parents: accumulate backwards).
    for i in range(n):
        for k in range(3):
            subtree[i, k] = mass[i] * c[i, k]
        subtree[i, 3] = mass[i]
    for i in range(n - 1, 0, -1):
        P = parent[i]
        if P > 0:
            for k in range(4):
                subtree[P, k] += subtree[i, k]
    total = 0.0
    for k in range(3):
        com[k] = 0.0
    for i in range(1, n):
        total += mass[i]
        for k in range(3):
            com[k] += mass[i] * c[i, k]
    for k in range(3):
        com[k] /= total


@njit(cache=True)
def _cross_into(u, r, out, row, col):  # pragma: no cover - compiled
    out[row, col] = u[1] * r[2] - u[2] * r[1]
    out[row + 1, col] = u[2] * r[0] - u[0] * r[2]
    out[row + 2, col] = u[0] * r[1] - u[1] * r[0]


@njit(cache=True)
def _point_columns(b, P, row, p, a, o, ancestor, col_kind, col_axis, col_row, out):  # pragma: no cover
    unit = np.zeros(3)
    r = np.zeros(3)
    for c in range(col_kind.shape[0]):
        kind, base = col_kind[c], col_row[c]
        if kind == _JOINT:
            if ancestor[base, b]:
                for k in range(3):
                    r[k] = P[k] - o[base, k]
                _cross_into(a[base], r, out, row, c)
            else:
                out[row, c] = 0.0
                out[row + 1, c] = 0.0
                out[row + 2, c] = 0.0
        elif kind == _BASE_ANGULAR:
            unit[:] = 0.0
            unit[col_axis[c]] = 1.0
            for k in range(3):
                r[k] = P[k] - p[base, k]
            if ancestor[base, b]:
                _cross_into(unit, r, out, row, c)
            else:
                out[row, c] = 0.0
                out[row + 1, c] = 0.0
                out[row + 2, c] = 0.0
        else:
            for k in range(3):
                out[row + k, c] = 1.0 if (k == col_axis[c] and ancestor[base, b]) else 0.0


@njit(cache=True)
def _points_jacobian(b, p_BQ, R, p, a, o, ancestor, col_kind, col_axis, col_row, out):  # pragma: no cover
    P = np.zeros(3)
    for i in range(p_BQ.shape[0]):
        _mv(R[b], p_BQ[i], P)
        for k in range(3):
            P[k] += p[b, k]
        _point_columns(b, P, 3 * i, p, a, o, ancestor, col_kind, col_axis, col_row, out)


@njit(cache=True)
def _origin_spatial_jacobian(b, p, a, o, ancestor, col_kind, col_axis, col_row, out):  # pragma: no cover
    # Angular rows: the joint axes of b's ancestors; the base's angular velocity itself.
    for c in range(col_kind.shape[0]):
        kind, base = col_kind[c], col_row[c]
        for k in range(3):
            if kind == _JOINT:
                out[k, c] = a[base, k] if ancestor[base, b] else 0.0
            elif kind == _BASE_ANGULAR:
                out[k, c] = 1.0 if (k == col_axis[c] and ancestor[base, b]) else 0.0
            else:
                out[k, c] = 0.0
    _point_columns(b, p[b], 3, p, a, o, ancestor, col_kind, col_axis, col_row, out)


@njit(cache=True)
def _com_jacobian(com, total_mass, p, a, o, subtree, col_kind, col_axis, col_row, out):  # pragma: no cover
    r = np.zeros(3)
    unit = np.zeros(3)
    for c in range(col_kind.shape[0]):
        kind, base = col_kind[c], col_row[c]
        if kind == _JOINT:
            m = subtree[base, 3]
            for k in range(3):
                r[k] = (subtree[base, k] - m * o[base, k]) / total_mass
            _cross_into(a[base], r, out, 0, c)
        elif kind == _BASE_ANGULAR:
            # The base moves everything below it: here the whole robot.
            m = subtree[base, 3]
            unit[:] = 0.0
            unit[col_axis[c]] = 1.0
            for k in range(3):
                r[k] = (subtree[base, k] - m * p[base, k]) / total_mass
            _cross_into(unit, r, out, 0, c)
        else:
            m = subtree[base, 3] / total_mass
            for k in range(3):
                out[k, c] = m if k == col_axis[c] else 0.0
