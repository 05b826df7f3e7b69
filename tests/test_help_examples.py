"""The ``Examples:`` of every command's help text are run (tests/docexamples.py), each in a
fresh folder (a bare aircraft name is the bundled file; a written file must not be empty), and
each is printed by ``fm COMMAND --help`` as it stands in the command's docstring. (Those of
``fm report`` run in tests/test_report_docs.py, which also reads the page they write.)"""

from __future__ import annotations

import pytest

from . import docexamples as D

EXAMPLES = [e for e in D.examples(D.HELP) if e.argv[0] != "report"]


def test_the_help_texts_have_examples():
    commands = {e.argv[0] for e in D.examples(D.HELP)}
    assert {"sweep", "report"} <= commands and len(EXAMPLES) >= 5


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_help_example(example, tmp_path):
    D.check_in_the_help(example)
    D.verify(example, tmp_path)
