"""The measured tables of docs/ are what docs/data gives (docs/make_docs.py), each with one
"measured at" line; the splice replaces only the marked block."""

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _make_docs():
    spec = importlib.util.spec_from_file_location("make_docs", ROOT / "docs" / "make_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_generated_table_matches_docs_data():
    """`make_docs.py --check` renders every registered table from docs/data and compares it with
    the page: a page edited by hand, or data imported without regenerating, fails here."""
    result = subprocess.run([sys.executable, str(ROOT / "docs" / "make_docs.py"), "--check"],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr


def test_each_marked_table_has_one_measured_at_line():
    """Every marked block is filled and opens with its one "Measured ..." line (the README's names
    the date only; docs/ pages the revision too)."""
    pages = [*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md"]
    blocks = 0
    for page in pages:
        text = page.read_text(encoding="utf-8")
        for name, body in re.findall(r"<!-- table:(\w+) -->\n(.*?)<!-- /table:\1 -->", text, re.S):
            blocks += 1
            assert body.strip(), (page.name, name, "empty: import its data and run make_docs.py")
            assert body.count("Measured ") == 1 and body.startswith("Measured "), (page.name, name)
            assert re.match(r"Measured (at .+? )?on \d{4}-\d\d-\d\d ", body), (page.name, name)
    assert blocks >= 40  # the sweeps and runs of docs/data, and the kept tables of docs/data/kept


def test_the_splice_replaces_only_the_marked_block(tmp_path):
    make_docs = _make_docs()
    page = tmp_path / "page.md"
    page.write_text("intro\n<!-- table:x -->\nold\n<!-- /table:x -->\nafter\n", encoding="utf-8")
    assert make_docs.splice(page, "x", "new | table", check=True)  # would change, writes nothing
    assert "old" in page.read_text(encoding="utf-8")
    assert make_docs.splice(page, "x", "new | table")
    assert page.read_text(encoding="utf-8") == "intro\n<!-- table:x -->\nnew | table\n<!-- /table:x -->\nafter\n"
    assert not make_docs.splice(page, "x", "new | table")  # already so
    with pytest.raises(SystemExit, match="no '<!-- table:y -->'"):
        make_docs.splice(page, "y", "z")


def test_a_kept_table_renders_as_it_was_printed(tmp_path, monkeypatch):
    """`make_docs.py keep` stores a benchmark's printed table cell by cell (docs/data/kept) with
    its revision; rendering gives the same rows back, separators normalised."""
    make_docs = _make_docs()
    monkeypatch.setattr(make_docs, "KEPT", tmp_path)
    printed = ["| run | wall time [s] |", "|---:|:---|", "| walk_forward | 13.27 (13.26..14.24) |"]
    make_docs.keep_table("bench", "speed.md", printed, "abc1234", "2026-12-18", "python benchmarks/x.py")
    make_docs.keep_table("bench", "results.md", printed, "abc1234", "2026-12-18", "python benchmarks/x.py")
    assert make_docs.load("bench") == [["run", "wall time [s]"], ["walk_forward", "13.27 (13.26..14.24)"]]
    assert make_docs.kept_table(make_docs.load("bench")).splitlines() == [
        "| run | wall time [s] |", "|---|---|", "| walk_forward | 13.27 (13.26..14.24) |"]
    assert sorted(page for _, page in make_docs.kept_tables()) == ["results.md", "speed.md"]
    assert make_docs.measured_at("bench", "speed.md").startswith("Measured at abc1234 on 2026-12-18 ")
    with pytest.raises(SystemExit, match="rows of one width"):
        make_docs.parse_markdown_table(["| a | b |", "|---|---|", "| 1 |"])
