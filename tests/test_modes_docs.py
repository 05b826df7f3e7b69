"""The examples of docs/modes.md are run and compared with the page number by number
(tests/docexamples.py): its console examples, its Python sessions (doctest), the level-chart
commands (each figure written) and the commands of its reference-figures table (the polynomial
and roots of each row printed)."""

from __future__ import annotations

import pytest

from . import docexamples as D

EXAMPLES = D.examples("docs/modes.md")


def test_the_page_has_examples():
    kinds = [e.kind for e in EXAMPLES]
    assert kinds.count("console") >= 4 and kinds.count("doctest") == 3
    assert kinds.count("table") == 5 and kinds.count("command") >= 3
    assert all("--plot" in e.argv for e in EXAMPLES if e.kind == "command")


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_example(example, tmp_path):
    D.verify(example, tmp_path)
