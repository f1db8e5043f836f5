"""Two runs of one sweep side by side (e.g. `builtins` before and after a change), by point: the
scenario and the sweep's axes (the columns between ``seed`` and ``status``; a sweep over one base
scenario, such as `terrain`, has no scenario column).

Prints (1) every metric that moved: in how many scenarios it is equal to the bit and its largest
change, then the metrics equal everywhere; (2) the outcome table: fell, the command followed on
the main axis, the stretched-knee fraction, the largest gap, the CoP inside its polygon, the
largest touchdown tilt and the servo at its limit, "before → after" where they differ. Usage::

    python docs/compare_sweeps.py BEFORE/sweep.csv AFTER/sweep.csv
"""

import sys

import numpy as np
import pandas as pd

# Columns that are the run's bookkeeping or its machine's speed, not its behaviour.
SKIP = {"point", "index", "seed", "status", "error", "started_at", "point_wall_time_s", "wall_time_s",
        "real_time_factor", "ik_time_per_tick_median_ms"}


def _fmt(v, kind: str = "f") -> str:
    if pd.isna(v):
        return "-"
    if kind == "mm":
        return f"{v * 1e3:.3f}" if v < 1 else f"{v:.3f} m"
    return f"{v:.3f}"


def _by_point(path: str) -> pd.DataFrame:
    """A sweep's table indexed by its point's label: the scenario (if an axis), then each axis as
    name=value."""
    table = pd.read_csv(path)
    cols = list(table.columns)
    axes = cols[cols.index("seed") + 1:cols.index("status")]
    label = table["scenario"].astype(str) if "scenario" in axes else pd.Series("", index=table.index)
    for a in (a for a in axes if a != "scenario"):
        label = label + f" {a}=" + table[a].astype(str)
    return table.set_index(label.str.strip())


def main(argv: list[str]) -> None:
    before_path, after_path = argv
    after = _by_point(after_path)
    before = _by_point(before_path).reindex(after.index)
    print("| metric | scenarios equal | largest change (scenario: before → after) |")
    print("|---|---|---|")
    equal = []
    for c in (c for c in after.columns if c in before.columns and c not in SKIP):
        a, b = before[c], after[c]
        same = (a == b) | (a.isna() & b.isna())
        if same.all():
            equal.append(c)
            continue
        d = (pd.to_numeric(b, errors="coerce").astype(float) - pd.to_numeric(a, errors="coerce").astype(float)).abs()
        d[same] = -1.0
        s = d.fillna(np.inf).idxmax()
        print(f"| `{c}` | {int(same.sum())} of {len(same)} | {s}: {a[s]:.4g} → {b[s]:.4g} |")
    print("\nEqual in every scenario: " + ", ".join(f"`{c}`" for c in equal) + ".\n")

    def cell(s, c, kind="f"):
        x, y = _fmt(before.at[s, c], kind), _fmt(after.at[s, c], kind)
        return x if x == y else f"{x} → {y}"

    print("| scenario | fell at [s] | command followed (main axis) | stance ticks with the knee stretched | "
          "largest gap [mm] | CoP inside its polygon | largest touchdown tilt [deg] | servo at its limit |")
    print("|---|---|---|---|---|---|---|---|")
    for s in after.index:
        fell = cell(s, "fall_time_s") if (after.at[s, "fell"] or before.at[s, "fell"]) else "no"
        axis = ("yaw_tracking_ratio" if not pd.isna(after.at[s, "yaw_tracking_ratio"]) else
                next((c for c in ("forward_tracking_ratio", "sideward_tracking_ratio")
                      if not pd.isna(after.at[s, c])), None))
        print(f"| {s} | {fell} | {cell(s, axis) if axis else '-'} | {cell(s, 'stretched_knee_fraction')} | "
              f"{cell(s, 'max_com_gap_m', 'mm')} | {cell(s, 'cop_inside_fraction')} | "
              f"{cell(s, 'touchdown_foot_tilt_max_deg')} | {cell(s, 'servo_saturation_fraction')} |")


if __name__ == "__main__":
    main(sys.argv[1:])
