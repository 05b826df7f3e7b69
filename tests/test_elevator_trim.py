"""The elevator trim with the elevator's lift (issue #21, item 1.4).

nt33a.yaml with ``Cm0: 0.05`` trimmed delta_e at n = 1 and 1.01 gave -5.26 deg/g while the table's
d(delta_e)/dn read -5.52: the trim ignored CL_delta_e (and CL_q), and the elevator per g ignored
the thrust's normal force that the trim counts. Rule: when the file gives Cm0, alpha_e and
delta_e solve lift (with CL_delta_e delta_e and CL_q q_hat) and moment together; that alpha_e is
the condition's, so the lateral axis uses it too; the elevator and alpha per g are the
derivatives of that trim in n.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import root

import flightmech as fm
from flightmech import longitudinal as L
from flightmech.condition import resolve_condition

from .conftest import NT33A, ROOT

DIMENSIONAL = ROOT / "tests" / "data" / "nt33a_derivatives.yaml"


def _variant(tmp_path, source, *, trimmed=True, extra="", replace=()):
    text = source.read_text()
    if source == NT33A:
        text = text.replace("  Cm_delta_e: -0.89", "  Cm_delta_e: -0.89" + extra)
    else:
        text = text.replace("longitudinal:\n", "longitudinal:" + extra + "\n")
    for old, new in replace:
        assert old in text
        text = text.replace(old, new)
    if trimmed:  # the body axes of the dimensional data keep their reference alpha
        text = text.replace("  alpha: 2.2 deg\n", "")
        text = text.replace(
            "    axes: body\n",
            "    axes: body\n    reference: {altitude: 0 ft, speed: 228 ft/s, alpha: 2.2 deg}\n",
        )
    path = tmp_path / "variant.yaml"
    path.write_text(text)
    return fm.load(path)


CASES = {
    "cm0": (NT33A, "\n  Cm0: 0.05", ()),
    "cm0_negative_clq": (NT33A, "\n  Cm0: -0.02\n  CL_q: 3.0", ()),
    "polar_thrust_angle": (
        NT33A,
        "\n  Cm0: 0.05",
        (
            ("  CD_alpha: 0.54\n", ""),
            ("  CD0: 0.135", "  CD0: 0.05\n  k: 0.12\nthrust:\n  angle: 3 deg"),
        ),
    ),
    "dimensional": (DIMENSIONAL, "\n  Cm0: 0.05", ()),
}


def _aircraft(tmp_path, case, trimmed=True):
    source, extra, replace = CASES[case]
    return _variant(tmp_path, source, trimmed=trimmed, extra=extra, replace=replace)


def _at(ac, n):
    spec = ac.condition.replace(load_factor=n)
    d = L.derivatives(ac, spec)
    return d, L.elevator_trim(ac.longitudinal, d, ac.lift)


def _independent_trim(ac, n):
    """alpha and delta_e from the two trim equations solved together numerically (scipy root,
    both unknowns): CL + CD tan(alpha + alpha_F) = n m g/(q S) with CL = CL0 + CL_alpha alpha
    + CL_de de + CL_q q_hat, CD = CD0 + k CL^2; Cm0 + Cm_alpha alpha + Cm_de de + Cm_q q_hat = 0."""
    lon, lift = ac.longitudinal, ac.lift
    c = resolve_condition(ac, ac.condition.replace(load_factor=n))
    V, qS = c.speed, c.dynamic_pressure * ac.geometry.S
    q_hat = c.g * (n - 1) * lon.c / (2 * V**2)
    need = n * ac.mass.m * c.g / qS

    def f(x):
        a, de = x
        cl = lift.CL0 + lift.CL_alpha * a + lon.CL_delta_e * de + lon.CL_q * q_hat
        cd = lift.CD0 + lift.k * cl**2
        cm = lon.Cm0 + lon.Cm_alpha * a + lon.Cm_delta_e * de + lon.Cm_q * q_hat
        return [cl + cd * math.tan(a + lift.thrust_angle) - need, cm]

    sol = root(f, [0.05, 0.0], method="hybr", tol=1e-14)
    assert np.max(np.abs(f(sol.x))) < 1e-14  # residuals of order-1 equations
    return sol.x


@pytest.mark.parametrize("n", [1.0, 2.0, 0.5])
@pytest.mark.parametrize("case", CASES)
def test_alpha_and_elevator_solve_lift_and_moment_together(tmp_path, case, n):
    """Against the two equations solved together numerically, to 1e-10 rad (the solvers' 1e-15
    tolerance on residuals of order 1, and the bisection's last-double trim)."""
    ac = _aircraft(tmp_path, case)
    d, t = _at(ac, n)
    alpha, de = _independent_trim(ac, n)
    assert d.alpha_e == pytest.approx(alpha, abs=1e-10)
    assert t.delta_e == pytest.approx(de, abs=1e-10)


@pytest.mark.parametrize("n", [1.0, 2.5])
@pytest.mark.parametrize("trimmed", [True, False], ids=["trimmed", "stated_alpha"])
@pytest.mark.parametrize("case", CASES)
def test_elevator_per_g_is_the_slope_of_the_trim(tmp_path, case, trimmed, n):
    """Central differences of delta_e_trim(n) and alpha_e(n), h = 1e-4: truncation O(h^2), about
    1e-9 of these nearly linear trims, and round-off 1e-16/h; tolerance 1e-7 relative. With a
    stated alpha the trim moves it (alpha_stated + alpha_lift(n) - alpha_lift(1)): the same
    slopes. The instance: nt33a.yaml with Cm0 0.05 read -5.26 deg/g against -5.52."""
    ac = _aircraft(tmp_path, case, trimmed)
    h = 1e-4
    (d_lo, t_lo), (d_hi, t_hi) = _at(ac, n - h), _at(ac, n + h)
    _d, t = _at(ac, n)
    fd_de = (t_hi.delta_e - t_lo.delta_e) / (2 * h)
    fd_alpha = (d_hi.alpha_e - d_lo.alpha_e) / (2 * h)
    assert t.delta_e_per_g == pytest.approx(fd_de, rel=1e-7)
    assert t.alpha_per_g == pytest.approx(fd_alpha, rel=1e-7)


def test_the_instance_prints_the_slope(tmp_path):
    """fm modes shows d(delta_e)/dn = (delta_e(1.01) - delta_e(1))/0.01 to its O(h) error."""
    ac = _aircraft(tmp_path, "cm0", trimmed=False)
    (_d0, t0), (_d1, t1) = _at(ac, 1.0), _at(ac, 1.01)
    slope = math.degrees((t1.delta_e - t0.delta_e) / 0.01)
    assert math.degrees(t0.delta_e_per_g) == pytest.approx(slope, rel=1e-3)
    assert math.degrees(t0.delta_e_per_g) == pytest.approx(-5.415, abs=5e-4)


@pytest.mark.parametrize("case", CASES)
def test_the_lateral_axis_uses_the_same_alpha(tmp_path, case):
    ac = _aircraft(tmp_path, case)
    for n in (1.0, 3.0):
        spec = ac.condition.replace(load_factor=n)
        lat = fm.derivatives(ac, spec)
        lon = L.derivatives(ac, spec)
        assert lat.alpha == lon.alpha_e
        assert lat.alpha == pytest.approx(_independent_trim(ac, n)[0], abs=1e-10)
    # the modes follow: the same lateral analysis as at that alpha stated
    stated = ac.with_condition(ac.condition.updated(alpha=float(lat.alpha), load_factor=3.0))
    a = [m.root for m in fm.modes(ac, spec).modes]
    b = [m.root for m in fm.modes(stated).modes]
    assert np.max(np.abs(np.array(a) - np.array(b))) <= 1e-12 * max(abs(z) for z in a)


def test_without_cm0_the_trim_is_the_lift_models_alone(tmp_path):
    """No Cm0: no elevator to trim, alpha_e from the lift section as before (CL_delta_e not in
    it), delta_e_trim None."""
    ac = _variant(tmp_path, NT33A, trimmed=True)
    d, t = _at(ac, 2.0)
    lift = ac.lift
    need = 2.0 * ac.mass.m * d.g / (d.qbar * d.S)
    cl = lift.CL0 + lift.CL_alpha * d.alpha_e
    assert cl + lift.CD0 * math.tan(d.alpha_e) == pytest.approx(need, rel=1e-14)
    assert t.delta_e is None


def test_without_the_lift_model_the_per_g_is_the_textbook_cramer_form(nt33a):
    """elevator_trim without the lift model: CL_alpha da + CL_de dde = CW - CL_q q_hat,
    Cm_alpha da + Cm_de dde = -Cm_q q_hat (the thrust's normal force left out), by solve."""
    d = L.derivatives(nt33a)
    m = nt33a.longitudinal
    t = L.elevator_trim(m, d)
    CW = d.m * d.g / (d.qbar * d.S)
    gh = d.g * d.c / (2 * d.V**2)
    M = np.array([[d.CL_alpha, m.CL_delta_e], [m.Cm_alpha, m.Cm_delta_e]])
    da, dde = np.linalg.solve(M, [CW - m.CL_q * gh, -m.Cm_q * gh])
    assert (t.delta_e_per_g, t.alpha_per_g) == (pytest.approx(dde), pytest.approx(da))
    with_thrust = L.elevator_trim(m, d, nt33a.lift)
    # the thrust's normal force D tan(alpha) stiffens the lift equation by CD / cos^2(alpha)
    ratio = (d.CL_alpha + d.CD_e / math.cos(d.alpha_e) ** 2) / d.CL_alpha
    assert abs(with_thrust.alpha_per_g) < abs(t.alpha_per_g)
    assert t.alpha_per_g / with_thrust.alpha_per_g == pytest.approx(ratio, rel=2e-2)


def test_the_docs_figures_of_the_nt33a(nt33a):
    """docs/model.md: "dδe/dn −5.415 deg/g against the textbook −5.524", "by 2.6 %"."""
    text = " ".join((ROOT / "docs" / "model.md").read_text().split())
    assert "(dδe/dn −5.415 deg/g against the textbook −5.524)" in text
    d = L.derivatives(nt33a)
    with_thrust = math.degrees(L.elevator_trim(nt33a.longitudinal, d, nt33a.lift).delta_e_per_g)
    textbook = math.degrees(L.elevator_trim(nt33a.longitudinal, d).delta_e_per_g)
    assert (round(with_thrust, 3), round(textbook, 3)) == (-5.415, -5.524)
    assert "stiffens the lift equation by 2.6 %" in text
    assert round(100 * d.CD_e / nt33a.lift.CL_alpha, 1) == 2.6
