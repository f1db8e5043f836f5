"""The robust prioritized IK: task objects, the Levenberg-Marquardt solver, its oracle, postures.

- `config`: `IkConfig` (priority mode, foot task, tolerances, default weights).
- `tasks/`: one task per module (sole corners, sole pose, COM, torso, posture), each with its
  rows, error and Jacobian written into the solver's preallocated arrays.
- `solver`: `PrioritizedIkSolver` (LM loop, multipliers, active-set joint limits).
- `oracle`: Drake's `InverseKinematics` (SNOPT) on the same targets, for tests and benchmarks.
- `posture`: standing postures and the COM-height workspace.
"""

from drake_limit_walk.ik.solver import IkConfig, IkResult, IkTargets, PrioritizedIkSolver

__all__ = ["IkConfig", "IkResult", "IkTargets", "PrioritizedIkSolver"]
