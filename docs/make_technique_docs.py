"""Writes the tables and pictures of docs/ablation.md, docs/abrupt_changes.md and
docs/feet_stress.md from finished sweeps:

    drake-limit-walk ablate --out results/ablation --jobs 2
    drake-limit-walk sweep abrupt_heights --out results/sweeps/abrupt_heights --jobs 2
    drake-limit-walk sweep abrupt_floors --out results/sweeps/abrupt_floors --jobs 2
    drake-limit-walk sweep feet_stress --out results/sweeps/feet_stress --jobs 2 --keep-runs
    python docs/make_technique_docs.py [--ablation DIR] [--abrupt-heights DIR] [--abrupt-floors DIR] [--feet-stress DIR]
"""

import argparse
import shutil
from pathlib import Path

from drake_limit_walk.experiments.ablation import ablation_cells, cells_markdown, write_ablation
from drake_limit_walk.experiments.sweep import read_table

DOCS = Path(__file__).resolve().parent
TOUCHDOWN = ("touchdown_foot_tilt_max_deg", "touchdown_highest_corner_max_m", "touchdown_corners_in_contact_min",
             "touchdown_support_area_min_m2", "touchdown_zmp_clamped_max", "touchdown_forward_speed_min_mps")


def _touchdown_markdown(table, axes) -> str:
    head = [*axes, "fell at [s]", "worst tilt [deg]", "highest corner [mm]", "fewest corners", "smallest S [cm²]",
            "ZMP clamped (max)", "slowest forward [m/s]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table.to_dict("records"):
        def f(key, spec, scale=1.0):
            v = r.get(key)
            return "–" if v is None or v != v else format(scale * v, spec)
        lines.append("| " + " | ".join([*(str(r[a]) for a in axes), f("fall_time_s", ".2f"),
                                         f(TOUCHDOWN[0], ".2f"), f(TOUCHDOWN[1], ".1f", 1e3), f(TOUCHDOWN[2], ".0f"),
                                         f(TOUCHDOWN[3], ".1f", 1e4), f(TOUCHDOWN[4], ".2f"), f(TOUCHDOWN[5], ".3f")])
                     + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--ablation", default="results/ablation")
    parser.add_argument("--abrupt-heights", default="results/sweeps/abrupt_heights")
    parser.add_argument("--abrupt-floors", default="results/sweeps/abrupt_floors")
    parser.add_argument("--feet-stress", default="results/sweeps/feet_stress")
    args = parser.parse_args()
    data, images = DOCS / "data", DOCS / "images"
    out = Path(args.ablation)
    write_ablation(read_table(out), out)
    shutil.copy(out / "ablation.csv", data / "ablation.csv")
    shutil.copy(out / "ablation.md", data / "ablation.md")
    shutil.copy(out / "effects.md", data / "ablation_effects.md")
    shutil.copy(out / "ablation.png", images / "ablation.png")
    for name, folder, axes in (("abrupt_heights", args.abrupt_heights,
                                ["scenario", "low_refz", "setting", "integrator", "mitigation"]),
                               ("abrupt_floors", args.abrupt_floors,
                                ["landing_height", "setting", "integrator", "mitigation"])):
        table = read_table(folder)
        cells = ablation_cells(table, axes)
        cells.to_csv(data / f"{name}.csv", index=False)
        (data / f"{name}.md").write_text(cells_markdown(cells) + "\nTouchdowns:\n\n" + _touchdown_markdown(table, axes),
                                         encoding="utf-8")
    table = read_table(args.feet_stress)
    axes = ["case", "setting", "feet"]
    table.to_csv(data / "feet_stress.csv", index=False)
    (data / "feet_stress.md").write_text(_touchdown_markdown(table, axes) + "\n" + cells_markdown(
        ablation_cells(table, axes)), encoding="utf-8")
    print(f"tables in {data}, picture in {images / 'ablation.png'}")


if __name__ == "__main__":
    main()
