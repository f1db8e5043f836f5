# Where mitigation matters (docs/abrupt_changes.md): from 3 s every step is planned to land at
# z = landing_height; on the physics robot's flat floor, -h is a floor h higher than planned and
# +h a floor h lower; on the kinematic robot the high-priority foot target itself jumps.
name: abrupt_floors
description: "feet planned to land 5-10 mm off the floor from 3 s: mitigation x integrator x setting"
base: walk_floor_higher
set:
- stop_on_fall=true
axes:
  landing_height:
    keys: [walking.controller.landing_height]
    values: [-0.01, -0.005, 0.005, 0.01]
  setting:
    options:
      paper: [preset=paper]
      physics: [preset=proposed]
  integrator:
    keys: [walking.integrator.mode]
    values: [naive, bounded]
  mitigation:
    keys: [walking.mitigation.mode]
    values: [none, gap, lead, recompute]
timeout_s: 900
quick:
  set: [duration=3.5, walking.controller.landing_height_time=1.0]
  axes:
    landing_height: [-0.01]
    setting: [physics]
    integrator: [bounded]
    mitigation: [none, gap]
