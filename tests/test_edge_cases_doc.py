"""Every example of docs/edge-cases.md runs and prints what the page shows.

The page's examples are ``console`` blocks: a ``$ fm ARGS`` line, the lines it prints and
``[exit status N]``, run in ``tests/edge_cases/`` as the page says, and compared with the output
number by number (tests/docexamples.py: whitespace aside, ``…`` for what is left out, stdout and
stderr each in its order). An ``fm`` command with a file written inline in the prose must be one
of the blocks' commands, so that no example goes unchecked.
"""

from __future__ import annotations

import re
import shlex

import pytest

from . import docexamples as D
from .conftest import ROOT, run_fm

DOC = "docs/edge-cases.md"
TEXT = (ROOT / DOC).read_text(encoding="utf-8")
EDGE = ROOT / D.DOCUMENTS[DOC].folder
EXAMPLES = D.examples(DOC)


def _squeeze(text: str) -> str:
    return " ".join(text.split())


def test_the_page_has_examples_of_every_command():
    assert len(EXAMPLES) >= 50 and all(e.kind == "console" for e in EXAMPLES)
    assert {e.argv[0] for e in EXAMPLES} == {
        "derivatives",
        "modes",
        "tf",
        "response",
        "turn",
        "sweep",
    }
    assert {e.code for e in EXAMPLES} == {0, 1, 2}
    for e in EXAMPLES:  # each states its exit status, last; a failure shows its message
        assert D.EXIT.match(e.shown[-1]), e
        assert sum(bool(D.EXIT.match(x)) for x in e.shown) == 1, e
        assert D.shows_output(e) or e.code == 0, e


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_example(example):
    outcome = D.verify(example)
    assert "internal error" not in outcome.run.err


def test_inline_commands_are_examples():
    """An ``fm ...`` written in the prose with a file is run as one of the blocks; one without
    names a command the blocks run."""
    prose = TEXT
    for f in reversed(D.fences(TEXT)):
        prose = prose[: f.start] + prose[f.end :]
    inline = [shlex.split(c) for c in re.findall(r"`(fm [a-z][^`]*)`", prose)]
    shown = {shlex.join(e.words) for e in EXAMPLES}
    assert len(inline) >= 10
    for words in inline:
        if any(w.endswith(".yaml") for w in words):
            assert shlex.join(words) in shown, words
        assert words[1] in {e.argv[0] for e in EXAMPLES}, words


def test_the_markers_are_what_the_page_says():
    """The page's CSV example: the neutral spiral's times are inf, its zeta an empty cell."""
    (csv_example,) = [e for e in EXAMPLES if e.argv[-2:] == ["-f", "csv"]]
    head = csv_example.shown[0].split(",")
    r = run_fm("modes", str(EDGE / "neutral_spiral.yaml"), "-f", "csv")
    rows = [line.split(",") for line in r.out.splitlines()]
    assert rows[0] == head
    spiral = dict(zip(head, rows[1], strict=True))
    assert spiral["zeta"] == "" and spiral["period_s"] == ""  # not applicable: empty
    assert [spiral[k] for k in ("time_constant_s", "t_half_s", "t_double_s")] == ["inf"] * 3


@pytest.mark.parametrize(
    "name,old,new,message",
    [
        (
            "trim_drag_polar.yaml",
            "  CL_alpha: 0.0333333333333333333 per deg",
            "  CL_alpha: 0 per deg",
            "lift.CL_alpha: zero lift-curve slope (expected CL_alpha != 0, got 0)",
        ),
        (
            "trim_fitted_lift.yaml",
            "  alpha_1g: 2 deg",
            "  alpha_1g: 0 deg",
            "lift.alpha_1g: alpha_1g equals alpha_zero_lift (expected a lift slope, got none)",
        ),
    ],
)
def test_a_lift_without_slope_is_refused_on_loading(tmp_path, name, old, new, message):
    """Singular trims: a lift slope of zero, or alpha_1g = alpha_0, is refused (exit 2)."""
    assert message in _squeeze(TEXT)
    text = (EDGE / name).read_text(encoding="utf-8")
    assert old in text
    f = tmp_path / name
    f.write_text(text.replace(old, new), encoding="utf-8")
    r = run_fm("derivatives", str(f))
    assert r.code == 2
    assert message in r.err
