"""The examples of docs/transfer.md are run: the Python session (doctest, every printed value
compared) and every ``$ fm ...`` line of a ``console`` block (exit status 0, every number shown
in the sample output present in the real output)."""

from __future__ import annotations

import doctest
import re
import shlex

import pytest

from .conftest import ROOT, run_fm

DOC = ROOT / "docs" / "transfer.md"
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+\.\d+(?:e[-+]?\d+)?(?![\w.])")


def _console_examples() -> list[tuple[str, str]]:
    text = DOC.read_text(encoding="utf-8")
    out = []
    for block in re.findall(r"```console\n(.*?)```", text, flags=re.S):
        lines = block.splitlines()
        cmds = [i for i, line in enumerate(lines) if line.startswith("$ ")]
        for k, i in enumerate(cmds):
            end = cmds[k + 1] if k + 1 < len(cmds) else len(lines)
            out.append((lines[i][2:], "\n".join(lines[i + 1 : end])))
    return out


def test_python_session(monkeypatch):
    monkeypatch.chdir(ROOT)
    text = DOC.read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks and all(">>>" in b for b in blocks)
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    for n, block in enumerate(blocks):
        test = parser.get_doctest(block, {}, f"docs/transfer.md[{n}]", str(DOC), 0)
        runner.run(test)
    assert runner.failures == 0 and runner.tries >= 10


EXAMPLES = _console_examples()


def test_console_examples_exist():
    assert len(EXAMPLES) >= 2


@pytest.mark.parametrize("cmd,shown", EXAMPLES, ids=[c[:50] for c, _ in EXAMPLES])
def test_console_example(cmd, shown, monkeypatch):
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("COLUMNS", "100")
    r = run_fm(*shlex.split(cmd)[1:])
    assert r.code == 0, r.err
    for line in shown.splitlines():
        if "," in line and not line.startswith(" "):  # a CSV line: its cells, in order
            cells = [c for c in line.split(",") if c != "..."]
            assert any(
                row.split(",")[: len(cells)] == cells or row.startswith(line.rstrip(".,"))
                for row in r.out.splitlines()
            ), line
    for number in NUMBER.findall(shown):
        assert number in r.out, f"docs/transfer.md shows {number} but `{cmd}` printed:\n{r.out}"
