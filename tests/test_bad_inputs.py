"""The bad-input corpus: every file gives its exact located messages and exit status 2.

``tests/bad_inputs/expected.yaml`` holds, for each file of ``tests/bad_inputs/``, the exact stderr
of ``fm check FILE`` (run in that folder) and the exit status (issue 7 "Bad-input corpus", issue 2
§3 "Validation"). Cases that cannot be committed as files (over the size limit, unreadable, a
directory, a missing path, too many nodes) are generated here.

The 1 s bound on each answer (issue 7) is a speed target: it is measured by
``benchmarks/bad_inputs.py`` (a fresh process per run, the median of a few), not by timed tests.
"""

from __future__ import annotations

import os
import re
import tracemalloc
from pathlib import Path

import pytest
import yaml

from flightmech.errors import InputError
from flightmech.loader import MAX_BYTES, MAX_DEPTH, MAX_NODES, load_aircraft

from .conftest import AIRBUS, run_fm

BAD = Path(__file__).resolve().parent / "bad_inputs"
EXPECTED: dict = yaml.safe_load((BAD / "expected.yaml").read_text(encoding="utf-8"))
CORPUS = sorted(k for k in EXPECTED if not k.startswith("conditions/"))
CONDITIONS = sorted(k for k in EXPECTED if k.startswith("conditions/"))

LINE_FORMAT = re.compile(
    r"^(?P<file>[^:]+):(?P<line>[1-9]\d*):(?P<col>[1-9]\d*): (?P<warning>warning: )?"
    r"(?:(?P<path>[A-Za-z_][\w.\[\]]*): )?(?P<message>.+ \(expected .+\))$"
)
"""FILE:LINE:COL: [warning: ][field.path: ]what is wrong (expected ..., got ...)."""


def _peak_memory(*args: str) -> int:
    """Peak Python memory of one run [bytes] (a separate run: tracing slows it down)."""
    tracemalloc.start()
    try:
        run_fm(*args)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_corpus_is_complete():
    """At least 40 files (issue 7), each with its expected output, and no stale entry."""
    files = sorted(p.name for p in BAD.glob("*.yaml") if p.name != "expected.yaml")
    assert files == CORPUS
    conditions = sorted(f"conditions/{p.name}" for p in (BAD / "conditions").glob("*.yaml"))
    assert conditions == CONDITIONS
    bad = [f for f in CORPUS if EXPECTED[f]["exit"] == 2]
    assert len(bad) >= 40
    assert all(EXPECTED[f]["exit"] in (0, 2) for f in CORPUS)


@pytest.mark.parametrize("name", CORPUS)
def test_bad_input_exact_messages(name, monkeypatch):
    monkeypatch.chdir(BAD)
    r = run_fm("check", name)
    want = EXPECTED[name]
    assert r.err.splitlines() == want["stderr"]
    assert r.code == want["exit"]
    assert "Traceback" not in r.err and "internal error" not in r.err
    if want["exit"] == 2:
        assert r.out == ""  # nothing on stdout for an invalid file
    else:
        assert "fm check" in r.out  # warnings only: the model is still printed


@pytest.mark.parametrize("name", CORPUS)
def test_every_line_located_in_the_format_and_sorted(name):
    """Each problem carries FILE:LINE:COL and '(expected ...)'; problems in file order."""
    positions = []
    for line in EXPECTED[name]["stderr"]:
        m = LINE_FORMAT.match(line)
        assert m, line
        assert m["file"] == name
        assert (m["warning"] is not None) == (EXPECTED[name]["exit"] == 0)
        positions.append((int(m["line"]), int(m["col"])))
    assert positions == sorted(positions)
    assert len(set(EXPECTED[name]["stderr"])) == len(EXPECTED[name]["stderr"])  # no repeats


@pytest.mark.parametrize("name", CONDITIONS)
def test_bad_condition_files(name, monkeypatch):
    monkeypatch.chdir(BAD)
    r = run_fm("derivatives", "airbus.yaml", "--condition", name)
    assert r.err.splitlines() == EXPECTED[name]["stderr"]
    assert r.code == EXPECTED[name]["exit"] == 2
    for line in r.err.splitlines():
        assert LINE_FORMAT.match(line), line


def test_all_problems_of_a_file_at_once():
    """several_problems.yaml: five problems in four sections, one run, in file order."""
    lines = EXPECTED["several_problems.yaml"]["stderr"]
    assert len(lines) == 5
    sections = {LINE_FORMAT.match(x)["path"].split(".")[0] for x in lines}
    assert sections == {"geometry", "mass", "aerodynamics", "condition"}


def test_one_report_per_cause():
    """A typo is reported as an unknown key, not also as the missing key it was meant to be;
    an invalid value is not also reported missing."""
    for name in ("case_CL_for_Cl.yaml", "unknown_top_key.yaml", "wrong_dimension_area.yaml"):
        (line,) = EXPECTED[name]["stderr"]
        assert "missing" not in line


def test_duplicate_key_names_both_lines():
    (line,) = EXPECTED["duplicate_key.yaml"]["stderr"]
    text = (BAD / "duplicate_key.yaml").read_text().splitlines()
    m = re.search(r"at line (\d+) and line (\d+)", line)
    first, second = int(m[1]), int(m[2])
    assert text[first - 1].strip().startswith("Iy:") and text[second - 1].strip().startswith("Iy:")
    assert line.startswith(f"duplicate_key.yaml:{second}:3: mass.Iy: ")


def test_missing_key_located_at_its_section():
    (line,) = EXPECTED["missing_key.yaml"]["stderr"]
    text = (BAD / "missing_key.yaml").read_text().splitlines()
    lineno = int(line.split(":")[1])
    assert text[lineno - 1] == "aerodynamics:"


def test_several_files_one_bad(monkeypatch):
    """fm check GOOD BAD GOOD: the bad file's problems on stderr, the others' models on stdout."""
    monkeypatch.chdir(BAD)
    r = run_fm("check", str(AIRBUS), "nan.yaml", "mirage.yaml")
    assert r.code == 2
    assert r.err.splitlines() == EXPECTED["nan.yaml"]["stderr"]
    assert "fm check: Airbus" in r.out and "fm check: Mirage III" in r.out


def test_other_commands_report_the_same_problems(monkeypatch):
    monkeypatch.chdir(BAD)
    r = run_fm("derivatives", "several_problems.yaml")
    assert r.code == 2
    assert r.err.splitlines() == EXPECTED["several_problems.yaml"]["stderr"]


# ------------------------------------------------------------------------------------------------
# Generated cases
# ------------------------------------------------------------------------------------------------


def test_file_over_the_size_limit(tmp_path):
    big = tmp_path / "big.yaml"
    text = AIRBUS.read_text()
    big.write_text(text + "#" * (MAX_BYTES + 1 - len(text.encode())) + "\n")
    assert big.stat().st_size > MAX_BYTES
    r = run_fm("check", str(big))
    peak = _peak_memory("check", str(big))
    assert r.code == 2
    assert r.err == f"{big}: file too large (expected at most {MAX_BYTES} bytes, got more)\n"
    assert peak < 10 * MAX_BYTES  # read at most MAX_BYTES + 1 bytes


def test_file_just_under_the_size_limit_is_read(tmp_path):
    ok = tmp_path / "padded.yaml"
    text = AIRBUS.read_text()
    ok.write_text(text + "#" * (MAX_BYTES - 1 - len(text.encode())) + "\n")
    assert ok.stat().st_size == MAX_BYTES
    r = run_fm("check", str(ok), "--format", "csv")
    assert r.code == 0, r.err


def test_too_many_nodes(tmp_path):
    f = tmp_path / "nodes.yaml"
    f.write_text("name: x\nlist: [" + ", ".join(["1"] * (MAX_NODES + 10)) + "]\n")
    r = run_fm("check", str(f))
    assert r.code == 2
    assert re.fullmatch(
        rf"{re.escape(str(f))}:2:\d+: too many YAML nodes \(expected at most {MAX_NODES}, "
        r"got more\)\n",
        r.err,
    )


@pytest.mark.parametrize("kind", ["flow", "block"])
def test_deep_nesting_bounded_memory(tmp_path, kind):
    """Half a megabyte of brackets or of indented keys: refused at depth MAX_DEPTH."""
    f = tmp_path / "deep.yaml"
    if kind == "flow":
        f.write_text("a: " + "[" * 500_000 + "\n")
    else:
        f.write_text("".join(" " * i + "a:\n" for i in range(900)))
    r = run_fm("check", str(f))
    peak = _peak_memory("check", str(f))
    assert r.code == 2
    assert f"nesting too deep (expected at most {MAX_DEPTH} levels, got more)" in r.err
    assert peak < 50_000_000


def test_alias_bomb_bounded_memory(monkeypatch):
    monkeypatch.chdir(BAD)
    r = run_fm("check", "alias_bomb.yaml")
    peak = _peak_memory("check", "alias_bomb.yaml")
    assert r.code == 2 and "YAML alias refused" in r.err
    assert peak < 20_000_000  # 9^9 strings expanded would need gigabytes


def test_directory(tmp_path):
    r = run_fm("check", str(tmp_path))
    assert r.code == 2
    assert r.err == f"{tmp_path}: is a directory (expected a YAML file, got a directory)\n"


def test_missing_path(tmp_path):
    missing = tmp_path / "nowhere" / "plane.yaml"
    r = run_fm("check", str(missing))
    assert r.code == 2
    assert r.err == f"{missing}: no such file (expected an existing YAML file)\n"


def test_missing_bare_name_not_bundled(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = run_fm("check", "concorde.yaml")
    assert r.code == 2
    assert r.err == "concorde.yaml: no such file (expected an existing YAML file)\n"


def test_unreadable_path(tmp_path):
    f = tmp_path / "secret.yaml"
    f.write_text(AIRBUS.read_text())
    f.chmod(0)
    try:
        if os.access(f, os.R_OK):
            pytest.skip("this user (root in CI) can read a chmod 000 file: no unreadable case")
        r = run_fm("check", str(f))
        assert r.code == 2
        assert r.err == f"{f}: cannot read the file (permission denied)\n"
    finally:
        f.chmod(0o644)


def test_library_raises_input_error_with_all_problems():
    """The same problems reach a library caller as one InputError (a ValueError)."""
    with pytest.raises(InputError) as info:
        load_aircraft(BAD / "several_problems.yaml")
    assert isinstance(info.value, ValueError)
    assert len(info.value.problems) == 5
    assert [p.path for p in info.value.problems] == [
        "geometry.S",
        "mass.m",
        "aerodynamics.cl_beta",
        "aerodynamics.Cn_r",
        "condition.altitude",
    ]
