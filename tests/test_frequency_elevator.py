"""Frequency responses of the elevator transfer functions (``fm tf FILE --input elevator
--frequency``, ``--bode``; :func:`flightmech.frequency.elevator_response`): the closed-form
numerators over the quartic against C (jw I - A)^-1 B of the longitudinal state matrix and
against python-control, the DC gains against the static gains of ``fm tf --input elevator``."""

from __future__ import annotations

import csv
import io
import json

import numpy as np
import pytest

import flightmech as fm
from flightmech.frequency import elevator_response, log_frequencies
from flightmech.longitudinal import STATES
from flightmech.longitudinal import derivatives as long_derivatives

from .conftest import run_fm

control = pytest.importorskip("control")

W = log_frequencies(0.01, 100.0, 400)


def test_closed_form_against_state_space_and_python_control(nt33a):
    fr = elevator_response(nt33a, omega=W)
    assert fr.inputs == ("delta_e",) and fr.outputs[:4] == ("u", "alpha", "theta", "q")
    assert fr.check_error <= 1e-10  # the two routes, rounding apart
    np.testing.assert_allclose(fr.values, fr.values_state_space, rtol=1e-10, atol=0)
    d = long_derivatives(nt33a)
    A, B = np.asarray(d.state_matrix()), np.asarray(d.input_matrix())
    sys = control.ss(A, B, np.eye(4), np.zeros((4, 1)))
    ref = control.frequency_response(sys, W).complex  # (4, 1, W), states u, alpha, q, theta
    for i, out in enumerate(STATES):
        ours = fr.channel(out, "delta_e")
        np.testing.assert_allclose(ours, ref[i, 0], rtol=1e-9, atol=1e-12 * np.abs(ref[i, 0]).max())
    gamma = fr.channel("theta", "delta_e") - fr.channel("alpha", "delta_e")
    np.testing.assert_allclose(fr.channel("gamma", "delta_e"), gamma, rtol=1e-12)
    nz = float(d.V) / float(d.g) * 1j * W * gamma
    np.testing.assert_allclose(fr.channel("n_z", "delta_e"), nz, rtol=1e-10)


def test_phase_is_the_argument_and_continuous(nt33a):
    fr = elevator_response(nt33a, omega=W)
    arg = np.angle(fr.values)
    turns = (fr.phase - arg) / (2 * np.pi)
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-9)
    assert np.max(np.abs(np.diff(fr.phase_deg, axis=0))) < 30  # no 360-degree jumps


def test_dc_gain_is_the_static_gain(nt33a):
    fr = elevator_response(nt33a, omega=[1e-7])
    ets = fm.longitudinal_transfer_functions(nt33a)
    for i, f in enumerate(ets.functions):
        if f.gain is not None and f.gain != 0:
            assert fr.values[0, i, 0].real == pytest.approx(f.gain, rel=1e-5), f.output
    assert fr.short_period_omega_n == pytest.approx(1.5951, abs=5e-5)  # docs/reference-cases, R9
    assert fr.phugoid_omega_n == pytest.approx(0.17193, abs=5e-6)


def test_cli_frequency_csv_json_and_bode(tmp_path, nt33a):
    elevator = ("tf", "nt33a.yaml", "--input", "elevator")
    r = run_fm(*elevator, "--frequency", "0.01:100:400", "-f", "csv")
    assert r.code == 0, r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert len(rows) == 400 * 6 and {row["input"] for row in rows} == {"delta_e"}
    j = json.loads(
        run_fm(
            "tf", "nt33a.yaml", "--input", "elevator", "--frequency", "0.1:10:5", "-f", "json"
        ).out
    )
    api = elevator_response(nt33a, omega=log_frequencies(0.1, 10.0, 5)).to_dict()
    assert j["channels"] == json.loads(json.dumps(api["channels"]))
    out = tmp_path / "bode.png"
    r = run_fm(*elevator, "--bode", str(out))
    assert r.code == 0, r.err
    assert out.stat().st_size > 50_000


def test_a_lateral_only_file_has_no_elevator_frequency_response():
    r = run_fm("tf", "mirage.yaml", "--input", "elevator", "--frequency", "0.1:10:5")
    assert r.code == 2 and "longitudinal section" in r.err
