"""The LM iteration's linear algebra in compiled kernels (ours; numba), for `ik.solver`.

One iteration of the solver forms H = J^T W J + (E + w_bar) I and g = J^T W e, solves H dv = g
with the leg joints at a bound that step outward held fixed (the active set of
`PrioritizedIkSolver.solve_with_limits`), predicts the next step for the convergence test and
updates the multiplier accumulators. On 18 variables and ~30 rows each of these is a few
thousand flops; in numpy each was a call of a few microseconds (about a third of an
iteration). The kernels do the same arithmetic in one call each:

- `lm_step`: H, g, the Cholesky solve over the free variables (H is symmetric positive definite:
  J^T W J is positive semi-definite and the shift E + w_bar > 0), the active set (at most three
  rounds, as in the numpy version), the step clip. A failed factorisation (a pivot <= 0, only
  possible with non-finite inputs) is reported, and the solver falls back to its numpy path.
- `predict_step`: the next step with this iteration's H shifted by the energy change.
- `accumulate`: the accumulators' update and clamp, e + acc, E and the largest feet error.

The numpy path stays the reference: `tests/test_ik_solver.py` checks the kernels against it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["accumulate", "lm_step", "predict_step"]


@njit(cache=True)
def _cholesky_solve(H, g, free, dv, L, y):  # pragma: no cover - compiled
    """dv[free] = H[free, free]^-1 g[free], dv[~free] = 0; False if H is not positive definite."""
    n = H.shape[0]
    idx = np.empty(n, np.int64)
    m = 0
    for i in range(n):
        dv[i] = 0.0
        if free[i]:
            idx[m] = i
            m += 1
    for i in range(m):
        for j in range(i + 1):
            s = H[idx[i], idx[j]]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            if i == j:
                if not s > 0.0:
                    return False
                L[i, i] = np.sqrt(s)
            else:
                L[i, j] = s / L[j, j]
    for i in range(m):
        s = g[idx[i]]
        for k in range(i):
            s -= L[i, k] * y[k]
        y[i] = s / L[i, i]
    for i in range(m - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, m):
            s -= L[k, i] * y[k]
        y[i] = s / L[i, i]
    for i in range(m):
        dv[idx[i]] = y[i]
    return True


@njit(cache=True)
def _weighted_rows(J, w):  # pragma: no cover - compiled
    """W J (each row of J times its weight)."""
    rows, n = J.shape
    Jw = np.empty((rows, n))
    for r in range(rows):
        for i in range(n):
            Jw[r, i] = J[r, i] * w[r]
    return Jw


@njit(cache=True)
def _gradient(J, w, e, g):  # pragma: no cover - compiled
    """g = J^T W e."""
    g[:] = _weighted_rows(J, w).T @ e


@njit(cache=True)
def _normal_equations(J, w, e, H, g, shift):  # pragma: no cover - compiled
    """g = J^T W e and H = J^T W J + shift I (BLAS for the products)."""
    Jw = _weighted_rows(J, w)
    g[:] = Jw.T @ e
    H[:, :] = Jw.T @ J
    for i in range(H.shape[0]):
        H[i, i] += shift


@njit(cache=True)
def lm_step(J, w, e_eff, shift, q_leg, lower, upper, max_step, H, g, dv, free, L, y):  # pragma: no cover
    """One LM step into ``dv`` (free mask into ``free``, H and g kept for `predict_step`).

    Returns (the largest |dv| before the clip to ``max_step``, success).
    """
    n = J.shape[1]
    n_legs = q_leg.shape[0]
    _normal_equations(J, w, e_eff, H, g, shift)
    for i in range(n):
        free[i] = True
    if not _cholesky_solve(H, g, free, dv, L, y):
        return 0.0, False
    at_bound = False
    for k in range(n_legs):
        if q_leg[k] <= lower[k] + 1e-12 or q_leg[k] >= upper[k] - 1e-12:
            at_bound = True
    if at_bound:
        for _ in range(3):
            changed = False
            for k in range(n_legs):
                c = n - n_legs + k
                if not free[c]:
                    continue
                if (q_leg[k] <= lower[k] + 1e-12 and dv[c] < 0.0) or (
                        q_leg[k] >= upper[k] - 1e-12 and dv[c] > 0.0):
                    free[c] = False
                    changed = True
            if not changed:
                break
            if not _cholesky_solve(H, g, free, dv, L, y):
                return 0.0, False
    step = 0.0
    for i in range(n):
        a = abs(dv[i])
        if a > step:
            step = a
    if step > max_step:
        scale = max_step / step
        for i in range(n):
            dv[i] *= scale
    return step, True


@njit(cache=True)
def predict_step(J, w, e_eff, delta, H, g, free, dv, L, y):  # pragma: no cover - compiled
    """The largest |dv| of the next step with H + delta I (H shifted in place) and the new e;
    -1 if the factorisation fails."""
    n = H.shape[0]
    for i in range(n):
        H[i, i] += delta
    _gradient(J, w, e_eff, g)
    if not _cholesky_solve(H, g, free, dv, L, y):
        return -1.0
    step = 0.0
    for i in range(n):
        a = abs(dv[i])
        if a > step:
            step = a
    return step


@njit(cache=True)
def accumulate(e, acc, gains, limit, w, e_eff, n_high, multiplier, update):  # pragma: no cover
    """Multiplier mode: with ``update``, acc <- clamp(acc + gain e) on its rows (the stack's
    first rows), or acc / 2 where the gain is 0; then e_eff = e + acc there (e_eff = e
    otherwise). Returns (E of e_eff, max |e| over the first ``n_high`` rows)."""
    n_acc = acc.shape[0]
    for i in range(e.shape[0]):
        e_eff[i] = e[i]
    if multiplier:
        for i in range(n_acc):
            if update:
                a = acc[i] + gains[i] * e[i] if gains[i] > 0 else 0.5 * acc[i]
                acc[i] = min(max(a, -limit[i]), limit[i])
            e_eff[i] += acc[i]
    energy = 0.0
    for i in range(e.shape[0]):
        energy += e_eff[i] * w[i] * e_eff[i]
    feet = 0.0
    for i in range(n_high):
        a = abs(e[i])
        if a > feet:
            feet = a
    return 0.5 * energy, feet
