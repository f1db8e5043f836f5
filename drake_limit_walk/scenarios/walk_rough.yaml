# Terrain (docs/terrain.md): a rough floor of 10 cm boards, their tops uniform in +/-1 cm
# (seeded), from x = 0.15 m; vx 0.08 m/s at refz 0.28. The controller is not told: each swing
# ends on contact (early on a higher board, searching down onto a lower one). The sweep
# rough_seeds runs 20 seeds.
name: walk_rough
description: "vx 0.08 m/s, refz 0.28 m on 10 cm boards +/-1 cm (seed 0) from x = 0.15 m, not told to the controller, 20 s"
controller: walking
duration: 20.0
initial_com_height: 0.27
robot: {contact_sensing: force}
terrain:
  rough: {board_size: 0.1, height_range: 0.01, seed: 0, start_x: 0.15, length: 2.0, width: 0.6}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.08, refz: 0.28}
