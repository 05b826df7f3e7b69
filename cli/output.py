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
import io
import json
import math
import os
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


def _refuse_inputs(target: Path, inputs: tuple, shown: str) -> None:
    """Refuse an output path that is one of the command's input files."""
    try:
        from flightmech.loader import files_read

        read = files_read()
    except ImportError:  # pragma: no cover
        read = ()
    if not target.exists():
        return
    for inp in (*inputs, *read):
        try:
            same = os.path.samefile(target, inp)
        except OSError:
            continue
        if same:
            raise InputError(
                Problem(
                    "refusing to overwrite an input file (expected a new output path, got "
                    f'"{shown}", which this command reads)',
                    "--output",
                )
            )


def _new_file_mode(existing: Path) -> int:
    """Permissions for the output: those of the file it replaces, else 0o666 less the umask."""
    try:
        return existing.stat().st_mode & 0o7777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def atomic_write(path: str | os.PathLike, text: str, *, inputs: tuple = ()) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder, then rename.

    The temporary file (``.NAME.XXXX.tmp``) is written, flushed and synced, given the permissions
    of the file it replaces (or the usual ones for a new file), and renamed over ``path`` with
    :func:`os.replace`, which is atomic on POSIX and Windows. If anything fails or the run is
    interrupted before the rename, the temporary file is removed and an existing ``path`` is left
    as it was. A symbolic link is written through (the link is kept, its target replaced). A
    device or a named pipe (``/dev/null``, ``/dev/stdout``) is written into, never replaced.

    Parameters
    ----------
    path : str or os.PathLike
        The output file.
    text : str
        Its complete content.
    inputs : tuple
        Input files of the command; the input files read by :mod:`flightmech.loader` since the
        start of the command are refused as well.

    Raises
    ------
    InputError
        When ``path`` is an input file, a directory, in a folder that does not exist, or cannot
        be written (the message names ``--output``).
    """
    shown = str(path)
    if "\0" in shown or not shown.strip():
        raise InputError(
            Problem(
                "not a valid file name (expected a path, got an empty name or a NUL)", "--output"
            )
        )
    if shown.endswith(("/", os.sep)):
        raise InputError(
            Problem(f'is a folder path (expected a file path, got "{shown}")', "--output")
        )
    p = Path(path)
    target = Path(os.path.realpath(p)) if p.is_symlink() else p
    _refuse_inputs(target, inputs, shown)
    if target.exists() and not target.is_dir() and not target.is_file():
        # a device or a pipe (/dev/null, /dev/stdout, a FIFO): written into, never replaced
        try:
            with open(target, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        except OSError as exc:
            raise InputError(
                Problem(f'cannot write "{shown}" ({exc.strerror or exc})', "--output")
            ) from None
        return
    if target.is_dir():
        raise InputError(
            Problem(
                f'is a directory (expected a file path, got the directory "{shown}")', "--output"
            )
        )
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise InputError(
            Problem(
                f'folder does not exist (expected an existing folder, got "{folder}")', "--output"
            )
        )
    mode = _new_file_mode(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise InputError(
            Problem(f'cannot write in "{folder}" ({exc.strerror or exc})', "--output")
        ) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        with contextlib.suppress(OSError):
            os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise InputError(
                Problem(f'cannot write "{shown}" ({exc.strerror or exc})', "--output")
            ) from None
        raise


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
    """Write rendered output to ``output`` (atomically) or to stdout.

    A reader that closes stdout early (``fm ... | head``) ends the output quietly: the broken pipe
    is not an error.
    """
    if output:
        atomic_write(output, text, inputs=inputs)
        return
    try:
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


# ------------------------------------------------------------------------------------------------
# Roots and mode names (one formatter, one label for every command)
# ------------------------------------------------------------------------------------------------


def format_root(z: complex, digits: int = 5) -> str:
    """A root as text: ``-0.025084`` (real), ``-0.42448 ± 2.586i`` (a pair, by either root)."""
    z = complex(z)
    re = f"{z.real + 0.0:.{digits}g}"  # + 0.0: no "-0"
    return re if z.imag == 0 else f"{re} ± {abs(z.imag):.{digits}g}i"


def mode_label(key: str) -> str:
    """The display name of a mode key (registry name), ``root 1`` for an unnamed ``root_1``."""
    from flightmech import registry

    info = registry.mode_info(key)
    if info is not None:
        return info.name
    prefix = registry.UNNAMED + "_"
    return f"{registry.UNNAMED} {key[len(prefix) :]}" if key.startswith(prefix) else key
