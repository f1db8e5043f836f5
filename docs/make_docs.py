"""Regenerates the measured tables of docs/ from docs/data, each with one "measured at" line.

    python docs/make_docs.py import NAME DIR [DIR ...] [--revision REV]   # results -> docs/data
    python docs/make_docs.py                         # every table below, spliced into its page
    python docs/make_docs.py --check                 # exit 1 if a page differs from docs/data (a test)
    python docs/make_docs.py keep NAME PAGE FILE --revision REV --source CMD   # a printed table -> docs/data/kept

`import` copies the sweep's table (``sweep.csv``) to ``docs/data/NAME.csv`` and writes
``docs/data/NAME.meta.json``: the revision the runs were made at (``--revision``, else the
checkout's ``git describe``, with ``+changes`` when the tree had uncommitted changes), the date
of the last run, Python's and drake's versions. The plain command renders each registered table
from its CSV and replaces the
text between ``<!-- table:NAME -->`` and ``<!-- /table:NAME -->`` in its page; nothing else of
the page is touched, and a page whose markers are missing is an error. Each page's prose cites
the numbers of these tables.

`keep` stores a table a benchmark or an analysis run printed (the first markdown table of FILE,
``-`` for standard input) as ``docs/data/kept/NAME.csv`` with its revision, date, command and
pages; it is rendered as stored, in every page its meta lists (run `keep` once per page). The
speed tables of docs/speed.md and the one-off analysis runs of history and paper_setting are kept
tables.

Registered tables (`TABLES`), each from the sweep of the same name (``NAME_runs``: the sweep's
table; the page's per-cell tables in docs/data are rewritten from it too):

- ``claims`` (docs/claims.md, from ``drake-limit-walk figures``' claims.json, full length only):
  each claim per setting, with the walk's tracking per axis; ``claims_summary``, the same in the
  README (one row a claim);
- ``builtins_runs`` (docs/results.md, sweep ``builtins``): every built-in scenario at its defaults;
- ``compare`` (docs/results.md, from ``drake-limit-walk compare``' comparison.json) and
  ``envelope`` (docs/results.md, from ``drake-limit-walk sweep envelope``);
- ``mitigation_readings`` (docs/mitigation.md): eq. 10's two readings;
- ``paper_setting_runs``, ``paper_preset_audit_runs`` (docs/paper_setting.md): the built-in walks
  in the paper preset, and the preset with each remaining addition of ours switched off;
- ``ablation_runs`` (docs/ablation.md, ``drake-limit-walk ablate``): outcome counts per setting
  and technique; rewrites data/ablation.md, ablation.csv, ablation_effects.md, images/ablation.png;
- ``abrupt_heights_runs``, ``abrupt_floors_runs`` (docs/abrupt_changes.md): the outcome per
  mitigation form, behind each integrator; rewrites data/abrupt_*.md and their cells in data/abrupt_*.csv;
- ``floor_contact`` (docs/abrupt_changes.md): a floor off the plan under both readings of S and
  of the swing's end;
- ``terrain_builtins``, ``rough_seeds``, ``rough_heights``, ``terrain`` (docs/terrain.md): the
  terrain built-ins told or not told the terrain, walk_rough over 20 seeds and over board
  heights, the step sweep; ``terrain_told`` (docs/terrain.md): the step sweep told the terrain,
  against the not-told one and the told one before the crossing; ``terrain_told_long``: its
  proposed runs for 12 s; ``terrain_crossing_modes``: its proposed runs with the dynamic and the
  static crossing, for 20 s; ``rough_seeds_crossing_modes``: walk_rough's 20 seeds told, with
  each crossing;
- ``feet_stress_runs`` (docs/feet_stress.md): the outcome and worst landing tilt per feet task;
  rewrites data/feet_stress.md (its sweep run with ``--keep-runs`` for the touchdown logs).
- ``balance_pushes`` (docs/balance.md): the pushes at refz 0.30 with S of the corners or the
  soles, with and without the balance feedback; ``pushes_standing`` (docs/balance.md): standing pushes;
  ``pushes_standing_step`` (docs/balance.md): standing pushes with the standing step off / on;
- ``pushes``, ``pushes_limit`` (docs/sweeps.md): the largest recovered push per phase, method and
  direction (``pushes_corners``, ``pushes_limit_corners``: the runs before S of the soles, 2-12 N);
  ``directions``, ``directions_turn``, ``crouched`` (docs/sweeps.md) and their earlier
  runs (docs/history.md): the command grids. Their import copies the sweep's maps to
  images/sweeps/NAME_*.png.
"""

from __future__ import annotations

import argparse
import csv
import datetime as dt
import importlib.metadata
import json
import os
import platform
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd

DOCS = Path(__file__).resolve().parent
DATA = DOCS / "data"
# False in --check: the renderers then write nothing beside the pages (data/*.md, pictures).
WRITE_FILES = True


def _fmt(value, spec: str, scale: float = 1.0) -> str:
    if value is None or value != value:
        return "–"
    return format(scale * value, spec)


def _meta(name: str) -> Path:
    data = _data_file(name)
    return data.parent / f"{data.stem}.meta.json"


def measured_at(name: str, page: str) -> str:
    """The one "measured at" line of a table, from its meta file (the data linked from ``page``)."""
    data = _data_file(name)
    meta = json.loads(_meta(name).read_text(encoding="utf-8"))
    if page == "../README.md":  # (the front door names no revisions: the page it summarises does)
        summarised = ("sweeps.md" if name.startswith("pushes") else "speed.md" if name.startswith("speed")
                      else "claims.md")
        if name == "claims_summary":  # its JVRC-1 column is claims_jvrc1's (docs/robots.md)
            other = json.loads(_meta("claims_jvrc1").read_text(encoding="utf-8"))
            return (f"Measured on {meta['date']} (JVRC-1's column on {other['date']}; Python {meta['python']}, "
                    f"drake {meta['drake']}; the revisions and the data: [docs/claims.md](docs/claims.md), "
                    "[docs/robots.md](docs/robots.md)).")
        return (f"Measured on {meta['date']} (Python {meta['python']}, drake {meta['drake']}; the revisions and "
                f"the data: [docs/{summarised}](docs/{summarised})).")
    link = Path(os.path.relpath(data, DOCS)).as_posix()
    return (f"Measured at {meta['revision']} on {meta['date']} (Python {meta['python']}, drake {meta['drake']}; "
            f"data: [{link}]({link})).")


def mitigation_readings_table(table: pd.DataFrame) -> str:
    """Eq. 10's two readings: scenario x setting x integrator x reading."""
    head = ["scenario", "setting", "integrator", "dp[k−1] reading", "fell at [s]", "lead median [mm]",
            "lead max [mm]", "acted on", "max gap ‖dp − p‖ [m]", "mean forward [m/s]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    order = {"stand_limit": 0, "walk_forward": 1, "walk_crouched": 2}
    table = table.sort_values(by=["scenario", "setting", "integrator", "previous"],
                              key=lambda c: c.map(order) if c.name == "scenario" else c,
                              ascending=[True, True, False, True])
    for r in table.to_dict("records"):
        fell = _fmt(r["fall_time_s"], ".2f") if r["fell"] else "no"
        lines.append("| " + " | ".join([
            r["scenario"], "kinematic (paper)" if r["setting"] == "paper" else "physics (proposed)",
            r["integrator"], r["previous"], fell, _fmt(r["mitigation_lead_median_m"], ".2f", 1e3),
            _fmt(r["mitigation_lead_max_m"], ".2f", 1e3), _fmt(r["mitigation_active_fraction"], ".1%"),
            _fmt(r["max_com_gap_m"], ".4f"), _fmt(r["mean_forward_velocity_mps"], ".3f")]) + " |")
    return "\n".join(lines)


def ablation_table(table: pd.DataFrame) -> str:
    """Outcome counts per setting x weights reading, and per setting x integrator; also rewrites
    the full cell table, the pair effects and the picture."""
    from drake_limit_walk.experiments.ablation import OUTCOMES, ablation_cells, write_ablation

    if WRITE_FILES:
        out = DATA / ".ablation"
        write_ablation(table, out)
        (out / "ablation.csv").replace(DATA / "ablation.csv")
        (out / "ablation.md").replace(DATA / "ablation.md")
        (out / "effects.md").replace(DATA / "ablation_effects.md")
        (out / "ablation.png").replace(DOCS / "images" / "ablation.png")
        out.rmdir()
    cells = ablation_cells(table)
    lines = []
    for axis in ("integrator", "mitigation", "feet", "weights"):
        head = ["setting", axis, *OUTCOMES[:-1]]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for (setting, value), group in cells.groupby(["setting", axis], sort=False):
            counts = group["outcome"].value_counts()
            lines.append("| " + " | ".join([setting, str(value), *(str(int(counts.get(o, 0))) for o in OUTCOMES[:-1])])
                         + " |")
        lines.append("")
    return "\n".join(lines).rstrip()


TOUCHDOWN = ("touchdown_foot_tilt_max_deg", "touchdown_highest_corner_max_m", "touchdown_corners_in_contact_min",
             "touchdown_support_area_min_m2", "touchdown_zmp_clamped_max", "touchdown_forward_speed_min_mps")


def touchdown_markdown(table: pd.DataFrame, axes: list[str]) -> str:
    """The worst touchdown of each run (`experiments/touchdowns.py`)."""
    head = [*axes, "fell at [s]", "worst tilt [deg]", "highest corner [mm]", "fewest corners", "smallest S [cm²]",
            "ZMP clamped (max)", "slowest forward [m/s]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table.to_dict("records"):
        lines.append("| " + " | ".join([
            *(str(r[a]) for a in axes), _fmt(r["fall_time_s"], ".2f"), _fmt(r[TOUCHDOWN[0]], ".2f"),
            _fmt(r[TOUCHDOWN[1]], ".1f", 1e3), _fmt(r[TOUCHDOWN[2]], ".0f"), _fmt(r[TOUCHDOWN[3]], ".1f", 1e4),
            _fmt(r[TOUCHDOWN[4]], ".2f"), _fmt(r[TOUCHDOWN[5]], ".3f")]) + " |")
    return "\n".join(lines) + "\n"


def _outcome_text(r: dict) -> str:
    if r["outcome"] == "fell":
        return f"fell {r['fall_time_s']:.2f} s"
    if r["outcome"] == "off command":
        return f"{r['tracking_ratio']:.2f}× command"
    if r["outcome"] == "wound up":
        return f"wound up ({r['max_com_gap_m']:.2f} m)"
    ratio = r.get("tracking_ratio")
    return "ok" if ratio is None or ratio != ratio else f"ok ({ratio:.2f}×)"


def outcome_grid(cells: pd.DataFrame, rows: list[str], column: str) -> str:
    """Cells as a grid: one line per combination of ``rows``, one column per value of ``column``."""
    values = list(dict.fromkeys(cells[column]))
    lines = ["| " + " | ".join([*rows, *map(str, values)]) + " |", "|" + "---|" * (len(rows) + len(values))]
    for key, group in cells.groupby(rows, sort=False):
        key = key if isinstance(key, tuple) else (key,)
        by = {r[column]: r for r in group.to_dict("records")}
        lines.append("| " + " | ".join([*map(str, key), *(_outcome_text(by[v]) if v in by else "–" for v in values)])
                     + " |")
    return "\n".join(lines)


def _abrupt(name: str, axes: list[str], rows: list[str]):
    def render(table: pd.DataFrame) -> str:
        from drake_limit_walk.experiments.ablation import ablation_cells, cells_markdown

        cells = ablation_cells(table, axes)
        if WRITE_FILES:
            cells.to_csv(DATA / f"{name}.csv", index=False)
            (DATA / f"{name}.md").write_text(
                cells_markdown(cells) + "\nTouchdowns:\n\n" + touchdown_markdown(table, axes), encoding="utf-8")
        out = []
        for integrator in ("bounded", "naive"):
            sub = cells[cells["integrator"] == integrator]
            out += [f"Behind the {integrator} integrator:", "", outcome_grid(sub, rows, "mitigation"), ""]
        return "\n".join(out).rstrip()
    return render


def feet_stress_table(table: pd.DataFrame) -> str:
    from drake_limit_walk.experiments.ablation import ablation_cells, cells_markdown

    axes = ["case", "setting", "feet"]
    cells = ablation_cells(table, axes)
    if WRITE_FILES:
        (DATA / "feet_stress.md").write_text(touchdown_markdown(table, axes) + "\n" + cells_markdown(cells),
                                             encoding="utf-8")
    grid = outcome_grid(cells, ["case", "setting"], "feet")
    tilt = ["| case | setting | " + " | ".join(dict.fromkeys(table["feet"])) + " |",
            "|---|---|" + "---|" * len(dict.fromkeys(table["feet"]))]
    for (case, setting), group in table.groupby(["case", "setting"], sort=False):
        by = {r["feet"]: r for r in group.to_dict("records")}
        tilt.append(f"| {case} | {setting} | " + " | ".join(_fmt(by[f][TOUCHDOWN[0]], ".1f") + "°" if f in by else "–"
                                                           for f in dict.fromkeys(table["feet"])) + " |")
    return grid + "\n\nWorst landing tilt:\n\n" + "\n".join(tilt)


def _main_ratio(r: dict) -> tuple[str | None, float | None]:
    from drake_limit_walk.experiments.ablation import main_axis

    return main_axis({k: (None if v != v else v) for k, v in r.items()})


def paper_preset_audit_table(table: pd.DataFrame) -> str:
    """Variant (an addition of ours switched off) x scenario: the main axis's tracking, a fall,
    and the legs' closest approach where it drops below 2 mm."""
    scenarios = list(dict.fromkeys(table["scenario"]))
    lines = ["| switched off | " + " | ".join(scenarios) + " |", "|---|" + "---|" * len(scenarios)]
    for variant, group in table.groupby("variant", sort=False):
        by = {r["scenario"]: r for r in group.to_dict("records")}
        cells = []
        for name in scenarios:
            r = by[name]
            axis, ratio = _main_ratio(r)
            text = "stands" if axis is None else f"{axis} {_fmt(ratio, '.2f')}"
            if r["fell"]:
                text += f", **fell** {r['fall_time_s']:.2f} s (tilt {r['torso_tilt_max_deg']:.0f}°)"
            if r["max_com_gap_m"] > 0.01:
                text += f", gap {r['max_com_gap_m'] * 1e3:.0f} mm"
            if r["min_leg_distance_m"] < 0.002:
                text += f", legs {r['min_leg_distance_m'] * 1e3:.1f} mm"
            cells.append(text)
        lines.append(f"| {'nothing (the preset)' if variant == 'preset' else variant} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def paper_setting_table(table: pd.DataFrame) -> str:
    head = ["scenario", "fell", "tracking (main axis)", "mean forward [m/s]", "COM height [m]",
            "designed ZMP clipped", "max gap [mm]", "stretched knees"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table.to_dict("records"):
        axis, ratio = _main_ratio(r)
        lines.append("| " + " | ".join([
            r["scenario"], f"{r['fall_time_s']:.2f} s" if r["fell"] else "no",
            "–" if axis is None else f"{axis} {_fmt(ratio, '.2f')}", _fmt(r["mean_forward_velocity_mps"], ".4f"),
            f"{r['com_height_min_m']:.3f} .. {r['com_height_max_m']:.3f}",
            _fmt(r["zmp_outside_support_fraction"], ".1%"),
            _fmt(r["max_com_gap_m"], ".2f", 1e3), _fmt(r["stretched_knee_fraction"], ".2f")]) + " |")
    return "\n".join(lines)


def floor_contact_table(table: pd.DataFrame) -> str:
    """A floor off the plan: per S reading x touchdown x horizontal lead (x the lead after an early
    touchdown, where the table has that axis; an axis it lacks is at the package's default) (rows)
    and landing height (columns), ``walks <forward tracking>`` or ``falls <t> s``, and the worst
    landing's tilt."""
    from drake_limit_walk.walking.config import WalkingControllerConfig  # (Drake-free)
    region, touchdown, lead = ("walking.controller.support_region", "walking.controller.touchdown",
                               "walking.controller.swing_horizontal_lead")
    early = "walking.controller.early_touchdown_lead"
    defaults = WalkingControllerConfig()
    table = table.copy()
    for column, value in ((region, defaults.support_region), (touchdown, defaults.touchdown),
                          (lead, defaults.swing_horizontal_lead)):
        if column not in table:
            table[column] = value
    keys = [region, touchdown, lead] + ([early] if early in table else [])
    heights = sorted(table["landing_height"].unique())
    def floor(h):
        return f"{abs(h) * 1e3:g} mm {'higher' if h < 0 else 'lower'}"
    head = (["S of the", "touchdown", "horizontal lead"] + (["lead after an early touchdown"] if early in table else [])
            + [floor(h) for h in heights])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key, group in table.groupby(keys, sort=True):
        r, k, a = key[:3]
        cells = []
        for h in heights:
            row = group[group["landing_height"] == h].iloc[0]
            outcome = (f"falls {row['fall_time_s']:.2f} s" if row["fell"]
                       else f"walks {_fmt(row['forward_tracking_ratio'], '.2f')}")
            cells.append(f"{outcome}, {_fmt(row['touchdown_foot_tilt_max_deg'], '.1f')}°")
        is_default = (r, k, a) == (defaults.support_region, defaults.touchdown, defaults.swing_horizontal_lead)
        if early in table:
            is_default = is_default and key[3] == defaults.early_touchdown_lead
        default = " (default)" if is_default else ""
        paper = " (the paper's)" if (r, k) == ("corners", "clock") and a == 0.0 else ""
        extra = [f"{key[3]:g}"] if early in table else []
        lines.append(f"| {r}{default}{paper} | {k} | {a:g} | " + " | ".join(extra + cells) + " |")
    walked = int((~table["fell"].astype(bool)).sum())
    lines += ["", f"Walked: {walked} of {len(table)}."]
    return "\n".join(lines)


def _walk_or_fall(row) -> str:
    return f"falls {row['fall_time_s']:.2f} s" if row["fell"] else f"walks {_fmt(row['forward_tracking_ratio'], '.2f')}"


def terrain_builtins_table(table: pd.DataFrame) -> str:
    """The terrain built-ins, not told / told the terrain: the outcome, the steps taken."""
    lines = ["| scenario | what it asks | not told (default) | told (`terrain.known: true`) |", "|---|---|---|---|"]
    for name in dict.fromkeys(table["scenario"]):
        rows = {bool(r["terrain.known"]): r for _, r in table[table["scenario"] == name].iterrows()}
        described = load_scenario_description(name)
        cells = [f"{_walk_or_fall(rows[k])}, {int(rows[k]['steps_taken'])} steps" for k in (False, True)]
        lines.append(f"| `{name}` | {described} | " + " | ".join(cells) + " |")
    walked = int((~table["fell"].astype(bool)).sum())
    lines += ["", f"Walked: {walked} of {len(table)}."]
    return "\n".join(lines)


def _robot_run_cell(name: str, r) -> str:
    """One run of a robot's built-in: the outcome (the tracking ratio: yaw for a turn, else
    forward), the largest gap, the stance knee's smallest angle."""
    ratio = r["yaw_tracking_ratio"] if name.endswith("turn") else r["forward_tracking_ratio"]
    outcome = (f"falls {r['fall_time_s']:.2f} s" if r["fell"]
               else ("stands" if pd.isna(ratio) else f"no fall, tracks {ratio:.2f}"))
    return f"{outcome}; gap {r['max_com_gap_m'] * 1e3:.1f} mm; knee ≥ {_fmt(r['stance_knee_min_deg'], '.1f')}°"


def jvrc1_table(table: pd.DataFrame) -> str:
    """JVRC-1's built-ins x method: the outcome, the tracking ratio (forward, or yaw for the turn),
    the largest gap, the stance knee's smallest angle (stretched: <= 3 deg)."""
    labels = (("proposed", "proposed (physics)"), ("conventional", "conventional (physics)"),
              ("paper", "paper setting (kinematic)"))
    methods = [(m, label) for m, label in labels if m in set(table["method"])]
    lines = ["| scenario | what it asks | " + " | ".join(label for _, label in methods) + " |",
             "|---|---|" + "---|" * len(methods)]
    for name in dict.fromkeys(table["scenario"]):
        cells = []
        for method, _ in methods:
            (r,) = [row for _, row in table[(table["scenario"] == name) & (table["method"] == method)].iterrows()]
            cells.append(_robot_run_cell(name, r))
        asks = load_scenario_description(name).removeprefix("JVRC-1: ").split(", bounded")[0]
        lines.append(f"| `{name}` | {asks} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines)


def jvrc1_paper_knee_bound_table(table: pd.DataFrame) -> str:
    """JVRC-1's built-ins in the paper setting, the knees at their joint limits and at the IK's
    bound at the straight leg: the outcome, the gap, the stance knee's smallest angle and the
    stance ticks with the knee stretched."""
    bounds = [("joint", "paper setting (`ik.knee_bound: joint`)"),
              ("straight_leg", "paper setting + the knee bound (`straight_leg`)")]
    lines = ["| scenario | " + " | ".join(label for _, label in bounds) + " |", "|---|" + "---|" * len(bounds)]
    for name in dict.fromkeys(table["scenario"]):
        cells = []
        for bound, _ in bounds:
            (r,) = [row for _, row in table[(table["scenario"] == name) & (table["knee_bound"] == bound)].iterrows()]
            cells.append(_robot_run_cell(name, r) + f"; stretched {_fmt(r['stretched_knee_fraction'], '.0%')}")
        lines.append(f"| `{name}` | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def jvrc1_stance_table(table: pd.DataFrame) -> str:
    """JVRC-1's walks x the two walking stances: the outcome (the tracking ratio on the walk's
    main axis), the largest gap and the stance ticks with the knee stretched."""
    axes = {"sideward": "sideward_tracking_ratio", "turning": "yaw_tracking_ratio"}
    stances = [("sole_spacing", "feet at the sole spacing, 0.192 m (the default)"),
               ("sole_gap", "feet at mighty's sole gap scaled, 0.136 m")]
    lines = ["| walk (refz 0.95 m above the reach; below: 0.80 m) | " + " | ".join(label for _, label in stances)
             + " |", "|---|" + "---|" * len(stances)]
    for walk in dict.fromkeys(table["walk"]):
        cells = []
        for stance, _ in stances:
            (r,) = [row for _, row in table[(table["walk"] == walk) & (table["stance"] == stance)].iterrows()]
            ratio = r[axes.get(walk, "forward_tracking_ratio")]
            outcome = f"falls {r['fall_time_s']:.2f} s" if r["fell"] else f"no fall, tracks {ratio:.2f}"
            cells.append(f"{outcome}; gap {r['max_com_gap_m'] * 1e3:.1f} mm; "
                         f"stretched {_fmt(r['stretched_knee_fraction'], '.0%')}")
        lines.append(f"| {walk} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def load_scenario_description(name: str) -> str:
    from drake_limit_walk.experiments.scenario import load_scenario

    return load_scenario(name).description


CROSSING_MODE = "walking.controller.terrain_crossing_mode"


def _told_groups(table: pd.DataFrame):
    """(label, rows) per ``terrain.known`` value, not told first; one group if the sweep has no
    such axis (its tables from before the axis); per crossing mode where that is the axis (the
    sweeps told the terrain in their ``set``)."""
    if CROSSING_MODE in table:
        return [(f"told, {mode} crossing", g) for mode, g in table.groupby(CROSSING_MODE, sort=True)]
    if "terrain.known" not in table:
        return [("not told", table)]
    return [("told" if k else "not told", g) for k, g in table.groupby(table["terrain.known"].astype(bool), sort=True)]


def rough_seeds_table(table: pd.DataFrame) -> str:
    """walk_rough over seeds, not told / told: how many walk the 20 s, and when the others fall."""
    lines = ["| terrain | seeds | walk 20 s | fall | fall times [s] (sorted) | steps before the fall (median) |",
             "|---|---|---|---|---|---|"]
    for told, group in _told_groups(table):
        rows = group.sort_values("terrain.rough.seed")
        fell = rows[rows["fell"].astype(bool)]
        times = ", ".join(f"{t:.2f}" for t in sorted(fell["fall_time_s"]))
        lines.append(f"| {told} | {len(rows)} | {len(rows) - len(fell)} | {len(fell)} | {times or '–'} | "
                     f"{_fmt(fell['steps_taken'].median() if len(fell) else None, '.0f')} |")
    return "\n".join(lines)


def rough_heights_table(table: pd.DataFrame) -> str:
    """walk_rough per board height range, not told / told: how many seeds walk the 20 s, when the
    others fall."""
    h = "terrain.rough.height_range"
    lines = ["| boards within | terrain | seeds | walk 20 s | fall times [s] (sorted) |", "|---|---|---|---|---|"]
    for value, by_height in table.groupby(h, sort=True):
        for told, group in _told_groups(by_height):
            fell = group[group["fell"].astype(bool)]
            times = ", ".join(f"{t:.2f}" for t in sorted(fell["fall_time_s"]))
            lines.append(f"| ±{value * 1e3:g} mm | {told} | {len(group)} | {len(group) - len(fell)} | "
                         f"{times or '–'} |")
    return "\n".join(lines)


def terrain_table(table: pd.DataFrame, by: str = "method", label: str = "method") -> str:
    """The step sweep: per ``by`` (the method, or another axis, headed ``label``) x refz x vx
    (rows), the step height (columns)."""
    vx, refz = "walking.schedule[0].vx", "walking.schedule[0].refz"
    steps = sorted(table["step_cm"].unique(), key=lambda v: float(v))
    head = [label, "refz [m]", "vx [m/s]"] + [f"{float(h):+g} cm" if float(h) else "0 (flat)" for h in steps]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (m, z, v), group in table.groupby([by, refz, vx], sort=False):
        cells = [_walk_or_fall(group[group["step_cm"] == h].iloc[0]) for h in steps]
        lines.append(f"| {m} | {z:.2f} | {v:.2f} | " + " | ".join(cells) + " |")
    for m, group in table.groupby(by, sort=False):
        walked = int((~group["fell"].astype(bool)).sum())
        flat = group[group["step_cm"].astype(float) == 0.0]
        lines.append(f"\n{m}: {walked} of {len(group)} walk; on the flat floor (0) "
                     f"{int((~flat['fell'].astype(bool)).sum())} of {len(flat)}.")
    return "\n".join(lines)


# The told step sweep before the crossing (ours, terrain_crossing) was built.
TOLD_BEFORE_CROSSING = "terrain_told_1d40202"


def terrain_told_table(table: pd.DataFrame) -> str:
    """The step sweep told the terrain (the same layout as the not-told map), and per method how
    its fall times compare with the not-told map's (the revision that map was measured at named)."""
    lines = [terrain_table(table)]
    before = load("terrain")
    revision = json.loads(_meta("terrain").read_text(encoding="utf-8"))["revision"]
    axes = ["method", "walking.schedule[0].vx", "walking.schedule[0].refz", "step_cm"]
    m = table.merge(before, on=axes, suffixes=("", "_not_told"))
    for method, group in m.groupby("method", sort=False):
        steps = group[group["step_cm"].astype(float) != 0.0]
        both = steps[steps["fell"].astype(bool) & steps["fell_not_told"].astype(bool)]
        later = int((both["fall_time_s"] > both["fall_time_s_not_told"] + 1e-9).sum())
        earlier = int((both["fall_time_s"] < both["fall_time_s_not_told"] - 1e-9).sum())
        change = (both["fall_time_s"] - both["fall_time_s_not_told"]).median() if len(both) else float("nan")
        lines.append(f"\n{method}, the steps against the not-told map (at {revision}): of the {len(both)} that "
                     f"fall both ways, {later} fall later told and {earlier} earlier (median "
                     f"{_fmt(change, '+.2f')} s).")
    # Against the told map before the crossing (TOLD_BEFORE_CROSSING, docs/terrain.md).
    before = load(TOLD_BEFORE_CROSSING)
    revision = json.loads(_meta(TOLD_BEFORE_CROSSING).read_text(encoding="utf-8"))["revision"]
    m = table.merge(before, on=axes, suffixes=("", "_before"))
    for method, group in m.groupby("method", sort=False):
        steps = group[group["step_cm"].astype(float) != 0.0]
        walks = int((~steps["fell"].astype(bool)).sum())
        walked = int((~steps["fell_before"].astype(bool)).sum())
        lines.append(f"\n{method}, the steps against the told map before the crossing (at {revision}): "
                     f"{walks} of {len(steps)} walk, against {walked}.")
    return "\n".join(lines)


def lead_comparison(base: str, second: str | None):
    """One grid re-run with ``swing_horizontal_lead`` 0.1, against the same grid as last measured
    (``base`` in docs/data, its revision named): the counts (docs/sweeps.md's, or walk/stand per
    method for the envelope) and the largest change of the tracking ratios."""
    def render(table: pd.DataFrame) -> str:
        before = load(base)
        revision = json.loads(_meta(base).read_text(encoding="utf-8"))["revision"]
        axes = [c for c in table.columns
                if c.startswith("walking.schedule") or c in ("refz", "vx", "method", "scenario")]
        axes = [c for c in axes if c in before.columns]
        m = before.merge(table, on=axes, suffixes=("_0", "_lead"))
        cols = ["forward_tracking_ratio"] + ([second] if second else [])
        # (The change over the moving commands that walk both times: a fallen run's ratio is noise.)
        both = m[~m["fell_0"].astype(bool) & ~m["fell_lead"].astype(bool)]
        if "vx" in both:
            both = both[both["vx"] != 0]
        change = ", ".join(f"{c.split('_')[0]} {_fmt((both[f'{c}_lead'] - both[f'{c}_0']).abs().max(), '.3f')}"
                           for c in cols)
        def counts(t):
            if second:
                return direction_counts(t, second)
            if "method" not in t:
                fell = t[t["fell"].astype(bool)]
                falls = ", ".join(f"{r['scenario']} {r['fall_time_s']:.2f} s" for _, r in fell.iterrows())
                return f"{len(t) - len(fell)} of {len(t)} walk or stand; falls: {falls or 'none'}"
            return "; ".join(f"{k}: {int((~g['fell'].astype(bool)).sum())} of {len(g)} walk or stand"
                             for k, g in t.groupby("method", sort=False))
        return "\n".join([
            "| swing_horizontal_lead | outcome |", "|---|---|",
            f"| 0 (the default, at {revision}) | {counts(before)} |",
            f"| 0.1 | {counts(table)} |",
            "", f"Largest change of a tracking ratio, same command, over the {len(both)} runs that did not fall "
                f"either time (a standing command has no ratio): {change}."])
    return render


# The grids as they were when a comparison was measured (kept when the grid was re-measured later).
GRID_SNAPSHOTS = {"builtins": "builtins_dd4c0fa", "directions": "directions_a73c5d2"}


def recovery_grids_table(table: pd.DataFrame) -> str:
    """The built-ins and the grids re-run with the recovery step (one table, a ``grid`` column),
    against each as last measured without it (its revision named): the runs, how many are the
    same to the bit (every metric but the times), the outcomes before and after, and the largest
    change of a tracking ratio over the runs that did not fall either time."""
    skip = {"point", "index", "seed", "status", "error", "started_at", "point_wall_time_s", "wall_time_s",
            "real_time_factor", "ik_time_per_tick_median_ms", "grid"}
    ratios = ["forward_tracking_ratio", "sideward_tracking_ratio", "yaw_tracking_ratio"]
    head = ["grid", "before (revision)", "runs", "the same to the bit", "walk or stand, before → after",
            "largest change of a tracking ratio"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for grid, after in table.groupby("grid", sort=False):
        base = GRID_SNAPSHOTS.get(grid, grid)
        before = load(base)
        revision = json.loads(_meta(base).read_text(encoding="utf-8"))["revision"]
        after = after.dropna(axis=1, how="all")
        axes = [c for c in after.columns if c in before.columns
                and (c.startswith("walking.schedule") or c in ("refz", "vx", "method", "scenario"))]
        if "method" in after:
            before = before[before["method"].isin(after["method"].unique())]
        m = before.merge(after, on=axes, suffixes=("_0", "_1"))
        metrics = [c for c in before.columns if c not in skip and c not in axes and f"{c}_1" in m]
        same = sum(all((pd.isna(r[f"{c}_0"]) and pd.isna(r[f"{c}_1"])) or r[f"{c}_0"] == r[f"{c}_1"] for c in metrics)
                   for _, r in m.iterrows())
        both = m[~m["fell_0"].astype(bool) & ~m["fell_1"].astype(bool)]
        change = max((float((both[f"{c}_1"] - both[f"{c}_0"]).abs().max()) for c in ratios
                      if f"{c}_1" in both and both[f"{c}_1"].notna().any()), default=float("nan"))
        up = [int((~m[f"fell_{k}"].astype(bool)).sum()) for k in (0, 1)]
        lines.append(f"| `{grid}` | {revision} | {len(m)} | {same} | {up[0]} → {up[1]} | {_fmt(change, '.3f')} |")
    return "\n".join(lines)


def builtins_table(table: pd.DataFrame) -> str:
    """Every built-in scenario at its defaults: what it asks (its YAML's description), the outcome
    and the numbers a reader checks first."""
    import yaml  # (PyYAML: a dependency of the package's scenario loader)

    scenarios = DOCS.parent / "drake_limit_walk" / "scenarios"
    head = ["scenario", "what it asks", "fell", "tracking (main axis)", "mean forward [m/s]",
            "COM height mean (min..max) [m]", "stretched knees", "max gap [mm]", "designed ZMP clipped",
            "CoP inside support"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table.to_dict("records"):
        what = yaml.safe_load((scenarios / f"{r['scenario']}.yaml").read_text(encoding="utf-8")).get("description", "")
        axis, ratio = _main_ratio(r)
        lines.append("| " + " | ".join([
            f"`{r['scenario']}`", what, f"{r['fall_time_s']:.2f} s" if r["fell"] else "no",
            "–" if axis is None else f"{axis} {_fmt(ratio, '.2f')}", _fmt(r["mean_forward_velocity_mps"], ".3f"),
            "{} ({}..{})".format(*(_fmt(r[f"com_height_{k}_m"], ".3f") for k in ("mean", "min", "max"))),
            _fmt(r["stretched_knee_fraction"], ".2f"), _fmt(r["max_com_gap_m"], ".2f", 1e3),
            _fmt(r["zmp_outside_support_fraction"], ".1%"), _fmt(r["cop_inside_fraction"], ".1%")]) + " |")
    return "\n".join(lines)


def envelope_table(table: pd.DataFrame) -> str:
    """refz x vx per method: achieved / commanded forward velocity, ``ok`` standing, ``F<t>`` fell
    at t [s] (the README's envelope)."""
    vxs = sorted(table["vx"].unique())
    lines = ["| refz \\ vx | " + " | ".join(f"{v:.2f}" for v in vxs) + " |", "|---|" + "---|" * len(vxs)]
    for method in dict.fromkeys(table["method"]):
        lines.append(f"| **{method}** |" + " |" * len(vxs))
        sub = table[table["method"] == method]
        for refz in sorted(sub["refz"].unique()):
            by = {r["vx"]: r for r in sub[sub["refz"] == refz].to_dict("records")}
            cells = []
            for v in vxs:
                r = by.get(v)
                if r is None:
                    cells.append("–")
                elif r["fell"]:
                    cells.append(f"F{r['fall_time_s']:.1f}")
                elif abs(v) < 1e-9:
                    cells.append("ok")
                else:
                    cells.append(_fmt(r["forward_tracking_ratio"], ".2f"))
            lines.append(f"| {refz:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def compare_table(rows: list) -> str:
    from drake_limit_walk.experiments.compare import comparison_markdown

    return comparison_markdown(rows).rstrip()


VX, VY, YAW, REFZ = ("walking.schedule[0].vx", "walking.schedule[0].vy", "walking.schedule[0].yaw_rate", "refz")
TRACKING_TOLERANCE = 0.15  # a command is followed when within 15 % on each axis


def _ratio(value) -> str:
    if value is None or value != value:
        return "-"
    return f"{value:.2f}" + ("*" if abs(value - 1.0) > TRACKING_TOLERANCE else "")


def _direction_cell(row: dict, second: str) -> str:
    if row["status"] != "ok":
        return row["status"]
    clipped = " c" if isinstance(row.get("command_clipped_axes"), str) else ""
    if row["fell"]:
        return f"F{row['fall_time_s']:.1f}{clipped}"
    return f"{_ratio(row['forward_tracking_ratio'])}/{_ratio(row[second])}{clipped}"


def _by_refz(table: pd.DataFrame):
    return table.groupby(REFZ, sort=False) if REFZ in table else [(None, table)]


def direction_counts(table: pd.DataFrame, second: str) -> str:
    """Walked / fell / within 15 % on both axes, per refz."""
    lines = []
    for refz, sub in _by_refz(table):
        moving = sub[(sub[VX] != 0) | (sub.get(VY, 0) != 0) | (sub.get(YAW, 0) != 0)]
        walked = moving[moving["status"].eq("ok") & ~moving["fell"].astype(bool)]
        good = sum(all(v is None or v != v or abs(v - 1.0) <= TRACKING_TOLERANCE
                       for v in (r["forward_tracking_ratio"], r[second])) for r in walked.to_dict("records"))
        where = f"refz {refz:.2f}: " if refz is not None else ""
        lines.append(f"{where}{len(walked)} of {len(moving)} moving commands walk, {good} within 15 % on both axes, "
                     f"{len(moving) - len(walked)} fall")
    return "; ".join(lines)


def direction_grid(y_axis: str, second: str, label: str):
    """A command grid (docs/sweeps.md, "Following the command"): the counts, then per refz a table
    of rows ``y_axis``, columns vx; cells forward / second axis achieved ÷ asked, ``*`` outside
    15 %, `` c`` clipped by the command limiter, ``F<t>`` fell at t [s]."""
    def render(table: pd.DataFrame) -> str:
        out = [direction_counts(table, second), ""]
        for refz, sub in _by_refz(table):
            xs, ys = sorted(sub[VX].unique()), sorted(sub[y_axis].unique())
            if refz is not None:
                out.append(f"refz {refz:.2f} m:\n")
            out.append(f"| {label} \\ vx | " + " | ".join(f"{x:g}" for x in xs) + " |")
            out.append("|---|" + "---|" * len(xs))
            for y in ys:
                cells = [_direction_cell(sub[(sub[VX] == x) & (sub[y_axis] == y)].iloc[0].to_dict(), second)
                         for x in xs]
                out.append(f"| {y:g} | " + " | ".join(cells) + " |")
            out.append("")
        return "\n".join(out).rstrip("\n")
    return render


PUSH_START, PUSH_DIRECTION, PUSH_MAGNITUDE = (f"disturbances[0].{k}" for k in ("start", "direction_deg", "magnitude"))


def _largest_recovered(runs: pd.DataFrame, size: str) -> str:
    """The largest ``size`` (a push's magnitude or impulse) below which every run of ``runs`` was
    recovered too (``push_recovered``), as a cell; ``–`` when the smallest was not."""
    largest = None
    for r in runs.sort_values(size).to_dict("records"):
        if not (r["status"] == "ok" and r["push_recovered"] == 1):
            break
        largest = r[size]
    return "–" if largest is None else f"{largest:g}"


def pushes_table(table: pd.DataFrame) -> str:
    """Largest recovered push [N] per start x method x direction: the largest magnitude below which
    every magnitude of the grid was recovered too (``push_recovered``); ``–`` none."""
    directions = sorted(table[PUSH_DIRECTION].unique())
    names = {0: "forward", 90: "left", 180: "backward", 270: "right"}
    head = ["start", "method"] + [f"{d:g}° ({names.get(int(d), '')})" for d in directions]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    methods = sorted(table["method"].unique(), key=lambda m: (m != "proposed", m))
    for start in sorted(table[PUSH_START].unique()):
        for i, method in enumerate(methods):
            cells = [_largest_recovered(table[(table[PUSH_START] == start) & (table["method"] == method)
                                              & (table[PUSH_DIRECTION] == d)], PUSH_MAGNITUDE) for d in directions]
            lines.append(f"| {f'{start:.1f} s' if i == 0 else ''} | {method} | " + " | ".join(cells) + " |")
    recovered = table.groupby("method")["push_recovered"].apply(lambda c: int(c.eq(1).sum()))
    lines.append("")
    lines.append("Recovered: " + ", ".join(f"{m} {recovered[m]} of {int((table['method'] == m).sum())}"
                                           for m in methods) + ".")
    return "\n".join(lines)


def _recovery_default() -> tuple[float, float, float]:
    """The package's recovery step: (sagittal gain, lateral gain, dead band [m])."""
    from drake_limit_walk.walking.config import WalkingControllerConfig  # (Drake-free)
    c = WalkingControllerConfig()
    return c.recovery_step_sagittal_gain, c.recovery_step_lateral_gain, c.recovery_step_deadband


def pushes_readme_table(limit: pd.DataFrame) -> str:
    """The README's pushes, before and after S of the soles and the recovery step: per refz, the
    proposed method's recovered pushes and the largest push recovered in every direction and
    phase (with every smaller one), from ``pushes``/``pushes_limit``, their ``_corners`` runs and
    their ``_now`` runs (the recovery step on)."""
    runs = {("0.25", "S of the corners"): load("pushes_corners"),
            ("0.25", "S of the soles"): load("pushes"),
            ("0.25", "S of the soles + recovery step (now)"): load("pushes_now"),
            ("0.30", "S of the corners"): load("pushes_limit_corners"),
            ("0.30", "S of the soles"): limit,
            ("0.30", "S of the soles + recovery step (now)"): load("pushes_limit_now")}
    head = ["refz [m]", "setting", "recovered (proposed)", "every direction and phase up to", "conventional"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (refz, setting), table in runs.items():
        cells = []
        for method in ("proposed", "conventional"):
            t = table[table["method"] == method]
            if t.empty:  # (the recovery step's runs: proposed only)
                cells.append(("not run", "–"))
                continue
            largest = [_largest_recovered(t[(t[PUSH_START] == s) & (t[PUSH_DIRECTION] == d)], PUSH_MAGNITUDE)
                       for s in sorted(t[PUSH_START].unique()) for d in sorted(t[PUSH_DIRECTION].unique())]
            worst = min((0.0 if c == "–" else float(c)) for c in largest)
            n = f"{int(t['push_recovered'].eq(1).sum())} of {len(t)}"
            cells.append((n, f"{worst:g} N ({worst * 0.1:g} N s)" if worst else "–"))
        (p_n, p_worst), (c_n, _) = cells
        top = int(table[PUSH_MAGNITUDE].max())
        lines.append(f"| {refz} | {setting}, 2-{top} N | {p_n} | {p_worst} | {c_n} |")
    return "\n".join(lines)


def pushes_lead_table(lead: pd.DataFrame) -> str:
    """``pushes_limit`` re-run with ``swing_horizontal_lead`` 0.1, against the defaults' run: per
    method, the recovered pushes and the largest recovered in every direction and phase."""
    base = load("pushes_limit")
    revision = json.loads(_meta("pushes_limit").read_text(encoding="utf-8"))["revision"]
    head = ["swing_horizontal_lead", "recovered (proposed)", "every direction and phase up to",
            "largest recovered with every smaller one, at 4.0 / 4.1 / 4.2 s, each 0° 90° 180° 270° [N] (proposed)",
            "conventional"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for label, table in ((f"0 (the default, at {revision})", base), ("0.1", lead)):
        row = [label]
        for method in ("proposed", "conventional"):
            t = table[table["method"] == method]
            per_start = [[_largest_recovered(t[(t[PUSH_START] == st) & (t[PUSH_DIRECTION] == d)], PUSH_MAGNITUDE)
                          for d in sorted(t[PUSH_DIRECTION].unique())] for st in sorted(t[PUSH_START].unique())]
            largest = [c for cells in per_start for c in cells]
            worst = min(((0.0 if c == "–" else float(c)) for c in largest), default=0.0)
            n = f"{int(t['push_recovered'].eq(1).sum())} of {len(t)}"
            if method == "proposed":
                row += [n, f"{worst:g} N ({worst * 0.1:g} N s)" if worst else "–",
                        " / ".join(" ".join(cells) for cells in per_start)]
            else:
                row.append(n)
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def pushes_recovery_table(recovery: pd.DataFrame) -> str:
    """The recovery step (ours) against the runs without it (``pushes_limit`` at refz 0.30,
    ``pushes`` at 0.25, proposed): per refz and gains, the recovered pushes and the largest push
    recovered with every smaller one, per phase and direction (over the directions the setting
    was run in)."""
    refz = "walking.schedule[0].refz"
    gains = ["walking.controller.recovery_step_sagittal_gain", "walking.controller.recovery_step_lateral_gain",
             "walking.controller.recovery_step_deadband"]
    names = {0: "fwd", 90: "left", 180: "back", 270: "right"}
    head = ["refz [m]", "recovery step (sagittal gain, lateral gain, dead band [m])", "directions", "recovered",
            "every direction and phase up to", "largest recovered with every smaller one, at 4.0 / 4.1 / 4.2 s [N]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for z, name in ((0.30, "pushes_limit"), (0.25, "pushes")):
        default = load(name)
        default = default[default["method"] == "proposed"]
        revision = json.loads(_meta(name).read_text(encoding="utf-8"))["revision"]
        runs = [(f"off (at {revision})", default)]
        at = recovery[(recovery[refz] - z).abs() < 1e-9]
        for key, t in sorted(at.groupby(gains), key=lambda item: item[0]):
            label = ", ".join(f"{v:g}" for v in key)
            runs.append((label + (" (the default)" if key == _recovery_default() else ""), t))
        for label, t in runs:
            directions = sorted(t[PUSH_DIRECTION].unique())
            per_start = [[_largest_recovered(t[(t[PUSH_START] == st) & (t[PUSH_DIRECTION] == d)], PUSH_MAGNITUDE)
                          for d in directions] for st in sorted(t[PUSH_START].unique())]
            worst = min((0.0 if c == "–" else float(c)) for cells in per_start for c in cells)
            lines.append(f"| {z:.2f} | {label} | {', '.join(names[int(d)] for d in directions)} | "
                         f"{int(t['push_recovered'].eq(1).sum())} of {len(t)} | "
                         f"{f'{worst:g} N ({worst * 0.1:g} N s)' if worst else '–'} | "
                         + " / ".join(" ".join(cells) for cells in per_start) + " |")
    return "\n".join(lines)


def _against_ankles(head: list[str], columns: list[pd.DataFrame]) -> str:
    """Per direction: the ankle-only bound (the kept ``ankle_push_limits``: one sole, both soles)
    beside, for each table of ``columns`` (one method's 0.1 s pushes), the largest push [N s]
    recovered with every smaller one, over the three phases (worst .. best)."""
    bound = {}
    for support, direction, _, _, impulse in load("ankle_push_limits")[1:]:
        bound.setdefault(direction, {})["one" if support.startswith("one") else "both"] = impulse
    names = {0: "forward", 90: "left", 180: "backward", 270: "right"}
    head = ["direction", "ankles alone, one sole [N s]", "both soles [N s]"] + head
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in sorted(columns[0][PUSH_DIRECTION].unique()):
        spans = []
        for table in columns:
            t = table[table[PUSH_DIRECTION] == d]
            per_phase = [_largest_recovered(t[t[PUSH_START] == s], PUSH_MAGNITUDE)
                         for s in sorted(t[PUSH_START].unique())]
            values = [0.0 if c == "–" else float(c) * 0.1 for c in per_phase]  # 0.1 s pushes: N -> N s
            spans.append(f"{min(values):.1f} .. {max(values):.1f}" if max(values) else "–")
        name = names[int(d)]
        lines.append(f"| {name} | {bound[name]['one']} | {bound[name]['both']} | " + " | ".join(spans) + " |")
    return "\n".join(lines)


def pushes_against_ankles_table(limit: pd.DataFrame) -> str:
    """`_against_ankles` walking at refz 0.30 and 0.25 (``pushes_limit``, ``pushes``), proposed."""
    pushes = load("pushes")
    return _against_ankles(["walking at refz 0.30 [N s]", "at refz 0.25 [N s]"],
                           [limit[limit["method"] == "proposed"], pushes[pushes["method"] == "proposed"]])


def pushes_now_against_ankles_table(limit_now: pd.DataFrame) -> str:
    """`_against_ankles` with the recovery step, proposed and conventional, at refz 0.30 and 0.25
    (``pushes_limit_now``, ``pushes_now``)."""
    now = load("pushes_now")
    return _against_ankles(["proposed, refz 0.30 [N s]", "conventional, 0.30", "proposed, 0.25", "conventional, 0.25"],
                           [t[t["method"] == m] for t in (limit_now, now) for m in ("proposed", "conventional")])


def pushes_standing_table(table: pd.DataFrame) -> str:
    """Standing pushes: the largest impulse [N s] below which every impulse of the grid was
    recovered, per refz x S (the corners or the soles; a table without the axis: the corners) x
    the laws' COM (the balance feedback off / on) x direction; ``–`` none."""
    refz, impulse, enabled = "walking.schedule[0].refz", "disturbances[0].impulse", "walking.balance.enabled"
    region = "walking.controller.support_region"
    table = table.copy()
    if region not in table:
        table[region] = "corners"
    directions = sorted(table[PUSH_DIRECTION].unique())
    names = {0: "forward", 90: "left", 180: "backward", 270: "right"}
    head = ["refz [m]", "S of the", "the laws read"] + [f"{d:g}° ({names.get(int(d), '')})" for d in directions]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for z in sorted(table[refz].unique(), reverse=True):
        for r in sorted(table[region].unique()):
            for on in (False, True):
                cells = [_largest_recovered(table[(table[refz] == z) & (table[region] == r) & (table[enabled] == on)
                                                  & (table[PUSH_DIRECTION] == d)], impulse) for d in directions]
                setting = "balance feedback" if on else "the IK COM"
                default = " (default)" if (r, on) == ("soles", False) else ""
                lines.append(f"| {z:.2f} | {r}{default} | {setting} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def pushes_standing_step_table(table: pd.DataFrame) -> str:
    """The standing step off / on: per refz, the largest impulse [N s] below which every impulse
    of the grid was recovered, per direction; how many were recovered; and the recovered pushes
    that took a step (direction: impulses)."""
    refz, impulse = "walking.schedule[0].refz", "disturbances[0].impulse"
    from drake_limit_walk.walking.config import WalkingControllerConfig  # (Drake-free)
    threshold = "walking.controller.standing_step_threshold"
    default = WalkingControllerConfig().standing_step_threshold
    directions = sorted(table[PUSH_DIRECTION].unique())
    names = {0: "forward", 90: "left", 180: "backward", 270: "right"}
    head = (["refz [m]", "standing step (threshold [m])"] + [f"{d:g}° ({names.get(int(d), '')})" for d in directions]
            + ["recovered", "recovered with a step [N s]"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for z in sorted(table[refz].unique(), reverse=True):
        for th in sorted(table[threshold].unique()):
            runs = table[(table[refz] == z) & (table[threshold] == th)]
            cells = [_largest_recovered(runs[runs[PUSH_DIRECTION] == d], impulse) for d in directions]
            ok = runs[(runs["status"] == "ok") & (runs["push_recovered"] == 1)]
            stepped = ok[ok["push_recovery_steps"] >= 1]
            by_direction = {d: sorted(stepped[stepped[PUSH_DIRECTION] == d][impulse]) for d in directions}
            steps = "; ".join(f"{d:g}°: " + ", ".join(f"{j:g}" for j in js)
                              for d, js in by_direction.items() if js) or "none"
            setting = "off" if th == 0 else f"on ({th:g})" + (" (default)" if th == default else "")
            lines.append(f"| {z:.2f} | {setting} | " + " | ".join(cells) + f" | {len(ok)} of {len(runs)} | {steps} |")
    return "\n".join(lines)


def balance_pushes_table(table: pd.DataFrame) -> str:
    """`pushes_table` with the setting as the method: S of the corners in contact (the paper's
    reading) or of the whole soles that touch (ours, the default), and the laws reading the IK's
    COM (the default) or the balance feedback (ours, `walking.balance`, its gains)."""
    table = table.copy()
    on = table.get("walking.balance.enabled", pd.Series(False, index=table.index)).fillna(False).astype(bool)
    region = table.get("walking.controller.support_region", pd.Series("corners", index=table.index)).fillna("corners")
    table["method"] = [f"S of the {r}, {'balance feedback' if x else 'IK COM'}"
                       + (" (default)" if r == "soles" and not x else "") for r, x in zip(region, on)]
    return pushes_table(table)


def claims_table(claims: dict) -> str:
    from drake_limit_walk.experiments.figures import claims_rows_markdown

    return claims_rows_markdown(claims["claims"]).rstrip()


def claims_summary(claims: dict) -> str:
    """The README's table: one row a claim, one column a setting (holds, and its number), and
    JVRC-1's analog runs in physics (``claims_jvrc1``: lengths scaled by its reach)."""
    rows: dict[str, dict] = {}
    for r in claims["claims"]:
        rows.setdefault(r["paper"], {})[r["setting"]] = r
    jvrc1 = load("claims_jvrc1")
    other = {r["claim"]: r for r in jvrc1["claims"] if r["setting"] == "physics"}
    scale = jvrc1["settings"]["physics"]["length_scale"]
    lines = ["| the paper's claim | physics, proposed | paper setting (kinematic robot) | "
             f"JVRC-1, physics, proposed (lengths x {scale:.2f}: [docs/robots.md](docs/robots.md)) |",
             "|---|---|---|---|"]

    def cell(r):
        if r is None:
            return "–"
        verdict = "n/a" if r["holds"] is None else ("holds" if r["holds"] else "**does not hold**")
        return f"{verdict}: {r['measured']}"

    for text, by in rows.items():
        key = next(iter(by.values()))["claim"]
        lines.append(f"| {text} | {cell(by.get('physics'))} | {cell(by.get('paper'))} | {cell(other.get(key))} |")
    return "\n".join(lines)


# name -> (page, renderer); ``claims`` comes from ``drake-limit-walk figures`` (its claims.json)
TABLES = {
    "claims": ("claims.md", claims_table),
    "claims_jvrc1": ("robots.md", claims_table),
    "claims_summary": ("../README.md", claims_summary),
    "compare": ("results.md", compare_table),
    "envelope": ("results.md", envelope_table),
    "builtins_runs": ("results.md", builtins_table),
    "paper_setting_runs": ("paper_setting.md", paper_setting_table),
    "paper_preset_audit_runs": ("paper_setting.md", paper_preset_audit_table),
    "mitigation_readings": ("mitigation.md", mitigation_readings_table),
    "ablation_runs": ("ablation.md", ablation_table),
    "abrupt_heights_runs": ("abrupt_changes.md", _abrupt(
        "abrupt_heights", ["scenario", "low_refz", "setting", "integrator", "mitigation"],
        ["scenario", "low_refz", "setting"])),
    "abrupt_floors_runs": ("abrupt_changes.md", _abrupt(
        "abrupt_floors", ["landing_height", "setting", "integrator", "mitigation"], ["landing_height", "setting"])),
    "feet_stress_runs": ("feet_stress.md", feet_stress_table),
    "floor_contact": ("abrupt_changes.md", floor_contact_table),
    "floor_early_lead": ("abrupt_changes.md", floor_contact_table),
    "directions_lead": ("abrupt_changes.md", lead_comparison("directions_a73c5d2", "sideward_tracking_ratio")),
    "directions_turn_lead": ("abrupt_changes.md", lead_comparison("directions_turn", "yaw_tracking_ratio")),
    "crouched_lead": ("abrupt_changes.md", lead_comparison("crouched", "yaw_tracking_ratio")),
    "envelope_lead": ("abrupt_changes.md", lead_comparison("envelope", None)),
    "builtins_lead": ("abrupt_changes.md", lead_comparison("builtins_dd4c0fa", None)),
    "pushes_limit_lead": ("abrupt_changes.md", pushes_lead_table),
    "terrain_builtins": ("terrain.md", terrain_builtins_table),
    "jvrc1": ("robots.md", jvrc1_table),
    "jvrc1_paper_knee_bound": ("robots.md", jvrc1_paper_knee_bound_table),
    "jvrc1_effort": ("robots.md", jvrc1_table),
    "jvrc1_stance": ("robots.md", jvrc1_stance_table),
    "envelope_jvrc1": ("robots.md", envelope_table),
    "jvrc1_stabilizer_d": ("robots.md", jvrc1_table),
    "rough_seeds": ("terrain.md", rough_seeds_table),
    "rough_heights": ("terrain.md", rough_heights_table),
    "terrain": ("terrain.md", terrain_table),
    "terrain_told": ("terrain.md", terrain_told_table),
    "terrain_told_long": ("terrain.md", terrain_table),
    "terrain_crossing_modes": ("terrain.md", lambda t: terrain_table(t, CROSSING_MODE, "crossing")),
    "rough_seeds_crossing_modes": ("terrain.md", rough_seeds_table),
    "pushes": ("sweeps.md", pushes_table),
    "pushes_limit": ("sweeps.md", pushes_table),
    ("pushes_limit", "README"): ("../README.md", pushes_readme_table),
    ("pushes_limit", "balance.md"): ("balance.md", pushes_against_ankles_table),
    "pushes_corners": ("sweeps.md", pushes_table),
    "pushes_limit_corners": ("sweeps.md", pushes_table),
    "pushes_now": ("sweeps.md", pushes_table),
    "pushes_limit_now": ("sweeps.md", pushes_table),
    ("pushes_limit_now", "balance.md"): ("balance.md", pushes_now_against_ankles_table),
    "balance_pushes": ("balance.md", balance_pushes_table),
    "pushes_standing": ("balance.md", pushes_standing_table),
    "pushes_standing_step": ("balance.md", pushes_standing_step_table),
    "pushes_recovery": ("balance.md", pushes_recovery_table),
    "recovery_grids": ("balance.md", recovery_grids_table),
    "directions": ("sweeps.md", direction_grid(VY, "sideward_tracking_ratio", "vy")),
    "directions_turn": ("sweeps.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
    "crouched": ("sweeps.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
    "directions_no_reanchor": ("history.md", direction_grid(VY, "sideward_tracking_ratio", "vy")),
    "directions_turn_no_reanchor": ("history.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
    "crouched_no_reanchor": ("history.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
    "directions_before": ("history.md", direction_grid(VY, "sideward_tracking_ratio", "vy")),
    "crouched_before": ("history.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
    "directions_first_release": ("history.md", direction_grid(VY, "sideward_tracking_ratio", "vy")),
    "directions_first_release_turn": ("history.md", direction_grid(YAW, "yaw_tracking_ratio", "yaw rate")),
}


def splice(page: Path, name: str, text: str, check: bool = False) -> bool:
    """Replace the marked block of ``name`` in ``page`` with ``text`` (written whole); with
    ``check``, write nothing. Returns whether the page changed."""
    source = page.read_text(encoding="utf-8")
    pattern = re.compile(rf"(<!-- table:{name} -->\n).*?(<!-- /table:{name} -->)", re.S)
    if not pattern.search(source):
        raise SystemExit(f"{page}: no '<!-- table:{name} -->' ... '<!-- /table:{name} -->' markers")
    updated = pattern.sub(lambda m: m.group(1) + text + "\n" + m.group(2), source)
    if check or updated == source:
        return updated != source
    tmp = page.with_suffix(".md.tmp")
    tmp.write_text(updated, encoding="utf-8")
    tmp.replace(page)
    return True


KEPT = DATA / "kept"


def kept_tables() -> dict:
    """The kept tables: a benchmark's or an analysis run's printed table, stored as it was run
    (``docs/data/kept/NAME.csv``, every cell a string; ``NAME.meta.json`` names its revision, its
    command and the pages that show it). Rendered as stored."""
    out = {}
    for meta in sorted(KEPT.glob("*.meta.json")):
        name = meta.name[: -len(".meta.json")]
        for page in json.loads(meta.read_text(encoding="utf-8"))["pages"]:
            out[(name, page)] = (page, kept_table)
    return out


def kept_table(rows: list) -> str:
    head, *body = rows
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines)


def parse_markdown_table(lines: list[str]) -> list[list[str]]:
    """The cells of a markdown table's lines (the separator row dropped)."""
    rows = []
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not all(re.fullmatch(r":?-+:?", c) for c in cells):
            rows.append(cells)
    if not rows or any(len(r) != len(rows[0]) for r in rows):
        raise SystemExit("not a markdown table with rows of one width: " + (lines[0] if lines else "(empty)"))
    return rows


def keep_table(name: str, page: str, lines: list[str], revision: str, date: str, source: str) -> None:
    """Store a printed table as the kept table ``name`` shown in ``page`` (more pages: run again)."""
    rows = parse_markdown_table(lines)
    KEPT.mkdir(exist_ok=True)
    meta_path = KEPT / f"{name}.meta.json"
    pages = json.loads(meta_path.read_text(encoding="utf-8"))["pages"] if meta_path.is_file() else []
    meta = {"revision": revision, "date": date, "python": platform.python_version(),
            "drake": importlib.metadata.version("drake"), "source": source,
            "pages": sorted(set(pages) | {page})}
    with open(KEPT / f"{name}.csv", "w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(rows)
    meta_path.write_text(json.dumps(meta, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def _data_file(name: str) -> Path:
    if (KEPT / f"{name}.csv").is_file():
        return KEPT / f"{name}.csv"
    if name in ("claims", "claims_summary"):
        return DATA / "claims.json"
    if name.startswith("claims_"):  # another robot's claims (``figures --robot``)
        return DATA / f"{name}.json"
    if name == "compare":
        return DATA / "compare.json"
    return DATA / f"{name}.csv"


def load(name: str):
    path = _data_file(name)
    if path.parent == KEPT:
        with open(path, newline="", encoding="utf-8") as f:
            return list(csv.reader(f))
    return json.loads(path.read_text(encoding="utf-8")) if path.suffix == ".json" else pd.read_csv(path)


def import_sweep(name: str, folders: list[Path], revision: str | None = None) -> None:
    folder = folders[0]
    if name.startswith("claims") or name == "compare":
        source = folder / ("comparison.json" if name == "compare" else "claims.json")
        claims = json.loads(source.read_text(encoding="utf-8"))
        if isinstance(claims, dict) and claims.get("short"):
            raise SystemExit(f"{source} is from --short runs; the docs take full-length ones")
        stamp = source.stat().st_mtime
        table = None
    else:
        # Several folders: one table (e.g. the ablation's physics and paper cells run apart).
        table = pd.concat([pd.read_csv(f / "sweep.csv") for f in folders], ignore_index=True)
        stamp = float(table["started_at"].max())
    if revision is None:
        revision = subprocess.run(["git", "describe", "--always", "--dirty=+changes"], cwd=DOCS, text=True,
                                  capture_output=True, check=True).stdout.strip()
    last = dt.datetime.fromtimestamp(stamp, dt.timezone.utc).date().isoformat()
    meta = {"revision": revision, "date": last, "python": platform.python_version(),
            "drake": importlib.metadata.version("drake"), "source": ", ".join(f.name for f in folders)}
    if table is None:
        _data_file(name).write_text(json.dumps(claims, indent=1) + "\n", encoding="utf-8")
    else:
        meta["runs"] = len(table)
        table.to_csv(DATA / f"{name}.csv", index=False)
        if TABLES[name][0] in ("sweeps.md", "history.md", "robots.md"):  # the sweep engine's maps beside its table
            for png in sorted((folder / "maps").glob("*.png")):
                if png.stem in ("fell", "recovered") or png.stem.endswith("tracking_ratio"):
                    shutil.copy(png, DOCS / "images" / "sweeps" / f"{name}_{png.name}")
    (DATA / f"{name}.meta.json").write_text(json.dumps(meta, indent=1) + "\n", encoding="utf-8")
    print(f"{_data_file(name)}: measured at {revision}")


def main(argv: list[str] | None = None) -> int:
    global WRITE_FILES
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 when a page's table differs from what docs/data gives")
    sub = parser.add_subparsers(dest="command")
    imp = sub.add_parser("import", help="copy a finished sweep's table into docs/data")
    # (the folder: that sweep's --out)
    imp.add_argument("name", choices=sorted(k for k in TABLES if isinstance(k, str)))
    imp.add_argument("folders", type=Path, nargs="+")
    imp.add_argument("--revision", default=None,
                     help="the revision the runs were made at (default: the checkout's now)")
    keep = sub.add_parser("keep", help="store a printed table (a benchmark's) as a kept table of a page")
    keep.add_argument("name")
    keep.add_argument("page", help="the page under docs/ that shows it, e.g. speed.md")
    keep.add_argument("table", type=Path, help="a file whose first markdown table is kept (- : standard input)")
    keep.add_argument("--revision", required=True, help="the revision the table was measured at")
    keep.add_argument("--date", default=dt.date.today().isoformat())
    keep.add_argument("--source", required=True, help="the command that printed it")
    args = parser.parse_args(argv)
    if args.command == "import":
        import_sweep(args.name, args.folders, args.revision)
        return 0
    if args.command == "keep":
        text = sys.stdin.read() if str(args.table) == "-" else args.table.read_text(encoding="utf-8")
        lines = [line for line in text.splitlines() if line.startswith("|")]
        if not (DOCS / args.page).is_file() or args.name in TABLES:
            raise SystemExit(f"keep: {args.page!r} is not a page under docs/, or {args.name!r} is a generated table")
        keep_table(args.name, args.page, lines, args.revision, args.date, args.source)
        print(f"kept {args.name}; put <!-- table:{args.name} --> <!-- /table:{args.name} --> in docs/{args.page}")
        return 0
    WRITE_FILES = not args.check
    stale, done = [], []
    for name, (page, render) in [*TABLES.items(), *kept_tables().items()]:
        if isinstance(name, tuple):
            name = name[0]
        if not _meta(name).is_file():
            print(f"{name}: no {_data_file(name).name} and .meta.json in docs/data yet (import one); skipped",
                  file=sys.stderr)
            continue
        if splice(DOCS / page, name, measured_at(name, page) + "\n\n" + render(load(name)), check=args.check):
            stale.append(f"{page} ({name})")
        done.append(name)
    if args.check and stale:
        print("out of date with docs/data: " + ", ".join(stale), file=sys.stderr)
        return 1
    print(("up to date: " if args.check else "regenerated: ") + ", ".join(done))
    return 0


if __name__ == "__main__":
    sys.exit(main())
