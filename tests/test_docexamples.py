"""tests/docexamples.py, the one helper that runs and checks the examples of the README, docs/
and the help texts, tested on its own:

* its rules on made-up output: the tolerance of a printed number (1e-9 relative, or half a unit
  of the last digit shown), residuals against their bound only, ellipses, CSV cell by cell, JSON
  by member, doctest output;
* every example of every page survives a perturbation of every number it prints by ±1e-12
  relative (what another CPU's or BLAS's round-off does to them), and is refused when a number
  it shows is off (by 1e-6 relative, or beyond the digits shown) or a word it shows is changed;
* every page with examples is one the doc tests run.
"""

from __future__ import annotations

import doctest
import re

import pytest

from . import docexamples as D
from .conftest import ROOT, Run

# ------------------------------------------------------------------------------------------------
# The rules, on made-up output
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("shown", "printed", "agree"),
    [
        ("2054.2266888142367", "2054.2266888142276", True),  # the last digits: round-off
        ("2054.2266888142367", "2054.2287430409255", False),  # 1e-6 relative
        ("0.5196", "0.51964", True),  # shown to 4 decimals: ±5e-5
        ("0.5196", "0.51966", False),
        ("0.5196", "0.5196", True),
        ("-1.1532", "-1.15324999", True),
        ("1.9e-14", "1.9000000000000019e-14", True),
        ("6.9315e+07", "69315400.0", True),  # ±5e+02
        ("6.9315e+07", "69316000.0", False),
        ("1e-06", "1e-06", True),  # no decimal point: exact
        ("1e-06", "1.4e-06", False),
        ("2", "2", True),  # a count, a Level, an exit status
        ("2", "3", False),
        ("1", "1.4", False),  # the renderer drops trailing zeros: 1 is 1.0000
        ("-69.184", "-69.185", False),  # one unit of the last digit shown
        ("1", "1.000000000001", True),  # 1e-9 relative
        ("9144", "9144.0", True),
        ("0", "9.2371e-14", False),  # round-off is not zero: not special-cased
        ("−0.5", "-0.5", True),
    ],
)
def test_numbers_agree_to_the_digits_shown(shown, printed, agree):
    assert D.numbers_agree(shown, printed) is agree


def test_what_is_a_number():
    text = "R6 CR-2144 MIL-F-8785C 3.3.1.1 0.1.0 s^4 -0.42448 ± 2.586i 1e-06 (s + 0.025084)(s"
    numbers = [t.text for t in D.line_tokens(text) if t.kind == "number"]
    assert numbers == ["4", "-0.42448", "2.586", "1e-06", "0.025084"]


@pytest.mark.parametrize(
    ("shown", "printed", "agree"),
    [
        # no bound stated: below RESIDUAL_BOUND, whatever the value
        ("agree to 2.8e-16 (numerators) and 1.7e-16 (denominator), relative to",
         "agree to 9.9e-15 (numerators) and 1.0e-15 (denominator), relative to", True),
        ("agree to 2.8e-16 (numerators) and 1.7e-16 (denominator), relative to",
         "agree to 2.8e-16 (numerators) and 2.0e-06 (denominator), relative to", False),
        # the bound stated by the line, itself a figure
        ("max deviation 2.1e-09 relative (tolerance 1e-06)",
         "max deviation 1.6e-09 relative (tolerance 1e-06)", True),
        ("max deviation 2.1e-09 relative (tolerance 1e-06)",
         "max deviation 3.0e-06 relative (tolerance 1e-06)", False),
        ("max deviation 2.1e-09 relative (tolerance 1e-06)",
         "max deviation 2.1e-09 relative (tolerance 1e-05)", False),
        # a failed solve: the residual above its bound, printed or shown
        ("stopped at a residual of 1.0e+00 of its equation's size (expected ≤ 1e-10)",
         "stopped at a residual of 9.8e-01 of its equation's size (expected ≤ 1e-10)", True),
        ("stopped at a residual of 1.0e+00 of its equation's size (expected ≤ 1e-10)",
         "stopped at a residual of 1.0e-11 of its equation's size (expected ≤ 1e-10)", False),
        # the residual clause ends at a ";": the figures after it are figures
        ("deviation 1e-15; V 242.54 m/s", "deviation 3e-15; V 242.54 m/s", True),
        ("deviation 1e-15; V 242.54 m/s", "deviation 3e-15; V 242.57 m/s", False),
    ],
)  # fmt: skip
def test_residuals_are_checked_against_their_bound_only(shown, printed, agree):
    assert D.text_agrees(shown, printed) is agree
    assert (D.console_problems(["tf", "x.yaml"], [shown], Run(0, printed, "")) == []) is agree


OUTPUT = """fm modes: Mirage III
  condition: V 242.54 m/s, alpha_e 3.838 deg, theta_e 3.838 deg, q_e 0 rad/s, n 1
  check: closed forms and Cramer's rule agree to 2.8e-16 (numerators) and 1.0e-15 (denominator),
    relative to the largest coefficient
  spiral                    -0.025084         1      0.025084   stable
  roll subsidence             -1.4554         1        1.4554   stable
"""


@pytest.mark.parametrize(
    ("shown", "found"),
    [
        (["  spiral   -0.025084   1   0.025084   stable"], True),  # the renderer's spacing
        (["spiral -0.025084 1 0.025084 stable", "roll subsidence -1.4554 1 1.4554 stable"], True),
        (["roll subsidence -1.4554 1 1.4554 stable", "spiral -0.025084"], False),  # the order
        (["...", "roll subsidence", "..."], True),  # left-out lines
        (["spiral … stable"], True),  # left-out text
        (["spiral … unstable"], False),
        (["condition: V 242.54 m/s, alpha_e …"], True),
        (["alpha_e 3.838 deg, theta_e"], True),  # part of a line
        (["lpha_e 3.838 deg, theta_"], True),  # its first and last words cut
        (["alpha_e 3.83 deg"], False),  # a number is not cut
        (["(denominator), relative to the largest coefficient"], True),  # across a wrap
        (["roll subsidence -1.4554 1 1.4554 stable extra"], False),
        (["spiral -0.025084 1 0.025084 stabl"], True),
        (["spiral -0.025084 2 0.025084 stable"], False),
    ],
)
def test_console_lines_are_found_in_order(shown, found):
    assert (D.console_problems(["modes", "m.yaml"], shown, Run(0, OUTPUT, "")) == []) is found


def test_a_shown_line_is_looked_for_on_stderr_too():
    run = Run(0, "table\n", "warning: lift: CL_e = 2.745, outside the range\n")
    assert D.console_problems(["modes"], ["table", "warning: lift: CL_e = 2.745 …"], run) == []
    assert D.console_problems(["modes"], ["warning: lift: CL_e = 2.746 …"], run)


def test_a_shown_line_lies_within_a_few_printed_lines():
    far = "a 1\n" + "filler\n" * D.WINDOW + "b 2\n"
    assert D.console_problems(["x"], ["a 1 … b 2"], Run(0, far, ""))
    near = "a 1\nfiller\nb 2\n"
    assert D.console_problems(["x"], ["a 1 … b 2"], Run(0, near, "")) == []


CSV = """mode,form,stability,load_factor,root_re_1_s,check_error,tolerance,phi_beta
spiral,real,neutral,1.0,-1.2e-17,3.1e-16,1e-08,251.27802586205485
roll,real,stable,1.0,-1.5253,,1e-08,131.88
"""


@pytest.mark.parametrize(
    ("shown", "found"),
    [
        ("spiral,real,neutral,1.0,-1.2e-17,3.1e-16,1e-08,251.27802586205443", True),
        ("spiral,real,neutral,…,251.27802586205485", True),
        ("spiral,real,neutral,...", True),
        ("mode,form,...", True),
        ("spiral,real,neutral,…,251.2782", False),  # 1e-6 relative
        ("spiral,real,stable,...", False),
        ("spiral,real,neutral,1.0,-1.2e-17,9e-12,1e-08,251.27802586205485", True),  # a residual
        ("spiral,real,neutral,1.0,-1.2e-17,2e-08,1e-08,251.27802586205485", False),  # its bound
        ("roll,real,stable,1.0,-1.5253,,1e-08,131.88", True),
        ("roll,real,stable,1.0,-1.5253,0,1e-08,131.88", False),  # an empty cell is not 0
        ("real,stable,…", False),  # a row from its first cell
    ],
)
def test_csv_rows_cell_by_cell(shown, found):
    run = Run(0, CSV, "")
    assert (D.console_problems(["modes", "-f", "csv"], [shown], run) == []) is found


JSON = """{"title": "fm modes", "modes": {"spiral": {"form": "real", "t_half_s": null,
 "phi_beta": 251.27802586205485}, "roll": {"form": "real", "phi_beta": 131.88}},
 "check": {"deviation": 2.1e-09, "tolerance": 1e-06, "agrees": true}}"""


@pytest.mark.parametrize(
    ("shown", "found"),
    [
        (['"spiral": {', '"form": "real",', '"phi_beta": 251.27802586205443'], True),
        (['"spiral": {', "…", '"phi_beta": 251.27802586205485', "},", '"roll": {'], True),
        (['"roll": {', '"phi_beta": 251.27802586205485'], False),  # the spiral's, not the roll's
        (['"t_half_s": null,'], True),
        (['"t_half_s": 0,'], False),
        (['"form": "pair"'], False),
        (['"deviation": 3.7e-14,', '"tolerance": 1e-06,'], True),  # a residual: its bound
        (['"deviation": 3.7e-06,'], False),
        (['"agrees": true'], True),
    ],
)
def test_json_by_member_in_document_order(shown, found):
    run = Run(0, JSON, "")
    assert (D.console_problems(["modes", "-f", "json"], shown, run) == []) is found


def test_json_that_does_not_parse_is_refused():
    assert D.console_problems(["modes", "-f", "json"], ['"a": 1'], Run(0, '{"a": 1', ""))


def test_the_doctest_checker_compares_numbers_by_their_digits():
    checker = D.NumberChecker()
    assert checker.check_output("[0.0, -85.61, -69.184]\n", "[0.0, -85.61, -69.18400000002]\n", 0)
    assert not checker.check_output("[0.0, -85.61, -69.184]\n", "[0.0, -85.61, -69.185]\n", 0)
    assert not checker.check_output("('nearly_cancel', 0.9711)\n", "('no_cancel', 0.9711)\n", 0)
    assert checker.check_output("(0.017822, 38.892, None)\n", "(0.017822,  38.892, None)\n", 0)
    assert not checker.check_output("(0.017822, 38.892)\n", "(0.017822, 38.892, None)\n", 0)


def test_a_doctest_of_a_residual_is_not_pinned():
    session = ">>> r.deviation\n1.7e-16\n>>> r.peak\n6.4813\n"
    test = doctest.DocTestParser().get_doctest(session, {}, "s", "s", 0)

    class R:  # what another machine computes
        deviation, peak = 2.8e-16, 6.48130000001

    runner = D.NumberRunner()
    test.globs["r"] = R
    assert runner.run(test, clear_globs=False).failed == 0
    R.deviation = 2e-6  # above the bound
    assert runner.run(test, clear_globs=False).failed == 1
    R.deviation, R.peak = 2.8e-16, 6.4816
    assert runner.run(test, clear_globs=False).failed == 1


def test_perturb_moves_every_written_number():
    """Each number written with a decimal point or an exponent is moved by 1e-12 relative (to
    the double's rounding, 1e-15); integers and words stay."""
    text = "spiral -0.025084 (tolerance 1e-06), point 3, 251.27802586205485, 0.0, R6"
    moved = D.perturb(text, 1e-12)
    numbers = [[t.text for t in D.line_tokens(x) if t.kind == "number"] for x in (text, moved)]
    assert len(numbers[0]) == len(numbers[1]) == 5
    for a, b in zip(*numbers, strict=True):
        x, y = D.number_value(a), D.number_value(b)
        if re.search("[.e]", a) and x != 0:
            assert abs(y / x - 1 - 1e-12) < 1e-15, (a, b)
        else:
            assert a == b
    assert [t.text for t in D.line_tokens(moved) if t.kind == "word"] == [
        t.text for t in D.line_tokens(text) if t.kind == "word"
    ]


def test_the_parsers_find_every_kind_of_example():
    page = """Prose with `fm tf mirage.yaml` inline.

```console
$ fm modes mirage.yaml
...
  spiral   -0.025084
$ fm check bad.yaml
bad.yaml:1:1: name: missing
[exit 2]
$ fm report mirage.yaml > r.html
```

```python
>>> 1 + 1
2
```

```python
print(round(0.1 + 0.2, 3))
```

prints

```text
0.3
```

```sh
fm modes nt33a.yaml --plot x.png
fm modes FILE [--load-factor N]
```

| case | command | roots |
|---|---|---|
| R6 | `fm modes mirage.yaml --detail` | -0.025084, -1.4554 |
| any | `fm modes FILE` | — |
"""
    found = D.parse("page.md", page)
    assert [(e.kind, e.line) for e in found] == [
        ("console", 4), ("console", 7), ("console", 10), ("doctest", 14), ("script", 19),
        ("command", 29), ("table", 35),
    ]  # fmt: skip
    modes, check, report, session, script, plot, table = found
    assert modes.shown == ("...", "  spiral   -0.025084") and modes.code == 0
    assert check.code == 2 and check.argv == ["check", "bad.yaml"]
    assert report.redirect == "r.html" and report.written == ["r.html"]
    assert script.shown == ("0.3",) and plot.written == ["x.png"]
    assert table.shown == ("-0.025084, -1.4554",)


# ------------------------------------------------------------------------------------------------
# Every example of every page
# ------------------------------------------------------------------------------------------------

CHECKED = [e for e in D.all_examples() if D.shows_numbers(e)]
"""The examples whose output the page shows with numbers."""


def test_every_page_with_examples_is_run_by_the_doc_tests():
    pages = ["README.md", *sorted(f"docs/{p.name}" for p in (ROOT / "docs").glob("*.md"))]
    with_examples = [p for p in pages if D.examples(p)]
    assert set(with_examples) == set(D.DOCUMENTS)
    assert len(D.all_examples()) >= 150 and len(CHECKED) >= 100


def test_every_text_block_is_what_a_python_block_prints():
    """A ```text fence of a page is the output of the Python fence before it, so that it is
    compared; output shown anywhere else is a console example's."""
    for page in D.DOCUMENTS:
        blocks = D.fences((ROOT / page).read_text(encoding="utf-8"))
        for before, block in zip([None, *blocks], blocks, strict=False):
            if block.language == "text":
                assert before is not None and before.language == "python", (page, block.line)


def _numbers_off(shown_number: str):
    """Every printed number that agrees with ``shown_number`` moved off: by 1e-6 relative, or
    by three half units of the last digits shown when those are fewer (1 for a zero)."""
    s = D.number_value(shown_number)

    def transform(text: str) -> str:
        def move(m: re.Match) -> str:
            t = m.group()
            if not D.numbers_agree(shown_number, t):
                return t
            digits = D.half_unit(shown_number) + D.half_unit(t)
            return repr(D.number_value(t) + (max(1e-6 * abs(s), 3 * digits) or 1.0))

        return D.NUMBER.sub(move, text)

    return transform


def _word_changed(word: str):
    return lambda text: text.replace(word, f"{word[0]}#{word[1:]}")


def _probes(example: D.Example) -> list[tuple[str, object]]:
    """For each shown line: its first figure (not a residual) off, and its first word changed."""
    out = []
    for line in D.shown_texts(example):
        toks = D.line_tokens(line, ellipsis=True)
        figure = next((t for t in toks if t.kind == "number" and not t.residual), None)
        if figure is not None:
            out.append((f"{figure.text} off, in {line!r}", _numbers_off(figure.text)))
        word = next((m[0] for t in toks if (m := re.search("[A-Za-z]{3,}", t.text))), None)
        if word is not None:
            out.append((f"{word!r} changed, in {line!r}", _word_changed(word)))
    return out


@pytest.mark.parametrize("example", CHECKED, ids=str)
def test_the_example_survives_round_off_and_not_a_discrepancy(example, tmp_path):
    outcome = D.run(example, tmp_path)
    assert D.problems(example, outcome) == []
    for sign in (1, -1):
        perturbed = D.problems(example, outcome, lambda t, s=sign: D.perturb(t, s * 1e-12))
        assert perturbed == [], sign
    probes = _probes(example)
    assert probes
    for what, transform in probes:
        assert D.problems(example, outcome, transform), f"accepted with {what}"
