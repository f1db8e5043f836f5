"""The walking loop's log is what the blocks used: a row of the `TickRecorder` holds, bit for bit,
the inputs the integrator and the IK read in their own updates (probes: our own blocks, subclassed
only to keep what their update read, put in the loop through ``MakeWalkingDiagram(blocks=...)``)."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_limit_walk import MakeWalkingDiagram, load_scenario
from drake_limit_walk.built_diagram import read_logs
from drake_limit_walk.experiments.scenario import ScenarioError
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator
from drake_limit_walk.systems.tick_recorder import TickRecorder
from drake_limit_walk.walking_diagram import STAGE_OFFSET


def _probe(block: type, inputs: tuple[str, ...]) -> type:
    """Our ``block``, keeping (t, the values of ``inputs``) as each of its updates read them."""

    class Probe(block):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.seen = []

        def _update(self, context, discrete_state):
            self.seen.append((context.get_time(), *(np.array(self.GetInputPort(n).Eval(context)) for n in inputs)))
            super()._update(context, discrete_state)

    return Probe


IntegratorProbe = _probe(ReferenceComIntegrator, ("zmp", "vertical_force", "actual_com_position"))
IkProbe = _probe(PrioritizedIK, ("desired_com_position", "task_weights", "desired_foot_poses"))


def _probed_walk(robot: str, duration: float):
    sc = load_scenario("walk_forward", [f"walking.robot={robot}", f"duration={duration}"])
    w = sc.walking
    probes = {}

    def integrator(inputs):
        probes["integrator"] = IntegratorProbe(w.integrator, mass=inputs.mass, period=inputs.period,
                                               initial_com=inputs.com0, offset=inputs.offset, gravity=w.gravity)
        return probes["integrator"]

    def ik(inputs):
        from drake_limit_walk.robot.plant import actuated_joint_names

        plant = inputs.kin_plant
        probes["ik"] = IkProbe(plant, w.ik, period=inputs.period, initial_positions=inputs.q0,
                               actuated_joint_names=actuated_joint_names(plant), offset=inputs.offset)
        return probes["ik"]

    built = MakeWalkingDiagram(sc, blocks={"reference_com_integrator": integrator, "prioritized_ik": ik})
    simulator = Simulator(built.diagram)
    simulator.Initialize()
    simulator.AdvanceTo(duration)
    return read_logs(built, simulator.get_context()), probes


@pytest.mark.parametrize("robot", ["physics", "ideal"])
def test_a_logged_row_is_what_the_integrator_and_the_ik_read_at_that_tick(robot):
    """walk_forward, 1.5 s (a step and a half: double and single support, a touchdown). Row k's
    zmp, vertical force and actual COM are the integrator's inputs of tick k, and its mitigated COM,
    task weights and foot targets the IK's inputs of tick k-1 (the IK stage whose result row k
    holds): equal to the bit (the recorder reads the cache entries the blocks' updates filled; no
    tolerance). The physics case is the one where a publish-time logger read other values (the
    plant before its step)."""
    logs, probes = _probed_walk(robot, 1.5)
    t = logs["t"]
    assert len(t) == 300 and t[0] == 0.0  # one row per tick, dated by its tick; the last tick is at 1.495 s
    seen = probes["integrator"].seen
    assert len(seen) == len(t)
    for k, (tk, zmp, fz, p) in enumerate(seen):
        assert tk == t[k]
        assert np.array_equal(logs["zmp"][k], zmp)
        assert np.array_equal(logs["vertical_force"][k], fz)
        assert np.array_equal(logs["actual_com"][k], p)
    ik_seen = probes["ik"].seen
    assert len(ik_seen) == len(t)
    for k, (tk, com, weights, feet) in enumerate(ik_seen[:-1]):
        assert tk == pytest.approx(t[k] + STAGE_OFFSET, abs=1e-12)
        assert np.array_equal(logs["mitigated_com"][k + 1], com)
        assert np.array_equal(logs["task_weights"][k + 1], weights)
        assert np.array_equal(logs["foot_targets"][k + 1], feet)


def test_the_recorder_refuses_a_period_that_is_not_whole_ticks():
    for period, match in ((0.0075, "whole multiple"), (0.0, "whole multiple")):
        with pytest.raises(ValueError, match=match):
            TickRecorder({"a": 1}, {}, period=period, control_period=0.005, stage_offset=1e-4)
    with pytest.raises(ValueError, match="inside the control period"):
        TickRecorder({"a": 1}, {}, period=0.005, control_period=0.005, stage_offset=0.005)
    with pytest.raises(ValueError, match=r"two stages: \['a'\]"):
        TickRecorder({"a": 1}, {"a": 1}, period=0.005, control_period=0.005, stage_offset=1e-4)


def test_a_log_period_between_whole_ticks_is_refused_at_load():
    with pytest.raises(ScenarioError, match=r"record.log_period=0.0075 must be a whole multiple of walking.period"):
        load_scenario("walk_forward", ["record.log_period=0.0075"])


def test_a_longer_log_period_keeps_every_other_tick():
    """record.log_period 0.01 (two ticks): the rows are the even ticks of the every-tick log, the
    same values (the loop is the same; only the recording is sparser)."""
    runs = {}
    for period in (0.005, 0.01):
        sc = load_scenario("walk_forward", ["walking.robot=ideal", "duration=0.5", f"record.log_period={period}"])
        built = MakeWalkingDiagram(sc)
        simulator = Simulator(built.diagram)
        simulator.Initialize()
        simulator.AdvanceTo(sc.duration)
        runs[period] = read_logs(built, simulator.get_context())
    every, sparse = runs[0.005], runs[0.01]
    assert np.array_equal(sparse["t"], every["t"][::2])
    for name in ("state", "zmp", "desired_com", "mitigated_com", "task_weights"):
        assert np.array_equal(sparse[name], every[name][::2]), name
