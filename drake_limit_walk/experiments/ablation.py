"""What each technique buys: the ablation table, its picture and the per-technique effects.

The `ablation` sweep (``drake_limit_walk/sweeps/ablation.yaml``) runs every combination of the
paper's three techniques and its section-4 feet task — integrator {naive, bounded}, mitigation
{none, gap, recompute}, feet {attitude, corners}, weight manipulation {none, com_weight,
contact_weights} (the two readings of technique 3, `presets.TECHNIQUE_3_READINGS`) — on six
scenarios, in the paper setting (kinematic robot) and in physics. From its sweep table this
module writes (`write_ablation`):

- ``ablation.csv`` / ``ablation.md``: one row per cell with its outcome and the numbers the
  outcome rests on (fall time, tracking of the scenario's main command axis, largest COM gap,
  foot-task error, ZMP outside S, IK solves per tick, mitigation active, peak joint speed, servo
  saturation);
- ``ablation.png``: the cells as a grid coloured by outcome (rows: scenario × setting; columns:
  technique combinations);
- ``effects.md``: per technique and setting, the cells that differ only in that technique
  paired up: how many fall with one value and not the other, and the medians of the gap, peak
  joint speed, saturation and tracking error on both sides.

Outcome classes (thresholds ours, chosen to separate what the sweep shows, not tuned to it):
``fell``; ``wound up`` (walked, but the reference COM left the robot by more than
`WIND_UP_GAP`: the integrator's state no longer describes the robot); ``off command`` (walked
with the gap small, but the main axis's achieved/commanded ratio outside `TRACKING_BAND`);
``ok``; ``failed`` (the run did not finish).
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np

from drake_limit_walk.experiments.sweep import SCENARIO_AXIS

TECHNIQUES = ("integrator", "mitigation", "feet", "weights")
SETTING_AXIS = "setting"  # (the ablation spec's option axis of settings)
# A COM gap beyond this means the reference has wound up [m] (ours; stands at the limit show
# 0.17 m naive and 0.2 mm bounded, so any value in between separates them).
WIND_UP_GAP = 0.05
# Achieved / commanded on the main axis outside this band is "off command" (ours).
TRACKING_BAND = (0.7, 1.3)
OUTCOMES = ("ok", "off command", "wound up", "fell", "failed")
OUTCOME_COLOURS = ("#2e7d32", "#f9a825", "#ef6c00", "#c62828", "#9e9e9e")
CELL_METRICS = ("fall_time_s", "tracking_axis", "tracking_ratio", "max_com_gap_m", "max_foot_task_error_m",
                "zmp_outside_support_fraction", "ik_solves_per_tick_mean", "mitigation_active_fraction",
                "peak_joint_speed_radps", "servo_saturation_fraction")


def main_axis(row) -> tuple[str | None, float | None]:
    """The scenario's main command axis (yaw if turning, else the larger of forward/sideward)
    and its achieved/commanded ratio; (None, None) for a stand."""
    yaw, vx, vy = (row.get(f"commanded_{k}") for k in
                   ("yaw_rate_radps", "forward_velocity_mps", "sideward_velocity_mps"))
    if yaw is not None and abs(yaw) >= 1e-3:
        return "yaw", row.get("yaw_tracking_ratio")
    if vx is None or vy is None or max(abs(vx), abs(vy)) < 1e-3:
        return None, None
    if abs(vy) > abs(vx):
        return "sideward", row.get("sideward_tracking_ratio")
    return "forward", row.get("forward_tracking_ratio")


def _nan_to_none(value):
    return None if value is None or (isinstance(value, float) and np.isnan(value)) else value


def outcome(row) -> str:
    """The cell's outcome class (see the module docstring)."""
    if row.get("status") != "ok":
        return "failed"
    if bool(row.get("fell")):
        return "fell"
    gap = _nan_to_none(row.get("max_com_gap_m"))
    if gap is not None and gap > WIND_UP_GAP:
        return "wound up"
    ratio = _nan_to_none(main_axis(row)[1])
    if ratio is not None and not TRACKING_BAND[0] <= ratio <= TRACKING_BAND[1]:
        return "off command"
    return "ok"


def ablation_cells(table, axes: list[str] | None = None):
    """One row per cell: the axes (default: the ablation's, those the table has), ``outcome``
    and `CELL_METRICS` (pandas DataFrame)."""
    import pandas as pd

    if axes is None:
        axes = [a for a in (SCENARIO_AXIS, SETTING_AXIS, *TECHNIQUES) if a in table]
    rows = []
    for row in table.to_dict("records"):
        row = {k: _nan_to_none(v) for k, v in row.items()}
        axis, ratio = main_axis(row)
        cell = {a: row[a] for a in axes}
        if "weights" in cell and isinstance(cell["weights"], bool):  # (an older table: gap_scaling)
            cell["weights"] = "com_weight" if cell["weights"] else "none"
        cell["outcome"] = outcome(row)
        cell.update({k: row.get(k) for k in CELL_METRICS})
        cell["tracking_axis"], cell["tracking_ratio"] = axis, ratio
        rows.append(cell)
    return pd.DataFrame(rows, columns=[*axes, "outcome", *CELL_METRICS])


def _fmt(value, spec: str) -> str:
    value = _nan_to_none(value)
    if value is None:
        return "–"
    return format(value, spec)


def cells_markdown(cells) -> str:
    """The cells as a Markdown table: the axis columns (those before ``outcome``), the outcome
    and the numbers."""
    axes = list(cells.columns[:list(cells.columns).index("outcome")])
    head = [*axes, "outcome", "fell at [s]", "tracking", "max gap [mm]", "feet err [mm]", "ZMP out", "IK/tick",
            "mitig. on", "peak q̇ [rad/s]", "sat."]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]

    def mm(value):
        return None if value is None else 1e3 * value

    for r in cells.to_dict("records"):
        r = {k: _nan_to_none(v) for k, v in r.items()}
        tracking = "–" if r["tracking_axis"] is None else f"{r['tracking_axis']} {_fmt(r['tracking_ratio'], '.2f')}"
        lines.append("| " + " | ".join([
            *(str(r[a]) for a in axes), r["outcome"], _fmt(r["fall_time_s"], ".2f"), tracking,
            _fmt(mm(r["max_com_gap_m"]), ".1f"), _fmt(mm(r["max_foot_task_error_m"]), ".3f"),
            _fmt(r["zmp_outside_support_fraction"], ".3f"), _fmt(r["ik_solves_per_tick_mean"], ".2f"),
            _fmt(r["mitigation_active_fraction"], ".2f"), _fmt(r["peak_joint_speed_radps"], ".1f"),
            _fmt(r["servo_saturation_fraction"], ".2f")]) + " |")
    return "\n".join(lines) + "\n"


def _median(values) -> float | None:
    values = [v for v in values if _nan_to_none(v) is not None]
    return float(np.median(values)) if values else None


def technique_effects(cells) -> list[dict]:
    """For each technique, setting and pair of its values (a, b): the cells that differ only in
    that technique, paired. Counts of pairs, of falls with a only and with b only, and medians
    over the pairs where both walked: max gap, peak joint speed, servo saturation, |ratio − 1|."""
    out = []
    for technique in TECHNIQUES:
        others = [a for a in (SCENARIO_AXIS, SETTING_AXIS, *TECHNIQUES) if a != technique]
        values = list(dict.fromkeys(cells[technique]))
        for setting in dict.fromkeys(cells[SETTING_AXIS]):
            sub = cells[cells[SETTING_AXIS] == setting]
            records = [{k: _nan_to_none(v) for k, v in r.items()} for r in sub.to_dict("records")]
            by_key = {tuple(r[a] for a in others) + (r[technique],): r for r in records}
            keys = {k[:-1] for k in by_key}
            for a, b in itertools.combinations(values, 2):
                pairs = [(by_key[k + (a,)], by_key[k + (b,)]) for k in sorted(keys, key=str)
                         if k + (a,) in by_key and k + (b,) in by_key]
                both = [(ra, rb) for ra, rb in pairs if ra["outcome"] not in ("fell", "failed")
                        and rb["outcome"] not in ("fell", "failed")]

                def med(rows, key, side):
                    return _median([(r[side][key] if key != "tracking_error" else
                                     (None if r[side]["tracking_ratio"] is None
                                      else abs(r[side]["tracking_ratio"] - 1.0))) for r in rows])

                out.append({
                    "technique": technique, "setting": setting, "a": a, "b": b, "pairs": len(pairs),
                    "falls_a_only": sum(ra["outcome"] == "fell" and rb["outcome"] != "fell" for ra, rb in pairs),
                    "falls_b_only": sum(rb["outcome"] == "fell" and ra["outcome"] != "fell" for ra, rb in pairs),
                    "falls_both": sum(ra["outcome"] == "fell" and rb["outcome"] == "fell" for ra, rb in pairs),
                    "wound_up_a": sum(ra["outcome"] == "wound up" for ra, _ in pairs),
                    "wound_up_b": sum(rb["outcome"] == "wound up" for _, rb in pairs),
                    "both_walked": len(both),
                    **{f"{k}_{s}": med(both, k, i) for k in ("max_com_gap_m", "peak_joint_speed_radps",
                                                              "servo_saturation_fraction", "tracking_error")
                       for i, s in ((0, "a"), (1, "b"))},
                })
    return out


def effects_markdown(effects: list[dict]) -> str:
    lines = ["# What each technique changes, cell pairs that differ only in it", "",
             "Falls: pairs where only one side fell. Medians over the pairs where both walked "
             "(gap: largest reference-actual COM gap; q̇: peak joint speed; sat.: fraction of ticks "
             "with a motor at its limit; |r−1|: main-axis tracking error).", "",
             "| technique | setting | a vs b | pairs | falls a only | falls b only | both fell | wound up a / b "
             "| gap a / b [mm] | q̇ a / b [rad/s] | sat. a / b | \\|r−1\\| a / b |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def two(e, key, scale=1.0, spec=".2f"):
        a, b = e[f"{key}_a"], e[f"{key}_b"]
        return f"{_fmt(None if a is None else scale * a, spec)} / {_fmt(None if b is None else scale * b, spec)}"

    for e in effects:
        lines.append(f"| {e['technique']} | {e['setting']} | {e['a']} vs {e['b']} | {e['pairs']} | "
                     f"{e['falls_a_only']} | {e['falls_b_only']} | {e['falls_both']} | "
                     f"{e['wound_up_a']} / {e['wound_up_b']} | {two(e, 'max_com_gap_m', 1e3, '.1f')} | "
                     f"{two(e, 'peak_joint_speed_radps', 1.0, '.1f')} | {two(e, 'servo_saturation_fraction')} | "
                     f"{two(e, 'tracking_error')} |")
    return "\n".join(lines) + "\n"


def _combo_label(combo) -> str:
    integrator, mitigation, feet, weights = combo
    return f"{integrator} {mitigation}\n{feet[:4]} w:{str(weights).split('_')[0]}"


def draw_grid(cells, path: str | Path) -> Path:
    """The cells as a grid coloured by outcome: rows scenario × setting, columns the technique
    combinations (integrator, mitigation, feet, weight manipulation)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    rows = list(dict.fromkeys(zip(cells[SCENARIO_AXIS], cells[SETTING_AXIS])))
    combos = list(dict.fromkeys(zip(*(cells[t] for t in TECHNIQUES))))  # (the sweep's order)
    index = {o: i for i, o in enumerate(OUTCOMES)}
    grid = np.full((len(rows), len(combos)), np.nan)
    for r in cells.to_dict("records"):
        i = rows.index((r[SCENARIO_AXIS], r[SETTING_AXIS]))
        j = combos.index(tuple(r[t] for t in TECHNIQUES))
        grid[i, j] = index[r["outcome"]]
    fig, ax = plt.subplots(figsize=(max(8.0, 0.42 * len(combos) + 2.5), 0.42 * len(rows) + 2.2))
    ax.imshow(grid, cmap=ListedColormap(OUTCOME_COLOURS), vmin=-0.5, vmax=len(OUTCOMES) - 0.5, aspect="auto")
    ax.set_yticks(range(len(rows)), [f"{s} · {st}" for s, st in rows], fontsize=8)
    ax.set_xticks(range(len(combos)), [_combo_label(c) for c in combos], fontsize=6, rotation=90)
    ax.set_xticks(np.arange(len(combos) + 1) - 0.5, minor=True)
    ax.set_yticks(np.arange(len(rows) + 1) - 0.5, minor=True)
    ax.grid(which="minor", color="white", linewidth=1.0)
    ax.tick_params(which="minor", length=0)
    ax.legend(handles=[Patch(color=c, label=o) for o, c in zip(OUTCOMES, OUTCOME_COLOURS)],
              loc="upper center", bbox_to_anchor=(0.5, -0.32), ncol=len(OUTCOMES), fontsize=8, frameon=False)
    ax.set_title("Ablation: outcome per cell (columns: integrator, mitigation, feet, weight manipulation)",
                 fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_ablation(table, out_dir: str | Path) -> list[Path]:
    """``ablation.csv``, ``ablation.md``, ``effects.md`` and ``ablation.png`` in ``out_dir``
    from an ablation sweep table; each file written whole or not at all."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    missing = [a for a in (SCENARIO_AXIS, SETTING_AXIS, *TECHNIQUES) if a not in table]
    if missing:
        raise ValueError(f"not an ablation table: it has no {missing} column(s); run the 'ablation' sweep")
    cells = ablation_cells(table)
    counts = cells.groupby([SETTING_AXIS, "outcome"]).size()
    summary = ["# Ablation cells", "", "Outcomes per setting: " + "; ".join(
        f"{s} {o} {n}" for (s, o), n in counts.items()), "", cells_markdown(cells)]
    files = {"ablation.md": "\n".join(summary), "effects.md": effects_markdown(technique_effects(cells))}
    written = []
    tmp = out / ".ablation.csv.tmp"
    cells.to_csv(tmp, index=False)
    tmp.replace(out / "ablation.csv")
    written.append(out / "ablation.csv")
    for name, text in files.items():
        tmp = out / f".{name}.tmp"
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(out / name)
        written.append(out / name)
    tmp_png = draw_grid(cells, out / ".ablation.tmp.png")
    tmp_png.replace(out / "ablation.png")
    written.append(out / "ablation.png")
    return written
