"""The scenario: one config per block, --set merged with yaml_load_typed, clear errors, imports."""

import subprocess
import sys

import pytest

import drake_limit_walk
from drake_limit_walk.experiments.runner import build_diagram
from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario


def test_every_public_name_imports():
    """Each name of the package's __all__ resolves."""
    for name in drake_limit_walk.__all__:
        assert getattr(drake_limit_walk, name) is not None, name
    old = {"AddRobotPlant", "CommandSchedule", "CommandSegment", "ComStateEstimator",
           "ContactMonitor", "FindComHeightLimits", "IdealRobot", "IkConfig", "IkTargets",
           "JointServo", "JointServoConfig", "MakeHoldDiagram", "MakeRobotPlant",
           "MakeWalkingDiagram", "PrioritizedIK", "PrioritizedIkSolver", "ReferenceComIntegrator",
           "RobotConfig", "Scenario", "SetStandingState", "SoleCornerEstimator",
           "SolveStandingPosture", "TaskWeightScheduler", "TorsoStabilizer",
           "TorsoStabilizerConfig", "VelocityMitigation", "WalkingConfig", "WalkingController",
           "WalkingControllerConfig", "load_scenario", "run_scenario"}
    assert old <= set(drake_limit_walk.__all__)


def test_set_merges_into_the_loaded_scenario():
    """--set changes the named field only; nested blocks and lists keep or replace as said."""
    base = load_scenario("walk_crouched")
    sc = load_scenario("walk_crouched", ["walking.integrator.mode=naive",
                                         "walking.mitigation.epsilon=0.003",
                                         "simulator.target_realtime_rate=0.5"])
    assert sc.walking.integrator.mode == "naive" and base.walking.integrator.mode == "bounded"
    assert sc.walking.mitigation.epsilon == 0.003 and sc.walking.mitigation.mode == "gap"
    assert sc.walking.schedule == base.walking.schedule  # untouched
    assert sc.walking.ik.com_horizontal_multiplier  # the walking IK's default kept
    assert sc.simulator.target_realtime_rate == 0.5
    sc = load_scenario("walk_crouched", ["walking.schedule=[{start: 0.0, vx: 0.05, refz: 0.25}]"])
    assert len(sc.walking.schedule) == 1 and sc.walking.schedule[0].vx == 0.05


@pytest.mark.parametrize("override, message", [
    ("walking.schedule=nonsense",
     r"'walking.schedule' must be a list, not 'nonsense'; e.g. \[\{start: 0.0, vx: 0.0, vy: 0.0, "
     r"yaw_rate: 0.0, refz: 0.3\}\]"),
    ("walking.integrator=naive",
     r"'walking.integrator' must be a mapping of ReferenceComIntegratorConfig's fields "
     r"\['mode', 'restart_tolerance'\], "
     r"not 'naive'"),
    ("walking.integrator.mod=naive",
     r"unknown key 'walking.integrator.mod'; allowed keys in 'walking.integrator' are "
     r"\['mode', 'restart_tolerance'\]"),
    ("walking.mitigation.mode=fast",
     r"walking.mitigation.mode='fast' is not one of \('none', 'gap', 'lead', 'recompute'\)"),
    ("simulator.target_realtime_rate=-1", r"simulator.target_realtime_rate=-1.0 must be a finite number >= 0"),
    ("walking.task_weights.gap_epsilon=0", r"walking.task_weights.gap_epsilon=0.0 must be a positive number"),
    ("walking..period=1", r"the key is empty or has an empty part"),
    ("robot.self_collision=all", r"robot.self_collision='all' is not one of \('none', 'legs'\)"),
    ("walking.controller.min_foot_separation=-0.01", r"controller.min_foot_separation=-0.01 must be >= 0"),
    ("walking.gravity=0", r"walking.gravity=0.0 must be in \[9.0, 10.5\] m/s\^2"),
])
def test_bad_overrides_say_what_is_wrong(override, message):
    with pytest.raises(ScenarioError, match=message):
        load_scenario("walk_forward", [override])


def test_simulator_config_is_applied():
    """Scenario.simulator reaches the Simulator (ApplySimulatorConfig)."""
    from drake_limit_walk.experiments.runner import make_simulator

    sc = load_scenario("stand", ["simulator.target_realtime_rate=0.25"])
    assert make_simulator(build_diagram(sc), sc.simulator).get_target_realtime_rate() == 0.25
    assert make_simulator(build_diagram(sc)).get_target_realtime_rate() == 0.0  # Drake's default


def test_python_dash_m_runs_the_cli():
    """`python -m drake_limit_walk list` works like the console script."""
    out = subprocess.run([sys.executable, "-m", "drake_limit_walk", "list"], capture_output=True,
                         text=True, check=True).stdout
    assert "walk_forward" in out and "stand_limit" in out
