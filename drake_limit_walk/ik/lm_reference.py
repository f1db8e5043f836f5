"""The LM iteration's linear algebra in numpy: the reference of the compiled kernels.

The same three steps as `ik.lm_step`, with the same signatures (work arrays written in place),
so the solver picks one implementation once (``IkConfig.compiled_step``) and its loop reads as
one algorithm; the compiled kernels fall back to these if a factorisation fails (which only
non-finite inputs can cause). `tests/test_ik_solver.py` checks the two against each other.

- `lm_step`: H = J^T W J + shift I, g = J^T W e, H dv = g by LAPACK's Cholesky with the leg
  joints at a bound that step outward held fixed (`solve_with_limits`), the step clipped.
- `predict_step`: the next step with H shifted by the energy change, over the same free set.
- `accumulate`: the multiplier accumulators' update and clamp, e + acc, E, the feet error.

The leg joints are the last ``len(q_leg)`` variables (after the floating base's 6).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack

__all__ = ["accumulate", "lm_step", "predict_step", "solve_free", "solve_with_limits", "spd_solve"]

_dposv = lapack.dposv


def spd_solve(H: np.ndarray, g: np.ndarray) -> np.ndarray:
    """H x = g for the LM's symmetric positive definite H (J^T W J + (E + w_bar) I).

    LAPACK's Cholesky solve (``dposv``, one call: ~2.6 us for 18 x 18 against ~10 us for
    `numpy.linalg.solve`'s LU, which also pays numpy's error-state setup); it reads H's upper
    triangle. Falls back to the LU solve if H is not numerically positive definite.
    """
    _, x, info = _dposv(H, g)
    if info != 0:
        return np.linalg.solve(H, g)
    return x


def solve_free(H: np.ndarray, g: np.ndarray, free: np.ndarray | None) -> np.ndarray:
    """H dv = g over the free variables (None: all), the others zero."""
    if free is None:
        return spd_solve(H, g)
    dv = np.zeros(H.shape[0])
    idx = np.flatnonzero(free)
    dv[idx] = spd_solve(H.take(idx, 0).take(idx, 1), g[idx])
    return dv


def solve_with_limits(H: np.ndarray, g: np.ndarray, q_leg: np.ndarray, lower: np.ndarray,
                      upper: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Solves H dv = g with the leg joints at a bound, stepping outward, held fixed (at most
    three rounds). Returns (dv, the free-variable mask; None when every variable is free)."""
    dv = spd_solve(H, g)
    n_legs = len(q_leg)
    at_lower = q_leg <= lower + 1e-12
    at_upper = q_leg >= upper - 1e-12
    if not (at_lower.any() or at_upper.any()):
        return dv, None
    base = np.ones(H.shape[0] - n_legs, dtype=bool)
    held = np.zeros(n_legs, dtype=bool)  # leg joints removed from the solve so far
    for _ in range(3):
        legs = dv[-n_legs:]
        blocked = (at_lower & (legs < 0)) | (at_upper & (legs > 0))
        if not (blocked & ~held).any():
            break
        held |= blocked
        dv = solve_free(H, g, np.concatenate([base, ~held]))
    return dv, (np.concatenate([base, ~held]) if held.any() else None)


def lm_step(J, w, e_eff, shift, q_leg, lower, upper, max_step, H, g, dv, free, L, y):
    """One LM step into ``dv`` (free mask into ``free``, H and g kept for `predict_step`; L and y
    unused, as in the kernel's signature). Returns (the largest |dv| before the clip to
    ``max_step``, True)."""
    JtW = J.T * w
    H[:, :] = JtW @ J
    H.flat[:: H.shape[0] + 1] += shift
    g[:] = JtW @ e_eff
    step_dv, mask = solve_with_limits(H, g, q_leg, lower, upper)
    free[:] = True if mask is None else mask
    step = np.abs(step_dv).max()
    if step > max_step:
        step_dv *= max_step / step
    dv[:] = step_dv
    return float(step), True


def predict_step(J, w, e_eff, delta, H, g, free, dv, L, y):
    """The largest |dv| of the next step with H + delta I (H shifted in place) and the new e,
    over the free set of the last `lm_step`."""
    H.flat[:: H.shape[0] + 1] += delta
    g[:] = (J.T * w) @ e_eff
    dv[:] = solve_free(H, g, None if free.all() else free)
    return float(np.abs(dv).max())


def accumulate(e, acc, gains, limit, w, e_eff, n_high, multiplier, update):
    """Multiplier mode: with ``update``, acc <- clamp(acc + gain e) on its rows (the stack's
    first rows), or acc / 2 where the gain is 0; then e_eff = e + acc there (e_eff = e
    otherwise). Returns (E of e_eff, max |e| over the first ``n_high`` rows)."""
    n_acc = len(acc)
    if multiplier and update:
        acc[:] = np.where(gains > 0, acc + gains * e[:n_acc], 0.5 * acc)
        np.minimum(np.maximum(acc, -limit, out=acc), limit, out=acc)
    e_eff[:] = e
    if multiplier:
        e_eff[:n_acc] += acc
    return 0.5 * float(e_eff @ (w * e_eff)), (float(np.abs(e[:n_high]).max()) if n_high else 0.0)
