# Eq. 10's dp[k-1], read two ways (docs/mitigation.md): "raw", the integrator's output dp[k-1]
# (the symbol eq. 10 writes), and "mitigated", the target the IK got at k-1, dp*[k-1]; the gap
# mitigation (eqs. 10-12) behind both integrators, standing at the limit and walking above and
# below reach, in the paper's kinematic setting and in physics. 5 s each.
name: mitigation_readings
description: "eq. 10's dp[k-1] (raw | mitigated) x integrator x scenario x setting, gap mitigation, 5 s"
set:
- stop_on_fall=true
- duration=5.0
axes:
  scenario: [stand_limit, walk_forward, walk_crouched]
  setting:
    options:
      paper: [preset=paper]
      physics: [preset=proposed]
  integrator:
    keys: [walking.integrator.mode]
    values: [naive, bounded]
  previous:
    keys: [walking.mitigation.previous]
    values: [raw, mitigated]
  mitigation:
    keys: [walking.mitigation.mode]
    values: [gap]
timeout_s: 600
quick:
  set: [duration=1.0]
  axes:
    scenario: [stand_limit]
    setting: [paper]
    integrator: [naive]
