# An abrupt change of the kind the paper names ("discontinuous change of high-priority
# constraints and limit of kinematics"): the referential height jumps between out of reach
# (0.30 m: knees stretched) and well inside it (0.20 m: knees bent), so the knees leave the
# stretched singularity and come back to it. docs/abrupt_changes.md compares the mitigations.
# The vertical law is the paper's, without our 1 cm height-error saturation: saturated, the COM
# follows a 10 cm jump at a few cm/s (0.30 -> 0.20 at 2 s: down to 0.26 m by 4 s, measured).
# The command limiter (ours, on by default) ramps the asked refz at 0.05 m/s, so the COM goes
# down and up in 2 s and the robot does not fall; docs/abrupt_changes.md measures the jump as a
# step (`walking.command_limits.max_height_rate: 0`), where it falls in physics.
name: walk_height_jumps
description: "vx 0.1 m/s with refz jumping 0.30 -> 0.20 -> 0.30 -> 0.20 m every 2 s, bounded + gap, 8 s"
controller: walking
duration: 8.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  controller: {max_height_error: 0.0}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
  - {start: 2.0, vx: 0.1, refz: 0.20}
  - {start: 4.0, vx: 0.1, refz: 0.30}
  - {start: 6.0, vx: 0.1, refz: 0.20}
