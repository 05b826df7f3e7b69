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
# The one writer, for every command (issue 15 items 5-9, 11, 12; issue 10 item 4)
# ------------------------------------------------------------------------------------------------

COMMANDS = {
    "aircraft": ("aircraft",),
    "check": ("check", "mirage.yaml"),
    "derivatives": ("derivatives", "mirage.yaml"),
    "turn": ("turn", "mirage.yaml", "--bank", "30"),
    "modes": ("modes", "mirage.yaml"),
    "tf": ("tf", "mirage.yaml"),
    "response": ("response", "mirage.yaml", "-i", "aileron", "--duration", "1.5s"),
    "sweep": ("sweep", "mirage.yaml", "-n", "1:2:3"),
}
"""One quick run of each command, without --format and --output (the response short enough for
phi to stay inside the small-perturbation range, so that nothing is warned)."""
WITH_FILE = [k for k in COMMANDS if k != "aircraft"]
WITH_CONDITION = ["derivatives", "turn", "modes", "tf", "response", "sweep"]
WITH_PLOT = ["response", "sweep"]


def _csv_args(cmd: str, *more: str) -> tuple[str, ...]:
    return (*COMMANDS[cmd], "-f", "csv", *more)


def _first_csv_line(cmd: str) -> str:
    r = run_fm(*_csv_args(cmd))
    assert r.code == 0, r.err
    return r.out.splitlines()[0]


@pytest.mark.parametrize("cmd", COMMANDS)
def test_folder_path_with_a_slash_is_refused(tmp_path, cmd):
    for target in (tmp_path / "new", tmp_path):  # a missing and an existing folder
        r = run_fm(*_csv_args(cmd, "-o", f"{target}/"))
        assert r.code == 2, r.err
        assert r.err == f'--output: is a folder path (expected a file path, got "{target}/")\n'
    assert sorted(tmp_path.iterdir()) == []


@pytest.mark.parametrize("cmd", COMMANDS)
def test_output_into_a_missing_folder_is_refused(tmp_path, cmd):
    r = run_fm(*_csv_args(cmd, "-o", str(tmp_path / "no" / "out.csv")))
    assert r.code == 2, r.err
    assert r.err == (
        f'--output: folder does not exist (expected an existing folder, got "{tmp_path / "no"}")\n'
    )
    assert not (tmp_path / "no").exists()


@pytest.mark.parametrize("cmd", COMMANDS)
def test_output_onto_an_existing_folder_is_refused(tmp_path, cmd):
    (tmp_path / "d.csv").mkdir()
    r = run_fm(*_csv_args(cmd, "-o", str(tmp_path / "d.csv")))
    assert r.code == 2, r.err
    folder = tmp_path / "d.csv"
    assert (
        r.err == f'--output: is a directory (expected a file path, got the directory "{folder}")\n'
    )
    assert list((tmp_path / "d.csv").iterdir()) == []


@pytest.mark.parametrize("cmd", COMMANDS)
@pytest.mark.parametrize("fmt", ["csv", "json", "table"])
def test_new_file_mode_follows_the_umask(tmp_path, cmd, fmt):
    new = tmp_path / "out"
    mask = os.umask(0o022)
    try:
        r = run_fm(*COMMANDS[cmd], "-f", fmt, "-o", str(new))
    finally:
        os.umask(mask)
    assert r.code == 0, r.err
    assert stat.S_IMODE(new.stat().st_mode) == 0o644  # not mkstemp's 0600
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("cmd", COMMANDS)
def test_replaced_file_keeps_its_mode(tmp_path, cmd):
    old = tmp_path / "old.csv"
    old.write_text(OLD)
    old.chmod(0o604)
    assert run_fm(*_csv_args(cmd, "-o", str(old))).code == 0
    assert stat.S_IMODE(old.stat().st_mode) == 0o604
    assert old.read_text().splitlines()[0] == _first_csv_line(cmd)


@pytest.mark.parametrize("cmd", COMMANDS)
def test_symlink_is_followed_and_kept(tmp_path, cmd):
    real = tmp_path / "sub" / "real.csv"
    real.parent.mkdir()
    real.write_text(OLD)
    link = tmp_path / "link.csv"
    os.symlink(real, link)
    r = run_fm(*_csv_args(cmd, "-o", str(link)))
    assert r.code == 0, r.err
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text().splitlines()[0] == _first_csv_line(cmd)
    assert leftovers(tmp_path) == leftovers(real.parent) == []


@pytest.mark.parametrize("cmd", COMMANDS)
def test_dangling_symlink_creates_its_target(tmp_path, cmd):
    real = tmp_path / "real.csv"
    link = tmp_path / "link.csv"
    os.symlink(real, link)
    assert run_fm(*_csv_args(cmd, "-o", str(link))).code == 0
    assert link.is_symlink() and real.read_text().splitlines()[0] == _first_csv_line(cmd)


@pytest.mark.parametrize("cmd", COMMANDS)
def test_fifo_is_written_in_place(tmp_path, cmd):
    import threading

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()), daemon=True)
    reader.start()
    r = run_fm(*_csv_args(cmd, "-o", str(fifo)))
    reader.join(timeout=30)
    assert r.code == 0, r.err
    assert stat.S_ISFIFO(fifo.stat().st_mode)
    assert got and got[0].splitlines()[0] == _first_csv_line(cmd)
    assert leftovers(tmp_path) == []


def _device(tmp_path: Path) -> Path:
    """A character device like /dev/null to write to: a private one when this user may create
    device nodes (root: a broken writer must not get the chance to replace the real
    /dev/null), else /dev/null itself (which this user cannot replace)."""
    node = tmp_path / "null"
    try:
        os.mknod(node, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        return node
    except PermissionError:
        return Path("/dev/null")


@pytest.mark.parametrize("cmd", COMMANDS)
def test_device_is_written_in_place(tmp_path, cmd):
    dev = _device(tmp_path)
    before = os.stat(dev)
    r = run_fm(*_csv_args(cmd, "-o", str(dev)))
    assert r.code == 0, r.err
    after = os.stat(dev)
    assert stat.S_ISCHR(after.st_mode) and after.st_ino == before.st_ino
    assert stat.S_IMODE(after.st_mode) == stat.S_IMODE(before.st_mode)
    assert leftovers(tmp_path) == []


def _stdout_link(tmp_path: Path) -> str:
    """/dev/stdout, or for root (who could replace the real one if the writer broke) a private
    link to the same place, /proc/self/fd/1."""
    if os.geteuid() != 0:
        return "/dev/stdout"
    os.symlink("/proc/self/fd/1", tmp_path / "stdout")
    return str(tmp_path / "stdout")


def test_dev_stdout_names_the_open_descriptor():
    assert out_mod._open_descriptor("/dev/stdout") == 1
    assert out_mod._open_descriptor("/dev/fd/2") == 2
    assert out_mod._open_descriptor(f"/proc/{os.getpid()}/fd/1") == 1
    assert out_mod._open_descriptor("/dev/null") is None
    assert out_mod.resolve_output("/dev/stdout").kind == "fd"


@pytest.mark.parametrize("cmd", COMMANDS)
def test_dev_stdout_in_a_shell_group_keeps_the_log(tmp_path, cmd):
    """`{ echo before; fm ... -o /dev/stdout; echo after; } > log` keeps all three parts."""
    stdout = _stdout_link(tmp_path)
    args = " ".join(f"'{a}'" for a in (*FM, *_csv_args(cmd, "-o", stdout)))
    p = subprocess.run(
        ["bash", "-c", f"{{ echo before; {args}; echo after; }} > log.txt"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert p.returncode == 0 and p.stderr == "", p.stderr
    lines = (tmp_path / "log.txt").read_text().splitlines()
    assert lines[0] == "before" and lines[-1] == "after"
    assert lines[1] == _first_csv_line(cmd)
    assert os.path.islink(stdout) and leftovers(tmp_path) == []


@pytest.mark.parametrize("cmd", COMMANDS)
def test_too_long_name_is_a_clean_error(tmp_path, cmd, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = run_fm(*_csv_args(cmd, "-o", "x" * 300))
    assert r.code == 2, r.err
    assert r.err.startswith("--output: file name too long (expected at most 255 bytes")
    assert "internal error" not in r.err and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("cmd", COMMANDS)
@pytest.mark.parametrize("name", ["", " ", "a\0b"])
def test_empty_or_nul_name_is_a_clean_error(cmd, name):
    r = run_fm(*_csv_args(cmd, "-o", name))
    assert r.code == 2, r.err
    assert (
        r.err == "--output: not a valid file name (expected a path, got an empty name or a NUL)\n"
    )


@pytest.mark.parametrize("cmd", COMMANDS)
def test_unwritable_place_is_a_clean_error(cmd):
    r = run_fm(*_csv_args(cmd, "-o", "/proc/fm-test.csv"))  # not writable, even by root
    assert r.code == 2, r.err
    assert r.err.startswith('--output: cannot write "/proc/fm-test.csv" (')


@pytest.mark.parametrize("cmd", COMMANDS)
@pytest.mark.parametrize("sig", ["SIGTERM", "SIGHUP"])
def test_signal_while_writing_leaves_the_old_file(tmp_path, monkeypatch, cmd, sig):
    """SIGTERM/SIGHUP while the output is written: exit 128 + N, the temporary file removed."""
    import signal

    target = tmp_path / "out.csv"
    target.write_text(OLD)
    signum = getattr(signal, sig)
    monkeypatch.setattr(out_mod.os, "fsync", lambda fd: os.kill(os.getpid(), signum))
    before = signal.getsignal(signum)
    r = run_fm(*_csv_args(cmd, "-o", str(target)))
    assert r.code == 128 + signum, r.err
    assert r.err.endswith(f"terminated ({sig})\n")
    assert target.read_text() == OLD and leftovers(tmp_path) == []
    assert signal.getsignal(signum) == before  # the handlers are restored


def test_sigterm_during_a_long_sweep_leaves_no_temporary_file(tmp_path):
    """`timeout 3 fm sweep ... -o out.csv` used to leave a 49 MB .out.csv.XXXX.tmp."""
    import signal
    import time

    target = tmp_path / "out.csv"
    target.write_text(OLD)
    p = subprocess.Popen(
        [*FM, "sweep", "mirage.yaml", "-n", "-1:6:2000000", "-f", "csv", "-o", str(target)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 60
    while not leftovers(tmp_path) and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
    assert leftovers(tmp_path), "the sweep ended before it was interrupted"
    p.send_signal(signal.SIGTERM)
    err = p.stderr.read().decode()
    p.stderr.close()
    assert p.wait(timeout=60) == 128 + signal.SIGTERM, err
    assert err.endswith("terminated (SIGTERM)\n")
    assert target.read_text() == OLD and leftovers(tmp_path) == []


@pytest.mark.parametrize("cmd", WITH_PLOT)
def test_plot_and_output_to_the_same_file_is_refused(tmp_path, cmd, monkeypatch):
    monkeypatch.chdir(tmp_path)
    os.symlink("f.png", "g.png")
    for out, plot in (("f.png", "f.png"), ("./f.png", "f.png"), ("g.png", "f.png")):
        r = run_fm(*_csv_args(cmd, "-o", out, "--plot", plot))
        assert r.code == 2, r.err
        assert r.err == (
            f'--plot: same file as --output (expected two different files, got "{plot}" for both)\n'
        )
        assert sorted(p.name for p in tmp_path.iterdir()) == ["g.png"]


@pytest.mark.parametrize("cmd", WITH_PLOT)
def test_plot_path_problems_are_clean_errors(tmp_path, cmd, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dd.png").mkdir()
    cases = {
        "dd.png": '--plot: is a directory (expected a file path, got the directory "dd.png")\n',
        "d.png/": '--plot: is a folder path (expected a file path, got "d.png/")\n',
        "no/d.png": '--plot: folder does not exist (expected an existing folder, got "no")\n',
    }
    for plot, err in cases.items():
        r = run_fm(*_csv_args(cmd, "--plot", plot))
        assert (r.code, r.err) == (2, err)
    r = run_fm(*_csv_args(cmd, "--plot", "x" * 300 + ".png"))
    assert r.code == 2 and r.err.startswith("--plot: file name too long (expected at most 255")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dd.png"]


@pytest.mark.parametrize("cmd", WITH_PLOT)
def test_plot_through_a_symlink_and_with_the_umask(tmp_path, cmd):
    real = tmp_path / "sub" / "real.png"
    real.parent.mkdir()
    real.write_text(OLD)
    link = tmp_path / "link.png"
    os.symlink(real, link)
    new = tmp_path / "new.png"
    mask = os.umask(0o022)
    try:
        assert run_fm(*_csv_args(cmd, "--plot", str(link), "-o", os.devnull)).code == 0
        assert run_fm(*_csv_args(cmd, "--plot", str(new), "-o", os.devnull)).code == 0
    finally:
        os.umask(mask)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_bytes().startswith(b"\x89PNG") and new.read_bytes().startswith(b"\x89PNG")
    assert stat.S_IMODE(new.stat().st_mode) == 0o644
    assert leftovers(tmp_path) == leftovers(real.parent) == []


def _links(tmp_path: Path, src: Path) -> dict[str, str]:
    """The same file under other names: the path itself, ./path, a symlink, a hard link."""
    os.symlink(src, tmp_path / "sym.yaml")
    os.link(src, tmp_path / "hard.yaml")
    return {
        "same": str(src),
        "dot": f"{src.parent}/./{src.name}",
        "symlink": str(tmp_path / "sym.yaml"),
        "hardlink": str(tmp_path / "hard.yaml"),
    }


@pytest.mark.parametrize("cmd", WITH_FILE)
def test_output_onto_the_aircraft_file_is_refused_by_inode(tmp_path, cmd):
    src = tmp_path / "mirage.yaml"
    shutil.copy(MIRAGE, src)
    before = src.read_bytes()
    args = [str(src) if a == "mirage.yaml" else a for a in COMMANDS[cmd]]
    for how, target in _links(tmp_path, src).items():
        r = run_fm(*args, "-f", "csv", "-o", target)
        assert r.code == 2, (how, r.err)
        assert r.err == (
            "--output: refusing to overwrite an input file (expected a new output path, "
            f'got "{target}", which this command reads)\n'
        )
    assert src.read_bytes() == before and leftovers(tmp_path) == []


@pytest.mark.parametrize("cmd", WITH_CONDITION)
def test_output_onto_the_condition_file_is_refused(tmp_path, cmd):
    cond = tmp_path / "c.yaml"
    cond.write_text("altitude: 20000 ft\nmach: 0.7\n")
    os.link(cond, tmp_path / "hard.yaml")
    r = run_fm(*_csv_args(cmd, "--condition", str(cond), "-o", str(tmp_path / "hard.yaml")))
    assert r.code == 2, r.err
    assert "--output: refusing to overwrite an input file" in r.err
    assert cond.read_text() == "altitude: 20000 ft\nmach: 0.7\n"


@pytest.mark.parametrize("cmd", WITH_PLOT)
def test_plot_onto_an_input_is_refused(tmp_path, cmd):
    src = tmp_path / "m.png"  # an aircraft file with a figure's name
    shutil.copy(MIRAGE, src)
    before = src.read_bytes()
    args = [str(src) if a == "mirage.yaml" else a for a in COMMANDS[cmd]]
    r = run_fm(*args, "-f", "csv", "--plot", str(src))
    assert r.code == 2, r.err
    assert r.err.startswith("--plot: refusing to overwrite an input file")
    assert src.read_bytes() == before


@pytest.mark.parametrize("cmd", WITH_FILE)
def test_output_onto_a_bundled_aircraft_file_is_refused(cmd):
    """`fm CMD mirage.yaml -o <the bundled mirage.yaml>`: the bare name resolves to that file."""
    before = MIRAGE.read_bytes()
    try:
        r = run_fm(*_csv_args(cmd, "-o", str(MIRAGE)))
        assert r.code == 2, r.err
        assert "--output: refusing to overwrite an input file" in r.err
    finally:
        if MIRAGE.read_bytes() != before:  # never leave the repository damaged
            MIRAGE.write_bytes(before)
    assert MIRAGE.read_bytes() == before


@pytest.mark.parametrize("cmd", WITH_PLOT)
def test_refused_before_computing(tmp_path, cmd, monkeypatch):
    """An output onto an input is refused before the analysis starts (a long sweep or response
    is not computed for nothing)."""
    from flightmech_cli.commands import response

    import flightmech.sweeps

    def computing(*a, **k):
        raise AssertionError("computed before the outputs were checked")

    monkeypatch.setattr(flightmech.sweeps, "plan_sweep", computing)
    monkeypatch.setattr(response, "time_response", computing)
    src = tmp_path / "m.yaml"
    shutil.copy(MIRAGE, src)
    args = [str(src) if a == "mirage.yaml" else a for a in COMMANDS[cmd]]
    for opt in ("-o", "--plot"):
        target = str(src) if opt == "-o" else str(tmp_path / "p.png")
        extra = ("-o", str(tmp_path / "p.png")) if opt == "--plot" else ()
        r = run_fm(*args, "-f", "csv", opt, target, *extra)
        assert r.code == 2, r.err
        assert "refusing to overwrite" in r.err or "same file as" in r.err


def test_open_output_is_the_one_writer(tmp_path):
    """The writer's contract, directly: stdout for None, binary mode, inputs refused."""
    from flightmech.errors import InputError

    target = tmp_path / "f.bin"
    with out_mod.open_output(target, binary=True, option="--plot") as fh:
        fh.write(b"\x89PNG")
    assert target.read_bytes() == b"\x89PNG"
    with pytest.raises(InputError) as exc, out_mod.open_output(target, inputs=(str(target),)):
        pass
    assert str(exc.value).startswith("--output: refusing to overwrite an input file")
    with pytest.raises(InputError) as exc:
        out_mod.check_outputs({"--output": target, "--plot": tmp_path / "." / "f.bin"})
    assert str(exc.value).startswith("--plot: same file as --output")
    out_mod.check_outputs({"--output": "/dev/null", "--plot": "/dev/null"})  # both discarded
    with pytest.raises(RuntimeError), out_mod.open_output(target) as fh:
        fh.write("half")
        raise RuntimeError
    assert target.read_bytes() == b"\x89PNG" and leftovers(tmp_path) == []
