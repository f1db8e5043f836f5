"""`Task`: one block of rows of the prioritized IK (mink's `Task`, with rows, weight and priority).

A task owns ``rows`` consecutive rows of the stacked error e and Jacobian J. The solver allocates
e and J once and binds each task to its slice (`bind`), so an iteration allocates nothing: it
sets the solver's kinematics to q (`drake_limit_walk.ik.kinematics`: Drake's functions or the
compiled tree, one interface), then calls `compute_error` on every task, and `compute_jacobian`
when it needs J.

Conventions (world frame): e = x_d - x(q) for position rows, e = log(R_d R^T) for attitude rows;
J = dx/dv on the IK's variables v (base angular then translational velocity, then the 12 leg
joints), so that e changes by -J dv to first order. ``rotation_rows`` names the attitude rows
(the finite-difference check in ``tests/test_ik_tasks.py`` needs it).

Priority: ``weight_index`` picks the task's weight from the five task weights (`TASKS` order);
``multiplier_rows`` are the rows that get an accumulator in the multiplier mode (the high
priority), clamped at ``multiplier_limit``; ``high_priority`` tasks must meet
``foot_tolerance`` for the multiplier mode to stop iterating.
"""

import abc

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from drake_limit_walk.ik.config import TASKS, IkTargets


class Task(abc.ABC):
    """Base class; subclasses set ``name``, ``rows`` and the per-row geometry."""

    #: The task's name, one of `TASKS` (its weight and residual slot).
    name: str = ""
    #: Number of rows.
    rows: int = 0
    #: Rows that are rotation vectors (local indices).
    rotation_rows: tuple[int, ...] = ()
    #: High-priority task (multiplier mode: accumulators on every row; convergence test).
    high_priority: bool = False
    #: The Jacobian does not depend on q: it is written at `bind` and the solver never asks
    #: for it again (the posture's selector; the torso's, see `TorsoTask`).
    constant_jacobian: bool = False

    def __init__(self, plant: MultibodyPlant, kinematics, columns: np.ndarray):
        """
        Args:
            plant: the kinematic plant.
            kinematics: the solver's kinematics backend (set to q by the solver before each
                use), a `DrakeKinematics` or `TreeKinematics` built on ``plant`` and ``columns``.
            columns: the plant velocity indices of the IK's variables (base 6, legs 12).
        """
        self.plant = plant
        self.kinematics = kinematics
        self.columns = columns
        # The task's weight (and residual slot) among the five task weights.
        self.weight_index = TASKS.index(self.name)
        self.multiplier_rows = np.arange(self.rows) if self.high_priority else np.zeros(0, int)
        self.multiplier_limit = 0.0
        self._e = np.zeros(self.rows)
        self._J = np.zeros((self.rows, len(columns)))

    def bind(self, e: np.ndarray, J: np.ndarray) -> None:
        """Writes go to these views of the solver's stacked arrays from now on."""
        if e.shape != (self.rows,) or J.shape != (self.rows, len(self.columns)):
            raise ValueError(f"task {self.name!r}: views {e.shape}, {J.shape} do not fit "
                             f"{self.rows} rows x {len(self.columns)} columns")
        self._e, self._J = e, J

    @property
    def error(self) -> np.ndarray:
        """The last computed error rows (a view)."""
        return self._e

    @property
    def jacobian(self) -> np.ndarray:
        """The last computed Jacobian rows (a view)."""
        return self._J

    @abc.abstractmethod
    def set_target(self, targets: IkTargets) -> None:
        """Stores what does not change during one solve."""

    @abc.abstractmethod
    def compute_error(self) -> None:
        """Writes e at the kinematics' configuration."""

    @abc.abstractmethod
    def compute_jacobian(self) -> None:
        """Writes J at the kinematics' configuration."""

    def row_weights(self, weight: float) -> np.ndarray:
        """Per-row weights for the task weight ``weight``."""
        return np.full(self.rows, weight)

    def residual(self) -> float:
        """A scalar summary of the last error (the norm, unless the task says otherwise)."""
        return float(np.sqrt(self._e @ self._e))
