"""Longitudinal modes: the characteristic quartic, the short period and the phugoid named (or
what was found), their figures, the classical approximations and the MIL-F-8785C Levels.

The quartic is det(sI - A) of :func:`flightmech.longitudinal.state_matrix` in closed form
(:func:`closed_form_quartic`, docs/model.md "Longitudinal axis"), checked against the
coefficients of the eigenvalues (``numpy.poly``). The roots are named by
:func:`name_roots`; the rules, in terms of the four roots ordered by |s|:

* two complex pairs: the faster pair is the short period, the slower the phugoid (``classical``);
* one pair slower than two real roots: the pair is the phugoid, the real roots the two roots of
  an overdamped short period (``short_period_real``: an aft c.g., Cm_alpha near or above 0);
* one pair faster than two real roots: the short period, the real roots a phugoid split into two
  (``phugoid_real``: a speed divergence, a large Cm_u or X_u);
* one pair between two real roots: a ``third_oscillation`` (a strong Cm_u couples the phugoid
  with the slow short-period root); the two real roots are left unnamed;
* four real roots: the two fastest the short period, the two slowest the phugoid (``all_real``).

An unstable phugoid or short period keeps its name (its stability says it diverges).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from . import registry
from .condition import FlightCondition
from .errors import AnalysisError
from .facts import Record, json_value, record, unit_key
from .handling import WORSE_THAN_LEVEL_3, HandlingQualities
from .liftrange import LiftRange, lift_range
from .longitudinal import (
    INPUTS,
    STATES,
    ElevatorTrim,
    LongitudinalDerivatives,
    LongitudinalModel,
    elevator_trim,
)
from .modal import REAL_TOL, Mode, ModeForm, mode_metrics
from .model import Aircraft, ConditionSpec, LiftModel
from .registry import Stability
from .rounding import cluster_roots, leaf, quartic_axis_pair, snap_axis, snap_origin

POLY_RTOL = 1e-8
"""Largest relative difference between the closed-form and the numerical quartic."""

KINDS = ("classical", "short_period_real", "phugoid_real", "third_oscillation", "all_real")
"""The root patterns of :func:`name_roots`."""

G_UNIT = "1/rad"


def closed_form_quartic(A) -> np.ndarray:
    """Coefficients (1, A1, A2, A3, A4) of det(sI - A) for the longitudinal A (..., 4, 4).

    With the last row of A (0, 0, 1, 0) (theta' = q), the sums of the principal minors are::

        A1 = -(a11 + a22 + a33)
        A2 = a11 a22 - a12 a21 + a11 a33 - a13 a31 + a22 a33 - a23 a32 - a34
        A3 = -(D123 - a11 a34 + a14 a31 - a22 a34 + a24 a32)
        A4 = -det[[a11, a12, a14], [a21, a22, a24], [a31, a32, a34]]

    D123 the determinant of the upper-left 3 x 3 block (u, alpha, q). A coefficient zero to
    rounding (below 64 eps times the sum of the magnitudes of its terms,
    :mod:`flightmech.rounding`) is exactly 0.
    """
    terms = quartic_terms(A)
    return np.stack([np.ones_like(terms[0].value)] + [t.resolved() for t in terms], axis=-1)


def quartic_terms(A, number=leaf) -> tuple:
    """A1..A4 of :func:`closed_form_quartic` before the zero rule, each entry of A taken as
    ``number(entry)``: :func:`flightmech.rounding.leaf` (a value with the sum of the magnitudes of
    its terms) or an exact fraction (the tests)."""
    A = np.asarray(A, dtype=float)
    a = {(i + 1, j + 1): number(A[..., i, j]) for i in range(4) for j in range(4)}

    def det3(r, cols):
        (i, j, k), (p, q, s) = r, cols
        return (
            a[i, p] * (a[j, q] * a[k, s] - a[j, s] * a[k, q])
            - a[i, q] * (a[j, p] * a[k, s] - a[j, s] * a[k, p])
            + a[i, s] * (a[j, p] * a[k, q] - a[j, q] * a[k, p])
        )

    A1 = -(a[1, 1] + a[2, 2] + a[3, 3])
    A2 = (
        a[1, 1] * a[2, 2]
        - a[1, 2] * a[2, 1]
        + a[1, 1] * a[3, 3]
        - a[1, 3] * a[3, 1]
        + a[2, 2] * a[3, 3]
        - a[2, 3] * a[3, 2]
        - a[3, 4]
    )
    A3 = -(
        det3((1, 2, 3), (1, 2, 3))
        - a[1, 1] * a[3, 4]
        + a[1, 4] * a[3, 1]
        - a[2, 2] * a[3, 4]
        + a[2, 4] * a[3, 2]
    )
    A4 = -det3((1, 2, 3), (1, 2, 4))
    return A1, A2, A3, A4


def eigenvalues(A) -> np.ndarray:
    """The eigenvalues of longitudinal state matrices (..., 4, 4): a repeated root (closer than
    sqrt(eps) max|root|) once per multiplicity, exactly equal, and a root on the imaginary axis
    exactly where the closed-form quartic puts it (0 where A4 is zero to rounding, a pair +-i w
    where its Hurwitz determinant is; :mod:`flightmech.rounding`)."""
    A = np.asarray(A, dtype=float)
    terms = quartic_terms(A)
    closed = np.stack([np.ones_like(terms[0].value)] + [t.resolved() for t in terms], axis=-1)
    lam = snap_origin(cluster_roots(np.linalg.eigvals(A)), closed)
    return snap_axis(lam, quartic_axis_pair(*terms))


@dataclass(frozen=True)
class LongPattern:
    """How the four longitudinal roots were named.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    roots : tuple of complex
        The four roots, ordered by |s| (pairs upper root first).
    """

    kind: str
    roots: tuple[complex, ...]

    def to_dict(self) -> dict:
        return Record(record([("kind", self.kind), ("roots", list(self.roots))]))


def _is_real(z: complex, scale: float) -> bool:
    return abs(z.imag) <= REAL_TOL * max(scale, 1e-300)


def name_roots(roots) -> tuple[LongPattern, dict[str, tuple[complex, ModeForm]]]:
    """Name the four roots (module docstring): the pattern, and key -> (root, form)."""
    lam = [complex(z) for z in roots]
    scale = max(abs(z) for z in lam)
    reals = sorted((complex(z.real, 0.0) for z in lam if _is_real(z, scale)), key=abs)
    pairs = sorted((z for z in lam if not _is_real(z, scale) and z.imag > 0), key=abs)
    ordered = tuple(sorted(reals + pairs, key=abs))
    out: dict[str, tuple[complex, ModeForm]] = {}
    if len(pairs) == 2:
        kind = "classical"
        out["phugoid"], out["short_period"] = (pairs[0], ModeForm.PAIR), (pairs[1], ModeForm.PAIR)
    elif len(pairs) == 1:
        p, (r1, r2) = pairs[0], reals
        if abs(p) <= abs(r1):
            kind = "short_period_real"
            out["phugoid"] = (p, ModeForm.PAIR)
            out["short_period_slow"], out["short_period_fast"] = _parts(r1, r2)
        elif abs(p) >= abs(r2):
            kind = "phugoid_real"
            out["short_period"] = (p, ModeForm.PAIR)
            out["phugoid_slow"], out["phugoid_fast"] = _parts(r1, r2)
        else:
            kind = "third_oscillation"
            out["third_oscillation"] = (p, ModeForm.PAIR)
    else:
        kind = "all_real"
        out["phugoid_slow"], out["phugoid_fast"] = _parts(reals[0], reals[1])
        out["short_period_slow"], out["short_period_fast"] = _parts(reals[2], reals[3])
    return LongPattern(kind, ordered), out


def _parts(r1: complex, r2: complex):
    return (r1, ModeForm.OVERDAMPED), (r2, ModeForm.OVERDAMPED)


def _mode(key: str, z: complex, form: ModeForm, scale: float) -> Mode:
    """A :class:`flightmech.modal.Mode` of one root (a pair by its upper root)."""
    pair = form is ModeForm.PAIR
    row = np.array([[z, z.conjugate() if pair else z, scale, scale]], dtype=complex)
    m = mode_metrics(row)
    stability = Stability(int(m.stability[0, 0]))

    def fig(k: str, arr) -> float | None:
        x = float(arr[0, 0])
        return None if math.isnan(x) or not registry.figure_applies(k, pair, stability) else x

    return Mode(
        key=key,
        form=form,
        roots=(z, z.conjugate()) if pair else (z,),
        root=z,
        stability=stability,
        sigma=float(m.sigma[0, 0]),
        omega_d=fig("omega_d", m.omega_d),
        omega_n=float(m.omega_n[0, 0]),
        zeta=fig("zeta", m.zeta),
        time_constant=fig("time_constant", m.time_constant),
        t_half=fig("t_half", m.time_to_half),
        t_double=fig("t_double", m.time_to_double),
        period=fig("period", m.period),
        cycles=fig("cycles", m.cycles),
        phi_beta=None,
    )


def _modes(pattern: LongPattern, named: dict) -> tuple[Mode, ...]:
    """The named modes in registry order, then the roots left unnamed (``root_k``)."""
    scale = max(abs(z) for z in pattern.roots)
    out = [
        _mode(key, *named[key], scale) for key in registry.mode_keys("longitudinal") if key in named
    ]
    used = {named[k][0] for k in named}
    k = 0
    for z in pattern.roots:
        if z not in used:
            k += 1
            form = ModeForm.REAL if z.imag == 0 else ModeForm.PAIR
            out.append(_mode(registry.unnamed_key(k), z, form, scale))
    return tuple(out)


# ------------------------------------------------------------------------------------------------
# Approximations
# ------------------------------------------------------------------------------------------------


ABSENT_REASONS = ("no_lift", "no_alpha_moment")
"""Why an approximation does not exist at a condition (:attr:`Approximation.absent`):

* ``no_lift``: Lanchester's phugoid at CL_e <= 0 (n <= 0: the exchange of speed and height it
  describes needs a positive lift, and zeta = CD/(sqrt(2) CL) has no value at CL = 0);
* ``no_alpha_moment``: the quasi-static phugoid when the q row has no alpha term (a32 = 0), so
  that q' = 0 does not give alpha.
"""


@dataclass(frozen=True)
class Approximation:
    """One approximate mode: its (upper) root, omega_n and zeta (NaN where they do not apply).

    ``absent``: None when the approximation exists at the condition, else one of
    :data:`ABSENT_REASONS` (the root, omega_n and zeta are then NaN).
    """

    method: str
    mode: str
    root: complex
    omega_n: float
    zeta: float
    absent: str | None = None


def _absent(method: str, mode: str, reason: str) -> Approximation:
    nan = float("nan")
    return Approximation(method, mode, complex(nan, nan), nan, nan, reason)


APPROXIMATION_METHODS = (
    "short_period_2state",
    "lanchester",
    "phugoid_speed",
    "phugoid_quasi_static",
)
"""The approximations compared with the full roots:

* ``short_period_2state``: the (alpha, q) block of A, u = theta = 0:
  s^2 - (a22 + a33) s + a22 a33 - a23 a32 = 0;
* ``lanchester``: omega = sqrt(2) g/V, zeta = CD/(sqrt(2) CL) (alpha constant, no speed
  derivatives, constant thrust);
* ``phugoid_speed``: alpha constant with the speed derivatives (u, theta):
  s^2 - X_u s - g Z_u / V = 0, omega^2 = -g Z_u/V, 2 zeta omega = -X_u, X_u and Z_u with CD_u,
  CL_u and the thrust variation (Lanchester's when they are zero);
* ``phugoid_quasi_static``: the short period at rest (alpha' = q' = 0), keeping M_u, M_alpha,
  M_q and X_alpha: alpha eliminated from the q row, then (u, theta).
"""


def _second_order(method: str, mode: str, trace: float, det: float) -> Approximation:
    """s^2 - trace s + det = 0: the upper (or larger) root, omega_n = sqrt(det), zeta."""
    disc = complex(trace**2 - 4 * det)
    z = (trace + disc**0.5) / 2
    wn = math.sqrt(det) if det > 0 else float("nan")
    zeta = -trace / (2 * wn) if det > 0 else float("nan")
    return Approximation(method, mode, complex(z), wn, zeta)


def approximations(d: LongitudinalDerivatives) -> tuple[Approximation, ...]:
    """The approximations of :data:`APPROXIMATION_METHODS` at one condition (scalar ``d``)."""
    A = np.asarray(d.state_matrix(), dtype=float)
    # two-state short period: the (alpha, q) block of A (Z_wdot, M_wdot folded in)
    sp = _second_order(
        "short_period_2state",
        "short_period",
        A[1, 1] + A[2, 2],
        A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1],
    )
    V = float(d.V)
    speed = _second_order("phugoid_speed", "phugoid", float(d.X_u), -d.g * float(d.Z_u) / V)
    return sp, _lanchester(d), speed, _quasi_static_phugoid(A)


def _lanchester(d: LongitudinalDerivatives) -> Approximation:
    """omega = sqrt(2) g/V, zeta = CD/(sqrt(2) CL); absent at CL_e <= 0 (``no_lift``)."""
    if not float(d.CL_e) > 0:
        return _absent("lanchester", "phugoid", "no_lift")
    w = math.sqrt(2) * d.g / float(d.V)
    z = float(d.CD_e) / (math.sqrt(2) * float(d.CL_e))
    root = complex(-z * w, w * math.sqrt(max(1 - z * z, 0.0)))
    return Approximation("lanchester", "phugoid", root, w, z)


def _quasi_static_phugoid(A: np.ndarray) -> Approximation:
    """alpha' = 0 and q' = 0 in the alpha and q rows: alpha from the q row, then (u, theta).

    q row: 0 = a31 u + a32 alpha + a33 q  ->  alpha = -(a31 u + a33 q)/a32;
    alpha row: 0 = a21 u + a22 alpha + a23 q + a24 theta  ->  q (a23 - a22 a33/a32) =
    -(a21 - a22 a31/a32) u - a24 theta, with q = theta'; u' from the u row.
    """
    a = A
    if a[2, 1] == 0:
        return _absent("phugoid_quasi_static", "phugoid", "no_alpha_moment")
    D = a[1, 2] - a[1, 1] * a[2, 2] / a[2, 1]
    tu = -(a[1, 0] - a[1, 1] * a[2, 0] / a[2, 1]) / D  # theta' = tu u + tt theta
    tt = -a[1, 3] / D
    xu = a[0, 0] - a[0, 1] * a[2, 0] / a[2, 1]  # u' = xu u + xq theta' + xt theta
    xq = a[0, 2] - a[0, 1] * a[2, 2] / a[2, 1]
    xt = a[0, 3]
    M = np.array([[xu + xq * tu, xt + xq * tt], [tu, tt]])
    return _second_order(
        "phugoid_quasi_static", "phugoid", float(np.trace(M)), float(np.linalg.det(M))
    )


@dataclass(frozen=True)
class Comparison:
    """An approximation beside the full root: omega_n and zeta, their % errors."""

    method: str
    mode: str
    approx_omega_n: float
    approx_zeta: float
    full_omega_n: float | None
    full_zeta: float | None
    error_omega_n: float | None
    error_zeta: float | None
    absent: str | None = None
    """None, or why the approximation does not exist here (:data:`ABSENT_REASONS`)."""

    def to_dict(self) -> dict:
        return Record(
            record(
                [
                    ("method", self.method),
                    ("mode", self.mode),
                    ("absent", self.absent),
                    ("approx_omega_n_rad_s", self.approx_omega_n),
                    ("approx_zeta", self.approx_zeta),
                    ("full_omega_n_rad_s", self.full_omega_n),
                    ("full_zeta", self.full_zeta),
                    ("error_omega_n_percent", self.error_omega_n),
                    ("error_zeta_percent", self.error_zeta),
                ]
            )
        )


def _pct(a: float, full: float | None) -> float | None:
    if full is None or full == 0 or math.isnan(a):
        return None
    return 100.0 * (a - full) / abs(full)


def _comparisons(approx, modes) -> tuple[Comparison, ...]:
    by_key = {m.key: m for m in modes}
    out = []
    for a in approx:
        m = by_key.get(a.mode)
        full_w = m.omega_n if m is not None and m.form is ModeForm.PAIR else None
        full_z = m.zeta if m is not None and m.form is ModeForm.PAIR else None
        out.append(
            Comparison(
                a.method,
                a.mode,
                a.omega_n,
                a.zeta,
                full_w,
                full_z,
                _pct(a.omega_n, full_w),
                _pct(a.zeta, full_z),
                a.absent,
            )
        )
    return tuple(out)


# ------------------------------------------------------------------------------------------------
# Handling qualities
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LongitudinalLevels:
    """The Level of each longitudinal requirement family and the worst of them, as the lateral
    :class:`flightmech.modal.Levels`: 1, 2, 3 the Levels, 4
    (:data:`flightmech.handling.WORSE_THAN_LEVEL_3`) worse than Level 3, None not graded (no
    class and category, or no such mode at the condition)."""

    phugoid: int | None = None
    short_period: int | None = None
    overall: int | None = None

    @property
    def worse_than_3(self) -> tuple[str, ...]:
        """The families (and ``overall``) worse than Level 3, sorted."""
        keys = ("overall", "phugoid", "short_period")
        return tuple(k for k in keys if getattr(self, k) == WORSE_THAN_LEVEL_3)

    def to_dict(self) -> dict:
        """JSON-ready record: family -> Level code, not graded left out."""
        keys = (*registry.requirement_keys("longitudinal"), "overall")
        return Record(record((k, getattr(self, k)) for k in keys))


@dataclass(frozen=True)
class GradingInputs:
    """What MIL-F-8785C grades of the longitudinal modes of one condition.

    Attributes
    ----------
    phugoid : (zeta or None, T2 [s]) or None
        The phugoid pair, or its two real roots as a pair (zeta None when s1 s2 <= 0, T2 of the
        faster-growing root, inf when it decays); None without a phugoid.
    short_period : (zeta or None, omega_n or None) or None
        The short period (its two real roots as a pair: omega_n = sqrt(s1 s2), both None when
        s1 s2 <= 0); None without one, or when it diverges (``divergence``).
    divergence : (T2 [s], what) or None
        The fastest-growing root other than the phugoid's that diverges, and what it is
        (:data:`flightmech.handling.DIVERGENCES`: ``short_period``, a real root of the short
        period; ``other``, a root of a third-oscillation pattern); None when none diverges.
    notes : tuple of str
        ``phugoid_real_roots``, ``short_period_real_roots``, ``no_phugoid``, ``no_short_period``,
        ``divergent_root`` (a root no mode is named for diverges: graded by 3.2.2.1).
    """

    phugoid: tuple | None
    short_period: tuple | None
    divergence: tuple | None
    notes: tuple[str, ...]

    @property
    def gradable(self) -> bool:
        """Whether there is anything to grade."""
        return any(x is not None for x in (self.phugoid, self.short_period, self.divergence))


def _divergence(modes, keys) -> float | None:
    """The shortest time to double of the unstable modes among ``keys`` (None: none diverges)."""
    t2 = [m.t_double for m in modes if m.key in keys and m.stability is Stability.UNSTABLE]
    return min(t2) if t2 else None


def grading_inputs(modes: tuple[Mode, ...]) -> GradingInputs:
    """What is graded of the named longitudinal modes (:class:`GradingInputs`): the rules of
    :mod:`flightmech.handling` (3.2.1.2 for the phugoid, its real roots included; 3.2.2.1 for
    a divergent root other than the phugoid's)."""
    by = {m.key: m for m in modes}
    notes: list[str] = []
    ph = sp = div = None
    if "phugoid" in by:
        m = by["phugoid"]
        ph = (m.zeta, m.t_double if m.t_double is not None else math.inf)
    elif "phugoid_slow" in by:
        z, w, t2 = _real_pair(by["phugoid_slow"], by["phugoid_fast"])
        ph = (z, t2)
        notes.append("phugoid_real_roots")
    else:
        notes.append("no_phugoid")
    sp_real = ("short_period_slow", "short_period_fast")
    unnamed = tuple(m.key for m in modes if m.key.startswith(registry.UNNAMED))
    if (t2 := _divergence(modes, sp_real)) is not None:
        div = (t2, "short_period")
    elif (t2 := _divergence(modes, ("third_oscillation", *unnamed))) is not None:
        div = (t2, "other")
        notes.append("divergent_root")
    if "short_period" in by:
        m = by["short_period"]
        sp = (m.zeta, m.omega_n)
    elif "short_period_slow" in by:
        if div is None:
            z, w, _t2 = _real_pair(by["short_period_slow"], by["short_period_fast"])
            sp = (z, w)
            if w is not None:
                notes.append("short_period_real_roots")
    elif div is None:
        notes.append("no_short_period")
    return GradingInputs(ph, sp, div, tuple(notes))


def _real_pair(a: Mode, b: Mode) -> tuple[float | None, float | None, float]:
    """zeta = -(s1 + s2)/(2 sqrt(s1 s2)) and omega_n = sqrt(s1 s2) of two real roots (None when
    s1 s2 <= 0: a root at or beyond zero), and the time to double of the faster-growing one."""
    s1, s2 = a.root.real, b.root.real
    t2 = min(x for x in (a.t_double, b.t_double, math.inf) if x is not None)
    if s1 * s2 <= 0:
        return None, None, t2
    w = math.sqrt(s1 * s2)
    return -(s1 + s2) / (2 * w), w, t2


# ------------------------------------------------------------------------------------------------
# The analysis
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LongitudinalModes:
    """Everything :func:`longitudinal_modes` finds at one condition.

    Attributes
    ----------
    derivatives : LongitudinalDerivatives
    condition : FlightCondition or None
    state_matrix : ndarray (4, 4), x = :data:`flightmech.longitudinal.STATES`
    input_matrix : ndarray (4, 1), u = delta_e
    polynomial : tuple of 5 floats, the closed-form det(sI - A) (:func:`closed_form_quartic`)
    numeric_coefficients : tuple of 5 floats, numpy.poly of the eigenvalues
    polynomial_error : tuple of 4 floats, relative differences of A1..A4 (:data:`POLY_RTOL`)
    pattern : LongPattern
    modes : tuple of Mode, in registry order, then unnamed roots
    approximations : tuple of Approximation
    comparisons : tuple of Comparison
    trim : ElevatorTrim (elevator, elevator per g, margins, n/alpha)
    cap : float or None
        CAP = omega_sp^2 / (n/alpha) [rad/s^2 per g... 1/s^2 per (g/rad)], None without a
        gradable short period.
    aircraft_class, category : str or None
    handling : HandlingQualities or None
    levels : LongitudinalLevels
    notes : tuple of str
        Grading notes (:attr:`GradingInputs.notes`): ``phugoid_real_roots``,
        ``short_period_real_roots``, ``no_phugoid``, ``no_short_period``, ``divergent_root`` (a
        root of a third-oscillation pattern diverges: worse than Level 3 by 3.2.2.1).
    lift_range : LiftRange or None
        Whether the condition's CL_e lies inside the lift model's range
        (:func:`flightmech.liftrange.lift_range`), set by :func:`longitudinal_modes`.
    """

    derivatives: LongitudinalDerivatives
    condition: FlightCondition | None
    state_matrix: np.ndarray
    input_matrix: np.ndarray
    polynomial: tuple[float, ...]
    numeric_coefficients: tuple[float, ...]
    polynomial_error: tuple[float, ...]
    pattern: LongPattern
    modes: tuple[Mode, ...]
    approximations: tuple[Approximation, ...]
    comparisons: tuple[Comparison, ...]
    trim: ElevatorTrim
    cap: float | None
    aircraft_class: str | None
    category: str | None
    handling: HandlingQualities | None
    levels: LongitudinalLevels
    notes: tuple[str, ...] = ()
    lift_range: LiftRange | None = None

    def mode(self, key: str) -> Mode | None:
        """The mode with this key, or None."""
        return next((m for m in self.modes if m.key == key), None)

    @property
    def short_period(self) -> Mode | None:
        """The short-period pair, or None."""
        return self.mode("short_period")

    @property
    def phugoid(self) -> Mode | None:
        """The phugoid pair, or None."""
        return self.mode("phugoid")

    def to_dict(self) -> dict:
        """JSON-ready record (flightmech.facts scheme)."""
        return _analysis_dict(self)


def analyse(
    model: LongitudinalModel,
    d: LongitudinalDerivatives,
    *,
    aircraft_class: str | None = None,
    category: str | None = None,
    lift: LiftModel | None = None,
) -> LongitudinalModes:
    """The longitudinal modes of one condition from its derivatives (scalar fields); ``lift``,
    the aircraft's lift model, for the elevator per g (:func:`elevator_trim`)."""
    from .handling import longitudinal_levels

    A = np.asarray(d.state_matrix(), dtype=float)
    if A.shape != (4, 4) or not np.all(np.isfinite(A)):
        raise AnalysisError("longitudinal analysis needs one condition with a finite state matrix")
    closed = closed_form_quartic(A)
    lam = eigenvalues(A)
    numeric = np.real(np.poly(lam))
    err = _relative(closed[1:], numeric[1:], lam)
    if np.any(err > POLY_RTOL):
        raise AnalysisError(
            f"closed-form longitudinal quartic out of step with det(sI - A) (relative difference "
            f"{float(np.max(err)):.3g}, expected <= {POLY_RTOL:g})"
        )
    pattern, named = name_roots(lam)
    modes = _modes(pattern, named)
    approx = approximations(d)
    trim = elevator_trim(model, d, lift)
    graded = grading_inputs(modes)
    sp = graded.short_period
    cap = None if sp is None or sp[1] is None else sp[1] ** 2 / trim.n_alpha
    hq, levels = None, LongitudinalLevels()
    if aircraft_class is not None and category is not None and graded.gradable:
        hq = longitudinal_levels(
            aircraft_class,
            category,
            phugoid=graded.phugoid,
            short_period=None if sp is None else (sp[0], sp[1], trim.n_alpha),
            divergence=graded.divergence,
        )
        levels = _levels(hq)
    return LongitudinalModes(
        derivatives=d,
        condition=d.condition,
        state_matrix=A,
        input_matrix=np.asarray(d.input_matrix(), dtype=float),
        polynomial=tuple(float(x) for x in closed),
        numeric_coefficients=tuple(float(x) for x in numeric),
        polynomial_error=tuple(float(x) for x in err),
        pattern=pattern,
        modes=modes,
        approximations=approx,
        comparisons=_comparisons(approx, modes),
        trim=trim,
        cap=cap,
        aircraft_class=None if hq is None else hq.aircraft_class,
        category=None if hq is None else hq.category,
        handling=hq,
        levels=levels,
        notes=graded.notes,
    )


def _relative(closed, numeric, lam) -> np.ndarray:
    """|closed - numeric| / max(|numeric|, scale^k): A_k is a sum of products of k roots."""
    scale = max(float(np.max(np.abs(lam))), 1e-300)
    ref = np.array([scale**k for k in range(1, 5)])
    return np.abs(closed - numeric) / np.maximum(np.abs(numeric), ref)


def _levels(hq: HandlingQualities) -> LongitudinalLevels:
    """The worst Level of each family's requirements (4 for one worse than Level 3)."""
    worst: dict[str, int] = {}
    for r in hq.requirements:
        level = WORSE_THAN_LEVEL_3 if r.level is None else r.level
        worst[r.family] = max(worst.get(r.family, 0), level)
    return LongitudinalLevels(
        phugoid=worst.get("phugoid"),
        short_period=worst.get("short_period"),
        overall=max(worst.values()) if worst else None,
    )


def axis_wanted(aircraft: Aircraft, axis: str | None) -> bool:
    """Whether :func:`flightmech.modes` adds the longitudinal modes: ``axis`` None (when the file
    has the section), ``"lateral"`` (no) or ``"both"`` (yes, the section required)."""
    from .errors import InputError, Problem

    if axis is None:
        return aircraft.longitudinal is not None
    if axis not in ("lateral", "both"):
        raise InputError(
            Problem(
                f"not a valid axis (expected lateral or both, got {axis!r}; the longitudinal "
                "axis alone is flightmech.longitudinal_modes)",
                "axis",
                kind="parameter",
            )
        )
    if axis == "both" and aircraft.longitudinal is None:
        raise InputError(
            Problem(
                "the aircraft file has no longitudinal section (expected one for axis both, "
                "got none)",
                "axis",
                kind="parameter",
            )
        )
    return axis == "both"


def longitudinal_modes(
    aircraft: Aircraft,
    condition: ConditionSpec | None = None,
    *,
    aircraft_class: str | None = None,
    category: str | None = None,
) -> LongitudinalModes:
    """The longitudinal modes of an aircraft at a flight condition (public API).

    Parameters
    ----------
    aircraft : Aircraft
        From :func:`flightmech.load`, with a ``longitudinal`` section.
    condition : ConditionSpec, optional
        ``aircraft.condition`` when None.
    aircraft_class, category : str, optional
        MIL-F-8785C Class and Category; default the file's ``handling`` section.

    Raises
    ------
    InputError
        No longitudinal section, a bad condition, class or category.
    AnalysisError
        A degenerate condition, or no elevator authority.

    Examples
    --------
    >>> import flightmech as fm
    >>> m = fm.longitudinal_modes(fm.load("nt33a.yaml"))
    >>> round(m.short_period.omega_n, 3), round(m.phugoid.zeta, 4), m.levels.overall
    (1.595, 0.095, 1)
    """
    from .longitudinal import derivatives, model_of
    from .modal import _grading

    model = model_of(aircraft)
    cls = aircraft_class if aircraft_class is not None else aircraft.handling.aircraft_class
    cat = category if category is not None else aircraft.handling.category
    grading = _grading(cls, cat)
    d = derivatives(aircraft, condition)
    if np.ndim(d.V) != 0:
        raise AnalysisError("longitudinal_modes takes one condition (scalar fields)")
    cls, cat = (None, None) if grading is None else grading
    res = analyse(model, d, aircraft_class=cls, category=cat, lift=aircraft.lift)
    return replace(res, lift_range=lift_range(aircraft.lift, d.CL_e))


# ------------------------------------------------------------------------------------------------
# JSON
# ------------------------------------------------------------------------------------------------


def _analysis_dict(res: LongitudinalModes) -> dict:
    d = res.derivatives
    cond = record(
        [
            ("V_m_s", d.V),
            ("rho_kg_m3", d.rho),
            ("alpha_e_rad", d.alpha_e),
            ("gamma_e_rad", d.gamma_e),
            ("load_factor", d.n),
            ("q_e_rad_s", d.q_e),
            ("CL_e", d.CL_e),
            ("CD_e", d.CD_e),
        ]
    )
    out = {
        "condition": cond,
        "state_matrix": {
            "states": list(STATES),
            "inputs": list(INPUTS),
            "A": json_value(res.state_matrix.tolist()),
            "B": json_value(res.input_matrix.tolist()),
        },
        "polynomial": {
            "closed_form": json_value(list(res.polynomial)),
            "numeric": json_value(list(res.numeric_coefficients)),
            "relative_difference": json_value(list(res.polynomial_error)),
            "tolerance": POLY_RTOL,
        },
        "pattern": res.pattern.to_dict(),
        "modes": {m.key: m.to_dict() for m in res.modes},
        "approximations": [c.to_dict() for c in res.comparisons],
        "trim": res.trim.to_dict(),
        **record([(unit_key("cap", "1/s^2"), res.cap)]),  # left out without a short period
        "lift_range": None if res.lift_range is None else res.lift_range.to_dict(),
    }
    if res.aircraft_class is not None:
        reqs = () if res.handling is None else res.handling.requirements
        out["handling"] = Record(
            aircraft_class=res.aircraft_class,
            category=res.category,
            levels=res.levels.to_dict(),
            requirements=[r.to_dict() for r in reqs],
            notes=list(res.notes),
        )
    return Record({k: v for k, v in out.items() if v is not None})
