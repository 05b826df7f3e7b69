"""``fm modes FILE``: lateral-directional modes, the notes' approximations, MIL-F-8785C Levels."""

from __future__ import annotations

import math
from dataclasses import asdict
from typing import Annotated

import typer

from flightmech import handling as hq
from flightmech.errors import InputError, Problem
from flightmech.lateral import lateral_derivatives
from flightmech.modal import NEUTRAL_TOL, POLY_RTOL, ModeAnalysis, analyse_modes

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
)
from ..output import Column, Report, Table, emit
from .derivatives import condition_rows

STATES = ("phi", "beta", "p", "r")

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


def _num(x):
    """A float for the tables: None for NaN (not applicable)."""
    if x is None:
        return None
    x = float(x)
    return None if math.isnan(x) else x


def _zeta(m) -> float | None:
    """ζ for the tables: none for a neutral real root (ζ = -σ/|σ| would be the sign of rounding)."""
    if m.stability == "neutral" and not m.oscillatory:
        return None
    return _num(m.zeta)


def _rounding_zero(x: float | None, res: ModeAnalysis) -> bool:
    """True when a full-model value is zero to rounding: |x| <= NEUTRAL_TOL max|s| (neutral)."""
    if x is None or not math.isfinite(x):
        return False
    scale = max(abs(complex(z)) for z in res.pattern.roots)
    return abs(x) <= NEUTRAL_TOL * scale


def _errors(c, res: ModeAnalysis) -> tuple:
    """The % errors of a comparison row; none against a full-model value that is zero to rounding
    (a neutral spiral: 100 (a - 1e-16)/1e-16 means nothing)."""
    if _rounding_zero(c.full, res):
        return None, None
    return c.error_uncoupled, c.error_primed


def _root_text(z: complex, pair: bool) -> str:
    if not pair:
        return f"{z.real + 0.0:.5g}"
    return f"{z.real + 0.0:.5g} ± {abs(z.imag):.5g}i"


def _poly_text(coeffs) -> str:
    a = [float(c) for c in coeffs]
    text = "s^4"
    for k, c in enumerate(a[1:], start=1):
        power = 4 - k
        term = f"{abs(c):.5g}" + (f" s^{power}" if power > 1 else " s" if power == 1 else "")
        text += f" {'-' if c < 0 else '+'} {term}"
    return text


def _option_checked(text: str | None, option: str, fn) -> str | None:
    if text is None:
        return None
    try:
        return fn(text)
    except InputError as exc:
        raise InputError(Problem(exc.problems[0].message, option)) from None


# ------------------------------------------------------------------------------------------------
# Tables
# ------------------------------------------------------------------------------------------------

ROOT_COLUMNS = [
    Column("mode"),
    Column("eigenvalue", "eigenvalue", "1/s"),
    Column("sigma", "real part σ", "1/s"),
    Column("omega_d", "ω_d", "rad/s"),
    Column("omega_n", "ω_n", "rad/s"),
    Column("zeta", "ζ"),
    Column("status"),
]
TIME_COLUMNS = [
    Column("mode"),
    Column("tau", "τ = -1/σ", "s"),
    Column("t_half", "T½", "s"),
    Column("t_double", "T2", "s"),
    Column("period", "period", "s"),
    Column("cycles", "cycles"),
    Column("phi_beta", "|φ/β|"),
]

CSV_COLUMNS = [
    Column("mode"),
    Column("name"),
    Column("pattern"),
    Column("load_factor"),
    Column("V", unit="m/s"),
    Column("eigenvalue_re", unit="1/s"),
    Column("eigenvalue_im", unit="1/s"),
    Column("sigma", unit="1/s"),
    Column("omega_d", unit="rad/s"),
    Column("omega_n", unit="rad/s"),
    Column("zeta"),
    Column("tau", unit="s"),
    Column("t_half", unit="s"),
    Column("t_double", unit="s"),
    Column("period", unit="s"),
    Column("cycles"),
    Column("phi_beta"),
    Column("stability"),
]


def _root_rows(res: ModeAnalysis) -> list[list]:
    return [
        [
            m.name,
            _root_text(m.eigenvalue, m.oscillatory),
            m.sigma,
            m.omega_d,
            m.omega_n,
            _zeta(m),
            m.stability,
        ]
        for m in res.modes
    ]


def _time_rows(res: ModeAnalysis) -> list[list]:
    rows = []
    for m in res.modes:
        neutral = m.stability == "neutral"
        t_half = "neutral" if neutral else (None if m.stability == "UNSTABLE" else m.time_to_half)
        t_double = "neutral" if neutral else (None if m.stability == "stable" else m.time_to_double)
        tau = "neutral" if neutral else m.time_constant
        cyc = None if math.isnan(m.cycles) else ("∞" if math.isinf(m.cycles) else m.cycles)
        rows.append([m.name, tau, t_half, t_double, _num(m.period), cyc, m.phi_beta])
    return rows


def _csv_rows(res: ModeAnalysis) -> list[list]:
    d = res.derivatives
    rows = []
    for m in res.modes:
        rows.append(
            [
                m.key,
                m.name,
                res.pattern.kind,
                _num(d.load_factor),
                float(d.V),
                m.eigenvalue.real,
                m.eigenvalue.imag,
                m.sigma,
                m.omega_d,
                m.omega_n,
                _zeta(m),
                m.time_constant,
                m.time_to_half,
                m.time_to_double,
                _num(m.period),
                _num(m.cycles),
                _num(m.phi_beta),
                m.stability,
            ]
        )
    return rows


def _polynomial_table(res: ModeAnalysis) -> Table:
    t = res.polynomial
    cols = [
        Column("symbol"),
        Column("closed_form", "closed form (note 001 §7)"),
        Column("numeric", "det(sI - A)"),
        Column("rel_diff", "rel. diff."),
        Column("unit"),
        Column("description"),
    ]
    inter = [
        ("q_e tanθ_e", t.qe_tan_theta, "1/s", "A[0,0]"),
        ("B_α", t.B_alpha, "1/s^2", "l_β sinα_e - n_β cosα_e"),
        ("Q_pr", t.Q_pr, "1/s^2", "l_p n_r - l_r n_p"),
        ("B_θ", t.B_theta, "1/s^2", "l_β cosθ_e + n_β sinθ_e"),
        ("A_β", t.A_beta, "1/s^3", "Q_pβ cosα_e + Q_rβ sinα_e"),
        ("Q_pβ", t.Q_pbeta, "1/s^3", "l_p n_β - l_β n_p"),
        ("Q_rβ", t.Q_rbeta, "1/s^3", "l_r n_β - l_β n_r"),
        ("T_β", t.T_beta, "1/s^3", "Q_rβ cosθ_e - Q_pβ sinθ_e"),
    ]
    rows = [[s, v, None, None, u, desc] for s, v, u, desc in inter]
    desc = {
        1: "-(Y_β/V + n_r + l_p) - q_e tanθ_e",
        2: "note 001 §7",
        3: "note 001 §7",
        4: "-(g/V) T_β + q_e tanθ_e (A_β + (Y_β/V) Q_pr)",
    }
    for k in range(1, 5):
        rows.append(
            [
                f"A{k}",
                float(getattr(t, f"A{k}")),
                res.numeric_coefficients[k],
                res.polynomial_error[k - 1],
                f"1/s^{k}" if k > 1 else "1/s",
                desc[k],
            ]
        )
    return Table(
        "polynomial",
        "Characteristic polynomial s^4 + A1 s^3 + A2 s^2 + A3 s + A4",
        cols,
        rows,
        notes=[
            f"closed form and det(sI - A) agree within {max(res.polynomial_error):.2g} "
            f"(tolerance {POLY_RTOL:g}, relative to the size of each coefficient)"
        ],
    )


def _approx_table(res: ModeAnalysis, show_primed: bool) -> Table:
    cols = [
        Column("quantity"),
        Column("symbol"),
        Column("uncoupled", "§6, Ixz=0"),
        Column("error_uncoupled", "error", "%"),
    ]
    if show_primed:
        cols += [Column("primed", "primed l, n"), Column("error_primed", "error", "%")]
    cols += [Column("full", "full model"), Column("unit")]
    rows = []
    neutral_rows = []
    for c in res.comparisons:
        err_u, err_p = _errors(c, res)
        if _rounding_zero(c.full, res):
            neutral_rows.append(c.quantity)
        row = [c.quantity, c.symbol, _num(c.uncoupled), err_u]
        if show_primed:
            row += [_num(c.primed), err_p]
        row += [c.full if c.full is None else _num(c.full), c.unit]
        rows.append(row)
    basis = (
        "note §6: L_x/I_x and N_x/I_z (I_xz ignored, as the notes' simplified study assumes); "
        "'primed': the I_xz-coupled derivatives of the state matrix"
        if show_primed
        else "I_xz = 0: the note §6 and the primed derivatives are the same"
    )
    notes = [
        basis,
        *(
            [
                f"error — for {', '.join(neutral_rows)}: the full-model value is zero to rounding "
                "(a neutral root), so a relative error means nothing"
            ]
            if neutral_rows
            else []
        ),
        "note 001 §6.1 pure roll (p = -(l_δa/l_p)(1 - e^(l_p t)) δa0), §6.2 spiral, §6.3 dutch "
        "roll (DR); the 3-state cubic (l_p - s)[s(n_r - s) - n_β] + n_p(l_β - s l_r) = 0 keeps n_p",
    ]
    return Table(
        "approximations",
        "Approximations of note 001 §6 against the full 4th-order roots",
        cols,
        rows,
        notes=notes,
    )


def _bounds_text(r) -> str:
    if r.bounds and all(b is not None and math.isinf(b) for b in r.bounds):
        return "not permitted"  # e.g. a coupled roll-spiral mode in Category A (3.3.1.4)
    sign = "≤" if r.kind == "max" else ">"
    parts = ["—" if b is None else ("∞" if math.isinf(b) else f"{b:.3g}") for b in r.bounds]
    return f"{sign} " + " / ".join(parts)


def _handling_table(res: ModeAnalysis) -> Table | None:
    h = res.handling
    if h is None:
        return None
    cols = [
        Column("requirement"),
        Column("value"),
        Column("unit"),
        Column("bounds", "Level 1 / 2 / 3"),
        Column("level"),
        Column("reference", "paragraph"),
    ]
    rows = [
        [
            f"{r.name} ({r.symbol})",
            _num(r.value),
            r.unit,
            _bounds_text(r),
            "worse than 3" if r.level is None else r.level,
            r.reference.replace("MIL-F-8785C ", ""),
        ]
        for r in h.requirements
    ]
    notes = [f"{r.name}: {r.note}" for r in h.requirements if r.note]
    if any(r.value is not None and math.isinf(r.value) for r in h.requirements):
        notes.append(
            "∞: an infinite time (the mode never doubles: it decays or is neutral), which meets "
            "every Level's minimum"
        )
    overall = "worse than Level 3" if h.level is None else f"Level {h.level}"
    return Table(
        "handling",
        f"MIL-F-8785C lateral-directional Levels, Class {h.aircraft_class}, "
        f"Category {h.category}: {overall}",
        cols,
        rows,
        notes=notes + list(h.notes),
    )


# ------------------------------------------------------------------------------------------------
# JSON
# ------------------------------------------------------------------------------------------------


def _data(res: ModeAnalysis, cond) -> dict:
    t = res.polynomial
    p = res.pattern
    sc = res.spiral_criterion
    h = res.handling
    return {
        "condition": {
            "V": float(cond.speed),
            "rho": float(cond.density),
            "alpha_e": float(cond.alpha),
            "theta_e": float(cond.theta),
            "load_factor": float(cond.load_factor),
            "q_e": float(cond.pitch_rate),
            "g": float(cond.g),
            "units": "SI (m/s, kg/m^3, rad, rad/s, m/s^2)",
        },
        "state_matrix": {
            "states": list(STATES),
            "A": res.state_matrix,
            "unit": "SI (rad, s)",
        },
        "polynomial": {
            "closed_form": [1.0, t.A1, t.A2, t.A3, t.A4],
            "numeric": list(res.numeric_coefficients),
            "relative_difference": list(res.polynomial_error),
            "tolerance": POLY_RTOL,
            "intermediates": {
                k: getattr(t, k)
                for k in (
                    "qe_tan_theta",
                    "g_over_V",
                    "Yv_beta",
                    "B_alpha",
                    "Q_pr",
                    "B_theta",
                    "A_beta",
                    "Q_pbeta",
                    "Q_rbeta",
                    "T_beta",
                )
            },
            "text": _poly_text(t.coefficients),
        },
        "pattern": {
            "kind": p.kind,
            "spiral": p.spiral,
            "roll": p.roll,
            "dutch_roll": p.dutch_roll,
            "roll_spiral": p.roll_spiral,
            "roots": list(p.roots),
            "description": p.description,
        },
        "modes": [{**asdict(m), "zeta": _zeta(m)} for m in res.modes],
        "approximations": {
            "uncoupled": asdict(res.uncoupled),
            "primed": asdict(res.primed),
            "comparison": [
                {
                    **asdict(c),
                    **dict(zip(("error_uncoupled", "error_primed"), _errors(c, res), strict=True)),
                }
                for c in res.comparisons
            ],
        },
        "spiral_criterion": asdict(sc),
        "verdict": asdict(res.verdict),
        "handling": None
        if h is None
        else {
            "aircraft_class": h.aircraft_class,
            "category": h.category,
            "level": h.level,
            "requirements": [asdict(r) for r in h.requirements],
            "notes": list(h.notes),
        },
        "handling_note": res.handling_note,
    }


# ------------------------------------------------------------------------------------------------
# Command
# ------------------------------------------------------------------------------------------------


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
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
) -> None:
    """Lateral-directional modes: the characteristic polynomial (closed form of note 001 §7,
    checked against det(sI - A)), the roots named (roll, spiral, dutch roll, or what was found),
    their time to half or double amplitude, periods and damping, the approximations of note 001
    §6 with their % error, the spiral criterion, the verdict and the MIL-F-8785C Levels.

    CSV: one row per mode (sigma_1_s, omega_n_rad_s, t_half_s, ...). JSON: everything, including
    the polynomial and the state matrix.
    """
    fmt = check_format(fmt)
    cls = _option_checked(aircraft_class, "--class", hq.normalise_class)
    cat = _option_checked(category, "--category", hq.normalise_category)
    ac = load(file).aircraft
    spec = condition_spec(
        ac,
        ConditionOptions(condition, altitude, mach, speed, density, alpha, theta, load_factor, g),
    )
    d, cond = lateral_derivatives(ac, spec)
    cls = cls or ac.handling.aircraft_class
    cat = cat or ac.handling.category
    if (cls is None) != (cat is None):
        missing = "--category" if cat is None else "--class"
        raise InputError(
            Problem(
                "MIL-F-8785C grading needs both a class and a category (expected it as an "
                "option or in the aircraft file's handling section, got neither)",
                missing,
            )
        )
    res = analyse_modes(d, aircraft_class=cls, category=cat)

    header = [("file", file), *conventions_lines(ac)]
    header.append(
        (
            "condition",
            f"V {cond.speed:.5g} m/s, n {cond.load_factor:g}, "
            f"alpha_e {math.degrees(cond.alpha):.4g} deg, theta_e {math.degrees(cond.theta):.4g} "
            f"deg, q_e {cond.pitch_rate:.5g} rad/s",
        )
    )
    header.append(("polynomial", _poly_text(res.polynomial.coefficients) + " = det(sI - A)"))
    header.append(("roots", res.pattern.kind + ": " + res.pattern.description))

    sym_cols = [Column("symbol"), Column("value"), Column("unit"), Column("description")]
    show_primed = float(ac.mass.Ixz) != 0.0
    tables = [
        Table("condition", "Flight condition and trim", sym_cols, condition_rows(cond)),
        _polynomial_table(res),
        Table("roots", "Modes: roots", ROOT_COLUMNS, _root_rows(res)),
        Table(
            "times",
            "Modes: time to half amplitude T½, time to double T2 (UNSTABLE), period",
            TIME_COLUMNS,
            _time_rows(res),
            notes=[
                "τ = -1/σ (negative: growing); cycles: to half amplitude, or to double when "
                "UNSTABLE; |φ/β| from the eigenvector (rad/rad)",
                "neutral: a real part zero to rounding (|σ| <= 1e-10 max|s|): τ, T½ and T2 are "
                "infinite (∞, the amplitude neither halves nor doubles) and so are the cycles of "
                "a neutral oscillation; a neutral real root has no ζ; "
                "—: not applicable (T2 of a decaying mode, T½ of a growing one, the period and "
                "cycles of a real root)",
            ],
        ),
        _approx_table(res, show_primed),
    ]
    hqt = _handling_table(res)
    if hqt is not None:
        tables.append(hqt)
    tables.append(Table("csv", "Modes (one row per mode)", CSV_COLUMNS, _csv_rows(res)))
    notes = [
        res.spiral_criterion.text,
        f"verdict: {res.verdict.text}",
    ]
    if res.handling_note:
        notes.append(res.handling_note)
    report = Report(
        f"fm modes: {ac.name}",
        header=header,
        tables=tables,
        notes=notes,
        data=_data(res, cond),
        csv_table="csv",
    )
    if fmt == "table":
        report.tables = [t for t in report.tables if t.key != "csv"]
    emit(report, fmt, output, inputs=(file,))


def register(app: typer.Typer) -> None:
    app.command("modes")(modes)
