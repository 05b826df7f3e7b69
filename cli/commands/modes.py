"""``fm modes FILE``: lateral-directional (and longitudinal) modes, the notes' approximations,
MIL-F-8785C Levels.

Options -> one :func:`flightmech.modal.modes` call -> the report of :mod:`..modes_render`.
"""

from __future__ import annotations

import math
from typing import Annotated

import typer

from flightmech import handling as hq
from flightmech.conventions import with_file_signs
from flightmech.errors import InputError, Problem
from flightmech.modal import ModeAnalysis
from flightmech.modal import modes as analyse
from flightmech.registry import AXES as _REGISTRY_AXES
from flightmech.unitsystem import SI, UnitSystem

from .. import modes_render as words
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
    conventions_lines,
    load,
    moved_alpha_lines,
    quantity_text,
    require_longitudinal,
)
from ..output import Report, Table, emit
from .derivatives import condition_rows

ClassOpt = Annotated[
    str | None,
    typer.Option(
        "--class",
        help="MIL-F-8785C aircraft class [-]: I, II-C, II-L, III or IV (default: the aircraft "
        "file's handling.class).",
        show_default=False,
    ),
]
CategoryOpt = Annotated[
    str | None,
    typer.Option(
        "--category",
        help="MIL-F-8785C flight-phase category [-]: A, B or C (default: the aircraft file's "
        "handling.category).",
        show_default=False,
    ),
]
DetailOpt = Annotated[
    bool,
    typer.Option(
        "--detail",
        help="Also print the flight condition, the characteristic polynomial with its "
        "closed-form check, σ, ω_d and τ, the approximations of note 001 §6 and the spiral "
        "criterion.",
    ),
]

PlotOpt = Annotated[
    str | None,
    typer.Option(
        "--plot",
        help="Write the MIL-F-8785C level chart to FILE.png or FILE.svg: the dutch-roll ζ_d-ω_nd "
        "plane with the Level regions of the class and category, the roll time constant and "
        "the spiral time to double against their Level bounds; for a file with a longitudinal "
        "section, below them in the same figure, the short-period ω_sp-n/α chart (log-log, the "
        "CAP lines and ω_sp floors of Figures 1-3) and ζ_sp and the phugoid ζ_p against their "
        "bounds (--axis longitudinal: those alone; --axis lateral: the lateral ones) "
        "(needs matplotlib).",
        show_default=False,
    ),
]

AxisOpt = Annotated[
    str | None,
    typer.Option(
        "--axis",
        help="Which axis [-]: lateral, longitudinal or both (default: both when the aircraft "
        "file has a longitudinal section, else lateral).",
        show_default=False,
    ),
]

OPTIONS = {"aircraft_class": "--class", "category": "--category", "axis": "--axis"}
"""The option of each parameter of flightmech.modal.modes."""


def _option_checked(text: str | None, option: str, fn) -> str | None:
    if text is None:
        return None
    try:
        return fn(text)
    except InputError as exc:
        raise InputError(Problem(exc.problems[0].message, option)) from None


def _as_options(exc: InputError) -> InputError:
    """The error with the problems about modes()'s parameters naming the options instead."""
    problems = [
        Problem(p.message, OPTIONS[p.path]) if p.kind == "parameter" and p.path in OPTIONS else p
        for p in exc.problems
    ]
    return InputError(problems)


def _condition_line(res: ModeAnalysis, units: UnitSystem = SI) -> str:
    d = res.derivatives
    return (
        f"V {quantity_text(d.V, 'm/s', units)}, n {d.load_factor:g}, "
        f"alpha_e {math.degrees(d.alpha):.4g} deg, "
        f"theta_e {math.degrees(d.theta):.4g} deg, q_e {d.q_e:.5g} rad/s"
    )


def build_report(
    res: ModeAnalysis,
    ac,
    file: str,
    *,
    detail: bool,
    conventions: str = "notes",
    units: UnitSystem = SI,
) -> Report:
    """The report of ``fm modes``: the short form, or everything with ``detail`` (``res`` in the
    ``conventions`` the header states: only the roll gain -l_δa/l_p and l_δa of the
    approximations depend on the sign of a control)."""
    header = [("file", file), *conventions_lines(ac, conventions)]
    header.append(("condition", _condition_line(res, units)))
    header += moved_alpha_lines(res.condition)
    if detail:
        poly = words.polynomial_text(res.polynomial.coefficients)
        header.append(("polynomial", poly + " = det(sI - A)"))
    header.append(("roots", res.pattern.kind + ": " + words.describe_pattern(res.pattern)))
    tables: list[Table] = []
    if detail:
        sym_cols = words.condition_columns()
        tables.append(
            Table("condition", "Flight condition and trim", sym_cols, condition_rows(res.condition))
        )
        tables.append(words.polynomial_table(res))
    tables += [words.modes_table(res), words.times_table(res)]
    if detail:
        tables.append(words.roots_detail_table(res))
        tables.append(words.approximations_table(res, show_primed=float(ac.mass.Ixz) != 0.0))
    hqt = words.handling_table(res)
    if hqt is not None:
        tables.append(hqt)
    notes = []
    if detail:
        notes.append(words.spiral_text(res.spiral_criterion))
    elif res.spiral_criterion.agrees is False:
        notes.append(words.spiral_warning(res.spiral_criterion))
    notes.append(f"verdict: {words.verdict_text(res)}")
    notes += words.grading_notes(res)
    return Report(
        f"fm modes: {ac.name}",
        header=header,
        tables=tables,
        notes=notes,
        data=res.to_dict(),
        csv_table="csv",
        units=units,
    )


def modes(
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
    aircraft_class: ClassOpt = None,
    category: CategoryOpt = None,
    detail: DetailOpt = False,
    plot: PlotOpt = None,
    axis: AxisOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
    conventions: ConventionsOpt = "notes",
    units: UnitsOpt = "si",
) -> None:
    """Lateral-directional modes (and the longitudinal ones, short period and phugoid, when the
    file has a longitudinal section; --axis): the roots named (roll, spiral, dutch roll, short
    period, phugoid, or what was found), their damping, natural frequency, time to half or
    double amplitude, period, cycles and |φ/β|, the verdict and the MIL-F-8785C Levels. With
    --detail also the characteristic polynomial (closed form of note 001 §7, checked against
    det(sI - A)), the approximations of note 001 §6 with their % error and the spiral
    criterion; for the longitudinal axis the quartic with its closed-form check, the elevator
    per g and margins, the short-period and phugoid approximations (two-state, Lanchester,
    speed derivatives, quasi-static) and the MIL-F-8785C 3.2.1.2 and 3.2.2.1 Levels.

    CSV: one row per mode (sigma_1_s, omega_n_rad_s, t_half_s, ...). JSON: everything, including
    the polynomial and the state matrix.
    """
    fmt, conv, system = check_format(fmt), check_conventions(conventions), check_units(units)
    cls = _option_checked(aircraft_class, "--class", hq.normalise_class)
    cat = _option_checked(category, "--category", hq.normalise_category)
    ac = load(file).aircraft
    ac = apply_condition(
        ac,
        ConditionOptions(condition, altitude, mach, speed, density, alpha, theta, load_factor, g),
    )
    axis = _axis(axis)
    if plot is not None:
        from ..figures import check_figure

        check_figure(plot, ac.files, "--plot")
    if axis == "longitudinal":
        _longitudinal_only(ac, file, cls, cat, detail=detail, fmt=fmt, output=output, plot=plot)
        return
    try:
        model = with_file_signs(ac) if conv == "file" else ac  # the roll gain per file δa
        extra = {} if axis is None else {"axis": axis}
        res = analyse(model, ac.condition, aircraft_class=cls, category=cat, **extra)
    except InputError as exc:
        raise _as_options(exc) from None
    report = build_report(res, ac, file, detail=detail, conventions=conv, units=system)
    if res.longitudinal is not None:
        report.tables += longitudinal_tables(res.longitudinal, detail=detail)
        report.notes.append(f"longitudinal verdict: {_long_verdict(res.longitudinal)}")
    report.warnings += _lift_warnings(res)
    if fmt == "csv":
        report.tables = [words.csv_table(res)]
    elif fmt == "json":  # the API's facts (to_dict) under the title and header, no printed table
        report.tables, report.notes = [], []
    chart = None
    if plot is not None:  # built before anything is written: an ungraded analysis has no chart
        from ..level_plot import modes_figure

        chart = modes_figure(res, ac)
    emit(report, fmt, output, inputs=ac.files, detail=detail)
    if chart is not None:
        from ..figures import save_figure

        save_figure(chart, plot, ac.files, "--plot")


AXES = (*_REGISTRY_AXES, "both")
"""The values of --axis: the registry's axes and both."""


def _axis(axis: str | None) -> str | None:
    if axis is None or axis in AXES:
        return axis
    raise InputError(
        Problem(
            f"not a valid axis (expected one of {', '.join(AXES)}, got {axis!r})",
            "--axis",
        )
    )


def longitudinal_tables(lon, *, detail: bool) -> list[Table]:
    """The longitudinal block of ``fm modes``: the quartic and its check (detail), the roots, the
    trim, the approximations (detail), the Levels."""
    tables: list[Table] = []
    if detail:
        tables.append(words.long_polynomial_table(lon))
    tables += [words.long_modes_table(lon), words.long_trim_table(lon)]
    if detail:
        tables.append(words.long_approximations_table(lon))
    hqt = words.long_handling_table(lon)
    if hqt is not None:
        tables.append(hqt)
    return tables


def _long_verdict(lon) -> str:
    unstable = [words.mode_name(m) for m in lon.modes if m.stability.name == "UNSTABLE"]
    text = "unstable: " + ", ".join(unstable) if unstable else "every longitudinal mode decays"
    if lon.handling is not None and lon.levels.overall is not None:
        text += f"; MIL-F-8785C {words.level_text(lon.levels.overall)}"
    return text


def _lift_warnings(res) -> list[str]:
    """The warning of a condition outside the lift model's range (flightmech.liftrange): of the
    lateral analysis (``res`` a ModeAnalysis, its longitudinal modes at the same condition), or
    of the longitudinal one alone (a LongitudinalModes)."""
    from ..lift_words import lift_warning

    lon = getattr(res, "longitudinal", res)
    lateral = res.lift_range if res is not lon else None
    if lateral is not None:
        axes = "lateral and longitudinal" if lon is not None else "lateral"
        text = lift_warning(lateral, axes)
    else:
        text = None if lon is None else lift_warning(lon.lift_range)
    return [] if text is None else [f"warning: {text}"]


def _longitudinal_only(ac, file, cls, cat, *, detail, fmt, output, plot=None) -> None:
    """``--axis longitudinal``: one :func:`flightmech.longitudinal_modes` call."""
    from flightmech.longmodal import longitudinal_modes

    require_longitudinal(ac, "--axis", "longitudinal")
    try:
        lon = longitudinal_modes(ac, ac.condition, aircraft_class=cls, category=cat)
    except InputError as exc:
        raise _as_options(exc) from None
    report = longitudinal_report(lon, ac, file, detail=detail, fmt=fmt)
    if plot is not None:  # built before anything is written: an ungraded analysis has no chart
        from ..level_plot import longitudinal_modes_figure

        chart = longitudinal_modes_figure(lon, ac)
    emit(report, fmt, output, inputs=ac.files, detail=detail)
    if plot is not None:
        from ..figures import save_figure

        save_figure(chart, plot, ac.files, "--plot")


def longitudinal_report(lon, ac, file: str, *, detail: bool, fmt: str = "table") -> Report:
    """The report of ``fm modes --axis longitudinal`` (also a section of ``fm report``)."""
    d = lon.derivatives
    line = (
        f"V {d.V:.5g} m/s, n {d.n:g}, alpha_e {math.degrees(d.alpha_e):.4g} deg, "
        f"gamma_e {math.degrees(d.gamma_e):.4g} deg, CL_e {d.CL_e:.4g}, CD_e {d.CD_e:.4g}"
    )
    header = [("file", file), *conventions_lines(ac), ("condition", line)]
    header += moved_alpha_lines(lon.condition)
    if detail:
        header.append(("polynomial", words.polynomial_text(lon.polynomial) + " = det(sI - A)"))
    header.append(("roots", words.long_pattern_text(lon)))
    report = Report(
        f"fm modes: {ac.name} (longitudinal)",
        header=header,
        tables=longitudinal_tables(lon, detail=detail),
        notes=[f"verdict: {_long_verdict(lon)}"],
        data=lon.to_dict(),
        csv_table="csv",
        warnings=_lift_warnings(lon),
    )
    if fmt == "csv":
        report.tables = [words.long_csv_table(lon)]
    elif fmt == "json":
        report.tables, report.notes = [], []
    return report


def register(app: typer.Typer) -> None:
    app.command("modes")(modes)
