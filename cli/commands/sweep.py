"""``fm sweep FILE``: the modes over a range (or a grid) of load factor, Mach, speed, altitude or
any numeric field of the aircraft file, vectorised, streamed, with a root-locus plot.

The core (:mod:`flightmech.sweeps`) is imported when the command runs, matplotlib only when
plotting and rich only for the table and the progress bar, so that ``fm --help`` stays fast.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import math
import sys
import time
from pathlib import Path
from typing import Annotated

import typer

from flightmech.errors import InputError, Problem

from ..common import (
    AlphaOpt,
    ConditionFileOpt,
    ConditionOptions,
    DensityOpt,
    FileArg,
    FormatOpt,
    GravityOpt,
    OutputOpt,
    ThetaOpt,
    check_format,
    condition_spec,
    conventions_lines,
    load,
)
from ..output import check_outputs, open_output

RANGE = "a value or START:STOP:COUNT"

SweepLoadFactorOpt = Annotated[
    str | None,
    typer.Option(
        "--load-factor",
        "-n",
        help=f"Load factor n [-], {RANGE} (e.g. -1:6:71); alpha_e trimmed at each n, "
        "q_e = g (n - 1) / V.",
        show_default=False,
    ),
]
SweepMachOpt = Annotated[
    str | None, typer.Option("--mach", help=f"Mach number [-], {RANGE}.", show_default=False)
]
SweepSpeedOpt = Annotated[
    str | None,
    typer.Option(
        "--speed", help=f"True airspeed [m/s, or with unit: 250kt], {RANGE}.", show_default=False
    ),
]
SweepAltitudeOpt = Annotated[
    str | None,
    typer.Option(
        "--altitude",
        help=f"Geopotential altitude [m, or with unit: 30000ft, FL300], {RANGE} "
        "(e.g. 0:40000ft:41).",
        show_default=False,
    ),
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--set",
        help="PATH=VALUE: a numeric field of the aircraft file by its dotted path, a value or "
        "START:STOP:COUNT in the file's units (e.g. aerodynamics.Cn_beta=0.05:0.2:31, "
        "mass.Ix=8000:10000kg*m^2:5). Repeatable; at most two parameters in all are swept.",
        show_default=False,
    ),
]
PlotOpt = Annotated[
    str | None,
    typer.Option(
        "--plot",
        help="Write a figure to FILE.png or FILE.svg: root locus coloured by the parameter and "
        "damping, times to half/double and period against it (needs matplotlib).",
        show_default=False,
    ),
]
ClassOpt = Annotated[
    str | None,
    typer.Option(
        "--class",
        help="MIL-F-8785C aircraft class [-]: I, II-C, II-L, III or IV (default: the file's).",
        show_default=False,
    ),
]
CategoryOpt = Annotated[
    str | None,
    typer.Option(
        "--category",
        help="MIL-F-8785C flight-phase category [-]: A, B or C (default: the file's).",
        show_default=False,
    ),
]

PLOT_SUFFIXES = (".png", ".svg")
TABLE_ROWS = 41
"""Most points shown in the table of points (the CSV has all)."""
PLOT_POINTS = 200_000
"""Most points kept for the figure (a larger sweep is drawn from every k-th point)."""
PROGRESS_AFTER = 1.0
"""A progress bar is shown when the sweep is expected to take longer than this [s]."""

METRIC_COLUMNS = (
    # (key in ModeBatch.mode, CSV/JSON name, display label, unit)
    ("sigma", "sigma", "σ", "1/s"),
    ("omega_d", "omega_d", "ω_d", "rad/s"),
    ("omega_n", "omega_n", "ω_n", "rad/s"),
    ("zeta", "zeta", "ζ", ""),
    ("time_constant", "tau", "τ", "s"),
    ("time_to_half", "t_half", "T½", "s"),
    ("time_to_double", "t_double", "T2", "s"),
    ("period", "period", "period", "s"),
    ("cycles", "cycles", "cycles", ""),
    ("phi_beta", "phi_beta", "|φ/β|", ""),
)
LEVEL_TEXT = {0: "", 1: "1", 2: "2", 3: "3", 4: ">3"}
STABILITY = {-1: "stable", 0: "neutral", 1: "UNSTABLE"}


def _suffix(unit: str) -> str:
    from flightmech.units import format_unit_suffix

    s = format_unit_suffix(unit) if unit else ""
    return f"_{s}" if s else ""


def _num(v: float) -> str:
    """CSV text of a float: full precision, '' for NaN, 'inf'/'-inf'."""
    if v != v:
        return ""
    return repr(float(v))


# ------------------------------------------------------------------------------------------------
# Parsing the options
# ------------------------------------------------------------------------------------------------


def _axes(load_factor, mach, speed, altitude, sets) -> list:
    from flightmech.sweeps import condition_axis, field_axis

    problems: list[Problem] = []
    axes = []
    for name, text in (
        ("load_factor", load_factor),
        ("mach", mach),
        ("speed", speed),
        ("altitude", altitude),
    ):
        if text is None:
            continue
        try:
            axes.append(condition_axis(name, text))
        except InputError as exc:
            problems.extend(exc.problems)
    for item in sets or ():
        path, eq, value = item.partition("=")
        path, value = path.strip(), value.strip()
        if not eq or not path or not value:
            problems.append(
                Problem(
                    f'expected PATH=VALUE such as aerodynamics.Cn_beta=0.05:0.2:31, got "{item}"',
                    "--set",
                )
            )
            continue
        try:
            axes.append(field_axis(path, value))
        except InputError as exc:
            problems.extend(exc.problems)
    if problems:
        raise InputError(problems)
    return axes


def _first_text(axis) -> str:
    """The first value of a condition axis as an option text in SI (for condition_spec)."""
    unit = {"speed": " m/s", "altitude": " m"}.get(axis.name, "")
    return f"{float(axis.values[0])!r}{unit}"


def _option_checked(text, name, fn):
    if text is None:
        return None
    try:
        return fn(text)
    except InputError as exc:
        raise InputError(Problem(exc.problems[0].message, name)) from None


# ------------------------------------------------------------------------------------------------
# Rows of a chunk
# ------------------------------------------------------------------------------------------------


class _Columns:
    """The per-point, per-mode columns of a sweep (CSV names, JSON keys, units)."""

    def __init__(self, plan):
        self.axes = plan.axes
        self.graded = plan.aircraft_class is not None
        self.param = [(a.key, a.key + _suffix(a.unit), a.unit) for a in plan.axes]

    def header(self) -> list[str]:
        h = ["point", *(c for _, c, _ in self.param), "alpha_e_deg", "mode", "name", "pattern"]
        h += ["tracked", "eigenvalue_re_1_s", "eigenvalue_im_1_s"]
        h += [name + _suffix(unit) for _, name, _, unit in METRIC_COLUMNS]
        h += ["stability"]
        if self.graded:
            h += ["level", "level_overall"]
        return h


def _mode_rows(chunk):
    """(key, per-point mask, figures) for each mode present in the chunk, in row order."""
    from flightmech.sweeps import MODE_KEYS

    batch = chunk.batch
    out = []
    for key in MODE_KEYS:
        m = batch.mode(key)
        if m["present"].any():
            out.append((key, m["present"], m))
    c = batch.classes
    unnamed = ~(
        c.has_spiral_roll | c.has_roll_spiral | c.dutch_roll_oscillatory | c.dutch_roll_real
    )
    if unnamed.any():
        from flightmech.modal import mode_metrics

        roots = c.roots
        for slot in range(4):  # every real root and the upper root of each pair, not named
            mask = unnamed & (roots[:, slot].imag >= 0)
            if not mask.any():
                continue
            mm = mode_metrics(roots, batch.metrics.phi_beta)
            fig = {k: getattr(mm, k)[:, slot] for k in mm.__dataclass_fields__}
            fig["present"] = mask
            out.append((f"root_{slot + 1}", mask, fig))
    return out


def _chunk_columns(chunk, plan, cols: _Columns) -> list:
    """The (point, mode) rows of a chunk as columns (arrays in the order of
    :meth:`_Columns.header`), sorted by point then mode; built with array operations."""
    import numpy as np

    from flightmech.sweeps import LEVEL_OF

    m = chunk.size
    h = chunk.handling
    groups = _mode_rows(chunk)
    pts, parts = [], []
    for rank, (key, mask, fig) in enumerate(groups):
        idx = np.flatnonzero(mask)
        pts.append(idx)
        ev = np.asarray(fig["eigenvalue"])[idx]
        level = None
        if h is not None:
            lk = LEVEL_OF.get(key)
            level = (getattr(h, lk) if lk else np.zeros(m, dtype=int))[idx]
        parts.append((rank, key, _label(key), idx, fig, ev, level))
    point_of = np.concatenate(pts) if pts else np.zeros(0, dtype=int)
    rank_of = np.concatenate([np.full(p[3].size, p[0]) for p in parts]) if parts else point_of
    order = np.lexsort((rank_of, point_of))
    point_of = point_of[order]

    def col(values) -> np.ndarray:
        return np.concatenate(values)[order] if values else np.zeros(0)

    out = [chunk.start + point_of + 1]
    out += [np.asarray(chunk.parameters[k], dtype=float)[point_of] for k, _, _ in cols.param]
    out.append(np.degrees(chunk.alpha)[point_of])
    out.append(col([np.full(p[3].size, p[1], dtype=object) for p in parts]))
    out.append(col([np.full(p[3].size, p[2], dtype=object) for p in parts]))
    out.append(np.asarray(chunk.batch.kind, dtype=object)[point_of])
    out.append(~chunk.renamed[point_of])
    out.append(col([p[5].real for p in parts]))
    out.append(col([p[5].imag for p in parts]))
    for k, *_ in METRIC_COLUMNS:
        out.append(col([np.asarray(p[4][k], dtype=float)[p[3]] for p in parts]))
    stab = col([np.asarray(p[4]["stability"])[p[3]] for p in parts]).astype(int)
    out.append(np.asarray(["stable", "neutral", "UNSTABLE"], dtype=object)[stab + 1])
    if h is not None:
        out.append(col([p[6] for p in parts]).astype(int))
        out.append(np.asarray(h.overall)[point_of])
    return out


def _csv_field(text: str) -> str:
    """A CSV field, quoted as the csv module would (RFC 4180) when it holds , " or a newline."""
    if any(ch in text for ch in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def _csv_text(columns) -> str:
    """CSV lines of the columns: floats in full precision (repr), '' for NaN."""
    import numpy as np

    texts = []
    for c in columns:
        if c.dtype == bool:
            texts.append(np.where(c, "yes", "no").tolist())
        elif c.dtype.kind == "f":
            t = list(map(repr, c.tolist()))
            if np.isnan(c).any():
                t = ["" if s == "nan" else s for s in t]
            texts.append(t)
        else:
            texts.append([_csv_field(str(v)) for v in c.tolist()])
    if not texts or not texts[0]:
        return ""
    return "\n".join(map(",".join, zip(*texts, strict=True))) + "\n"


def _rows(columns) -> list[list]:
    """The columns as rows of plain Python values (for JSON)."""
    return [list(r) for r in zip(*(c.tolist() for c in columns), strict=True)]


# ------------------------------------------------------------------------------------------------
# Summary (accumulated chunk by chunk)
# ------------------------------------------------------------------------------------------------


class _Summary:
    """Ranges of the figures of each mode over the sweep (with where they occur) and where the
    stability of a mode changes, accumulated chunk by chunk."""

    FIGS = (
        ("sigma", "σ", "1/s"),
        ("omega_n", "ω_n", "rad/s"),
        ("zeta", "ζ", ""),
        ("period", "period", "s"),
        ("time_to_half", "T½", "s"),
        ("time_to_double", "T2", "s"),
    )
    OSCILLATORY = ("omega_n", "zeta", "period")

    def __init__(self, plan):
        self.plan = plan
        self.modes: dict[str, dict] = {}
        self.kinds: dict[str, int] = {}
        self.renamed = 0
        self.levels: dict[str, set] = {}
        self.last: dict[str, tuple] = {}  # mode -> (stability, flat index) at the last point

    def add(self, chunk) -> None:
        import numpy as np

        for k, n in zip(*np.unique(chunk.batch.kind, return_counts=True), strict=True):
            self.kinds[str(k)] = self.kinds.get(str(k), 0) + int(n)
        self.renamed += int(chunk.renamed.sum())
        line = len(self.plan.axes) == 1
        for key, mask, fig in _mode_rows(chunk):
            s = self.modes.setdefault(key, {"points": 0, "unstable": 0, "changes": [], "figs": {}})
            s["points"] += int(mask.sum())
            stab = np.where(mask, fig["stability"], -2)
            s["unstable"] += int((stab == 1).sum())
            for f, _sym, _unit in self.FIGS:
                v = np.where(mask, np.asarray(fig[f], dtype=float), np.nan)
                ok = np.isfinite(v)
                if not ok.any():
                    continue
                i_lo = int(np.argmin(np.where(ok, v, np.inf)))
                i_hi = int(np.argmax(np.where(ok, v, -np.inf)))
                lo = (float(v[i_lo]), chunk.start + i_lo)
                hi = (float(v[i_hi]), chunk.start + i_hi)
                cur = s["figs"].get(f)
                if cur is None:
                    s["figs"][f] = [lo, hi]
                else:
                    if lo[0] < cur[0][0]:
                        cur[0] = lo
                    if hi[0] > cur[1][0]:
                        cur[1] = hi
            if line and stab.size:  # where the stability changes along the line
                prev = self.last.get(key)
                if prev is not None and stab[0] != prev[0]:
                    s["changes"].append((prev[1], chunk.start, prev[0], int(stab[0])))
                for i in np.flatnonzero(stab[1:] != stab[:-1]):
                    a = chunk.start + int(i)
                    s["changes"].append((a, a + 1, int(stab[i]), int(stab[i + 1])))
                self.last[key] = (int(stab[-1]), chunk.start + stab.size - 1)
        h = chunk.handling
        if h is not None:
            for lk in ("dutch_roll", "roll", "spiral", "roll_spiral", "overall"):
                v = np.asarray(getattr(h, lk))
                self.levels.setdefault(lk, set()).update(int(x) for x in np.unique(v[v > 0]))

    def as_dict(self) -> dict:
        """The summary as plain data (for JSON)."""
        out: dict = {"patterns": self.kinds, "renamed_points": self.renamed, "modes": {}}
        for key, s in self.modes.items():
            d: dict = {"points": s["points"], "unstable_points": s["unstable"]}
            for f, _sym, unit in self.FIGS:
                if f in s["figs"]:
                    (lo, ilo), (hi, ihi) = s["figs"][f]
                    d[f] = {
                        "min": _json_value(lo),
                        "min_at": self.plan.describe_point(ilo),
                        "max": _json_value(hi),
                        "max_at": self.plan.describe_point(ihi),
                        "unit": unit,
                    }
            d["stability_changes"] = [
                {
                    "between": self.plan.describe_point(a),
                    "and": self.plan.describe_point(b),
                    "from": STABILITY.get(x, "absent"),
                    "to": STABILITY.get(y, "absent"),
                }
                for a, b, x, y in s["changes"]
            ]
            out["modes"][key] = d
        if self.levels:
            out["levels"] = {k: sorted(v) for k, v in self.levels.items()}
        return out


# ------------------------------------------------------------------------------------------------
# Writers
# ------------------------------------------------------------------------------------------------


@contextlib.contextmanager
def _open_output(output: str | None, inputs: tuple):
    """stdout, or ``output`` through the one writer (:func:`flightmech_cli.output.open_output`)."""
    with open_output(output, inputs=inputs) as fh:
        yield fh


def _json_value(v):
    if isinstance(v, float):
        if v != v:
            return None
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
    return v


def _json_points(rows, header: list[str], n_param: int) -> list[dict]:
    """Group the (point, mode) rows of a chunk into one record per point."""
    points: list[dict] = []
    mode_i = header.index("mode")
    for row in rows:
        if not points or points[-1]["point"] != row[0]:
            rec = {"point": row[0]}
            for k in range(n_param):
                rec[header[1 + k]] = _json_value(row[1 + k])
            rec["alpha_e_deg"] = row[1 + n_param]
            rec["pattern"] = row[mode_i + 2]
            rec["tracked"] = row[mode_i + 3]
            if "level_overall" in header:
                rec["level_overall"] = row[header.index("level_overall")]
            rec["modes"] = {}
            points.append(rec)
        key = row[mode_i]
        fig = {}
        for h, v in zip(header[mode_i + 1 :], row[mode_i + 1 :], strict=True):
            if h in ("pattern", "tracked", "level_overall"):
                continue
            fig[h] = _json_value(v)
        points[-1]["modes"][key] = fig
    return points


# ------------------------------------------------------------------------------------------------
# Progress bar
# ------------------------------------------------------------------------------------------------


class _Progress:
    """A rich progress bar on stderr, started only when stderr is a terminal and the sweep is
    expected to take longer than :data:`PROGRESS_AFTER`."""

    def __init__(self, total: int):
        self.total = total
        self.t0 = time.perf_counter()
        self.bar = None
        self.task = None
        self.enabled = sys.stderr.isatty()

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or done >= total:
            if self.bar is not None:
                self.bar.update(self.task, completed=done)
            return
        if self.bar is None:
            elapsed = time.perf_counter() - self.t0
            if elapsed * total / max(done, 1) < PROGRESS_AFTER:
                return
            from rich.console import Console
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeRemainingColumn,
            )

            self.bar = Progress(
                TextColumn("sweep"),
                BarColumn(),
                MofNCompleteColumn(),
                TimeRemainingColumn(),
                console=Console(file=sys.stderr),
                transient=True,
            )
            self.bar.start()
            self.task = self.bar.add_task("sweep", total=total)
        self.bar.update(self.task, completed=done)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.stop()


# ------------------------------------------------------------------------------------------------
# The command
# ------------------------------------------------------------------------------------------------


def sweep(
    file: FileArg,
    load_factor: SweepLoadFactorOpt = None,
    mach: SweepMachOpt = None,
    speed: SweepSpeedOpt = None,
    altitude: SweepAltitudeOpt = None,
    set_: SetOpt = None,
    condition: ConditionFileOpt = None,
    density: DensityOpt = None,
    alpha: AlphaOpt = None,
    theta: ThetaOpt = None,
    g: GravityOpt = None,
    aircraft_class: ClassOpt = None,
    category: CategoryOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
    plot: PlotOpt = None,
) -> None:
    """The modes over a range of a parameter, or a grid of two: the roots, the figures of every
    mode and the MIL-F-8785C Levels at each point, with the names kept along the sweep.

    Parameters: --load-factor, --mach, --speed, --altitude and --set PATH=... take a value or
    START:STOP:COUNT (e.g. -n -1:6:71). CSV: one row per point and mode (point, the parameters
    with unit suffixes, mode, sigma_1_s, zeta, t_half_s, ..., level). JSON: one record per point.
    The table shows a summary and up to 41 points; --plot FILE.png draws the root locus.
    """
    from flightmech import handling as hq
    from flightmech.sweeps import plan_sweep

    fmt = check_format(fmt)
    if plot is not None and Path(plot).suffix.lower() not in PLOT_SUFFIXES:
        raise InputError(
            Problem(
                f"unsupported figure type (expected a .png or .svg file, got {plot!r})", "--plot"
            )
        )
    cls = _option_checked(aircraft_class, "--class", hq.normalise_class)
    cat = _option_checked(category, "--category", hq.normalise_category)
    axes = _axes(load_factor, mach, speed, altitude, set_)
    if not any(a.size > 1 for a in axes):
        raise InputError(
            Problem(
                "nothing to sweep (expected START:STOP:COUNT for --load-factor, --mach, --speed, "
                "--altitude or --set PATH=..., e.g. fm sweep mirage.yaml -n -1:6:71)",
                "--load-factor",
            )
        )
    base = load(file).aircraft
    cond_axes = {a.name: a for a in axes if not a.is_field}
    spec = condition_spec(
        base,
        ConditionOptions(
            condition,
            _first_text(cond_axes["altitude"]) if "altitude" in cond_axes else None,
            _first_text(cond_axes["mach"]) if "mach" in cond_axes else None,
            _first_text(cond_axes["speed"]) if "speed" in cond_axes else None,
            density,
            alpha,
            theta,
            _first_text(cond_axes["load_factor"]) if "load_factor" in cond_axes else None,
            g,
        ),
    )
    check_outputs({"--output": output, "--plot": plot}, (file,))
    plan = plan_sweep(file, axes, spec, aircraft_class=cls, category=cat)
    seen = {str(w) for w in load_aircraft_warnings(file)}
    for w in plan.fields.warnings:
        if str(w) not in seen:
            print(str(w), file=sys.stderr)

    cols = _Columns(plan)
    header = cols.header()
    summary = _Summary(plan)
    sampler = _Sampler(plan) if plot else None
    stride = max(1, math.ceil(plan.size / TABLE_ROWS)) if fmt == "table" else 0
    shown: list = []
    progress = _Progress(plan.size)
    try:
        if fmt == "table":
            for chunk in plan.run(progress):
                summary.add(chunk)
                if sampler:
                    sampler.add(chunk)
                shown.extend(_sampled_rows(chunk, plan, stride))
            progress.close()
            _emit_table(plan, file, base, summary, shown, stride, output)
        else:
            # the first chunk is computed before anything is written: a sweep that fails at once
            # (no trim, a condition out of range) leaves stdout empty, not a lone header
            chunks = plan.run(progress)
            head = next(chunks, None)
            with _open_output(output, (file,)) as fh:
                if fmt == "csv":
                    fh.write(",".join(header) + "\n")
                else:
                    fh.write(_json_head(plan, file, header))
                first = True
                for chunk in itertools.chain([] if head is None else [head], chunks):
                    summary.add(chunk)
                    if sampler:
                        sampler.add(chunk)
                    columns = _chunk_columns(chunk, plan, cols)
                    if fmt == "csv":
                        fh.write(_csv_text(columns))
                    else:
                        for rec in _json_points(_rows(columns), header, len(cols.param)):
                            fh.write(("" if first else ",\n") + json.dumps(rec, ensure_ascii=False))
                            first = False
                if fmt == "json":
                    fh.write(
                        '\n  ],\n  "summary": '
                        + json.dumps(summary.as_dict(), ensure_ascii=False)
                        + "\n}\n"
                    )
            progress.close()
    finally:
        progress.close()
    if sampler:
        from flightmech.sweeps import plot_sweep

        plot_sweep(sampler.data(), plot, title=f"{base.name}: sweep of {_axes_text(plan)}")
        print(f"figure written to {plot}", file=sys.stderr)


def load_aircraft_warnings(file: str):
    """Warnings of the file itself (already printed by :func:`load`)."""
    from flightmech.loader import load_aircraft

    try:
        return load_aircraft(file).warnings
    except InputError:
        return ()


def _axes_text(plan) -> str:
    parts = []
    for a in plan.axes:
        lo, hi = float(a.values[0]), float(a.values[-1])
        unit = f" {a.unit}" if a.unit else ""
        parts.append(f"{a.symbol} {lo:.6g} to {hi:.6g}{unit} ({a.size} points)")
    return " × ".join(parts)


def _json_head(plan, file: str, header: list[str]) -> str:
    head = {
        "title": f"fm sweep: {plan.aircraft.name}",
        "file": file,
        "parameters": [
            {
                "name": a.name,
                "symbol": a.symbol,
                "unit": a.unit,
                "start": float(a.values[0]),
                "stop": float(a.values[-1]),
                "count": a.size,
                "method": (
                    plan.fields.methods[[x for x in plan.axes if x.is_field].index(a)]
                    if a.is_field
                    else "vectorised condition"
                ),
            }
            for a in plan.axes
        ],
        "points_total": plan.size,
        "handling": (
            {"class": plan.aircraft_class, "category": plan.category}
            if plan.aircraft_class
            else None
        ),
        "units": {h: _unit_of(h) for h in header},
    }
    text = json.dumps(head, indent=2, ensure_ascii=False)
    return text[: text.rfind("}")].rstrip() + ',\n  "points": [\n'


def _unit_of(column: str) -> str:
    for _k, name, _l, unit in METRIC_COLUMNS:
        if column == name + _suffix(unit):
            return unit
    return {"alpha_e_deg": "deg", "eigenvalue_re_1_s": "1/s", "eigenvalue_im_1_s": "1/s"}.get(
        column, ""
    )


def _sampled_rows(chunk, plan, stride: int) -> list:
    """Rows of the table of points: every ``stride``-th point and the last."""
    import numpy as np

    flat = chunk.start + np.arange(chunk.size)
    pick = np.flatnonzero((flat % stride == 0) | (flat == plan.size - 1))
    if not pick.size:
        return []
    b = chunk.batch
    out = []
    modes = {key: fig for key, _mask, fig in _mode_rows(chunk)}
    for i in pick:
        row = {"point": int(flat[i]) + 1}
        for a in plan.axes:
            row[a.key] = float(chunk.parameters[a.key][i])
        row["alpha_e"] = math.degrees(float(chunk.alpha[i]))
        row["pattern"] = str(b.kind[i])
        for key, fig in modes.items():
            if fig["present"][i]:
                row[key] = _root_text(complex(fig["eigenvalue"][i]))
                if key == "dutch_roll":
                    row["zeta_dr"] = float(fig["zeta"][i])
                    row["omega_n_dr"] = float(fig["omega_n"][i])
        if chunk.handling is not None:
            row["level"] = int(chunk.handling.overall[i])
        row["tracked"] = not bool(chunk.renamed[i])
        out.append(row)
    return out


def _label(key: str) -> str:
    """Display name of a mode key (``root_2`` -> ``root 2 (not named)``)."""
    from flightmech.sweeps import MODE_LABELS

    if key in MODE_LABELS:
        return MODE_LABELS[key]
    return key.replace("_", " ") + " (not named)"


def _root_text(z: complex) -> str | float:
    """A real root as a number, a pair as ``u±vi`` (4 significant digits)."""
    if z.imag == 0:
        return z.real
    return f"{z.real:.4g}±{abs(z.imag):.4g}i"


def _emit_table(plan, file, base, summary: _Summary, shown: list, stride: int, output) -> None:
    from ..output import Column, Report, Table, emit

    s = summary.as_dict()
    header = [("file", file), *conventions_lines(base)]
    grid = f": {plan.size} points" if len(plan.axes) > 1 else ""
    header.append(("sweep", _axes_text(plan) + grid))
    for a, method in zip([x for x in plan.axes if x.is_field], plan.fields.methods, strict=True):
        how = (
            "model fields interpolated exactly between two loads (affine in the value)"
            if method == "interpolated"
            else "file rebuilt at each value (the model is not affine in it)"
        )
        header.append((a.name, how))
    for a in plan.fixed:
        v = a.texts[0] if a.is_field else f"{float(a.values[0]):.6g} {a.unit}".strip()
        header.append(("fixed", f"{a.symbol} = {v}"))
    header.append(("patterns", ", ".join(f"{k} {v}" for k, v in sorted(s["patterns"].items()))))
    if plan.aircraft_class:
        header.append(("MIL-F-8785C", f"class {plan.aircraft_class}, category {plan.category}"))

    rows = []
    mode_notes: list[str] = []
    for key, m in s["modes"].items():
        src = summary.modes[key]
        label = _label(key)
        oscillates = "period" in src["figs"]
        for f, sym, unit in _Summary.FIGS:
            if f not in src["figs"] or (f in _Summary.OSCILLATORY and not oscillates):
                continue
            (lo, ilo), (hi, ihi) = src["figs"][f]
            rows.append(
                [label, sym, unit, lo, plan.describe_point(ilo), hi, plan.describe_point(ihi)]
            )
            label = ""
        lk = {"dutch_roll_slow": "dutch_roll", "dutch_roll_fast": "dutch_roll"}.get(key, key)
        levels = s.get("levels", {}).get(lk)
        extra = f"{m['unstable_points']} of {m['points']} points unstable"
        if levels:
            extra += "; Level " + ", ".join(LEVEL_TEXT[x] for x in levels)
        mode_notes.append(f"{_label(key)}: {extra}")
    summary_cols = [
        Column("mode"),
        Column("quantity"),
        Column("unit"),
        Column("min"),
        Column("min_at", "at"),
        Column("max"),
        Column("max_at", "at"),
    ]
    notes = list(mode_notes)
    if plan.aircraft_class and "overall" in s.get("levels", {}):
        notes.append(
            "overall Level over the sweep: "
            + ", ".join(LEVEL_TEXT[x] for x in s["levels"]["overall"])
            + " (>3: worse than Level 3)"
        )
    for key, m in s["modes"].items():
        for ch in m["stability_changes"]:
            notes.append(
                f"{_label(key)}: {ch['from']} -> {ch['to']} between {ch['between']} and {ch['and']}"
            )
    if s["renamed_points"]:
        notes.append(
            f"{s['renamed_points']} point(s) where the roots regrouped: names from the "
            "classifier there, not carried along the tracks"
        )
    tables = [Table("summary", "Modes over the sweep", summary_cols, rows, notes)]
    present = [
        k
        for k in (
            "spiral",
            "roll",
            "roll_spiral",
            "dutch_roll",
            "dutch_roll_slow",
            "dutch_roll_fast",
        )
        if k in s["modes"]
    ]
    pcols = [Column("point")]
    pcols += [Column(a.key, a.symbol, a.unit) for a in plan.axes]
    pcols += [Column("alpha_e", "α_e", "deg", 4)]
    if len(s["patterns"]) > 1:
        pcols.append(Column("pattern"))
    short = {
        "spiral": "spiral",
        "roll": "roll",
        "roll_spiral": "roll-spiral",
        "dutch_roll": "dutch roll",
        "dutch_roll_slow": "DR slow",
        "dutch_roll_fast": "DR fast",
    }
    pcols += [Column(k, short[k], "1/s", 4) for k in present]
    if "dutch_roll" in present:
        pcols += [Column("zeta_dr", "ζ_DR", "", 4), Column("omega_n_dr", "ω_n DR", "rad/s", 4)]
    if plan.aircraft_class:
        pcols.append(Column("level", "Level"))
    prow = []
    for r in shown:
        row = [r.get(c.name) for c in pcols]
        if "level" in r:
            row[-1] = LEVEL_TEXT[r["level"]] or "—"
        prow.append(row)
    pnotes = []
    if stride > 1:
        pnotes.append(
            f"every {stride}-th point shown (of {plan.size}); --format csv gives them all"
        )
    tables.append(Table("points", "Points", pcols, prow, pnotes))
    report = Report(f"fm sweep: {plan.aircraft.name}", header=header, tables=tables)
    emit(report, "table", output, inputs=(file,))


class _Sampler:
    """What the figure needs, from every k-th point."""

    def __init__(self, plan):
        self.plan = plan
        self.stride = max(1, math.ceil(plan.size / PLOT_POINTS))
        self.parts: list[dict] = []

    def add(self, chunk) -> None:
        import numpy as np

        flat = chunk.start + np.arange(chunk.size)
        pick = flat % self.stride == 0
        part = {"params": {k: v[pick] for k, v in chunk.parameters.items()}}
        part["index"] = [i[pick] for i in chunk.index]
        part["modes"] = {}
        for key, _mask, fig in _mode_rows(chunk):
            part["modes"][key] = {
                k: np.asarray(fig[k])[pick]
                for k in (
                    "eigenvalue",
                    "zeta",
                    "omega_n",
                    "period",
                    "time_to_half",
                    "time_to_double",
                    "present",
                )
            }
        part["roots"] = chunk.batch.classes.roots[pick]
        self.parts.append(part)

    def data(self):
        import numpy as np

        from flightmech.sweeps import SweepPlotData

        params = {
            k: np.concatenate([p["params"][k] for p in self.parts]) for k in self.parts[0]["params"]
        }
        keys = []
        for p in self.parts:
            keys += [k for k in p["modes"] if k not in keys]
        n = sum(p["roots"].shape[0] for p in self.parts)
        modes = {}
        for key in keys:
            cols = {}
            for f in (
                "eigenvalue",
                "zeta",
                "omega_n",
                "period",
                "time_to_half",
                "time_to_double",
                "present",
            ):
                vals = []
                for p in self.parts:
                    m = p["roots"].shape[0]
                    if key in p["modes"]:
                        vals.append(p["modes"][key][f])
                    elif f == "present":
                        vals.append(np.zeros(m, dtype=bool))
                    else:
                        vals.append(
                            np.full(m, np.nan, dtype=complex if f == "eigenvalue" else float)
                        )
                cols[f] = np.concatenate(vals)
            modes[key] = cols
        assert n == next(iter(params.values())).size
        return SweepPlotData(
            axes=self.plan.axes,
            parameters=params,
            roots=np.concatenate([p["roots"] for p in self.parts]),
            modes=modes,
        )


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)
