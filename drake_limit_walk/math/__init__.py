"""Pure math, no Drake systems: the COM-ZMP model's laws (`com_zmp`) and rotations (`rotation`)."""
