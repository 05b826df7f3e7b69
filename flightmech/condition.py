"""Flight condition: atmosphere, speed, load factor and longitudinal trim.

All functions broadcast over numpy arrays (for sweeps); scalars in give floats out.

References
----------
note 001 §7 "Influência da velocidade de arfagem q_e": q_e = g (n - 1) / V at the lowest point of
the pull-up, theta_e = alpha_e (gamma = 0). note 001, fictitious aircraft: trim
L + F sin(alpha + alpha_F) = n m g, F cos(alpha + alpha_F) = D (docs/reference-cases.md, case R8).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .atmosphere import isa
from .errors import InputError, Problem, TrimError
from .model import Aircraft, ConditionSpec, LiftModel

MACH_SPEED_TOLERANCE = 0.005
"""Relative tolerance when both Mach and speed are given [-]."""


@dataclass(frozen=True)
class Trim:
    """Result of the longitudinal trim.

    Attributes
    ----------
    alpha : float or ndarray
        Angle of attack [rad].
    thrust : float or ndarray or None
        Thrust [N]; None when the model has no drag data and none was stated.
    CL : float or ndarray
        Lift coefficient [-] (referred to the file's S, or to 1 m^2 for a unit reference).
    CD : float or ndarray or None
        Drag coefficient [-], when a drag polar is given.
    solved : bool
        True when alpha came from the trim equations, False when it was stated.
    """

    alpha: float | np.ndarray
    thrust: float | np.ndarray | None
    CL: float | np.ndarray | None
    CD: float | np.ndarray | None
    solved: bool


@dataclass(frozen=True)
class FlightCondition:
    """A resolved flight condition, SI units (fields may be arrays in a sweep).

    Attributes
    ----------
    altitude : float or None
        Geopotential altitude [m] (None when density and speed were stated without it).
    density : float
        Air density [kg/m^3].
    speed : float
        True airspeed V [m/s].
    speed_of_sound : float or None
        [m/s].
    mach : float or None
        [-].
    dynamic_pressure : float
        1/2 rho V^2 [Pa].
    alpha, theta : float
        Angle of attack and pitch angle at the reference point [rad].
    load_factor : float
        n [-].
    pitch_rate : float
        Body pitch rate q_e = g (n - 1) / V [rad/s].
    g : float
        [m/s^2].
    trim : Trim
        How alpha (and thrust) were obtained.
    """

    altitude: float | np.ndarray | None
    density: float | np.ndarray
    speed: float | np.ndarray
    speed_of_sound: float | np.ndarray | None
    mach: float | np.ndarray | None
    dynamic_pressure: float | np.ndarray
    alpha: float | np.ndarray
    theta: float | np.ndarray
    load_factor: float | np.ndarray
    pitch_rate: float | np.ndarray
    g: float
    trim: Trim


def _scalar(x):
    """Return a Python float for 0-d input, the array otherwise."""
    a = np.asarray(x, dtype=float)
    return float(a) if a.ndim == 0 else a


def air_data(spec: ConditionSpec) -> tuple:
    """Density, speed, speed of sound and Mach of a condition.

    Returns
    -------
    (density [kg/m^3], speed [m/s], speed_of_sound [m/s] or None, mach or None)

    Raises
    ------
    InputError
        When the condition does not determine density and speed, when Mach and speed disagree,
        or when the altitude is outside the atmosphere model.
    """
    problems: list[Problem] = []
    atm = None
    if spec.altitude is not None:
        atm = isa(spec.altitude)
    density = spec.density if spec.density is not None else (atm.density if atm else None)
    a = spec.speed_of_sound
    if a is None and atm is not None:
        a = atm.speed_of_sound
    if density is None:
        problems.append(
            Problem(
                "missing (expected an altitude or an explicit density, got neither)",
                "condition.altitude",
            )
        )
    speed = spec.speed
    if spec.mach is not None:
        if a is None:
            problems.append(
                Problem(
                    "Mach needs a speed of sound (expected an altitude or speed_of_sound, "
                    "got neither)",
                    "condition.mach",
                )
            )
        else:
            from_mach = np.asarray(spec.mach) * a
            if speed is not None:
                rel = np.abs(np.asarray(speed) - from_mach) / from_mach
                if np.any(rel > MACH_SPEED_TOLERANCE):
                    problems.append(
                        Problem(
                            f"Mach and speed disagree (expected speed = Mach * a = "
                            f"{float(np.max(from_mach)):.2f} m/s within "
                            f"{MACH_SPEED_TOLERANCE:.1%}, or only one of them, got "
                            f"{float(np.max(speed)):.2f} m/s)",
                            "condition.speed",
                        )
                    )
            else:
                speed = from_mach
    if speed is None and spec.mach is None:
        problems.append(Problem("missing (expected mach or speed, got neither)", "condition.mach"))
    if problems:
        raise InputError(problems)
    if not np.all(np.isfinite(speed)) or not np.all(
        np.isfinite(0.5 * np.asarray(density) * np.asarray(speed) ** 2)
    ):
        raise InputError(
            Problem(
                f"speed too large (expected a finite dynamic pressure, got V = "
                f"{float(np.max(speed)):g} m/s)",
                "condition.speed",
            )
        )
    if np.any(np.asarray(speed) <= 0):
        raise InputError(
            Problem(
                f"speed must be positive (expected V > 0, got {float(np.min(speed)):g} m/s)",
                "condition.speed",
            )
        )
    if np.any(np.asarray(density) <= 0):
        raise InputError(
            Problem(
                f"density must be positive (expected rho > 0, got {float(np.min(density)):g})",
                "condition.density",
            )
        )
    mach = None
    if a is not None:
        mach = np.asarray(speed) / a
    return (
        _scalar(density),
        _scalar(speed),
        (None if a is None else _scalar(a)),
        (None if mach is None else _scalar(mach)),
    )


def trim(
    lift: LiftModel,
    *,
    mass: float,
    area: float,
    dynamic_pressure,
    load_factor,
    g: float,
    tolerance: float = 1e-13,
    max_iterations: int = 60,
) -> Trim:
    """Angle of attack and thrust at load factor n, lowest point of the manoeuvre (gamma = 0).

    Solves ``L + F sin(alpha + alpha_F) = n m g`` and ``F cos(alpha + alpha_F) = D`` with
    ``L = q S CL``, ``D = q S CD`` (note 001, fictitious aircraft). Eliminating F gives one
    equation in alpha, ``q S [CL + CD tan(alpha + alpha_F)] = n m g``, solved by Newton's method
    from the no-drag alpha, vectorised over arrays. Without drag data
    ``alpha = (n m g / (q S) - CL0) / CL_alpha``.

    Singular cases are trim errors, never floating-point warnings or a wrong trim: a dynamic
    pressure too low to carry ``n m g`` (speed near zero), a load factor the lift curve reaches
    only beyond 90 deg, a Newton iteration that diverges or stops on a root outside the principal
    branch of ``tan(alpha + alpha_F)`` (|alpha + alpha_F| >= 90 deg: e.g. alpha = 6e6 deg at
    n = 1e6, which this function once returned). The message gives n and 1/2 rho V^2. With a drag
    polar (CD > 0) the equation always has a root somewhere below alpha + alpha_F = 90 deg, where
    the thrust ``D / cos(alpha + alpha_F)`` grows without bound; Newton's method from the no-drag
    alpha finds the one of the linear lift range and does not search for the others.

    Parameters
    ----------
    lift : LiftModel
    mass : float
        [kg].
    area : float
        Reference area of the lift coefficients [m^2].
    dynamic_pressure : float or ndarray
        [Pa].
    load_factor : float or ndarray
        [-].
    g : float
        [m/s^2].

    Returns
    -------
    Trim

    Raises
    ------
    TrimError
        When the equations have no solution with |alpha + alpha_F| < 90 deg and F >= 0.
    """
    q = np.asarray(dynamic_pressure, dtype=float)
    n = np.asarray(load_factor, dtype=float)
    if np.any(np.asarray(lift.CL_alpha) == 0):
        raise TrimError("no trim: the lift-curve slope CL_alpha is zero")
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        cl_needed = n * mass * g / (q * area)  # note 001: L = n m g
        alpha = (cl_needed - lift.CL0) / lift.CL_alpha
    if lift.CD0 is None:
        cl = lift.CL0 + lift.CL_alpha * alpha
        bad = ~np.isfinite(alpha) | (np.abs(alpha) >= np.pi / 2)
        if np.any(bad):
            i = int(np.argmax(np.ravel(bad)))
            ni = float(np.ravel(n * np.ones_like(alpha))[i])
            ai = float(np.ravel(alpha)[i])
            needs = (
                f"needs alpha = {math.degrees(ai):.4g} deg"
                if math.isfinite(ai)
                else "would need an infinite alpha"
            )
            raise TrimError(
                f"no longitudinal trim at n = {ni:g}{_lift_context(q, np.shape(alpha), i)}: the "
                f"linear lift curve {needs} (expected |alpha| < 90 deg)"
            )
        return Trim(_scalar(alpha), None, _scalar(cl), None, True)
    af = lift.thrust_angle
    start = alpha
    converged = np.zeros(np.shape(alpha), dtype=bool)
    # the iteration may wander (a singular slope df = 0, a start beyond 90 deg): non-finite
    # steps are caught below as a failed trim, not reported as floating-point warnings
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        for _ in range(max_iterations):
            cl = lift.CL0 + lift.CL_alpha * alpha
            cd = lift.CD0 + lift.k * cl**2
            t = np.tan(alpha + af)
            f = cl + cd * t - cl_needed
            df = lift.CL_alpha + 2 * lift.k * cl * lift.CL_alpha * t + cd / np.cos(alpha + af) ** 2
            step = f / df
            alpha = alpha - step
            converged = np.abs(step) < tolerance * np.maximum(1.0, np.abs(alpha))
            if np.all(converged | ~np.isfinite(alpha)):
                break
        cl = lift.CL0 + lift.CL_alpha * alpha
        cd = lift.CD0 + lift.k * cl**2
        c = np.cos(alpha + af)
        thrust = q * area * cd / c  # F cos(alpha + alpha_F) = D
    # tan(alpha + alpha_F) repeats every 180 deg: a root found outside the principal branch
    # (|alpha + alpha_F| >= 90 deg, e.g. alpha = 6e6 deg at n = 1e6) is not a trim
    bad = (
        ~converged
        | ~np.isfinite(alpha)
        | ~np.isfinite(thrust)
        | (np.abs(alpha + af) >= np.pi / 2)
        | (np.abs(alpha) >= np.pi / 2)
        | (c <= 0)
        | (thrust < 0)
    )
    if np.any(bad):
        i = int(np.argmax(np.ravel(bad)))
        nb = float(np.ravel(n * np.ones(np.shape(alpha)))[i])
        a0 = float(np.ravel(np.broadcast_to(start, np.shape(alpha)))[i])
        start_text = f"{math.degrees(a0):.4g} deg" if math.isfinite(a0) else "infinite"
        raise TrimError(
            f"no longitudinal trim at n = {nb:g}{_lift_context(q, np.shape(alpha), i)}: Newton's "
            f"method on L + F sin(alpha + alpha_F) = n m g, F cos(alpha + alpha_F) = D, from the "
            f"no-drag alpha ({start_text}), finds no root with |alpha + alpha_F| < 90 deg and "
            "positive thrust (a root with the thrust carrying most of the weight may exist near "
            "alpha + alpha_F = 90 deg; it is not searched for)"
        )
    return Trim(_scalar(alpha), _scalar(thrust), _scalar(cl), _scalar(cd), True)


def _lift_context(q, shape: tuple, i: int) -> str:
    """The dynamic pressure of point ``i`` (of ``shape``) for a trim message [Pa]."""
    qi = float(np.ravel(np.broadcast_to(np.asarray(q, dtype=float), shape))[i])
    if qi <= 0:
        return f" (1/2 rho V^2 = {qi:g} Pa: no lift at all)"
    return f" (1/2 rho V^2 = {qi:.4g} Pa)"


def resolve_condition(aircraft: Aircraft, spec: ConditionSpec | None = None) -> FlightCondition:
    """Resolve a condition for an aircraft: atmosphere, speed, trim at the load factor.

    Parameters
    ----------
    aircraft : Aircraft
    spec : ConditionSpec, optional
        Defaults to the aircraft's own condition.

    Returns
    -------
    FlightCondition

    Raises
    ------
    InputError
        Missing or inconsistent condition data.
    TrimError
        No trim at the load factor.
    """
    spec = aircraft.condition if spec is None else spec
    density, speed, a, mach = air_data(spec)
    qbar = 0.5 * np.asarray(density) * np.asarray(speed) ** 2
    n = np.asarray(spec.load_factor, dtype=float)
    if spec.alpha is not None:
        tr = Trim(_scalar(spec.alpha), spec.thrust, None, None, False)
    elif aircraft.lift is None:
        raise InputError(
            Problem(
                "missing (expected condition.alpha or a lift model to trim with, got neither)",
                "condition.alpha",
            )
        )
    else:
        tr = trim(
            aircraft.lift,
            mass=aircraft.mass.m,
            area=aircraft.geometry.S,
            dynamic_pressure=qbar,
            load_factor=n,
            g=spec.g,
        )
        if tr.thrust is None and spec.thrust is not None:
            tr = Trim(tr.alpha, spec.thrust, tr.CL, tr.CD, True)
    alpha = tr.alpha
    theta = alpha if spec.theta is None else spec.theta  # gamma = 0: theta_e = alpha_e
    with np.errstate(over="ignore"):  # V near zero: an infinite q_e is refused by derivatives
        q_e = spec.g * (n - 1.0) / np.asarray(speed)  # note 001 §7: q_e = g (n - 1) / V
    return FlightCondition(
        altitude=None if spec.altitude is None else _scalar(spec.altitude),
        density=density,
        speed=speed,
        speed_of_sound=a,
        mach=mach,
        dynamic_pressure=_scalar(qbar),
        alpha=alpha,
        theta=_scalar(theta),
        load_factor=_scalar(n),
        pitch_rate=_scalar(q_e),
        g=spec.g,
        trim=tr,
    )
