# Terrain (docs/terrain.md): a 3 deg ramp up (0.3 m long, from x = 0.3 m), a 0.2 m landing
# 1.6 cm high, a 3 deg ramp down; walk_forward at refz 0.30. The controller is not told: its
# soles meet the ramp early or late and are stored flat at the height found (the sole stays
# level in the plan: the slope tilts it on the corners).
name: walk_slope
description: "vx 0.1 m/s, refz 0.30 m, a 3 deg ramp up, a 1.6 cm landing and a 3 deg ramp down from x = 0.3 m, not told to the controller, 12 s"
controller: walking
duration: 12.0
initial_com_height: 0.27
robot: {contact_sensing: force}
terrain:
  boxes:
  # Each ramp: 0.3 m along the slope, its top face passing through z = 0 at its low end.
  - {centre: [0.4498, 0.0, -0.0021], size: [0.3, 1.0, 0.02], pitch: -0.05236}
  - {centre: [0.6996, 0.0, -0.4843], size: [0.2, 1.0, 1.0]}
  - {centre: [0.9494, 0.0, -0.0021], size: [0.3, 1.0, 0.02], pitch: 0.05236}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
