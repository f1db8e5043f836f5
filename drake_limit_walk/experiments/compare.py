"""The proposed method against the conventional one, scenario by scenario.

`run_comparison(names, out_dir)` runs each scenario twice, in physics:

- **proposed**: bounded integrator, gap mitigation (eqs. 10-12), gap-scaled COM weight;
- **conventional**: naive integrator, no mitigation, no weight manipulation;

everything else as the scenario says, and writes ``comparison.md`` and ``comparison.json``
(written completely or not at all).
"""

from __future__ import annotations

from pathlib import Path

from drake_limit_walk.experiments.presets import PRESETS
from drake_limit_walk.experiments.results import json_text, write_folder
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

# The two methods compared in physics (`presets.PRESETS`; the paper setting is a third preset).
VARIANTS = {name: PRESETS[name] for name in ("proposed", "conventional")}
DEFAULT_SCENARIOS = ["walk_forward", "walk_crouched", "walk_backward", "walk_sideward", "walk_turn"]
# (metrics key, column title, format)
COLUMNS = [
    ("fell", "fell", "{}"),
    ("distance_m", "distance [m]", "{:.3f}"),
    ("mean_velocity_x_mps", "mean vx [m/s]", "{:.3f}"),
    ("mean_velocity_y_mps", "mean vy [m/s]", "{:.3f}"),
    ("com_height_mean_m", "COM height [m]", "{:.4f}"),
    ("stretched_knee_fraction", "stretched knees", "{:.2f}"),
    ("max_com_gap_m", "max gap [m]", "{:.4f}"),
    ("zmp_outside_support_fraction", "ZMP outside S", "{:.3f}"),
    ("ik_solves_per_tick_mean", "IK solves/tick", "{:.2f}"),
    ("real_time_factor", "real-time factor", "{:.2f}"),
]


def _fmt(fmt: str, value) -> str:
    if value is None:
        return "-"
    try:
        return fmt.format(value)
    except (ValueError, TypeError):
        return str(value)


def comparison_markdown(rows: list[dict]) -> str:
    head = "| scenario | method | " + " | ".join(c[1] for c in COLUMNS) + " |"
    lines = [head, "|" + "---|" * (len(COLUMNS) + 2)]
    for row in rows:
        cells = [_fmt(fmt, row["metrics"].get(key)) for key, _, fmt in COLUMNS]
        lines.append(f"| {row['scenario']} | {row['method']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def run_comparison(names: list[str], out_dir: str | Path | None, *, duration: float | None = None,
                   progress: bool = False, overrides: list[str] | tuple[str, ...] = ()) -> list[dict]:
    """Runs every scenario in both variants; writes comparison.md/.json to out_dir if given.
    ``overrides`` (``KEY=VALUE``, e.g. ``robot.name=jvrc1``) apply to every run, before the
    variant's method settings."""
    rows = []
    for name in names:
        for method, variant in VARIANTS.items():
            extra = [f"duration={duration}"] if duration is not None else []
            scenario = load_scenario(name, list(overrides) + variant + extra)
            if scenario.controller != "walking":
                raise ValueError(f"scenario {name!r} has no walking controller to compare")
            m = dict(run_scenario(scenario, progress=progress).metrics)
            m["distance_m"] = float((m["distance_x_m"] ** 2 + m["distance_y_m"] ** 2) ** 0.5)
            rows.append({"scenario": name, "method": method, "metrics": m})
    if out_dir is not None:
        text = comparison_markdown(rows)

        def writer(tmp: Path) -> None:
            (tmp / "comparison.md").write_text(
                "# Proposed (bounded + gap mitigation + weight manipulation) vs conventional "
                "(naive, none)\n\n" + text, encoding="utf-8")
            (tmp / "comparison.json").write_text(json_text(rows), encoding="utf-8")

        write_folder(out_dir, writer)
    return rows
