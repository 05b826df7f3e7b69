"""AVL stability-derivative files (the ``ST`` command's output): parser and conversion.

AVL (Athena Vortex Lattice, M. Drela and H. Youngren, MIT) writes the derivatives of its run case
in one of two formats, both read here into one frozen :class:`AvlStability`:

* the readable format of AVL 3.40 and earlier: a header of ``NAME = value`` pairs (``Sref``,
  ``Alpha``, ``CLtot``, ...), then a ``Stability-axis derivatives...`` block of ``NAME = value``
  pairs (``CYb``, ``Clb``, ``Clp``, ...) with the control derivatives ``CYd1``, ``Cld1``,
  ``Cnd1``, ... under a line naming the controls (``aileron      d3``);
* the machine-readable format of AVL 3.52 (:data:`DERMATS_VERSIONS`): ``DERMATS`` and
  ``VERSION 1.0`` on its first two lines, then values first and labels after ``|``
  (``1.26E+03 1.1E+01 1.13E+02 | Sref, Cref, Bref``; ``CYd*`` for one value per control).

What the numbers mean (AVL's documentation, avl_doc.txt, and the header the files print,
``Standard axis orientation, X fwd, Z down``): moments and forces in X forward, Y right, Z down
axes, the derivatives in **stability axes at the file's Alpha** (a prime, ``Cl'``, marks the
stability axes, not an Ixz coupling); ``Alpha`` and ``Beta`` in degrees; derivatives with respect
to alpha and beta per radian; rate derivatives per ``p b/2V`` and ``r b/2V`` (``q c/2V``);
control derivatives per unit of AVL's control variable, which is the surface deflection in
degrees for a ``CONTROL`` gain of 1: they are read **per degree** (:data:`CONTROL_PER`).

AVL 3.40 and earlier print, under the stability-axis labels, the *body-axis* control moment
derivatives (they are not rotated): the 3.40 ``b737.st`` and its body-axis twin ``b737.sb`` of
the same run (AVLWrapper's test resources) have identical ``Cld3`` and ``Cnd3``, while their beta
and rate derivatives differ by the rotation through Alpha. AVL 3.52 rotates them. The files do
not state AVL's version: a readable file is taken as AVL <= 3.40's
(:attr:`AvlStability.control_moment_axes` ``BODY``) unless the version is stated
(``avl_version``), a ``DERMATS`` file as 3.52's (``STABILITY``).

:func:`read_st` parses a file; :func:`stability_coefficients` gives the model's coefficient keys
in AVL's conventions (stability axes at Alpha, b/2V, per rad, AVL's control signs);
:func:`model_aero` converts them once to the model (body axes, l/V, the notes' signs);
:func:`aero_section` is the loader's hook for ``aerodynamics: {avl: FILE, ...}``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from enum import Enum
from pathlib import Path

from . import units as U
from .axes import aero_to_body, aero_to_stability
from .errors import InputError, Problem
from .model import AERO_KEYS, ConditionSpec, Geometry, LateralAero, LiftModel, Provenance

MAX_BYTES = 1_000_000
"""Largest accepted AVL file [bytes] (an ST file of 20 controls is about 10 kB)."""
DERMATS_VERSIONS = ("1.0",)
"""Versions of the machine-readable (DERMATS) format that are read."""
ROTATED_FROM = (3, 52)
"""First AVL version known to print control moment derivatives in stability axes."""
CONTROL_PER = "deg"
"""The unit of AVL's control variable the control derivatives are read per."""
ALPHA_TOLERANCE = math.radians(0.1)
"""Largest difference between AVL's Alpha and the analysed alpha_e without a warning [rad]."""

HEADER = ("Sref", "Cref", "Bref", "Alpha", "Beta", "Mach", "CLtot", "CDtot")
"""Header values every ST file has."""
LATERAL = ("CLa", "CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr")
"""Stability-axis derivatives the lateral model (and the lift slope) take."""
MODEL_KEY = {
    "CYb": "CY_beta",
    "Clb": "Cl_beta",
    "Cnb": "Cn_beta",
    "CYp": "CY_p",
    "Clp": "Cl_p",
    "Cnp": "Cn_p",
    "CYr": "CY_r",
    "Clr": "Cl_r",
    "Cnr": "Cn_r",
}
"""The model's coefficient of each AVL label (the control ones: ``CYdN`` -> ``CY_delta_a``)."""
CONTROL_ROLES = ("aileron", "rudder")
"""The controls of the lateral model, by the key of ``aerodynamics.controls``."""
SECTION_KEYS = ("avl", "length_unit", "controls", "avl_version")
"""Keys of ``aerodynamics`` when it takes its data from an AVL file."""
DERIVATIVE = {"aileron": "delta_a", "rudder": "delta_r"}


class StFormat(str, Enum):
    """The format of an ST file."""

    READABLE = "readable"
    DERMATS = "dermats"


class ControlAxes(str, Enum):
    """The axes of the control moment derivatives as printed."""

    BODY = "body"
    STABILITY = "stability"


@dataclass(frozen=True)
class Entry:
    """One value of the file: its label as printed, the number, its text, line and column."""

    label: str
    value: float
    text: str
    line: int
    column: int


@dataclass(frozen=True)
class AvlControl:
    """One control of the file: name, index N (``dN``), deflection of the run case, and the
    derivatives ``CYdN``, ``CldN``, ``CndN`` as printed (per unit of AVL's control variable)."""

    name: str
    index: int
    deflection: float
    CY: float
    Cl: float
    Cn: float

    @property
    def key(self) -> str:
        """``dN``."""
        return f"d{self.index}"


@dataclass(frozen=True)
class AvlStability:
    """An ST file as read: header values (lengths in AVL's unit, angles in rad), stability-axis
    derivatives (per rad, rates per b/2V), controls, format and version facts."""

    file: str
    format: StFormat
    version: str  # DERMATS format version; "" for the readable format
    configuration: str
    Sref: float
    Cref: float
    Bref: float
    alpha: float  # [rad]
    beta: float  # [rad]
    mach: float
    CLtot: float
    CDtot: float
    entries: tuple[Entry, ...]
    controls: tuple[AvlControl, ...]
    control_moment_axes: ControlAxes

    def entry(self, label: str) -> Entry:
        """The first entry of that label (KeyError if the file has none)."""
        for e in self.entries:
            if e.label == label:
                return e
        raise KeyError(label)

    def value(self, label: str) -> float:
        return self.entry(label).value

    @property
    def CL_alpha(self) -> float:
        """Lift-curve slope at Alpha [1/rad]."""
        return self.value("CLa")

    @property
    def CL0(self) -> float:
        """The lift at zero alpha of the linear lift curve through (Alpha, CLtot)."""
        return self.CLtot - self.CL_alpha * self.alpha

    def control(self, ref: str) -> AvlControl | None:
        """A control by its AVL name (case-insensitive) or ``dN``; None if there is none."""
        for c in self.controls:
            if ref.lower() in (c.name.lower(), c.key):
                return c
        return None


# ------------------------------------------------------------------------------------------------
# Parsing
# ------------------------------------------------------------------------------------------------

_LABEL = r"[A-Za-z][\w']*(?:/\w+)?"
_PAIR_RE = re.compile(rf"(?P<label>{_LABEL})\s*=|(?P<tok>\S+)")
_CONTROL_HEAD_RE = re.compile(r"^\s*(?:\S+\s+d\d+\s*)+$")
_NUMBER_RE = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][+-]?\d+)?")
_FLAG_TEXT = re.compile(r"^[+-]?(nan|inf|infinity)$", re.IGNORECASE)


class _Collector:
    """Problems of one ST file, located ``FILE:LINE:COL: LABEL: ...``."""

    def __init__(self, display: str):
        self.file = display
        self.problems: list[Problem] = []

    def add(self, message: str, label: str = "", line: int = 0, column: int = 0) -> None:
        self.problems.append(Problem(message, label, self.file, line, column))


def _number(text: str, label: str, line: int, col: int, out: _Collector) -> float | None:
    """A Fortran-printed number (``1.2E+03``, ``-0.000000``, ``1.0D+00``); NaN, infinities and
    overflow stars are problems."""
    if _FLAG_TEXT.match(text):
        out.add(
            f'not a finite number (expected a number, got "{U.display_text(text)}")',
            label,
            line,
            col,
        )
        return None
    if not _NUMBER_RE.fullmatch(text):
        out.add(f'not a number (expected a number, got "{U.display_text(text)}")', label, line, col)
        return None
    return float(text.replace("D", "E").replace("d", "e"))


def read_text(path: str | Path, display: str) -> str:
    """The text of an ST file (size, encoding and existence checked; problems have no line)."""
    p = Path(path)
    try:
        with open(p, "rb") as fh:
            data = fh.read(MAX_BYTES + 1)
    except IsADirectoryError:
        raise InputError(
            Problem("is a directory (expected an AVL ST file, got a directory)", file=display)
        ) from None
    except FileNotFoundError:
        raise InputError(
            Problem("no such file (expected an existing AVL ST file)", file=display)
        ) from None
    except OSError as exc:
        raise InputError(Problem(f"cannot read the file ({exc.strerror})", file=display)) from None
    if len(data) > MAX_BYTES:
        raise InputError(
            Problem(f"file too large (expected at most {MAX_BYTES} bytes, got more)", file=display)
        )
    if b"\0" in data:
        raise InputError(
            Problem("binary data (expected AVL ST text, got a NUL byte)", file=display)
        )
    return data.decode("utf-8", errors="replace")


def read_st(
    path: str | Path, display: str | None = None, *, avl_version: tuple[int, int] | None = None
) -> AvlStability:
    """Read an AVL ST file (either format).

    Parameters
    ----------
    path : str or Path
    display : str, optional
        The file's name in messages (default: ``path``).
    avl_version : (major, minor), optional
        The AVL version that wrote the file; decides the axes of the control moment derivatives
        of a readable file (before :data:`ROTATED_FROM`: body axes).

    Raises
    ------
    InputError
        Every problem of the file, located ``FILE:LINE:COL: LABEL: ...``.
    """
    display = display or str(path)
    return parse_st(read_text(path, display), display, avl_version=avl_version)


def parse_st(
    text: str, display: str = "<string>", *, avl_version: tuple[int, int] | None = None
) -> AvlStability:
    """Parse the text of an ST file: see :func:`read_st`."""
    out = _Collector(display)
    lines = text.splitlines()
    first = next((ln.strip() for ln in lines if ln.strip()), "")
    if first == "DERMATS":
        fmt, parsed = StFormat.DERMATS, _parse_dermats(lines, out)
    else:
        fmt, parsed = StFormat.READABLE, _parse_readable(lines, out)
    if parsed is None:
        raise InputError(out.problems)
    version, config, header, block, controls = parsed
    block = [replace(e, label=e.label.replace("'", "")) for e in block]  # Cl'b: Clb
    entries = {**{e.label: e for e in reversed(header)}}
    derivs = {e.label: e for e in reversed(block)}
    _require(out, entries, HEADER, "header", len(lines))
    _require(out, derivs, LATERAL, "Stability-axis derivatives block", len(lines))
    ctrls = _controls(out, controls, derivs, entries, len(lines))
    if out.problems:
        raise InputError(sorted(out.problems, key=lambda p: (p.line, p.column)))
    if fmt is StFormat.DERMATS:
        axes = ControlAxes.STABILITY
    else:
        rotated = avl_version is not None and avl_version >= ROTATED_FROM
        axes = ControlAxes.STABILITY if rotated else ControlAxes.BODY
    deg = math.pi / 180
    h = {k: entries[k].value for k in HEADER}
    return AvlStability(
        file=display,
        format=fmt,
        version=version,
        configuration=config,
        Sref=h["Sref"],
        Cref=h["Cref"],
        Bref=h["Bref"],
        alpha=h["Alpha"] * deg,
        beta=h["Beta"] * deg,
        mach=h["Mach"],
        CLtot=h["CLtot"],
        CDtot=h["CDtot"],
        entries=tuple(header) + tuple(block),
        controls=ctrls,
        control_moment_axes=axes,
    )


def _require(out: _Collector, found: dict, labels, where: str, nlines: int) -> None:
    """Labels the file must have: one problem for all that are missing."""
    absent = [k for k in labels if k not in found]
    if absent and not any(p.path in absent for p in out.problems):
        out.add(
            f"missing values in the {where} (expected {', '.join(absent)}, got nothing by the "
            f"end of the file at line {nlines}: a truncated or edited file?)",
            line=nlines,
            column=1,
        )


def _controls(out, heads, derivs, header, nlines) -> tuple[AvlControl, ...]:
    """The controls named by the file with their derivatives and run-case deflections."""
    result = []
    for name, index, line, col in heads:
        labels = [f"{c}d{index}" for c in ("CY", "Cl", "Cn")]
        absent = [k for k in labels if k not in derivs]
        if any(p.path in absent for p in out.problems):
            continue  # reported at the value
        if absent:
            out.add(
                f"missing control derivatives of {name} (d{index}) (expected "
                f"{', '.join(labels)}, got no {', '.join(absent)})",
                name,
                line,
                col,
            )
            continue
        setting = header.get(name)
        cy, cl, cn = (derivs[k].value for k in labels)
        result.append(AvlControl(name, index, setting.value if setting else 0.0, cy, cl, cn))
    return tuple(result)


def _pairs(line: str, lineno: int, out: _Collector) -> list[Entry]:
    """The ``NAME = value`` pairs of a readable line (after a ``row name |`` prefix, before a
    ``| note``); a line that does not start with a pair holds none (``Clb Cnr / Clr Cnb = ...``)."""
    start, end = 0, len(line)
    if "|" in line:
        bar = line.index("|")
        if "=" in line[:bar]:
            end = bar
        else:
            start = bar + 1
    tokens = list(_PAIR_RE.finditer(line, start, end))
    if not tokens or tokens[0].group("label") is None:
        return []
    entries: list[Entry] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.group("label") is None:  # words after the pairs (a comment): the pairs end here
            break
        label = t.group("label")
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        if nxt is None or nxt.group("label") is not None:
            out.add(
                f'a label without a value (expected a number after "{label} =", got '
                f"{'the end of the line' if nxt is None else nxt.group('label')})",
                label,
                lineno,
                t.start() + 1,
            )
            i += 1
            continue
        text = nxt.group("tok")
        v = _number(text, label, lineno, nxt.start() + 1, out)
        if v is not None:
            entries.append(Entry(label, v, text, lineno, nxt.start() + 1))
        i += 2
    return entries


def _parse_readable(lines: list[str], out: _Collector):
    """The readable format: (version, configuration, header, block, control heads) or None."""
    starts = [i for i, ln in enumerate(lines) if "Stability-axis derivatives" in ln]
    if not starts:
        body = next((ln.strip() for ln in lines if "axis derivatives" in ln), None)
        got = f'"{U.display_text(body)}" (a body-axis SB file?)' if body else "no such block"
        out.add(
            "no Stability-axis derivatives block (expected AVL's ST output, with a line "
            f'"Stability-axis derivatives...", got {got})',
            line=1,
            column=1,
        )
        return None
    k = starts[0]
    config = ""
    header: list[Entry] = []
    for i, ln in enumerate(lines[:k]):
        if ln.strip().startswith("Configuration:"):
            config = ln.split(":", 1)[1].strip()
        _orientation(ln, i + 1, out)
        header += _pairs(ln, i + 1, out)
    block: list[Entry] = []
    heads = []
    for i, ln in enumerate(lines[k + 1 :], start=k + 2):
        if _CONTROL_HEAD_RE.match(ln):
            for m in re.finditer(r"(\S+)\s+d(\d+)", ln):
                heads.append((m.group(1), int(m.group(2)), i, m.start() + 1))
            continue
        block += _pairs(ln, i, out)
    return "", config, header, block, heads


def _orientation(line: str, lineno: int, out: _Collector) -> None:
    """The axis orientation line, when printed, must be AVL's standard one."""
    s = line.strip()
    if "axis orientation" in s and not re.search(r"X\s*fwd,\s*Z\s*down", s):
        out.add(
            "not the standard axis orientation (expected X fwd, Z down, got "
            f'"{U.display_text(s)}")',
            line=lineno,
            column=1,
        )


def _parse_dermats(lines: list[str], out: _Collector):
    """The 3.52 machine-readable format: as :func:`_parse_readable`, or None."""
    version_line = lines[1] if len(lines) > 1 else ""
    m = re.match(r"\s*VERSION\s+(\S+)", version_line)
    if not m:
        out.add(
            f'no format version (expected "VERSION 1.0" on line 2, got '
            f'"{U.display_text(version_line.strip())}")',
            "VERSION",
            2,
            1,
        )
        return None
    if m.group(1) not in DERMATS_VERSIONS:
        out.add(
            "unsupported DERMATS format version (expected "
            f"{', '.join(DERMATS_VERSIONS)}, got {U.display_text(m.group(1))})",
            "VERSION",
            2,
            m.start(1) + 1,
        )
        return None
    if not any("Stability-axis derivatives" in ln for ln in lines):
        out.add(
            "no Stability-axis derivatives block (expected the ST output of AVL 3.52, with a line "
            '"Stability-axis derivatives...", got none: a body-axis SB file?)',
            line=1,
            column=1,
        )
        return None
    return _dermats_body(lines, m.group(1), out)


def _dermats_body(lines: list[str], version: str, out: _Collector):
    header: list[Entry] = []
    block: list[Entry] = []
    heads = []
    settings: dict[str, Entry] = {}
    config = lines[3].strip() if len(lines) > 3 else ""
    in_block, n_controls, i = False, 0, 2
    while i < len(lines):
        ln, lineno = lines[i], i + 1
        s = ln.strip()
        _orientation(ln, lineno, out)
        if s.startswith("Stability-axis derivatives"):
            in_block = True
        elif s == "CONTROL" and i + 1 < len(lines) and lines[i + 1].strip().isdigit():
            count = int(lines[i + 1].strip())
            for j in range(i + 2, min(i + 2 + count, len(lines))):
                parts = lines[j].split()
                if len(parts) >= 2:
                    v = _number(parts[0], parts[1], j + 1, lines[j].find(parts[0]) + 1, out)
                    if v is not None:
                        settings[parts[1]] = Entry(parts[1], v, parts[0], j + 1, 1)
            i += 2 + count
            continue
        elif "|" in ln and "# control vars" in ln:
            n_controls = _count(ln, lineno, out)
            for j in range(i + 1, min(i + 1 + n_controls, len(lines))):
                name = lines[j].strip()
                heads.append((name, j - i, j + 1, lines[j].find(name) + 1))
            i += 1 + n_controls
            continue
        elif "|" in ln:
            (block if in_block else header).extend(_dermats_line(ln, lineno, n_controls, out))
        i += 1
    header += list(settings.values())
    return version, config, header, block, heads


def _count(line: str, lineno: int, out: _Collector) -> int:
    text = line.split("|", 1)[0].strip()
    if not text.isdigit():
        out.add(
            f'not a count (expected a whole number, got "{U.display_text(text)}")',
            "# control vars",
            lineno,
            1,
        )
        return 0
    return int(text)


def _dermats_line(line: str, lineno: int, n_controls: int, out: _Collector) -> list[Entry]:
    """``values | [what :] LABEL, LABEL`` -> entries (``CYd*``: one value per control)."""
    values_text, labels_text = line.split("|", 1)
    if ":" in labels_text:
        labels_text = labels_text.split(":", 1)[1]
    labels = [t.strip() for t in labels_text.split(",")]
    if not all(re.fullmatch(rf"{_LABEL}\*?", t) for t in labels):
        return []  # a comment line ("# surfaces", "Neutral point  Xnp")
    if len(labels) == 1 and labels[0].endswith("*"):
        labels = [f"{labels[0][:-1]}{k}" for k in range(1, n_controls + 1)]
    tokens = list(re.finditer(r"\S+", values_text))
    entries = []
    for k, label in enumerate(labels):
        if k >= len(tokens):
            label_col = line.find(label, len(values_text)) + 1
            out.add(
                f"a label without a value (expected {len(labels)} values before "
                f'"|", got {len(tokens)})',
                label,
                lineno,
                label_col,
            )
            break
        tok = tokens[k]
        v = _number(tok.group(), label, lineno, tok.start() + 1, out)
        if v is not None:
            entries.append(Entry(label, v, tok.group(), lineno, tok.start() + 1))
    if len(tokens) > len(labels):
        extra = tokens[len(labels)]
        out.add(
            f"a value without a label (expected {len(labels)} values for "
            f"{', '.join(labels)}, got {len(tokens)})",
            line=lineno,
            column=extra.start() + 1,
        )
    return entries


# ------------------------------------------------------------------------------------------------
# Conversion
# ------------------------------------------------------------------------------------------------


def stability_coefficients(
    st: AvlStability, aileron: AvlControl | None, rudder: AvlControl | None
) -> dict[str, float]:
    """The model's coefficient keys (:data:`~flightmech.model.AERO_KEYS`, ``CY_p``, ``CY_r``) in
    AVL's conventions: stability axes at ``st.alpha``, per rad, rates per b/2V, moments on b,
    AVL's control signs. Control derivatives are converted from per degree of AVL's control
    variable to per rad; a control not mapped has zero derivatives; control moments printed in
    body axes (AVL <= 3.40) are rotated into the stability axes of the other derivatives."""
    out = {MODEL_KEY[k]: st.value(k) for k in MODEL_KEY}
    per_rad = 180 / math.pi
    for role, ctrl in (("aileron", aileron), ("rudder", rudder)):
        x = DERIVATIVE[role]
        cy, cl, cn = (0.0, 0.0, 0.0) if ctrl is None else (ctrl.CY, ctrl.Cl, ctrl.Cn)
        out[f"CY_{x}"], out[f"Cl_{x}"], out[f"Cn_{x}"] = cy * per_rad, cl * per_rad, cn * per_rad
    if st.control_moment_axes is ControlAxes.BODY:
        body = LateralAero(**{k: out[k] if "delta" in k else 0.0 for k in AERO_KEYS})
        stab = aero_to_stability(body, st.alpha)
        for role in CONTROL_ROLES:
            x = DERIVATIVE[role]
            out[f"Cl_{x}"], out[f"Cn_{x}"] = getattr(stab, f"Cl_{x}"), getattr(stab, f"Cn_{x}")
    return out


def model_aero(
    coefficients: dict[str, float], alpha: float, *, aileron: str, rudder: str
) -> LateralAero:
    """Coefficients in AVL's conventions (:func:`stability_coefficients`) -> the model's: on the
    reference length l = b with rates p l/V (rate moment derivatives and CY_p, CY_r halved:
    C(l/V) = C(b/2V) b / 2l), the notes' control signs (``aileron``: ``"stick_left"`` or
    ``"stick_right"`` for a positive AVL deflection; ``rudder``: ``"left_pedal"`` or
    ``"right_pedal"``), body axes (rotated once through AVL's Alpha)."""
    c = dict(coefficients)
    for k in ("CY_p", "CY_r", "Cl_p", "Cl_r", "Cn_p", "Cn_r"):
        c[k] = c[k] / 2.0  # l = b: C(l/V) = C(b/2V) b / (2 l) for rates
    flip = {"delta_a": aileron == "stick_right", "delta_r": rudder == "right_pedal"}
    for x, neg in flip.items():
        if neg:
            for m in ("CY", "Cl", "Cn"):
                c[f"{m}_{x}"] = -c[f"{m}_{x}"]
    return aero_to_body(LateralAero(**c), alpha)


def geometry(st: AvlStability, length: U.Factor) -> Geometry:
    """The reference geometry in SI from AVL's Sref, Bref, Cref and the metres per AVL length
    unit (exact: each value rounded once, :func:`flightmech.units.scale`); the lateral reference
    length is the span (b/2V rates)."""
    b = U.scale(st.Bref, length)
    return Geometry(S=U.scale(st.Sref, length**2), l=b, b=b, c=U.scale(st.Cref, length))


# ------------------------------------------------------------------------------------------------
# The loader's hook: aerodynamics: {avl: FILE, length_unit: ft, controls: {...}}
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AvlSection:
    """What ``aerodynamics: {avl: ...}`` gives the loader (None fields: not available)."""

    stability: AvlStability | None = None
    aero: LateralAero | None = None
    geometry: Geometry | None = None
    file: str = ""  # absolute path of the ST file
    at: tuple[int, int] = (0, 0)  # the avl key in the aircraft file
    aileron: str | None = None  # AVL name of the mapped control
    rudder: str | None = None
    length_unit: str = ""
    problems: tuple[Problem, ...] = ()  # of the ST file (errors and warnings)
    provenance: tuple[Provenance, ...] = ()


def aero_section(sec, conventions: dict[str, str], stated: dict, base: Path) -> AvlSection:
    """Read ``aerodynamics`` of the AVL form.

    Parameters
    ----------
    sec
        The loader's located view of the ``aerodynamics`` section (``loader._Section``): its
        problems (missing keys, a bad unit, a control the file has not) are reported through it.
    conventions : dict
        The file's conventions (``aileron``, ``rudder``: what a positive AVL deflection does).
    stated : dict
        Locations of the fields the file states (``conventions.aileron``, ...).
    base : Path
        Folder of the aircraft file (the ST path is relative to it).
    """
    name = sec.text("avl", required=True)
    unit = sec.text("length_unit", required=True)
    version = _version(sec)
    length = _length(sec, unit)
    refs = _control_refs(sec)
    _stated_conventions(sec, conventions, stated)
    if name is None:
        return AvlSection()
    shown = str(Path(sec.r.file).parent / name) if sec.r.file != "<string>" else name
    path = (base / name).resolve()
    if path.exists() and not Path(shown).exists():  # a bundled file named by its bare name
        shown = str(path)
    try:
        st = read_st(path, shown, avl_version=version)
    except InputError as exc:
        return AvlSection(file=str(path), problems=exc.problems)
    ctrls = {}
    for role, (ref, at) in refs.items():
        ctrls[role] = st.control(ref)
        if ctrls[role] is None:
            choices = ", ".join(f"{c.name} ({c.key})" for c in st.controls) or "none"
            sec.r.error(
                f"no such control in {shown} (expected an AVL control name or dN, one of "
                f'{choices}, got "{U.display_text(ref)}")',
                sec.path_of(f"controls.{role}"),
                at,
            )
    problems = _beta_warning(st)
    if length is None or any(ctrls.get(r) is None for r in refs):
        return AvlSection(st, file=str(path), problems=problems)
    coeffs = stability_coefficients(st, ctrls.get("aileron"), ctrls.get("rudder"))
    aero = model_aero(
        coeffs, st.alpha, aileron=conventions["aileron"], rudder=conventions["rudder"]
    )
    at = sec.where("avl")
    return AvlSection(
        stability=st,
        aero=aero,
        geometry=geometry(st, length),
        file=str(path),
        at=at,
        aileron=ctrls["aileron"].name if ctrls.get("aileron") else None,
        rudder=ctrls["rudder"].name if ctrls.get("rudder") else None,
        length_unit=unit,
        problems=problems,
        provenance=_provenance(st, ctrls, aero, geometry(st, length), unit, at[0]),
    )


def parse_version(text: str) -> tuple[int, int]:
    """An AVL version ``"3.40"`` -> ``(3, 40)`` (``"3.4"`` is 3.40).

    Raises
    ------
    InputError
        Not a version; the problem names the parameter ``avl_version``.
    """
    m = re.fullmatch(r"\s*(\d+)\.(\d+)\s*", str(text))
    if not m:
        raise InputError(
            Problem(
                "not an AVL version (expected a version such as 3.40 or 3.52, got "
                f'"{U.display_text(text)}")',
                "avl_version",
                kind="parameter",
            )
        )
    return int(m.group(1)), int(m.group(2).ljust(2, "0"))


def length_factor(unit: str) -> U.Factor:
    """Metres per unit of the AVL geometry, exact (``"ft"`` -> 0.3048 as a Fraction).

    Raises
    ------
    InputError
        Not a unit, or not a length; the problem names the parameter ``length_unit``.
    """
    try:
        factor, dim = U.unit_factor(unit)
    except InputError as exc:
        raise InputError(
            Problem(exc.problems[0].message, "length_unit", kind="parameter")
        ) from None
    if dim != U.LENGTH:
        raise InputError(
            Problem(
                "not a length unit (expected the unit of the AVL geometry, e.g. m or ft, got "
                f'"{U.display_text(unit)}")',
                "length_unit",
                kind="parameter",
            )
        )
    return U.exact_factor(unit)


def _version(sec) -> tuple[int, int] | None:
    text = sec.text("avl_version")
    try:
        return None if text is None else parse_version(text)
    except InputError as exc:
        sec.error(exc.problems[0].message, "avl_version")
        return None


def _length(sec, unit: str | None) -> U.Factor | None:
    """Metres per AVL length unit (``length_unit``: the unit of the AVL geometry)."""
    try:
        return None if unit is None else length_factor(unit)
    except InputError as exc:
        sec.error(exc.problems[0].message, "length_unit")
        return None


def _control_refs(sec) -> dict[str, tuple[str, tuple[int, int]]]:
    csec = sec.section("controls", CONTROL_ROLES)
    refs = {}
    for role in CONTROL_ROLES:
        ref = csec.text(role)
        if ref is not None:
            refs[role] = (ref, csec.where(role))
    return refs


def _stated_conventions(sec, conventions: dict, stated: dict) -> None:
    """AVL fixes the rate normalisation and angle basis; the control signs must be stated."""
    for key, value in (("rate_normalisation", "b/2V"), ("angle_basis", "per_rad")):
        path = f"conventions.{key}"
        if path in stated and conventions[key] != value:
            sec.r.error(
                f"does not apply to AVL data (expected {value}, AVL's, or nothing, got "
                f"{conventions[key]})",
                path,
                stated[path],
            )
    csec = sec.section("controls", CONTROL_ROLES)
    choices = {"aileron": "stick_left or stick_right", "rudder": "left_pedal or right_pedal"}
    for role in CONTROL_ROLES:
        if csec.has(role) and f"conventions.{role}" not in stated:
            sec.r.error(
                f"sign not stated (expected conventions.{role}: {choices[role]}, what a positive "
                "deflection of the AVL control does: it depends on the AVL model's hinge and "
                "gain, got nothing)",
                csec.path_of(role),
                csec.where(role),
            )


def _beta_warning(st: AvlStability) -> tuple[Problem, ...]:
    if st.beta == 0:
        return ()
    e = st.entry("Beta")
    return (
        Problem(
            "sideslip in the run case (expected Beta = 0 for a lateral linearisation about "
            f"beta = 0, got {e.text} deg): the derivatives are used as if taken at beta = 0",
            "Beta",
            st.file,
            e.line,
            e.column,
            "warning",
        ),
    )


def _provenance(st, ctrls, aero, geo, unit, line) -> tuple[Provenance, ...]:
    """Where each value of the model came from: the AVL label, its text and place."""
    rows = []
    for k, u, lab, power in (
        ("S", "m^2", "Sref", "^2"),
        ("b", "m", "Bref", ""),
        ("c", "m", "Cref", ""),
    ):
        e = st.entry(lab)
        text = f"{lab} = {e.text} {unit}{power}"
        rows.append(Provenance(f"geometry.{k}", getattr(geo, k), u, text, line, _at(st, e)))
    rows.append(Provenance("geometry.l", geo.l, "m", "Bref", line, "the span: rates on b/2V"))
    where = f"AVL stability axes at Alpha = {st.entry('Alpha').text} deg, rates b/2V"
    for label, key in MODEL_KEY.items():
        e = st.entry(label)
        rows.append(
            Provenance(
                f"aerodynamics.{key}",
                getattr(aero, key),
                "1/rad",
                f"{label} = {e.text}",
                line,
                f"{_at(st, e)}: {where}; body axes, l/V here",
            )
        )
    for role in CONTROL_ROLES:
        rows += _control_provenance(st, ctrls.get(role), role, aero, line)
    return tuple(rows)


def _at(st: AvlStability, e: Entry) -> str:
    return f"{st.file}:{e.line}:{e.column}"


def _control_provenance(st, ctrl, role, aero, line) -> list[Provenance]:
    x = DERIVATIVE[role]
    if ctrl is None:
        return [
            Provenance(f"aerodynamics.{m}_{x}", 0.0, "1/rad", "not mapped", line, f"no {role}")
            for m in ("CY", "Cl", "Cn")
        ]
    axes = (
        "body-axis moments (AVL <= 3.40 does not rotate them), rotated once"
        if st.control_moment_axes is ControlAxes.BODY
        else "stability-axis moments"
    )
    rows = []
    for m in ("CY", "Cl", "Cn"):
        e = st.entry(f"{m}d{ctrl.index}")
        note = f"{_at(st, e)}: {ctrl.name} per {CONTROL_PER}" + (f"; {axes}" if m != "CY" else "")
        rows.append(
            Provenance(
                f"aerodynamics.{m}_{x}",
                getattr(aero, f"{m}_{x}"),
                "1/rad",
                f"{e.label} = {e.text}",
                line,
                note,
            )
        )
    return rows


def alpha_warning(
    section: AvlSection,
    condition: ConditionSpec,
    lift: LiftModel | None,
    mass: float | None,
    display: str,
) -> Problem | None:
    """One warning when the file condition's alpha_e (stated, or trimmed with the lift model)
    is more than :data:`ALPHA_TOLERANCE` from AVL's Alpha, the alpha of the derivatives' axes."""
    st = section.stability
    if st is None or section.geometry is None:
        return None
    alpha, how = condition.alpha, "stated"
    if alpha is None and lift is not None and mass:
        alpha, how = _trimmed(condition, lift, mass, section.geometry.S), "trimmed"
    if alpha is None or abs(alpha - st.alpha) <= ALPHA_TOLERANCE:
        return None
    e = st.entry("Alpha")
    return Problem(
        f"AVL's Alpha = {e.text} deg ({st.file}:{e.line}:{e.column}), the alpha of the "
        f"derivatives' stability axes, and the condition's {how} alpha_e = "
        f"{math.degrees(alpha):.4g} deg differ by {math.degrees(abs(alpha - st.alpha)):.3g} deg "
        "(expected within 0.1 deg: the derivatives are rotated to body axes through AVL's "
        "Alpha and used at alpha_e as they are)",
        "aerodynamics.avl",
        display,
        section.at[0],
        section.at[1],
        "warning",
    )


def _trimmed(condition: ConditionSpec, lift: LiftModel, mass: float, area: float):
    from .condition import air_data, trim
    from .errors import FlightmechError

    try:
        rho, V, _a, _m = air_data(condition)
        tr = trim(
            lift,
            mass=mass,
            area=area,
            dynamic_pressure=0.5 * rho * V**2,
            load_factor=condition.load_factor,
            g=condition.g,
        )
    except FlightmechError:
        return None
    return float(tr.alpha)
