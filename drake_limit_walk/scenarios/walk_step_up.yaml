# Terrain (docs/terrain.md): walk_forward at refz 0.30 (the knees stretched) up a 2 cm step at
# x = 0.35 m. The controller is not told: the swing apex is raised to 3.5 cm so the toes clear
# the edge, the sole meets the step early and lands there, and refz follows the feet up.
name: walk_step_up
description: "vx 0.1 m/s, refz 0.30 m (stretched knees), a 2 cm step up at x = 0.35 m, not told to the controller, 10 s"
controller: walking
duration: 10.0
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
