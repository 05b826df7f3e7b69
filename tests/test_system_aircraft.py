"""The linear-system layer reproduces today's lateral and longitudinal results on the bundled
aircraft and the edge cases: transfer functions, frequency responses and time responses, from
the axes' own A and B (built through the public API).

Tolerance: 1e-12 relative to the largest magnitude in each series (the spec's figure): both
sides are exact to rounding on the same matrices, by different routes (Cramer's rule on a
circle of another radius, residues from eigenvectors instead of the note's closed form).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import flightmech as fm
from flightmech.frequency import elevator_response
from flightmech.signals import custom_input, shaped_input
from flightmech.timeresp import custom_input as lateral_custom_input
from flightmech.transfer import INPUTS, OUTPUTS

from .conftest import ROOT
from .linsys_util import lateral_system, longitudinal_system, padded, relative

TOL = 1e-12
EDGE = sorted(p for p in (ROOT / "tests" / "edge_cases").glob("*.yaml") if p.stem != "no_trim")
CASES = [(name, None) for name in fm.bundled_aircraft()] + [("mirage.yaml", 4.0)]
CASES += [(str(p), None) for p in EDGE]
SHAPES = [
    ("step", {}),
    ("pulse", {"width": 1.25}),
    ("pulse-step", {"width": 1.0, "gap": 0.5}),
    ("doublet", {"width": 0.8, "gap": 0.3}),
]


def _load(name, load_factor):
    ac = fm.load(name)
    cond = None if load_factor is None else ac.condition.replace(load_factor=load_factor)
    return ac, cond


def _id(case):
    return f"{Path(case[0]).stem}" + ("" if case[1] is None else f"-n{case[1]:g}")


def _gains_equal(a: float, b: float, scale: float, ref=None) -> bool:
    """Equal infinite gains, or finite ones to 1e-12 of the largest finite gain of the set (a
    small gain such as the C182's p/delta_a, 1e-7 of the set's largest, is the cancellation of
    one determinant here and of the note's closed form there: 5e-11 of itself apart). With the
    reference transfer function, also within what coefficients equal to 1e-12 of their largest
    allow: G(0) = N(0)/D(0) moves by |G| (max|N|/|N(0)| + max|D|/|D(0)|) 1e-12 (a root near the
    origin, spiral_near_zero's 4e-9 max|s|, makes D(0) tiny beside the other coefficients)."""
    if math.isinf(a) and math.isinf(b):
        return True
    tol = TOL * scale
    if ref is not None and ref.numerator[-1] != 0 and ref.denominator[-1] != 0:
        n, d = np.abs(ref.numerator), np.abs(ref.denominator)
        tol = max(tol, TOL * abs(b) * (n.max() / n[-1] + d.max() / d[-1]))
    return abs(a - b) <= tol


def _scale(gains) -> float:
    finite = [abs(g) for g in gains if math.isfinite(g)]
    return max(finite) if finite else 0.0


@pytest.mark.parametrize("case", CASES, ids=_id)
def test_lateral_transfer_functions(case):
    ac, cond = _load(*case)
    sys = lateral_system(ac, cond)
    ts = fm.transfer_functions(ac, cond)
    scale = _scale(ts.static_gains.ravel())
    for o in OUTPUTS:
        for u in INPUTS:
            ref, mine = ts.tf(o, u), sys.transfer_function(o, u)
            assert relative(padded(mine.numerator, 4), ref.numerator) <= TOL, (o, u)
            assert relative(mine.denominator, ref.denominator) <= TOL
            assert _gains_equal(mine.static_gain, ref.static_gain, scale, ref), (o, u)
    # phi/delta_a has N0 = 0 exactly (no phi row in B): a quadratic, as the note's
    assert sys.transfer_function("phi", "delta_a").numerator.size <= 3


@pytest.mark.parametrize("case", CASES, ids=_id)
def test_lateral_frequency_responses(case):
    ac, cond = _load(*case)
    ref = fm.frequency_response(ac, cond)
    mine = lateral_system(ac, cond).frequency_response(ref.omega)
    finite = np.isfinite(ref.values)
    peak = np.max(np.abs(np.where(finite, ref.values, 0)), axis=0, keepdims=True)
    diff = np.abs(np.where(finite, mine.values - ref.values, 0))
    assert np.all(diff <= TOL * peak)
    both = np.isfinite(ref.phase)
    assert np.array_equal(both, np.isfinite(mine.phase))
    scale = np.max(np.abs(np.where(both, ref.phase, 0)), axis=0, keepdims=True)
    assert np.all(np.abs(np.where(both, mine.phase - ref.phase, 0)) <= TOL * np.maximum(scale, 1))


@pytest.mark.parametrize("case", CASES, ids=_id)
@pytest.mark.parametrize(("shape", "kw"), SHAPES, ids=[s for s, _ in SHAPES])
def test_lateral_time_responses(case, shape, kw):
    ac, cond = _load(*case)
    sys = lateral_system(ac, cond)
    for control in INPUTS:
        ref = fm.response(ac, cond, input=control, shape=shape, amplitude=0.01, **kw)
        sig = shaped_input(shape, control, 0.01, inputs=sys.inputs, **kw)
        mine = sys.response(sig, ref.t)
        assert mine.method == ("numerical" if ref.method == "numerical" else "modal")
        if ref.no_closed_form is not None:
            assert mine.no_closed_form.reason == ref.no_closed_form.reason
        roots = np.abs(sys.poles())
        # a root near the origin (spiral_near_zero: 4e-9 of max|s|): both closed forms add
        # terms of size 1/|s| that cancel back to the response, leaving rounding of
        # 1e-17 to 1e-16 max|s|/|s| of it (measured 1.3e-8 for the note's form, 4.4e-8 for the
        # modal one, the lateral ORIGIN_TOL's reasoning); each is held to 1e-15 max|s|/|s|
        # against the matrix exponential, which both compute alike (1e-12)
        bound = max(TOL, 1e-15 * roots.max() / roots.min())
        for i in range(4):
            if bound > TOL and ref.method != "numerical":
                assert relative(mine.x_numerical[i], ref.x_numerical[i]) <= TOL
                assert relative(mine.x[i], mine.x_numerical[i]) <= bound, (control, OUTPUTS[i])
                assert relative(ref.x[i], ref.x_numerical[i]) <= bound
            else:
                assert relative(mine.x[i], ref.x[i]) <= TOL, (control, OUTPUTS[i])
        np.testing.assert_array_equal(mine.u, ref.u)


def test_lateral_custom_input():
    ac = fm.load("airbus.yaml")
    sys = lateral_system(ac)
    times = [0.0, 0.4, 0.4, 1.3, 2.0, 2.0, 5.55]
    values = [
        [0.0, 0.0],
        [0.01, -0.004],
        [-0.01, 0.0],
        [0.002, 0.003],
        [0.0, 0.0],
        [0.005, 0],
        [0, 0],
    ]
    ref = fm.response(ac, shape="custom", signal=lateral_custom_input(times, values), dt=0.007)
    mine = sys.response(custom_input(sys.inputs, times, values), ref.t)
    for i in range(4):
        assert relative(mine.x[i], ref.x[i]) <= TOL


def test_longitudinal_transfer_functions_with_gamma_and_n_z():
    nt = fm.load("nt33a.yaml")
    sys = longitudinal_system(nt)
    ts = fm.longitudinal_transfer_functions(nt)
    scale = _scale([math.inf if f.gain is None else f.gain for f in ts.functions])
    for f in ts.functions:
        mine = sys.transfer_function(f.output, "delta_e")
        ref = np.asarray(f.numerator)
        size = max(ref.size, mine.numerator.size)
        assert relative(padded(mine.numerator, size), padded(ref, size)) <= TOL, f.output
        assert relative(mine.denominator, np.asarray(ts.denominator)) <= TOL
        gain = math.inf if f.gain is None else f.gain
        assert _gains_equal(mine.static_gain, gain, scale), f.output
    # n_z = (V/g) s gamma: a D term (degree 4 numerator over the quartic)
    assert sys.transfer_function("n_z", "delta_e").numerator.size == 5
    assert sys.D[sys.index("outputs", "n_z"), 0] != 0


def test_longitudinal_frequency_response():
    nt = fm.load("nt33a.yaml")
    ref = elevator_response(nt)
    sys = longitudinal_system(nt)
    mine = sys.frequency_response(ref.omega)
    rows = [sys.index("outputs", o) for o in ref.outputs]
    values, phase = mine.values[:, rows, :], mine.phase[:, rows, :]
    peak = np.max(np.abs(ref.values), axis=0, keepdims=True)
    assert np.all(np.abs(values - ref.values) <= TOL * peak)
    scale = np.maximum(np.max(np.abs(ref.phase), axis=0, keepdims=True), 1)
    assert np.all(np.abs(phase - ref.phase) <= TOL * scale)


@pytest.mark.parametrize(("shape", "kw"), SHAPES, ids=[s for s, _ in SHAPES])
def test_longitudinal_time_responses(shape, kw):
    nt = fm.load("nt33a.yaml")
    ref = fm.longitudinal_response(nt, shape=shape, amplitude=math.radians(-1), **kw)
    sys = longitudinal_system(nt)
    sig = shaped_input(shape, "delta_e", math.radians(-1), inputs=sys.inputs, **kw)
    mine = sys.response(sig, ref.t)
    assert mine.method == "modal" and mine.agrees
    for k, series in ref.outputs.items():
        assert relative(mine.output(k), series) <= TOL, k
        assert relative(mine.y_numerical[sys.index("outputs", k)], ref.numerical[k]) <= TOL, k
