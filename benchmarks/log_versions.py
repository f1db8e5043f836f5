"""Figure: one run's logs from this checkout beside the same run's from another git revision.

For a change that keeps the loop and changes what a log row means (issue 26: the log records
what the blocks used at each tick, not what a publish-time logger read before the plant's step),
this runs the scenario in both versions (each in its own process, a git worktree of REV put on
``PYTHONPATH``), prints which logged series are equal to the bit and how far the others moved, and
draws the series the metrics read, both versions over each other, in a window around a
touchdown. Usage::

    python benchmarks/log_versions.py REV [--scenario walk_forward] [--duration 10]
        [--window 4.0 5.0] [--out docs/images/log_versions.png]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from _versions import REPO, run_worker, short_rev, this_checkout, worktree

_WORKER = r"""
import sys
import numpy as np
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
import json
import drake_limit_walk
name, duration, out = sys.argv[1:4]
r = run_scenario(load_scenario(name, ["record.replay=false", f"duration={duration}"]), progress=False)
np.savez(out, **r.logs, **{f"series_{k}": v for k, v in r.series.items() if isinstance(v, np.ndarray)})
print(json.dumps({"package": drake_limit_walk.__file__}))
"""

# (log name, column, label [unit], scale) drawn, both versions over each other.
PANELS = (("com_position", 1, "measured COM y [mm]", 1e3), ("designed_zmp", 1, "designed ZMP y [mm]", 1e3),
          ("gap", None, "|desired - actual COM| [mm]", 1e3),
          ("corner_forces", None, "sole-corner forces, sum [N]", 1.0))


def _run(path: Path, scenario: str, duration: float, out: Path) -> dict[str, np.ndarray]:
    run_worker(path, [sys.executable, "-c", _WORKER, scenario, str(duration), str(out)])
    return dict(np.load(out))


def _series(logs: dict[str, np.ndarray], name: str, column: int | None) -> np.ndarray:
    if name == "gap":
        return np.linalg.norm(logs["desired_com"] - logs["actual_com"], axis=1)
    if column is None:
        return logs[name].sum(axis=1)
    return logs[name][:, column]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev")
    parser.add_argument("--scenario", default="walk_forward")
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--window", type=float, nargs=2, default=(4.0, 5.0))
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "images" / "log_versions.png")
    args = parser.parse_args(argv)
    here, rev = this_checkout(), short_rev(args.rev)
    with worktree(args.rev) as old:
        before = _run(old, args.scenario, args.duration, old / "before.npz")
        after = _run(REPO, args.scenario, args.duration, old / "after.npz")
    # Rows by tick time (the later version may lack the last instant: it logs executed ticks only).
    common = np.intersect1d(before["t"], after["t"])
    rows = {k: np.searchsorted(v["t"], common) for k, v in (("before", before), ("after", after))}
    print(f"{args.scenario}, {args.duration:g} s: {len(before['t'])} rows at {rev}, {len(after['t'])} at {here}; "
          f"{len(common)} tick times in both\n")
    print("| logged series | equal to the bit | largest difference |")
    print("|---|---|---|")
    for name in sorted(set(before) & set(after) - {"t", "ik_wall_time"}):
        a, b = before[name][rows["before"]], after[name][rows["after"]]
        if a.shape != b.shape:
            print(f"| {name} | shapes {a.shape} / {b.shape} | |")
            continue
        diff = float(np.nanmax(np.abs(a - b))) if a.size else 0.0
        print(f"| {name} | {'yes' if diff == 0 else 'no'} | {diff:.3g} |")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(PANELS), 1, figsize=(8, 2.0 * len(PANELS)), sharex=True)
    for ax, (name, column, label, scale) in zip(axes, PANELS):
        for logs, style, version in ((before, dict(color="tab:gray", lw=2.5), f"{rev} (publish-time loggers)"),
                                     (after, dict(color="tab:blue", lw=1.0), f"{here} (what the loop used)")):
            t = logs["t"]
            keep = (t >= args.window[0]) & (t <= args.window[1])
            ax.plot(t[keep], _series(logs, name, column)[keep] * scale, label=version, **style)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[0].set_title(f"{args.scenario}: the same run logged two ways", fontsize=9)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=80)
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
