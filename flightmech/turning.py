"""Steady horizontal turn (note 000): the four control cases, simplified and full models.

The aircraft turns at a constant rate ``Omega`` about the vertical (NED z), in level flight
(gamma = 0), at the speed and altitude of the flight condition. ``Omega > 0`` is a right turn.
Four ways of holding the turn are compared, each fixing one of the lateral variables at zero:

====  ===============  =========================  ==============================
case  name             fixed                      note 000
====  ===============  =========================  ==============================
(a)   ``wings_level``  phi = 0                    "curva com inclinação lateral nula"
(b)   ``coordinated``  beta = 0                   "curva com ângulo de derrapagem nulo"
(c)   ``stick_only``   delta_r = 0                "curva apenas com o manche"
(d)   ``pedals_only``  delta_a = 0                "curva apenas com os pedais"
====  ===============  =========================  ==============================

Two models:

``simplified``
    Note 000 eqs (11)–(13): the linear set with the parasitic cross derivatives
    (l_delta_r = n_delta_a = 0), the control side forces (Y_delta_a = Y_delta_r = 0), the Omega^2
    inertia terms and the pitch attitude dropped (cos theta = cos alpha = cos beta = 1, r = Omega).
    The derivatives are those the note defines, l_x = L_x / I_x and n_x = N_x / I_z (I_xz
    dropped). In cases (c) and (d) the bank solves eq (21)/(24),
    ``tan(phi) = (Omega V / g) (1 - Y_beta beta / (V Omega cos(phi)))``, numerically.
``full``
    Note 000 eqs (5)–(7) with every term kept, extended to I_xz != 0: the body rates
    p = -Omega sin(theta), q = Omega cos(theta) sin(phi), r = Omega cos(theta) cos(phi) (eqs 2–4),
    the Omega^2 inertia terms with I_xz, the control side forces and the cross derivatives; the
    pitch attitude from gamma = 0 and the angle of attack from the aircraft's lift data at the
    turn's load factor (:func:`flightmech.condition.trim`). Solved with :func:`scipy.optimize.root`
    from the simplified solution.

Everything is SI with angles in radians; no function prints.

Glossary
--------
Omega : turn rate about the vertical [rad/s] (> 0 right turn)
beta, phi : sideslip and bank [rad]; beta > 0 is relative wind from the right
delta_a, delta_r : aileron and rudder [rad]; delta_a > 0 stick LEFT, delta_r > 0 LEFT pedal
n : load factor normal to the velocity in the plane of symmetry (lift / weight) [-]
n_y : lateral load factor, body side force / weight [-]
R : turn radius V / |Omega| [m]
Q : note 000's spiral term n_beta l_r - n_r l_beta [1/s^3]

References
----------
note 000 §5 (eqs 1–26, the Airbus example); docs/model.md §4 and reference case R1, corrections 2,
9, 11.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .condition import FlightCondition, trim
from .errors import InputError, Problem, TrimError
from .lateral import LateralDerivatives, lateral_derivatives
from .model import Aircraft, ConditionSpec, ControlLimits, LiftModel

MODELS = ("simplified", "full")
"""The two turn models, in display order."""

TURN_INPUTS = ("omega", "bank", "radius", "load_factor")
"""The ways of specifying the turn (exactly one is given)."""

PHYSICAL_TRAVEL = math.pi / 2
"""A control deflection of 90 deg or more is flagged even when the aircraft gives no limit [rad]."""

FULL_TOLERANCE = 1e-10
"""Largest scaled residual accepted from the full model's solver [-]."""

SPIRAL_ROUNDING = 64 * float(np.finfo(float).eps)
"""The spiral term n_beta l_r - n_r l_beta is taken as exactly zero when it is below this times
|n_beta l_r| + |n_r l_beta| (about 1.4e-14: the rounding of the two products) [-]."""


@dataclass(frozen=True)
class TurnCase:
    """One of the four control cases of note 000.

    Attributes
    ----------
    key : str
        Letter of the note: ``"a"``, ``"b"``, ``"c"``, ``"d"``.
    name : str
        Identifier: ``wings_level``, ``coordinated``, ``stick_only``, ``pedals_only``.
    title : str
        Short display title.
    fixed : str
        The variable held at zero: ``phi``, ``beta``, ``delta_r`` or ``delta_a``.
    """

    key: str
    name: str
    title: str
    fixed: str

    @property
    def label(self) -> str:
        """Display label such as ``(a) φ = 0``."""
        sym = {"phi": "φ", "beta": "β", "delta_a": "δa", "delta_r": "δr"}[self.fixed]
        return f"({self.key}) {sym} = 0"


CASES: tuple[TurnCase, ...] = (
    TurnCase("a", "wings_level", "wings level", "phi"),
    TurnCase("b", "coordinated", "coordinated", "beta"),
    TurnCase("c", "stick_only", "stick only", "delta_r"),
    TurnCase("d", "pedals_only", "pedals only", "delta_a"),
)
"""The four cases, in the note's order."""

_VARIABLES = ("beta", "phi", "delta_a", "delta_r")


def turn_case(key: str) -> TurnCase:
    """The case with letter or name ``key`` (``"c"`` or ``"stick_only"``)."""
    for c in CASES:
        if key in (c.key, c.name):
            return c
    raise KeyError(key)


@dataclass(frozen=True)
class TurnCoefficients:
    """The derivatives of the simplified model, as note 000 §5 defines them (I_xz dropped).

    Attributes
    ----------
    V : float
        True airspeed [m/s].
    g : float
        Acceleration of gravity [m/s^2].
    Y_beta : float
        Side force per unit mass per rad of sideslip, q S C_Ybeta / m [m/s^2].
    l_beta, l_delta_a : float
        L_x / I_x [1/s^2].
    l_r : float
        L'_r / I_x, aerodynamic [1/s].
    n_beta, n_delta_r : float
        N_x / I_z [1/s^2].
    n_r : float
        N'_r / I_z, aerodynamic [1/s].

    References
    ----------
    note 000 §5, definitions below eq (7).
    """

    V: float
    g: float
    Y_beta: float
    l_beta: float
    l_r: float
    l_delta_a: float
    n_beta: float
    n_r: float
    n_delta_r: float

    @property
    def spiral(self):
        """Note 000's spiral term ``n_beta l_r - n_r l_beta`` [1/s^3]; < 0 is the stable case.

        Its sign does not depend on I_xz: with the I_xz-coupled (primed) derivatives the same
        expression is ``(N_beta L_r - N_r L_beta) / (I_x I_z - I_xz^2)``.
        """
        a, b = self.n_beta * self.l_r, self.n_r * self.l_beta
        q = a - b  # note 000 eq (22)
        # equal terms to rounding (a neutral spiral, l_r n_beta = l_beta n_r): exactly zero, so
        # that cases (c), (d) give delta = 0 and the remark says neutral, not a sign of rounding
        return np.where(np.abs(q) <= SPIRAL_ROUNDING * (np.abs(a) + np.abs(b)), 0.0, q) + 0.0


def turn_coefficients(d: LateralDerivatives) -> TurnCoefficients:
    """The simplified model's derivatives from a :class:`LateralDerivatives`.

    Uses the aerodynamic rate derivatives (no pull-up q_e terms) and divides by I_x, I_z as the
    note does (``l_beta = rho S V^2 l C_lbeta / (2 I_x)``, ...).

    References
    ----------
    note 000 §5, definitions below eq (7).
    """
    return TurnCoefficients(
        V=d.V,
        g=d.g,
        Y_beta=d.Y_beta,
        l_beta=d.L_beta / d.Ix,  # note 000: l_beta = rho S V^2 l C_lbeta / (2 Ix)
        l_r=d.Lr_aero / d.Ix,  # l_r = rho S V l^2 C_lr / (2 Ix)
        l_delta_a=d.L_delta_a / d.Ix,
        n_beta=d.N_beta / d.Iz,  # n_beta = rho S V^2 l C_nbeta / (2 Iz)
        n_r=d.Nr_aero / d.Iz,
        n_delta_r=d.N_delta_r / d.Iz,
    )


# ------------------------------------------------------------------------------------------------
# Turn specification
# ------------------------------------------------------------------------------------------------


def coordinated_bank(omega, speed, g):
    """Bank of the coordinated turn, ``tan(phi) = Omega V / g`` [rad] (note 000 eqs 17, 26).

    Parameters
    ----------
    omega : float or ndarray
        Turn rate [rad/s].
    speed : float or ndarray
        True airspeed [m/s].
    g : float
        [m/s^2].
    """
    return np.arctan(np.asarray(omega) * np.asarray(speed) / g)  # note 000 eq (26)


def turn_rate(
    speed: float,
    g: float,
    *,
    omega: float | None = None,
    bank: float | None = None,
    radius: float | None = None,
    load_factor: float | None = None,
) -> tuple[float, str]:
    """The turn rate from exactly one specification; left turns by a negative sign.

    Parameters
    ----------
    speed : float
        True airspeed V [m/s].
    g : float
        [m/s^2].
    omega : float, optional
        Turn rate [rad/s], non-zero.
    bank : float, optional
        Coordinated bank [rad], 0 < |bank| < pi/2: ``Omega = g tan(phi) / V`` (note 000 eq 26).
    radius : float, optional
        Turn radius [m], non-zero: ``Omega = V / R``.
    load_factor : float, optional
        Coordinated load factor, |n| > 1: ``n = 1 / cos(phi)``, so
        ``Omega = g sqrt(n^2 - 1) / V``; the sign gives the direction.

    Returns
    -------
    (omega [rad/s], name of the specification used)

    Raises
    ------
    InputError
        None or several given, or a value out of range; the problem's path is the keyword.
    """
    given = {
        k: v
        for k, v in zip(TURN_INPUTS, (omega, bank, radius, load_factor), strict=True)
        if v is not None
    }
    if len(given) != 1:
        got = ", ".join(given) if given else "none"
        raise InputError(
            Problem(
                f"give exactly one turn specification (expected one of {', '.join(TURN_INPUTS)}, "
                f"got {got})",
                "turn",
            )
        )
    ((name, value),) = given.items()
    value = float(value)
    if not math.isfinite(value):
        raise InputError(Problem(f"not finite (expected a finite value, got {value})", name))
    if name == "omega":
        if value == 0:
            raise InputError(
                Problem(
                    "zero turn rate is straight flight (expected Omega != 0; > 0 right, < 0 left)",
                    name,
                )
            )
        return value, name
    if name == "bank":
        if not 0 < abs(value) < math.pi / 2:
            raise InputError(
                Problem(
                    "bank out of range (expected 0 < |bank| < 90 deg; > 0 right, < 0 left, got "
                    f"{math.degrees(value):g} deg)",
                    name,
                )
            )
        return g * math.tan(value) / speed, name  # note 000 eq (26): tan(phi) = Omega V / g
    if name == "radius":
        if value == 0:
            raise InputError(
                Problem("zero radius (expected R != 0; > 0 right, < 0 left, got 0)", name)
            )
        return speed / value, name  # R = V / Omega
    if not abs(value) > 1:
        raise InputError(
            Problem(
                "load factor out of range (expected |n| > 1, the sign giving the direction; "
                f"|n| = 1 is straight flight, got {value:g})",
                name,
            )
        )
    # coordinated: n = 1 / cos(phi), tan(phi) = sqrt(n^2 - 1) = Omega V / g
    return math.copysign(g * math.sqrt(value**2 - 1.0) / speed, value), name


# ------------------------------------------------------------------------------------------------
# Simplified model (note 000 eqs 11-13), vectorised over Omega
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SimplifiedTurn:
    """The simplified model's solution of one case for an array of turn rates.

    Attributes
    ----------
    beta, phi, delta_a, delta_r : float or ndarray
        [rad]; NaN where there is no solution.
    solved : bool or ndarray
        False where the case has no solution: a sideslip of 90 deg or more, or (cases c, d) no
        root of the bank equation (21)/(24) with |phi| < 90 deg, or a derivative the case
        divides by is zero.
    reason : str
        Why a scalar case has no solution ("" when solved, or for arrays).
    """

    beta: float | np.ndarray
    phi: float | np.ndarray
    delta_a: float | np.ndarray
    delta_r: float | np.ndarray
    solved: bool | np.ndarray
    reason: str = ""


def _bank_with_sideslip(c: TurnCoefficients, omega: np.ndarray, beta: np.ndarray):
    """Solve note 000 eq (21)/(24) for phi, vectorised: returns (phi, solved).

    ``tan(phi) = (Omega V / g)(1 - Y_beta beta / (V Omega cos phi))`` is eq (11),
    ``f(phi) = Omega V cos(phi) - Y_beta beta - g sin(phi) = 0``, divided by ``g cos(phi)``; the
    latter form is regular at Omega = 0 and is the one solved. ``f = R cos(phi + psi) - Y_beta
    beta`` with ``R = hypot(Omega V, g)``, ``psi = atan2(g, Omega V)`` decreases strictly on
    ``-psi < phi < pi - psi``, so a root there exists if and only if ``|Y_beta beta| < R``. It
    is found by Newton's method from the coordinated bank (eq 17), safeguarded by bisection
    inside that bracket; it is accepted when |phi| < 90 deg.
    """
    om, b = np.broadcast_arrays(np.asarray(omega, dtype=float), np.asarray(beta, dtype=float))
    w = om * c.V
    rhs = c.Y_beta * b
    R = np.hypot(w, c.g)
    psi = np.arctan2(c.g, w)
    lo, hi = -psi, math.pi - psi  # f(lo) = R - rhs > 0 > f(hi) = -R - rhs when |rhs| < R
    exists = np.abs(rhs) < R

    def f(phi):
        return w * np.cos(phi) - c.g * np.sin(phi) - rhs  # note 000 eq (11)

    phi = np.arctan(w / c.g)  # start: the coordinated bank, eq (17)
    converged = np.zeros(phi.shape, dtype=bool)
    for _ in range(200):
        fx = f(phi)
        lo = np.where(fx > 0, phi, lo)
        hi = np.where(fx < 0, phi, hi)
        dfx = -w * np.sin(phi) - c.g * np.cos(phi)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = phi - fx / dfx
        inside = np.isfinite(newton) & (newton > lo) & (newton < hi)
        nxt = np.where(fx == 0, phi, np.where(inside, newton, 0.5 * (lo + hi)))
        converged = np.abs(nxt - phi) <= 1e-15 * np.maximum(1.0, np.abs(phi))
        phi = nxt
        if np.all(converged | ~exists):
            break
    ok = exists & converged & (np.abs(phi) < math.pi / 2)
    ok &= np.abs(f(phi)) <= 1e-12 * R
    phi = np.where(ok, phi, np.nan)
    if phi.ndim == 0:
        return float(phi), bool(ok)
    return phi, ok


_DIVISORS = {
    "a": ("Y_beta", "l_delta_a", "n_delta_r"),
    "b": ("l_delta_a", "n_delta_r"),
    "c": ("n_beta", "l_delta_a"),
    "d": ("l_beta", "n_delta_r"),
}
_NEEDED_CONTROLS = {"a": ("delta_a", "delta_r"), "b": ("delta_a", "delta_r"), "c": ("delta_a",)}
_NEEDED_CONTROLS["d"] = ("delta_r",)


def missing_coefficients(c: TurnCoefficients, case: TurnCase | str) -> tuple[str, ...]:
    """The derivatives a case of the simplified model divides by that are zero.

    E.g. an aircraft file without control derivatives (the fictitious Mach-2 aircraft of note
    001) has ``l_delta_a = n_delta_r = 0``: no case can be held, and each is flagged.
    """
    case = turn_case(case) if isinstance(case, str) else case
    return tuple(name for name in _DIVISORS[case.key] if getattr(c, name) == 0)


def simplified_turn(c: TurnCoefficients, omega, case: TurnCase | str) -> SimplifiedTurn:
    """One case of note 000's simplified model, vectorised over ``omega``.

    Parameters
    ----------
    c : TurnCoefficients
    omega : float or ndarray
        Turn rate [rad/s]; 0 gives straight flight (all zero).
    case : TurnCase or str
        ``"a"`` .. ``"d"`` or the case name.

    Returns
    -------
    SimplifiedTurn

    References
    ----------
    note 000 eqs (11)–(13) and the case formulas: (a) β/Ω = V/Y_β and the δr/Ω, δa/Ω below
    it (with docs/reference-cases.md, correction 11, the leading minus of δr/Ω); (b) eq (17) with
    correction 2
    (tan φ/Ω = +V/g); (c) eqs (20)–(22); (d) eqs (23)–(25).
    """
    case = turn_case(case) if isinstance(case, str) else case
    om = np.asarray(omega, dtype=float)
    zero = np.zeros_like(om)
    missing = missing_coefficients(c, case)
    if missing:
        nan = np.full(om.shape, np.nan)
        if om.ndim == 0:
            return SimplifiedTurn(
                math.nan, math.nan, math.nan, math.nan, False, _missing_reason(missing)
            )
        return SimplifiedTurn(nan, nan.copy(), nan.copy(), nan.copy(), np.zeros(om.shape, bool))
    banked = np.ones(om.shape, dtype=bool)
    if case.key == "a":
        beta = om * c.V / c.Y_beta  # note 000 (a): beta/Omega = V / Y_beta
        phi = zero
        delta_r = -(c.n_beta * beta + c.n_r * om) / c.n_delta_r  # (a) delta_r/Omega, correction 11
        delta_a = -(c.l_beta * beta + c.l_r * om) / c.l_delta_a  # (a) delta_a/Omega
    elif case.key == "b":
        beta = zero
        phi = coordinated_bank(om, c.V, c.g)  # eq (17): tan(phi)/Omega = V/g (correction 2)
        delta_r = -c.n_r * om / c.n_delta_r  # (b) delta_r/Omega = -n_r / n_delta_r
        delta_a = -c.l_r * om / c.l_delta_a  # (b) delta_a/Omega = -l_r / l_delta_a
    elif case.key == "c":
        beta = -c.n_r * om / c.n_beta  # eq (20): beta/Omega = -n_r / n_beta
        phi, banked = _bank_with_sideslip(c, om, beta)  # eq (21)
        delta_r = zero
        delta_a = -c.spiral * om / (c.n_beta * c.l_delta_a)  # eq (22)
    else:
        beta = -c.l_r * om / c.l_beta  # eq (23): beta/Omega = -l_r / l_beta
        phi, banked = _bank_with_sideslip(c, om, beta)  # eq (24)
        delta_a = zero
        delta_r = c.spiral * om / (c.l_beta * c.n_delta_r)  # eq (25)
    # a sideslip of 90 deg or more is no steady flight, in any case (the linear set says
    # nothing there): e.g. case (c) at a 89.9 deg bank asks beta = 133 deg
    sideslip_ok = np.abs(np.asarray(beta, dtype=float)) < math.pi / 2
    ok = np.asarray(sideslip_ok & np.asarray(banked, dtype=bool), dtype=bool)
    out = [np.where(ok, np.asarray(x, dtype=float), np.nan) for x in (beta, phi, delta_a, delta_r)]
    if om.ndim == 0:
        reason = "" if ok else _no_solution_reason(c, case, float(om), float(beta))
        return SimplifiedTurn(*(float(x) for x in out), bool(ok), reason)
    return SimplifiedTurn(*out, ok)


_MISSING_WHY = {
    "Y_beta": "no side force from sideslip: a wings-level turn gets its centripetal force from "
    "Y_β β alone, β/Ω = V/Y_β",
    "n_beta": "no weathercock stiffness: with δr = 0 the yaw balance n_β β + n_r Ω = 0 has no β, "
    "eq 20",
    "l_beta": "no dihedral effect: with δa = 0 the roll balance l_β β + l_r Ω = 0 has no β, eq 23",
    "l_delta_a": "no aileron: the case needs it to balance the rolling moment",
    "n_delta_r": "no rudder: the case needs it to balance the yawing moment",
}


def _missing_reason(missing: tuple[str, ...]) -> str:
    """E.g. ``Y_beta = 0 (no side force from sideslip: ...): the case cannot be held``."""
    parts = [f"{m} = 0 ({_MISSING_WHY[m]})" for m in missing]
    return "; ".join(parts) + ": the case cannot be held"


def _no_solution_reason(c: TurnCoefficients, case: TurnCase, omega: float, beta: float) -> str:
    if not math.isfinite(beta) or abs(beta) >= math.pi / 2:
        if case.key == "a":
            return f"sideslip |β| = |ΩV/Y_β| ≥ 90° (β/Ω = {c.V / c.Y_beta:.4g} s)"
        formula = "-n_r Ω/n_β" if case.key == "c" else "-l_r Ω/l_β"
        size = f"{abs(math.degrees(beta)):.4g}°" if math.isfinite(beta) else "beyond 90°"
        return f"sideslip |β| = |{formula}| = {size} ≥ 90°"
    return (
        "the side-force equation (11) has no bank with |φ| < 90° "
        f"(|Y_β β| ≥ hypot(ΩV, g) at β = {math.degrees(beta):.3g}°)"
    )


def simplified_residuals(c: TurnCoefficients, omega, beta, phi, delta_a, delta_r) -> tuple:
    """Residuals of note 000 eqs (11), (12), (13) [m/s^2, 1/s^2, 1/s^2] (zero at a solution)."""
    return (
        omega * c.V * np.cos(phi) - c.Y_beta * beta - c.g * np.sin(phi),  # eq (11)
        c.l_beta * beta + c.l_r * omega + c.l_delta_a * delta_a,  # eq (12)
        c.n_beta * beta + c.n_r * omega + c.n_delta_r * delta_r,  # eq (13)
    )


def simplified_load_factors(omega, speed, g, phi, *, Y_beta=None, beta=None) -> tuple:
    """Load factors of the simplified model (theta = alpha = 0): ``(n, n_y)`` [-].

    ``n = cos(phi) + (Omega V / g) sin(phi)`` (the weight and the centripetal acceleration
    ``Omega V`` resolved on the body z axis; 1/cos(phi) in the coordinated turn) and
    ``n_y = (Omega V cos(phi) - g sin(phi)) / g`` (= Y_beta beta / g by eq 11).

    Parameters
    ----------
    omega : float or ndarray
        Turn rate [rad/s].
    speed : float
        True airspeed [m/s].
    g : float
        [m/s^2].
    phi : float or ndarray
        Bank [rad].
    Y_beta, beta : float or ndarray, optional
        Side-force derivative [m/s^2] and sideslip [rad]; when given, ``n_y = Y_beta beta / g``
        (exactly 0 at beta = 0, free of round-off).

    References
    ----------
    note 000 eq (11), eq (26).
    """
    w = np.asarray(omega) * speed
    n = np.cos(phi) + w * np.sin(phi) / g
    if Y_beta is not None and beta is not None:
        n_y = Y_beta * np.asarray(beta) / g  # eq (11): Omega V cos(phi) - g sin(phi) = Y_beta beta
    else:
        n_y = (w * np.cos(phi) - g * np.sin(phi)) / g
    return n, n_y


# ------------------------------------------------------------------------------------------------
# Full model (note 000 eqs 5-7 with every term kept)
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class FullTurnData:
    """What the full model needs: dimensional derivatives, inertias, lift data.

    Attributes
    ----------
    V, g, qbar : [m/s], [m/s^2], [Pa]
    Y_beta, Y_delta_a, Y_delta_r : side force per unit mass [m/s^2 per rad]
    L_beta, L_delta_a, L_delta_r, N_beta, N_delta_a, N_delta_r : [N*m per rad]
    L_p, L_r, N_p, N_r : aerodynamic rate derivatives L'_p ... [N*m*s per rad]
    Ix, Iy, Iz, Ixz : body-axis inertias [kg*m^2]
    m, S : mass [kg] and reference area [m^2] of the lift coefficients
    lift : LiftModel or None
    alpha_stated : float or None
        A stated angle of attack [rad], held when there is no lift model.
    """

    V: float
    g: float
    qbar: float
    Y_beta: float
    Y_delta_a: float
    Y_delta_r: float
    L_beta: float
    L_delta_a: float
    L_delta_r: float
    N_beta: float
    N_delta_a: float
    N_delta_r: float
    L_p: float
    L_r: float
    N_p: float
    N_r: float
    Ix: float
    Iy: float
    Iz: float
    Ixz: float
    m: float
    S: float
    lift: LiftModel | None
    alpha_stated: float | None = None


def full_turn_data(aircraft: Aircraft, d: LateralDerivatives, spec: ConditionSpec) -> FullTurnData:
    """Collect the full model's inputs from an aircraft and its derivatives at the condition."""
    return FullTurnData(
        V=float(d.V),
        g=float(d.g),
        qbar=float(d.qbar),
        Y_beta=float(d.Y_beta),
        Y_delta_a=float(d.Y_delta_a),
        Y_delta_r=float(d.Y_delta_r),
        L_beta=float(d.L_beta),
        L_delta_a=float(d.L_delta_a),
        L_delta_r=float(d.L_delta_r),
        N_beta=float(d.N_beta),
        N_delta_a=float(d.N_delta_a),
        N_delta_r=float(d.N_delta_r),
        L_p=float(d.Lp_aero),
        L_r=float(d.Lr_aero),
        N_p=float(d.Np_aero),
        N_r=float(d.Nr_aero),
        Ix=aircraft.mass.Ix,
        Iy=aircraft.mass.Iy,
        Iz=aircraft.mass.Iz,
        Ixz=aircraft.mass.Ixz,
        m=aircraft.mass.m,
        S=aircraft.geometry.S,
        lift=aircraft.lift,
        alpha_stated=spec.alpha,
    )


def body_rates(omega, theta, phi) -> tuple:
    """Body rates of a turn at rate Omega about the vertical [rad/s] (note 000 eqs 2–4)."""
    p = -omega * np.sin(theta)  # eq (2)
    q = omega * np.cos(theta) * np.sin(phi)  # eq (3)
    r = omega * np.cos(theta) * np.cos(phi)  # eq (4)
    return p, q, r


def full_residuals(data: FullTurnData, omega, beta, phi, delta_a, delta_r, theta, alpha) -> tuple:
    """Scaled residuals of the full steady-turn equations (zero at a solution).

    Returns ``(side force [-], rolling [-], yawing [-], flight path [-])``:

    * note 000 eq (5) divided by m g:
      ``Omega V cos(beta) (cos(theta) cos(phi) cos(alpha) + sin(theta) sin(alpha))
      = Y_beta beta + Y_delta_r delta_r + Y_delta_a delta_a + g cos(theta) sin(phi)``
      (the left side is ``r u - p w``);
    * eqs (6), (7) with I_xz (Euler's equations with p' = q' = r' = 0), divided by I_x and
      I_z times 1 s^-2: ``L = (I_z - I_y) q r - I_xz p q``, ``N = (I_y - I_x) p q + I_xz q r``,
      ``L = L_beta beta + L'_p p + L'_r r + L_delta_a delta_a + L_delta_r delta_r`` and
      likewise N;
    * gamma = 0: the velocity has no vertical component,
      ``-sin(theta) cos(alpha) cos(beta) + cos(theta) sin(phi) sin(beta)
      + cos(theta) cos(phi) sin(alpha) cos(beta) = 0``.

    References
    ----------
    note 000 eqs (2)–(7); the I_xz terms as in note 001 §7 (``I_x p' - I_xz r' = L``).
    """
    d = data
    V = d.V
    p, q, r = body_rates(omega, theta, phi)
    u = V * np.cos(alpha) * np.cos(beta)
    w = V * np.sin(alpha) * np.cos(beta)
    side = (
        r * u
        - p * w  # note 000 eq (5), left side / m
        - (d.Y_beta * beta + d.Y_delta_a * delta_a + d.Y_delta_r * delta_r)
        - d.g * np.cos(theta) * np.sin(phi)
    ) / d.g
    L = d.L_beta * beta + d.L_p * p + d.L_r * r + d.L_delta_a * delta_a + d.L_delta_r * delta_r
    N = d.N_beta * beta + d.N_p * p + d.N_r * r + d.N_delta_a * delta_a + d.N_delta_r * delta_r
    roll = (L - ((d.Iz - d.Iy) * q * r - d.Ixz * p * q)) / d.Ix  # eq (6) with I_xz
    yaw = (N - ((d.Iy - d.Ix) * p * q + d.Ixz * q * r)) / d.Iz  # eq (7) with I_xz
    path = (
        -np.sin(theta) * np.cos(alpha) * np.cos(beta)
        + np.cos(theta) * np.sin(phi) * np.sin(beta)
        + np.cos(theta) * np.cos(phi) * np.sin(alpha) * np.cos(beta)
    )  # gamma = 0
    return side, roll, yaw, path


def full_load_factors(data: FullTurnData, omega, beta, phi, theta, alpha) -> tuple:
    """Load factors of the full model: ``(n, n_y)`` [-].

    The specific force ``f = omega x V - g`` in body axes (steady: V' = 0); ``n`` is its
    component along minus the stability z axis (lift and thrust normal to the velocity over the
    weight, what :func:`flightmech.condition.trim` balances), ``n_y`` its body y component.
    """
    V = data.V
    p, q, r = body_rates(omega, theta, phi)
    u = V * np.cos(alpha) * np.cos(beta)
    v = V * np.sin(beta)
    w = V * np.sin(alpha) * np.cos(beta)
    g = data.g
    fx = q * w - r * v + g * np.sin(theta)
    fy = r * u - p * w - g * np.cos(theta) * np.sin(phi)
    fz = p * v - q * u - g * np.cos(theta) * np.cos(phi)
    n = (fx * np.sin(alpha) - fz * np.cos(alpha)) / g
    return n, fy / g


def _trim_alpha(data: FullTurnData, n: float) -> float:
    if data.lift is None:
        if data.alpha_stated is None:
            raise InputError(
                Problem(
                    "the full turn model needs the aircraft's lift data (expected a lift section "
                    "or a stated condition.alpha, got neither)",
                    "lift",
                )
            )
        return float(data.alpha_stated)
    tr = trim(
        data.lift, mass=data.m, area=data.S, dynamic_pressure=data.qbar, load_factor=n, g=data.g
    )
    return float(tr.alpha)


@dataclass(frozen=True)
class FullTurnState:
    """The full model's solution of one case (see :func:`full_turn`).

    Attributes
    ----------
    values : dict
        beta, phi, delta_a, delta_r [rad] (NaN when not solved).
    theta, alpha : float
        [rad].
    load_factor, lateral_load_factor : float
        n and n_y [-].
    iterations : int
        Lift/lateral iterations.
    solved : bool
    reason : str
        Why not solved; empty when solved.
    """

    values: dict
    theta: float
    alpha: float
    load_factor: float
    lateral_load_factor: float
    iterations: int
    solved: bool
    reason: str


def _nan_raw(reason: str) -> FullTurnState:
    nan = float("nan")
    return FullTurnState(dict.fromkeys(_VARIABLES, nan), nan, nan, nan, nan, 0, False, reason)


def full_turn(
    data: FullTurnData,
    omega: float,
    case: TurnCase | str,
    *,
    guess: dict | None = None,
    max_iterations: int = 100,
) -> FullTurnState:
    """Solve one case of the full model at one turn rate.

    The lateral equations and gamma = 0 (4 equations; unknowns: the three free variables of
    (beta, phi, delta_a, delta_r) and theta) are solved with :func:`scipy.optimize.root` at a
    fixed alpha; alpha is then re-trimmed at the resulting load factor, until it changes by less
    than 1e-13 rad.

    Parameters
    ----------
    data : FullTurnData
    omega : float
        [rad/s].
    case : TurnCase or str
    guess : dict, optional
        Starting values [rad] of beta, phi, delta_a, delta_r (e.g. the simplified solution).

    Returns
    -------
    FullTurnState
        Internal record; :func:`steady_turn` turns it into a :class:`TurnSolution`.
    """
    from scipy.optimize import root

    case = turn_case(case) if isinstance(case, str) else case
    for ctl in _NEEDED_CONTROLS[case.key]:
        if getattr(data, f"L_{ctl}") == 0 and getattr(data, f"N_{ctl}") == 0:
            word = "aileron" if ctl == "delta_a" else "rudder"
            return _nan_raw(
                f"the aircraft has no {word} effectiveness (L_{ctl} = N_{ctl} = 0) and the case "
                f"needs the {word}"
            )
    free = [v for v in _VARIABLES if v != case.fixed]
    start = {v: 0.0 for v in _VARIABLES}
    if guess:
        start.update({k: float(v) for k, v in guess.items() if k in start and math.isfinite(v)})
    start[case.fixed] = 0.0
    if not (guess and math.isfinite(guess.get("phi", math.nan))):
        start["phi"] = (
            0.0 if case.fixed == "phi" else float(coordinated_bank(omega, data.V, data.g))
        )
    try:
        alpha = _trim_alpha(data, 1.0)
    except TrimError as exc:
        return _nan_raw(str(exc))  # "no longitudinal trim at n = ...: why"
    x = np.array([start[v] for v in free] + [alpha])  # theta starts at alpha (level, wings level)
    values = dict(start)

    def unpack(xv):
        vals = dict(values)
        vals.update(zip(free, xv[:3], strict=True))
        vals[case.fixed] = 0.0
        return vals

    it = 0
    for it in range(1, max_iterations + 1):  # noqa: B007 (it is reported)
        a = alpha

        def fun(xv, a=a):
            vals = unpack(xv)
            return np.array(
                full_residuals(
                    data,
                    omega,
                    vals["beta"],
                    vals["phi"],
                    vals["delta_a"],
                    vals["delta_r"],
                    xv[3],
                    a,
                )
            )

        sol = root(fun, x, method="hybr", options={"xtol": 1e-14})
        res = np.max(np.abs(fun(sol.x)))
        if not np.all(np.isfinite(sol.x)) or not res <= FULL_TOLERANCE:
            msg = " ".join(str(sol.message).split()).rstrip(".")
            if "xtol" in msg or "not making good progress" in msg:
                msg = "it made no further progress"
            where = f"largest residual {res:.1e}" if math.isfinite(res) else "no finite residual"
            return _nan_raw(f"no solution of the full equations (solver: {msg}; {where})")
        x = sol.x
        vals = unpack(x)
        theta = float(x[3])
        n, ny = full_load_factors(data, omega, vals["beta"], vals["phi"], theta, alpha)
        try:
            alpha_new = _trim_alpha(data, float(n))
        except TrimError as exc:
            return _nan_raw(str(exc))
        done = abs(alpha_new - alpha) < 1e-13
        alpha = alpha_new
        if done:
            break
    else:
        return _nan_raw("alpha did not converge between the lateral and the lift equations")
    # final consistency at the converged alpha
    vals = unpack(x)
    n, ny = full_load_factors(data, omega, vals["beta"], vals["phi"], theta, alpha)
    for name in ("beta", "phi"):
        if not abs(vals[name]) < math.pi / 2:
            return _nan_raw(f"no solution with |{name}| < 90 deg")
    if not abs(theta) < math.pi / 2:
        return _nan_raw("no solution with |theta| < 90 deg")
    return FullTurnState(vals, theta, alpha, float(n), float(ny), it, True, "")


# ------------------------------------------------------------------------------------------------
# Results
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TurnSolution:
    """One case of one model at one turn rate.

    Attributes
    ----------
    case : TurnCase
    model : str
        ``"simplified"`` or ``"full"``.
    omega : float
        Turn rate [rad/s].
    beta, phi, delta_a, delta_r : float
        Sideslip, bank, aileron, rudder [rad] (NaN when not solved).
    theta, alpha : float or None
        Pitch attitude and angle of attack [rad] of the full model; None for the simplified
        one (which takes cos theta = cos alpha = 1).
    p, q, r : float
        Body rates [rad/s] (simplified: 0, 0, Omega as the note's simplification).
    load_factor : float
        n, lift over weight [-].
    lateral_load_factor : float
        n_y, body side force over weight [-].
    radius : float
        Turn radius V / |Omega| [m].
    phi_coordinated : float
        Bank of the coordinated formula tan(phi) = Omega V / g [rad], for comparison.
    solved : bool
        False when the case has no solution (``reason`` says why).
    reason : str
        Why the case has no solution; empty when solved.
    exceeded : tuple of str
        The controls (``delta_a``, ``delta_r``) deflected beyond the aircraft's limits, or by
        90 deg or more when the aircraft gives none (:data:`PHYSICAL_TRAVEL`).
    limits : ControlLimits
        The limits checked [rad].
    iterations : int
        Lift/lateral iterations of the full model (0 for the simplified one).
    """

    case: TurnCase
    model: str
    omega: float
    beta: float
    phi: float
    delta_a: float
    delta_r: float
    theta: float | None
    alpha: float | None
    p: float
    q: float
    r: float
    load_factor: float
    lateral_load_factor: float
    radius: float
    phi_coordinated: float
    solved: bool
    reason: str = ""
    exceeded: tuple[str, ...] = ()
    limits: ControlLimits = ControlLimits()
    iterations: int = 0

    def _per_omega(self, x: float) -> float:
        return x / self.omega if self.omega != 0 else float("nan")

    @property
    def beta_per_omega(self) -> float:
        """beta / Omega [s] (note 000 prints it for each case)."""
        return self._per_omega(self.beta)

    @property
    def delta_a_per_omega(self) -> float:
        """delta_a / Omega [s]."""
        return self._per_omega(self.delta_a)

    @property
    def delta_r_per_omega(self) -> float:
        """delta_r / Omega [s]."""
        return self._per_omega(self.delta_r)

    @property
    def tan_phi_per_omega(self) -> float:
        """tan(phi) / Omega [s] (V/g in the coordinated simplified case, eq 17)."""
        return self._per_omega(math.tan(self.phi))

    @property
    def flagged(self) -> bool:
        """True when the case has no solution or exceeds a control limit."""
        return not self.solved or bool(self.exceeded)

    @property
    def status(self) -> str:
        """``ok``, or the reason the case is flagged."""
        if not self.solved:
            return f"no solution: {self.reason}"
        if not self.exceeded:
            return "ok"
        parts = []
        beyond = False
        for name in self.exceeded:
            sym = "δa" if name == "delta_a" else "δr"
            lim = getattr(self.limits, name)
            value = math.degrees(abs(getattr(self, name)))
            if lim is None:
                parts.append(f"|{sym}| {value:.2f}° ≥ 90° (no limit given)")
            else:
                parts.append(f"|{sym}| {value:.2f}° exceeds the limit {math.degrees(lim):.4g}°")
            beyond |= abs(getattr(self, name)) >= PHYSICAL_TRAVEL
        text = "; ".join(parts)
        if beyond:
            text += " (beyond 90°: no physical solution, the linear model is meaningless there)"
        return text


def _exceeded(delta_a: float, delta_r: float, limits: ControlLimits) -> tuple[str, ...]:
    out = []
    for name, value in (("delta_a", delta_a), ("delta_r", delta_r)):
        lim = getattr(limits, name)
        lim = PHYSICAL_TRAVEL if lim is None else lim
        if math.isfinite(value) and (abs(value) > lim or abs(value) >= PHYSICAL_TRAVEL):
            out.append(name)
    return tuple(out)


@dataclass(frozen=True)
class TurnResult:
    """The four cases of a steady turn, for one or both models.

    Attributes
    ----------
    aircraft : str
        Aircraft name.
    omega : float
        Turn rate [rad/s] (> 0 right).
    given : str
        The specification used: ``omega``, ``bank``, ``radius`` or ``load_factor``.
    given_value : float
        Its value [rad/s, rad, m or -].
    speed : float
        True airspeed [m/s].
    g : float
        [m/s^2].
    radius : float
        V / |Omega| [m].
    phi_coordinated : float
        atan(Omega V / g) [rad].
    load_factor_coordinated : float
        1 / cos(phi_coordinated) [-].
    coefficients : TurnCoefficients
        The simplified model's derivatives (note 000 §5).
    spiral : float
        n_beta l_r - n_r l_beta [1/s^3] (note 000; < 0 stable).
    condition : FlightCondition
        The reference flight condition (n = 1) the derivatives were evaluated at.
    limits : ControlLimits
    models : tuple of str
    solutions : tuple of TurnSolution
        Case by case, each model in :data:`MODELS` order.
    """

    aircraft: str
    omega: float
    given: str
    given_value: float
    speed: float
    g: float
    radius: float
    phi_coordinated: float
    load_factor_coordinated: float
    coefficients: TurnCoefficients
    spiral: float
    condition: FlightCondition
    limits: ControlLimits
    models: tuple[str, ...]
    solutions: tuple[TurnSolution, ...]

    @property
    def direction(self) -> str:
        """``"right"`` or ``"left"``."""
        return "right" if self.omega > 0 else "left"

    @property
    def spiral_stable(self) -> bool:
        """note 000: n_beta l_r - n_r l_beta < 0 is the stable case."""
        return self.spiral < 0

    def solution(self, case: str, model: str | None = None) -> TurnSolution:
        """The solution of ``case`` (letter or name) for ``model`` (default: the first)."""
        key = turn_case(case).key
        model = model or self.models[0]
        for s in self.solutions:
            if s.case.key == key and s.model == model:
                return s
        raise KeyError((case, model))

    @property
    def flagged(self) -> tuple[TurnSolution, ...]:
        """The solutions without a solution or beyond a control limit."""
        return tuple(s for s in self.solutions if s.flagged)


def _models(model: str) -> tuple[str, ...]:
    if model == "both":
        return MODELS
    if model in MODELS:
        return (model,)
    raise InputError(
        Problem(f"unknown model (expected simplified, full or both, got {model!r})", "model")
    )


def steady_turn(
    aircraft: Aircraft,
    spec: ConditionSpec | None = None,
    *,
    omega: float | None = None,
    bank: float | None = None,
    radius: float | None = None,
    load_factor: float | None = None,
    model: str = "both",
) -> TurnResult:
    """The four control cases of note 000's steady horizontal turn.

    Parameters
    ----------
    aircraft : Aircraft
    spec : ConditionSpec, optional
        Flight condition (altitude, speed ...); defaults to the aircraft's. Its load factor and
        alpha are not used: the derivatives are evaluated in level flight (n = 1, no pull-up
        q_e terms) and the full model trims alpha at the turn's own load factor.
    omega, bank, radius, load_factor : float, optional
        Exactly one: turn rate [rad/s], coordinated bank [rad], radius [m] or coordinated load
        factor [-]; negative for a left turn (see :func:`turn_rate`).
    model : str
        ``"simplified"``, ``"full"`` or ``"both"``.

    Returns
    -------
    TurnResult
        Cases without a solution or beyond a control limit are flagged in their
        :class:`TurnSolution`, not raised.

    Raises
    ------
    InputError
        Bad turn specification or model name, or a condition that cannot be resolved.

    References
    ----------
    note 000 §5, eqs (2)–(26); docs/model.md §4 and R1.
    """
    models = _models(model)
    spec = aircraft.condition if spec is None else spec
    if "full" in models and aircraft.lift is None and spec.alpha is None:
        raise InputError(
            Problem(
                "the full turn model needs the aircraft's lift data (expected a lift section "
                "or a stated condition.alpha, got neither; the simplified model does not)",
                "lift",
            )
        )
    level = replace(spec, load_factor=1.0)
    if aircraft.lift is not None:
        level = replace(level, alpha=None, theta=None)
    elif level.alpha is None:
        # the simplified model takes cos(alpha) = cos(theta) = 1; the body-axis derivatives do
        # not depend on alpha, so alpha = 0 only labels the reference condition
        level = replace(level, alpha=0.0, theta=0.0)
    d, cond = lateral_derivatives(aircraft, level)
    c = turn_coefficients(d)
    V, g = float(d.V), float(d.g)
    om, given = turn_rate(V, g, omega=omega, bank=bank, radius=radius, load_factor=load_factor)
    given_value = {"omega": omega, "bank": bank, "radius": radius, "load_factor": load_factor}[
        given
    ]
    R = V / abs(om)  # horizontal turn: R = V / Omega
    phi_c = float(coordinated_bank(om, V, g))
    limits = aircraft.limits
    data = full_turn_data(aircraft, d, spec) if "full" in models else None
    sols: list[TurnSolution] = []
    for case in CASES:
        s = simplified_turn(c, om, case)
        guess = {"beta": s.beta, "phi": s.phi, "delta_a": s.delta_a, "delta_r": s.delta_r}
        for m in models:
            if m == "simplified":
                if s.solved:
                    n, ny = simplified_load_factors(om, V, g, s.phi, Y_beta=c.Y_beta, beta=s.beta)
                else:
                    n = ny = float("nan")
                reason = s.reason
                sols.append(
                    TurnSolution(
                        case=case,
                        model=m,
                        omega=om,
                        beta=s.beta,
                        phi=s.phi,
                        delta_a=s.delta_a,
                        delta_r=s.delta_r,
                        theta=None,
                        alpha=None,
                        p=0.0 if s.solved else math.nan,
                        q=0.0 if s.solved else math.nan,
                        r=om if s.solved else math.nan,
                        load_factor=float(n),
                        lateral_load_factor=float(ny),
                        radius=R,
                        phi_coordinated=phi_c,
                        solved=bool(s.solved),
                        reason=reason,
                        exceeded=_exceeded(s.delta_a, s.delta_r, limits),
                        limits=limits,
                    )
                )
            else:
                raw = full_turn(data, om, case, guess=guess if s.solved else None)
                v = raw.values
                if raw.solved:
                    p, q, r = (float(x) for x in body_rates(om, raw.theta, v["phi"]))
                else:
                    p = q = r = float("nan")
                sols.append(
                    TurnSolution(
                        case=case,
                        model=m,
                        omega=om,
                        beta=float(v["beta"]),
                        phi=float(v["phi"]),
                        delta_a=float(v["delta_a"]),
                        delta_r=float(v["delta_r"]),
                        theta=raw.theta,
                        alpha=raw.alpha,
                        p=p,
                        q=q,
                        r=r,
                        load_factor=raw.load_factor,
                        lateral_load_factor=raw.lateral_load_factor,
                        radius=R,
                        phi_coordinated=phi_c,
                        solved=raw.solved,
                        reason=raw.reason,
                        exceeded=_exceeded(v["delta_a"], v["delta_r"], limits),
                        limits=limits,
                        iterations=raw.iterations,
                    )
                )
    return TurnResult(
        aircraft=aircraft.name,
        omega=om,
        given=given,
        given_value=float(given_value),
        speed=V,
        g=g,
        radius=R,
        phi_coordinated=phi_c,
        load_factor_coordinated=1.0 / math.cos(phi_c),  # n = 1 / cos(phi)
        coefficients=c,
        spiral=float(c.spiral),
        condition=cond,
        limits=limits,
        models=models,
        solutions=tuple(sols),
    )


# ------------------------------------------------------------------------------------------------
# Plain-language readings (note 000's explanations of the signs)
# ------------------------------------------------------------------------------------------------

_ZERO = 1e-12


def _side(x: float) -> str:
    return "right" if x > 0 else "left"


def reading(sol: TurnSolution) -> str:
    """What the signs of a solution mean, in the note's words.

    β > 0: relative wind from the right; φ > 0: right wing down; δa > 0: stick to the LEFT;
    δr > 0: LEFT pedal (note 000, cases a–d). "Into the turn" means stick or pedal on the side
    the aircraft turns to.
    """
    if not sol.solved:
        return "no steady turn in this configuration"
    turn = _side(sol.omega)
    parts = []
    b = sol.beta
    if abs(b) < _ZERO:
        parts.append("no sideslip")
    else:
        parts.append(f"relative wind from the {_side(b)} (β {math.degrees(b):+.3g}°)")
    f = sol.phi
    if abs(f) < _ZERO:
        parts.append("wings level")
    else:
        more = abs(f) - abs(sol.phi_coordinated)
        cmp = ""
        if sol.case.key != "b" or sol.model == "full":
            if abs(math.degrees(more)) >= 0.005:
                cmp = (
                    f", {abs(math.degrees(more)):.2f}° {'more' if more > 0 else 'less'} than "
                    "the coordinated bank"
                )
            else:
                cmp = ", the coordinated bank"
        parts.append(f"{_side(f)} wing down {abs(math.degrees(f)):.2f}°{cmp}")
    for name, word in (("delta_a", "stick"), ("delta_r", "pedal")):
        x = getattr(sol, name)
        if abs(x) < _ZERO:
            parts.append("stick centred" if word == "stick" else "pedals neutral")
            continue
        side = "left" if x > 0 else "right"  # delta_a > 0 stick left, delta_r > 0 left pedal
        sense = "into the turn" if side == turn else "against the turn"
        what = f"stick to the {side.upper()}" if word == "stick" else f"{side} pedal"
        parts.append(f"{what} {abs(math.degrees(x)):.3g}° ({sense})")
    return "; ".join(parts)


def spiral_remark(result: TurnResult) -> str:
    """Note 000's remark on n_beta l_r - n_r l_beta and the single-control turns (c), (d)."""
    Q = result.spiral
    turn = result.direction
    other = "left" if turn == "right" else "right"
    if Q < 0:
        sense = (
            f"held with the single control INTO the turn (for this {turn} turn: (c) stick to the "
            f"{turn}, (d) {turn} pedal)"
        )
        verdict = "< 0: the stable case"
    elif Q > 0:
        sense = (
            f"held with the single control AGAINST the turn (for this {turn} turn: (c) stick to "
            f"the {other}, (d) {other} pedal): the turn tends to tighten and the pilot must "
            "oppose it"
        )
        verdict = "> 0: the unstable case"
    else:
        sense = "held with the single control centred"
        verdict = "= 0: neutral"
    return (
        f"Spiral: n_β l_r − n_r l_β = {Q:.4g} 1/s³ {verdict} (note 000); the single-control "
        f"turns (c) and (d) are {sense}. This is the approximate criterion; the exact one is "
        "A4 > 0 of the lateral characteristic polynomial (note 001, docs/model.md §3)."
    )
