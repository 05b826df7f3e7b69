"""The examples of docs/transfer.md are run and compared with the page number by number
(tests/docexamples.py): its Python sessions (doctest) and every ``$ fm ...`` of its console
blocks."""

from __future__ import annotations

import pytest

from . import docexamples as D

EXAMPLES = D.examples("docs/transfer.md")


def test_the_page_has_examples():
    kinds = [e.kind for e in EXAMPLES]
    assert kinds.count("doctest") == 3 and kinds.count("console") >= 7


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_example(example, tmp_path):
    D.verify(example, tmp_path)
