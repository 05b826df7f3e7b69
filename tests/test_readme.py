"""The README's examples are run and what they print is compared with what the README shows,
number by number (tests/docexamples.py): every ``$ fm ...`` of its console blocks (exit status,
the lines shown) and its Python block. Commands run from the repository root."""

from __future__ import annotations

import pytest

from . import docexamples as D

EXAMPLES = D.examples("README.md")


def test_the_readme_has_examples():
    kinds = [e.kind for e in EXAMPLES]
    assert kinds.count("console") >= 14 and kinds.count("script") == 1
    assert sum(D.shows_output(e) for e in EXAMPLES) >= 10


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_readme_example(example, tmp_path):
    D.verify(example, tmp_path)
