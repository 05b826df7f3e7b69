"""The examples of docs/modes.md are run: its ``$ fm ...`` console lines (every number shown must
be printed), its Python session (doctest) and the commands of its reference-figures table (the
polynomial and roots shown must be printed)."""

from __future__ import annotations

import doctest
import re
import shlex

import pytest

from .conftest import ROOT, run_fm

DOC = ROOT / "docs" / "modes.md"
TEXT = DOC.read_text(encoding="utf-8")
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+\.\d+(?:e[-+]?\d+)?(?![\w.])")


def _console():
    out = []
    for block in re.findall(r"```console\n(.*?)```", TEXT, flags=re.S):
        cmd, shown = None, []
        for line in block.splitlines() + ["$ "]:
            if line.startswith("$ "):
                if cmd:
                    out.append((cmd, "\n".join(shown)))
                cmd, shown = line[2:].strip(), []
            else:
                shown.append(line)
    return out


def _table():
    rows = re.findall(r"^\| [^|]+ \| `(fm modes [^`]+)` \| ([^|]+) \| ([^|]+) \|$", TEXT, re.M)
    return [(cmd, poly + " " + roots) for cmd, poly, roots in rows]


CONSOLE = _console()
TABLE = _table()


def test_the_doc_has_examples():
    assert len(CONSOLE) >= 2 and len(TABLE) == 5


CASES = [(c, s, True) for c, s in CONSOLE] + [(c, s, False) for c, s in TABLE]


@pytest.mark.parametrize("cmd,shown,lines", CASES, ids=[c for c, _s, _l in CASES])
def test_modes_doc_command(cmd, shown, lines, monkeypatch):
    """Every number shown is printed; in a console block, every line shown is printed too."""
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("COLUMNS", "100")
    r = run_fm(*shlex.split(cmd)[1:])
    assert r.code == 0, r.err
    numbers = [n.lstrip("+") for n in NUMBER.findall(shown)]
    assert numbers
    for number in numbers:
        assert number in r.out, f"docs/modes.md shows {number} but `{cmd}` printed:\n{r.out}"
    printed = " ".join(r.out.split())  # column spacing is the renderer's
    shown_lines = [" ".join(x.split()) for x in shown.splitlines() if x.strip() not in ("", "...")]
    for line in shown_lines if lines else ():
        assert line in printed, line


def test_modes_doc_python(monkeypatch):
    monkeypatch.chdir(ROOT)
    blocks = re.findall(r"```python\n(.*?)```", TEXT, flags=re.S)
    assert blocks
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(verbose=False)
    for k, block in enumerate(blocks):
        test = parser.get_doctest(block, {}, f"docs/modes.md[{k}]", str(DOC), 0)
        assert test.examples
        result = runner.run(test)
        assert result.failed == 0, f"docs/modes.md python block {k} failed"
