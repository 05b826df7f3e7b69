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


def render_table(report: Report, *, width: int | None = None) -> str:
    """The report as rich tables (plain text when not a terminal)."""
    from rich import box
    from rich.console import Console
    from rich.table import Table as RichTable

    buf = io.StringIO()
    console = Console(
        file=buf, width=width or 110, force_terminal=False, color_system=None, soft_wrap=False
    )
    console.print(f"[bold]{report.title}[/bold]")
    for label, text in report.header:
        console.print(f"  {label}: {text}", highlight=False, markup=False)
    for t in report.tables:
        rt = RichTable(title=t.title, box=box.SIMPLE_HEAVY, title_justify="left", show_lines=False)
        for c in t.columns:
            rt.add_column(c.heading, justify="left" if c.name in _TEXT_COLUMNS else "right")
        for row in t.rows:
            rt.add_row(*(fmt_number(v, c.digits) for c, v in zip(t.columns, row, strict=False)))
        console.print(rt)
        for n in t.notes:
            console.print(f"  {n}", highlight=False, markup=False)
    for n in report.notes:
        console.print(n, highlight=False, markup=False)
    return buf.getvalue()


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


def atomic_write(path: str | os.PathLike, text: str, *, inputs: tuple = ()) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder, then rename.

    Raises
    ------
    InputError
        When ``path`` is one of the ``inputs`` or its folder does not exist.
    """
    p = Path(path)
    for inp in inputs:
        try:
            if p.exists() and os.path.samefile(p, inp):
                raise InputError(
                    Problem(
                        "refusing to overwrite an input file (expected a new output path)",
                        "--output",
                        str(path),
                    )
                )
        except OSError:
            continue
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise InputError(Problem("folder does not exist", "--output", str(path)))
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def emit(report: Report, fmt: str, output: str | None = None, *, inputs: tuple = ()) -> None:
    """Render and write a report to stdout or ``output``; warnings to stderr."""
    for w in report.warnings:
        print(w, file=sys.stderr)
    text = render(report, fmt)
    if output:
        atomic_write(output, text, inputs=inputs)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()
