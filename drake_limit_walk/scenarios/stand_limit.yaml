# Paper Fig. 3(b, d): stand with the referential height above the reachable one, bounded integrator.
name: stand_limit
description: "stand, refz 0.30 m (out of reach), bounded integrator, 5 s"
controller: walking
duration: 5.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  schedule:
  - {start: 0.0, refz: 0.30}
