"""``fm turn FILE``: the steady horizontal turn of note 000 — four control cases, two models."""

from __future__ import annotations

from typing import Annotated

import typer

from flightmech import units as U
from flightmech.conventions import in_conventions, in_force
from flightmech.errors import InputError, Problem, TurnError
from flightmech.turning import MODELS, TurnResult
from flightmech.turning import turn as turn_api

from ..common import (
    AILERON_WORDS,
    RUDDER_WORDS,
    AltitudeOpt,
    ConditionFileOpt,
    ConditionOptions,
    ConventionsOpt,
    DensityOpt,
    FileArg,
    FormatOpt,
    GravityOpt,
    MachOpt,
    OutputOpt,
    SpeedOpt,
    UnitsOpt,
    apply_condition,
    check_conventions,
    check_format,
    check_units,
    conventions_lines,
    load,
    parse_option,
)
from ..output import emit
from ..turn_render import OPTION_NAMES, build_report, strict_message

OmegaOpt = Annotated[
    str | None,
    typer.Option(
        "--omega",
        help="Turn rate about the vertical [deg/s, or with unit: 90deg/min, 0.0262rad/s], "
        "non-zero; < 0: a left turn (see --direction).",
        show_default=False,
    ),
]
BankOpt = Annotated[
    str | None,
    typer.Option(
        "--bank",
        help="Coordinated bank [deg], 0 < |bank| < 90: Omega = g tan(bank) / V; < 0: a left "
        "turn (see --direction).",
        show_default=False,
    ),
]
RadiusOpt = Annotated[
    str | None,
    typer.Option(
        "--radius",
        help="Turn radius [m, or with unit: 5nmi, 30000ft], non-zero: Omega = V / R; < 0: a "
        "left turn (see --direction).",
        show_default=False,
    ),
]
TurnLoadFactorOpt = Annotated[
    str | None,
    typer.Option(
        "--load-factor",
        "-n",
        help="Coordinated load factor [-], n > 1: n = 1 / cos(bank). Never negative (a "
        "negative n is a push-over in every other command): a left turn is --direction left.",
        show_default=False,
    ),
]
DirectionOpt = Annotated[
    str | None,
    typer.Option(
        "--direction",
        help="Direction of the turn [-]: right or left. One rule: the turn is left when "
        "--direction left is given or --omega, --bank or --radius is negative, right otherwise; "
        "a negative value with --direction right is an error.",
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
DetailOpt = Annotated[
    bool,
    typer.Option(
        "--detail",
        help="Also show the difference full - simplified and the models' assumptions.",
    ),
]
StrictOpt = Annotated[
    bool,
    typer.Option(
        "--strict",
        help="Exit with status 1 when a case has no solution or exceeds a control limit.",
    ),
]

_KINDS = {
    "omega": (U.ANGULAR_RATE, "deg/s"),
    "bank": (U.ANGLE, "deg"),
    "radius": (U.LENGTH, None),
    "load_factor": (U.DIMENSIONLESS, None),
}
"""The dimension and the default unit of each turn option."""


def _rename(exc: InputError) -> InputError:
    """The problems of the API's parameters, named as options."""
    return InputError(
        [
            Problem(p.message, OPTION_NAMES.get(p.path, p.path), p.file, p.line, p.column)
            for p in exc.problems
        ]
    )


def _parse_turn(texts: dict[str, str | None], model: str) -> dict[str, float | None]:
    """The turn options in SI; every problem of them at once, named as options."""
    problems: list[Problem] = []
    values: dict[str, float | None] = {}
    for key, text in texts.items():
        try:
            q = parse_option(text, OPTION_NAMES[key], *_KINDS[key])
        except InputError as exc:
            problems.extend(exc.problems)
            q = None
        values[key] = None if q is None else q.value
    given = [OPTION_NAMES[k] for k, t in texts.items() if t is not None]
    if len(given) != 1:
        problems.append(
            Problem(
                "give exactly one turn specification (expected one of --omega, --bank, "
                f"--radius, --load-factor, got {' and '.join(given) if given else 'none'})",
                OPTION_NAMES["turn"],
            )
        )
    if model not in (*MODELS, "both"):
        problems.append(
            Problem(f"unknown model (expected simplified, full or both, got {model!r})", "--model")
        )
    if problems:
        raise InputError(problems)
    return values


def _direction(text: str | None) -> str | None:
    """The --direction option as the API takes it (case aside); the API checks it."""
    return None if text is None else text.strip().lower()


def _signs_words(out) -> str:
    """``δa > 0: stick to the RIGHT; δr > 0: LEFT pedal (the file's signs)``."""
    stick = AILERON_WORDS[out.aileron].split()[1].upper()
    pedal = RUDDER_WORDS[out.rudder].split()[0].upper()
    return f"δa > 0: stick to the {stick}; δr > 0: {pedal} pedal (the file's signs)"


def turn(
    file: FileArg,
    omega: OmegaOpt = None,
    bank: BankOpt = None,
    radius: RadiusOpt = None,
    load_factor: TurnLoadFactorOpt = None,
    direction: DirectionOpt = None,
    model: ModelOpt = "both",
    detail: DetailOpt = False,
    strict: StrictOpt = False,
    condition: ConditionFileOpt = None,
    altitude: AltitudeOpt = None,
    mach: MachOpt = None,
    speed: SpeedOpt = None,
    density: DensityOpt = None,
    g: GravityOpt = None,
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
    conventions: ConventionsOpt = "notes",
    units: UnitsOpt = "si",
) -> None:
    """Steady horizontal turn (note 000): (a) wings level, (b) coordinated, (c) stick only,
    (d) pedals only — sideslip, bank, aileron and rudder, their ratios to the turn rate, the
    load factor and radius, and what the signs mean; --detail adds the difference full -
    simplified and the models' assumptions.

    Give exactly one of --omega, --bank, --radius, --load-factor (n > 1). The direction: left
    with --direction left or a negative --omega, --bank or --radius, else right (--direction
    right with a negative value is an error). A case beyond the aircraft's control limits or
    without a solution is flagged (exit 0, or 1 with --strict). CSV: one row per case and
    model, all values.

    Examples: fm turn c182.yaml -n 2 --direction left; fm turn airbus.yaml --omega -1.5deg/s
    """
    fmt, conv, system = check_format(fmt), check_conventions(conventions), check_units(units)
    model = model.lower()
    texts = {"omega": omega, "bank": bank, "radius": radius, "load_factor": load_factor}
    values = _parse_turn(texts, model)
    ac = load(file).aircraft
    ac = apply_condition(
        ac, ConditionOptions(condition, altitude, mach, speed, density, None, None, None, g)
    )
    try:
        result: TurnResult = turn_api(
            ac, ac.condition, model=model, direction=_direction(direction), **values
        )
    except InputError as exc:
        raise _rename(exc) from None
    given_text = next(t for t in texts.values() if t is not None)
    if direction is not None:
        given_text += f" --direction {_direction(direction)}"
    report = build_report(
        result,
        file=file,
        given_text=given_text,
        conventions=conventions_lines(ac, conv),
        fmt=fmt,
        detail=detail,
        shown=in_conventions(result, ac) if conv == "file" else None,
        signs=_signs_words(in_force(ac, conv)) if conv == "file" else "",
        units=system,
    )
    emit(report, fmt, output, inputs=ac.files)
    if strict and result.flagged:
        raise TurnError(strict_message(result))


def register(app: typer.Typer) -> None:
    app.command("turn")(turn)
