"""Absurd trims and responses are said to be so (issue #21, item 1.7).

``fm modes c182.yaml -n 20`` trimmed alpha_e = 75.8 deg on a linear lift curve, and a held 2 deg
aileron step gave phi = -665 deg, without a word. Rules: the lateral analysis flags a trim outside
the lift model's range as the longitudinal one does (``ModeAnalysis.lift_range``, a warning); a
response whose perturbations leave the small-perturbation range (|beta|, |alpha| beyond 15 deg,
|phi|, |theta| beyond 60 deg) says so: a fact of the result, words in every format.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import flightmech as fm
from flightmech.perturbation import SMALL_PERTURBATION_LIMITS, beyond_range

from .conftest import NT33A, ROOT, run_fm

C182 = ROOT / "aircraft" / "c182.yaml"


# -- the trim outside the lift model's range -------------------------------------------------------


def _cl_e(ac, n):
    d = fm.derivatives(ac, ac.condition.replace(load_factor=n))
    return n * d.m * d.g / (d.qbar * ac.geometry.S)


@pytest.mark.parametrize(("n", "beyond"), [(1.0, False), (2.0, False), (20.0, True), (-8.0, True)])
def test_the_lateral_analysis_flags_the_lift_range(n, beyond):
    ac = fm.load(C182)
    res = fm.modes(ac, ac.condition.replace(load_factor=n))
    lr = res.lift_range
    cl = _cl_e(ac, n)
    alin = (cl - ac.lift.CL0) / ac.lift.CL_alpha  # the linear curve's alpha, by hand
    assert lr.CL_e == pytest.approx(cl, rel=1e-14) and lr.limit == "linear_alpha"
    assert lr.alpha_linear == pytest.approx(alin, rel=1e-13)
    assert lr.beyond is beyond is (abs(alin) > math.radians(15))
    run = run_fm("modes", C182, "-n", str(n))
    assert run.code == 0
    assert (
        "the lateral figures are those of the linear model outside its range" in run.err
    ) is beyond


def test_a_stated_cl_max_bounds_the_lateral_trim_too(tmp_path):
    text = C182.read_text()
    path = tmp_path / "clmax.yaml"
    path.write_text(text.replace("\nlift:\n", "\nlift:\n  CL_max: 1.2\n", 1))
    ac = fm.load(path)
    for n, beyond in ((1.0, False), (5.0, True)):
        lr = fm.modes(ac, ac.condition.replace(load_factor=n)).lift_range
        assert lr.limit == "CL_max" and lr.beyond is (_cl_e(ac, n) > 1.2) is beyond


@pytest.mark.parametrize("fmt", ["table", "json", "csv"])
def test_every_format_warns_and_json_carries_the_fact(fmt):
    run = run_fm("modes", C182, "-n", "20", "-f", fmt)
    assert run.code == 0 and "outside the lift model's range" in run.err
    if fmt == "json":
        lift = json.loads(run.out)["lift_range"]
        assert lift["beyond"] is True and lift["limit"] == "linear_alpha"
        assert math.degrees(lift["alpha_linear_rad"]) == pytest.approx(75.78, abs=0.01)


def test_both_axes_one_warning():
    run = run_fm("modes", NT33A, "-n", "4")
    warnings = [w for w in run.err.splitlines() if "lift model's range" in w]
    assert len(warnings) == 1 and "the lateral and longitudinal figures" in warnings[0]
    lon = run_fm("modes", NT33A, "-n", "4", "--axis", "longitudinal")
    assert "the longitudinal figures" in lon.err


def test_no_lift_model_no_range():
    ac = fm.load(ROOT / "tests" / "edge_cases" / "neutral_spiral.yaml")
    assert ac.lift is None and fm.modes(ac).lift_range is None
    path = ROOT / "tests" / "edge_cases" / "neutral_spiral.yaml"
    assert "lift_range" not in json.loads(run_fm("modes", path, "-f", "json").out)


# -- the small-perturbation range of a response ---------------------------------------------------


def test_beyond_range_of_a_constructed_series():
    t = np.linspace(0.0, 1.0, 11)
    rows = np.zeros((4, 11))
    rows[0] = np.linspace(0, 2.0, 11)  # phi: beyond 60 deg (1.047 rad) from t = 0.6
    rows[1] = -np.radians(16.0) * (t > 0.35)  # beta: -16 deg from t = 0.4
    rows[2] = 100.0  # p: no bound
    got = beyond_range(("phi", "beta", "p", "r"), rows, t)
    assert [e.output for e in got] == ["phi", "beta"]
    assert (got[0].first_time, got[0].peak) == (t[6], 2.0)
    assert got[1].first_time == pytest.approx(0.4) and got[1].peak == -np.radians(16.0)
    assert got[0].limit == SMALL_PERTURBATION_LIMITS["phi"] == math.radians(60)
    assert beyond_range(("phi",), {"phi": np.radians([59.9, -59.9])}, [0, 1]) == ()


def test_a_held_aileron_step_is_flagged_where_phi_leaves_the_range():
    ac = fm.load(C182)
    r = fm.response(ac, input="aileron", amplitude="2 deg", duration=60)
    (e,) = r.beyond
    phi = r.x[0]
    first = r.t[np.argmax(np.abs(phi) > math.radians(60))]
    assert (e.output, e.first_time, e.peak) == ("phi", first, phi[np.argmax(np.abs(phi))])
    short = fm.response(ac, input="aileron", amplitude="2 deg", duration=2)
    assert short.beyond == ()  # inside the range for the first seconds


@pytest.mark.parametrize("fmt", ["table", "csv", "json"])
@pytest.mark.parametrize(
    "args",
    [
        ["-i", "aileron", "--amplitude", "2deg", "--duration", "60s"],
        ["-i", "elevator", "--amplitude", "-20deg", "--duration", "30s"],
    ],
    ids=["aileron", "elevator"],
)
def test_every_response_format_warns(args, fmt):
    path = C182 if args[1] == "aileron" else NT33A
    run = run_fm("response", path, *args, "-f", fmt)
    assert run.code == 0, run.err
    assert "outside the small-perturbation range of the linear model" in run.err
    if fmt == "json":
        beyond = json.loads(run.out)["beyond_range"]
        outputs = {b["output"] for b in beyond}
        assert outputs == ({"phi"} if args[1] == "aileron" else {"alpha", "theta"})


def test_a_small_response_says_nothing():
    run = run_fm("response", ROOT / "aircraft" / "airbus.yaml", "-i", "aileron")
    assert run.code == 0 and "small-perturbation" not in run.err
    data = json.loads(
        run_fm("response", ROOT / "aircraft" / "airbus.yaml", "-i", "aileron", "-f", "json").out
    )
    assert data["beyond_range"] == []


def test_a_lateral_sweep_flags_the_points_beyond_the_lift_range():
    """The sweep's points have the single analysis's flags (c182: n = 10.5 and 20 of 1:20:3)."""
    ac = fm.load(C182)
    ns = [1.0, 10.5, 20.0]
    single = [fm.modes(ac, ac.condition.replace(load_factor=n)).lift_range.beyond for n in ns]
    assert single == [False, True, True]
    table = run_fm("sweep", C182, "-n", "1:20:3")
    text = " ".join(table.out.split())
    assert "lift: 2 of 3 points outside the lift model's range" in text
    assert "the lateral figures there are those of the linear model" in text
    summary = json.loads(run_fm("sweep", C182, "-n", "1:20:3", "-f", "json").out)["summary"]
    lift = summary["lift_range"]
    assert (lift["points_beyond"], lift["first_beyond"], lift["last_beyond"]) == (
        2,
        {"load_factor": 10.5},
        {"load_factor": 20.0},
    )
    assert lift["CL_e_max"] == pytest.approx(_cl_e(ac, 20.0), rel=1e-12)
    inside = json.loads(run_fm("sweep", C182, "-n", "1:2:3", "-f", "json").out)["summary"]
    assert inside["lift_range"]["points_beyond"] == 0


def test_the_docs_example_of_the_warning_is_what_fm_prints():
    """docs/transfer.md quotes the warning of `fm response mirage.yaml -i aileron`."""
    import re

    text = " ".join((ROOT / "docs" / "transfer.md").read_text().split())
    quoted = re.search(r"`(warning: response: φ reaches [^`]*)`", text).group(1)
    head, tail = quoted.split("(…)")
    run = run_fm("response", ROOT / "aircraft" / "mirage.yaml", "-i", "aileron")
    (line,) = run.err.splitlines()
    assert line.startswith(head) and line.endswith(tail)
