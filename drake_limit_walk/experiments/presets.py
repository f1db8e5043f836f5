"""Method presets: named lists of ``--set`` overrides, selectable per scenario (``preset:``), on
the command line (``--set preset=paper``) and as a sweep's ``method`` axis.

- **paper**: the paper's simulation as closely as the text allows (docs/paper_setting.md): the
  kinematic robot (state = IK solution, the paper's "simplified dynamics environment"), S from
  the sole corners within 1 mm of the ground, every foot corner at high priority (the swing
  foot's too, no contact ramps), the two-level priority of [7] (feet > COM, multiplier LM: the
  closest to RoKi's "forced" cells), bounded integrator + gap mitigation (techniques 1 and 2),
  no weight manipulation, no COM x-y multipliers, no stabilizer, no command limiter (the schedule
  feeds the controller as is), the vertical law without our height-error saturation.
- **proposed**: bounded integrator + gap mitigation + gap-scaled COM weight, on the scenario's
  robot with the package's defaults (which include our additions: COM x-y multipliers, a swing
  foot at weight 0.3 with ramps, the torso stabilizer in physics, the command limiter).
- **conventional**: naive integrator, no mitigation, no weight manipulation.

A preset in a scenario file is applied first and the file's own fields on top of it; on the
command line it is applied where it appears among the ``--set`` overrides.
"""

PRESETS: dict[str, list[str]] = {
    "paper": [
        "walking.robot=ideal",
        "walking.actual_com=ik",
        "walking.integrator.mode=bounded",
        "walking.mitigation.mode=gap",
        "walking.task_weights.gap_scaling=false",
        "walking.ik.priority=multiplier",
        "walking.ik.foot_task=corners",
        "walking.ik.com_horizontal_multiplier=false",
        "walking.controller.swing_foot_weight=1.0",
        "walking.controller.contact_ramp=false",
        "walking.stabilizer.enabled=false",
        "walking.command_limits.enabled=false",
        "walking.controller.max_height_error=0",
        "walking.controller.reanchor_time=0",
    ],
    "proposed": ["walking.integrator.mode=bounded", "walking.mitigation.mode=gap",
                 "walking.task_weights.gap_scaling=true"],
    "conventional": ["walking.integrator.mode=naive", "walking.mitigation.mode=none",
                     "walking.task_weights.gap_scaling=false"],
}
