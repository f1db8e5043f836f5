"""Writes the tracking tables of docs/sweeps.md ("Following the command") and copies the maps,
from finished sweeps (after, and before: the first release's stepping at 307b86c with today's
stride metric, run on the same specs):

    drake-limit-walk sweep directions --out results/sweeps/directions --jobs 2
    drake-limit-walk sweep directions_turn --out results/sweeps/directions_turn --jobs 2
    drake-limit-walk sweep crouched --out results/sweeps/crouched --jobs 2
    python docs/make_direction_docs.py [--directions DIR] [--directions-turn DIR] [--crouched DIR]
        [--before-directions DIR] [--before-directions-turn DIR] [--before-crouched DIR]

Cells: F<t> fell at t [s]; otherwise achieved ÷ commanded on the two axes of the plane (forward /
sideward or forward / yaw; '-' where an axis has no command), '*' where a ratio is outside
0.85-1.15 (the tracking issue's 15 %), ' c' where the command limiter clipped the command at the
robot's reach (the ratio is of the asked command).
"""

import argparse
import shutil
from pathlib import Path

from drake_limit_walk.experiments.sweep import read_table

DOCS = Path(__file__).resolve().parent
VX, VY, YAW, REFZ = ("walking.schedule[0].vx", "walking.schedule[0].vy", "walking.schedule[0].yaw_rate", "refz")
TOLERANCE = 0.15


def _ratio(value) -> str:
    if value is None or value != value:
        return "-"
    return f"{value:.2f}" + ("*" if abs(value - 1.0) > TOLERANCE else "")


def _cell(row, second: str) -> str:
    if row["status"] != "ok":
        return row["status"]
    clipped = " c" if isinstance(row.get("command_clipped_axes"), str) else ""
    if row["fell"]:
        return f"F{row['fall_time_s']:.1f}{clipped}"
    return f"{_ratio(row['forward_tracking_ratio'])}/{_ratio(row[second])}{clipped}"


def grid_markdown(table, y_axis: str, second: str, label: str) -> str:
    """One table per refz value (if the sweep has that axis): rows y_axis, columns vx."""
    out = []
    groups = table.groupby(REFZ, sort=False) if REFZ in table else [(None, table)]
    for refz, sub in groups:
        xs, ys = sorted(sub[VX].unique()), sorted(sub[y_axis].unique())
        if refz is not None:
            out.append(f"refz {refz:.2f} m:\n")
        out.append(f"| {label} \\ vx | " + " | ".join(f"{x:g}" for x in xs) + " |")
        out.append("|---|" + "---|" * len(xs))
        for y in ys:
            cells = []
            for x in xs:
                row = sub[(sub[VX] == x) & (sub[y_axis] == y)].iloc[0]
                cells.append(_cell(row, second))
            out.append(f"| {y:g} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def counts(table, second: str) -> str:
    """Walked / fell / within 15 % on both axes, per refz."""
    lines = []
    groups = table.groupby(REFZ, sort=False) if REFZ in table else [(None, table)]
    for refz, sub in groups:
        moving = sub[(sub[VX] != 0) | (sub.get(VY, 0) != 0) | (sub.get(YAW, 0) != 0)]
        walked = moving[moving["status"].eq("ok") & ~moving["fell"].astype(bool)]

        def within(r):
            return all(v is None or v != v or abs(v - 1.0) <= TOLERANCE
                       for v in (r["forward_tracking_ratio"], r[second]))

        good = sum(within(r) for r in walked.to_dict("records"))
        where = f"refz {refz:.2f}: " if refz is not None else ""
        lines.append(f"{where}{len(walked)} of {len(moving)} moving commands walk, {good} within 15 % on both axes, "
                     f"{len(moving) - len(walked)} fall")
    return "; ".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--directions", default="results/sweeps/directions")
    parser.add_argument("--directions-turn", default="results/sweeps/directions_turn")
    parser.add_argument("--crouched", default="results/sweeps/crouched")
    parser.add_argument("--before-directions", default=None)
    parser.add_argument("--before-directions-turn", default=None)
    parser.add_argument("--before-crouched", default=None)
    args = parser.parse_args()
    data, images = DOCS / "data", DOCS / "images" / "sweeps"
    text = []
    for name, folder, y_axis, second, label in (
            ("directions", args.directions, VY, "sideward_tracking_ratio", "vy"),
            ("directions_turn", args.directions_turn, YAW, "yaw_tracking_ratio", "yaw rate"),
            ("crouched", args.crouched, YAW, "yaw_tracking_ratio", "yaw rate"),
            ("directions_before", args.before_directions, VY, "sideward_tracking_ratio", "vy"),
            ("directions_turn_before", args.before_directions_turn, YAW, "yaw_tracking_ratio", "yaw rate"),
            ("crouched_before", args.before_crouched, YAW, "yaw_tracking_ratio", "yaw rate")):
        if folder is None:
            continue
        table = read_table(folder)
        table.to_csv(data / f"{name}.csv", index=False)
        text.append(f"### {name}\n\n{counts(table, second)}\n\n{grid_markdown(table, y_axis, second, label)}")
        for png in sorted((Path(folder) / "maps").glob("*.png")):
            if png.stem == "fell" or png.stem.endswith("tracking_ratio"):
                shutil.copy(png, images / f"{name}_{png.name}")
    (data / "directions_tables.md").write_text("\n".join(text), encoding="utf-8")


if __name__ == "__main__":
    main()
