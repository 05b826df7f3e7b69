"""``fm response FILE``: time response of phi, beta, p, r to aileron or rudder inputs."""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from flightmech import units as U
from flightmech.errors import InputError, Problem
from flightmech.lateral import lateral_derivatives
from flightmech.timeresp import (
    SHAPES,
    TimeResponse,
    plot_response,
    read_input_csv,
    shaped_input,
    simulate,
    time_grid,
)
from flightmech.transfer import INPUTS, OUTPUTS, transfer_functions

from ..common import (
    AlphaOpt,
    AltitudeOpt,
    ConditionFileOpt,
    ConditionOptions,
    DensityOpt,
    FileArg,
    FormatOpt,
    GravityOpt,
    LoadFactorOpt,
    MachOpt,
    OutputOpt,
    SpeedOpt,
    ThetaOpt,
    check_format,
    condition_spec,
    conventions_lines,
    load,
    parse_option,
)
from ..output import Column, Report, Table, check_outputs, emit, resolve_output
from .tf import condition_line

SHAPE_ALIASES = {"a": "step", "b": "pulse", "c": "pulse-step", "d": "doublet"}
INPUT_ALIASES = {
    "aileron": "delta_a",
    "delta_a": "delta_a",
    "da": "delta_a",
    "rudder": "delta_r",
    "delta_r": "delta_r",
    "dr": "delta_r",
}
PLOT_SUFFIXES = (".png", ".svg")

InputOpt = Annotated[
    str | None,
    typer.Option(
        "--input",
        "-i",
        help="Control moved: aileron (delta_a) or rudder (delta_r). Required for every shape but "
        "custom; with custom, use only this column of the file.",
        show_default=False,
    ),
]
ShapeOpt = Annotated[
    str,
    typer.Option(
        "--shape",
        help="Input shape: step (note's A), pulse (B: --width), pulse-step (C: pulse, --gap at "
        "zero, then a step of opposite sign), doublet (D: pulse, --gap, opposite pulse of the "
        "same width), custom (--file). The letters A-D are accepted.",
        case_sensitive=False,
    ),
]
AmplitudeOpt = Annotated[
    str,
    typer.Option(
        "--amplitude",
        help="Control deflection [deg, or with unit: 0.002rad]; the note's plots use -0.1deg "
        "(> 0: stick left / left pedal); not used with custom.",
    ),
]
WidthOpt = Annotated[
    str | None,
    typer.Option(
        "--width",
        help="Pulse width [s, or with unit: 0.02min]; required for pulse, pulse-step and doublet.",
        show_default=False,
    ),
]
GapOpt = Annotated[
    str | None,
    typer.Option(
        "--gap",
        help="Time at zero between the two parts of pulse-step and doublet [s] (default 0 s).",
        show_default=False,
    ),
]
DurationOpt = Annotated[
    str, typer.Option("--duration", help="Length of the time series [s, or with unit: 1min].")
]
DtOpt = Annotated[str, typer.Option("--dt", help="Time step of the series [s].")]
InputFileOpt = Annotated[
    str | None,
    typer.Option(
        "--file",
        help="CSV time history for --shape custom: header 't_s, delta_a_deg[, delta_r_deg]' "
        "(or 'time [s], aileron [deg]'; any time and angle units), linearly interpolated.",
        show_default=False,
    ),
]
AnglesOpt = Annotated[
    str,
    typer.Option(
        "--angles",
        help="Unit of angles in the output: deg (rates deg/s) or rad (rates rad/s).",
        case_sensitive=False,
    ),
]
PlotOpt = Annotated[
    str | None,
    typer.Option(
        "--plot",
        help="Save a figure of the input and the four outputs to FILE (.png or .svg).",
        show_default=False,
    ),
]
CheckOpt = Annotated[
    bool,
    typer.Option(
        "--check/--no-check",
        help="Also solve numerically (matrix exponential) and compare with the closed form.",
    ),
]


def _bad(msg: str, option: str):
    return typer.BadParameter(msg, param_hint=f"'{option}'")


def _core_input_error(exc: InputError) -> InputError:
    """Rename core parameter paths (width, gap, ...) to their options (--width, --gap)."""
    probs = [
        Problem(
            p.message, f"--{p.path}" if p.path and not p.file else p.path, p.file, p.line, p.column
        )
        for p in exc.problems
    ]
    return InputError(probs)


def _seconds(text: str | None, option: str) -> float | None:
    q = parse_option(text, option, U.TIME, "s")
    return None if q is None else float(q.value)


def build_signal(shape, control, amplitude, width, gap, csv_file):
    """The input signal from the options (usage errors name the option)."""
    key = shape.strip().lower()
    key = SHAPE_ALIASES.get(key, key)
    if key not in SHAPES:
        raise _bad(
            f"unknown shape {shape!r} (expected one of {', '.join(SHAPES)}, or A-D)", "--shape"
        )
    ctl = None
    if control is not None:
        ctl = INPUT_ALIASES.get(control.strip().lower())
        if ctl is None:
            raise _bad(f"unknown input {control!r} (expected aileron or rudder)", "--input")
    if key == "custom":
        if csv_file is None:
            raise _bad("--shape custom needs --file FILE.csv (the input time history)", "--file")
        for name, val in (("--width", width), ("--gap", gap)):
            if val is not None:
                raise _bad(f"{name} has no meaning with --shape custom (remove it)", name)
        sig = read_input_csv(csv_file, only=ctl)
        used = " and ".join(sig.controls) or "no control moves"
        return sig, f"custom time history from {csv_file} ({used}), linearly interpolated"
    if csv_file is not None:
        raise _bad("--file is only for --shape custom", "--file")
    if ctl is None:
        raise _bad(f"--shape {key} needs --input aileron or --input rudder", "--input")
    amp = parse_option(amplitude, "--amplitude", U.ANGLE, "deg").value
    w = _seconds(width, "--width")
    gp = _seconds(gap, "--gap")
    if key == "step":
        for name, val in (("--width", w), ("--gap", gp)):
            if val is not None:
                raise _bad(f"a step has no {name[2:]} (remove {name})", name)
    else:
        if w is None:
            raise _bad(f"--shape {key} needs --width (the pulse width, e.g. 1.25s)", "--width")
        if not w > 0:
            raise _bad(f"must be positive (expected a width > 0 s, got {width})", "--width")
        if gp is not None and gp < 0:
            raise _bad(f"must not be negative (expected a gap >= 0 s, got {gap})", "--gap")
        if key == "pulse" and gp:
            raise _bad("a single pulse has no gap (use pulse-step or doublet)", "--gap")
    try:
        sig = shaped_input(key, ctl, amp, width=w, gap=gp or 0.0)
    except InputError as exc:
        raise _core_input_error(exc) from None
    return sig, describe(key, ctl, amp, w, gp or 0.0)


def describe(shape: str, control: str, amp: float, width, gap) -> str:
    """The input in words, angles in degrees (note 001 §7 letters A-D)."""
    a = f"{math.degrees(amp):g} deg"
    m = f"{-math.degrees(amp):g} deg"
    if shape == "step":
        text = f"step of {a} at t = 0 (note's input A)"
    elif shape == "pulse":
        text = f"pulse of {a} for {width:g} s (note's input B)"
    elif shape == "pulse-step":
        text = f"{a} for {width:g} s, 0 for {gap:g} s, then a step to {m} (note's input C)"
    else:
        text = (
            f"doublet: {a} for {width:g} s, 0 for {gap:g} s, {m} for {width:g} s, then 0 "
            "(note's input D)"
        )
    return f"{control}: {text}"


def _fmt_time(t: float) -> str:
    return f"{t:.6g} s"


def build_report(
    resp: TimeResponse, ts, file: str, ac, angles: str, fmt: str, description: str
) -> Report:
    """The report of ``fm response``."""
    k = 180.0 / math.pi if angles == "deg" else 1.0
    au, ru = ("deg", "deg/s") if angles == "deg" else ("rad", "rad/s")
    units = {"phi": au, "beta": au, "p": ru, "r": ru}
    sym = {"phi": "φ", "beta": "β", "p": "p", "r": "r"}
    sig = resp.signal
    moving = [j for j in range(2) if np.any(sig.values[:, j] != 0)]

    summary_rows = [
        [
            sym[s.output],
            s.peak * k,
            s.peak_time,
            None if s.final is None else s.final * k,
            s.end * k,
            units[s.output],
        ]
        for s in resp.summary
    ]
    summary_cols = [
        Column("output"),
        Column("peak", "peak"),
        Column("peak_time", "t_peak", "s"),
        Column("final", "final value"),
        Column("end", f"at t = {resp.t[-1]:.6g} s"),
        Column("unit"),
    ]
    final_note = (
        "final value: lim x(t) = static gain x final input (every root stable)"
        if all(s.final is not None for s in resp.summary)
        else "final value: — (none): a root does not decay (a positive or neutral real part), so "
        "the response does not settle"
    )

    ev_t, jumps, slopes = sig.events()
    step_rows = []
    for ti, jmp, slp in zip(ev_t, jumps, slopes, strict=True):
        if np.any(jmp != 0) or np.any(slp != 0):
            step_rows.append([ti, jmp[0] * k, jmp[1] * k, slp[0] * k, slp[1] * k])
    step_cols = [
        Column("time", "t", "s"),
        Column("step_delta_a", "step δa", au),
        Column("step_delta_r", "step δr", au),
        Column("ramp_delta_a", "slope change δa", f"{au}/s"),
        Column("ramp_delta_r", "slope change δr", f"{au}/s"),
    ]
    if sig.piecewise_constant:
        step_cols = step_cols[:3]
        step_rows = [r[:3] for r in step_rows]

    tables = [
        Table("summary", "Response summary", summary_cols, summary_rows, notes=[final_note]),
        Table(
            "steps",
            "Input as a sum of shifted steps" + ("" if sig.piecewise_constant else " and ramps"),
            step_cols,
            step_rows,
        ),
    ]
    c = resp.coefficients
    coef_data = None
    if c is not None and c.form == "note":
        cols = [
            Column("output"),
            Column("input"),
            Column("P"),
            Column("A"),
            Column("B"),
            Column("K"),
            Column("psi", "ψ", "rad"),
        ]
        rows = [
            [sym[o], INPUTS[j], c.P[i, j], c.A[i, j], c.B[i, j], c.K[i, j], c.psi[i, j]]
            for j in (moving or [0])
            for i, o in enumerate(OUTPUTS)
        ]
        z = c.dutch_roll
        tables.append(
            Table(
                "coefficients",
                "Step coefficients per +1 deg (x in deg or deg/s): "
                "x(t) = δ0 [P + A e^(at) + B e^(bt) + K e^(ut) sin(vt + ψ)]",
                cols,
                rows,
                notes=[
                    f"a = {c.spiral:.6g} (spiral), b = {c.roll:.6g} (roll), u ± iv = "
                    f"{z.real:.6g} ± {z.imag:.6g}i (dutch roll) [1/s]; P + A + B + K sin ψ = 0;"
                    " P = static gain (docs/model.md §5: the exponential does not multiply sin ψ)"
                ],
            )
        )
        coef_data = {
            "form": "note",
            "P": c.P,
            "A": c.A,
            "B": c.B,
            "K": c.K,
            "psi": c.psi,
            "a": c.spiral,
            "b": c.roll,
            "dutch_roll": c.dutch_roll,
        }
    elif c is not None:
        cols = [Column("output"), Column("input"), Column("P")]
        for m in range(len(c.roots)):
            cols += [Column(f"r{m + 1}_re", f"Re r{m + 1}"), Column(f"r{m + 1}_im", f"Im r{m + 1}")]
        rows = []
        for j in moving or [0]:
            for i, o in enumerate(OUTPUTS):
                row = [sym[o], INPUTS[j], c.P[i, j]]
                for m in range(len(c.roots)):
                    row += [c.residues[i, j, m].real, c.residues[i, j, m].imag]
                rows.append(row)
        roots = ", ".join(f"s{m + 1} = {complex(s):.6g}" for m, s in enumerate(c.roots))
        tables.append(
            Table(
                "coefficients",
                "Step residues per +1 deg: x(t) = δ0 [P + Re Σ r_k e^(s_k t)]",
                cols,
                rows,
                notes=[roots + " [1/s]", c.description],
            )
        )
        coef_data = {"form": "residues", "P": c.P, "residues": c.residues, "roots": c.roots}

    series_cols = [
        Column("t", "t", "s"),
        *(Column(o, sym[o], units[o]) for o in OUTPUTS),
        Column("delta_a", "δa", au),
        Column("delta_r", "δr", au),
    ]
    series = np.vstack([resp.t[None, :], resp.x * k, resp.u * k]).T
    tables.append(Table("series", "Time series", series_cols, series.tolist()))

    if resp.agrees is None:
        check = (
            "numerical check: not run (--no-check)"
            if resp.method != "numerical"
            else "no closed form: the series is the numerical (matrix-exponential) solution"
        )
    elif resp.agrees:
        check = (
            f"closed form and matrix exponential agree: max deviation {resp.deviation:.1e} "
            f"relative (tolerance {resp.tolerance:g})"
        )
    else:
        check = (
            f"closed form and matrix exponential DISAGREE: max deviation {resp.deviation:.2e} "
            f"relative (tolerance {resp.tolerance:g})"
        )
    warnings = [] if resp.agrees in (None, True) else [f"warning: {check}"]
    for j in moving:
        if INPUTS[j] in ts.inert_inputs:
            warnings.append(
                f"warning: the aircraft has no {INPUTS[j]} derivatives (Y, l, n all zero): "
                "it moves nothing, the response to it is zero"
            )
    n = resp.t.size
    report = Report(
        f"fm response: {ac.name}",
        header=[
            ("file", file),
            *conventions_lines(ac),
            ("condition", condition_line(ts)),
            ("input", description),
            ("time", f"0 to {resp.t[-1]:.6g} s, {n} samples"),
            ("method", resp.method_description),
            ("check", check),
        ],
        tables=tables,
        data={
            "angles": angles,
            "method": resp.method,
            "check": {
                "deviation": resp.deviation,
                "agrees": resp.agrees,
                "tolerance": resp.tolerance,
            },
            "coefficients": coef_data,
            "root_pattern": {"kind": ts.pattern.kind, "description": ts.pattern.description},
        },
        csv_table="series",
        warnings=warnings,
    )
    if fmt == "table":
        report.tables = [t for t in report.tables if t.key != "series"]
    return report


def _save_plot(resp: TimeResponse, path: str, angles: str, title: str, inputs: tuple) -> None:
    """Write the figure through a temporary file in the same folder, then rename (a special file
    in place; a symbolic link's target)."""
    t = resolve_output(path, "--plot")
    if t.kind != "file":
        plot_response(resp, path, angles=angles, title=title)
        return
    p = t.path
    fd, tmp = tempfile.mkstemp(prefix=f".{p.stem[:100]}.", suffix=p.suffix, dir=p.parent)
    os.close(fd)
    try:
        plot_response(resp, tmp, angles=angles, title=title)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp creates 0600; give the figure normal permissions
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def response(
    file: FileArg,
    input: InputOpt = None,
    shape: ShapeOpt = "step",
    amplitude: AmplitudeOpt = "1deg",
    width: WidthOpt = None,
    gap: GapOpt = None,
    duration: DurationOpt = "20s",
    dt: DtOpt = "0.01s",
    input_file: InputFileOpt = None,
    angles: AnglesOpt = "deg",
    plot: PlotOpt = None,
    check: CheckOpt = True,
    condition: ConditionFileOpt = None,
    altitude: AltitudeOpt = None,
    mach: MachOpt = None,
    speed: SpeedOpt = None,
    density: DensityOpt = None,
    alpha: AlphaOpt = None,
    theta: ThetaOpt = None,
    load_factor: LoadFactorOpt = None,
    g: GravityOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
) -> None:
    """Time response of phi, beta, p, r to a step, pulse, pulse-step, doublet or custom
    control input: closed form (superposition of shifted steps, partial fractions of note 001
    §7 / docs/model.md §5) checked against a matrix-exponential solution.

    Table: summary (peak, time of peak, final value, value at the end), the input as shifted
    steps, the step coefficients P, A, B, K, psi per +1 deg. CSV: the time series t_s, phi_deg,
    beta_deg, p_deg_s, r_deg_s, delta_a_deg, delta_r_deg (rad with --angles rad).
    """
    fmt = check_format(fmt)
    angles = angles.lower()
    if angles not in ("deg", "rad"):
        raise _bad(f"expected deg or rad, got {angles!r}", "--angles")
    if plot is not None:
        pp = Path(plot)
        if pp.suffix.lower() not in PLOT_SUFFIXES:
            raise _bad(f"expected a .png or .svg file name, got {plot!r}", "--plot")
    T = _seconds(duration, "--duration")
    h = _seconds(dt, "--dt")
    if not T > 0:
        raise _bad(f"must be positive (expected a duration > 0 s, got {duration})", "--duration")
    if not h > 0:
        raise _bad(f"must be positive (expected a time step > 0 s, got {dt})", "--dt")
    if h > T:
        raise _bad(f"time step larger than the duration ({dt} > {duration})", "--dt")
    try:
        t = time_grid(T, h)
    except InputError as exc:
        raise _core_input_error(exc) from None
    signal, description = build_signal(shape, input, amplitude, width, gap, input_file)
    ac = load(file).aircraft
    spec = condition_spec(
        ac,
        ConditionOptions(condition, altitude, mach, speed, density, alpha, theta, load_factor, g),
    )
    inputs = (file,) + ((input_file,) if input_file else ())
    check_outputs({"--output": output, "--plot": plot}, inputs)
    d, _cond = lateral_derivatives(ac, spec)
    ts = transfer_functions(d)
    resp = simulate(ts, signal, t, verify=check)
    if not np.all(np.isfinite(resp.x)):
        from flightmech.errors import AnalysisError

        raise AnalysisError(
            "the response overflows within the duration (an unstable mode grows beyond the "
            "floating-point range): shorten --duration"
        )
    report = build_report(resp, ts, file, ac, angles, fmt, description)
    if plot is not None:
        _save_plot(resp, plot, angles, f"{ac.name} — {description}", (file,))
    emit(report, fmt, output, inputs=inputs)


def register(app: typer.Typer) -> None:
    app.command("response")(response)
