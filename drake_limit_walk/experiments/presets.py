"""Method presets: named lists of ``--set`` overrides, selectable per scenario (``preset:``), on
the command line (``--set preset=paper``) and as a sweep's ``method`` axis.

- **paper**: the paper's simulation as closely as the text allows (docs/paper_setting.md): the
  kinematic robot (state = IK solution, the paper's "simplified dynamics environment"), S from
  the sole corners within 1 mm of the ground (``support_region: corners``), every foot corner at
  high priority (the swing foot's too, no contact ramps), the two-level priority of [7] (feet >
  COM, multiplier LM: the closest to RoKi's "forced" cells), bounded integrator + gap mitigation
  (techniques 1 and 2), no weight manipulation, no COM x-y multipliers, no stabilizer, no
  command limiter (the schedule feeds the controller as is), the vertical law without our
  height-error saturation, the paper's g = 9.8, and of our remaining additions only those the
  walks need (the `paper_preset_audit` sweep measured each switched off; docs/paper_setting.md
  lists what is kept and why).
- **proposed**: bounded integrator + gap mitigation + gap-scaled COM weight, on the scenario's
  robot with the package's defaults (which include our additions: COM x-y multipliers, a swing
  foot at weight 0.3 with ramps, the torso stabilizer in physics, the command limiter).
- **conventional**: naive integrator, no mitigation, no weight manipulation.
- **technique3_none**, **technique3_com_weight**, **technique3_contact_weights**: the paper's
  technique 3 in each of the two readings its text allows, or neither, set on top of any of the
  above (``--set preset=paper --set preset=technique3_contact_weights``). The introduction
  describes it as "manipulation of low-priority weights to decrease continuously the error
  between desired and actual value of COM": ``com_weight``, the COM's weight scaled down by the
  gap (the law is ours, `TaskWeightScheduler`). The conclusion lists it as "weight manipulation
  of contact points": ``contact_weights``, a swinging foot's corners below full weight (so out
  of the high-priority set) and raised-cosine ramps at lift-off and touchdown (the weight 0.3 and
  the 0.08 s ramps are ours, `WalkingController`). ``none`` has both off, with every corner at
  full weight, as in the paper's walks ("all corners were given high-priority", §5; "the walking
  controller with techniques 1) and 2) applied", §6): the ``paper`` preset's choice.

A preset in a scenario file is applied first and the file's own fields on top of it; on the
command line it is applied where it appears among the ``--set`` overrides.
"""

PRESETS: dict[str, list[str]] = {
    "paper": [
        "walking.robot=ideal",
        "walking.actual_com=ik",
        "walking.integrator.mode=bounded",
        "walking.mitigation.mode=gap",
        "walking.mitigation.previous=raw",
        # Technique 3 in neither reading: every corner at full weight, as in the paper's walks.
        "preset=technique3_none",
        "walking.ik.priority=multiplier",
        "walking.ik.foot_task=corners",
        "walking.ik.com_horizontal_multiplier=false",
        "walking.ik.knee_bound=joint",
        "walking.stabilizer.enabled=false",
        "walking.command_limits.enabled=false",
        "walking.controller.max_height_error=0",
        "walking.controller.reanchor_time=0",
        "walking.controller.support_region=corners",
        "walking.controller.touchdown=clock",
        "walking.controller.early_touchdown_lead=0",
        "walking.controller.com_height_reference=world",
        "walking.controller.recovery_step_lateral_gain=0",
        "walking.controller.standing_step_threshold=0",
        # The paper's g (§2: "g = 9.8m/s2").
        "walking.gravity=9.8",
        # Ours, off where the walks do without them (docs/paper_setting.md, the audit sweep).
        "walking.controller.yaw_aware_separation=false",
        "walking.controller.sideward_oscillation_width=false",
        "walking.controller.max_target_yaw_speed=1000",
        "walking.ik.multiplier_limit=1000",
    ],
    "proposed": ["walking.integrator.mode=bounded", "walking.mitigation.mode=gap",
                 "walking.task_weights.gap_scaling=true"],
    "conventional": ["walking.integrator.mode=naive", "walking.mitigation.mode=none",
                     "walking.task_weights.gap_scaling=false"],
    "technique3_none": ["walking.task_weights.gap_scaling=false", "walking.controller.swing_foot_weight=1.0",
                        "walking.controller.contact_ramp=false"],
    "technique3_com_weight": ["walking.task_weights.gap_scaling=true", "walking.controller.swing_foot_weight=1.0",
                              "walking.controller.contact_ramp=false"],
    "technique3_contact_weights": ["walking.task_weights.gap_scaling=false",
                                   "walking.controller.swing_foot_weight=0.3", "walking.controller.contact_ramp=true"],
}
# The two readings of technique 3 (and neither), as the ablation's ``weights`` axis names them.
TECHNIQUE_3_READINGS = ("none", "com_weight", "contact_weights")
