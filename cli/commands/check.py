"""``fm check FILE...``: validate files and print the resolved model with provenance."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from flightmech.condition import resolve_condition
from flightmech.errors import FlightmechError, InputError
from flightmech.loader import load_aircraft

from ..common import FormatOpt, OutputOpt, check_format, conventions_lines
from ..errors import EXIT_INPUT, report_problems
from ..output import Column, Report, Table, emit, emit_many


def _report(loaded) -> Report:
    ac = loaded.aircraft
    g, m = ac.geometry, ac.mass
    model = [
        ["geometry.S", g.S, "m^2", "unit reference" if g.unit_reference else ""],
        ["geometry.l", g.l, "m", "unit reference" if g.unit_reference else ""],
        ["geometry.b", g.b, "m", ""],
        ["mass.m", m.m, "kg", ""],
        ["mass.Ix (body)", m.Ix, "kg*m^2", ""],
        ["mass.Iy (body)", m.Iy, "kg*m^2", ""],
        ["mass.Iz (body)", m.Iz, "kg*m^2", ""],
        ["mass.Ixz (body)", m.Ixz, "kg*m^2", ""],
    ]
    for k, v in ac.aero.__dict__.items():
        rate = k.split("_", 1)[1] in ("p", "r")
        model.append([f"coefficient {k}", v, "-" if rate else "1/rad", "body axes, l/V"])
    if ac.lift:
        lf = ac.lift
        model += [
            ["lift.CL0", lf.CL0, "-", "fitted" if lf.fitted else ""],
            ["lift.CL_alpha", lf.CL_alpha, "1/rad", "fitted" if lf.fitted else ""],
            ["drag.CD0", lf.CD0, "-", ""],
            ["drag.k", lf.k, "-", ""],
            ["thrust.angle", lf.thrust_angle, "rad", "alpha_F"],
        ]
    model += [
        ["limits.delta_a", ac.limits.delta_a, "rad", ""],
        ["limits.delta_r", ac.limits.delta_r, "rad", ""],
        ["handling.class", ac.handling.aircraft_class, "", ""],
        ["handling.category", ac.handling.category, "", ""],
    ]
    prov = [[p.path, p.line or None, p.text, p.value, p.unit, p.note] for p in ac.provenance]
    cond_rows = []
    header = [("file", ac.origin), ("name", ac.name)]
    if ac.source:
        header.append(("source", ac.source))
    header += conventions_lines(ac)
    try:
        c = resolve_condition(ac)
        cond_rows = [
            ["altitude", c.altitude, "m"],
            ["density", c.density, "kg/m^3"],
            ["speed", c.speed, "m/s"],
            ["speed of sound", c.speed_of_sound, "m/s"],
            ["Mach", c.mach, "-"],
            ["alpha_e", c.alpha, "rad"],
            ["theta_e", c.theta, "rad"],
            ["load factor", c.load_factor, "-"],
            ["q_e", c.pitch_rate, "rad/s"],
            ["thrust", c.trim.thrust, "N"],
        ]
    except FlightmechError as exc:
        cond_rows = [["(not resolved)", None, str(exc)]]
    return Report(
        f"fm check: {ac.name}",
        header=header,
        tables=[
            Table(
                "values",
                "Values as given, in SI",
                [
                    Column("path"),
                    Column("line"),
                    Column("from", "as written"),
                    Column("value", "SI value"),
                    Column("unit", "SI unit"),
                    Column("note"),
                ],
                prov,
            ),
            Table(
                "model",
                "Resolved model (internal convention)",
                [Column("quantity"), Column("value"), Column("unit"), Column("note")],
                model,
            ),
            Table(
                "condition",
                "Default condition",
                [Column("quantity"), Column("value"), Column("unit")],
                cond_rows,
            ),
        ],
        warnings=[str(w) for w in loaded.warnings],
        csv_table="values",
    )


def check(
    files: Annotated[list[str], typer.Argument(help="Aircraft YAML files to validate.")],
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
) -> None:
    """Validate aircraft files; print each resolved model, every value in SI with its source.

    All problems of a file are reported at once on stderr, one per line, sorted by position:
    FILE:LINE:COL: field.path: what is wrong (expected ..., got ...). Plausibility warnings
    (signs of Cl_p, Cn_r, Cn_beta, Cl_beta, CY_beta) are located the same way and do not fail
    the check. Exit status 2 if any file is invalid; then --output is not written.

    Several files: table output shows them in turn, CSV adds a leading file column, JSON is
    {"files": [...]}.
    """
    fmt = check_format(fmt)
    reports: list[tuple[str, Report]] = []
    failed = 0
    for f in files:
        try:
            loaded = load_aircraft(f)
        except InputError as exc:
            report_problems(exc)
            failed += 1
            continue
        reports.append((f, _report(loaded)))
    if failed and output:
        print(f"--output: not written ({failed} of {len(files)} files invalid)", file=sys.stderr)
        output = None
        reports = []
    if len(reports) == 1 and len(files) == 1:
        emit(reports[0][1], fmt, output, inputs=tuple(files))
    elif reports:
        emit_many(reports, fmt, output, inputs=tuple(files))
    if failed:
        sys.stderr.flush()
        raise typer.Exit(EXIT_INPUT)


def register(app: typer.Typer) -> None:
    app.command("check")(check)
