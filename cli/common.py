"""Options, loading and the error boundary shared by all commands."""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass
from typing import Annotated

import typer

from flightmech import units as U
from flightmech.errors import InputError, Problem
from flightmech.loader import load as load_aircraft
from flightmech.loader import load_condition
from flightmech.model import Aircraft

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


CONDITION_OPTIONS = {
    "altitude": "--altitude",
    "mach": "--mach",
    "speed": "--speed",
    "density": "--density",
    "alpha": "--alpha",
    "theta": "--theta",
    "load_factor": "--load-factor",
    "g": "--g",
}
"""The option of each condition parameter of :meth:`ConditionSpec.replace`."""

DEGREES = ("alpha", "theta")
"""Condition options whose bare numbers are degrees (the API takes radians)."""


def as_options(exc: InputError, options: dict[str, str] = CONDITION_OPTIONS) -> InputError:
    """The problems of an API call with each parameter shown as its option (``--load-factor``)."""
    return InputError(
        [
            Problem(p.message, options.get(p.path, p.path), p.file, p.line, p.column, p.severity)
            if p.kind == "parameter"
            else p
            for p in exc.problems
        ]
    )


def _option_text(name: str, text: str) -> str:
    """An option's text for :meth:`ConditionSpec.replace`: a bare angle is in degrees."""
    if name in DEGREES:
        try:
            if math.isfinite(float(text)):
                return f"{text} deg"
        except ValueError:
            pass
    return text


def apply_condition(aircraft: Aircraft, opts: ConditionOptions) -> Aircraft:
    """The aircraft flying at its condition with a condition file and the options applied.

    A condition file replaces the values it gives and is added to ``aircraft.files`` (never
    overwritten by ``--output``); the options then change single values with the rules of
    :meth:`ConditionSpec.replace` (``--altitude`` drops an explicit density or speed of sound,
    ``--speed`` drops the Mach number and ``--mach`` the speed, ``--load-factor`` without
    ``--alpha`` drops a stated alpha so that alpha is trimmed at the new load factor; ``--mach``
    and ``--speed`` together are refused). Problems name the options.
    """
    ac = aircraft
    if opts.condition:
        spec = load_condition(opts.condition, base=ac.condition)
        ac = ac.with_condition(spec, file=os.path.abspath(opts.condition))
    changes = {
        name: _option_text(name, text)
        for name in CONDITION_OPTIONS
        if (text := getattr(opts, name)) is not None
    }
    try:
        return ac.with_condition(ac.condition.replace(**changes))
    except InputError as exc:
        raise as_options(exc) from None


@dataclass(frozen=True)
class Loaded:
    """An aircraft as a command loaded it: ``inputs`` are the files the writer must refuse."""

    aircraft: Aircraft

    @property
    def warnings(self) -> tuple[Problem, ...]:
        return self.aircraft.warnings

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.aircraft.files


def load(path: str, *, overrides: dict | None = None) -> Loaded:
    """Load an aircraft file (bare names resolve to the bundled files); warnings go to stderr."""
    aircraft = load_aircraft(path, overrides=overrides)
    for w in aircraft.warnings:
        print(str(w), file=sys.stderr)
    return Loaded(aircraft)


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
