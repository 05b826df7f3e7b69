"""``fm tf FILE``: the eight transfer functions phi, beta, p, r over delta_a, delta_r (and, with
``--input elevator``, u, alpha, theta, q, gamma, n_z over delta_e: :mod:`.tf_elevator`)."""

from __future__ import annotations

import math
from typing import Annotated

import typer

from flightmech.conventions import with_file_signs
from flightmech.errors import InputError, Problem
from flightmech.transfer import transfer_functions

from ..common import (
    AlphaOpt,
    AltitudeOpt,
    ConditionFileOpt,
    ConditionOptions,
    ConventionsOpt,
    DensityOpt,
    FileArg,
    FormatOpt,
    GravityOpt,
    LoadFactorOpt,
    MachOpt,
    OutputOpt,
    SpeedOpt,
    ThetaOpt,
    UnitsOpt,
    apply_condition,
    check_conventions,
    check_format,
    check_units,
    load,
    require_longitudinal,
)
from ..output import check_outputs, emit
from . import tf_elevator
from .tf_render import build_report, condition_line, frequency_report

DetailOpt = Annotated[
    bool,
    typer.Option(
        "--detail",
        help="Also print the numerators by Cramer's rule (the independent check, coefficient by "
        "coefficient) and the closed-form intermediates.",
    ),
]

FrequencyOpt = Annotated[
    str | None,
    typer.Option(
        "--frequency",
        help="FIRST:LAST:COUNT [rad/s]: print the frequency response instead, at COUNT "
        "log-spaced frequencies from FIRST to LAST (e.g. 0.01:100:400): one row per frequency "
        "and transfer function with |G|, |G| in dB and the phase in deg, unwrapped.",
        show_default=False,
    ),
]
BodeOpt = Annotated[
    str | None,
    typer.Option(
        "--bode",
        help="Write the Bode plots to FILE.png or FILE.svg: magnitude [dB] and phase [deg] "
        "against frequency [rad/s], a row per output, the dutch-roll and roll frequencies "
        "marked (needs matplotlib; at the --frequency points, default 0.01:100:400).",
        show_default=False,
    ),
]


def parse_frequencies(text: str | None):
    """The frequencies of ``--frequency`` FIRST:LAST:COUNT [rad/s] (None: the default)."""
    from flightmech.frequency import log_frequencies

    if text is None:
        return None
    parts = text.split(":")
    problem = InputError(
        Problem(
            "expected FIRST:LAST:COUNT in rad/s with 0 < FIRST < LAST and an integer COUNT >= 2 "
            f"(e.g. 0.01:100:400), got {text!r}",
            "--frequency",
        )
    )
    try:
        first, last, count = float(parts[0]), float(parts[1]), int(parts[2])
    except (ValueError, IndexError):
        raise problem from None
    ok = len(parts) == 3 and math.isfinite(first) and math.isfinite(last)
    if not ok or not 0 < first < last or count < 2 or count > 100_000:
        raise problem
    return log_frequencies(first, last, count)


def save_bode(fr, path: str, title: str, inputs: tuple) -> None:
    """The Bode figure through the one writer (matplotlib imported here only)."""
    from ..bode import bode_figure
    from ..figures import save_figure

    save_figure(bode_figure(fr, title=title), path, inputs, "--bode")


def tf(
    file: FileArg,
    condition: ConditionFileOpt = None,
    altitude: AltitudeOpt = None,
    mach: MachOpt = None,
    speed: SpeedOpt = None,
    density: DensityOpt = None,
    alpha: AlphaOpt = None,
    theta: ThetaOpt = None,
    load_factor: LoadFactorOpt = None,
    g: GravityOpt = None,
    detail: DetailOpt = False,
    frequency: FrequencyOpt = None,
    bode: BodeOpt = None,
    input: tf_elevator.InputOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
    conventions: ConventionsOpt = "notes",
    units: UnitsOpt = "si",
) -> None:
    """The eight transfer functions G = N(s)/D(s) of phi, beta, p, r for delta_a and delta_r:
    numerators by the note's closed forms checked against Cramer's rule, the factored
    denominator, zeros, static gains, and the phi/delta_a factor K(s^2 + 2 xi_rho omega_rho s +
    omega_rho^2) against the dutch roll. With --input elevator (a file with a longitudinal
    section): the transfer functions of u, alpha, theta, q, gamma and n_z over delta_e.

    CSV: one row per transfer function (N0..N3 closed form and Cramer, A1..A4, static gain,
    zeros), SI with angles in rad. JSON: the same facts (docs/transfer.md, "JSON").
    With --frequency: the frequency response G(jω), one row per ω and transfer function
    (omega_rad_s, output, input, magnitude, magnitude_dB, phase_deg, re, im); --bode FILE.png
    draws it.
    """
    fmt, conv, system = check_format(fmt), check_conventions(conventions), check_units(units)
    omega = parse_frequencies(frequency)
    if bode is not None:
        from ..figures import check_figure

        check_figure(bode, (), "--bode")
    ac = load(file).aircraft
    ac = apply_condition(
        ac,
        ConditionOptions(condition, altitude, mach, speed, density, alpha, theta, load_factor, g),
    )
    if tf_elevator.checked_input(input) == "elevator":
        _elevator(ac, file, fmt, output, detail, frequency, omega, bode, conv, system)
        return
    check_outputs({"--output": output, "--bode": bode}, ac.files)  # before computing
    ts = transfer_functions(with_file_signs(ac) if conv == "file" else ac, ac.condition)
    fr = None
    if frequency is not None or bode is not None:
        from flightmech.frequency import response_of

        fr = response_of(ts, omega)
    if frequency is not None:
        report = frequency_report(fr, ts, file, ac, fmt, conv, system)
        emit(report, fmt, output, inputs=ac.files)
    else:
        report = build_report(ts, file, ac, fmt, conv, system)
        emit(report, fmt, output, inputs=ac.files, detail=detail)
    if bode is not None:
        save_bode(fr, bode, f"{ac.name}: frequency response ({condition_line(ts)})", ac.files)


def _elevator(ac, file, fmt, output, detail, frequency, omega, bode, conv, system) -> None:
    """``--input elevator``: the elevator's transfer functions, or their frequency response
    (``--frequency``), and the Bode plots (``--bode``)."""
    check_outputs({"--output": output, "--bode": bode}, ac.files)  # before computing
    require_longitudinal(ac, "--input", "elevator")  # every path: table, --frequency, --bode
    fr = None
    if frequency is not None or bode is not None:
        from flightmech.frequency import elevator_response

        fr = elevator_response(ac, ac.condition, omega=omega)
    if frequency is not None:
        report = frequency_report(
            fr, None, file, ac, fmt, conv, system, gain_unit=tf_elevator.GAIN_UNIT,
            gain_text=tf_elevator.GAIN_WORDS,
        )  # fmt: skip
        emit(report, fmt, output, inputs=ac.files)
    else:
        tf_elevator.emit_elevator(ac, file, fmt, output, detail=detail)
    if bode is not None:
        save_bode(fr, bode, f"{ac.name}: elevator frequency response", ac.files)


def register(app: typer.Typer) -> None:
    app.command("tf")(tf)
