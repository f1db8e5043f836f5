"""Running the paper's experiments: scenarios, the runner and CLI, metrics, plots, results, replays.

- `scenario`: the `Scenario` dataclass (one config per block), YAML loading, ``--set`` overrides.
- `runner`: `run_scenario` (build, simulate, measure, write the results folder).
- `cli`: the ``drake-limit-walk`` command line (also ``python -m drake_limit_walk``).
- `metrics`, `plots`, `results`, `replay`, `snapshots`: what a run writes.
- `compare`, `figures`: the comparison table and the paper's figures.
"""
