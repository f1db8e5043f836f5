"""`TickRecorder` (ours): one log row per control tick, made of the values the blocks used at it.

    signal ──►┌──────────────┐
    signal ──►│ TickRecorder │──► row  [t_k, tick signals..., IK-stage signals...]  (state)
    ...    ──►└──────────────┘        one VectorLogSink logs it (`built_diagram.AddTickRecorder`)

Why: a logger that publishes on its own reads the context at its publish instant, which in a
physics walk is the plant's state *before* its step at t_k (Drake's order: a step ends at t_k,
publishes, then updates), while the blocks' updates at t_k read it *after* that step; every
logged signal that depends on the plant (the input design, the estimators, the contact forces)
was computed a second time, for the log alone (docs/speed.md). This block instead records in
discrete updates that run *with* the blocks, on the very context they read, so every value it
records comes out of the cache entry the block's own update filled, and the publish copies a
state vector and computes nothing.

What row k holds (the row's meaning; docs/speed.md "What a log row means"):

- the **tick signals**, read by a discrete update at t_k (offset 0, with the controller, the
  integrator and the command limiter): what those blocks read or output at tick k, i.e. the
  robot after the plant's step at t_k, the controller's input design that the integrator
  integrates at t_k, and the states the tick starts from (the integrator's dp[k-1], the IK's
  result of tick k-1, which is the actual COM the integrator reads with ``actual_com: ik``);
- the **IK-stage signals**, read by a discrete update at the IK's instant of the tick before
  (t_k - period + ``stage_offset``) and held until t_k: what the mitigation, the task weights
  and the IK stage read when they produced the IK result that row k holds (the mitigated COM,
  the weights, the foot targets). So a row pairs the IK's target with the IK's result, as the
  gap dp[k-1] - p[k-1] pairs the desired COM with the COM achieved for it.

At t_0 no IK stage has run yet; row 0 takes the IK-stage signals from the same context as its
tick signals. The row appears in the log at the next publish (t_k + period); the row's first
column is t_k, so `built_diagram.read_logs` dates it by the tick and drops the first publish (the
initial state, before any tick).

Input ports: one per recorded signal, named as the signal (vector, any size).
Output port: row (the last recorded row; t_0 is NaN before the first tick).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem


class TickRecorder(LeafSystem):
    """Records ``tick_signals`` at t_k and ``ik_stage_signals`` at the IK stage of the tick before
    into one row. Port and column layout: `columns`."""

    def __init__(self, tick_signals: dict[str, int], ik_stage_signals: dict[str, int], *, period: float,
                 control_period: float, stage_offset: float):
        """
        Args:
            tick_signals, ik_stage_signals: signal name -> size, in the row's column order.
            period: the row period [s], a whole multiple of ``control_period``.
            control_period: the control tick [s].
            stage_offset: the IK stage's offset within a tick [s] (< control_period).
        """
        super().__init__()
        overlap = set(tick_signals) & set(ik_stage_signals)
        if overlap:
            raise ValueError(f"signals recorded at two stages: {sorted(overlap)}")
        ticks = period / control_period
        if period <= 0 or abs(ticks - round(ticks)) > 1e-9 * max(1.0, ticks) or round(ticks) < 1:
            raise ValueError(f"period={period!r} s must be a whole multiple of the control period "
                             f"{control_period!r} s")
        if not 0 < stage_offset < control_period:
            raise ValueError(f"stage_offset={stage_offset!r} s must be inside the control period")
        self._tick = [self.DeclareVectorInputPort(name, size) for name, size in tick_signals.items()]
        self._staged = [self.DeclareVectorInputPort(name, size) for name, size in ik_stage_signals.items()]
        self.columns: dict[str, slice] = {}
        start = 1
        for name, size in (*tick_signals.items(), *ik_stage_signals.items()):
            self.columns[name] = slice(start, start + size)
            start += size
        staged_width = start - 1 - sum(tick_signals.values())
        row0 = np.zeros(start)
        row0[0] = np.nan
        self._row = self.DeclareDiscreteState(row0)
        # The IK-stage signals of the last IK stage, and a flag: 1 once one has run.
        self._buffer = self.DeclareDiscreteState(staged_width + 1)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._record_tick)
        if self._staged:
            self.DeclarePeriodicDiscreteUpdateEvent(period, period - control_period + stage_offset,
                                                    self._record_ik_stage)
        self.DeclareStateOutputPort("row", self._row)

    def _staged_values(self, context: Context) -> list[np.ndarray]:
        return [port.Eval(context) for port in self._staged]

    def _record_ik_stage(self, context: Context, state: DiscreteValues) -> None:
        state.set_value(self._buffer, np.concatenate([*self._staged_values(context), [1.0]]))

    def _record_tick(self, context: Context, state: DiscreteValues) -> None:
        buffer = context.get_discrete_state(self._buffer).value()
        staged = [buffer[:-1]] if buffer[-1] else self._staged_values(context)
        state.set_value(self._row, np.concatenate(
            [[context.get_time()], *[port.Eval(context) for port in self._tick], *staged]))
