# Where mitigation matters (docs/abrupt_changes.md): the referential height jumps between 0.30 m
# (out of reach: knees stretched) and a lower value (knees bent) every 2 s, standing and walking;
# every mitigation form behind both integrators, in the paper setting and in physics.
name: abrupt_heights
description: "refz jumps 0.30 <-> low every 2 s, standing and walking: mitigation x integrator x setting"
set:
- stop_on_fall=true
# The jumps as steps: without the command limiter's refz ramp (measured before it existed).
- walking.command_limits.max_height_rate=0
axes:
  scenario: [stand_height_jumps, walk_height_jumps]
  low_refz:
    keys: ["walking.schedule[1].refz", "walking.schedule[3].refz"]
    values: [0.20, 0.25]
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
  set: [duration=2.6]
  axes:
    scenario: [stand_height_jumps]
    low_refz: [0.25]
    integrator: [bounded]
    mitigation: [none, gap]
