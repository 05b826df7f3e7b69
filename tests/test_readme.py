"""The README's examples are run: every ``$ fm ...`` line of a ``console`` block.

For each example the exit status must be the one shown (``[exit N]`` after the output, default 0)
and every number printed in the README's sample output must appear in the real output, so the
figures in the README stay true. Commands run from the repository root.
"""

from __future__ import annotations

import re
import shlex

import pytest

from .conftest import ROOT, run_fm

README = ROOT / "README.md"
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+\.\d+(?:e[-+]?\d+)?(?![\w.])")


def _examples():
    text = README.read_text(encoding="utf-8")
    out = []
    for block in re.findall(r"```console\n(.*?)```", text, flags=re.S):
        cmd, shown = None, []
        for line in block.splitlines() + ["$ "]:
            if line.startswith("$ "):
                if cmd is not None:
                    out.append((cmd, "\n".join(shown)))
                cmd = line[2:].strip() or None
                shown = []
            else:
                shown.append(line)
    return [e for e in out if e[0] and e[0].startswith("fm ")]


EXAMPLES = _examples()


def test_readme_has_examples():
    assert len(EXAMPLES) >= 5


@pytest.mark.parametrize("cmd,shown", EXAMPLES, ids=[e[0][:60] for e in EXAMPLES])
def test_readme_example(cmd, shown, monkeypatch):
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("COLUMNS", "100")
    args = shlex.split(cmd)[1:]
    redirect = None
    if ">" in args:
        i = args.index(">")
        redirect, args = args[i + 1], args[:i]
    m = re.search(r"\[exit (\d+)\]", shown)
    expected = int(m.group(1)) if m else 0
    r = run_fm(*args)
    assert r.code == expected, r.err
    if redirect:
        return
    actual = r.out + r.err
    for number in NUMBER.findall(shown):
        assert number in actual, f"README shows {number} but `{cmd}` printed:\n{actual}"
