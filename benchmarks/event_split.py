"""Benchmark: where a physics walk's simulated time goes, by simulator event and by block.

cProfile (``walk_benchmark.py``) sees only Python frames; this samples the native stacks with
py-spy (``pip install -e ".[bench]"``; it needs ptrace rights, as on these VMs), so the plant's C++
step and Drake's event handling are counted too. It runs one walk in a child process, keeps
the samples under ``Simulator::AdvanceTo`` and sorts them by the simulator's event handler
(the plant's step is an unrestricted update; the Fig. 2 blocks are discrete updates; the
loggers are publish events, which evaluate every logged port on the state before the plant's
step) and, within each handler, by the first package function below it. Usage::

    python benchmarks/event_split.py [--scenario walk_forward] [--duration 4] [--rate 200]
"""

from __future__ import annotations

import argparse
import collections
import os
import subprocess
import sys
import tempfile

HANDLERS = {
    "HandleUnrestrictedUpdate": "unrestricted updates (the plant's step; the Python servo inside it)",
    "HandleDiscreteUpdate": "discrete updates (the Fig. 2 blocks)",
    "HandlePublish": "publish (the loggers: every logged port)",
    "RedetermineActiveWitnessFunctions": "witness-function queries after each update",
}

CHILD = """
import sys
from drake_limit_walk.experiments.runner import build_diagram, simulate
from drake_limit_walk.experiments.scenario import load_scenario
sc = load_scenario(sys.argv[1]); sc.duration = float(sys.argv[2])
simulate(build_diagram(sc), sc.duration)
"""


def _package_function(frames: list[str]) -> str:
    """The first package function in ``frames`` (outermost first), passing over the output
    ports' lambdas to the function they call (e.g. the plan behind the ``zmp`` port)."""
    found = [f for f in frames if "drake_limit_walk/" in f and "experiments/runner" not in f]
    if not found:
        return "(no package frame: C++)"
    frame = next((f for f in found if "<lambda>" not in f), found[0])
    name, _, where = frame.partition(" (")
    return f"{name} ({where.rsplit('/', 1)[-1].split(':')[0]})"


def split(raw_path: str, top: int = 6) -> None:
    """Prints the shares of the samples under AdvanceTo in ``raw_path`` (py-spy's raw format)."""
    handler_total: collections.Counter = collections.Counter()
    inside: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    total = 0
    with open(raw_path) as f:
        for line in f:
            stack, _, count = line.rstrip("\n").rpartition(" ")
            if "AdvanceTo" not in stack:
                continue
            n = int(count)
            total += n
            frames = stack.split(";")
            handler = next((h for h in HANDLERS if h in stack), None)
            key = HANDLERS[handler] if handler else "the rest (time advance, event collection)"
            handler_total[key] += n
            if handler:
                start = next(i for i, fr in enumerate(frames) if handler in fr)
                inside[key][_package_function(frames[start:])] += n
    if total == 0:
        raise SystemExit(f"no samples under Simulator::AdvanceTo in {raw_path}")
    print(f"{total} samples under Simulator::AdvanceTo\n")
    print("| simulator event | share | of which (first package function below it) |")
    print("|---|---|---|")
    for key, n in handler_total.most_common():
        parts = ", ".join(f"{name} {m / total * 100:.1f} %" for name, m in inside[key].most_common(top))
        print(f"| {key} | {n / total * 100:.1f} % | {parts} |")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="walk_forward")
    parser.add_argument("--duration", type=float, default=4.0)
    parser.add_argument("--rate", type=int, default=200, help="py-spy samples per second")
    parser.add_argument("--raw", help="split an existing py-spy raw file instead of recording")
    args = parser.parse_args(argv)
    if args.raw:
        split(args.raw)
        return
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "walk.raw")
        cmd = ["py-spy", "record", "--native", "-r", str(args.rate), "-f", "raw", "-o", raw, "--",
               sys.executable, "-c", CHILD, args.scenario, str(args.duration)]
        try:
            subprocess.run(cmd, check=True, capture_output=True, text=True)
        except FileNotFoundError:
            raise SystemExit('py-spy is not installed: pip install -e ".[bench]" (or pip install py-spy)') from None
        except subprocess.CalledProcessError as e:
            raise SystemExit(f"py-spy failed ({e.returncode}): {e.stderr.strip()[-500:]}") from None
        split(raw)


if __name__ == "__main__":
    main()
