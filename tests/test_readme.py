"""The README is the front door: its Python quick start runs as written, it stays short, and it
names no revisions (measurements and history live in docs/)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def _quickstart() -> str:
    text = README.read_text(encoding="utf-8")
    match = re.search(r"<!-- readme:quickstart -->\n```python\n(.*?)```", text, re.S)
    assert match, "README.md has no quick start block after <!-- readme:quickstart -->"
    return match.group(1)


@pytest.mark.physics
def test_the_quick_start_runs_and_walks():
    """The block as a user pastes it (its own process): 2 s of walk_forward in physics. It prints
    how far the robot walked and the largest reference gap; measured 0.130 m and 0.18 mm. Bounds:
    more than 5 cm forward (it walks, at 0.1 m/s with a start-up ramp) and a gap under 2 mm (the
    bounded integrator, docs/results.md)."""
    result = subprocess.run([sys.executable, "-c", _quickstart()], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    walked, gap = map(float, re.search(r"walked (\S+) m; largest reference gap (\S+) mm", result.stdout).groups())
    assert walked > 0.05 and gap < 2.0, result.stdout


def test_the_readme_is_a_front_door():
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    # No commit hashes: 7-12 hex digits with at least one digit and one letter.
    hashes = [h for h in re.findall(r"\b[0-9a-f]{7,12}\b", text) if re.search(r"\d", h) and re.search(r"[a-f]", h)]
    assert not hashes, hashes
    for marker in ("<!-- ci:install -->", "<!-- ci:test -->", "<!-- readme:quickstart -->"):
        assert marker in text
