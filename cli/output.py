"""Output plumbing shared by every command: one report, three formats, safe files.

A command builds a :class:`Report` (header lines, tables of display-unit values, extra JSON
data) and calls :func:`emit`. ``table`` renders with rich; ``csv`` writes the report's CSV table
with unit-suffixed headers (``l_beta_1_s2``: ``/`` and ``*`` become ``_``, ``^`` is dropped);
``json``
writes everything with full precision and units. Data go to stdout (or ``--output FILE``, written to
a temporary file in the same folder and renamed); messages go to stderr.
"""

from __future__ import annotations

import contextlib
import csv
import errno
import io
import json
import math
import os
import re
import stat
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from flightmech.errors import InputError, Problem
from flightmech.units import format_unit_suffix

FORMATS = ("table", "csv", "json")


@dataclass
class Column:
    """A table column: ``name`` (CSV/JSON key base), ``label`` (display), ``unit`` (display)."""

    name: str
    label: str = ""
    unit: str = ""
    digits: int = 5

    @property
    def csv_name(self) -> str:
        suffix = format_unit_suffix(self.unit) if self.unit else ""
        return f"{self.name}_{suffix}" if suffix else self.name

    @property
    def heading(self) -> str:
        lab = self.label or self.name
        return f"{lab} [{self.unit}]" if self.unit else lab


@dataclass
class Table:
    """Rows of values in the columns' display units (numbers, strings or None)."""

    key: str
    title: str
    columns: list[Column]
    rows: list[list[Any]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


@dataclass
class Report:
    """What a command produced."""

    title: str
    header: list[tuple[str, str]] = field(default_factory=list)  # (label, text) lines
    tables: list[Table] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    data: dict[str, Any] = field(default_factory=dict)  # extra JSON content
    csv_table: str | None = None  # key of the table for CSV (default: the first)
    warnings: list[str] = field(default_factory=list)

    def table(self, key: str) -> Table:
        for t in self.tables:
            if t.key == key:
                return t
        raise KeyError(key)


def fmt_number(v: Any, digits: int = 5) -> str:
    """Display a value: numbers with ``digits`` significant digits, None as an em dash."""
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "n/a"
        if math.isinf(v):
            return "∞" if v > 0 else "-∞"
        if v == 0:
            return "0"
        return f"{v:.{digits}g}"
    if isinstance(v, complex):
        sign = "+" if v.imag >= 0 else "-"
        return f"{fmt_number(v.real, digits)} {sign} {fmt_number(abs(v.imag), digits)}i"
    return str(v)


def _json_value(v: Any) -> Any:
    if isinstance(v, complex):
        return {"re": _json_value(v.real), "im": _json_value(v.imag)}
    if isinstance(v, float) and not math.isfinite(v):
        return None if math.isnan(v) else ("inf" if v > 0 else "-inf")
    if hasattr(v, "tolist"):
        return _json_value(v.tolist())
    if isinstance(v, (list, tuple)):
        return [_json_value(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _json_value(x) for k, x in v.items()}
    return v


def render_json(report: Report) -> str:
    """The report as JSON: header, tables as lists of records with units, extra data."""
    out: dict[str, Any] = {
        "title": report.title,
        "header": {k: v for k, v in report.header},
        "tables": {},
    }
    for t in report.tables:
        out["tables"][t.key] = {
            "title": t.title,
            "units": {c.name: c.unit for c in t.columns},
            "rows": [
                {c.name: _json_value(v) for c, v in zip(t.columns, row, strict=False)}
                for row in t.rows
            ],
            "notes": t.notes,
        }
    if report.notes:
        out["notes"] = report.notes
    if report.warnings:
        out["warnings"] = report.warnings
    out.update(_json_value(report.data))
    return json.dumps(out, indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def render_csv(report: Report) -> str:
    """The report's CSV table: unit-suffixed header, full-precision values."""
    if not report.tables:
        return ""
    t = report.table(report.csv_table) if report.csv_table else report.tables[0]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([c.csv_name for c in t.columns])
    for row in t.rows:
        w.writerow(["" if v is None else (repr(v) if isinstance(v, float) else v) for v in row])
    return buf.getvalue()


def _wrap(text: str, width: int, indent: str = "") -> list[str]:
    """Wrap one line of prose at ``width``, continuation lines indented like the first."""
    import textwrap

    lead = indent + " " * (len(text) - len(text.lstrip(" ")))
    return textwrap.wrap(
        text.strip(), width=width, initial_indent=lead, subsequent_indent=lead + "  "
    ) or [""]


def _cell_lines(text: str, width: int) -> list[str]:
    import textwrap

    if len(text) <= width:
        return [text]
    return textwrap.wrap(text, width=width, break_long_words=True) or [""]


def _render_one(t: Table, width: int) -> list[str]:
    heads = [c.heading for c in t.columns]
    body = [
        [fmt_number(v, c.digits) for c, v in zip(t.columns, row, strict=False)] for row in t.rows
    ]
    widths = [max([len(h)] + [len(r[i]) for r in body]) for i, h in enumerate(heads)]
    text_cols = [i for i, c in enumerate(t.columns) if c.name in _TEXT_COLUMNS]
    gap = 3

    def total() -> int:
        return sum(widths) + gap * (len(widths) - 1) + 4

    # narrow the widest text columns (wrapping their cells) until the table fits
    while total() > width and text_cols:
        i = max(text_cols, key=lambda k: widths[k])
        floor = max(12, len(heads[i]) if len(heads[i]) < 24 else 12)
        if widths[i] <= floor:
            break
        widths[i] = max(floor, widths[i] - (total() - width))

    def line(cells: list[str]) -> list[str]:
        split = [_cell_lines(c, widths[i]) for i, c in enumerate(cells)]
        out = []
        for k in range(max(len(x) for x in split)):
            parts = []
            for i, col in enumerate(t.columns):
                piece = split[i][k] if k < len(split[i]) else ""
                left = col.name in _TEXT_COLUMNS
                parts.append(piece.ljust(widths[i]) if left else piece.rjust(widths[i]))
            out.append(("  " + (" " * gap).join(parts)).rstrip())
        return out

    lines = _wrap(t.title, width) + [""]
    lines += line(heads)
    lines.append(" " + "━" * (total() - 2))
    for r in body:
        lines += line(r)
    lines.append("")
    for n in t.notes:
        lines += _wrap(n, width, "  ")
    return lines


def render_table(report: Report, *, width: int | None = None) -> str:
    """The report as aligned text tables (title, header row, a heavy rule, rows).

    Numbers are right-aligned with :func:`fmt_number`'s significant digits; text columns wrap so
    that a table fits ``width`` characters (default 110). Plain text, so it reads the same in a
    terminal, a file or a pipe (and costs no import of a layout library at start-up).
    """
    width = width or 110
    lines = _wrap(report.title, width)
    for label, text in report.header:
        lines += _wrap(f"{label}: {text}", width, "  ")
    for t in report.tables:
        lines += _render_one(t, width)
    for n in report.notes:
        lines += _wrap(n, width)
    return "\n".join(lines) + "\n"


_TEXT_COLUMNS = {
    "symbol",
    "name",
    "description",
    "case",
    "mode",
    "reading",
    "status",
    "file",
    "quantity",
    "requirement",
    "reference",
    "path",
    "from",
    "note",
    "output",
    "input",
    "kind",
    "verdict",
}


def render(report: Report, fmt: str) -> str:
    """Render a report in one of :data:`FORMATS`."""
    if fmt == "json":
        return render_json(report)
    if fmt == "csv":
        return render_csv(report)
    return render_table(report)


# ------------------------------------------------------------------------------------------------
# The one writer: stdout, a file (temporary file + rename) or a special file (written in place)
# ------------------------------------------------------------------------------------------------

NAME_MAX = 255
"""Longest name of one path component on the usual file systems [bytes]."""

_FD_PATH = re.compile(r"^/(?:dev/fd|proc/(?:self|thread-self|(\d+))/fd)/(\d+)$")
_STD_STREAMS = {"/dev/stdout": 1, "/dev/stderr": 2}


@dataclass(frozen=True)
class _Target:
    """Where an output goes, once checked: an open descriptor (``/dev/stdout``), a special file
    written in place (a FIFO, a device), or a regular file replaced through a temporary file
    (``path`` is the final target of a symbolic link)."""

    shown: str
    option: str
    kind: str  # "fd", "special" or "file"
    path: Path
    fd: int = -1
    identity: tuple = ()  # (st_dev, st_ino) of an existing file; (folder dev, ino, name) if new


def _problem(option: str, message: str) -> InputError:
    return InputError(Problem(message, option))


def _quoted(shown: str) -> str:
    """A path for a message, shortened when it is absurdly long."""
    return (
        f'"{shown}"' if len(shown) <= 80 else f'"{shown[:40]}…{shown[-20:]}" ({len(shown)} chars)'
    )


def _open_descriptor(shown: str) -> int | None:
    """The descriptor that ``shown`` names, if it is one of this process's open descriptors
    (``/dev/stdout``, ``/dev/fd/N``, ``/proc/self/fd/N``, or a link to one of them)."""
    p = os.path.abspath(shown)
    for _ in range(40):
        fd = _STD_STREAMS.get(p)
        m = _FD_PATH.match(p)
        if m and (m.group(1) is None or int(m.group(1)) == os.getpid()):
            fd = int(m.group(2))
        if fd is not None:
            try:
                os.fstat(fd)
            except OSError:
                return None
            return fd
        if not os.path.islink(p):
            return None
        p = os.path.normpath(os.path.join(os.path.dirname(p), os.readlink(p)))
    return None


def _os_problem(option: str, shown: str, exc: OSError) -> InputError:
    if exc.errno == errno.ENAMETOOLONG:
        return _problem(
            option,
            f"file name too long (expected at most {NAME_MAX} bytes per folder or file name, "
            f"got {_quoted(shown)})",
        )
    if exc.errno == errno.ENOTDIR:
        return _problem(
            option,
            f"not a folder on the way (expected a path through folders, got {_quoted(shown)})",
        )
    return _problem(option, f"cannot write {_quoted(shown)} ({exc.strerror or exc})")


def _check_name(shown: str, option: str) -> None:
    if "\0" in shown or not shown.strip():
        raise _problem(
            option, "not a valid file name (expected a path, got an empty name or a NUL)"
        )
    if shown.endswith(("/", os.sep)) or os.path.basename(shown) in (".", ".."):
        raise _problem(option, f"is a folder path (expected a file path, got {_quoted(shown)})")
    if any(len(os.fsencode(part)) > NAME_MAX for part in Path(shown).parts):
        raise _os_problem(option, shown, OSError(errno.ENAMETOOLONG, "File name too long"))


def resolve_output(path: str | os.PathLike, option: str = "--output") -> _Target:
    """Check an output path and say how it will be written, without writing anything.

    Raises
    ------
    InputError
        (naming ``option``) for an empty name or a NUL, a folder (``DIR/`` or an existing
        folder), a missing folder, a name too long, or a place that cannot be written.
    """
    shown = os.fspath(path)
    shown = shown.decode(errors="replace") if isinstance(shown, bytes) else shown
    _check_name(shown, option)
    fd = _open_descriptor(shown)
    if fd is not None:
        st = os.fstat(fd)
        return _Target(shown, option, "fd", Path(shown), fd, (st.st_dev, st.st_ino))
    try:
        st = os.stat(shown)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise _os_problem(option, shown, exc) from None
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise _problem(
            option, f"is a directory (expected a file path, got the directory {_quoted(shown)})"
        )
    if st is not None and not stat.S_ISREG(st.st_mode):
        return _Target(shown, option, "special", Path(shown), -1, (st.st_dev, st.st_ino))
    real = Path(os.path.realpath(shown))  # a symbolic link: its target is replaced, not the link
    folder = real.parent
    try:
        fst = os.stat(folder)
    except OSError as exc:
        if exc.errno not in (errno.ENOENT, errno.ENOTDIR):
            raise _os_problem(option, shown, exc) from None
        fst = None
    if fst is None or not stat.S_ISDIR(fst.st_mode):
        shown_folder = os.path.dirname(shown) or "."
        raise _problem(
            option,
            f"folder does not exist (expected an existing folder, got {_quoted(shown_folder)})",
        )
    ident = (st.st_dev, st.st_ino) if st is not None else (fst.st_dev, fst.st_ino, real.name)
    return _Target(shown, option, "file", real, -1, ident)


def _refuse_inputs(
    target: Path | _Target, inputs: tuple = (), shown: str = "", option: str = "--output"
) -> None:
    """Refuse an output that is one of the command's input files (same device and inode, through
    any path or link)."""
    t = target if isinstance(target, _Target) else resolve_output(target, option)
    if len(t.identity) != 2 or t.kind == "fd":
        return  # a new file, or a stream the shell opened: not an input
    for inp in inputs:
        try:
            st = os.stat(inp)
        except (OSError, ValueError, TypeError):
            continue
        if (st.st_dev, st.st_ino) == t.identity:
            raise _problem(
                t.option,
                "refusing to overwrite an input file (expected a new output path, got "
                f'"{shown or t.shown}", which this command reads)',
            )


def check_outputs(outputs: dict[str, str | os.PathLike | None], inputs: tuple = ()) -> None:
    """Check a command's outputs before computing: each a valid place to write, none of them an
    input, no two the same file (``--plot F -o F``). ``outputs`` maps an option to its path
    (None: not given, or stdout)."""
    seen: dict[tuple, str] = {}
    for option, path in outputs.items():
        if path is None:
            continue
        t = resolve_output(path, option)
        _refuse_inputs(t, tuple(inputs) + _loader_record())
        if t.kind == "file" and t.identity in seen:
            raise _problem(
                option,
                f"same file as {seen[t.identity]} (expected two different files, got "
                f"{_quoted(t.shown)} for both)",
            )
        seen[t.identity] = option


def _loader_record() -> tuple:
    """Transitional: the files flightmech.loader recorded as read, while it still keeps that
    record (the loader is to hand the files to the commands instead; then this returns ())."""
    try:
        from flightmech import loader
    except ImportError:  # pragma: no cover
        return ()
    record = getattr(loader, "files_read", None)
    return tuple(record()) if record else ()


def _new_file_mode(existing: Path) -> int:
    """Permissions for the output: those of the file it replaces, else 0o666 less the umask."""
    try:
        return existing.stat().st_mode & 0o7777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


@contextlib.contextmanager
def _in_place(t: _Target, binary: bool):
    """A special file or an open descriptor: written into where it is, never replaced."""
    mode = "wb" if binary else "w"
    text = {} if binary else {"encoding": "utf-8", "newline": ""}
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    try:
        fd = os.dup(t.fd) if t.kind == "fd" else os.open(t.path, os.O_WRONLY)
        fh = os.fdopen(fd, mode, **text)
    except OSError as exc:
        raise _os_problem(t.option, t.shown, exc) from None
    with fh:
        try:
            yield fh
            fh.flush()
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise _os_problem(t.option, t.shown, exc) from None


@contextlib.contextmanager
def _replaced(t: _Target, binary: bool):
    """A regular file: a temporary file in the same folder, renamed over the target when the
    body ends normally, removed otherwise (the old file stays as it was)."""
    mode = _new_file_mode(t.path)
    try:
        fd, tmp = tempfile.mkstemp(
            prefix=f".{t.path.name[:100]}.", suffix=".tmp", dir=t.path.parent
        )
    except OSError as exc:
        if exc.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
            raise _problem(
                t.option, f'cannot write in "{t.path.parent}" ({exc.strerror or exc})'
            ) from None
        raise _os_problem(t.option, t.shown, exc) from None
    try:
        text = {} if binary else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, "wb" if binary else "w", **text) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        with contextlib.suppress(OSError):
            os.chmod(tmp, mode)
        os.replace(tmp, t.path)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError) and not isinstance(exc, BrokenPipeError):
            raise _os_problem(t.option, t.shown, exc) from None
        raise


@contextlib.contextmanager
def open_output(
    path: str | os.PathLike | None,
    *,
    inputs: tuple = (),
    option: str = "--output",
    binary: bool = False,
):
    """The one writer of the command line: a context manager yielding a file object.

    ``None`` writes to stdout. A path is checked first (:func:`resolve_output`: a clean
    :class:`InputError` naming ``option`` for a folder, a missing folder, a name too long, an
    empty name or a NUL; nothing is written) and refused when it is one of ``inputs`` (same
    device and inode, through any path or link). Then:

    * a regular file (new, or the target of a symbolic link, which stays a link) is written to a
      temporary file ``.NAME.XXXX.tmp`` in the same folder, flushed, synced, given the mode of
      the file it replaces (or ``0o666`` less the umask for a new file) and renamed over it with
      :func:`os.replace` when the body ends normally; on any exception (``KeyboardInterrupt``
      and the error boundary's SIGTERM/SIGHUP included) the temporary file is removed and the
      old file is left as it was;
    * a special file (a FIFO, a device, ``/dev/null``) is written in place, never replaced, and
      a descriptor this process already has open (``/dev/stdout``, ``/dev/fd/N``) is written
      through, at its current position.

    ``binary=True`` yields a binary file (for figures: ``fig.savefig(fh, format="png")``).
    """
    if path is None:
        stream = sys.stdout.buffer if binary else sys.stdout
        yield stream
        stream.flush()
        return
    t = resolve_output(path, option)
    _refuse_inputs(t, tuple(inputs))
    writer = _replaced if t.kind == "file" else _in_place
    with writer(t, binary) as fh:
        yield fh


def atomic_write(path: str | os.PathLike, text: str, *, inputs: tuple = ()) -> None:
    """Write ``text`` to ``path`` with :func:`open_output` (``inputs`` are refused)."""
    with open_output(path, inputs=tuple(inputs) + _loader_record()) as fh:
        fh.write(text)


def quiet_stdout() -> None:
    """After a broken pipe, point stdout at /dev/null so that nothing more is attempted on it and
    the interpreter's final flush does not complain."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


def write_output(text: str, output: str | None = None, *, inputs: tuple = ()) -> None:
    """Write rendered output to ``output`` (through :func:`open_output`) or to stdout.

    A reader that closes stdout early (``fm ... | head``) ends the output quietly: the broken pipe
    is not an error.
    """
    try:
        if output is not None:
            atomic_write(output, text, inputs=inputs)
            return
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:
        quiet_stdout()


def emit(report: Report, fmt: str, output: str | None = None, *, inputs: tuple = ()) -> None:
    """Render and write a report to stdout or ``output``; warnings to stderr."""
    for w in report.warnings:
        print(w, file=sys.stderr)
    write_output(render(report, fmt), output, inputs=inputs)


def render_many(reports: list[tuple[str, Report]], fmt: str) -> str:
    """Several reports (one per input file) as one document.

    ``table``: the reports one after the other; ``csv``: the CSV tables of the reports (which must
    have the same columns) with a leading ``file`` column; ``json``: ``{"title", "files": [...]}``
    with one report object per file, each with its ``file``.
    """
    if fmt == "json":
        files = []
        for name, rep in reports:
            files.append({"file": name, **json.loads(render_json(rep))})
        doc = {"title": "; ".join(rep.title for _n, rep in reports), "files": files}
        return json.dumps(doc, indent=2, ensure_ascii=False, allow_nan=False) + "\n"
    if fmt == "csv":
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        header_written = False
        for name, rep in reports:
            if not rep.tables:
                continue
            t = rep.table(rep.csv_table) if rep.csv_table else rep.tables[0]
            if not header_written:
                w.writerow(["file", *(c.csv_name for c in t.columns)])
                header_written = True
            for row in t.rows:
                cells = ["" if v is None else (repr(v) if isinstance(v, float) else v) for v in row]
                w.writerow([name, *cells])
        return buf.getvalue()
    return "\n".join(render_table(rep) for _n, rep in reports)


def emit_many(
    reports: list[tuple[str, Report]], fmt: str, output: str | None = None, *, inputs: tuple = ()
) -> None:
    """Render several reports (``(file, report)`` pairs) as one output; warnings to stderr."""
    for _name, rep in reports:
        for w in rep.warnings:
            print(w, file=sys.stderr)
    write_output(render_many(reports, fmt), output, inputs=inputs)
