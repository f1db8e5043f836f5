# The early-touchdown lead (ours, `walking.controller.early_touchdown_lead`): from 3 s every step
# of walk_forward (refz 0.30, the knees stretched) is planned to land 5-10 mm below (a higher
# floor) or above (a lower floor) the real one, at the package's defaults (S of the soles, the
# touchdown on contact, no horizontal lead on a swing after an on-time touchdown), with the lead
# after an early touchdown 0 and 0.1 (the default). Physics (docs/abrupt_changes.md).
name: floor_early_lead
description: "feet planned 5-10 mm off the floor from 3 s, the lead after an early touchdown 0 / 0.1"
base: walk_floor_higher
set:
- stop_on_fall=true
axes:
  landing_height:
    keys: [walking.controller.landing_height]
    values: [-0.01, -0.005, 0.005, 0.01]
  walking.controller.early_touchdown_lead: [0.0, 0.1]
timeout_s: 900
quick:
  set: [duration=3.5, walking.controller.landing_height_time=1.0]
  axes:
    landing_height: [-0.01]
    walking.controller.early_touchdown_lead: [0.1]
maps:
  x: landing_height
  y: walking.controller.early_touchdown_lead
  metrics: [fell, forward_tracking_ratio]
  success: fell
