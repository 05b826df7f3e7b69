"""Every example of docs/edge-cases.md runs and prints what the page shows.

The page's examples are ``console`` blocks: a ``$ fm ARGS`` line, the lines it prints (each must
appear in the output, stdout and stderr together, whitespace aside; ``…`` stands for what is left
out, so a line ``a … b`` needs ``a`` and then ``b``) and ``[exit status N]``. They run in
``tests/edge_cases/``, as the page says. An ``fm`` command with a file written inline in the prose
must be one of the blocks' commands, so that no example goes unchecked.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

import pytest

from .conftest import ROOT, run_fm

DOC = ROOT / "docs" / "edge-cases.md"
TEXT = DOC.read_text(encoding="utf-8")
EDGE = Path(__file__).resolve().parent / "edge_cases"
BLOCK = re.compile(r"```console\n(.*?)```", re.S)
EXIT = re.compile(r"^\[exit status (\d)\]$")


@dataclass(frozen=True)
class Example:
    """One ``$ fm ...`` of the page: its arguments, the lines it must print, its exit status."""

    args: tuple[str, ...]
    lines: tuple[str, ...]
    code: int

    @property
    def command(self) -> str:
        return "fm " + shlex.join(self.args)


def _examples(text: str) -> list[Example]:
    out: list[Example] = []
    for block in BLOCK.findall(text):
        args, lines = None, []
        for line in block.splitlines():
            if line.startswith("$ "):
                assert args is None, f"no exit status after {args}"
                words = shlex.split(line[2:])
                assert words[0] == "fm", line
                args, lines = tuple(words[1:]), []
            elif m := EXIT.match(line):
                assert args is not None, line
                out.append(Example(args, tuple(lines), int(m[1])))
                args = None
            else:
                assert args is not None, f"output before a command: {line!r}"
                lines.append(line)
        assert args is None, f"no exit status after {args}"
    return out


EXAMPLES = _examples(TEXT)


def _squeeze(text: str) -> str:
    return " ".join(text.split())


def _printed(line: str, output: str) -> bool:
    """``line`` (its pieces between ``…``, in order, whitespace aside) is in ``output``."""
    at = 0
    for piece in (_squeeze(p) for p in line.split("…")):
        if not piece:
            continue
        at = output.find(piece, at)
        if at < 0:
            return False
        at += len(piece)
    return True


def test_the_page_has_examples_of_every_command():
    assert len(EXAMPLES) >= 50
    commands = {e.args[0] for e in EXAMPLES}
    assert commands == {"derivatives", "modes", "tf", "response", "turn", "sweep"}
    assert {e.code for e in EXAMPLES} == {0, 1, 2}
    assert all(e.lines or e.code == 0 for e in EXAMPLES)  # a failure shows its message


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda e: e.command)
def test_example(example, monkeypatch):
    monkeypatch.chdir(EDGE)
    monkeypatch.setenv("COLUMNS", "100")
    r = run_fm(*example.args)
    assert r.code == example.code, (example.command, r.err)
    assert "Traceback" not in r.err and "internal error" not in r.err
    printed = _squeeze(r.err + "\n" + r.out)
    for line in example.lines:
        assert _printed(line, printed), (example.command, line)


def test_inline_commands_are_examples():
    """An ``fm ... FILE.yaml ...`` written in the prose is run as one of the blocks."""
    prose = BLOCK.sub("", TEXT)
    inline = re.findall(r"`(fm [a-z]+ [^`]*\.yaml[^`]*)`", prose)
    shown = {e.command for e in EXAMPLES}
    for command in inline:
        assert "fm " + shlex.join(shlex.split(command)[1:]) in shown, command


def test_the_markers_are_what_the_page_says():
    """The page's CSV example: the neutral spiral's times are inf, its zeta an empty cell."""
    (csv_example,) = [e for e in EXAMPLES if e.args[-2:] == ("-f", "csv")]
    head = csv_example.lines[0].split(",")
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
