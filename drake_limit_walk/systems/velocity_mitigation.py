"""`VelocityMitigation`: limit the low-priority (COM) target by the desired/actual gap.

    desired_com_position ──►┌────────────────────┐──► mitigated_com_position  dp*[k]
    actual_com_position ───►│ VelocityMitigation │──► mitigation_active
                            └────────────────────┘──► target_lead  |dp*[k] - p[k-1]|

Paper eqs. 10-12, computed before the IK of tick k from the gap of tick k-1:

    de[k-1] = dp[k-1] - p[k-1]                                           (10)
    if |de[k-1] + (dp[k] - dp[k-1])| > eps_e:                            (11)
        dp*[k] = p[k-1] + (dp[k] - dp[k-1]) + eps_e de[k-1] / |de[k-1]|  (12)
    else: dp*[k] = dp[k]

**What dp[k-1] is** (``previous``). The text allows two readings:

- ``raw`` (default): the desired position dp[k-1], the integrator's output of tick k-1. Eq. 10
  writes the symbol dp, which eq. 7 defines as the desired position; the paper puts a star on the
  mitigated target only (eq. 12's dp*[k], Fig. 4's "intermediate desired position"). The target
  then leads p[k-1] by eps_e plus the current increment dp[k] - dp[k-1], as Fig. 4 draws it.
- ``mitigated`` (ours, a reading of "the gap between the desired and actual position of the
  time step k-1" as the gap the IK was actually given): dp*[k-1]. Behind a winding-up
  integrator (p stuck at its limit, W[k] = dp[k] - p) the lead L = dp* - p obeys
  L[k] = W[k] - L[k-1] + eps_e, so it settles near W/2: metres after seconds of wind-up.

docs/mitigation.md measures both (lead, fraction of ticks acting, falls) on both integrators.

The condition is |dp[k] - p[k-1]| > eps_e when dp[k-1] is the raw output. **Guard**: when
|de[k-1]| < ``guard`` the direction of eq. 12 is undefined; the gap term is dropped (dp*[k] =
p[k-1] + dp[k] - dp[k-1]).

Modes: ``gap`` (the above), ``lead`` (ours, below) and ``none`` (dp* = dp). The baseline that
solves the IK again (``recompute``) lives in the IK block (`PrioritizedIK`), since it needs the
IK; this block is then ``none``.

**Behind a bounded integrator** (docs/mitigation.md, tested number by number): dp[k] = p[k-1] +
dv[k] dt, so eq. 11's test is |dv[k]| dt > eps_e (it acts only above eps_e/dt, 0.4 m/s at 2 mm
and 5 ms), and eq. 12 becomes dp*[k] = dp[k] - de[k-1] + eps_e u: the gap is subtracted a second
time. Example: de[k-1] = +10 mm, dv dt = +2.5 mm -> dp*[k] = p[k-1] - 5.5 mm, behind the actual
COM. ``lead`` (ours) keeps a low-priority target that leads the actual COM by at most eps_e,
on either integrator, measuring the lead from p[k-1]:

    if |dp[k] - p[k-1]| > eps_e:  dp*[k] = p[k-1] + eps_e (dp[k] - p[k-1]) / |dp[k] - p[k-1]|

(the same example gives p[k-1] + 2 mm). The default stays ``gap``, the paper's equations.

The output is direct feedthrough of the current desired COM (from the integrator's state) and of
this block's state; the state update stores dp[k-1] for the next tick and the lead of the target
it issued, which ``target_lead`` outputs (so a log row after tick k holds tick k's lead, the one
the IK was given; the ``mitigated_com_position`` port recomputes the target at whatever time it
is evaluated).
"""


import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem, ValueProducer

MITIGATION_MODES = ("none", "gap", "lead", "recompute")
PREVIOUS_MODES = ("mitigated", "raw")


@dc.dataclass
class VelocityMitigationConfig:
    """Settings of the velocity mitigation (eqs. 10-12) and of its baseline."""

    # "none" | "gap" (eqs. 10-12) | "lead" (the target leads the actual COM by at most
    # epsilon, measured from p[k-1]: ours, the paper's intent on a bounded integrator) |
    # "recompute" (the IK solved again: the baseline of the paper's Tanaka et al. [6]; the
    # `PrioritizedIK` block does it, this block passes dp through).
    mode: str = "gap"
    # Gap threshold eps_e of eqs. 11-12 [m] (ours: about 0.4 m/s times the 5 ms period).
    epsilon: float = 0.002
    # What dp[k-1] of eq. 10 is: "raw" (the integrator's output: the symbol eq. 10 writes) |
    # "mitigated" (the target the IK got, dp*[k-1]: ours, the other reading).
    previous: str = "raw"
    # "recompute": torso speed above which the IK is solved again [m/s] (ours).
    recompute_body_speed: float = 0.4
    # Below this gap norm the direction of eq. 12 is undefined and its gap term is dropped [m]
    # (ours).
    guard: float = 1e-9

    def validate(self) -> None:
        if self.mode not in MITIGATION_MODES:
            raise ValueError(f"mitigation.mode={self.mode!r} is not one of {MITIGATION_MODES}")
        if self.previous not in PREVIOUS_MODES:
            raise ValueError(f"mitigation.previous={self.previous!r} is not one of {PREVIOUS_MODES}")
        for name in ("epsilon", "recompute_body_speed"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f"mitigation.{name}={value!r} must be a positive number")
        if not np.isfinite(self.guard) or self.guard < 0:
            raise ValueError(f"mitigation.guard={self.guard!r} must be a finite number >= 0")


def mitigate(dp: np.ndarray, dp_prev: np.ndarray, p_prev: np.ndarray, eps: float,
             guard: float) -> tuple[np.ndarray, bool]:
    """Eqs. 10-12 with the guard; returns (dp*, whether mitigation acted)."""
    gap = dp_prev - p_prev
    increment = dp - dp_prev
    if np.linalg.norm(gap + increment) <= eps:
        return dp.copy(), False
    n = np.linalg.norm(gap)
    if n < guard:
        return p_prev + increment, True
    return p_prev + increment + eps * gap / n, True


def limit_lead(dp: np.ndarray, p_prev: np.ndarray, eps: float) -> tuple[np.ndarray, bool]:
    """The ``lead`` mode: dp*[k] within eps of p[k-1]; returns (dp*, whether it acted)."""
    lead = dp - p_prev
    n = np.linalg.norm(lead)
    if n <= eps:
        return dp.copy(), False
    return p_prev + eps * lead / n, True


class VelocityMitigation(LeafSystem):
    """Gap-based velocity mitigation (eqs. 10-12).

    Input ports:
        desired_com_position: dp[k] from the integrator [m].
        actual_com_position: p[k-1] [m].
    Output ports:
        mitigated_com_position: dp*[k] [m] (the IK's COM target).
        mitigation_active: 1 when eq. 11 triggered this tick, else 0.
        target_lead: |dp* - p[k-1]| of the target issued at the last update [m].
    """

    def __init__(self, config: VelocityMitigationConfig | None = None, *, period: float,
                 offset: float = 0.0, initial_com=None):
        """
        Args:
            config: the settings ("recompute" acts as "none" here).
            period: the tick [s]; offset: of the periodic update [s].
            initial_com: dp[-1] before the initialization event sets it [m].
        """
        super().__init__()
        self.config = config or VelocityMitigationConfig()
        self.config.validate()
        c = self.config
        self.mode, self.epsilon, self.guard, self.previous = c.mode, c.epsilon, c.guard, c.previous
        self._dp = self.DeclareVectorInputPort("desired_com_position", 3)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        init = np.zeros(3) if initial_com is None else np.asarray(initial_com, float)
        self._state = self.DeclareDiscreteState(init)  # dp[k-1]
        self._lead = self.DeclareDiscreteState(1)  # |dp*[k] - p[k-1]| of the last update [m]
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        # The target and whether eq. 11 acted, computed once per context for the outputs and the
        # update (a cache entry on the inputs and this block's state).
        self._target = self.DeclareCacheEntry(
            "target", ValueProducer(allocate=lambda: AbstractValue.Make((np.zeros(3), False)),
                                    calc=lambda c, v: v.set_value(self._compute(c))),
            {self.all_input_ports_ticket(), self.xd_ticket()})
        self.DeclareVectorOutputPort("mitigated_com_position", 3, self._calc_output, {self._target.ticket()})
        self.DeclareVectorOutputPort(
            "mitigation_active", 1, lambda c, o: o.SetFromVector([float(self._target.Eval(c)[1])]),
            {self._target.ticket()})
        self.DeclareVectorOutputPort(
            "target_lead", 1, lambda c, o: o.SetFromVector(c.get_discrete_state(self._lead).value()),
            prerequisites_of_calc={self.xd_ticket()})

    def _compute(self, context: Context) -> tuple[np.ndarray, bool]:
        dp = np.array(self._dp.Eval(context))
        if self.mode == "lead":
            return limit_lead(dp, np.array(self._p.Eval(context)), self.epsilon)
        if self.mode != "gap":
            return dp, False
        dp_prev = context.get_discrete_state(self._state).value()
        return mitigate(dp, dp_prev, np.array(self._p.Eval(context)), self.epsilon, self.guard)

    def _calc_output(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self._target.Eval(context)[0])

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        target = self._target.Eval(context)[0]
        discrete_state.set_value(self._state, target if self.previous == "mitigated" else self._dp.Eval(context))
        lead = float(np.linalg.norm(target - np.asarray(self._p.Eval(context))))
        discrete_state.set_value(self._lead, [lead])

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        discrete_state.set_value(self._state, self._dp.Eval(context))
