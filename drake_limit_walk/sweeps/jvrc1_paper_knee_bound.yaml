# JVRC-1 in the paper's own setting (the paper preset: the kinematic robot, the paper's method
# alone, the knees bounded by their joint limits), and the same with the one addition of ours
# it takes to walk above its reach: the IK's knee bound at the straight leg (ik.knee_bound;
# docs/robots.md, docs/ik.md).
name: jvrc1_paper_knee_bound
description: "JVRC-1: its 6 built-ins in the paper setting x the IK's knee bound (joint, straight_leg)"
set:
- preset=paper
- stop_on_fall=true
axes:
  scenario: [jvrc1_stand_limit, jvrc1_walk_limit, jvrc1_walk, jvrc1_walk_backward, jvrc1_walk_turn,
             jvrc1_walk_crouched]
  knee_bound: {keys: [walking.ik.knee_bound], values: [joint, straight_leg]}
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [jvrc1_walk_limit]
    knee_bound: {keys: [walking.ik.knee_bound], values: [straight_leg]}
