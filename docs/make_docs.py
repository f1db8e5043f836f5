"""Regenerates the measured tables of docs/ from docs/data, each with one "measured at" line.

    python docs/make_docs.py import NAME SWEEP_DIR [--revision REV]   # a sweep -> docs/data/NAME.csv
    python docs/make_docs.py                         # every table below, spliced into its page

`import` copies the sweep's table (``sweep.csv``) to ``docs/data/NAME.csv`` and writes
``docs/data/NAME.meta.json``: the revision the runs were made at (``--revision``, else the
checkout's ``git describe``, with ``+changes`` when the tree had uncommitted changes), the date
of the last run, Python's and drake's versions. The plain command renders each registered table
from its CSV and replaces the
text between ``<!-- table:NAME -->`` and ``<!-- /table:NAME -->`` in its page; nothing else of
the page is touched, and a page whose markers are missing is an error. Each page's prose cites
the numbers of these tables.

Registered tables (`TABLES`): ``mitigation_readings`` (docs/mitigation.md: eq. 10's two readings,
from ``drake-limit-walk sweep mitigation_readings``); ``ablation_runs`` (docs/ablation.md: outcome
counts per setting and technique, from ``drake-limit-walk ablate``; also rewrites
docs/data/ablation.md, ablation_effects.md and images/ablation.png).
"""

from __future__ import annotations

import argparse
import datetime as dt
import importlib.metadata
import json
import platform
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd

DOCS = Path(__file__).resolve().parent
DATA = DOCS / "data"


def _fmt(value, spec: str, scale: float = 1.0) -> str:
    if value is None or value != value:
        return "–"
    return format(scale * value, spec)


def measured_at(name: str) -> str:
    """The one "measured at" line of a table, from its meta file."""
    meta = json.loads((DATA / f"{name}.meta.json").read_text(encoding="utf-8"))
    return (f"Measured at {meta['revision']} on {meta['date']} (Python {meta['python']}, drake {meta['drake']}; "
            f"data: [data/{name}.csv](data/{name}.csv)).")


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


# name -> (page, renderer)
TABLES = {
    "mitigation_readings": ("mitigation.md", mitigation_readings_table),
    "ablation_runs": ("ablation.md", ablation_table),
}


def splice(page: Path, name: str, text: str) -> None:
    """Replace the marked block of ``name`` in ``page`` with ``text`` (written whole)."""
    source = page.read_text(encoding="utf-8")
    pattern = re.compile(rf"(<!-- table:{name} -->\n).*?(<!-- /table:{name} -->)", re.S)
    if not pattern.search(source):
        raise SystemExit(f"{page}: no '<!-- table:{name} -->' ... '<!-- /table:{name} -->' markers")
    updated = pattern.sub(lambda m: m.group(1) + text + "\n" + m.group(2), source)
    tmp = page.with_suffix(".md.tmp")
    tmp.write_text(updated, encoding="utf-8")
    tmp.replace(page)


def import_sweep(name: str, folder: Path, revision: str | None = None) -> None:
    table = pd.read_csv(folder / "sweep.csv")
    if revision is None:
        revision = subprocess.run(["git", "describe", "--always", "--dirty=+changes"], cwd=DOCS, text=True,
                                  capture_output=True, check=True).stdout.strip()
    last = dt.datetime.fromtimestamp(float(table["started_at"].max()), dt.timezone.utc).date().isoformat()
    meta = {"revision": revision, "date": last, "python": platform.python_version(),
            "drake": importlib.metadata.version("drake"), "source": f"sweep {folder.name}", "runs": len(table)}
    table.to_csv(DATA / f"{name}.csv", index=False)
    (DATA / f"{name}.meta.json").write_text(json.dumps(meta, indent=1) + "\n", encoding="utf-8")
    print(f"docs/data/{name}.csv: {len(table)} runs, measured at {revision}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command")
    imp = sub.add_parser("import", help="copy a finished sweep's table into docs/data")
    imp.add_argument("name", choices=sorted(TABLES))
    imp.add_argument("folder", type=Path)
    imp.add_argument("--revision", default=None,
                     help="the revision the runs were made at (default: the checkout's now)")
    args = parser.parse_args(argv)
    if args.command == "import":
        import_sweep(args.name, args.folder, args.revision)
        return 0
    for name, (page, render) in TABLES.items():
        if not (DATA / f"{name}.meta.json").is_file():
            print(f"{name}: no docs/data/{name}.csv and .meta.json yet (import a sweep); skipped", file=sys.stderr)
            continue
        table = pd.read_csv(DATA / f"{name}.csv")
        splice(DOCS / page, name, measured_at(name) + "\n\n" + render(table))
        print(f"{page}: table {name} regenerated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
