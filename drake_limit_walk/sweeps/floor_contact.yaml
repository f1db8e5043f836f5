# A floor off the plan, and the two readings this depends on: from 3 s every step of walk_forward
# (refz 0.30, the knees stretched) is planned to land 5-10 mm below (a higher floor) or above
# (a lower floor) the real one. S from the corners in contact (the paper's reading) or from the
# whole soles that touch (ours, the default); the swing ending on the clock (the paper) or on
# contact (ours, the default); the swing's horizontal lead 0 (the default) or 0.1 (ours).
# Physics, proposed defaults otherwise (docs/abrupt_changes.md).
name: floor_contact
description: "feet planned 5-10 mm off the floor from 3 s: S of corners / soles x touchdown clock / contact x horizontal lead 0 / 0.1"
base: walk_floor_higher
set:
- stop_on_fall=true
- preset=proposed
axes:
  landing_height:
    keys: [walking.controller.landing_height]
    values: [-0.01, -0.005, 0.005, 0.01]
  walking.controller.support_region: [corners, soles]
  walking.controller.touchdown: [clock, contact]
  walking.controller.swing_horizontal_lead: [0.0, 0.1]
timeout_s: 900
quick:
  set: [duration=3.5, walking.controller.landing_height_time=1.0]
  axes:
    landing_height: [-0.01]
    walking.controller.support_region: [soles]
    walking.controller.touchdown: [contact]
    walking.controller.swing_horizontal_lead: [0.1]
maps:
  x: landing_height
  y: walking.controller.touchdown
  panels: walking.controller.support_region
  metrics: [fell, fall_time_s, touchdown_foot_tilt_max_deg]
  success: fell
