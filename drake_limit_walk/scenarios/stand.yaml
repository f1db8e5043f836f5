# The foundation check: the servo alone holds a bent-knee standing posture (COM 0.27 m).
name: stand
description: "servo only, bent knees (COM 0.27 m), 5 s: the robot stands still"
duration: 5.0
initial_com_height: 0.27
controller: hold
