"""Each axis as a LinearSystem (``lateral.system``, ``longitudinal.system``): the states and
inputs of its matrices, and the accelerometer outputs checked by independent routes.

* n_y at the c.g. against the kinematics of the sideslip row: g n_y = V (beta' - sin(alpha) p
  + cos(alpha) r) - g cos(theta) phi (the A and B rows, not the side forces the C row is built
  from);
* n_z at the c.g. against g n_z = V (q - alpha'), alpha' integrated numerically over a short
  step response (a route through the time response, not the C row);
* a station's load factor against the rigid-body acceleration a_cg + omega' x rho + omega x
  (omega x rho) evaluated with numpy's cross products at a small perturbation, its change divided
  by the perturbation (the terms linear in it; 1e-6 relative: the perturbation's own square).
"""

from __future__ import annotations

import numpy as np
import pytest

import flightmech as fm
from flightmech import lateral, longitudinal

from .conftest import AIRCRAFT

LATERAL_FILES = sorted(p.name for p in AIRCRAFT.glob("*.yaml"))
STATION = (6.0, -1.5)  # 6 m ahead of the c.g., 1.5 m above it


def _lateral(name: str, n: float):
    ac = fm.load(name)
    return fm.derivatives(ac, ac.condition.replace(load_factor=n))


@pytest.mark.parametrize("n", [1.0, 2.5])
@pytest.mark.parametrize("name", LATERAL_FILES)
def test_lateral_system_is_the_axis_matrices_with_n_y(name, n):
    d = _lateral(name, n)
    sys = lateral.system(d, station=STATION)
    assert [s.name for s in sys.states] == ["phi", "beta", "p", "r"]
    assert [s.name for s in sys.inputs] == ["delta_a", "delta_r"]
    assert np.array_equal(sys.A, d.state_matrix()) and np.array_equal(sys.B, d.input_matrix())
    rng = np.random.default_rng(1)
    x, u = rng.normal(size=4), rng.normal(size=2)
    y = sys.C @ x + sys.D @ u
    assert np.array_equal(y[:4], x)
    V, g, a, th = (float(v) for v in (d.V, d.g, d.alpha, d.theta))
    beta_dot = sys.A[1] @ x + sys.B[1] @ u
    kinematic = (V * (beta_dot - np.sin(a) * x[2] + np.cos(a) * x[3]) - g * np.cos(th) * x[0]) / g
    assert y[4] == pytest.approx(kinematic, rel=1e-12, abs=1e-12 * np.abs(kinematic).max())


def _rigid(omega, omega_dot, rho) -> np.ndarray:
    return np.cross(omega_dot, rho) + np.cross(omega, np.cross(omega, rho))


@pytest.mark.parametrize("n", [1.0, 3.0, -1.0])
def test_lateral_station_is_the_rigid_body_acceleration(n):
    d = _lateral("mirage.yaml", n)
    sys = lateral.system(d, station=STATION)
    rho = np.array([STATION[0], 0.0, STATION[1]])
    g, q_e = float(d.g), float(d.q_e)
    rng = np.random.default_rng(2)
    x, u = rng.normal(size=4), rng.normal(size=2)
    eps = 1e-6
    xdot = sys.A @ x + sys.B @ u
    trim = _rigid(np.array([0.0, q_e, 0.0]), np.zeros(3), rho)[1]
    moved = _rigid(
        np.array([eps * x[2], q_e, eps * x[3]]), eps * np.array([xdot[2], 0.0, xdot[3]]), rho
    )[1]
    y = sys.C @ x + sys.D @ u
    expected = y[4] + (moved - trim) / eps / g
    assert y[5] == pytest.approx(expected, rel=1e-6)


def test_longitudinal_system_is_the_axis_matrices_with_gamma_and_n_z():
    ac = fm.load("nt33a.yaml")
    d = fm.longitudinal_derivatives(ac, ac.condition.replace(load_factor=2.0))
    sys = longitudinal.system(d, station=STATION)
    assert [s.name for s in sys.states] == ["u", "alpha", "q", "theta"]
    assert [s.name for s in sys.outputs][4:] == ["gamma", "n_z", "n_z_station"]
    assert np.array_equal(sys.A, d.state_matrix()) and np.array_equal(sys.B, d.input_matrix())
    # n_z = (V/g)(q - alpha') through the step response: alpha' by a central difference of the
    # numerically integrated alpha (the matrix-exponential route), against the n_z output
    from flightmech.lti_response import numerical
    from flightmech.signals import shaped_input

    signal = shaped_input("step", "delta_e", 0.01, inputs=sys.inputs)
    t = np.linspace(0.0, 2.0, 2001)
    X = numerical(sys.A, sys.B, signal, t)
    h = t[1] - t[0]
    alpha_dot = (X[1, 2:] - X[1, :-2]) / (2 * h)
    V, g = float(d.V), float(d.g)
    nz = (V / g) * (X[2, 1:-1] - alpha_dot)
    y = sys.C @ X[:, 1:-1] + sys.D @ np.full((1, t.size - 2), 0.01)
    assert np.max(np.abs(y[5] - nz)) <= 1e-5 * np.max(np.abs(nz))  # the difference's h^2 error
    assert np.allclose(y[4], X[3, 1:-1] - X[1, 1:-1], rtol=0, atol=1e-15)


@pytest.mark.parametrize("n", [1.0, 2.0])
def test_longitudinal_station_is_the_rigid_body_acceleration(n):
    ac = fm.load("nt33a.yaml")
    d = fm.longitudinal_derivatives(ac, ac.condition.replace(load_factor=n))
    sys = longitudinal.system(d, station=STATION)
    a = float(d.condition.alpha)
    xb, zb = STATION
    rho = np.array([xb * np.cos(a) + zb * np.sin(a), 0.0, -xb * np.sin(a) + zb * np.cos(a)])
    g, q_e = float(d.g), float(d.q_e)
    rng = np.random.default_rng(3)
    x, u = rng.normal(size=4), rng.normal(size=1)
    eps = 1e-6
    q_dot = sys.A[2] @ x + sys.B[2] @ u
    trim = _rigid(np.array([0.0, q_e, 0.0]), np.zeros(3), rho)[2]
    moved = _rigid(np.array([0.0, q_e + eps * x[2], 0.0]), np.array([0.0, eps * q_dot, 0.0]), rho)
    y = sys.C @ x + sys.D @ u
    expected = y[5] - (moved[2] - trim) / eps / g  # z down: an upward load factor is -a_z
    assert y[6] == pytest.approx(expected, rel=1e-6)


def test_a_system_is_one_condition():
    ac = fm.load("mirage.yaml")
    d = fm.derivatives(ac, ac.condition.replace(load_factor=np.array([1.0, 2.0])))
    with pytest.raises(fm.AnalysisError):
        lateral.system(d)
