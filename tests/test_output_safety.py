"""Output safety (issue 7): atomic --output, nothing lost on failure, inputs never overwritten,
a closed stdout ends quietly."""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from flightmech_cli import output as out_mod

from .conftest import AIRBUS, MIRAGE, run_fm

FM = [sys.executable, "-m", "flightmech_cli"]
"""The real command in a subprocess (the console script may not be on PATH)."""
OLD = "previous results, must survive\n"


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


def test_output_goes_through_a_temporary_file_in_the_same_folder(tmp_path, monkeypatch):
    target = tmp_path / "d.json"
    renames = []
    real_replace = os.replace

    def spy(src, dst):
        renames.append((Path(src), Path(dst)))
        assert Path(src).read_text().startswith("{")  # complete before the rename
        real_replace(src, dst)

    monkeypatch.setattr(out_mod.os, "replace", spy)
    r = run_fm("derivatives", "mirage.yaml", "-f", "json", "-o", str(target))
    assert r.code == 0, r.err
    ((src, dst),) = renames
    assert src.parent == dst.parent == tmp_path
    assert src.name.startswith(".d.json.") and src.name.endswith(".tmp")
    assert json.loads(target.read_text())["title"].startswith("fm derivatives")
    assert leftovers(tmp_path) == []
    assert r.out == ""


@pytest.mark.parametrize("stage", ["write", "fsync", "replace"])
def test_interrupted_write_leaves_the_existing_file(tmp_path, monkeypatch, stage):
    """Ctrl-C while the output is written: the old file is intact, no temporary file remains."""
    target = tmp_path / "d.csv"
    target.write_text(OLD)

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    if stage == "write":
        real_fdopen = os.fdopen

        class Breaking:
            def __init__(self, fh):
                self.fh = fh

            def __enter__(self):
                return self

            def __exit__(self, *exc):
                self.fh.close()

            def write(self, text):
                self.fh.write(text[: len(text) // 2])
                raise KeyboardInterrupt

        monkeypatch.setattr(out_mod.os, "fdopen", lambda *a, **k: Breaking(real_fdopen(*a, **k)))
    else:
        monkeypatch.setattr(out_mod.os, stage, interrupt)
    r = run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(target))
    assert r.code == 130
    assert target.read_text() == OLD
    assert leftovers(tmp_path) == []


def test_disk_error_is_a_clean_message_and_keeps_the_file(tmp_path, monkeypatch):
    target = tmp_path / "d.csv"
    target.write_text(OLD)

    def full(*args):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(out_mod.os, "fsync", full)
    r = run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(target))
    assert r.code == 2
    assert r.err == f'--output: cannot write "{target}" (No space left on device)\n'
    assert target.read_text() == OLD and leftovers(tmp_path) == []


def test_failed_run_leaves_the_existing_file(tmp_path):
    target = tmp_path / "d.csv"
    target.write_text(OLD)
    bad = tmp_path / "bad.yaml"
    bad.write_text(AIRBUS.read_text().replace("S: 260 m^2", "S: 260 m"))
    for args in (
        ("derivatives", str(bad)),
        ("check", str(AIRBUS), str(bad)),  # one bad file: nothing written
        ("derivatives", "airbus.yaml", "--mach", "-2"),
    ):
        r = run_fm(*args, "-f", "csv", "-o", str(target))
        assert r.code == 2, args
        assert target.read_text() == OLD
    assert leftovers(tmp_path) == []


def test_failed_run_in_a_real_process_leaves_the_existing_file(tmp_path):
    target = tmp_path / "d.csv"
    target.write_text(OLD)
    p = subprocess.run(
        [*FM, "derivatives", "airbus.yaml", "--altitude", "200 km", "-o", str(target)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert target.read_text() == OLD


@pytest.mark.parametrize("how", ["same", "dot", "symlink", "hardlink"])
def test_refuses_to_overwrite_the_input_file(tmp_path, monkeypatch, how):
    monkeypatch.chdir(tmp_path)
    src = tmp_path / "plane.yaml"
    shutil.copy(AIRBUS, src)
    before = src.read_text()
    target = {"same": "plane.yaml", "dot": "./plane.yaml"}.get(how)
    if how == "symlink":
        os.symlink(src, tmp_path / "link.yaml")
        target = "link.yaml"
    elif how == "hardlink":
        os.link(src, tmp_path / "hard.yaml")
        target = "hard.yaml"
    for cmd in ("derivatives", "check"):
        r = run_fm(cmd, "plane.yaml", "-f", "csv", "-o", target)
        assert r.code == 2, (cmd, r.err)
        assert r.err == (
            "--output: refusing to overwrite an input file (expected a new output path, "
            f'got "{target}", which this command reads)\n'
        )
        assert src.read_text() == before


def test_refuses_to_overwrite_the_condition_file(tmp_path):
    cond = tmp_path / "c.yaml"
    cond.write_text("altitude: 20000 ft\nmach: 0.7\n")
    r = run_fm("derivatives", "airbus.yaml", "--condition", str(cond), "-o", str(cond))
    assert r.code == 2 and "refusing to overwrite an input file" in r.err
    assert cond.read_text() == "altitude: 20000 ft\nmach: 0.7\n"


def test_refusal_does_not_leak_into_the_next_command(tmp_path):
    """The record of the files read starts afresh with each command."""
    f = tmp_path / "x.yaml"
    shutil.copy(AIRBUS, f)
    assert run_fm("check", str(f)).code == 0
    r = run_fm("derivatives", "mirage.yaml", "-f", "csv", "-o", str(f))
    assert r.code == 0, r.err
    assert f.read_text().startswith("altitude_m,")


def test_output_path_problems(tmp_path):
    r = run_fm("derivatives", "airbus.yaml", "-o", str(tmp_path / "no" / "d.csv"))
    assert r.code == 2
    assert r.err == (
        f'--output: folder does not exist (expected an existing folder, got "{tmp_path / "no"}")\n'
    )
    r = run_fm("derivatives", "airbus.yaml", "-o", str(tmp_path))
    assert r.code == 2
    assert r.err == (
        f'--output: is a directory (expected a file path, got the directory "{tmp_path}")\n'
    )


def test_unwritable_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        if os.access(ro, os.W_OK):
            pytest.skip("this user (root in CI) can write a read-only folder")
        r = run_fm("derivatives", "airbus.yaml", "-o", str(ro / "d.csv"))
        assert r.code == 2
        assert r.err.startswith(f'--output: cannot write in "{ro}" (Permission denied)')
    finally:
        ro.chmod(0o755)


def test_permissions_of_new_and_replaced_files(tmp_path):
    new = tmp_path / "new.csv"
    mask = os.umask(0o022)
    try:
        assert run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(new)).code == 0
    finally:
        os.umask(mask)
    assert stat.S_IMODE(new.stat().st_mode) == 0o644  # not mkstemp's 0600
    old = tmp_path / "old.csv"
    old.write_text(OLD)
    old.chmod(0o640)
    assert run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(old)).code == 0
    assert stat.S_IMODE(old.stat().st_mode) == 0o640


def test_output_to_a_named_pipe_writes_into_it(tmp_path):
    """A FIFO (like /dev/null or /dev/stdout) is written into, not replaced by a file."""
    import threading

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()))
    reader.start()
    r = run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(fifo))
    reader.join(timeout=30)
    assert r.code == 0, r.err
    assert stat.S_ISFIFO(fifo.stat().st_mode)
    assert got and got[0].startswith("altitude_m,")
    assert leftovers(tmp_path) == []


def test_symlinked_output_is_written_through(tmp_path):
    real = tmp_path / "real.csv"
    real.write_text(OLD)
    link = tmp_path / "link.csv"
    os.symlink(real, link)
    assert run_fm("derivatives", "airbus.yaml", "-f", "csv", "-o", str(link)).code == 0
    assert link.is_symlink()
    assert real.read_text().startswith("altitude_m,")


# ------------------------------------------------------------------------------------------------
# stdout closed early: real pipes
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ("derivatives", "airbus.yaml"),
        ("derivatives", "mirage.yaml", "-n", "4", "-f", "json"),
        ("check", str(AIRBUS), str(MIRAGE), "-f", "csv"),
    ],
)
def test_head_closes_stdout_early(args, tmp_path):
    """`fm ... | head -c 10` ends quietly: exit 0, nothing on stderr."""
    cmd = " ".join(f"'{a}'" for a in (*FM, *args))
    p = subprocess.run(
        ["bash", "-c", f"set -o pipefail; {cmd} 2>err.txt | head -c 10"],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    assert p.returncode == 0, (tmp_path / "err.txt").read_text()
    assert (tmp_path / "err.txt").read_text() == ""
    assert len(p.stdout) == 10


def test_stdout_closed_before_anything_is_written():
    """The reader is gone before fm writes: the broken pipe is not an error."""
    p = subprocess.Popen(
        [*FM, "check", str(AIRBUS), str(MIRAGE)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    p.stdout.close()
    err = p.stderr.read().decode()
    p.stderr.close()
    assert p.wait(timeout=60) == 0
    assert err == ""
