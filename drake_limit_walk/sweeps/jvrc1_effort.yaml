# JVRC-1 with the URDF's effort limits lifted (servo.motor_limits=false; issue 25, docs/robots.md):
# its bent-knee built-ins, proposed and conventional in physics. Every joint of the URDF has
# effort="100" (the fingers too), and a bent-knee single support of this 62 kg robot asks its
# knee for more (docs/knee_torque.py); this sweep measures what the controller does without it.
name: jvrc1_effort
description: "JVRC-1: its bent-knee built-ins with the effort limits lifted x proposed, conventional (physics)"
set:
- stop_on_fall=true
- servo.motor_limits=false
axes:
  scenario: [jvrc1_walk, jvrc1_walk_backward, jvrc1_walk_crouched]
  method: [proposed, conventional]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [jvrc1_walk_backward]
    method: [proposed]
