"""``fm import avl FILE.st``: the explicit fm aircraft file of an AVL stability-derivative file.

The numbers come from :mod:`flightmech.avl` (parser and conversion); this module writes them as
YAML with a comment on each saying where it came from, through the one writer.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from flightmech import avl as A
from flightmech import units as U
from flightmech.errors import InputError, Problem
from flightmech.loader import parse_yaml, read_text

from ..common import as_options
from ..output import open_output, warn

OPTIONS = {"length_unit": "--length-unit", "avl_version": "--avl-version"}
"""The option of each parameter of flightmech.avl that this command passes on."""

FROM_AVL = ("geometry", "aerodynamics", "derivatives", "conventions")
"""Sections of a template that the AVL file replaces."""
SIGNS = {"aileron": ("stick_left", "stick_right"), "rudder": ("left_pedal", "right_pedal")}

StFile = Annotated[
    str, typer.Argument(help="AVL ST file (the ST command's output).", show_default=False)
]
LengthOpt = Annotated[
    str,
    typer.Option(
        "--length-unit",
        help="Unit of the AVL geometry (Sref, Bref, Cref): m, ft, in, ... (AVL is unit-free).",
        show_default=False,
    ),
]


def _control_opt(role: str) -> object:
    return typer.Option(
        f"--{role}",
        help=f"The AVL control that is the {role}: its name or dN (none: zero derivatives).",
        show_default=False,
    )


def _sign_opt(role: str) -> object:
    a, b = SIGNS[role]
    return typer.Option(
        f"--{role}-positive",
        help=f"What a positive AVL {role} deflection does: {a} or {b} (required with --{role}).",
        show_default=False,
    )


def avl(
    file: StFile,
    length_unit: LengthOpt,
    aileron: Annotated[str | None, _control_opt("aileron")] = None,
    rudder: Annotated[str | None, _control_opt("rudder")] = None,
    aileron_positive: Annotated[str | None, _sign_opt("aileron")] = None,
    rudder_positive: Annotated[str | None, _sign_opt("rudder")] = None,
    avl_version: Annotated[
        str | None,
        typer.Option(
            "--avl-version",
            help="AVL version that wrote a readable file (default: 3.40 or earlier, whose "
            "control moment derivatives are in body axes).",
            show_default=False,
        ),
    ] = None,
    template: Annotated[
        str | None,
        typer.Option(
            "--template",
            help="An fm YAML file whose mass, condition and other sections are copied (all but "
            "geometry, aerodynamics, conventions).",
            show_default=False,
        ),
    ] = None,
    output: Annotated[
        str | None,
        typer.Option("--output", "-o", help="Write the YAML to FILE.", show_default=False),
    ] = None,
) -> None:
    """Write the fm aircraft file equivalent to an AVL ST file: geometry in the stated unit,
    the coefficients as AVL gives them (stability axes at Alpha, rates per b/2V, per rad,
    CY_p and CY_r), the lift line through AVL's (Alpha, CLtot), mass and condition as commented
    placeholders (or copied from --template); a comment says where each number came from."""
    problems: list[Problem] = []
    _collect(problems, _length, length_unit)
    version = _collect(problems, _version, avl_version)
    st = A.read_st(file, file, avl_version=version)
    roles = {"aileron": (aileron, aileron_positive), "rudder": (rudder, rudder_positive)}
    ctrls = _collect(problems, _controls, st, roles)
    if problems:
        raise InputError(problems)
    blocks = _template_blocks(template) if template else {}
    text = _yaml(st, file, length_unit, ctrls, roles, blocks)
    inputs = (str(Path(file).resolve()),) + ((str(Path(template).resolve()),) if template else ())
    with open_output(output, inputs=inputs) as fh:
        fh.write(text)
    for line in _notes(st, ctrls, blocks):
        warn(line)


def _collect(problems: list[Problem], fn, *args):
    """``fn(*args)``, its problems added to ``problems`` (all options are checked at once)."""
    try:
        return fn(*args)
    except InputError as exc:
        problems.extend(exc.problems)
        return None


def _length(unit: str) -> float:
    try:
        return A.length_factor(unit)
    except InputError as exc:
        raise as_options(exc, OPTIONS) from None


def _version(text: str | None) -> tuple[int, int] | None:
    try:
        return None if text is None else A.parse_version(text)
    except InputError as exc:
        raise as_options(exc, OPTIONS) from None


def _controls(st: A.AvlStability, roles: dict) -> dict[str, A.AvlControl | None]:
    """The mapped controls; every bad option at once."""
    problems, out = [], {}
    choices = ", ".join(f"{c.name} ({c.key})" for c in st.controls) or "none"
    for role, (ref, sign) in roles.items():
        out[role] = st.control(ref) if ref else None
        if ref and out[role] is None:
            problems.append(
                Problem(
                    f"no such control in {st.file} (expected one of {choices}, got "
                    f'"{U.display_text(ref)}")',
                    f"--{role}",
                )
            )
        if ref and sign not in SIGNS[role]:
            got = f'"{U.display_text(sign)}"' if sign else "nothing"
            problems.append(
                Problem(
                    f"sign not stated (expected {' or '.join(SIGNS[role])}: what a positive "
                    f"deflection of the AVL control does, got {got})",
                    f"--{role}-positive",
                )
            )
    if problems:
        raise InputError(problems)
    return out


def _template_blocks(path: str) -> dict[str, str]:
    """The top-level sections of a template file as text (comments kept), by key."""
    text = read_text(path, path)
    root = parse_yaml(text, path)
    if root.kind != "map":
        raise InputError(Problem("not a mapping (expected an fm aircraft file)", file=path))
    lines = text.splitlines()
    starts = sorted((line, key) for key, (line, col) in root.keys.items())
    blocks = {}
    for i, (line, key) in enumerate(starts):
        end = starts[i + 1][0] - 1 if i + 1 < len(starts) else len(lines)
        chunk = lines[line - 1 : end]
        while chunk and (not chunk[-1].strip() or chunk[-1].lstrip().startswith("#")):
            chunk.pop()
        blocks[key] = "\n".join(chunk) + "\n"
    return blocks


def _num(x: float) -> str:
    """A float written so that it reads back exactly."""
    return repr(float(x)) if x != 0 else "0.0"


def _yaml(st, file, unit, ctrls, roles, blocks) -> str:
    name = f"{st.configuration or Path(file).stem} (AVL)"
    source = (
        f"AVL ST file {Path(file).name}, run case at Alpha = {st.entry('Alpha').text} deg, "
        f"Mach {st.entry('Mach').text}"
    )
    out = [
        f"# Written by fm import avl from {file} ({_format_text(st)}).",
        "# Every number below is AVL's, converted only where a comment says so; docs/avl.md.",
    ]
    if "name" not in blocks:
        out.append(f"name: {_quoted(name)}")
    if "source" not in blocks:
        out.append(f"source: {_quoted(source)}")
    out += ["", "conventions:"]
    out.append("  rate_normalisation: b/2V      # AVL: p b/2V, r b/2V")
    out.append("  angle_basis: per_rad          # AVL: alpha, beta derivatives per rad")
    for role in ("aileron", "rudder"):
        sign = roles[role][1] if ctrls[role] else SIGNS[role][0]
        said = f"as stated (--{role}-positive)" if ctrls[role] else "no control mapped"
        out.append(f"  {role}: {sign:<20}# {said}")
    out += ["", "geometry:                     # AVL's reference values, in --length-unit"]
    for key, label, power in (("S", "Sref", "^2"), ("b", "Bref", ""), ("c", "Cref", "")):
        e = st.entry(label)
        out.append(f"  {key}: {e.text} {unit}{power:<12}# {label} ({file}:{e.line})")
    out += _aero_lines(st, file, ctrls)
    out += _lift_lines(st, file, blocks)
    out += _rest(blocks, unit)
    return "\n".join(out) + "\n"


def _format_text(st) -> str:
    if st.format is A.StFormat.DERMATS:
        return f"DERMATS format {st.version}, AVL 3.52"
    axes = "body" if st.control_moment_axes is A.ControlAxes.BODY else "stability"
    return f"readable format; control moment derivatives read as {axes} axes"


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _aero_lines(st, file, ctrls) -> list[str]:
    alpha = st.entry("Alpha")
    out = [
        "",
        "aerodynamics:                 # AVL stability axes at its Alpha, per rad, rates b/2V",
        "  axes: stability",
        f"  axes_alpha: {alpha.text} deg{'':<10}# Alpha ({file}:{alpha.line})",
    ]
    coeffs = A.stability_coefficients(st, ctrls["aileron"], ctrls["rudder"])
    source = {v: k for k, v in A.MODEL_KEY.items()}
    for key in (*A.MODEL_KEY.values(), *[k for k in coeffs if "delta" in k]):
        if key in source:
            e = st.entry(source[key])
            note = f"{e.label} = {e.text} ({file}:{e.line})"
        else:
            note = _control_note(st, ctrls, key)
        out.append(f"  {key}: {_num(coeffs[key])}  # {note}")
    return out


def _control_note(st, ctrls, key: str) -> str:
    m, _, x = key.partition("_")
    role = "aileron" if x == "delta_a" else "rudder"
    c = ctrls[role]
    if c is None:
        return f"no {role} mapped: zero"
    e = st.entry(f"{m}d{c.index}")
    rotated = m != "CY" and st.control_moment_axes is A.ControlAxes.BODY
    how = ", rotated from body to stability axes (AVL <= 3.40)" if rotated else ""
    return f"{e.label} = {e.text} per deg of {c.name} ({st.file}:{e.line}) * 180/pi{how}"


def _lift_lines(st, file, blocks) -> list[str]:
    if "lift" in blocks:
        return ["", blocks["lift"].rstrip("\n") + "   # from --template"]
    a, cl = st.entry("Alpha"), st.entry("CLtot")
    return [
        "",
        f"lift:                         # the line through AVL's run case ({file})",
        f"  CL0: {_num(st.CL0)}  # CLtot - CLa * Alpha = {cl.text} - CLa * {a.text} deg",
        f"  CL_alpha: {_num(st.CL_alpha)}  # CLa [1/rad] (line {st.entry('CLa').line})",
    ]


def _rest(blocks: dict[str, str], unit: str) -> list[str]:
    """The template's other sections, or the placeholders to fill in."""
    out = []
    for key, text in blocks.items():
        if key in (*FROM_AVL, "lift"):
            continue
        out += ["", text.rstrip("\n")]
    if "mass" not in blocks:
        out += [
            "",
            "# mass:                        # fill in: an AVL ST file has no mass data",
            f"#   m: ... kg                  # (or a weight, e.g. ... lbf, in {unit}-based units)",
            "#   Ix: ... kg*m^2",
            "#   Iy: ... kg*m^2",
            "#   Iz: ... kg*m^2",
            "#   Ixz: 0 kg*m^2",
        ]
    if "condition" not in blocks:
        out += [
            "",
            "# condition:                   # fill in: altitude and speed (or Mach) of the case",
            "#   altitude: ... m",
            "#   mach: ...",
        ]
    return out


def _notes(st: A.AvlStability, ctrls, blocks) -> list[str]:
    """What the user should know about the conversion (stderr)."""
    notes = []
    if st.format is A.StFormat.READABLE and st.control_moment_axes is A.ControlAxes.BODY:
        notes.append(
            f"note: {st.file}: AVL 3.40 and earlier print body-axis control moment derivatives "
            "under the stability-axis labels; they were rotated to the stability axes at "
            "Alpha (--avl-version 3.52 for a file of a later AVL)"
        )
    for role, c in ctrls.items():
        if c is None:
            notes.append(f"note: no {role} mapped: its control derivatives are zero")
    if st.beta != 0:
        e = st.entry("Beta")
        notes.append(
            f"warning: {st.file}:{e.line}:{e.column}: Beta = {e.text} deg: the lateral model "
            "is linearised about beta = 0"
        )
    missing = [k for k in ("mass", "condition") if k not in blocks]
    if missing:
        notes.append(f"note: {' and '.join(missing)}: commented placeholders to fill in")
    return notes


def register(app: typer.Typer) -> None:
    sub = typer.Typer(
        name="import",
        help="Write fm aircraft files from other tools' output.",
        no_args_is_help=True,
        rich_markup_mode=None,
    )
    sub.command("avl")(avl)
    app.add_typer(sub, name="import")
