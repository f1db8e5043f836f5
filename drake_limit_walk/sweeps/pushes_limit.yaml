# Pushes at the limit: the `pushes` sweep at refz 0.30 m, beyond the COM's reach (0.2923 m
# standing): the stance knees stretched, the bounded integrator and the mitigation acting.
name: pushes_limit
description: "0.1 s torso pushes 2..20 N x 4 directions x 3 start times, refz 0.30 m (beyond reach), vx 0.1 m/s"
base: walk_forward
set:
- duration=7.0
- stop_on_fall=true
- walking.schedule[0].refz=0.30
- "disturbances=[{start: 4.0, duration: 0.1, magnitude: 1.0, direction_deg: 0.0, frame: heading}]"
axes:
  method: [proposed, conventional]
  disturbances[0].start: [4.0, 4.1, 4.2]
  disturbances[0].direction_deg: [0.0, 90.0, 180.0, 270.0]
  disturbances[0].magnitude: [2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]
timeout_s: 900
quick:
  set: [duration=5.5]
  axes:
    disturbances[0].start: [4.0]
    disturbances[0].direction_deg: [90.0]
    disturbances[0].magnitude: [4.0]
maps:
  x: disturbances[0].magnitude
  y: disturbances[0].direction_deg
  panels: method
  metrics: [push_recovered, fell, push_max_tilt_deg, push_recovery_steps]
  success: push_recovered
