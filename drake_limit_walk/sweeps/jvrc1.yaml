# JVRC-1, the second robot (issue 25, docs/robots.md): its six built-ins, each with the proposed
# method and the conventional one in physics (its sizes derived from its model: robot/sizes.py), and
# in the paper's own setting (the paper preset: the kinematic robot, the paper's method alone).
name: jvrc1
description: "JVRC-1: its 6 built-ins x proposed, conventional (physics), paper (kinematic)"
set:
- stop_on_fall=true
axes:
  scenario: [jvrc1_stand_limit, jvrc1_walk_limit, jvrc1_walk, jvrc1_walk_backward, jvrc1_walk_turn,
             jvrc1_walk_crouched]
  method: [proposed, conventional, paper]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [jvrc1_walk]
    method: [proposed]
