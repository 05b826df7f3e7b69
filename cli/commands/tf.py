"""``fm tf FILE``: the eight transfer functions phi, beta, p, r over delta_a, delta_r."""

from __future__ import annotations

import math

import typer

from flightmech.lateral import lateral_derivatives
from flightmech.transfer import (
    INPUTS,
    OUTPUTS,
    TransferSet,
    origin_roots,
    polynomial_text,
    transfer_functions,
)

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
from ..modes_render import describe_pattern
from ..output import Column, Report, Table, emit

SYMBOL = {"phi": "φ", "beta": "β", "p": "p", "r": "r", "delta_a": "δa", "delta_r": "δr"}
GAIN_UNIT = {"phi": "rad/rad", "beta": "rad/rad", "p": "(rad/s)/rad", "r": "(rad/s)/rad"}


def tf_name(output: str, input: str) -> str:
    """Display name, e.g. ``φ/δa``."""
    return f"{SYMBOL[output]}/{SYMBOL[input]}"


def condition_line(ts: TransferSet) -> str:
    """One header line with the condition the transfer functions hold at."""
    d = ts.derivatives
    return (
        f"V {d.V:.5g} m/s, alpha_e {math.degrees(d.alpha):.4g} deg, theta_e "
        f"{math.degrees(d.theta):.4g} deg, q_e {d.q_e:.5g} rad/s, n {d.load_factor:.4g}"
    )


def mode_rows(ts: TransferSet) -> list[list]:
    """Rows (mode, root, omega_n, zeta) of the named roots."""
    pat = ts.pattern
    rows = []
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
    for name, z in named:
        wn = abs(z)
        zeta = -z.real / wn if (wn > 0 and z.imag != 0) else None  # real root: no damping ratio
        rows.append([name, z.real, z.imag, wn, zeta])
    return rows


def zeros_text(zeros) -> str:
    """Zeros as ``-0.40 ± 2.51i, -1.2``."""
    parts, seen = [], set()
    for k, z in enumerate(zeros):
        if k in seen:
            continue
        if abs(z.imag) > 1e-12 * max(1.0, abs(z)):
            j = next(
                (
                    m
                    for m in range(k + 1, len(zeros))
                    if m not in seen and abs(zeros[m] - z.conjugate()) <= 1e-9 * abs(z)
                ),
                None,
            )
            if j is not None:
                seen.add(j)
            parts.append(f"{z.real:.5g} ± {abs(z.imag):.5g}i")
        else:
            parts.append(f"{z.real:.5g}")
    return ", ".join(parts) if parts else "none"


def build_report(ts: TransferSet, file: str, ac, fmt: str) -> Report:
    """The report of ``fm tf`` (also used by tests)."""
    den = ts.denominator
    num_cols = [Column("tf", "G"), *(Column(f"N{k}") for k in range(4))]
    closed_rows, cramer_rows, wide_rows = [], [], []
    for f in ts.functions:
        gain = f.static_gain
        closed_rows.append(
            [
                tf_name(f.output, f.input),
                *map(float, f.numerator),
                zeros_text(f.zeros),
                gain,
                GAIN_UNIT[f.output],
            ]
        )
        cramer_rows.append(
            [tf_name(f.output, f.input), *map(float, f.numerator_cramer), f.check_error]
        )
        zs = list(f.zeros) + [None] * (3 - len(f.zeros))
        zcells = []
        for z in zs[:3]:
            zcells += [None, None] if z is None else [float(z.real), float(z.imag)]
        wide_rows.append(
            [
                f.output,
                f.input,
                *map(float, f.numerator),
                *map(float, f.numerator_cramer),
                f.check_error,
                *map(float, den[1:]),
                gain,
                GAIN_UNIT[f.output],
                *zcells,
            ]
        )
    rf = ts.roll_factor
    roll_rows = [
        ["K", rf.K, "1/s^2", "N1 of φ/δa (the note's k)"],
        ["omega_rho", rf.omega_rho, "rad/s", "numerator natural frequency"],
        ["xi_rho", rf.xi_rho, "", "numerator damping ratio"],
        ["omega_D", rf.omega_D, "rad/s", "dutch-roll natural frequency"],
        ["xi_D", rf.xi_D, "", "dutch-roll damping ratio"],
        ["omega_rho/omega_D", rf.omega_ratio, "", "near 1: the zeros cancel the dutch roll"],
        ["xi_rho/xi_D", rf.xi_ratio, "", "near 1: the zeros cancel the dutch roll"],
    ]
    inter = ts.intermediates
    inter_rows = [
        [name, float(inter[name]), "", "input-independent"]
        for name in ("Q_pr", "Q_pbeta", "Q_rbeta", "B_theta", "T_beta")
    ]
    for name in (
        "Delta_theta",
        "T_delta",
        "Q_rdelta",
        "Q_pdelta",
        "Q_betadelta",
        "A_delta",
        "Delta_alpha",
    ):
        for j, u in enumerate(INPUTS):
            sym = name.replace("delta", u) if "delta" in name else f"{name}_{u[-1]}"
            inter_rows.append([sym, float(inter[name][j]), "", u])
    sym_cols = [Column("symbol"), Column("value"), Column("unit"), Column("description")]
    pattern = ts.pattern
    wide_cols = [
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
    max_err = max(f.check_error for f in ts.functions)
    gain_notes = []
    if any(math.isinf(f.static_gain) for f in ts.functions):
        gain_notes.append(
            "G(0) = ∞ (infinite static gain): D(s) has a root at the origin to rounding (a neutral "
            "spiral, |s| <= 1e-10 max|s|) that N(s) does not cancel; a step input then grows "
            "without bound, as a ramp of slope N3/A3 per unit input"
        )
    if origin_roots(ts.roots) and not all(math.isinf(f.static_gain) for f in ts.functions):
        gain_notes.append(
            "with a root of D(s) at the origin, a finite G(0) is the limit after cancelling the "
            "factor s that N(s) shares (N3 = 0): N2/A3"
        )
    den_err = float(abs(ts.denominator - ts.denominator_cramer).max() / abs(den).max())
    report = Report(
        f"fm tf: {ac.name}",
        header=[
            ("file", file),
            *conventions_lines(ac),
            ("condition", condition_line(ts)),
            ("D(s)", polynomial_text(den)),
            ("factored", ts.factored_denominator),
            ("roots", f"{pattern.kind}: {describe_pattern(pattern)}"),
            ("units", "SI, angles in rad: N_k multiplies s^(3-k); gains rad/rad = deg/deg"),
        ],
        tables=[
            Table(
                "roots",
                "Denominator D(s) = det(sI - A): roots",
                [
                    Column("mode"),
                    Column("re", "Re", "1/s"),
                    Column("im", "Im", "1/s"),
                    Column("omega_n", "ω_n", "rad/s"),
                    Column("zeta", "ζ"),
                ],
                mode_rows(ts),
            ),
            Table(
                "numerators",
                "Numerators N0 s^3 + N1 s^2 + N2 s + N3 (closed forms of note 001 §7, "
                "with docs/reference-cases.md, correction 10), zeros and static gains",
                [
                    *num_cols,
                    Column("zeros", "zeros", "1/s"),
                    Column("static_gain", "G(0)"),
                    Column("gain_unit", "unit"),
                ],
                closed_rows,
                notes=gain_notes,
            ),
            Table(
                "cramer",
                "Numerators by Cramer's rule on (sI - A) X = B U (independent check)",
                [*num_cols, Column("check_error", "max rel. diff")],
                cramer_rows,
                notes=[
                    f"closed forms and Cramer's rule agree to {max_err:.1e} (numerators) and "
                    f"{den_err:.1e} (denominator), relative to the largest coefficient"
                ],
            ),
            Table(
                "roll_factor",
                "φ/δa = K (s^2 + 2 ξ_ρ ω_ρ s + ω_ρ^2) / D(s)",
                sym_cols,
                roll_rows,
                notes=[f"reading: {rf.reading}"],
            ),
            Table(
                "intermediates",
                "Closed-form intermediates (note 001 §7) [SI]",
                sym_cols,
                inter_rows,
            ),
            Table("wide", "All transfer functions (one row each)", wide_cols, wide_rows),
        ],
        data={
            "outputs": list(OUTPUTS),
            "inputs": list(INPUTS),
            "denominator": {
                "coefficients": den,
                "coefficients_cramer": ts.denominator_cramer,
                "roots": [complex(z) for z in ts.roots],
                "factored": ts.factored_denominator,
                "pattern": {
                    "kind": pattern.kind,
                    "description": describe_pattern(pattern),
                    "spiral": pattern.spiral,
                    "roll": pattern.roll,
                    "dutch_roll": pattern.dutch_roll,
                    "roll_spiral": pattern.roll_spiral,
                },
            },
            "numerators": {
                "closed_form": ts.numerators,
                "cramer": ts.numerators_cramer,
                "layout": "output (phi, beta, p, r) x input (delta_a, delta_r) x (N0..N3), SI",
            },
            "static_gains": ts.static_gains,
            "roll_factor": rf.__dict__,
            "intermediates": inter,
        },
        csv_table="wide",
        warnings=[
            f"warning: the aircraft has no {u} derivatives (Y, l, n all zero): its four "
            "transfer functions are zero"
            for u in ts.inert_inputs
        ],
    )
    if fmt == "table":
        report.tables = [t for t in report.tables if t.key != "wide"]
    return report


def tf(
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
    fmt: FormatOpt = "table",
    output: OutputOpt = None,
) -> None:
    """The eight transfer functions G = N(s)/D(s) of phi, beta, p, r for delta_a and delta_r:
    numerators by the note's closed forms checked against Cramer's rule, the factored
    denominator, zeros, static gains, and the phi/delta_a factor K(s^2 + 2 xi_rho omega_rho s +
    omega_rho^2) against the dutch roll.

    CSV: one row per transfer function (N0..N3 closed form and Cramer, A1..A4, static gain,
    zeros), SI with angles in rad.
    """
    fmt = check_format(fmt)
    ac = load(file).aircraft
    spec = condition_spec(
        ac,
        ConditionOptions(condition, altitude, mach, speed, density, alpha, theta, load_factor, g),
    )
    d, _cond = lateral_derivatives(ac, spec)
    ts = transfer_functions(d)
    emit(build_report(ts, file, ac, fmt), fmt, output, inputs=(file,))


def register(app: typer.Typer) -> None:
    app.command("tf")(tf)
