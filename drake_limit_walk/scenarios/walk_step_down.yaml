# Terrain (docs/terrain.md): walk_forward at refz 0.30 (the knees stretched) off a 2 cm step. The
# robot starts on a platform (top z = 0) that ends at x = 0.35 m; beyond it the floor is 2 cm
# lower. The controller is not told: its swing finds the lower floor by searching down, and refz
# follows the feet down. Told (--set terrain.known=true), the static crossing (ours) stops at the
# edge, lowers the COM and steps over it; 20 s leave it some 8 s on the lower floor.
name: walk_step_down
description: "vx 0.1 m/s, refz 0.30 m (stretched knees), a 2 cm step down at x = 0.35 m, not told to the controller, 20 s"
controller: walking
duration: 20.0
initial_com_height: 0.27
robot: {contact_sensing: force}
terrain:
  ground_z: -0.02
  boxes:
  - {centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
