"""The words of ``fm sweep``: CSV columns, the JSON head, the summary and the tables.

Everything here is built from the facts of :class:`flightmech.sweeps.SweepChunk` (arrays) and the
mode registry; nothing is computed that the core does not give.
"""

from __future__ import annotations

import json
import math

import numpy as np

from flightmech.registry import PAIR_FIGURES, Stability, figure_applies, unnamed_key

from ..output import STABILITY_WORDS, mode_label

TABLE_ROWS = 41
"""Most points shown in the table of points (the CSV has all)."""
PLOT_POINTS = 200_000
"""Most points kept for the figure (a larger sweep is drawn from every k-th point)."""

LEVEL_TEXT = {0: "", 1: "1", 2: "2", 3: "3", 4: ">3"}
STABILITY_TEXT = STABILITY_WORDS


label = mode_label
"""Display name of a mode key: the registry's name, ``root 2`` for an unnamed root (the same
label as ``fm modes``)."""


def mode_rows(chunk) -> list[tuple[str, np.ndarray, dict]]:
    """(key, per-point mask, figures) of each mode present in a chunk, in row order: the named
    modes in registry order, then at points where nothing is named each real root and the upper
    root of each pair (``root_k``, k the slot)."""
    from flightmech.modal import mode_metrics
    from flightmech.sweeps import MODE_KEYS_LATERAL

    out = []
    for key in MODE_KEYS_LATERAL:
        m = chunk.mode(key)
        if m["present"].any():
            out.append((key, m["present"], m))
    c = chunk.batch.classes
    unnamed = ~(
        c.has_spiral_roll | c.has_roll_spiral | c.dutch_roll_oscillatory | c.dutch_roll_real
    )
    if unnamed.any():
        mm = mode_metrics(c.roots, chunk.batch.metrics.phi_beta)
        for slot in range(4):
            mask = unnamed & (c.roots[:, slot].imag >= 0)
            if mask.any():
                fig = {k: getattr(mm, k)[:, slot] for k in mm.__dataclass_fields__}
                fig["present"] = mask
                out.append((unnamed_key(slot + 1), mask, fig))
    return out


def axes_text(plan, units=None) -> str:
    """``n -1 to 6 (71 points) × M 0.5 to 0.9 (5 points)`` (values in ``units``, default SI); a
    field stated in another unit also as stated (``Ix 948 to 949 slug*ft^2 = 1285.32 to 1286.67
    kg*m^2``)."""
    return " × ".join(f"{a.symbol} {range_text(a, units)} ({a.size} points)" for a in plan.axes)


def range_text(a, units=None) -> str:
    """``0.5 to 0.9``, ``1285.32 to 1286.67 kg*m^2`` (in ``units``, default SI); a field stated
    in another unit first as stated: ``948 to 949 slug*ft^2 = 1285.32 to 1286.67 kg*m^2``."""
    f = units.factor(a.unit) if units is not None else 1.0
    lo, hi = float(a.values[0]) * f, float(a.values[-1]) * f
    shown = units.unit_of(a.unit) if units is not None else a.unit
    text = f"{lo:.6g} to {hi:.6g}" + (f" {shown}" if a.unit else "")
    if a.is_field and a.stated is not None and a.stated_unit not in ("", shown):
        s0, s1 = float(a.stated[0]), float(a.stated[-1])
        text = f"{s0:.6g} to {s1:.6g} {a.stated_unit} = {text}"
    return text


# ------------------------------------------------------------------------------------------------
# CSV and JSON
# ------------------------------------------------------------------------------------------------


class CsvColumns:
    """The per-point, per-mode columns of a sweep (CSV names = JSON keys, with units)."""

    def __init__(self, plan, units=None):
        from flightmech.sweeps import figure_columns
        from flightmech.unitsystem import SI

        self.plan = plan
        self.graded = plan.aircraft_class is not None
        self.figures = figure_columns()
        self.system = units or SI  # the unit system of the parameters' columns

    def _key(self, a) -> str:
        return self.system.convert_key(a.key, None)[0]

    def header(self) -> list[str]:
        h = ["point", *(self._key(a) for a in self.plan.axes), "alpha_e_deg", "mode", "name"]
        h += ["pattern", "tracked", "root_re_1_s", "root_im_1_s"]
        h += [col for _k, col, _u in self.figures] + ["stability"]
        return h + (["level", "level_overall"] if self.graded else [])

    def units(self) -> dict[str, str]:
        """The unit of every column ("" for none)."""
        out = {h: "" for h in self.header()}
        out.update({self._key(a): self.system.unit_of(a.unit) for a in self.plan.axes})
        out.update(alpha_e_deg="deg", root_re_1_s="1/s", root_im_1_s="1/s")
        out.update({col: unit for _k, col, unit in self.figures})
        return out

    def values(self, chunk) -> list[np.ndarray]:
        """The (point, mode) rows of a chunk as columns, sorted by point then mode."""
        from flightmech.modal import KINDS
        from flightmech.sweeps import figure, mode_level_key

        levels = chunk.levels()
        groups = mode_rows(chunk)
        idx = [np.flatnonzero(mask) for _k, mask, _f in groups]
        point = np.concatenate(idx) if idx else np.zeros(0, dtype=int)
        rank = np.concatenate([np.full(i.size, r) for r, i in enumerate(idx)]) if idx else point
        order = np.lexsort((rank, point))
        point = point[order]

        def per(fn) -> np.ndarray:  # one value array per mode, picked and put in row order
            parts = [np.asarray(fn(k, f))[i] for (k, _m, f), i in zip(groups, idx, strict=True)]
            return np.concatenate(parts)[order] if parts else np.zeros(0)

        out = [chunk.start + point + 1]
        out += [
            np.asarray(chunk.parameters[a.name], dtype=float)[point] * self.system.factor(a.unit)
            for a in self.plan.axes
        ]
        out.append(np.degrees(chunk.alpha)[point])
        keys = [k for k, _m, _f in groups]
        rank = rank[order]
        out.append(np.asarray(keys, dtype=object)[rank])
        out.append(np.asarray([label(k) for k in keys], dtype=object)[rank])
        out.append(np.asarray(KINDS, dtype=object)[chunk.kind][point])
        out.append(chunk.tracked[point])
        ev = per(lambda k, f: f["eigenvalue"])
        out += [ev.real, ev.imag]
        stab = per(lambda k, f: f["stability"]).astype(int)
        for key, _col, _unit in self.figures:  # an empty cell where it does not apply, as fm modes
            values = per(lambda k, f, key=key: np.asarray(figure(f, key), dtype=float))
            out.append(np.where(figure_applies(key, ev.imag != 0, stab), values, np.nan))
        words = [STABILITY_TEXT[Stability(x)] for x in (-1, 0, 1)]
        out.append(np.asarray(words, dtype=object)[stab + 1])
        if levels is not None:
            none = np.zeros(chunk.size, dtype=int)
            out.append(per(lambda k, f: levels.get(mode_level_key(k) or "", none)).astype(int))
            out.append(levels["overall"][point])
        return out


def json_head(plan, file: str, columns: CsvColumns) -> str:
    """The JSON document up to its list of points (the plan's record, the file, the units)."""
    head = {"file": file, **plan.to_dict(), "units": columns.units()}
    system = columns.system
    for par in head.get("parameters", []):  # the parameters in the columns' unit system
        f, unit = system.factor(par.get("unit", "")), par.get("unit", "")
        par.update({k: par[k] * f for k in ("start", "stop") if isinstance(par.get(k), float)})
        par.update(key=system.convert_key(par["key"], None)[0], unit=system.unit_of(unit))
    text = json.dumps(head, indent=2, ensure_ascii=False, allow_nan=False)
    return text[: text.rfind("}")].rstrip() + ',\n  "points": [\n'


# ------------------------------------------------------------------------------------------------
# Summary (accumulated chunk by chunk)
# ------------------------------------------------------------------------------------------------

SUMMARY_FIGURES = ("sigma", "omega_n", "zeta", "period", "t_half", "t_double")
OSCILLATORY = PAIR_FIGURES


class Summary:
    """Ranges of the figures of each mode (with where they occur), where the stability of a
    mode changes along a line, the patterns, the tracked points and the Levels met."""

    def __init__(self, plan):
        self.plan = plan
        self.modes: dict[str, dict] = {}
        self.kinds: dict[str, int] = {}
        self.tracked = 0
        self.levels: dict[str, set] = {}
        self.last: dict[str, tuple] = {}  # mode -> (stability, flat index) at the last point
        self.beyond = 0  # points outside the lift model's range (flightmech.liftrange)
        self.beyond_first: int | None = None
        self.beyond_last: int | None = None
        self.cl_max: tuple[float, int] | None = None
        self.limit: str | None = None

    def add(self, chunk) -> None:
        from flightmech.modal import KINDS

        for k, n in zip(*np.unique(chunk.kind, return_counts=True), strict=True):
            self.kinds[KINDS[k]] = self.kinds.get(KINDS[k], 0) + int(n)
        self.tracked += int(chunk.tracked.sum())
        for key, mask, fig in mode_rows(chunk):
            self._add_mode(chunk, key, mask, fig)
        levels = chunk.levels()
        for lk, v in (levels or {}).items():
            self.levels.setdefault(lk, set()).update(int(x) for x in np.unique(v[v > 0]))
        if chunk.longitudinal is None and chunk.lift is not None:
            self._add_lift(chunk.lift, chunk.start)

    def _add_lift(self, lift, start: int) -> None:
        """The points of a chunk outside the lift model's range (``lift``: its LiftRange)."""
        self.limit = lift.limit
        beyond = np.flatnonzero(np.asarray(lift.beyond, dtype=bool))
        if beyond.size:
            self.beyond += int(beyond.size)
            if self.beyond_first is None:
                self.beyond_first = start + int(beyond[0])
            self.beyond_last = start + int(beyond[-1])
        cl = np.asarray(lift.CL_e, dtype=float)
        i = int(np.argmax(cl))
        if self.cl_max is None or cl[i] > self.cl_max[0]:
            self.cl_max = (float(cl[i]), start + i)

    def lift_note(self, units=None) -> str | None:
        """The points outside the lift model's range in words (None when there are none)."""
        if not self.beyond:
            return None
        where = _point_text(self.plan, self.beyond_first, units)
        if self.beyond_last != self.beyond_first:
            where += " … " + _point_text(self.plan, self.beyond_last, units)
        cl, at = self.cl_max
        both = self.plan.aircraft.longitudinal is not None
        consequence = CONSEQUENCE.replace(
            "longitudinal", "lateral and longitudinal" if both else "lateral"
        )
        column = " (lift_beyond in the CSV and JSON)" if both else ""
        return (
            f"lift: {self.beyond} of {self.plan.size} points outside the lift model's range "
            f"({LIFT_LIMIT_WORDS[self.limit]}), {where}; CL_e up to {cl:.4g} at "
            f"{_point_text(self.plan, at, units)}: {consequence}{column}"
        )

    def lift_dict(self) -> dict | None:
        """The lift model's range over the sweep as plain data (None without a lift model)."""
        from flightmech.facts import json_value

        if self.limit is None:
            return None
        lift = {"limit": self.limit, "points_beyond": self.beyond}
        if self.beyond_first is not None:
            lift.update(first_beyond=self.plan.point(self.beyond_first))
            lift.update(last_beyond=self.plan.point(self.beyond_last))
        if self.cl_max is not None:
            lift.update(
                CL_e_max=json_value(self.cl_max[0]), CL_e_max_at=self.plan.point(self.cl_max[1])
            )
        return lift

    def _add_mode(self, chunk, key: str, mask: np.ndarray, fig: dict) -> None:
        from flightmech.sweeps import figure

        s = self.modes.setdefault(key, {"points": 0, "unstable": 0, "changes": [], "figs": {}})
        s["points"] += int(mask.sum())
        stab = np.where(mask, fig["stability"], -2)
        s["unstable"] += int((stab == 1).sum())
        for f in SUMMARY_FIGURES:
            v = np.where(mask, np.asarray(figure(fig, f), dtype=float), np.nan)
            ok = np.isfinite(v)
            if not ok.any():
                continue
            i_lo = int(np.argmin(np.where(ok, v, np.inf)))
            i_hi = int(np.argmax(np.where(ok, v, -np.inf)))
            lo, hi = (float(v[i_lo]), chunk.start + i_lo), (float(v[i_hi]), chunk.start + i_hi)
            cur = s["figs"].setdefault(f, [lo, hi])
            cur[0] = lo if lo[0] < cur[0][0] else cur[0]
            cur[1] = hi if hi[0] > cur[1][0] else cur[1]
        if len(self.plan.axes) == 1 and stab.size:  # where the stability changes along the line
            prev = self.last.get(key)
            if prev is not None and stab[0] != prev[0]:
                s["changes"].append((prev[1], chunk.start, prev[0], int(stab[0])))
            for i in np.flatnonzero(stab[1:] != stab[:-1]):
                a = chunk.start + int(i)
                s["changes"].append((a, a + 1, int(stab[i]), int(stab[i + 1])))
            self.last[key] = (int(stab[-1]), chunk.start + stab.size - 1)

    def as_dict(self) -> dict:
        """The summary as plain data (for JSON): numbers in SI, points by their parameters."""
        from flightmech.facts import json_value

        out: dict = {"patterns": self.kinds, "tracked_points": self.tracked, "modes": {}}
        where = self.plan.point
        for key, s in self.modes.items():
            d: dict = {"points": s["points"], "unstable_points": s["unstable"]}
            for f in (f for f in SUMMARY_FIGURES if f in s["figs"]):  # not the order first seen
                (lo, ilo), (hi, ihi) = s["figs"][f]
                d[f] = {"min": json_value(lo), "min_at": where(ilo)}
                d[f].update(max=json_value(hi), max_at=where(ihi))
            d["stability_changes"] = [
                {"between": where(a), "and": where(b), "from": _stab(x), "to": _stab(y)}
                for a, b, x, y in s["changes"]
            ]
            out["modes"][key] = d
        if self.levels:
            out["levels"] = {k: sorted(v) for k, v in self.levels.items()}
        lift = self.lift_dict()
        if lift is not None:
            out["lift_range"] = lift
        return out


def _stab(x: int) -> str:
    return Stability(x).name.lower() if x in (-1, 0, 1) else "absent"


# ------------------------------------------------------------------------------------------------
# The table
# ------------------------------------------------------------------------------------------------


class Shown:
    """The rows of the table of points: every k-th point and the last."""

    def __init__(self, plan):
        self.plan = plan
        self.stride = max(1, math.ceil(plan.size / TABLE_ROWS))
        self.rows: list[dict] = []

    def add(self, chunk) -> None:
        from flightmech.modal import KINDS

        flat = chunk.start + np.arange(chunk.size)
        pick = np.flatnonzero((flat % self.stride == 0) | (flat == self.plan.size - 1))
        modes = {key: fig for key, _mask, fig in mode_rows(chunk)}
        levels = chunk.levels()
        for i in pick:
            row: dict = {"point": int(flat[i]) + 1}
            row.update({a.key: float(chunk.parameters[a.name][i]) for a in self.plan.axes})
            row["alpha_e"] = math.degrees(float(chunk.alpha[i]))
            row["pattern"] = KINDS[int(chunk.kind[i])]
            for key, fig in modes.items():
                if fig["present"][i]:
                    row[key] = _root_text(complex(fig["eigenvalue"][i]))
                    if key == "dutch_roll":
                        row["zeta_dr"] = float(fig["zeta"][i])
                        row["omega_n_dr"] = float(fig["omega_n"][i])
            if levels is not None:
                row["level"] = LEVEL_TEXT[int(levels["overall"][i])] or "—"
            row["tracked"] = "tracked" if chunk.tracked[i] else ""
            self.rows.append(row)


def _root_text(z: complex) -> str | float:
    """A real root as a number, a pair as ``u±vi`` (4 significant digits)."""
    if z.imag == 0:
        return z.real
    return f"{z.real:.4g}±{abs(z.imag):.4g}i"


def _point_text(plan, flat: int, units=None) -> str:
    """:meth:`SweepPlan.describe_point` with the values in ``units`` (``V = 820.21 ft/s``)."""
    if units is None or units.is_si:
        return plan.describe_point(flat)
    by_name = {a.name: a for a in plan.axes}
    parts = []
    for k, v in plan.point(flat).items():
        unit = by_name[k].unit
        shown = f" {units.unit_of(unit)}" if unit else ""
        parts.append(f"{by_name[k].symbol} = {units.convert(v, unit):.6g}{shown}")
    return ", ".join(parts) or "the single point"


def _header(
    plan, file: str, base, summary: Summary, conventions="notes", units=None
) -> list[tuple[str, str]]:
    from ..common import conventions_lines, sweep_alpha_lines

    header = [("file", file), *conventions_lines(base, conventions)]
    grid = f": {plan.size} points" if len(plan.axes) > 1 else ""
    header.append(("sweep", axes_text(plan, units) + grid))
    header += sweep_alpha_lines(plan.condition, tuple(a.name for a in plan.axes))
    for a in plan.axes:
        if a.is_field:
            how = {
                "interpolated": "model fields interpolated through a few loads of the file "
                "(checked against loads inside the range)",
                "piecewise": "model fields interpolated piecewise through loads of the file "
                "(the range halved where one polynomial does not fit)",
                "rebuilt": "file rebuilt at each value",
            }[plan.method(a)]
            header.append((a.name, how))
    for a in plan.fixed:
        v = a.texts[0] if a.is_field else f"{float(a.values[0]):.6g} {a.unit}".strip()
        header.append(("fixed", f"{a.symbol} = {v}"))
    header.append(("patterns", ", ".join(f"{k} {v}" for k, v in sorted(summary.kinds.items()))))
    if plan.aircraft_class:
        phase = plan.aircraft.handling.flight_phase
        text = f"class {plan.aircraft_class}, category {plan.category}"
        header.append(("MIL-F-8785C", text + (f", Flight Phase {phase}" if phase else "")))
    return header


def _summary_table(plan, summary: Summary, units=None):
    from flightmech.registry import figure_info
    from flightmech.sweeps import mode_level_key

    from ..output import Column, Table

    rows, notes = [], []
    symbols = {f: (figure_info(f).symbol, figure_info(f).unit) for f in SUMMARY_FIGURES}
    for key, src in summary.modes.items():
        name = label(key)
        oscillates = "period" in src["figs"]
        for f in SUMMARY_FIGURES:
            if f not in src["figs"] or (f in OSCILLATORY and not oscillates):
                continue
            (lo, ilo), (hi, ihi) = src["figs"][f]

            def at(i):
                return _point_text(plan, i, units)

            rows.append([name, *symbols[f], lo, at(ilo), hi, at(ihi)])
            name = ""
        extra = f"{src['unstable']} of {src['points']} points unstable"
        met = summary.levels.get(mode_level_key(key) or "")
        if met:
            extra += "; Level " + ", ".join(LEVEL_TEXT[x] for x in sorted(met))
        notes.append(f"{label(key)}: {extra}")
    if plan.aircraft_class and "overall" in summary.levels:
        met = ", ".join(LEVEL_TEXT[x] for x in sorted(summary.levels["overall"]))
        notes.append(f"overall Level over the sweep: {met} (>3: worse than Level 3)")
    for key, src in summary.modes.items():
        for a, b, x, y in src["changes"]:
            notes.append(
                f"{label(key)}: {STABILITY_TEXT.get(x, 'absent')} -> "
                f"{STABILITY_TEXT.get(y, 'absent')} between {_point_text(plan, a, units)} and "
                f"{_point_text(plan, b, units)}"
            )
    if summary.tracked:
        notes.append(
            f"{summary.tracked} point(s) where the point alone could not order two roots "
            "(a crossing or coincident roots): their names were carried along the tracks "
            "(tracked in the CSV and JSON)"
        )
    names = ("mode", "quantity", "unit", "min", "min_at", "max", "max_at")
    cols = [Column(n, "at" if n.endswith("_at") else "") for n in names]
    return Table("summary", "Modes over the sweep", cols, rows, notes, key_columns=2)


def table_report(
    plan, file: str, base, summary: Summary, shown: Shown, conventions="notes", units=None
):
    """The report of the table format: the summary and the table of points (``units``: the
    unit system of the parameters, default SI)."""
    from flightmech.sweeps import MODE_KEYS_LATERAL

    from ..output import Column, Report, Table

    present = [k for k in MODE_KEYS_LATERAL if k in summary.modes]
    cols = [Column("point")]
    cols += [Column(a.key, a.symbol, a.unit) for a in plan.axes]
    cols += [Column("alpha_e", "α_e", "deg", 4)]
    if len(summary.kinds) > 1:
        cols.append(Column("pattern"))
    cols += [Column(k, label(k), "1/s", 4) for k in present]
    if "dutch_roll" in present:
        cols += [Column("zeta_dr", "ζ_DR", "", 4), Column("omega_n_dr", "ω_n DR", "rad/s", 4)]
    if plan.aircraft_class:
        cols.append(Column("level", "Level"))
    if summary.tracked:
        cols.append(Column("tracked", "names"))
    rows = [[r.get(c.name) for c in cols] for r in shown.rows]
    notes = []
    if shown.stride > 1:
        notes.append(
            f"every {shown.stride}-th point shown (of {plan.size}); --format csv gives them all"
        )
    keys = 1 + len(plan.axes)  # the point and its parameters: kept in each part of a split table
    points = Table("points", "Points", cols, rows, notes, key_columns=keys)
    tables = [_summary_table(plan, summary, units), points]
    note = summary.lift_note(units) if plan.aircraft.longitudinal is None else None
    if note is not None:  # long_table_report adds it for both axes
        tables[0].notes.append(note)
    header = _header(plan, file, base, summary, conventions, units)
    report = Report(f"fm sweep: {plan.aircraft.name}", header=header, tables=tables)
    if units is not None:
        report.units = units
    return report


# ------------------------------------------------------------------------------------------------
# The figure's data
# ------------------------------------------------------------------------------------------------


class Sampler:
    """What the figure needs, from every k-th point: parameters, roots, per-mode figures."""

    FIGURES = ("eigenvalue", "zeta", "period", "t_half", "t_double", "present")

    def __init__(self, plan):
        self.plan = plan
        self.stride = max(1, math.ceil(plan.size / PLOT_POINTS))
        self.parts: list[dict] = []

    def add(self, chunk) -> None:
        from flightmech.sweeps import figure

        pick = (chunk.start + np.arange(chunk.size)) % self.stride == 0
        part = {
            "params": {a.name: chunk.parameters[a.name][pick] for a in self.plan.axes},
            "roots": chunk.batch.classes.roots[pick],
            "modes": {
                key: {f: np.asarray(figure(fig, f))[pick] for f in self.FIGURES}
                for key, _mask, fig in mode_rows(chunk)
            },
        }
        self.parts.append(part)

    def data(self):
        """The sampled points as :class:`flightmech_cli.plots.SweepPlotData`."""
        from ..plots import SweepPlotData

        params = {
            a.name: np.concatenate([p["params"][a.name] for p in self.parts])
            for a in self.plan.axes
        }
        keys = list(dict.fromkeys(k for p in self.parts for k in p["modes"]))
        modes = {}
        for key in keys:
            modes[key] = {
                f: np.concatenate([self._part(p, key, f) for p in self.parts]) for f in self.FIGURES
            }
        roots = np.concatenate([p["roots"] for p in self.parts])
        labels = {k: label(k) for k in keys}
        return SweepPlotData(self.plan.axes, params, roots, modes, labels)

    @staticmethod
    def _part(p: dict, key: str, f: str) -> np.ndarray:
        if key in p["modes"]:
            return p["modes"][key][f]
        m = p["roots"].shape[0]
        if f == "present":
            return np.zeros(m, dtype=bool)
        return np.full(m, np.nan, dtype=complex if f == "eigenvalue" else float)


# ------------------------------------------------------------------------------------------------
# The longitudinal axis (an aircraft with a longitudinal section; flightmech.longsweep)
# ------------------------------------------------------------------------------------------------
#
# A lateral-only file gets the classes above unchanged (the factories below return them); a file
# with a longitudinal section gets the subclasses, which add the short period, the phugoid, their
# Levels and the lift model's range to every format.

from ..lift_words import CONSEQUENCE, LIFT_LIMIT_WORDS  # noqa: E402


def long_mode_rows(chunk) -> list[tuple[str, np.ndarray, dict]]:
    """(key, per-point mask, figures) of each longitudinal mode present in a chunk (registry
    order, then the unnamed roots)."""
    from flightmech.longsweep import KEYS

    lon = chunk.longitudinal
    out = []
    for key in KEYS:
        m = lon.mode(key)
        if m["present"].any():
            out.append((key, m["present"], m))
    return out


def _long_level_text(levels) -> str:
    return ", ".join(LEVEL_TEXT[x] for x in sorted(levels))


class LongCsvColumns(CsvColumns):
    """The CSV rows of both axes: the lateral rows, then each point's longitudinal rows (the
    same columns: ``pattern``, ``level`` and ``level_overall`` of the row's axis), with the
    columns ``axis``, ``CL_e``, ``alpha_linear_deg`` and ``lift_beyond`` (the point's lift
    range) at the end."""

    EXTRA = ("axis", "CL_e", "alpha_linear_deg", "lift_beyond")

    def header(self) -> list[str]:
        return super().header() + list(self.EXTRA)

    def units(self) -> dict[str, str]:
        """The units of the columns and of the keys of each point's ``longitudinal`` record."""
        out = super().units()
        out.update(alpha_linear_deg="deg", CD_e="", lift_limit="", lift_bound="")
        out.update(lift_bound_deg="deg", n_alpha_1_rad="1/rad", cap_1_s2="1/s^2")
        return out

    def values(self, chunk) -> list[np.ndarray]:
        from flightmech.longmodal import KINDS
        from flightmech.sweeps import figure

        lat = super().values(chunk)
        lon = chunk.longitudinal
        lat_point = np.asarray(lat[0], dtype=int) - 1 - chunk.start
        groups = long_mode_rows(chunk)
        idx = [np.flatnonzero(mask) for _k, mask, _f in groups]
        point = np.concatenate(idx) if idx else np.zeros(0, dtype=int)

        def per(fn) -> np.ndarray:
            parts = [np.asarray(fn(k, f))[i] for (k, _m, f), i in zip(groups, idx, strict=True)]
            return np.concatenate(parts) if parts else np.zeros(0)

        col = [chunk.start + point + 1]
        col += [
            np.asarray(chunk.parameters[a.name], dtype=float)[point] * self.system.factor(a.unit)
            for a in self.plan.axes
        ]
        col.append(np.degrees(chunk.alpha)[point])
        col.append(per(lambda k, f: np.full(chunk.size, k, dtype=object)))
        col.append(per(lambda k, f: np.full(chunk.size, label(k), dtype=object)))
        col.append(np.asarray(KINDS, dtype=object)[lon.kind][point])
        col.append(np.zeros(point.size, dtype=bool))
        ev = per(lambda k, f: f["eigenvalue"])
        col += [ev.real, ev.imag]
        stab = per(lambda k, f: f["stability"]).astype(int)
        for key, _c, _u in self.figures:
            col.append(per(lambda k, f, key=key: np.asarray(figure(f, key), dtype=float)))
        words = [STABILITY_TEXT[Stability(x)] for x in (-1, 0, 1)]
        col.append(np.asarray(words, dtype=object)[stab + 1])
        if lon.levels is not None:
            from flightmech.sweeps import mode_level_key

            none = np.zeros(chunk.size, dtype=int)
            col.append(per(lambda k, f: lon.levels.get(mode_level_key(k) or "", none)).astype(int))
            col.append(lon.levels["overall"][point])
        out = []
        for a, b in zip(lat, col, strict=True):
            out.append(np.concatenate([np.asarray(a), np.asarray(b)]))
        both = np.concatenate([lat_point, point])
        axis = np.array(["lateral"] * lat_point.size + ["longitudinal"] * point.size, dtype=object)
        alin = lon.lift.alpha_linear
        out += [
            axis,
            lon.CL_e[both],
            np.full(both.size, np.nan) if alin is None else np.degrees(alin)[both],
            np.asarray(lon.lift.beyond, dtype=bool)[both],
        ]
        order = np.argsort(both, kind="stable")  # by point; lateral rows first
        return [c[order] for c in out]


class LongSummary(Summary):
    """:class:`Summary` with the longitudinal modes (ranges, stability changes, Levels under
    their requirement keys and ``longitudinal_overall``), the longitudinal patterns and the
    points outside the lift model's range."""

    def __init__(self, plan):
        super().__init__(plan)
        self.long_kinds: dict[str, int] = {}

    def add(self, chunk) -> None:
        from flightmech.longmodal import KINDS

        super().add(chunk)
        lon = chunk.longitudinal
        for k, n in zip(*np.unique(lon.kind, return_counts=True), strict=True):
            self.long_kinds[KINDS[k]] = self.long_kinds.get(KINDS[k], 0) + int(n)
        for key, mask, fig in long_mode_rows(chunk):
            self._add_mode(chunk, key, mask, fig)
        for lk, v in (lon.levels or {}).items():
            name = "longitudinal_overall" if lk == "overall" else lk
            self.levels.setdefault(name, set()).update(int(x) for x in np.unique(v[v > 0]))
        self._add_lift(lon.lift, chunk.start)

    def as_dict(self) -> dict:
        out = super().as_dict()
        lift = out.pop("lift_range", None)
        out["longitudinal_patterns"] = self.long_kinds
        if lift is not None:
            out["lift_range"] = lift
        return out


class LongShown(Shown):
    """:class:`Shown` with each row's short-period and phugoid roots, ζ_SP, ω_SP, the
    longitudinal Level and the lift flag."""

    def add(self, chunk) -> None:
        from flightmech.longmodal import KINDS

        start = len(self.rows)
        super().add(chunk)
        lon = chunk.longitudinal
        modes = {key: fig for key, _mask, fig in long_mode_rows(chunk)}
        for row in self.rows[start:]:
            i = row["point"] - 1 - chunk.start
            row["CL_e"] = float(lon.CL_e[i])
            row["pattern"] = KINDS[int(lon.kind[i])]
            row["cap"] = float(lon.cap[i])
            for key, fig in modes.items():
                if fig["present"][i]:
                    row[key] = _root_text(complex(fig["eigenvalue"][i]))
                    if key == "short_period":
                        row["zeta_sp"] = float(fig["zeta"][i])
                        row["omega_n_sp"] = float(fig["omega_n"][i])
            if lon.levels is not None:
                row["level_long"] = LEVEL_TEXT[int(lon.levels["overall"][i])] or "—"
            row["lift"] = "beyond" if bool(np.asarray(lon.lift.beyond)[i]) else ""


def long_table_report(
    plan, file: str, base, summary: LongSummary, shown: LongShown, conventions="notes", units=None
):
    """:func:`table_report` and a table of the longitudinal points (CL_e, the short-period and
    phugoid roots, ζ and ω_n of the short period, CAP, the longitudinal Level, the lift range),
    the longitudinal patterns in the header, its Levels and the lift model's range in words."""
    from flightmech.longsweep import KEYS

    from ..output import Column, Table

    report = table_report(plan, file, base, summary, shown, conventions, units)
    present = [k for k in KEYS if k in summary.modes]
    cols = [Column("point")]
    cols += [Column(a.key, a.symbol, a.unit) for a in plan.axes]
    cols += [Column("CL_e", "CL_e", "", 4)]
    if len(summary.long_kinds) > 1:
        cols.append(Column("pattern"))
    cols += [Column(k, label(k), "1/s", 4) for k in present]
    if "short_period" in present:
        cols += [Column("zeta_sp", "ζ_SP", "", 4), Column("omega_n_sp", "ω_n SP", "rad/s", 4)]
        cols.append(Column("cap", "CAP", "1/s^2", 4))
    if plan.aircraft_class:
        cols.append(Column("level_long", "Level"))
    if summary.beyond:
        cols.append(Column("lift", "lift range", text=True))
    rows = [[r.get(c.name) for c in cols] for r in shown.rows]
    notes = list(report.table("points").notes)
    if summary.beyond:
        notes.append(f"lift range: beyond: {LIFT_LIMIT_WORDS[summary.limit]}")
    keys = 1 + len(plan.axes)
    report.tables.append(
        Table("points_longitudinal", "Longitudinal points", cols, rows, notes, key_columns=keys)
    )
    kinds = ", ".join(f"{k} {v}" for k, v in sorted(summary.long_kinds.items()))
    at = next(i for i, (k, _v) in enumerate(report.header) if k == "patterns") + 1
    report.header.insert(at, ("longitudinal", kinds))
    notes = report.table("summary").notes
    if plan.aircraft_class and "longitudinal_overall" in summary.levels:
        met = _long_level_text(summary.levels["longitudinal_overall"])
        notes.append(f"overall longitudinal Level over the sweep: {met} (>3: worse than Level 3)")
    note = summary.lift_note(units)
    if note is not None:
        notes.append(note)
    return report


def summary_for(plan) -> Summary:
    """The summary of a sweep: with the longitudinal axis when the aircraft has it."""
    return LongSummary(plan) if plan.aircraft.longitudinal is not None else Summary(plan)


def shown_for(plan) -> Shown:
    """The rows of the table of points: with the longitudinal axis when the aircraft has it."""
    return LongShown(plan) if plan.aircraft.longitudinal is not None else Shown(plan)


def columns_for(plan, units=None) -> CsvColumns:
    """The CSV/JSON columns: with the longitudinal rows when the aircraft has the axis."""
    cls = LongCsvColumns if plan.aircraft.longitudinal is not None else CsvColumns
    return cls(plan, units)


def report_for(plan, file: str, base, summary, shown, conventions="notes", units=None):
    """The table report (:func:`table_report`, :func:`long_table_report` with the axis)."""
    make = long_table_report if plan.aircraft.longitudinal is not None else table_report
    return make(plan, file, base, summary, shown, conventions, units)
