"""``python -m drake_limit_walk ...``: the same command line as ``drake-limit-walk``."""

import sys

from drake_limit_walk.experiments.cli import main

if __name__ == "__main__":
    sys.exit(main())
