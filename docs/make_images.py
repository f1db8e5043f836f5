"""Regenerates the README's images: the walking diagram (Graphviz `dot` needed) and the figures.

    python docs/make_images.py            # diagram only
    python docs/make_images.py --figures  # also runs `drake-limit-walk figures` (a few minutes)
"""

import argparse
import shutil
import subprocess
from pathlib import Path

from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.walking_diagram import MakeWalkingDiagram

IMAGES = Path(__file__).resolve().parent / "images"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--figures", action="store_true")
    args = parser.parse_args()
    IMAGES.mkdir(exist_ok=True)
    diagram = MakeWalkingDiagram(load_scenario("walk_forward"), log=False).diagram
    dot = diagram.GetGraphvizString(max_depth=1)
    (IMAGES / "diagram.dot").write_text(dot)
    if shutil.which("dot"):
        subprocess.run(["dot", "-Tsvg", "-o", str(IMAGES / "diagram.svg"), str(IMAGES / "diagram.dot")], check=True)
        subprocess.run(["dot", "-Tpng", "-Gdpi=60", "-o", str(IMAGES / "diagram.png"),
                        str(IMAGES / "diagram.dot")], check=True)
    if args.figures:
        from drake_limit_walk.experiments.cli import main as cli

        out = Path("results/figures")
        cli(["figures", "--out", str(out)])
        for name in ("fig5ab_snapshots.png", "fig6_x.png", "fig3cd_height.png"):
            shutil.copy(out / "physics" / name, IMAGES / name)
            shutil.copy(out / "paper" / name, IMAGES / f"paper_{name}")
        shutil.copy(out / "claims.md", IMAGES.parent / "claims.md")


if __name__ == "__main__":
    main()
