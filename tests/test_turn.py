"""Tests of the steady horizontal turn (note 000; docs/model.md §4 and R1): flightmech.turning and
fm turn.

Reference values are docs/reference-cases.md, case R1 (verified from the raw Airbus table of note
000 with
I_x 5.50e6, I_z 14.50e6 and V = 242.54 m/s, correction 9) and the ratios the note prints
(with corrections 2 and 11). Tolerances:

* angles: 0.05 deg, as docs/reference-cases.md prescribes for turn angles;
* ratios computed from the raw table: 0.05 % relative — the raw table reproduces the printed
  4-digit derivatives within 0.02 % (docs/reference-cases.md, case R1), and the spiral term
  n_beta l_r - n_r l_beta is a difference of products (0.93 - 1.79) that roughly doubles it;
* ratios computed from the printed derivative list: half a unit of the last printed digit.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import replace

import numpy as np
import pytest
from flightmech_cli.turn_render import reading, spiral_remark, status

from flightmech.errors import InputError
from flightmech.lateral import lateral_derivatives, primed_derivatives
from flightmech.loader import bundled_aircraft, load_aircraft
from flightmech.model import ControlLimits, LiftModel
from flightmech.turning import (
    CASES,
    Reason,
    TurnCoefficients,
    body_rates,
    coordinated_bank,
    full_residuals,
    simplified_load_factors,
    simplified_turn,
    turn,
    turn_case,
    turn_coefficients,
    turn_rate,
)

from .conftest import AIRBUS, MIRAGE, run_fm

DEG = math.pi / 180
OMEGA_R1 = math.pi / 120  # note 000: 90 deg/min = pi/120 rad/s = 1.5 deg/s

# docs/reference-cases.md, case R1 table: (beta, phi, delta_a, delta_r) [deg]
R1_TABLE = {
    "a": (-8.30, 0.0, 33.08, -14.84),
    "b": (0.0, 32.92, 0.36, -0.31),
    "c": (0.175, 33.58, -0.331, 0.0),
    "d": (0.092, 33.26, 0.0, -0.147),
}
# note 000's printed ratios [s], signs per docs/reference-cases.md, correction 2 and 11
R1_RATIOS = {
    ("a", "beta"): -5.537,
    ("a", "delta_r"): -9.893,
    ("a", "delta_a"): 22.05,
    ("b", "delta_r"): -0.2044,
    ("b", "delta_a"): 0.2395,
    ("c", "beta"): 0.1168,
    ("c", "delta_a"): -0.2207,
    ("d", "beta"): 0.06079,
    ("d", "delta_r"): -0.09801,
}
# note 000, Airbus example: the printed derivative list (Ixz = 0)
PRINTED = dict(
    l_r=0.3329,
    n_r=-0.3266,
    Yv_beta=-0.1806,
    l_beta=-5.476,
    n_beta=2.796,
    Yv_delta_a=0.006021,
    l_p=-1.492,
    n_p=-0.06532,
    l_delta_a=-1.39,
    n_delta_a=-0.1997,
    Yv_delta_r=0.03613,
    l_delta_r=1.053,
    n_delta_r=-1.598,
)


def _half_unit(printed: float) -> float:
    """Half a unit of the last printed digit of a 4-significant-digit value."""
    text = f"{abs(printed):.4g}"
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0**-decimals


@pytest.fixture(scope="module")
def r1(airbus):
    return turn(airbus, omega=OMEGA_R1)


# ------------------------------------------------------------------------------------------------
# R1: the Airbus of note 000
# ------------------------------------------------------------------------------------------------


def test_r1_condition_uses_242_54(r1):
    # docs/reference-cases.md, correction 9: V = 242.54 m/s (printed 242.84); tan(phi) = 0.6475, R =
    # 9264 m need it
    assert r1.speed == pytest.approx(242.54, abs=0.005)
    assert math.tan(r1.phi_coordinated) == pytest.approx(0.6475, abs=5e-5)
    assert r1.radius == pytest.approx(9264, abs=0.5)
    assert r1.direction == "right"
    assert r1.omega == pytest.approx(2.618e-2, abs=5e-6)  # note 000: 2.618e-2 rad/s


@pytest.mark.parametrize("key", list(R1_TABLE))
def test_r1_four_cases_within_005_deg(r1, key):
    """docs/reference-cases.md, case R1 table, from the raw Airbus data (aircraft/airbus.yaml)."""
    s = r1.solution(key, "simplified")
    assert s.solved
    got = [math.degrees(getattr(s, v)) for v in ("beta", "phi", "delta_a", "delta_r")]
    for g, want in zip(got, R1_TABLE[key], strict=True):
        assert g == pytest.approx(want, abs=0.05)


@pytest.mark.parametrize(("key", "var"), list(R1_RATIOS))
def test_r1_printed_ratios_from_raw_data(r1, key, var):
    s = r1.solution(key, "simplified")
    got = getattr(s, f"{var}_per_omega")
    want = R1_RATIOS[(key, var)]
    assert np.sign(got) == np.sign(want)
    assert got == pytest.approx(want, rel=5e-4)


@pytest.mark.parametrize(("key", "var"), list(R1_RATIOS))
def test_r1_printed_ratios_from_printed_derivatives(key, var):
    """The case formulas on the note's own printed derivative list give its printed ratios."""
    d = primed_derivatives(V=242.54, alpha=0.0, **PRINTED)
    c = turn_coefficients(d)
    s = simplified_turn(c, OMEGA_R1, key)
    got = {"beta": s.beta, "delta_a": s.delta_a, "delta_r": s.delta_r}[var] / OMEGA_R1
    want = R1_RATIOS[(key, var)]
    assert got == pytest.approx(want, abs=_half_unit(want))


def test_r1_coordinated_tan_phi_over_omega(r1):
    # note 000 (b), correction 2: tan(phi)/Omega = +V/g = 24.73 s
    s = r1.solution("b", "simplified")
    assert s.tan_phi_per_omega == pytest.approx(24.73, abs=0.005)
    assert s.tan_phi_per_omega == pytest.approx(r1.speed / r1.g, rel=1e-12)
    assert s.phi == pytest.approx(r1.phi_coordinated, abs=1e-15)


def test_r1_single_control_banks_exceed_the_coordinated_bank(r1):
    """note 000 (c), (d): the term -Y_beta beta / (V Omega cos phi) > 0, so |phi| is larger."""
    for key in "cd":
        s = r1.solution(key, "simplified")
        assert s.phi > r1.phi_coordinated
        tan_ratio = math.tan(s.phi) / math.tan(r1.phi_coordinated)
        extra = -r1.coefficients.Y_beta * s.beta / (r1.speed * r1.omega * math.cos(s.phi))
        assert tan_ratio == pytest.approx(1 + extra, rel=1e-12)  # eq (21)/(24)
    # the note's bracket term of case (d): 0.01098 (printed to 4 digits)
    d = r1.solution("d", "simplified")
    assert -r1.coefficients.Y_beta / r1.speed * d.beta_per_omega == pytest.approx(0.01098, abs=5e-6)


def test_r1_spiral_term(r1, mirage):
    # docs/reference-cases.md, case R3: Q_rbeta = l_r n_beta - l_beta n_r = -0.8577 (Airbus),
    # -6.7841 (Mirage, I_xz
    # ignored); note 000: < 0 is the stable case
    assert r1.spiral == pytest.approx(-0.8577, rel=5e-4)
    assert r1.spiral_stable
    m = turn(mirage, omega=OMEGA_R1, model="simplified")
    assert m.spiral == pytest.approx(-6.7841, rel=2e-4)


def test_spiral_sign_does_not_depend_on_ixz(mirage):
    d, _ = lateral_derivatives(mirage)
    primed = d.n_beta * d.l_r - d.n_r * d.l_beta
    c = turn_coefficients(d)
    det = mirage.mass.Ix * mirage.mass.Iz - mirage.mass.Ixz**2
    assert np.sign(primed) == np.sign(c.spiral)
    assert primed == pytest.approx((d.N_beta * d.L_r - d.N_r * d.L_beta) / det, rel=1e-12)


# ------------------------------------------------------------------------------------------------
# Invariants of the simplified model
# ------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def coeffs(airbus):
    d, _ = lateral_derivatives(airbus)
    return turn_coefficients(d)


def simplified_residuals(c, omega, beta, phi, delta_a, delta_r) -> tuple:
    """Residuals of note 000 eqs (11), (12), (13) [m/s^2, 1/s^2, 1/s^2] (zero at a solution)."""
    return (
        omega * c.V * np.cos(phi) - c.Y_beta * beta - c.g * np.sin(phi),  # eq (11)
        c.l_beta * beta + c.l_r * omega + c.l_delta_a * delta_a,  # eq (12)
        c.n_beta * beta + c.n_r * omega + c.n_delta_r * delta_r,  # eq (13)
    )


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.key)
def test_simplified_satisfies_equations_11_to_13(coeffs, case):
    omega = np.linspace(-6, 6, 25) * DEG
    s = simplified_turn(coeffs, omega, case)
    assert np.all(s.solved)
    res = simplified_residuals(coeffs, omega, s.beta, s.phi, s.delta_a, s.delta_r)
    assert np.max(np.abs(res[0])) < 1e-12
    assert np.max(np.abs(res[1])) < 1e-13
    assert np.max(np.abs(res[2])) < 1e-13
    fixed = {"phi": s.phi, "beta": s.beta, "delta_a": s.delta_a, "delta_r": s.delta_r}[case.fixed]
    assert np.all(fixed == 0)


@pytest.mark.parametrize("key", ["c", "d"])
def test_bank_equation_against_closed_form(coeffs, key):
    """Eq (11) is R cos(phi + psi) = Y_beta beta: phi = acos(Y_beta beta / R) - psi exactly."""
    omega = np.linspace(-8, 8, 33) * DEG
    s = simplified_turn(coeffs, omega, key)
    w = omega * coeffs.V
    closed = np.arccos(coeffs.Y_beta * s.beta / np.hypot(w, coeffs.g)) - np.arctan2(coeffs.g, w)
    np.testing.assert_allclose(s.phi, closed, atol=1e-13)


def test_bank_equation_without_solution_is_flagged():
    # |Y_beta beta| > hypot(Omega V, g): no bank balances the side force
    c = TurnCoefficients(
        V=100.0, g=9.81, Y_beta=-500.0, l_beta=-1, l_r=5.0, l_delta_a=-1, n_beta=1, n_r=-1,
        n_delta_r=-1,
    )  # fmt: skip
    s = simplified_turn(c, 0.2, "d")  # beta = -l_r Omega / l_beta = 1 rad -> Y_beta beta = -500
    assert not s.solved
    assert math.isnan(s.phi)


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.key)
def test_left_turn_mirrors_right_turn_simplified(coeffs, case):
    om = np.array([0.3, 1.5, 4.0]) * DEG
    right, left = simplified_turn(coeffs, om, case), simplified_turn(coeffs, -om, case)
    for v in ("beta", "phi", "delta_a", "delta_r"):
        np.testing.assert_allclose(getattr(left, v), -getattr(right, v), atol=1e-15)


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.key)
def test_zero_turn_rate_gives_zero_deflections(coeffs, case):
    s = simplified_turn(coeffs, 0.0, case)
    assert s.solved
    assert (s.beta, s.phi, s.delta_a, s.delta_r) == (0.0, 0.0, 0.0, 0.0)
    # and the solution tends to zero linearly (the ratios of the note are constants)
    small = simplified_turn(coeffs, np.array([1e-9, 1e-7, 1e-5]), case)
    for v in ("beta", "delta_a", "delta_r"):
        x = np.asarray(getattr(small, v)) / np.array([1e-9, 1e-7, 1e-5])
        np.testing.assert_allclose(x, x[0], rtol=1e-9, atol=1e-15)


def test_coordinated_load_factor_is_one_over_cos_phi(coeffs):
    omega = np.linspace(0.5, 10, 20) * DEG
    s = simplified_turn(coeffs, omega, "b")
    n, n_y = simplified_load_factors(
        omega, coeffs.V, coeffs.g, s.phi, Y_beta=coeffs.Y_beta, beta=s.beta
    )
    np.testing.assert_allclose(n, 1 / np.cos(s.phi), rtol=1e-13)
    np.testing.assert_allclose(n_y, 0.0, atol=1e-15)


def test_coordinated_load_factor_in_result(r1):
    s = r1.solution("b", "simplified")
    assert s.load_factor == pytest.approx(1 / math.cos(s.phi), rel=1e-13)
    assert r1.load_factor_coordinated == pytest.approx(1 / math.cos(r1.phi_coordinated))


# ------------------------------------------------------------------------------------------------
# The full model
# ------------------------------------------------------------------------------------------------


def _dcm_ned_to_body(phi: float, theta: float, psi: float = 0.0) -> np.ndarray:
    """Direction-cosine matrix NED -> body for Euler angles psi, theta, phi (3-2-1)."""
    cf, sf, ct, st, cp, sp = (
        math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), math.cos(psi),
        math.sin(psi),
    )  # fmt: skip
    return np.array(
        [
            [ct * cp, ct * sp, -st],
            [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
            [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
        ]
    )


def _check_newton_euler(ac, result, s):
    """Independent vector check: m (w x V) = F + m g, w x (I w) = M, velocity horizontal."""
    d, _ = lateral_derivatives(ac)
    m = ac.mass
    dcm = _dcm_ned_to_body(s.phi, s.theta)
    w = dcm @ np.array([0.0, 0.0, result.omega])  # Omega about the NED vertical
    np.testing.assert_allclose(w, (s.p, s.q, s.r), atol=1e-15)
    V = result.speed
    vb = V * np.array(
        [
            math.cos(s.alpha) * math.cos(s.beta),
            math.sin(s.beta),
            math.sin(s.alpha) * math.cos(s.beta),
        ]
    )
    v_ned = dcm.T @ vb
    assert abs(v_ned[2]) < 1e-9 * V  # gamma = 0
    gb = dcm @ np.array([0.0, 0.0, result.g])
    Y = d.Y_beta * s.beta + d.Y_delta_a * s.delta_a + d.Y_delta_r * s.delta_r
    accel = np.cross(w, vb)
    assert accel[1] == pytest.approx(Y + gb[1], abs=1e-9)  # side force, per unit mass
    inertia = np.array([[m.Ix, 0, -m.Ixz], [0, m.Iy, 0], [-m.Ixz, 0, m.Iz]])
    gyro = np.cross(w, inertia @ w)
    L = (
        d.L_beta * s.beta + d.Lp_aero * s.p + d.Lr_aero * s.r + d.L_delta_a * s.delta_a
        + d.L_delta_r * s.delta_r
    )  # fmt: skip
    N = (
        d.N_beta * s.beta + d.Np_aero * s.p + d.Nr_aero * s.r + d.N_delta_a * s.delta_a
        + d.N_delta_r * s.delta_r
    )  # fmt: skip
    assert pytest.approx(gyro[0], abs=1e-9 * abs(d.L_beta)) == L
    assert pytest.approx(gyro[2], abs=1e-9 * abs(d.N_beta)) == N
    # the normal load factor is what the lift balances: alpha is the trim at n
    from flightmech.condition import trim

    tr = trim(
        ac.lift, mass=m.m, area=ac.geometry.S, dynamic_pressure=d.qbar,
        load_factor=s.load_factor, g=result.g,
    )  # fmt: skip
    assert s.alpha == pytest.approx(tr.alpha, abs=1e-12)
    # the specific force has no component along the velocity (thrust = drag) and its normal
    # and lateral parts follow from |f| = g sqrt(1 + (Omega V / g)^2)
    f = accel - gb
    assert abs(f @ vb) < 1e-9 * V * result.g
    total = math.hypot(1.0, result.omega * V / result.g)
    assert np.linalg.norm(f) / result.g == pytest.approx(total, rel=1e-12)


@pytest.mark.parametrize("key", ["a", "b", "c", "d"])
@pytest.mark.parametrize("which", ["airbus", "mirage"])
def test_full_model_satisfies_newton_euler(airbus, mirage, which, key):
    ac = airbus if which == "airbus" else mirage
    res = turn(ac, omega=3 * DEG, model="full")
    s = res.solution(key, "full")
    assert s.solved, s.reason
    _check_newton_euler(ac, res, s)


def test_full_coordinated_load_factor(r1):
    # beta = 0: y_wind = y_body, so n^2 + n_y^2 = 1 + (Omega V / g)^2 exactly
    s = r1.solution("b", "full")
    assert s.load_factor**2 + s.lateral_load_factor**2 == pytest.approx(
        1 + (r1.omega * r1.speed / r1.g) ** 2, rel=1e-12
    )
    assert s.load_factor == pytest.approx(1 / math.cos(r1.phi_coordinated), rel=1e-4)


def test_full_attitude_and_rates(r1):
    s = r1.solution("b", "full")
    # gamma = 0 with beta = 0: tan(theta) = cos(phi) tan(alpha)
    assert math.tan(s.theta) == pytest.approx(math.cos(s.phi) * math.tan(s.alpha), rel=1e-12)
    p, q, r = body_rates(r1.omega, s.theta, s.phi)
    assert (s.p, s.q, s.r) == pytest.approx((p, q, r), abs=1e-15)
    # alpha trimmed at n from the fitted lift through the origin: alpha = n * 3.838 deg
    assert math.degrees(s.alpha) == pytest.approx(3.838 * s.load_factor, rel=1e-9)


@pytest.mark.parametrize("key", ["a", "b", "c", "d"])
def test_full_left_turn_mirrors_right_turn(airbus, key):
    right_turn = turn(airbus, omega=2 * DEG, model="full")
    left_turn = turn(airbus, omega=-2 * DEG, model="full")
    right, left = right_turn.solution(key), left_turn.solution(key)
    assert left_turn.radius == pytest.approx(right_turn.radius, rel=1e-15)
    # a mirror image in the plane of symmetry: lateral quantities change sign, the pitch rate
    # q = Omega cos(theta) sin(phi) and the longitudinal ones do not
    for v in ("beta", "phi", "delta_a", "delta_r", "p", "r", "lateral_load_factor"):
        assert getattr(left, v) == pytest.approx(-getattr(right, v), abs=1e-12)
    for v in ("q", "theta", "alpha", "load_factor"):
        assert getattr(left, v) == pytest.approx(getattr(right, v), abs=1e-12)


def _bare_airbus(airbus):
    """The Airbus without the terms only the full model has (to first order in Omega)."""
    aero = replace(
        airbus.aero, CY_delta_a=0.0, CY_delta_r=0.0, Cl_delta_r=0.0, Cn_delta_a=0.0, Cn_p=0.0
    )
    d, _ = lateral_derivatives(airbus)
    # lift giving alpha = 0 at n = 1, so theta = alpha = O(Omega^2)
    lift = LiftModel(CL0=airbus.mass.m * d.g / (d.qbar * airbus.geometry.S), CL_alpha=5.0)
    return replace(airbus, aero=aero, lift=lift)


@pytest.mark.parametrize("key", ["a", "b", "c", "d"])
def test_small_omega_full_agrees_with_simplified_to_first_order(airbus, key):
    """Without the control side forces and cross derivatives, and at alpha = 0, the full
    equations reduce to eqs (11)-(13) plus O(Omega^2) terms: the relative difference falls
    linearly with Omega and the ratios agree."""
    ac = _bare_airbus(airbus)
    errs = []
    for om in (1e-2 * DEG, 1e-3 * DEG):
        res = turn(ac, omega=om)
        a, b = res.solution(key, "simplified"), res.solution(key, "full")
        scale = max(abs(a.beta), abs(a.phi), abs(a.delta_a), abs(a.delta_r))
        errs.append(
            max(abs(getattr(a, v) - getattr(b, v)) for v in ("beta", "phi", "delta_a", "delta_r"))
            / scale
        )
    assert errs[0] < 1e-3
    assert errs[1] < errs[0] / 5  # O(Omega): a tenth of Omega, about a tenth of the difference


@pytest.mark.parametrize("key", ["a", "b", "c", "d"])
def test_small_omega_full_model_first_order_on_raw_airbus(airbus, key):
    """With every term: d(x)/dOmega at Omega -> 0 solves the linearised eqs (5)-(7):
    Omega V - Y_b b - Y_da da - Y_dr dr - g cos(a0) phi = 0, and the rolling and yawing
    equations with p = -Omega sin(a0), r = Omega cos(a0) (theta = alpha = a0, no Omega^2)."""
    d, cond = lateral_derivatives(airbus)
    a0 = cond.alpha
    case = turn_case(key)
    names = ["beta", "phi", "delta_a", "delta_r"]
    M = np.array(
        [
            [d.Y_beta, d.g * math.cos(a0), d.Y_delta_a, d.Y_delta_r],
            [-d.L_beta, 0.0, -d.L_delta_a, -d.L_delta_r],
            [-d.N_beta, 0.0, -d.N_delta_a, -d.N_delta_r],
        ]
    )
    rhs = np.array(
        [
            d.V,
            -d.Lp_aero * math.sin(a0) + d.Lr_aero * math.cos(a0),
            -d.Np_aero * math.sin(a0) + d.Nr_aero * math.cos(a0),
        ]
    )
    free = [i for i, n in enumerate(names) if n != case.fixed]
    slope = np.zeros(4)
    slope[free] = np.linalg.solve(M[:, free], rhs)
    om = 1e-4
    s = turn(airbus, omega=om, model="full").solution(key)
    got = np.array([getattr(s, n) for n in names]) / om
    np.testing.assert_allclose(got, slope, rtol=1e-3, atol=1e-3 * np.max(np.abs(slope)))


def test_full_residuals_zero_at_solution(r1, airbus):
    from flightmech.turning import full_turn_data

    d, _ = lateral_derivatives(airbus)
    data = full_turn_data(airbus, d, airbus.condition)
    for case in CASES:
        s = r1.solution(case.key, "full")
        res = full_residuals(data, r1.omega, s.beta, s.phi, s.delta_a, s.delta_r, s.theta, s.alpha)
        assert max(abs(x) for x in res) < 1e-10


# ------------------------------------------------------------------------------------------------
# Turn specification, limits, readings
# ------------------------------------------------------------------------------------------------


def test_turn_rate_specifications():
    V, g = 242.54, 9.80665
    assert turn_rate(V, g, omega=0.02) == (0.02, "omega")
    om, name = turn_rate(V, g, bank=30 * DEG)
    assert name == "bank"
    assert math.tan(float(coordinated_bank(om, V, g))) == pytest.approx(math.tan(30 * DEG))
    assert turn_rate(V, g, radius=-5000.0)[0] == pytest.approx(-V / 5000.0)
    om, _ = turn_rate(V, g, load_factor=2.0)
    assert 1 / math.cos(float(coordinated_bank(om, V, g))) == pytest.approx(2.0)
    assert turn_rate(V, g, load_factor=2.0, direction="left")[0] == -om


@pytest.mark.parametrize(
    "kwargs",
    [
        {},
        {"omega": 0.0},
        {"omega": 0.01, "bank": 0.3},
        {"bank": 95 * DEG},
        {"bank": 90 * DEG},
        {"bank": 0.0},
        {"radius": 0.0},
        {"load_factor": 1.0},
        {"load_factor": 0.5},
        {"load_factor": -2.0},  # a push-over, not a left turn
        {"load_factor": -2.0, "direction": "left"},
        {"omega": -0.01, "direction": "right"},  # the sign and the direction contradict
        {"bank": 0.3, "direction": "up"},
        {"omega": math.inf},
    ],
)
def test_turn_rate_rejects_nonsense(kwargs):
    with pytest.raises(InputError):
        turn_rate(242.54, 9.80665, **kwargs)


def test_bank_spec_gives_coordinated_bank(mirage):
    res = turn(mirage, bank=60 * DEG)
    assert math.degrees(res.phi_coordinated) == pytest.approx(60.0, abs=1e-12)
    s = res.solution("b", "simplified")
    assert math.degrees(s.phi) == pytest.approx(60.0, abs=1e-12)
    assert s.load_factor == pytest.approx(2.0, rel=1e-12)


def test_limit_flags(r1, airbus):
    # aircraft/airbus.yaml: delta_a 25 deg, delta_r 30 deg; case (a) at 1.5 deg/s needs 33 deg
    a = r1.solution("a", "simplified")
    assert [e.control for e in a.exceeded] == ["delta_a"]
    (e,) = a.exceeded
    assert e.limit == pytest.approx(math.radians(25), abs=1e-15)
    assert e.value == a.delta_a and e.excess == pytest.approx(abs(a.delta_a) - e.limit)
    assert not e.beyond_travel
    assert a.flagged and a.solved
    assert "exceeds the limit 25°" in status(a, r1)
    assert all(not r1.solution(k, m).flagged for k in "bcd" for m in ("simplified", "full"))
    assert {(s.case.key, s.model) for s in r1.flagged} == {("a", "simplified"), ("a", "full")}
    slow = turn(airbus, omega=0.5 * DEG)
    assert not slow.flagged
    # without limits, only a deflection of 90 deg or more is flagged
    free = replace(airbus, limits=ControlLimits())
    assert not turn(free, omega=OMEGA_R1).flagged
    fast_result = turn(free, omega=10 * DEG, model="simplified")
    fast = fast_result.solution("a")
    assert {e.control for e in fast.exceeded} == {"delta_a", "delta_r"}
    assert all(e.limit is None for e in fast.exceeded)
    assert any(e.beyond_travel for e in fast.exceeded)
    assert "no physical solution" in status(fast, fast_result)


def test_unsolvable_case_is_flagged_not_raised(airbus):
    # beta = Omega V / Y_beta beyond 90 deg: no wings-level turn
    res = turn(airbus, omega=20 * DEG, model="simplified")
    a = res.solution("a")
    assert not a.solved
    assert a.failure.reason is Reason.SIDESLIP_BEYOND_90 and a.failure.parameters == ("beta",)
    assert a.failure.value == pytest.approx(res.omega * res.speed / res.coefficients.Y_beta)
    assert status(a, res).startswith("no solution: sideslip |β| = |ΩV/Y_β| ≥ 90°")
    assert res.solution("b").solved


def test_aircraft_without_control_derivatives_is_flagged():
    # the fictitious Mach-2 aircraft of note 001 has no control derivatives: no case can be held
    from .conftest import MACH2

    ac = load_aircraft(MACH2).aircraft
    res = turn(ac, omega=1 * DEG)
    assert len(res.flagged) == 8
    assert all(not s.solved for s in res.solutions)
    c = res.solution("c", "simplified")
    assert c.failure.reason is Reason.MISSING_DERIVATIVE
    assert c.failure.parameters == ("l_delta_a",)  # n_beta is not zero
    assert "l_delta_a = 0" in status(c, res)
    d = res.solution("d", "full")
    assert d.failure.reason is Reason.NO_CONTROL_EFFECT and d.failure.parameters == ("delta_r",)
    assert "rudder" in status(d, res)
    assert run_fm("turn", MACH2, "--omega", "1").code == 0
    assert run_fm("turn", MACH2, "--omega", "1", "--strict").code == 1


def test_readings_right_and_left(r1, airbus):
    b = reading(r1.solution("b", "simplified"), r1)
    assert "no sideslip" in b and "right wing down" in b
    assert "stick to the LEFT" in b and "against the turn" in b  # note 000 (b)
    assert "right pedal" in b
    a = reading(r1.solution("a", "simplified"), r1)
    assert "relative wind from the left" in a and "wings level" in a  # note 000 (a)
    c = reading(r1.solution("c", "simplified"), r1)
    assert "relative wind from the right" in c and "stick to the RIGHT" in c
    assert "more than the coordinated bank" in c
    d = reading(r1.solution("d", "simplified"), r1)
    assert "right pedal" in d and "stick centred" in d
    left = turn(airbus, omega=-OMEGA_R1, model="simplified")
    lb = reading(left.solution("b"), left)
    assert "stick to the RIGHT" in lb and "left pedal" in lb and "left wing down" in lb


def test_spiral_remark_both_signs(r1):
    assert "INTO the turn" in spiral_remark(r1)
    c = replace(r1.coefficients, l_r=10.0)  # n_beta l_r > n_r l_beta: unstable
    unstable = replace(r1, coefficients=c, spiral=c.spiral)
    text = spiral_remark(unstable)
    assert "AGAINST the turn" in text and "> 0" in text and "stick to the left" in text
    s = simplified_turn(c, OMEGA_R1, "c")
    assert s.delta_a > 0  # note 000 eq (22): delta_a/Omega has the sign of the spiral term


def test_bad_model_name(airbus):
    with pytest.raises(InputError):
        turn(airbus, omega=0.01, model="exact")


def test_full_model_needs_lift(airbus):
    with pytest.raises(InputError, match="lift"):
        turn(replace(airbus, lift=None), omega=0.01, model="full")
    res = turn(replace(airbus, lift=None), omega=0.01, model="simplified")
    assert res.solution("b").solved


# ------------------------------------------------------------------------------------------------
# CLI
# ------------------------------------------------------------------------------------------------


def test_cli_table():
    r = run_fm("turn", AIRBUS, "--omega", "1.5deg/s")
    assert r.code == 0, r.err
    assert "(a) φ = 0" in r.out and "(d) δa = 0" in r.out
    assert "exceeds the limit" in " ".join(r.out.split())  # the table may wrap the reason
    assert "Spiral" in r.out and "stick to the LEFT" in r.out
    assert "warning" in r.err and "|δa| 33.07° exceeds the limit 25°" in r.err


def test_cli_csv_parses_and_matches_core(r1):
    r = run_fm("turn", AIRBUS, "--omega", "90deg/min", "--format", "csv")
    assert r.code == 0, r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert len(rows) == 8
    assert {"beta_deg", "phi_deg", "delta_a_deg", "delta_r_deg", "beta_per_omega_s"} <= set(rows[0])
    row = next(x for x in rows if x["case_key"] == "c" and x["model"] == "simplified")
    assert float(row["phi_deg"]) == pytest.approx(33.58, abs=0.05)
    assert float(row["delta_a_per_omega_s"]) == pytest.approx(-0.2207, rel=5e-4)
    assert float(row["radius_m"]) == pytest.approx(r1.radius)
    flagged = [x for x in rows if x["exceeds_limit"] == "True"]
    assert {x["case_key"] for x in flagged} == {"a"}


def test_cli_json_parses():
    r = run_fm("turn", AIRBUS, "--omega", "1.5deg/s", "--format", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    rows = data["tables"]["cases"]["rows"]
    assert len(rows) == 8
    b = next(x for x in rows if x["case"].startswith("(b)") and x["model"] == "simplified")
    assert b["phi"] == pytest.approx(32.92, abs=0.05)
    assert data["turn"]["direction"] == "right"
    assert data["spiral"]["stable"] is True
    assert data["flagged"] and all(f["case"] == "a" for f in data["flagged"])
    assert data["tables"]["cases"]["units"]["beta"] == "deg"


@pytest.mark.parametrize("model,n", [("simplified", 4), ("full", 4), ("both", 8)])
def test_cli_models(model, n):
    r = run_fm("turn", AIRBUS, "--omega", "1.5", "--model", model, "-f", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    assert len(data["tables"]["cases"]["rows"]) == n
    assert ("difference" in data["tables"]) == (model == "both")


def test_cli_left_turn_mirrors():
    right = json.loads(run_fm("turn", AIRBUS, "--bank", "30deg", "-f", "json").out)
    left = json.loads(run_fm("turn", AIRBUS, "--bank", "-30deg", "-f", "json").out)
    assert left["turn"]["direction"] == "left"
    for a, b in zip(right["tables"]["cases"]["rows"], left["tables"]["cases"]["rows"], strict=True):
        for v in ("beta", "phi", "delta_a", "delta_r"):
            assert b[v] == pytest.approx(-a[v], abs=1e-9)
        assert b["n"] == pytest.approx(a["n"])


def test_cli_radius_and_load_factor():
    r = run_fm("turn", AIRBUS, "--radius", "9264.3m", "-f", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    assert data["turn"]["omega_rad_s"] == pytest.approx(math.radians(1.5), rel=1e-4)
    assert data["turn"]["given"] == "radius" and data["turn"]["given_radius_m"] == 9264.3
    r = run_fm("turn", MIRAGE, "--load-factor", "2", "--direction", "left", "-f", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    assert data["turn"]["direction"] == "left"
    assert data["turn"]["phi_coordinated_rad"] == pytest.approx(-math.pi / 3)
    assert data["turn"]["given_load_factor"] == 2.0


def test_cli_mirage_bank_60():
    r = run_fm("turn", MIRAGE, "--bank", "60deg")
    assert r.code == 0, r.err
    assert "φ = 60.0000°" in r.out


def test_cli_strict_exit_status():
    r = run_fm("turn", AIRBUS, "--omega", "1.5deg/s", "--strict")
    assert r.code == 1
    assert "(a) φ = 0" in r.out  # the table is still printed
    assert "--strict" in r.err
    ok = run_fm("turn", AIRBUS, "--omega", "0.5deg/s", "--strict")
    assert ok.code == 0, ok.err


@pytest.mark.parametrize(
    "args,where",
    [
        (["--omega", "0"], "--omega"),
        (["--omega", "1", "--bank", "30"], "exactly one"),
        ([], "exactly one"),
        (["--bank", "95deg"], "--bank"),
        (["--bank", "-90"], "--bank"),
        (["--load-factor", "1"], "--load-factor"),
        (["--load-factor", "-1.5"], "a negative load factor is a push-over"),
        (["-n", "-1.5", "--direction", "left"], "--load-factor"),
        (["--omega", "-1", "--direction", "right"], "--direction: contradicts the sign"),
        (["--radius", "-5km", "--direction", "right"], "--direction: contradicts the sign"),
        (["--bank", "30", "--direction", "up"], "--direction: unknown direction"),
        (["--radius", "0"], "--radius"),
        (["--omega", "5m"], "--omega"),
        (["--omega", "1", "--model", "exact"], "--model"),
        (["--omega", "1", "--format", "xml"], "--format"),
    ],
)
def test_cli_usage_errors(args, where):
    r = run_fm("turn", AIRBUS, *args)
    assert r.code == 2
    assert where in r.err
    assert r.out == ""


@pytest.mark.parametrize("file", bundled_aircraft())
def test_no_reference_figure_leaks_into_another_turn(file):
    """The ratio table's footnote states the relation of case (a), β/Ω = V/Y_β, for every
    aircraft; the Airbus's figure of note 000 (−5.537 s) belongs to docs/reference-cases.md (R1)
    and is printed by no turn, in no format (issue 21 item 1.9)."""
    for args in (("--omega", "1.5deg/s"), ("--bank", "-30deg", "--detail")):
        table = run_fm("turn", file, *args)
        assert table.code == 0, table.err
        assert "β/Ω = V/Y_β" in table.out  # the relation, with no number
        for fmt in ("table", "csv", "json"):
            r = run_fm("turn", file, *args, "-f", fmt)
            assert "5.537" not in r.out and "prints" not in r.out, fmt


SPECS = {"omega": 1.5 * DEG, "bank": 30 * DEG, "radius": 9264.3}


@pytest.mark.parametrize("name", [*SPECS, "load_factor"])
def test_one_rule_for_the_direction(airbus, name):
    """Issue 21 item 1.10: left when direction="left" or omega, bank or radius is negative, right
    otherwise; the load factor is never signed. The left turn mirrors the right one, so the rule
    is checked on the results: Ω, the coordinated bank and every case's angles change sign."""
    value = SPECS.get(name, 2.0)
    right = turn(airbus, **{name: value}, model="simplified")
    assert right.direction == "right" and right.omega > 0
    assert turn(airbus, **{name: value}, direction="right", model="simplified") == right
    lefts = [turn(airbus, **{name: value}, direction="left", model="simplified")]
    if name in SPECS:  # a negative value, alone or with direction="left"
        lefts += [turn(airbus, **{name: -value}, direction=d, model="simplified") for d in
                  (None, "left")]  # fmt: skip
    for left in lefts:
        assert left.direction == "left" and left.omega == -right.omega
        assert left.phi_coordinated == -right.phi_coordinated
        for a, b in zip(right.solutions, left.solutions, strict=True):
            for v in ("beta", "phi", "delta_a", "delta_r"):
                assert getattr(b, v) == pytest.approx(-getattr(a, v), rel=1e-12, abs=1e-15)


def test_minus_n_is_the_load_factor_in_every_command():
    """`-n` is a load factor everywhere: `fm modes -n 2` is a pull-up; `fm turn -n 2` is a right
    turn at n = 2 and `-n 2 --direction left` a left one; `fm turn -n -2` is refused, with the
    advice, as no turn has a negative load factor (a push-over in fm modes)."""
    assert run_fm("modes", MIRAGE, "-n", "-2").code == 0  # a push-over
    right = json.loads(run_fm("turn", MIRAGE, "-n", "2", "-f", "json").out)["turn"]
    left = json.loads(run_fm("turn", MIRAGE, "-n", "2", "--direction", "left", "-f", "json").out)
    assert right["direction"] == "right" and left["turn"]["direction"] == "left"
    assert left["turn"]["omega_rad_s"] == -right["omega_rad_s"]
    r = run_fm("turn", MIRAGE, "-n", "-2")
    assert r.code == 2 and "--direction" not in r.out
    assert r.err.startswith("--load-factor: load factor out of range (expected n > 1; a negative")
    table = run_fm("turn", MIRAGE, "--bank", "30", "--direction", "left").out
    assert "turn: left" in table and "(given --bank 30 --direction left)" in table
