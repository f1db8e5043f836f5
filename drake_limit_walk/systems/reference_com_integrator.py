"""`ReferenceComIntegrator`: the referential COM from the designed ZMP and vertical force.

    zmp ──────────────────►┌────────────────────────┐
    vertical_force ───────►│ ReferenceComIntegrator │──► desired_com_position   dp[k]
    actual_com_position ──►│  naive | bounded       │──► desired_com_velocity   dv[k]
    actual_com_velocity ──►└────────────────────────┘

The paper's Fig. 2: the controller designs the inputs (p_Z, f_z) from the *actual* COM state, and
the integrator turns them into the referential COM. Every tick k (semi-implicit Euler, eqs. 8-9),
with the COM-ZMP model's acceleration (eqs. 1-3) at the actual COM p[k-1]:

    a = [zeta^2 (x - x_Z), zeta^2 (y - y_Z), f_z / m - g],  zeta^2 = f_z / (m (z - z_Z))

- ``naive``: dv[k] = dv[k-1] + a dt, dp[k] = dp[k-1] + dv[k] dt. The integrator runs open loop on
  its own state. When the robot saturates (p stuck at the limit) the controller keeps asking for
  a_lim and dp winds up (paper Fig. 3a, c).
- ``bounded``: dv[k] = v[k-1] + a dt, dp[k] = p[k-1] + dv[k] dt: it restarts from the actual
  state every tick. At the limit v -> 0, so dp stays at p_lim + a_lim dt^2 (eq. 9).
  ``restart_tolerance`` (ours, 0 by default: the paper's every tick): restart only when
  |dp[k-1] - p[k-1]| exceeds it, else go on from dp, dv. Within reach the IK meets its target
  but for a steady few-um residual, which the every-tick restart turns into a height error
  (6.6 mm at refz 0.28) and a speed loss; above the residual the tolerance removes both but
  costs stretched knees at the limit (docs/sweeps.md, both measured).

The outputs read the state only (no algebraic loop through the IK). Which "actual COM" is fed in
(the IK's achieved COM or the measured one) is the diagram's choice (`WalkingConfig.actual_com`).
"""


import dataclasses as dc

import numpy as np
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem

from drake_limit_walk.math.com_zmp import GRAVITY, com_acceleration

INTEGRATOR_MODES = ("naive", "bounded")


@dc.dataclass
class ReferenceComIntegratorConfig:
    """Settings of the reference COM integrator (eqs. 8-9)."""

    # "naive" (integrates its own state dp, dv: the conventional method) | "bounded" (restarts
    # every tick from the actual COM p, v: eq. 9).
    mode: str = "bounded"
    # Bounded only [ours; 0: the paper's restart every tick]: restart from the actual state only
    # when it is more than this from the integrator's own last output [m]; within it the IK met
    # the reference (its residual, not saturation), and the integrator goes on from its own state.
    restart_tolerance: float = 0.0

    def validate(self) -> None:
        if self.mode not in INTEGRATOR_MODES:
            raise ValueError(f"integrator.mode={self.mode!r} is not one of {INTEGRATOR_MODES}")
        if not (np.isfinite(self.restart_tolerance) and self.restart_tolerance >= 0):
            raise ValueError(f"integrator.restart_tolerance={self.restart_tolerance!r} must be a finite number "
                             ">= 0 [m]")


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
    """

    def __init__(self, config: ReferenceComIntegratorConfig | str | None = None, *, mass: float,
                 period: float, initial_com: np.ndarray, offset: float = 0.0,
                 gravity: float = GRAVITY):
        """
        Args:
            config: the settings (a mode string is accepted for short: "naive" | "bounded").
            mass: the robot's mass [kg]; period: the tick [s]; initial_com: dp[0] [m];
            offset: of the periodic update [s]; gravity [m/s^2].
        """
        super().__init__()
        if isinstance(config, str):
            config = ReferenceComIntegratorConfig(mode=config)
        self.config = config or ReferenceComIntegratorConfig()
        self.config.validate()
        mode = self.config.mode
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

    def _x(self, context: Context) -> np.ndarray:
        return context.get_discrete_state(self._state).value()

    def step(self, dp_prev: np.ndarray, dv_prev: np.ndarray, p: np.ndarray, v: np.ndarray,
             zmp: np.ndarray, fz: float):
        """One step of eqs. 8-9; returns (dp[k], dv[k], a).

        Args:
            dp_prev, dv_prev: the integrator's state dp[k-1], dv[k-1].
            p, v: the actual COM p[k-1], v[k-1].
            zmp, fz: the designed inputs.
        """
        a = com_acceleration(p, zmp, fz, self.mass, self.gravity)
        own = self.mode == "naive" or (self.config.restart_tolerance > 0
                                       and float(np.linalg.norm(dp_prev - p)) <= self.config.restart_tolerance)
        p_b, v_b = (dp_prev, dv_prev) if own else (p, v)
        dv = v_b + a * self.period
        dp = p_b + dv * self.period
        return dp, dv, a

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = self._x(context)
        zmp = self._zmp.Eval(context)
        fz = float(self._fz.Eval(context)[0])
        if not (np.all(np.isfinite(zmp)) and np.isfinite(fz)):
            raise ValueError(f"ReferenceComIntegrator: zmp={zmp.tolist()}, vertical_force={fz} not finite")
        dp, dv, _ = self.step(x[:3], x[3:], np.array(self._p.Eval(context)),
                              np.array(self._v.Eval(context)), zmp, fz)
        discrete_state.set_value(self._state, np.concatenate([dp, dv]))

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        # Start at the actual COM, at rest.
        discrete_state.set_value(self._state, np.concatenate([self._p.Eval(context), np.zeros(3)]))
