"""Transfer functions (note 001 §7, docs/model.md §5 and R6): closed forms, Cramer's rule, factors.

Tolerances: docs/reference-cases.md, case R6's computed values are given to 5 significant digits
from the printed
derivative list at V = 242.5 m/s; the bundled mirage.yaml takes V = 242.54 m/s from the ISA
(correction 9), which moves the g/V terms by 0.02 %. Against the verified values we use 0.1 %
(rel 1e-3); against the seed's printed table 1 % (docs/reference-cases.md: "seed table agrees within
1 %
except where marked").
"""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest
from flightmech_cli.commands.tf_render import factored_denominator, polynomial_text, reading_text

from flightmech.errors import AnalysisError
from flightmech.lateral import primed_derivatives
from flightmech.loader import load_aircraft
from flightmech.transfer import (
    INPUTS,
    OUTPUTS,
    Cancellation,
    characteristic_polynomial_cramer,
    closed_form_intermediates,
    numerators_closed_form,
    numerators_cramer,
    transfer_functions,
    transfer_set,
)

from .conftest import AIRBUS, MIRAGE, run_fm

# docs/reference-cases.md, case R6, numerators N0..N3 (computed), columns phi, beta, p, r for
# delta_a then delta_r
R6_NUMERATORS = {
    "delta_a": {
        "phi": (0.0, -85.610, -69.184, -554.47),
        "beta": (2.7039e-3, -3.1556, -2.8218, -2.2298),
        "p": (-85.438, -68.868, -551.98, 1.4733),
        "r": (-2.5631, -4.7188, -37.107, -21.961),
    },
    "delta_r": {
        "phi": (0.0, 4.1668, 2.0283, -18.755),
        "beta": (2.0279e-2, 3.8080, 5.6108, 0.064863),
        "p": (4.4001, 2.4138, -18.625, 0.051018),
        "r": (-3.4773, -5.7462, -1.9375, -0.76048),
    },
}

# note 001 §7, the seed's printed numerator table (as printed; r/delta_r N3 is correction 6)
SEED_NUMERATORS = {
    "delta_a": {
        "phi": (0.0, -85.610, -69.182, -554.39),
        "beta": (2.7039e-3, -3.1362, -2.8087, -2.2294),
        "p": (-85.438, -68.867, -551.92, 1.4678),
        "r": (-2.5631, -4.7188, -36.979, -21.954),
    },
    "delta_r": {
        "phi": (0.0, 4.1676, 2.0301, -18.651),
        "beta": (2.0279e-2, 3.8071, 5.6104, 6.4899e-2),
        "p": (4.4001, 2.4143, -18.522, 5.0559e-2),
        "r": (-3.4773, -5.7463, -1.9263, -7.5621e-2),
    },
}


@pytest.fixture(scope="module")
def mirage_tf():
    return transfer_functions(load_aircraft(MIRAGE).aircraft)


@pytest.fixture(scope="module")
def airbus_tf():
    return transfer_functions(load_aircraft(AIRBUS).aircraft)


def r6_printed_list(**over):
    """The R6 primed list as printed (corrections 6 applied), V 242.5, alpha = theta = 3.838 deg."""
    kw = dict(
        V=242.5,
        alpha=math.radians(3.838),
        Yv_beta=-0.16223,
        l_beta=-12.988,
        n_beta=5.9807,
        l_p=-1.531,
        n_p=4.6235e-3,
        l_r=0.24042,
        n_r=-0.6362,
        l_delta_a=-85.438,
        n_delta_a=-2.5631,
        Yv_delta_a=2.7039e-3,
        l_delta_r=4.4001,
        n_delta_r=-3.4773,
        Yv_delta_r=2.0279e-2,
    )
    kw.update(over)
    return primed_derivatives(**kw)


# ---------------------------------------------------------------------------------------------
# R6 numerators
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("inp", INPUTS)
@pytest.mark.parametrize("out", OUTPUTS)
def test_r6_numerators_match_model(mirage_tf, out, inp):
    """docs/reference-cases.md, case R6 numerator table (verified values), rel 1e-3 (V 242.54 vs
    242.5)."""
    got = mirage_tf.tf(out, inp).numerator
    want = R6_NUMERATORS[inp][out]
    for k in range(4):
        if want[k] == 0.0:
            assert got[k] == 0.0  # N0 of phi is identically zero in the closed form
        else:
            assert got[k] == pytest.approx(want[k], rel=1e-3), f"{out}/{inp} N{k}"


@pytest.mark.parametrize("inp", INPUTS)
@pytest.mark.parametrize("out", OUTPUTS)
def test_r6_numerators_match_seed_table_within_1_percent(mirage_tf, out, inp):
    """note 001 §7 printed table within 1 %, except r/delta_r N3 (correction 6: -7.5621e-2 is
    -0.756, a digit lost)."""
    got = mirage_tf.tf(out, inp).numerator
    printed = SEED_NUMERATORS[inp][out]
    for k in range(4):
        if (out, inp, k) == ("r", "delta_r", 3):
            assert got[k] == pytest.approx(10 * printed[k], rel=1e-2)  # the misprint, x10
            assert got[k] != pytest.approx(printed[k], rel=0.5)
        elif printed[k] == 0.0:
            assert got[k] == 0.0
        else:
            assert got[k] == pytest.approx(printed[k], rel=1e-2), f"{out}/{inp} N{k}"


def test_r6_numerators_from_printed_list_at_v_242_5():
    """With the printed list itself (V 242.5) the verified table is reproduced to its digits."""
    ts = transfer_set(r6_printed_list())
    for inp in INPUTS:
        for out in OUTPUTS:
            got = ts.tf(out, inp).numerator
            for k, want in enumerate(R6_NUMERATORS[inp][out]):
                assert got[k] == pytest.approx(want, rel=2e-4, abs=1e-12), f"{out}/{inp} N{k}"


def test_r6_roll_factor(mirage_tf):
    """docs/reference-cases.md, case R6: omega_rho 2.5449, xi_rho 0.15877, omega_rho/omega_D 0.9711,
    xi_rho/xi_D
    0.9802 (5 and 4 printed digits: rel 2e-4 and 5e-4); printed seed 2.5448, 0.15878, 0.97136,
    0.98047 within 1 %."""
    rf = mirage_tf.roll_factor
    assert rf.omega_rho == pytest.approx(2.5449, rel=2e-4)
    assert rf.xi_rho == pytest.approx(0.15877, rel=2e-4)
    assert rf.omega_ratio == pytest.approx(0.9711, rel=5e-4)
    assert rf.xi_ratio == pytest.approx(0.9802, rel=5e-4)
    for got, printed in (
        (rf.omega_rho, 2.5448),
        (rf.xi_rho, 0.15878),
        (rf.omega_ratio, 0.97136),
        (rf.xi_ratio, 0.98047),
    ):
        assert got == pytest.approx(printed, rel=1e-2)
    gain_k = rf.K
    assert gain_k == pytest.approx(-85.610, rel=1e-3)
    assert rf.omega_D == pytest.approx(2.62064, rel=1e-4)
    assert rf.xi_D == pytest.approx(0.16198, rel=2e-4)
    assert rf.cancels is True
    assert rf.reading is Cancellation.NEARLY
    assert rf.deviation == pytest.approx(max(abs(rf.omega_ratio - 1), abs(rf.xi_ratio - 1)))
    assert "hardly excite the dutch roll" in reading_text(rf, mirage_tf)
    # the quadratic is the numerator: K (s^2 + 2 xi w s + w^2) = N1 s^2 + N2 s + N3
    n = mirage_tf.tf("phi", "delta_a").numerator
    assert rf.K * 2 * rf.xi_rho * rf.omega_rho == pytest.approx(n[2], rel=1e-12)
    assert rf.K * rf.omega_rho**2 == pytest.approx(n[3], rel=1e-12)


def test_r6_denominator_roots_and_factored_form(mirage_tf):
    """docs/reference-cases.md, case R6 roots (computed): -0.025088, -1.45538, -0.42448 +- 2.58604i
    (rel 1e-3)."""
    pat = mirage_tf.pattern
    assert pat.kind == "standard"
    assert complex(pat.spiral).real == pytest.approx(-0.025088, rel=1e-3)
    assert complex(pat.roll).real == pytest.approx(-1.45538, rel=1e-3)
    assert complex(pat.dutch_roll).real == pytest.approx(-0.42448, rel=1e-3)
    assert complex(pat.dutch_roll).imag == pytest.approx(2.58604, rel=1e-3)
    text = factored_denominator(mirage_tf)
    assert text.startswith("(s + 0.0250") and "(s + 1.455" in text and "(s^2 + 0.84" in text
    # the factors multiply back to D(s)
    a, b, z = complex(pat.spiral).real, complex(pat.roll).real, complex(pat.dutch_roll)
    prod = np.polymul(np.polymul([1, -a], [1, -b]), [1, -2 * z.real, abs(z) ** 2])
    np.testing.assert_allclose(prod, mirage_tf.denominator, rtol=1e-12, atol=1e-14)


def test_static_gains_are_n3_over_a4(mirage_tf):
    den = mirage_tf.denominator
    for f in mirage_tf.functions:
        assert f.static_gain == pytest.approx(f.numerator[3] / den[4], rel=1e-14)
        assert f.static_gain == pytest.approx(float(f(0.0).real), rel=1e-12)
    # docs/reference-cases.md, case R6: phi settles at -2211 deg per +1 deg of delta_a
    assert mirage_tf.tf("phi", "delta_a").static_gain == pytest.approx(-2211, rel=5e-4)


def test_zeros_are_roots_of_the_numerator(mirage_tf):
    for f in mirage_tf.functions:
        for z in f.zeros:
            assert (
                abs(np.polyval(f.numerator, z))
                <= 1e-9 * np.max(np.abs(f.numerator)) * max(1.0, abs(z)) ** 3
            )
    assert len(mirage_tf.tf("phi", "delta_a").zeros) == 2  # N0 = 0: a quadratic
    assert len(mirage_tf.tf("beta", "delta_a").zeros) == 3


# ---------------------------------------------------------------------------------------------
# The two routes
# ---------------------------------------------------------------------------------------------


def _random_derivatives(rng, *, same_angles=False):
    alpha = rng.uniform(-0.3, 0.4)
    theta = alpha if same_angles else alpha + rng.uniform(-0.3, 0.3)
    return primed_derivatives(
        V=rng.uniform(60, 600),
        alpha=alpha,
        theta=theta,
        q_e=rng.uniform(-0.2, 0.3),
        Yv_beta=-rng.uniform(0.01, 0.5),
        l_beta=-rng.uniform(0.5, 20),
        l_p=-rng.uniform(0.2, 4),
        l_r=rng.uniform(-1, 2),
        n_beta=rng.uniform(-1, 8),
        n_p=rng.uniform(-0.3, 0.3),
        n_r=-rng.uniform(0.05, 2),
        Yv_delta_a=rng.uniform(-0.01, 0.01),
        Yv_delta_r=rng.uniform(-0.05, 0.05),
        l_delta_a=-rng.uniform(1, 100),
        l_delta_r=rng.uniform(-5, 5),
        n_delta_a=rng.uniform(-5, 5),
        n_delta_r=-rng.uniform(0.5, 5),
    )


def test_closed_forms_equal_cramer_with_theta_ne_alpha_and_pitch_rate():
    """Correction 10's corrected closed forms equal Cramer's rule for any theta_e, alpha_e, q_e."""
    rng = np.random.default_rng(2024)
    for _ in range(200):
        d = _random_derivatives(rng)
        cf = numerators_closed_form(d)
        cr = numerators_cramer(d.state_matrix(), d.input_matrix())
        scale = np.max(np.abs(cf), axis=-1, keepdims=True)
        assert np.all(np.abs(cf - cr) <= 1e-10 * scale)


def _printed_p_N2(d):
    """The s-coefficient of the p numerator as the note prints it, with cos(theta_e)."""
    k = closed_form_intermediates(d)
    Y, Yd = d.Y_beta / d.V, np.array([d.Y_delta_a, d.Y_delta_r]) / d.V
    ld = np.array([d.l_delta_a, d.l_delta_r])
    qt = d.q_e * math.tan(d.theta)
    return (
        Yd * k["Q_rbeta"]
        - Y * k["Q_rdelta"]
        - math.cos(d.theta) * k["Q_betadelta"]  # printed; correction 10: cos(alpha_e)
        + qt * (Y * ld - Yd * d.l_beta - k["Q_rdelta"])
    )


def test_printed_p_form_fails_when_theta_ne_alpha():
    """docs/reference-cases.md, correction 10: the note's cos(theta_e) Q_betadelta in the p
    numerator (s term) is
    cos(alpha_e). With theta = alpha both read the same; with theta != alpha the printed one
    disagrees with Cramer's rule and the corrected one does not."""
    d = _random_derivatives(np.random.default_rng(7))
    assert abs(d.theta - d.alpha) > 1e-3
    cr = numerators_cramer(d.state_matrix(), d.input_matrix())
    assert not np.allclose(_printed_p_N2(d), cr[2, :, 2], rtol=1e-6)
    np.testing.assert_allclose(numerators_closed_form(d)[2, :, 2], cr[2, :, 2], rtol=1e-9)
    d2 = _random_derivatives(np.random.default_rng(7), same_angles=True)
    cr2 = numerators_cramer(d2.state_matrix(), d2.input_matrix())
    np.testing.assert_allclose(_printed_p_N2(d2), cr2[2, :, 2], rtol=1e-9)


def test_closed_forms_broadcast_over_a_sweep():
    """numerators_closed_form and numerators_cramer vectorise over arrays of conditions."""
    rng = np.random.default_rng(3)
    ds = [_random_derivatives(rng) for _ in range(5)]
    names = ("V", "alpha", "theta", "q_e", "l_beta", "l_p", "l_r", "n_beta", "n_p", "n_r")
    kw = {n: np.array([getattr(d, n) for d in ds]) for n in names}
    for n in ("Yv_beta", "Yv_delta_a", "Yv_delta_r"):
        kw[n] = np.array([getattr(d, n) for d in ds])
    for n in ("l_delta_a", "l_delta_r", "n_delta_a", "n_delta_r"):
        kw[n] = np.array([getattr(d, n) for d in ds])
    batch = primed_derivatives(**kw)
    cf = numerators_closed_form(batch)
    assert cf.shape == (5, 4, 2, 4)
    cr = numerators_cramer(batch.state_matrix(), batch.input_matrix())
    assert cr.shape == (5, 4, 2, 4)
    for i, d in enumerate(ds):
        np.testing.assert_allclose(cf[i], numerators_closed_form(d), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(cf, cr, rtol=1e-9, atol=1e-9 * np.max(np.abs(cf)))
    den = characteristic_polynomial_cramer(batch.state_matrix())
    for i, d in enumerate(ds):
        np.testing.assert_allclose(den[i], np.poly(d.state_matrix()), rtol=1e-10, atol=1e-12)


def test_cramer_equals_scipy_ss2tf(mirage_tf, airbus_tf):
    sig = pytest.importorskip("scipy.signal")
    for ts in (mirage_tf, airbus_tf):
        for j in range(2):
            num, den = sig.ss2tf(ts.A, ts.B, np.eye(4), np.zeros((4, 2)), input=j)
            np.testing.assert_allclose(den, ts.denominator, rtol=1e-10, atol=1e-13)
            np.testing.assert_allclose(num[:, 1:], ts.numerators_cramer[:, j], atol=1e-10)
            np.testing.assert_allclose(num[:, 1:], ts.numerators[:, j], atol=1e-10)


@pytest.mark.parametrize("name", ["mirage", "airbus"])
def test_transfer_functions_agree_with_python_control(name, mirage_tf, airbus_tf):
    """python-control (test extra): ss -> tf gives the same eight numerators and D(s)."""
    control = pytest.importorskip("control")
    ts = {"mirage": mirage_tf, "airbus": airbus_tf}[name]
    sys = control.ss(ts.A, ts.B, np.eye(4), np.zeros((4, 2)))
    G = control.ss2tf(sys)
    for i, out in enumerate(OUTPUTS):
        for j, inp in enumerate(INPUTS):
            num = np.asarray(G.num[i][j], dtype=float)
            den = np.asarray(G.den[i][j], dtype=float)
            # python-control may cancel nothing but can scale; normalise to a monic denominator
            num, den = num / den[0], den / den[0]
            f = ts.tf(out, inp)
            n = np.concatenate([np.zeros(4 - num.size), num]) if num.size < 4 else num[-4:]
            scale = np.max(np.abs(f.numerator))
            np.testing.assert_allclose(n, f.numerator, atol=1e-9 * scale, err_msg=f.name)
            np.testing.assert_allclose(den, f.denominator, rtol=1e-9, atol=1e-12)
            # frequency response at a few points
            for s in (0.1j, 1j, 2.6j, 10j):
                assert complex(G[i, j](s)) == pytest.approx(complex(f(s)), rel=1e-8)


def test_airbus_transfer_functions_and_reading(airbus_tf):
    """Airbus from the raw table (I_xz = 0): both routes agree; roots as docs/reference-cases.md,
    case R5's raw-table
    variant (-0.00459, -1.5002, -0.2474 +- 1.7836i, rel 1e-3)."""
    pat = airbus_tf.pattern
    assert pat.kind == "standard"
    assert complex(pat.spiral).real == pytest.approx(-0.00459, rel=2e-3)
    assert complex(pat.roll).real == pytest.approx(-1.5002, rel=1e-3)
    assert complex(pat.dutch_roll) == pytest.approx(complex(-0.2474, 1.7836), rel=1e-3)
    assert max(f.check_error for f in airbus_tf.functions) < 1e-12
    rf = airbus_tf.roll_factor
    assert rf.omega_ratio is not None and rf.xi_ratio is not None
    assert not rf.cancels and rf.reading is Cancellation.PARTLY
    assert "near 1" in reading_text(rf, airbus_tf)


def test_load_factor_4_keeps_both_routes_equal():
    """R7 (q_e != 0): the q_e parts of the closed forms are exercised; D(s) is R7's
    s^4 + 2.2962 s^3 + 10.455 s^2 + 12.073 s - 0.2191 to 1 % (from R6 through the q_e terms)."""
    ac = load_aircraft(MIRAGE).aircraft
    ts = transfer_functions(ac, ac.condition.updated(load_factor=4.0))
    d = ts.derivatives
    assert d.q_e == pytest.approx(0.1213, rel=1e-3)
    np.testing.assert_allclose(ts.denominator, [1, 2.2962, 10.455, 12.073, -0.2191], rtol=1e-2)
    assert complex(ts.pattern.spiral).real > 0  # unstable spiral, still the standard pattern
    assert max(f.check_error for f in ts.functions) < 1e-12


def test_non_standard_pattern_reading():
    """A four-real-root case (overdamped dutch roll): no dutch-roll pair, the ratios undefined."""
    d = primed_derivatives(
        V=100.0,
        alpha=0.05,
        Yv_beta=-0.37,
        l_beta=-5.482,
        l_p=-2.808,
        l_r=2.263,
        n_beta=-0.984,
        n_p=0.357,
        n_r=-0.115,
        Yv_delta_r=0.02,
        l_delta_a=-5,
        l_delta_r=1,
        n_delta_a=-0.2,
        n_delta_r=-2,
    )
    ts = transfer_set(d)
    assert ts.pattern.kind == "four_real"
    rf = ts.roll_factor
    assert rf.omega_D is None and rf.omega_ratio is None and rf.cancels is None
    assert rf.reading in (Cancellation.NO_DUTCH_ROLL, Cancellation.REAL_ZEROS)
    assert "no dutch-roll pair" in reading_text(rf, ts) or "real" in reading_text(rf, ts)


def test_check_failure_is_an_analysis_error(monkeypatch):
    """A disagreement between the routes is an error, not a footnote."""
    import flightmech.transfer as T

    real = T.numerators_closed_form
    monkeypatch.setattr(T, "numerators_closed_form", lambda d: real(d) * (1 + 1e-6))
    with pytest.raises(AnalysisError, match="numerator check failed"):
        T.transfer_set(r6_printed_list())


def test_polynomial_text():
    assert polynomial_text([1, 2.3294, 8.1611, 10.198, 0.25072]) == (
        "s^4 + 2.3294 s^3 + 8.1611 s^2 + 10.198 s + 0.25072"
    )
    assert polynomial_text([0, -85.61, -69.184, -554.47]) == "-85.61 s^2 - 69.184 s - 554.47"


# ---------------------------------------------------------------------------------------------
# CLI
# ---------------------------------------------------------------------------------------------


def test_cli_tf_table_prints_r6():
    r = run_fm("tf", "mirage.yaml")
    assert r.code == 0, r.err
    for text in ("-85.61", "-554.47", "2.5449", "0.15877", "0.97111", "0.98021", "factored"):
        assert text in r.out
    assert "Cramer's rule agree to" in r.out and "hardly excite the dutch roll" in r.out
    # the long parts only with --detail: the Cramer numerators and the intermediates
    assert "independent check" not in r.out and "Q_betadelta_a" not in r.out
    assert len(r.out.splitlines()) < 60
    d = run_fm("tf", "mirage.yaml", "--detail")
    assert d.code == 0, d.err
    assert "independent check" in d.out and "Q_betadelta_a" in d.out and "544.27" in d.out
    assert d.out.startswith(r.out.split("Numerators N0")[0])


def test_cli_tf_csv_rows_and_columns():
    r = run_fm("tf", "mirage.yaml", "--format", "csv")
    assert r.code == 0, r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert len(rows) == 8
    assert [(row["output"], row["input"]) for row in rows] == [
        (o, i) for o in OUTPUTS for i in INPUTS
    ]
    row = rows[0]
    for col in ("N0", "N1", "N2", "N3", "N0_cramer", "A4", "static_gain", "zero1_re"):
        assert col in row
    assert float(row["N3"]) == pytest.approx(-554.47, rel=1e-3)
    assert float(row["static_gain"]) == pytest.approx(-2211.5, rel=1e-4)
    assert float(rows[-1]["N3"]) == pytest.approx(-0.76048, rel=1e-3)


def test_cli_tf_json_and_load_factor():
    r = run_fm("tf", "mirage.yaml", "--load-factor", "4", "--format", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    den = data["denominator"]["coefficients"]
    assert den[4] == pytest.approx(-0.2191, rel=1e-2)
    assert data["denominator"]["pattern"] == "standard"
    assert data["denominator"]["spiral_1_s"]["re"] > 0  # the unstable spiral of R7
    assert np.asarray(data["numerators"]["closed_form"]).shape == (4, 2, 4)
    assert data["condition"]["load_factor"] == 4.0
    rf = data["roll_factor"]
    assert rf["omega_rho_rad_s"] > 0 and rf["reading"] in {c.value for c in Cancellation}
    assert [(f["output"], f["input"]) for f in data["functions"]] == [
        (o, i) for o in OUTPUTS for i in INPUTS
    ]
    assert "tables" not in data or not data["tables"]  # the JSON core is TransferSet.to_dict()


def test_cli_tf_bad_option_is_usage_error():
    r = run_fm("tf", "mirage.yaml", "--load-factor", "four")
    assert r.code == 2
    assert "--load-factor" in r.err


def test_cli_tf_aircraft_without_control_derivatives_warns():
    """mach2.yaml (R8) has no control derivatives: zero transfer functions, said on stderr."""
    r = run_fm("tf", "mach2.yaml", "--format", "csv")
    assert r.code == 0, r.err
    assert "no delta_a derivatives" in r.err and "no delta_r derivatives" in r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert all(float(row["N3"]) == 0.0 for row in rows)


@pytest.mark.parametrize("args", [("tf",), ("tf", "--detail"), ("response", "-i", "aileron")])
@pytest.mark.parametrize("name", ["mirage.yaml", "airbus.yaml", "mach2.yaml"])
def test_cli_tf_and_response_fit_80_columns(name, args, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    r = run_fm(args[0], name, *args[1:])
    assert r.code == 0, r.err
    assert max(len(line) for line in r.out.splitlines()) <= 80
