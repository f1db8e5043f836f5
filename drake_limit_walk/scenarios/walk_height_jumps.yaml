# An abrupt change of the kind the paper names ("discontinuous change of high-priority
# constraints and limit of kinematics"): the referential height jumps between out of reach
# (0.30 m: knees stretched) and well inside it (0.20 m: knees bent), so the knees leave the
# stretched singularity and come back to it. docs/abrupt_changes.md compares the mitigations.
name: walk_height_jumps
description: "vx 0.1 m/s with refz jumping 0.30 -> 0.20 -> 0.30 -> 0.20 m every 2 s, bounded + gap, 8 s"
controller: walking
duration: 8.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
  - {start: 2.0, vx: 0.1, refz: 0.20}
  - {start: 4.0, vx: 0.1, refz: 0.30}
  - {start: 6.0, vx: 0.1, refz: 0.20}
