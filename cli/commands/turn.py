"""``fm turn FILE``: the steady horizontal turn of note 000 — four control cases, two models."""

from __future__ import annotations

import math
from typing import Annotated

import typer

from flightmech import units as U
from flightmech.errors import InputError, Problem, TurnError
from flightmech.turning import CASES, MODELS, TurnResult, TurnSolution, reading, spiral_remark
from flightmech.turning import steady_turn as _steady_turn

from ..common import (
    AltitudeOpt,
    ConditionFileOpt,
    ConditionOptions,
    DensityOpt,
    FileArg,
    FormatOpt,
    GravityOpt,
    MachOpt,
    OutputOpt,
    SpeedOpt,
    check_format,
    condition_spec,
    conventions_lines,
    load,
    parse_option,
)
from ..output import Column, Report, Table, emit

OmegaOpt = Annotated[
    str | None,
    typer.Option(
        "--omega",
        help="Turn rate about the vertical [deg/s, or with unit: 90deg/min, 0.0262rad/s]; "
        "> 0 right turn, < 0 left.",
        show_default=False,
    ),
]
BankOpt = Annotated[
    str | None,
    typer.Option(
        "--bank",
        help="Coordinated bank [deg], 0 < |bank| < 90: Omega = g tan(bank) / V; < 0 left.",
        show_default=False,
    ),
]
RadiusOpt = Annotated[
    str | None,
    typer.Option(
        "--radius",
        help="Turn radius [m, or with unit: 5nmi, 30000ft]: Omega = V / R; < 0 left.",
        show_default=False,
    ),
]
TurnLoadFactorOpt = Annotated[
    str | None,
    typer.Option(
        "--load-factor",
        "-n",
        help="Coordinated load factor [-], |n| > 1: n = 1 / cos(bank); < 0 left.",
        show_default=False,
    ),
]
ModelOpt = Annotated[
    str,
    typer.Option(
        "--model",
        help="simplified (note 000 eqs 11-13), full (eqs 5-7, all terms) or both.",
        case_sensitive=False,
    ),
]
StrictOpt = Annotated[
    bool,
    typer.Option(
        "--strict",
        help="Exit with status 1 when a case has no solution or exceeds a control limit.",
    ),
]

_OPTION_NAMES = {
    "omega": "--omega",
    "bank": "--bank",
    "radius": "--radius",
    "load_factor": "--load-factor",
    "turn": "--omega/--bank/--radius/--load-factor",
    "model": "--model",
}

_ANGLE_COLS = (
    ("beta", "β"),
    ("phi", "φ"),
    ("delta_a", "δa"),
    ("delta_r", "δr"),
)


def _deg(x: float | None) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return U.convert(x, "deg") + 0.0  # no negative zero in the output


def _num(x: float | None) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return float(x) + 0.0


def _case_label(s: TurnSolution) -> str:
    return s.case.label


def _tables(result: TurnResult) -> list[Table]:
    sols = result.solutions
    cases = Table(
        "cases",
        "Steady turn: the four control cases (note 000)",
        [
            Column("case"),
            Column("model"),
            *(Column(n, lab, "deg", 4) for n, lab in _ANGLE_COLS),
            Column("n", "n", "", 4),
            Column("status"),
        ],
        [
            [
                _case_label(s),
                s.model,
                *(_deg(getattr(s, n)) for n, _ in _ANGLE_COLS),
                _num(s.load_factor),
                s.status,
            ]
            for s in sols
        ],
    )
    ratios = Table(
        "ratios",
        "Ratios to the turn rate, lateral load factor and attitude",
        [
            Column("case"),
            Column("model"),
            Column("beta_per_omega", "β/Ω", "s", 4),
            Column("delta_a_per_omega", "δa/Ω", "s", 4),
            Column("delta_r_per_omega", "δr/Ω", "s", 4),
            Column("tan_phi_per_omega", "tanφ/Ω", "s", 4),
            Column("n_y", "n_y", "", 3),
            Column("theta", "θ", "deg", 4),
            Column("alpha", "α", "deg", 4),
        ],
        [
            [
                _case_label(s),
                s.model,
                _num(s.beta_per_omega),
                _num(s.delta_a_per_omega),
                _num(s.delta_r_per_omega),
                _num(s.tan_phi_per_omega),
                _num(s.lateral_load_factor),
                _deg(s.theta),
                _deg(s.alpha),
            ]
            for s in sols
        ],
        notes=[
            "ratios in rad per rad/s = s (note 000 prints β/Ω = V/Y_β = −5.537 s in case a); "
            "n_y = side force / weight; θ, α: full model only"
        ],
    )
    primary = result.models[0]
    read_rows = []
    for case in CASES:
        s = result.solution(case.key, primary)
        text = reading(s)
        if len(result.models) > 1:
            f = result.solution(case.key, "full")
            ft = reading(f)
            if _directions(f) != _directions(s):
                text += f" — full model: {ft}"
        read_rows.append([case.label, text])
    readings = Table(
        "reading",
        f"What the signs mean ({primary} model; {result.direction} turn)",
        [Column("case"), Column("reading")],
        read_rows,
        notes=[
            "β > 0: relative wind from the right; φ > 0: right wing down; δa > 0: stick to the "
            "LEFT; δr > 0: LEFT pedal (the notes' signs).",
            *_stick_note(result),
        ],
    )
    wide_cols = [
        Column("case_key", "case"),
        Column("case"),
        Column("model"),
        Column("omega", "Ω", "deg/s"),
        *(Column(n, lab, "deg") for n, lab in _ANGLE_COLS),
        Column("beta_per_omega", "β/Ω", "s"),
        Column("delta_a_per_omega", "δa/Ω", "s"),
        Column("delta_r_per_omega", "δr/Ω", "s"),
        Column("tan_phi_per_omega", "tanφ/Ω", "s"),
        Column("n", "n", ""),
        Column("n_y", "n_y", ""),
        Column("radius", "R", "m"),
        Column("phi_coordinated", "φ coord.", "deg"),
        Column("theta", "θ", "deg"),
        Column("alpha", "α", "deg"),
        Column("p", "p", "deg/s"),
        Column("q", "q", "deg/s"),
        Column("r", "r", "deg/s"),
        Column("solved"),
        Column("exceeds_limit"),
        Column("status"),
    ]
    wide_rows = [
        [
            s.case.key,
            s.case.name,
            s.model,
            U.convert(s.omega, "deg/s"),
            *(_deg(getattr(s, n)) for n, _ in _ANGLE_COLS),
            _num(s.beta_per_omega),
            _num(s.delta_a_per_omega),
            _num(s.delta_r_per_omega),
            _num(s.tan_phi_per_omega),
            _num(s.load_factor),
            _num(s.lateral_load_factor),
            s.radius,
            _deg(s.phi_coordinated),
            _deg(s.theta),
            _deg(s.alpha),
            *(None if not math.isfinite(x) else U.convert(x, "deg/s") for x in (s.p, s.q, s.r)),
            s.solved,
            bool(s.exceeded),
            s.status,
        ]
        for s in sols
    ]
    tables = [cases, ratios, readings]
    if len(result.models) > 1:
        diff_rows = []
        for case in CASES:
            a, b = result.solution(case.key, "simplified"), result.solution(case.key, "full")
            diff_rows.append(
                [case.label]
                + [
                    (
                        None
                        if None in (_deg(getattr(b, n)), _deg(getattr(a, n)))
                        else _deg(getattr(b, n)) - _deg(getattr(a, n))
                    )
                    for n, _ in _ANGLE_COLS
                ]
            )
        tables.append(
            Table(
                "difference",
                "Full minus simplified",
                [Column("case"), *(Column(n, f"Δ{lab}", "deg", 3) for n, lab in _ANGLE_COLS)],
                diff_rows,
                notes=[
                    "the full model keeps the control side forces Y_δa, Y_δr, the cross "
                    "derivatives l_δr, n_δa, p = −Ω sinθ, q = Ω cosθ sinφ, r = Ω cosθ cosφ, the "
                    "Ω² inertia terms with Ixz, and α, θ trimmed at the turn's load factor"
                ],
            )
        )
    tables.append(Table("wide", "All values", wide_cols, wide_rows))
    return tables


def _stick_note(result: TurnResult) -> list[str]:
    """Note 000's explanation, when the coordinated turn is held with the stick against it."""
    b = result.solution("b", result.models[0])
    if not (b.solved and b.delta_a * b.omega > 0):  # delta_a > 0 is stick left
        return []
    turn = result.direction
    other = "LEFT" if turn == "right" else "RIGHT"
    return [
        f"The steady {turn} turn is held with the stick to the {other} (case b, "
        "δa/Ω = −l_r/l_δa): rolling into the turn needs the stick into it, but once the turn is "
        "established the ailerons only balance the rolling moment l_r r of the yaw rate, "
        "which would steepen the bank (note 000, case b)."
    ]


def _directions(s: TurnSolution) -> tuple:
    def sign(x):
        return 0 if not math.isfinite(x) or abs(x) < 1e-12 else (1 if x > 0 else -1)

    return tuple(sign(getattr(s, n)) for n, _ in _ANGLE_COLS)


def _given_text(result: TurnResult, text: str) -> str:
    name = _OPTION_NAMES[result.given]
    return f"{name} {text}"


def _rename(exc: InputError) -> InputError:
    return InputError(
        [
            Problem(p.message, _OPTION_NAMES.get(p.path, p.path), p.file, p.line, p.column)
            for p in exc.problems
        ]
    )


def turn(
    file: FileArg,
    omega: OmegaOpt = None,
    bank: BankOpt = None,
    radius: RadiusOpt = None,
    load_factor: TurnLoadFactorOpt = None,
    model: ModelOpt = "both",
    strict: StrictOpt = False,
    condition: ConditionFileOpt = None,
    altitude: AltitudeOpt = None,
    mach: MachOpt = None,
    speed: SpeedOpt = None,
    density: DensityOpt = None,
    g: GravityOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
) -> None:
    """Steady horizontal turn (note 000): (a) wings level, (b) coordinated, (c) stick only,
    (d) pedals only — sideslip, bank, aileron and rudder, their ratios to the turn rate, the
    load factor and radius, and what the signs mean.

    Give exactly one of --omega, --bank, --radius, --load-factor (negative: left turn).
    A case beyond the aircraft's control limits or without a solution is flagged (exit 0,
    or 1 with --strict). CSV: one row per case and model, all values.
    """
    fmt = check_format(fmt)
    model = model.lower()
    problems: list[Problem] = []
    values: dict[str, float | None] = {}
    texts = {"omega": omega, "bank": bank, "radius": radius, "load_factor": load_factor}
    kinds = {
        "omega": (U.ANGULAR_RATE, "deg/s"),
        "bank": (U.ANGLE, "deg"),
        "radius": (U.LENGTH, None),
        "load_factor": (U.DIMENSIONLESS, None),
    }
    for key, text in texts.items():
        try:
            q = parse_option(text, _OPTION_NAMES[key], *kinds[key])
        except InputError as exc:
            problems.extend(exc.problems)
            q = None
        values[key] = None if q is None else q.value
    given = [_OPTION_NAMES[k] for k, t in texts.items() if t is not None]
    if len(given) != 1:
        problems.append(
            Problem(
                "give exactly one turn specification (expected one of --omega, --bank, "
                f"--radius, --load-factor, got {' and '.join(given) if given else 'none'})",
                _OPTION_NAMES["turn"],
            )
        )
    if model not in (*MODELS, "both"):
        problems.append(
            Problem(f"unknown model (expected simplified, full or both, got {model!r})", "--model")
        )
    if problems:
        raise InputError(problems)
    ac = load(file).aircraft
    spec = condition_spec(
        ac, ConditionOptions(condition, altitude, mach, speed, density, None, None, None, g)
    )
    try:
        result = _steady_turn(ac, spec, model=model, **values)
    except InputError as exc:
        raise _rename(exc) from None
    given_text = next(t for k, t in texts.items() if t is not None)
    c = result.coefficients
    lim = result.limits
    lim_text = ", ".join(
        f"|{sym}| ≤ {U.convert(v, 'deg'):.4g}°"
        for sym, v in (("δa", lim.delta_a), ("δr", lim.delta_r))
        if v is not None
    )
    header = [
        ("file", file),
        (
            "turn",
            f"{result.direction}, Ω = {U.convert(result.omega, 'deg/s'):.6g} deg/s "
            f"= {result.omega:.6g} rad/s (given {_given_text(result, given_text)})",
        ),
        (
            "condition",
            f"V = {result.speed:.5g} m/s, ρ = {result.condition.density:.5g} kg/m^3, "
            f"g = {result.g:.6g} m/s^2, level flight",
        ),
        (
            "radius",
            f"R = V/|Ω| = {result.radius:.5g} m",
        ),
        (
            "coordinated",
            f"tan φ = ΩV/g = {math.tan(result.phi_coordinated):.5g}: "
            f"φ = {U.convert(result.phi_coordinated, 'deg'):.4f}°, "
            f"n = 1/cos φ = {result.load_factor_coordinated:.5g}",
        ),
        (
            "derivatives (note 000, Ixz dropped)",
            f"Y_β/V {c.Y_beta / c.V:.4g} 1/s, l_β {c.l_beta:.4g}, l_r {c.l_r:.4g}, "
            f"l_δa {c.l_delta_a:.4g}, n_β {c.n_beta:.4g}, n_r {c.n_r:.4g}, "
            f"n_δr {c.n_delta_r:.4g}",
        ),
        ("control limits", lim_text or "none given (not checked)"),
        *conventions_lines(ac),
    ]
    models_note = {
        "simplified": "simplified: note 000 eqs (11)-(13) — l_δr = n_δa = 0, Y_δa = Y_δr = 0, "
        "no Ω² terms, cos θ = cos α = 1; cases (c), (d) solve eq (21)/(24) for φ numerically.",
        "full": "full: note 000 eqs (5)-(7) with all terms (Ixz, Ω² inertia terms, body rates, "
        "control side forces, cross derivatives), γ = 0, α from the lift data at the turn's "
        "load factor; solved with scipy.optimize.root.",
    }
    tables = _tables(result)
    warnings = [
        f"warning: case {s.case.label}, {s.model} model: {s.status}" for s in result.flagged
    ]
    report = Report(
        f"fm turn: {result.aircraft}",
        header=header,
        tables=tables,
        notes=[spiral_remark(result), *(models_note[m] for m in result.models)],
        data={
            "turn": {
                "direction": result.direction,
                "omega_rad_s": result.omega,
                "omega_deg_s": U.convert(result.omega, "deg/s"),
                "given": {"option": _OPTION_NAMES[result.given], "text": given_text},
                "speed_m_s": result.speed,
                "g_m_s2": result.g,
                "radius_m": result.radius,
                "phi_coordinated_deg": U.convert(result.phi_coordinated, "deg"),
                "load_factor_coordinated": result.load_factor_coordinated,
            },
            "spiral": {
                "n_beta_l_r_minus_n_r_l_beta_1_s3": result.spiral,
                "stable": result.spiral_stable,
                "remark": spiral_remark(result),
            },
            "coefficients": {
                "V_m_s": c.V,
                "Y_beta_m_s2": c.Y_beta,
                "Yv_beta_1_s": c.Y_beta / c.V,
                "l_beta_1_s2": c.l_beta,
                "l_r_1_s": c.l_r,
                "l_delta_a_1_s2": c.l_delta_a,
                "n_beta_1_s2": c.n_beta,
                "n_r_1_s": c.n_r,
                "n_delta_r_1_s2": c.n_delta_r,
            },
            "limits_deg": {
                "delta_a": None if lim.delta_a is None else U.convert(lim.delta_a, "deg"),
                "delta_r": None if lim.delta_r is None else U.convert(lim.delta_r, "deg"),
            },
            "models": list(result.models),
            "flagged": [
                {"case": s.case.key, "model": s.model, "status": s.status} for s in result.flagged
            ],
        },
        csv_table="wide",
        warnings=warnings,
    )
    if fmt == "table":
        report.tables = [t for t in report.tables if t.key != "wide"]
    emit(report, fmt, output, inputs=(file,))
    if strict and result.flagged:
        raise TurnError(
            f"{len(result.flagged)} case(s) flagged (--strict): "
            + "; ".join(f"{s.case.label} {s.model}: {s.status}" for s in result.flagged)
        )


def register(app: typer.Typer) -> None:
    app.command("turn")(turn)
