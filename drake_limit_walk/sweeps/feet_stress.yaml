# Corners vs attitude where the high-priority set cannot all be met (docs/feet_stress.md): a
# floor 5 mm higher or lower than planned from 3 s, and long steps (vx 0.14 m/s: the landing
# foot near the 0.10 m step cap), in the paper setting and in physics. The attitude task runs
# with its rows weighted by the corners' second moment (the package's default, 0 below: equal
# stiffness with the corners), by 0.1, by 1 (unit attitude rows), and by 4 (every row of the
# foot task equal: the position rows weigh 4, the corner count). Each run writes its touchdown
# log (touchdowns.csv, with --keep-runs); the table has the worst touchdown of each run.
name: feet_stress
description: "corners vs attitude (4 attitude weights): floor 5 mm off, long steps; paper setting and physics"
base: walk_floor_higher
set:
- stop_on_fall=true
axes:
  case:
    options:
      floor_higher_5mm: [walking.controller.landing_height=-0.005]
      floor_lower_5mm: [walking.controller.landing_height=0.005]
      long_steps: [walking.controller.landing_height=0.0, "walking.schedule[0].vx=0.14"]
  setting:
    options:
      paper: [preset=paper]
      physics: [preset=proposed]
  feet:
    options:
      corners: [walking.ik.foot_task=corners]
      attitude_second_moment: [walking.ik.foot_task=attitude, walking.ik.attitude_weight_scale=0.0]
      attitude_0.1: [walking.ik.foot_task=attitude, walking.ik.attitude_weight_scale=0.1]
      attitude_1: [walking.ik.foot_task=attitude, walking.ik.attitude_weight_scale=1.0]
      attitude_4: [walking.ik.foot_task=attitude, walking.ik.attitude_weight_scale=4.0]
timeout_s: 900
quick:
  set: [duration=3.5, walking.controller.landing_height_time=1.0]
  axes:
    case: [floor_higher_5mm]
    setting: [paper]
    feet: [corners, attitude_second_moment]
