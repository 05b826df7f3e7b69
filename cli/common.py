"""Options, loading and the error boundary shared by all commands."""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Annotated

import typer

from flightmech import units as U
from flightmech.errors import InputError, Problem
from flightmech.loader import Loaded, load_aircraft, load_condition
from flightmech.model import Aircraft, ConditionSpec

from .output import FORMATS

# ------------------------------------------------------------------------------------------------
# Shared option types (help states the unit; values accept "NUMBER UNIT")
# ------------------------------------------------------------------------------------------------

FileArg = Annotated[
    str,
    typer.Argument(
        help="Aircraft YAML file; a bare name not found here is taken from the bundled "
        "aircraft (fm aircraft lists them).",
        show_default=False,
    ),
]
FormatOpt = Annotated[
    str,
    typer.Option("--format", "-f", help="Output format: table, csv or json.", case_sensitive=False),
]
OutputOpt = Annotated[
    str | None,
    typer.Option(
        "--output",
        "-o",
        help="Write the output to FILE (through a temporary file, renamed when complete).",
        show_default=False,
    ),
]
ConditionFileOpt = Annotated[
    str | None,
    typer.Option(
        "--condition",
        help="Condition YAML file (the keys of an aircraft file's condition section).",
        show_default=False,
    ),
]
AltitudeOpt = Annotated[
    str | None,
    typer.Option(
        help="Geopotential altitude [m, or with unit: 30000ft, FL300, 9.1km].", show_default=False
    ),
]
MachOpt = Annotated[str | None, typer.Option(help="Mach number [-].", show_default=False)]
SpeedOpt = Annotated[
    str | None,
    typer.Option(help="True airspeed [m/s, or with unit: 250kt, 900km/h].", show_default=False),
]
DensityOpt = Annotated[
    str | None,
    typer.Option(
        help="Air density, overriding the atmosphere [kg/m^3, or slug/ft^3].", show_default=False
    ),
]
AlphaOpt = Annotated[
    str | None,
    typer.Option(
        help="Angle of attack alpha_e instead of the trim [deg, or with unit: 0.07rad].",
        show_default=False,
    ),
]
ThetaOpt = Annotated[
    str | None,
    typer.Option(
        help="Pitch angle theta_e (default: alpha_e, gamma = 0) [deg].", show_default=False
    ),
]
LoadFactorOpt = Annotated[
    str | None,
    typer.Option(
        "--load-factor",
        "-n",
        help="Load factor n [-] (negative: push-over); q_e = g (n - 1) / V, alpha_e trimmed at n.",
        show_default=False,
    ),
]
GravityOpt = Annotated[
    str | None, typer.Option("--g", help="Acceleration of gravity [m/s^2].", show_default=False)
]


@dataclass
class ConditionOptions:
    """The condition options of a command, as typed."""

    condition: str | None = None
    altitude: str | None = None
    mach: str | None = None
    speed: str | None = None
    density: str | None = None
    alpha: str | None = None
    theta: str | None = None
    load_factor: str | None = None
    g: str | None = None


def parse_option(text: str | None, name: str, expected, default_unit: str | None = None):
    """Parse one option value with the units parser; InputError names the option."""
    if text is None:
        return None
    try:
        return U.parse_quantity(text, expected, default_unit=default_unit)
    except InputError as exc:
        raise InputError(Problem(exc.problems[0].message, name)) from None


def check_format(fmt: str) -> str:
    """Validate ``--format``."""
    f = fmt.lower()
    if f not in FORMATS:
        raise typer.BadParameter(
            f"expected one of {', '.join(FORMATS)}, got {fmt!r}", param_hint="--format"
        )
    return f


def condition_spec(aircraft: Aircraft, opts: ConditionOptions) -> ConditionSpec:
    """The aircraft's condition with a condition file and single-value options applied.

    Rules: a condition file replaces the values it gives. Options then replace single values;
    ``--altitude`` drops an explicit density or speed of sound of the file, ``--speed`` drops its
    Mach and ``--mach`` its speed, and ``--load-factor`` without ``--alpha`` drops a stated
    alpha (so that alpha is trimmed at the new load factor).
    """
    spec = aircraft.condition
    if opts.condition:
        spec = load_condition(opts.condition, base=spec)
    problems: list[Problem] = []

    def get(text, name, expected, default_unit=None):
        try:
            return parse_option(text, name, expected, default_unit)
        except InputError as exc:
            problems.extend(exc.problems)
            return None

    alt = get(opts.altitude, "--altitude", U.LENGTH)
    mach = get(opts.mach, "--mach", (U.DIMENSIONLESS, U.MACH))
    speed = get(opts.speed, "--speed", (U.SPEED, U.MACH))
    rho = get(opts.density, "--density", U.DENSITY)
    alpha = get(opts.alpha, "--alpha", U.ANGLE, "deg")
    theta = get(opts.theta, "--theta", U.ANGLE, "deg")
    n = get(opts.load_factor, "--load-factor", U.DIMENSIONLESS)
    g = get(opts.g, "--g", U.ACCELERATION)
    if problems:
        raise InputError(problems)
    changes: dict = {}
    fields = spec.__dict__.copy()
    if alt is not None:
        fields.update(altitude=alt.value, density=None, speed_of_sound=None)
    if speed is not None:
        if speed.dimension == U.MACH:
            fields.update(mach=speed.value, speed=None)
        else:
            fields.update(speed=speed.value, mach=None)
    if mach is not None:
        fields.update(mach=mach.value, speed=None)
    if rho is not None:
        fields.update(density=rho.value)
    if n is not None:
        fields.update(load_factor=n.value)
        if alpha is None:
            fields.update(alpha=None, theta=None)
    if alpha is not None:
        fields.update(alpha=alpha.value, theta=None)  # gamma = 0 unless --theta follows
    if theta is not None:
        fields.update(theta=theta.value)
    if g is not None:
        fields.update(g=g.value)
    for key, q, lo in (("--mach", mach, 0.0), ("--g", g, 0.0), ("--density", rho, 0.0)):
        if q is not None and not q.value > lo:
            problems.append(Problem(f"must be positive (expected a value > 0, got {q.text})", key))
    for key, q in (("--alpha", alpha), ("--theta", theta)):
        if q is not None and abs(q.value) >= math.pi / 2:
            problems.append(
                Problem(f"angle out of range (expected |angle| < 90 deg, got {q.text})", key)
            )
    if problems:
        raise InputError(problems)
    fields.update(changes)
    return ConditionSpec(**fields)


def load(path: str, *, overrides: dict | None = None) -> Loaded:
    """Load an aircraft file; warnings go to stderr."""
    loaded = load_aircraft(path, overrides=overrides)
    for w in loaded.warnings:
        print(str(w), file=sys.stderr)
    return loaded


def conventions_lines(aircraft: Aircraft) -> list[tuple[str, str]]:
    """Header lines echoing the conventions in force and what the file declared."""
    c = aircraft.conventions
    conv = [
        "body axes (x fwd, y right, z down)",
        "rates normalised p*l/V, r*l/V",
        "per rad",
        "δa>0 stick left",
        "δr>0 left pedal",
    ]
    declared = [
        f"form {c.form}",
        f"rates {c.rate_normalisation}",
        c.angle_basis.replace("_", " "),
        f"inertia {c.inertia_axes} axes",
        f"aero {c.aero_axes} axes",
        f"aileron {c.aileron.replace('_', ' ')}",
        f"rudder {c.rudder.replace('_', ' ')}",
    ]
    if c.primed is not None:
        declared.append("primed" if c.primed else "per unit inertia")
    lines = [("conventions", "; ".join(conv)), ("file declared", "; ".join(declared))]
    if aircraft.geometry.unit_reference:
        lines.append(
            ("reference", "derivative-level file: coefficients referred to S = 1 m^2, l = 1 m")
        )
    return lines
