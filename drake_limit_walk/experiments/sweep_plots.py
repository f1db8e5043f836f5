"""Success maps of a sweep table: one heatmap per metric, one panel per method, marks for the
paper's operating points; and the largest value of the x axis each setting survives.

`write_maps(table, spec, out_dir)` draws ``<metric>.png`` for each of ``spec.maps.metrics`` over
(``maps.x``, ``maps.y``), one column of panels per value of ``maps.panels`` (the method), one row
per combination of the remaining axes (e.g. the push's start time), and writes ``survival.md``.
Cells: ``fell`` is categorical (walked / fell / failed or timed out); other metrics are grey
where the run fell (`FALL_METRICS` excepted); a tracking ratio is drawn
on a diverging scale around 1; other metrics on a sequential scale shared by all panels. A
random-sampling sweep is drawn as a scatter instead of a grid.
"""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import numpy as np

FELL_COLOURS = ("#2e7d32", "#c62828", "#9e9e9e")  # walked, fell, failed / timeout
# Metrics drawn for fallen runs too (the others are grey where the run fell).
FALL_METRICS = ("fell", "fall_time_s", "push_max_tilt_deg", "torso_tilt_max_deg", "push_recovered")


def _short(key: str) -> str:
    """An axis key as a label: ``walking.schedule[1].vx`` -> ``vx``, ``disturbances[0].start`` -> ``push start``."""
    return re.sub(r"disturbances\[\d+\]\.", "push ", re.sub(r"walking\.schedule\[\d+\]\.", "", key))


def _cell_value(group, metric: str) -> float:
    if metric == "fell":
        if (group["status"] != "ok").any():
            return 2.0
        return float(group["fell"].astype(bool).any())
    if metric == "push_recovered":
        return float(_succeeded(group, "push_recovered"))
    ok = group[group["status"] == "ok"]
    if metric not in FALL_METRICS and ok["fell"].astype(bool).any():
        return np.nan  # a fallen run's speed or gap says nothing about the method: grey cell
    values = ok[metric].dropna().astype(float) if metric in ok else []
    return float(np.mean(values)) if len(values) else np.nan


def _panels(table, spec):
    """(row key tuple, panel value, sub-table) for each panel, and the row axes' names."""
    maps = spec.maps
    others = [a for a in spec.axes if a not in (maps.x, maps.y, maps.panels)]
    panel_values = list(dict.fromkeys(table[maps.panels])) if maps.panels else [None]
    row_values = [list(dict.fromkeys(table[a])) for a in others]
    rows = list(itertools.product(*row_values)) if others else [()]
    out = []
    for r in rows:
        mask = np.ones(len(table), dtype=bool)
        for a, v in zip(others, r):
            mask &= (table[a] == v).to_numpy()
        for p in panel_values:
            m = mask & ((table[maps.panels] == p).to_numpy() if p is not None else True)
            out.append((r, p, table[m]))
    return out, others, rows, panel_values


def _number(value) -> float | None:
    """An axis value as a number, or None: option names that read as numbers ("-3", "+1") count."""
    if isinstance(value, bool):
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def axis_values(values) -> list:
    """An axis's distinct values in the order of their numbers when all are numbers (option names
    such as the terrain sweep's "-3" .. "+3" included), else as given (mode names)."""
    distinct = list(dict.fromkeys(values))
    numbers = [_number(v) for v in distinct]
    return distinct if None in numbers else [v for _, v in sorted(zip(numbers, distinct), key=lambda nv: nv[0])]


def _label(value) -> str:
    """An axis value as a tick label: numbers in %g, anything else (a mode name) as it is."""
    return f"{value:g}" if isinstance(value, (int, float)) and not isinstance(value, bool) else str(value)


def write_maps(table, spec, out_dir: str | Path) -> list[Path]:
    """Draws the maps of ``spec.maps`` from ``table`` into ``out_dir``; returns the files."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    maps = spec.maps
    if not maps.x or not maps.y:
        return []
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    panels, others, rows, panel_values = _panels(table, spec)
    xs = axis_values(table[maps.x])
    ys = axis_values(table[maps.y])
    grid = spec.sampling == "grid"
    written = []
    for metric in maps.metrics:
        # Each panel's cells, computed once: {(x, y): value}.
        cells_of = [{xy: _cell_value(g, metric) for xy, g in sub.groupby([maps.x, maps.y])}
                    for _, _, sub in panels]
        values = np.array([v for cells in cells_of for v in cells.values()])
        finite = values[np.isfinite(values)]
        if metric == "fell":
            cmap, vmin, vmax = ListedColormap(FELL_COLOURS), -0.5, 2.5
        elif metric == "push_recovered":
            cmap, vmin, vmax = ListedColormap(FELL_COLOURS[1::-1]), -0.5, 1.5
        elif metric.endswith("tracking_ratio"):
            cmap, vmin, vmax = plt.get_cmap("RdBu"), 0.5, 1.5
        else:
            cmap = plt.get_cmap("viridis")
            vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
            if vmin == vmax:
                vmin, vmax = vmin - 0.5, vmax + 0.5
        nrow, ncol = len(rows), len(panel_values)
        fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol + 1.2, 3.4 * nrow + 0.8), squeeze=False,
                                 layout="constrained")
        for ax in axes.flat:
            ax.set_facecolor("#d0d0d0")
        image = None
        for (r, p, _), ax, panel_cells in zip(panels, axes.flat, cells_of):
            if grid:
                cells = np.full((len(ys), len(xs)), np.nan)
                for (x, y), value in panel_cells.items():
                    cells[ys.index(y), xs.index(x)] = value
                image = ax.imshow(cells, origin="lower", aspect="auto", cmap=cmap, vmin=vmin, vmax=vmax,
                                  interpolation="nearest")
                ax.set_xticks(range(len(xs)), [_label(x) for x in xs], rotation=45, fontsize=7)
                ax.set_yticks(range(len(ys)), [_label(y) for y in ys], fontsize=7)
                to_x = lambda x: np.interp(x, xs, range(len(xs)))  # noqa: E731
                to_y = lambda y: np.interp(y, ys, range(len(ys)))  # noqa: E731
            else:
                keys = list(panel_cells)
                image = ax.scatter([k[0] for k in keys], [k[1] for k in keys], c=list(panel_cells.values()),
                                   cmap=cmap, vmin=vmin, vmax=vmax, s=30, marker="s")
                to_x = to_y = lambda v: v  # noqa: E731
            for mark in maps.marks:
                if not (min(xs) <= mark["x"] <= max(xs) and min(ys) <= mark["y"] <= max(ys)):
                    continue  # outside this sweep's range
                ax.plot(to_x(mark["x"]), to_y(mark["y"]), marker="*", color="white", markeredgecolor="black",
                        markersize=12)
                ax.annotate(mark.get("label", ""), (to_x(mark["x"]), to_y(mark["y"])), fontsize=6,
                            xytext=(4, 4), textcoords="offset points")
            title = ", ".join([str(p)] * (p is not None) + [f"{_short(a)} {v:g}" if isinstance(v, float)
                                                             else f"{_short(a)} {v}" for a, v in zip(others, r)])
            ax.set_title(title, fontsize=9)
            ax.set_xlabel(_short(maps.x), fontsize=8)
            ax.set_ylabel(_short(maps.y), fontsize=8)
        if image is not None:
            bar = fig.colorbar(image, ax=axes.ravel().tolist(), shrink=0.8)
            if metric == "fell":
                bar.set_ticks([0, 1, 2], labels=["walked", "fell", "failed"])
            elif metric == "push_recovered":
                bar.set_ticks([0, 1], labels=["not recovered", "recovered"])
            bar.set_label(metric, fontsize=8)
        note = "" if metric in FALL_METRICS else " (grey: fell or failed)"
        fig.suptitle(f"{spec.name}: {metric}{note}", fontsize=10)
        path = out / f"{metric}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    survival = out / "survival.md"
    survival.write_text(survival_markdown(table, spec), encoding="utf-8")
    written.append(survival)
    return written


def _succeeded(group, success: str) -> bool:
    if (group["status"] != "ok").any() or group["fell"].astype(bool).any():
        return False
    return success == "fell" or bool(group[success].astype(bool).all())


def walking_range(sub, x: str, success: str = "fell") -> tuple[float, float] | None:
    """The contiguous range of axis ``x`` that succeeded (no fall, no failure; with
    ``success="push_recovered"`` also settled after the push), grown both ways from the value
    closest to 0 (e.g. a standing command, the smallest push); None if that one did not."""
    values = axis_values(sub[x])
    walked = [_succeeded(sub[sub[x] == v], success) for v in values]
    start = int(np.argmin(np.abs(np.asarray([_number(v) for v in values], dtype=float))))
    if not walked[start]:
        return None
    lo = hi = start
    while lo > 0 and walked[lo - 1]:
        lo -= 1
    while hi < len(values) - 1 and walked[hi + 1]:
        hi += 1
    return values[lo], values[hi]


def survival_markdown(table, spec) -> str:
    """Per panel and y value (and row axes): the largest x each survives, as a Markdown table."""
    maps = spec.maps
    panels, others, _, _ = _panels(table, spec)
    what = "no fall" if maps.success == "fell" else "no fall and recovered (push_recovered)"
    head = [_short(a) for a in others] + [maps.panels, _short(maps.y), f"{_short(maps.x)} with {what}"]
    lines = [f"# {spec.name}: the range of {_short(maps.x)} with {what}", "",
             f"Grown both ways from the {_short(maps.x)} closest to 0 while every point succeeds "
             f"({what}, no failed run); 'none': that point already did not.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r, p, sub in panels:
        for y in axis_values(sub[maps.y]):
            span = walking_range(sub[sub[maps.y] == y], maps.x, maps.success)
            cells = [_label(v) for v in r] + [
                str(p), _label(y), "none" if span is None else f"{_label(span[0])} .. {_label(span[1])}"]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
