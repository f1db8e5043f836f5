"""`ReferenceComIntegrator`: the referential COM from the designed ZMP and vertical force.

    zmp ──────────────────►┌────────────────────────┐──► desired_com_position   dp[k]
    vertical_force ───────►│ ReferenceComIntegrator │──► desired_com_velocity   dv[k]
    actual_com_position ──►│  naive | bounded       │──► feedback_com_position
    actual_com_velocity ──►└────────────────────────┘──► feedback_com_velocity

Every tick k (semi-implicit Euler, paper eqs. 8-9), with a from the COM-ZMP model (eqs. 1-3)
evaluated at the *base* state (p_b, v_b):

    a      = [zeta^2 (x_b - x_Z), zeta^2 (y_b - y_Z), f_z / m - g],  zeta^2 = f_z / (m (z_b - z_Z))
    dv[k]  = v_b + a dt
    dp[k]  = p_b + dv[k] dt

- ``naive``: (p_b, v_b) = (dp[k-1], dv[k-1]): the integrator runs on its own state. When the
  robot saturates, the feedback loop is broken and dp winds up (paper Fig. 3a, c).
- ``bounded``: (p_b, v_b) = (p[k-1], v[k-1]), the actual COM: the integrator restarts from the
  actual state each tick. At the limit v -> 0, so dp stays at p_lim + a_lim dt^2 (eq. 9).

`desired_com_*` read the state only (no algebraic loop through the IK). `feedback_com_*` are
the base state (p_b, v_b) used at the next update: the walking controller designs its ZMP from
the same state the integrator integrates, so the pair is one consistent COM-ZMP model.
Which "actual COM" is fed in (the IK's achieved COM or the measured one) is the diagram's
choice (`WalkingConfig.actual_com`).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from drake_limit_walk.com_zmp import GRAVITY, com_acceleration

INTEGRATOR_MODES = ("naive", "bounded")


class ReferenceComIntegrator(LeafSystem):
    """Integrates the referential COM (eqs. 8-9), naive or bounded.

    Input ports:
        zmp: designed ZMP p_Z (projected into S) [m], world.
        vertical_force: f_z [N].
        actual_com_position: p[k-1] [m].
        actual_com_velocity: v[k-1] [m/s].
    Output ports:
        desired_com_position: dp[k] [m] (state).
        desired_com_velocity: dv[k] [m/s] (state).
        feedback_com_position, feedback_com_velocity: the base state (p_b, v_b) [m, m/s].
    """

    def __init__(self, mode: str, *, mass: float, period: float, initial_com: np.ndarray,
                 offset: float = 0.0, gravity: float = GRAVITY):
        super().__init__()
        if mode not in INTEGRATOR_MODES:
            raise ValueError(f"integrator={mode!r} is not one of {INTEGRATOR_MODES}")
        if not period > 0:
            raise ValueError(f"integrator period={period!r} must be positive")
        self.mode, self.mass, self.period, self.gravity = mode, mass, period, gravity
        self._zmp = self.DeclareVectorInputPort("zmp", 3)
        self._fz = self.DeclareVectorInputPort("vertical_force", 1)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        self._v = self.DeclareVectorInputPort("actual_com_velocity", 3)
        self._state = self.DeclareDiscreteState(
            np.concatenate([np.asarray(initial_com, float), np.zeros(3)])
        )
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        ticket = {self.discrete_state_ticket(self._state)}
        self.DeclareVectorOutputPort(
            "desired_com_position", 3, lambda c, o: o.SetFromVector(self._x(c)[:3]),
            prerequisites_of_calc=ticket)
        self.DeclareVectorOutputPort(
            "desired_com_velocity", 3, lambda c, o: o.SetFromVector(self._x(c)[3:]),
            prerequisites_of_calc=ticket)
        base_ticket = ticket if mode == "naive" else {self._p.ticket(), self._v.ticket()}
        self.DeclareVectorOutputPort(
            "feedback_com_position", 3, lambda c, o: o.SetFromVector(self.base_state(c)[0]),
            prerequisites_of_calc=base_ticket)
        self.DeclareVectorOutputPort(
            "feedback_com_velocity", 3, lambda c, o: o.SetFromVector(self.base_state(c)[1]),
            prerequisites_of_calc=base_ticket)

    def _x(self, context: Context) -> np.ndarray:
        return context.get_discrete_state(self._state).value()

    def base_state(self, context: Context) -> tuple[np.ndarray, np.ndarray]:
        """(p_b, v_b): own state (naive) or the actual COM inputs (bounded)."""
        if self.mode == "naive":
            x = self._x(context)
            return x[:3].copy(), x[3:].copy()
        return np.array(self._p.Eval(context)), np.array(self._v.Eval(context))

    def step(self, p_b: np.ndarray, v_b: np.ndarray, zmp: np.ndarray, fz: float):
        """One semi-implicit Euler step of eqs. 8-9 from the base state; returns (dp, dv, a)."""
        a = com_acceleration(p_b, zmp, fz, self.mass, self.gravity)
        dv = v_b + a * self.period
        dp = p_b + dv * self.period
        return dp, dv, a

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        p_b, v_b = self.base_state(context)
        zmp = self._zmp.Eval(context)
        fz = float(self._fz.Eval(context)[0])
        if not (np.all(np.isfinite(zmp)) and np.isfinite(fz)):
            raise ValueError(f"ReferenceComIntegrator: zmp={zmp.tolist()}, vertical_force={fz} not finite")
        dp, dv, _ = self.step(p_b, v_b, zmp, fz)
        discrete_state.set_value(self._state, np.concatenate([dp, dv]))

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        # Start at the actual COM, at rest.
        discrete_state.set_value(self._state, np.concatenate([self._p.Eval(context), np.zeros(3)]))
