# Terrain (docs/terrain.md): walk_forward at refz 0.30 (the knees stretched) down three 1.5 cm
# steps, 15 cm deep, from x = 0.35 m. The controller is not told: each swing finds the next
# level by searching down, and refz follows the feet down. Told (--set terrain.known=true), the
# static crossing (ours) steps over each edge: 30 s for the three.
name: walk_stairs_down
description: "vx 0.1 m/s, refz 0.30 m (stretched knees), three 1.5 cm steps down from x = 0.35 m, not told to the controller, 30 s"
controller: walking
duration: 30.0
initial_com_height: 0.27
robot: {contact_sensing: force}
terrain:
  ground_z: -0.045
  boxes:
  - {centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}
  - {centre: [0.425, 0.0, -0.515], size: [0.15, 1.0, 1.0]}
  - {centre: [0.575, 0.0, -0.53], size: [0.15, 1.0, 1.0]}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
