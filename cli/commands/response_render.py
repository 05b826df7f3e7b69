"""The words of ``fm response``: the report of a :class:`~flightmech.timeresp.TimeResponse`.

Titles, the input in words, the method and check lines and the tables are built here from the
facts of the core; the JSON core is ``TimeResponse.to_dict()`` (SI, radians, whatever
``--angles``). Tables round times to 6 significant digits; the CSV writes every number with full
precision (``repr``), so a sample time reads back exactly (the core's sample times are the
doubles nearest to the decimal multiples of dt: ``0.3``, not ``0.30000000000000004``).
"""

from __future__ import annotations

import math

import numpy as np

from flightmech.conventions import in_force
from flightmech.rounding import multiplicities
from flightmech.timeresp import NoClosedForm, StepCoefficients, TimeResponse
from flightmech.transfer import INPUTS, OUTPUTS
from flightmech.unitsystem import SI, UnitSystem

from ..common import conventions_lines, moved_alpha_lines, sign_reading
from ..output import Column, Report, Table, fmt_root, fmt_roots, multiplicity_word
from .tf_render import condition_line, pattern_text

SYMBOL = {"phi": "φ", "beta": "β", "p": "p", "r": "r"}
NOTE_LETTER = {"step": "A", "pulse": "B", "pulse-step": "C", "doublet": "D"}
TIME_DIGITS = 6


class Angles:
    """The display unit of angles: factor from rad and the unit of angles and of rates."""

    def __init__(self, angles: str):
        self.factor = 180.0 / math.pi if angles == "deg" else 1.0
        self.angle, self.rate = ("deg", "deg/s") if angles == "deg" else ("rad", "rad/s")
        self.units = {"phi": self.angle, "beta": self.angle, "p": self.rate, "r": self.rate}


def describe(resp: TimeResponse) -> str:
    """The input in words, angles in degrees (note 001 §7 letters A-D)."""
    sig = resp.signal
    if sig.shape == "custom":
        used = " and ".join(sig.controls) or "no control moves"
        where = f" from {sig.source}" if sig.source else ""
        return f"custom time history{where} ({used}), linearly interpolated"
    a = f"{math.degrees(sig.amplitude):g} deg"
    m = f"{-math.degrees(sig.amplitude):g} deg"
    w, g = sig.width, sig.gap or 0.0
    if sig.shape == "step":
        text = f"step of {a} at t = 0"
    elif sig.shape == "pulse":
        text = f"pulse of {a} for {w:g} s"
    elif sig.shape == "pulse-step":
        text = f"{a} for {w:g} s, 0 for {g:g} s, then a step to {m}"
    else:
        text = f"doublet: {a} for {w:g} s, 0 for {g:g} s, {m} for {w:g} s, then 0"
    return f"{sig.control}: {text} (note's input {NOTE_LETTER[sig.shape]})"


def why_text(why: NoClosedForm) -> str:
    """Why there is no partial-fraction form, in words."""
    if why.reason == "root_at_origin":
        return (
            f"a root at or near the origin ({fmt_roots(why.roots)} 1/s, |s| <= "
            f"{why.limit:g} max|s|: the partial-fraction terms, of size 1/|s|, would cancel to "
            "more than the check's tolerance)"
        )
    groups = multiplicities(why.roots)
    if len(groups) == 1:  # one repeated root, listed once per multiplicity
        ((z, m),) = groups
        return f"a {multiplicity_word(m)} root ({fmt_root(z)} 1/s)"
    return f"two roots closer than {why.limit:g} max|s| ({fmt_roots(why.roots)} 1/s)"


def method_text(resp: TimeResponse) -> str:
    """How the series was computed."""
    if resp.method == "note":
        return (
            "closed form of note 001 §7 (docs/model.md §5): "
            "x = P + A e^(at) + B e^(bt) + K e^(ut) sin(vt + psi)"
        )
    pattern = pattern_text(resp.transfer)
    if resp.method == "residues":
        return (
            f"general residues (root pattern: {pattern}): x = P + Re sum r_k e^(s_k t); the "
            "note's P, A, B, K, psi need two real roots and one complex pair"
        )
    return (
        f"matrix exponential only: D(s) has {why_text(resp.no_closed_form)}, so no "
        f"partial-fraction closed form applies (roots: {pattern})"
    )


def check_text(resp: TimeResponse) -> str:
    """Whether the two routes agree."""
    if resp.agrees is None:
        if resp.method != "numerical":
            return "numerical check: not run (--no-check)"
        return "no closed form: the series is the numerical (matrix-exponential) solution"
    word = "agree" if resp.agrees else "DISAGREE"
    digits = ".1e" if resp.agrees else ".2e"
    return (
        f"closed form and matrix exponential {word}: max deviation {resp.deviation:{digits}} "
        f"relative (tolerance {resp.tolerance:g})"
    )


def _summary_table(resp: TimeResponse, ang: Angles) -> Table:
    k = ang.factor
    rows = [
        [
            SYMBOL[s.output],
            s.peak * k,
            s.peak_time,
            None if s.final is None else s.final * k,
            s.end * k,
            ang.units[s.output],
        ]
        for s in resp.summary
    ]
    cols = [
        Column("output"),
        Column("peak", "peak"),
        Column("peak_time", "t_peak", "s", digits=TIME_DIGITS),
        Column("final", "final value"),
        Column("end", f"at t = {resp.t[-1]:.6g} s"),
        Column("unit"),
    ]
    if all(s.final is not None for s in resp.summary):
        note = "final value: lim x(t) = static gain x final input (every root stable)"
    else:
        note = (
            "final value: — (none): a root does not decay (a positive or neutral real part), so "
            "the response does not settle"
        )
    return Table("summary", "Response summary", cols, rows, notes=[note])


def _steps_table(resp: TimeResponse, ang: Angles) -> Table:
    k, au = ang.factor, ang.angle
    sig = resp.signal
    rows = [
        [ti, jmp[0] * k, jmp[1] * k, slp[0] * k, slp[1] * k]
        for ti, jmp, slp in zip(*sig.events(), strict=True)
        if np.any(jmp != 0) or np.any(slp != 0)
    ]
    cols = [
        Column("time", "t", "s", digits=TIME_DIGITS),
        Column("step_delta_a", "step δa", au),
        Column("step_delta_r", "step δr", au),
        Column("ramp_delta_a", "slope change δa", f"{au}/s"),
        Column("ramp_delta_r", "slope change δr", f"{au}/s"),
    ]
    if sig.piecewise_constant:
        return Table("steps", "Input as a sum of shifted steps", cols[:3], [r[:3] for r in rows])
    return Table("steps", "Input as a sum of shifted steps and ramps", cols, rows)


def _moving(resp: TimeResponse) -> list[int]:
    return [j for j in range(2) if np.any(resp.signal.values[:, j] != 0)] or [0]


def _note_table(c: StepCoefficients, moving: list[int]) -> Table:
    cols = [Column("output"), Column("input"), *(Column(n) for n in "PABK")]
    cols.append(Column("psi", "ψ", "rad"))
    rows = [
        [SYMBOL[o], INPUTS[j], c.P[i, j], c.A[i, j], c.B[i, j], c.K[i, j], c.psi[i, j]]
        for j in moving
        for i, o in enumerate(OUTPUTS)
    ]
    z = c.dutch_roll
    note = (
        f"a = {c.spiral:.6g} (spiral), b = {c.roll:.6g} (roll), u ± iv = "
        f"{z.real:.6g} ± {z.imag:.6g}i (dutch roll) [1/s]; P + A + B + K sin ψ = 0;"
        " P = static gain (docs/model.md §5: the exponential does not multiply sin ψ)"
    )
    title = (
        "Step coefficients per +1 deg (x in deg or deg/s): "
        "x(t) = δ0 [P + A e^(at) + B e^(bt) + K e^(ut) sin(vt + ψ)]"
    )
    return Table("coefficients", title, cols, rows, notes=[note], key_columns=2)


def _residues_table(resp: TimeResponse, moving: list[int]) -> Table:
    c = resp.coefficients
    m = len(c.roots)
    cols = [Column("output"), Column("input"), Column("P")]
    for q in range(1, m + 1):
        cols += [Column(f"r{q}_re", f"Re r{q}"), Column(f"r{q}_im", f"Im r{q}")]
    rows = []
    for j in moving:
        for i, o in enumerate(OUTPUTS):
            row = [SYMBOL[o], INPUTS[j], c.P[i, j]]
            for q in range(m):
                row += [c.residues[i, j, q].real, c.residues[i, j, q].imag]
            rows.append(row)
    roots = ", ".join(f"s{q + 1} = {complex(s):.6g}" for q, s in enumerate(c.roots))
    title = "Step residues per +1 deg: x(t) = δ0 [P + Re Σ r_k e^(s_k t)]"
    notes = [roots + " [1/s]", method_text(resp)]
    return Table("coefficients", title, cols, rows, notes=notes, key_columns=2)  # output, input


def series_columns(ang: Angles) -> list[Column]:
    """The columns of the time series (the CSV of ``fm response``)."""
    return [
        Column("t", "t", "s", digits=TIME_DIGITS),
        *(Column(o, SYMBOL[o], ang.units[o]) for o in OUTPUTS),
        Column("delta_a", "δa", ang.angle),
        Column("delta_r", "δr", ang.angle),
    ]


def series_rows(resp: TimeResponse, ang: Angles, start: int = 0, stop: int | None = None):
    """Rows [t, phi, beta, p, r, delta_a, delta_r] of samples start..stop in display units."""
    sl = slice(start, stop)
    block = np.vstack([resp.t[None, sl], resp.x[:, sl] * ang.factor, resp.u[:, sl] * ang.factor])
    return block.T.tolist()


_ANGLE_SYMBOLS = {"phi": "φ", "beta": "β", "alpha": "α", "theta": "θ"}
"""The symbols of the outputs flightmech.perturbation bounds."""


def range_warnings(beyond) -> list[str]:
    """The warning of a response that leaves the small-perturbation range
    (:func:`flightmech.perturbation.beyond_range`), empty inside it."""
    if not beyond:
        return []
    parts = [
        f"{_ANGLE_SYMBOLS[e.output]} reaches {math.degrees(e.peak):.4g} deg (beyond "
        f"±{math.degrees(e.limit):g} deg from t = {e.first_time:.4g} s)"
        for e in beyond
    ]
    return [
        f"warning: response: {'; '.join(parts)}: outside the small-perturbation range of the "
        "linear model (|β|, |α| ≤ 15 deg, |φ|, |θ| ≤ 60 deg); the series there is the solution "
        "of the linear equations, not a motion of the aircraft"
    ]


def _warnings(resp: TimeResponse) -> list[str]:
    out = [] if resp.agrees in (None, True) else [f"warning: {check_text(resp)}"]
    out += range_warnings(resp.beyond)
    inert = resp.transfer.inert_inputs
    for u in resp.signal.controls:
        if u in inert:
            out.append(
                f"warning: the aircraft has no {u} derivatives (Y, l, n all zero): "
                "it moves nothing, the response to it is zero"
            )
    return out


def _tables(resp: TimeResponse, ang: Angles) -> list[Table]:
    tables = [_summary_table(resp, ang), _steps_table(resp, ang)]
    c = resp.coefficients
    if c is not None and c.form == "note":
        tables.append(_note_table(c, _moving(resp)))
    elif c is not None:
        tables.append(_residues_table(resp, _moving(resp)))
    return tables


def build_report(
    resp: TimeResponse,
    file: str,
    ac,
    angles: str,
    fmt: str,
    conventions: str = "notes",
    units: UnitSystem = SI,
) -> Report:
    """The report of ``fm response``: table — summary, the input as steps (and ramps), the step
    coefficients; JSON — ``resp.to_dict()``; CSV — no table (the series, up to 2*10^6 rows, is
    streamed by :func:`write_series_csv`)."""
    ang = Angles(angles)
    out = in_force(ac, conventions)
    signs = f" ({sign_reading(out, 'delta_a')}, {sign_reading(out, 'delta_r')})"
    header = [
        ("file", file),
        *conventions_lines(ac, conventions),
        ("condition", condition_line(resp.transfer, units)),
        *moved_alpha_lines(resp.transfer.derivatives.condition),
        ("input", describe(resp) + (signs if conventions == "file" else "")),
        ("time", f"0 to {resp.t[-1]:.6g} s, {resp.t.size} samples"),
        ("method", method_text(resp)),
        ("check", check_text(resp)),
    ]
    if fmt == "json":
        tables = []
    elif fmt == "csv":
        tables = []  # the series is streamed: response.write_series_csv
    else:
        tables = _tables(resp, ang)
    return Report(
        f"fm response: {ac.name}",
        header=header,
        tables=tables,
        data=resp,  # render_json writes resp.to_dict() (facts.json_value calls it) as it is
        warnings=_warnings(resp),
        units=units,
    )


SERIES_CHUNK = 50_000
"""Rows of the series formatted at a time (bounded memory for 2*10^6 samples)."""


def write_series_csv(resp: TimeResponse, angles: str, fh) -> None:
    """The time series as CSV into an open text file: unit-suffixed header (as the report's
    columns), every number with full precision (``repr``), written chunk by chunk."""
    import csv

    ang = Angles(angles)
    w = csv.writer(fh, lineterminator="\n")
    w.writerow([c.csv_name for c in series_columns(ang)])
    for start in range(0, resp.t.size, SERIES_CHUNK):
        w.writerows(series_rows(resp, ang, start, start + SERIES_CHUNK))
