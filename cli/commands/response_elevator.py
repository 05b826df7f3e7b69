"""``fm response FILE --input elevator``: the longitudinal response to an elevator input.

One :func:`flightmech.longitudinal_response` call; the report: peaks, final values, the input
as shifted steps and the agreement of the closed form with the matrix exponential; CSV the time
series; ``--plot`` the input and u, alpha, theta, q, n_z against time.
"""

from __future__ import annotations

import math
from pathlib import Path

from flightmech import units as U
from flightmech.errors import InputError, Problem
from flightmech.longtransfer import UNITS

from ..common import conventions_lines, moved_alpha_lines, parse_option, require_longitudinal
from ..figures import figure_title
from ..output import Column, Report, Table, emit, open_output
from .response_render import range_warnings

ELEVATOR = ("elevator", "delta_e")
"""The --input values that select the elevator."""

SYMBOL = {"u": "u", "alpha": "α", "theta": "θ", "q": "q", "gamma": "γ", "n_z": "n_z"}


def _display(key: str, angles: str) -> tuple[float, str]:
    """Factor from SI and the display unit of an output."""
    deg = angles == "deg"
    return {
        "u": (1.0, "m/s"),
        "alpha": (180 / math.pi if deg else 1.0, "deg" if deg else "rad"),
        "theta": (180 / math.pi if deg else 1.0, "deg" if deg else "rad"),
        "gamma": (180 / math.pi if deg else 1.0, "deg" if deg else "rad"),
        "q": (180 / math.pi if deg else 1.0, "deg/s" if deg else "rad/s"),
        "n_z": (1.0, UNITS["n_z"]),  # a load factor, in g
    }[key]


def _custom(shape: str, input_file, width, gap):
    """The elevator time history of ``--shape custom --file F`` (None for the other shapes)."""
    from flightmech.longresponse import read_elevator_csv

    if shape != "custom":
        if input_file is not None:
            raise InputError(Problem("--file is only for --shape custom", "--file"))
        return None
    problems = []
    if input_file is None:
        problems.append(
            Problem("--shape custom needs --file FILE.csv (the elevator time history)", "--file")
        )
    for name, val in (("--width", width), ("--gap", gap)):
        if val is not None:
            problems.append(Problem("has no meaning with --shape custom (remove it)", name))
    if problems:
        raise InputError(problems)
    return read_elevator_csv(input_file)


def run(
    ac, file, *, shape, amplitude, width, gap, duration, dt, angles, plot, fmt, output,
    input_file=None,
):  # fmt: skip
    """Options -> one API call -> the report (and the figure)."""
    from flightmech.longresponse import SHAPES, longitudinal_response

    if shape not in SHAPES:
        raise InputError(
            Problem(
                f"not available for the elevator (expected one of {', '.join(SHAPES)}, got "
                f"{shape!r})",
                "--shape",
            )
        )
    signal = _custom(shape, input_file, width, gap)
    kw = {
        "signal": signal,
        "shape": shape,
        "amplitude": None if signal is not None else amplitude,
        "width": None if width is None else parse_option(width, "--width", U.TIME, "s").value,
        "gap": None if gap is None else parse_option(gap, "--gap", U.TIME, "s").value,
        "duration": parse_option(duration, "--duration", U.TIME, "s").value,
        "dt": parse_option(dt, "--dt", U.TIME, "s").value,
    }
    require_longitudinal(ac, "--input", "elevator")
    try:
        resp = longitudinal_response(ac, ac.condition, **kw)
    except InputError as exc:
        raise InputError(
            [
                Problem(p.message, f"--{p.path.replace('_', '-')}") if p.kind == "parameter" else p
                for p in exc.problems
            ]
        ) from None
    inputs = ac.files + ((input_file,) if input_file else ())
    if plot is not None:
        _save_plot(resp, plot, angles, f"{ac.name} — elevator {shape}", inputs)
    emit(report(resp, ac, file, angles, fmt), fmt, output, inputs=inputs)


def report(resp, ac, file, angles, fmt) -> Report:
    """The report of ``fm response --input elevator`` (also a section of ``fm report``)."""
    rows = []
    for s in resp.summaries:
        k, unit = _display(s.output, angles)
        final = None if s.final is None else s.final * k
        rows.append([f"{SYMBOL[s.output]}", unit, s.peak * k, s.t_peak, final, s.end * k])
    cols = [
        Column("output", text=True),
        Column("unit", text=True),
        Column("peak"),
        Column("t_peak", "t of peak", "s"),
        Column("final", "final value"),
        Column("end", "at the end"),
    ]
    kd = 180 / math.pi if angles == "deg" else 1.0
    steps = [[t, a * kd] for t, a in resp.steps]
    ramps = [[t, a * kd] for t, a in resp.ramps]
    check = (
        f"closed form (partial fractions) and matrix exponential agree to {resp.deviation:.2g}"
        if resp.closed_form
        else "no closed form (repeated or zero roots): the matrix-exponential solution"
    )
    tables = [
        Table("summary", "Response to the elevator (δe > 0 trailing edge down)", cols, rows,
              notes=[check, "final value: static gain × final input (stable modes only)"]),
        Table("steps", "The input as shifted steps",
              [Column("t", "t", "s"), Column("size", "Δδe", "deg" if angles == "deg" else "rad")],
              steps),
    ]  # fmt: skip
    if ramps:
        unit = "deg/s" if angles == "deg" else "rad/s"
        tables.append(
            Table("ramps", "The input's changes of slope (shifted ramps)",
                  [Column("t", "t", "s"), Column("slope", "Δ(dδe/dt)", unit)], ramps)
        )  # fmt: skip
    header = [("file", file), *conventions_lines(ac), *moved_alpha_lines(resp.transfer.condition)]
    if resp.source is not None:
        header.append(("input", f"custom, from {resp.source} (linear between its rows)"))
    report = Report(
        f"fm response: {ac.name} (elevator)",
        header=header,
        tables=tables,
        data=resp.to_dict(),
        csv_table="series",
        warnings=range_warnings(resp.beyond),
    )
    if fmt == "csv":
        report.tables = [_series(resp, angles)]
    elif fmt == "json":
        report.tables = []
    return report


def _series(resp, angles) -> Table:
    keys = ("u", "alpha", "theta", "q", "gamma", "n_z")
    cols = [Column("t", unit="s")]
    factors = []
    for key in keys:
        k, unit = _display(key, angles)
        cols.append(Column(key, unit=unit))
        factors.append(k)
    kd = 180 / math.pi if angles == "deg" else 1.0
    cols.append(Column("delta_e", unit="deg" if angles == "deg" else "rad"))
    rows = [
        [float(t), *(float(resp.outputs[key][i]) * f for key, f in zip(keys, factors, strict=True)),
         float(resp.delta_e[i]) * kd]
        for i, t in enumerate(resp.t)
    ]  # fmt: skip
    return Table("series", "Time series", cols, rows)


def response_figure(resp, angles: str, title: str):
    """A matplotlib Figure of the elevator input and the outputs u, α, θ, q, n_z."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 11.0), layout="constrained")
    FigureCanvasAgg(fig)
    keys = ("u", "alpha", "theta", "q", "n_z")
    axes = fig.subplots(len(keys) + 1, 1, sharex=True)
    kd = 180 / math.pi if angles == "deg" else 1.0
    axes[0].step(resp.t, resp.delta_e * kd, where="post", color="C0")
    axes[0].set_ylabel(f"δe [{'deg' if angles == 'deg' else 'rad'}]")
    for ax, key in zip(axes[1:], keys, strict=True):
        k, unit = _display(key, angles)
        ax.plot(resp.t, resp.outputs[key] * k, color="C1")
        ax.set_ylabel(f"{SYMBOL[key]} [{unit}]" if unit else SYMBOL[key])
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(resp.t[0], resp.t[-1])
    figure_title(fig, title)
    return fig


def _save_plot(resp, path: str, angles: str, title: str, inputs: tuple = ()) -> None:
    fig = response_figure(resp, angles, title)
    with open_output(path, inputs=inputs, option="--plot", binary=True) as fh:
        fig.savefig(fh, format=Path(path).suffix.lower()[1:])
