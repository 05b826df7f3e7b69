"""The words of ``fm tf``: the report of a :class:`~flightmech.transfer.TransferSet`.

Everything a person reads (titles, symbols, the reading of the phi/delta_a factor, polynomials
as text) is built here from the facts of the core; the JSON core is ``TransferSet.to_dict()``.
"""

from __future__ import annotations

import math

from flightmech.transfer import (
    INPUTS,
    Cancellation,
    RollFactor,
    TransferSet,
    origin_roots,
    trim_polynomial,
)
from flightmech.unitsystem import SI, UnitSystem

from ..common import conventions_lines, moved_alpha_lines, quantity_text
from ..output import Column, Report, Table, fmt_factored, fmt_polynomial, fmt_roots

SYMBOL = {"phi": "φ", "beta": "β", "p": "p", "r": "r", "delta_a": "δa", "delta_r": "δr"}
GAIN_UNIT = {"phi": "rad/rad", "beta": "rad/rad", "p": "(rad/s)/rad", "r": "(rad/s)/rad"}
INTERMEDIATES_SHARED = ("Q_pr", "Q_pbeta", "Q_rbeta", "B_theta", "T_beta")
INTERMEDIATES_PER_INPUT = (
    "Delta_theta",
    "T_delta",
    "Q_rdelta",
    "Q_pdelta",
    "Q_betadelta",
    "A_delta",
    "Delta_alpha",
)


def tf_name(output: str, input: str) -> str:
    """Display name, e.g. ``φ/δa``."""
    return f"{SYMBOL[output]}/{SYMBOL[input]}"


def polynomial_text(coefs, var: str = "s", digits: int = 5) -> str:
    """Human-readable polynomial, e.g. ``-85.61 s^2 - 69.184 s - 554.47`` (leading zeros
    trimmed; :func:`~flightmech_cli.output.fmt_polynomial`)."""
    return fmt_polynomial(trim_polynomial(coefs), var, digits)


def factored_text(roots, digits: int = 5) -> str:
    """Product of real factors (s - r) and quadratics (s^2 + 2 zeta w s + w^2) of a root set
    (:func:`~flightmech_cli.output.fmt_factored`)."""
    return fmt_factored(roots, digits=digits)


def factored_denominator(ts: TransferSet) -> str:
    """D(s) as a product of its factors, in the note's order for the standard pattern."""
    return "".join(factored_text(group) for group in ts.factors)


def condition_line(ts: TransferSet, units: UnitSystem = SI) -> str:
    """One header line with the condition the transfer functions hold at."""
    d = ts.derivatives
    return (
        f"V {quantity_text(d.V, 'm/s', units)}, alpha_e {math.degrees(d.alpha):.4g} deg, theta_e "
        f"{math.degrees(d.theta):.4g} deg, q_e {d.q_e:.5g} rad/s, n {d.load_factor:.4g}"
    )


def pattern_text(ts: TransferSet) -> str:
    """The root pattern: its kind and the classification's description."""
    pat = ts.pattern
    description = getattr(pat, "description", "")
    return f"{pat.kind}: {description}" if description else pat.kind


def mode_rows(ts: TransferSet) -> list[list]:
    """Rows (mode, Re, Im, omega_n, zeta) of the named roots."""
    pat = ts.pattern
    named = []
    if pat.spiral is not None:
        named.append(("spiral (a)", complex(pat.spiral)))
    if pat.roll is not None:
        named.append(("roll (b)", complex(pat.roll)))
    if pat.roll_spiral is not None:
        z = complex(pat.roll_spiral)
        named += [("roll-spiral pair", z), ("roll-spiral pair", z.conjugate())]
    if pat.dutch_roll is not None:
        z = complex(pat.dutch_roll)
        named += [("dutch roll (u + iv)", z), ("dutch roll (u - iv)", z.conjugate())]
    if len(named) != 4:  # unnamed roots: list the slots as they are
        named = [(f"root {k + 1} (unnamed)", complex(z)) for k, z in enumerate(pat.roots)]
    rows = []
    for name, z in named:
        wn = abs(z)
        zeta = -z.real / wn if (wn > 0 and z.imag != 0) else None  # real root: no damping ratio
        rows.append([name, z.real, z.imag, wn, zeta])
    return rows


def zeros_text(zeros) -> str:
    """Zeros as ``-0.40 ± 2.51i, -1.2`` (:func:`~flightmech_cli.output.fmt_roots`)."""
    return fmt_roots(zeros)


def reading_text(rf: RollFactor, ts: TransferSet) -> str:
    """The note's reading of omega_rho/omega_D and xi_rho/xi_D, in words (note 001 §7)."""
    code = rf.reading
    if code is Cancellation.NO_NUMERATOR:
        return "phi/delta_a is identically zero (no aileron derivatives): nothing to factor"
    if code is Cancellation.NO_QUADRATIC:
        return "the ailerons produce no s^2 term in phi: the quadratic factor does not exist"
    if code is Cancellation.REAL_ZEROS:
        return (
            "the zeros of phi/delta_a are real: they cannot cancel the dutch-roll pair, "
            "so aileron inputs excite the dutch roll in bank"
        )
    if code is Cancellation.NO_DUTCH_ROLL:
        return f"no dutch-roll pair among the roots ({pattern_text(ts)}): the ratios are undefined"
    if code is Cancellation.UNDAMPED_DUTCH_ROLL:
        return (
            f"omega_rho/omega_D = {rf.omega_ratio:.4g}; the dutch roll is undamped (xi_D = 0, a "
            "neutral pair), so xi_rho/xi_D is undefined: the zeros cancel its poles only if "
            f"xi_rho is 0 as well (here {rf.xi_rho:.4g})"
        )
    ratios = f"omega_rho/omega_D = {rf.omega_ratio:.4g}, xi_rho/xi_D = {rf.xi_ratio:.4g}"
    if code is Cancellation.NEARLY:
        return (
            f"{ratios}: close to 1, the phi/delta_a zeros nearly cancel the dutch-roll "
            "poles, so the ailerons hardly excite the dutch roll (desirable, note 001 §7)"
        )
    if code is Cancellation.PARTLY:
        return (
            f"{ratios}: near 1, the phi/delta_a zeros partly cancel the dutch-roll poles; "
            "aileron inputs excite the dutch roll only weakly in bank (note 001 §7)"
        )
    return (
        f"{ratios}: away from 1, the zeros do not cancel the dutch-roll poles and "
        "aileron inputs excite the dutch roll in bank (note 001 §7)"
    )


def check_text(ts: TransferSet) -> str:
    """The agreement of the two routes, in one line."""
    num = max(f.check_error for f in ts.functions)
    return (
        f"closed forms and Cramer's rule agree to {num:.1e} (numerators) and "
        f"{ts.denominator_error:.1e} (denominator), relative to the largest coefficient"
    )


NUMERATOR_COLUMNS = [Column("tf", "G", text=True), *(Column(f"N{k}") for k in range(4))]


def _roots_table(ts: TransferSet) -> Table:
    cols = [
        Column("mode"),
        Column("re", "Re", "1/s"),
        Column("im", "Im", "1/s"),
        Column("omega_n", "ω_n", "rad/s"),
        Column("zeta", "ζ"),
    ]
    return Table("roots", "Denominator D(s) = det(sI - A): roots", cols, mode_rows(ts))


def _gain_notes(ts: TransferSet) -> list[str]:
    notes = []
    if any(math.isinf(f.static_gain) for f in ts.functions):
        notes.append(
            "G(0) = ∞ (infinite static gain): D(s) has a root at the origin to rounding (a neutral "
            "spiral, |s| <= 1e-10 max|s|) that N(s) does not cancel; a step input then grows "
            "without bound, as a ramp of slope N3/A3 per unit input"
        )
    if origin_roots(ts.roots) and not all(math.isinf(f.static_gain) for f in ts.functions):
        notes.append(
            "with a root of D(s) at the origin, a finite G(0) is the limit after cancelling the "
            "factor s that N(s) shares (N3 = 0): N2/A3"
        )
    return notes


def _numerators_table(ts: TransferSet) -> Table:
    rows = [
        [
            tf_name(f.output, f.input),
            *map(float, f.numerator),
            zeros_text(f.zeros),
            f.static_gain,
            GAIN_UNIT[f.output],
        ]
        for f in ts.functions
    ]
    cols = [
        *NUMERATOR_COLUMNS,
        Column("zeros", "zeros", "1/s", text=True),
        Column("static_gain", "G(0)"),
        Column("gain_unit", "unit", text=True),
    ]
    title = (
        "Numerators N0 s^3 + N1 s^2 + N2 s + N3 (closed forms of note 001 §7, "
        "with docs/reference-cases.md, correction 10), zeros and static gains"
    )
    return Table("numerators", title, cols, rows, notes=_gain_notes(ts) + _rates_note(ts))


def _rates_note(ts: TransferSet) -> list[str]:
    """The closed forms with a side force of p and r (they keep it: nothing is neglected)."""
    d = ts.derivatives
    if d.Y_p == 0 and d.Y_r == 0:
        return []
    return [
        f"side force of the rates (Y_p/V = {float(d.Yv_p) + 0.0:.5g}, Y_r/V = "
        f"{float(d.Yv_r) + 0.0:.5g}): kept; the note's closed forms hold with sinα_e + Y_p/V "
        "for sinα_e and cosα_e - Y_r/V for cosα_e (docs/model.md §5)"
    ]


def _cramer_table(ts: TransferSet) -> Table:
    rows = [
        [tf_name(f.output, f.input), *map(float, f.numerator_cramer), f.check_error]
        for f in ts.functions
    ]
    cols = [*NUMERATOR_COLUMNS, Column("check_error", "max rel. diff")]
    title = "Numerators by Cramer's rule on (sI - A) X = B U (independent check)"
    return Table("cramer", title, cols, rows, notes=[check_text(ts)])


SYMBOL_COLUMNS = [Column("symbol"), Column("value"), Column("unit"), Column("description")]


def _roll_factor_table(ts: TransferSet) -> Table:
    rf = ts.roll_factor
    near = "near 1: the zeros cancel the dutch roll"
    rows = [
        ["K", rf.K, "1/s^2", "N1 of φ/δa (the note's k)"],
        ["omega_rho", rf.omega_rho, "rad/s", "numerator natural frequency"],
        ["xi_rho", rf.xi_rho, "", "numerator damping ratio"],
        ["omega_D", rf.omega_D, "rad/s", "dutch-roll natural frequency"],
        ["xi_D", rf.xi_D, "", "dutch-roll damping ratio"],
        ["omega_rho/omega_D", rf.omega_ratio, "", near],
        ["xi_rho/xi_D", rf.xi_ratio, "", near],
    ]
    title = "φ/δa = K (s^2 + 2 ξ_ρ ω_ρ s + ω_ρ^2) / D(s)"
    notes = [f"reading: {reading_text(rf, ts)}"]
    return Table("roll_factor", title, SYMBOL_COLUMNS, rows, notes=notes)


def _intermediates_table(ts: TransferSet) -> Table:
    inter = ts.intermediates
    rows = [[name, float(inter[name]), "", "input-independent"] for name in INTERMEDIATES_SHARED]
    for name in INTERMEDIATES_PER_INPUT:
        for j, u in enumerate(INPUTS):
            sym = name.replace("delta", u) if "delta" in name else f"{name}_{u[-1]}"
            rows.append([sym, float(inter[name][j]), "", u])
    title = "Closed-form intermediates (note 001 §7) [SI]"
    return Table("intermediates", title, SYMBOL_COLUMNS, rows)


def _wide_table(ts: TransferSet) -> Table:
    """One row per transfer function: the CSV of ``fm tf``."""
    rows = []
    for f in ts.functions:
        zs = list(f.zeros)[:3] + [None] * (3 - min(3, len(f.zeros)))
        zcells = []
        for z in zs:
            zcells += [None, None] if z is None else [float(z.real), float(z.imag)]
        rows.append(
            [
                f.output,
                f.input,
                *map(float, f.numerator),
                *map(float, f.numerator_cramer),
                f.check_error,
                *map(float, ts.denominator[1:]),
                f.static_gain,
                GAIN_UNIT[f.output],
                *zcells,
            ]
        )
    cols = [
        Column("output"),
        Column("input"),
        *(Column(f"N{k}") for k in range(4)),
        *(Column(f"N{k}_cramer") for k in range(4)),
        Column("check_error"),
        *(Column(f"A{k}") for k in range(1, 5)),
        Column("static_gain"),
        Column("gain_unit"),
        *(Column(f"zero{k}_{part}") for k in range(1, 4) for part in ("re", "im")),
    ]
    return Table("wide", "All transfer functions (one row each)", cols, rows)


def build_report(
    ts: TransferSet, file: str, ac, fmt: str, conventions: str = "notes", units: UnitSystem = SI
) -> Report:
    """The report of ``fm tf``: roots, numerators with zeros and gains, the phi/delta_a factor;
    the Cramer numerators and the closed-form intermediates are detail tables (``--detail``).
    CSV: the wide table; JSON: ``ts.to_dict()``."""
    header = [
        ("file", file),
        *conventions_lines(ac, conventions),
        ("condition", condition_line(ts, units)),
        *moved_alpha_lines(ts.derivatives.condition),
        ("D(s)", polynomial_text(ts.denominator)),
        ("factored", factored_denominator(ts)),
        ("roots", pattern_text(ts)),
        ("check", check_text(ts)),
        ("units", "SI, angles in rad: N_k multiplies s^(3-k); gains rad/rad = deg/deg"),
    ]
    if fmt == "csv":
        tables = [_wide_table(ts)]
    elif fmt == "json":
        tables = []
    else:
        cramer, intermediates = _cramer_table(ts), _intermediates_table(ts)
        cramer.detail = intermediates.detail = True
        tables = [_roots_table(ts), _numerators_table(ts), cramer]
        tables += [_roll_factor_table(ts), intermediates]
    warnings = [
        f"warning: the aircraft has no {u} derivatives (Y, l, n all zero): its four "
        "transfer functions are zero"
        for u in ts.inert_inputs
    ]
    return Report(
        f"fm tf: {ac.name}",
        header=header,
        tables=tables,
        data=ts,  # render_json writes ts.to_dict() (facts.json_value calls it) as it is
        csv_table="wide" if fmt == "csv" else None,
        warnings=warnings,
        units=units,
    )


# ------------------------------------------------------------------------------------------------
# Frequency response (``--frequency``)
# ------------------------------------------------------------------------------------------------


FREQUENCY_COLUMNS = [
    Column("omega", "ω", "rad/s"),
    Column("output"),
    Column("input"),
    Column("magnitude", "|G|"),
    Column("gain_unit", "unit", text=True),
    Column("magnitude_db", "|G|", "dB"),
    Column("phase", "∠G", "deg"),
    Column("re", "Re G"),
    Column("im", "Im G"),
]
"""One row per frequency and channel; |G|, Re and Im in the channel's unit (``gain_unit``)."""


def frequency_rows(fr, gain_unit: dict[str, str] = GAIN_UNIT) -> list[list]:
    """Rows of :data:`FREQUENCY_COLUMNS`, frequency-major, channels in the core's order
    (``gain_unit``: the unit of |G| of each output)."""
    mag, db, ph = fr.magnitude, fr.magnitude_db, fr.phase_deg
    rows = []
    for k, w in enumerate(fr.omega):
        for i, o in enumerate(fr.outputs):
            for j, u in enumerate(fr.inputs):
                g = complex(fr.values[k, i, j])
                rows.append(
                    [float(w), o, u, float(mag[k, i, j]), gain_unit[o], float(db[k, i, j]),
                     float(ph[k, i, j]), g.real, g.imag]
                )  # fmt: skip
    return rows


def frequency_marks_text(fr) -> str:
    """The marked mode frequencies in one line."""
    parts = []
    for name, w in (
        ("dutch roll ω_nd", fr.dutch_roll_omega_n),
        ("roll 1/τ_R", fr.roll_omega),
        ("spiral |σ_s|", fr.spiral_omega),
        ("short period ω_sp", fr.short_period_omega_n),
        ("phugoid ω_ph", fr.phugoid_omega_n),
    ):
        if w is not None:
            parts.append(f"{name} {w:.5g} rad/s")
    return ", ".join(parts) or "no named modes"


def frequency_report(
    fr,
    ts: TransferSet | None,
    file: str,
    ac,
    fmt: str,
    conventions: str = "notes",
    units: UnitSystem = SI,
    *,
    gain_unit: dict[str, str] = GAIN_UNIT,
    gain_text: str = "|G| in rad/rad = deg/deg (φ, β) or (rad/s)/rad (p, r)",
) -> Report:
    """The report of ``fm tf --frequency``: one row per w and channel; JSON: ``fr.to_dict()``
    (arrays per channel) under the title and header, no table (``ts`` None: the elevator's,
    without the lateral condition line)."""
    header = [
        ("file", file),
        *conventions_lines(ac, conventions),
        *([("condition", condition_line(ts, units))] if ts is not None else []),
        *(moved_alpha_lines(ts.derivatives.condition) if ts is not None else []),
        (
            "frequencies",
            f"{fr.omega.size} points, {fr.omega.min():.4g} to {fr.omega.max():.4g} rad/s",
        ),  # fmt: skip
        ("modes", frequency_marks_text(fr)),
        (
            "check",
            f"N(jω)/D(jω) and C (jωI - A)^-1 B agree to {fr.check_error:.1e} relative",
        ),
        (
            "units",
            f"{gain_text}; dB = 20 log10 |G|; phase continuous (unwrapped) in deg",
        ),  # fmt: skip
    ]
    notes = []
    if fr.jw_axis_roots:
        notes.append(
            "D(s) has roots on the jω axis (a neutral mode): |G| is infinite there and the phase "
            "turns by -180 deg across them, as in the limit from the left half-plane"
        )
    rows = frequency_rows(fr, gain_unit)
    title = "Frequency response G(jω)"
    table = Table("frequency", title, FREQUENCY_COLUMNS, rows, key_columns=3)  # ω, output, input
    return Report(
        f"fm tf: {ac.name}: frequency response",
        header=header,
        tables=[] if fmt == "json" else [table],
        notes=notes,
        data=fr,
        csv_table="frequency",
        units=units,
    )
