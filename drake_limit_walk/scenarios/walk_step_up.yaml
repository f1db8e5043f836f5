# Terrain (docs/terrain.md): walk_forward at refz 0.30 (the knees stretched) up a 2 cm step at
# x = 0.35 m. The controller is not told: the swing apex is raised to 3.5 cm so the toes clear
# the edge, the sole meets the step early and lands there, and refz follows the feet up. Told
# (--set terrain.known=true), the static crossing (ours) steps up; the told swing rises over the
# step by itself, and with the raised apex its walk on the step turns (0.2 rad in 20 s; with
# --set walking.controller.step_height=0.015 it does not: docs/terrain.md).
name: walk_step_up
description: "vx 0.1 m/s, refz 0.30 m (stretched knees), a 2 cm step up at x = 0.35 m, not told to the controller, 20 s"
controller: walking
duration: 20.0
initial_com_height: 0.27
robot: {contact_sensing: force}
terrain:
  boxes:
  - {centre: [1.175, 0.0, -0.48], size: [1.65, 1.0, 1.0]}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  controller: {step_height: 0.035}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
