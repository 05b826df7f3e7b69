"""The examples of docs/report.md and of ``fm report --help`` are run (tests/docexamples.py),
each in a fresh folder (a bare aircraft name is the bundled file): the exit status 0, the lines
shown under it on stderr, and the page written (to the ``-o`` file, or to stdout for
``> FILE``), a whole HTML document."""

from __future__ import annotations

import re

import pytest

from . import docexamples as D
from .conftest import run_fm

EXAMPLES = list(D.examples("docs/report.md"))
HELP = [e for e in D.examples(D.HELP) if e.argv[0] == "report"]


def test_examples_exist():
    assert len(EXAMPLES) >= 3 and all(e.argv[0] == "report" for e in EXAMPLES)
    assert len(HELP) >= 2


@pytest.mark.parametrize("example", EXAMPLES + HELP, ids=str)
def test_example(example, tmp_path):
    if example.kind == "help":
        D.check_in_the_help(example)
    outcome = D.verify(example, tmp_path)
    ((name, _size),) = outcome.files
    page = (tmp_path / name).read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>\n") and page.rstrip().endswith("</html>")
    assert outcome.run.out == ""  # the page goes to the file, not to stdout
    if any(w.startswith("--sweep-") for w in example.argv):
        assert 'id="sweep"' in page


def test_the_sweep_options_examples_are_ranges():
    """The example of each --sweep-... option's help is a sweep range of that parameter (the
    report with the load factor's example runs in docs/report.md)."""
    from flightmech_cli.commands.report import SWEEP_EXAMPLES

    from flightmech.sweeps import condition_axis

    r = run_fm("report", "--help")
    shown = re.sub(r"(?<=\w-) (?=\w)", "", " ".join(r.out.split()))  # words broken at a hyphen
    for name, example in SWEEP_EXAMPLES.items():
        option = f"--sweep-{name.replace('_', '-')}"
        assert f"{option} {example}" in shown
        axis = condition_axis(name, example)
        assert axis.size > 1
