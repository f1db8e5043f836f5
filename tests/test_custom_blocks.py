"""A user's own block in the loop: `MakeWalkingDiagram(scenario, blocks={...})` puts a LeafSystem
of the caller's in place of one of Fig. 2's, checks its ports, and the loop simulates with it."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_limit_walk import MakeWalkingDiagram, load_scenario
from drake_limit_walk.built_diagram import read_logs
from drake_limit_walk.walking_diagram import STAGE_OFFSET, BlockInputs

LEAD = 0.003  # the custom block's largest lead of the COM target over the actual COM [m]


class ClippedLead(LeafSystem):
    """A mitigation of one's own: the COM target is the desired COM, but never more than LEAD
    from the actual COM (stateless, direct feedthrough)."""

    def __init__(self, lead: float = LEAD):
        super().__init__()
        self.lead = lead
        self._dp = self.DeclareVectorInputPort("desired_com_position", 3)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        self.DeclareVectorOutputPort("mitigated_com_position", 3, self._calc)

    def _calc(self, context, out: BasicVector):
        dp, p = self._dp.Eval(context), self._p.Eval(context)
        gap = dp - p
        norm = float(np.linalg.norm(gap))
        out.SetFromVector(dp if norm <= self.lead else p + gap * (self.lead / norm))


def _simulate(built, duration):
    simulator = Simulator(built.diagram)
    simulator.Initialize()
    simulator.AdvanceTo(duration)
    return read_logs(built, simulator.get_context())


def test_a_custom_mitigation_walks_the_loop_at_the_limit():
    """walk_forward (refz 0.30, out of reach), ideal robot, 3 s, behind the naive integrator
    (it winds up: the desired COM ends metres from the actual one; measured 1.06 m), with
    `ClippedLead` in place of the velocity mitigation. The target the IK gets leads the actual
    COM by at most LEAD (1e-9 m: round-off), the robot walks (0.1 m/s asked: more than 0.15 m in
    3 s, start-up included; measured 0.21 m), and the logs have the block's port but not our
    mitigation's extra outputs."""
    scenario = load_scenario("walk_forward", ["duration=3.0", "walking.robot=ideal", "walking.integrator.mode=naive"])
    built = MakeWalkingDiagram(scenario, blocks={"velocity_mitigation": ClippedLead()})
    assert type(built.diagram.GetSubsystemByName("velocity_mitigation")) is ClippedLead
    logs = _simulate(built, scenario.duration)
    # (Row k's target is the one the IK got at tick k-1, from row k-1's actual COM.)
    lead = np.linalg.norm(logs["mitigated_com"][1:] - logs["actual_com"][:-1], axis=1)
    assert lead.max() <= LEAD + 1e-9
    assert np.linalg.norm(logs["desired_com"] - logs["actual_com"], axis=1).max() > 0.5  # wound up: it acted
    assert logs["com_position"][-1, 0] - logs["com_position"][0, 0] > 0.15
    assert "mitigation_active" not in logs and "mitigation_target_lead" not in logs


def test_a_block_factory_gets_the_loop_s_initial_conditions():
    seen = []

    def factory(inputs: BlockInputs):
        seen.append(inputs)
        return ClippedLead()

    scenario = load_scenario("walk_forward", ["duration=0.1", "walking.robot=ideal"])
    MakeWalkingDiagram(scenario, blocks={"velocity_mitigation": factory}, log=False)
    (inputs,) = seen
    assert inputs.offset == STAGE_OFFSET and inputs.period == scenario.walking.period
    assert inputs.mass == pytest.approx(5.53, abs=0.01) and inputs.com0[2] == pytest.approx(0.27, abs=1e-4)


class NoActualCom(LeafSystem):
    def __init__(self):
        super().__init__()
        self.DeclareVectorInputPort("desired_com_position", 3)
        self.DeclareVectorOutputPort("mitigated_com_position", 3, lambda c, o: o.SetFromVector(np.zeros(3)))


def test_a_replacement_without_a_port_the_loop_connects_is_refused_by_name():
    scenario = load_scenario("walk_forward", ["duration=0.1", "walking.robot=ideal"])
    with pytest.raises(ValueError, match=r"blocks\['velocity_mitigation'\] \(NoActualCom\) lacks the input "
                                         r"'actual_com_position'"):
        MakeWalkingDiagram(scenario, blocks={"velocity_mitigation": NoActualCom()})
    with pytest.raises(ValueError, match=r"unknown block name\(s\) \['mitigation'\]; the replaceable blocks"):
        MakeWalkingDiagram(scenario, blocks={"mitigation": ClippedLead()})
    with pytest.raises(TypeError, match="not a Drake System"):
        MakeWalkingDiagram(scenario, blocks={"velocity_mitigation": lambda inputs: 42})
