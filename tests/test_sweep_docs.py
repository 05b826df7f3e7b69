"""Every example of docs/sweep.md and of `fm sweep --help` runs (and the Python one prints what
the page says)."""

from __future__ import annotations

import contextlib
import io
import re
import shlex

import pytest

from .conftest import ROOT, run_fm

DOC = (ROOT / "docs" / "sweep.md").read_text()


def _console_examples() -> list[list[str]]:
    return [shlex.split(line[2:]) for line in DOC.splitlines() if line.startswith("$ fm sweep ")]


def _help_examples() -> list[list[str]]:
    r = run_fm("sweep", "--help")
    assert r.code == 0
    text = " ".join(r.out.split("Arguments:", 1)[0].split())
    found = re.findall(r"(fm sweep [^;]+?)(?:;|$)", text.split("Examples:", 1)[1])
    return [shlex.split(x.strip().rstrip(".")) for x in found if "sweep" in x]


def test_the_page_and_the_help_have_examples():
    assert len(_console_examples()) >= 5
    assert len(_help_examples()) >= 3


@pytest.mark.parametrize("argv", _console_examples() + _help_examples(), ids=" ".join)
def test_example_runs(argv, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # --plot grid.png lands here
    if "--plot" in argv:
        pytest.importorskip("matplotlib")
    r = run_fm(*argv[1:])
    assert r.code == 0, (argv, r.err)
    assert r.out or "--plot" in argv
    if "--plot" in argv:
        assert (tmp_path / argv[argv.index("--plot") + 1]).stat().st_size > 10_000


def test_python_example_prints_what_the_page_says():
    block = DOC.split("```python\n", 1)[1].split("```", 1)[0]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, "docs/sweep.md", "exec"), {})
    assert out.getvalue().splitlines() == ["0.01782", "(2, 2) [2, 2, 2, 2]"]
