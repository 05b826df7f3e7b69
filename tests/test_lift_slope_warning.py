"""A longitudinal derivative section that contradicts the lift section (issue #21, item 1.5).

With ``CL_alpha: 2.0`` in tests/data/nt33a_derivatives.yaml, alpha_e was trimmed from the lift
section while the small-perturbation model took the CL_alpha its Z_w implies (about 5.2), with no
word. Rule: beyond 1 % (the rounding of three-digit tables is a few 0.1 %) a located warning at
the lift section's slope names the derivative; the trim (alpha_e, delta_e_trim, d(alpha)/dn,
d(delta_e)/dn) follows the lift section, the small-perturbation model (A, modes, n/alpha, CAP,
margins) the derivatives (docs/model.md).
"""

from __future__ import annotations

import pytest

import flightmech as fm
from flightmech import longitudinal as L
from flightmech.loader_longitudinal import LIFT_SLOPE_TOLERANCE

from .conftest import NT33A, ROOT, run_fm

DIMENSIONAL = ROOT / "tests" / "data" / "nt33a_derivatives.yaml"
IMPLIED = 5.216166644087405  # -Z_w m V/(q S) - CD of the file's Table II-3 Z_w


def _file(tmp_path, old, new):
    text = DIMENSIONAL.read_text()
    assert old in text
    path = tmp_path / "slope.yaml"
    path.write_text(text.replace(old, new))
    return path


def _slope_warnings(ac):
    return [w for w in ac.warnings if "lift-curve slope" in w.message]


@pytest.mark.parametrize("slope", [2.0, 5.30, 5.10, 8.0])
def test_a_contradicting_slope_is_warned_at_its_place(tmp_path, slope):
    path = _file(tmp_path, "  CL_alpha: 5.22", f"  CL_alpha: {slope}")
    ac = fm.load(path)
    (w,) = _slope_warnings(ac)
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "CL_alpha:" in t)
    zw = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "Z_w:" in t)
    assert (w.severity, w.path, w.file, w.line, w.column) == (
        "warning",
        "lift.CL_alpha",
        str(path),
        line,
        13,
    )
    assert "within 1% of 5.216" in w.message and f"Z_w at line {zw}" in w.message
    assert f"got {slope:.4g}" in w.message
    run = run_fm("modes", path)
    assert run.code == 0
    assert f"{path}:{line}:13: warning: lift.CL_alpha: lift-curve slope differs" in run.err


@pytest.mark.parametrize("slope", [5.22, 5.24, 5.19])
def test_rounding_differences_are_silent(tmp_path, slope):
    """Within 1 % of the implied 5.216: silent (5.24 is 0.46 % away)."""
    assert abs(slope - IMPLIED) <= LIFT_SLOPE_TOLERANCE * slope
    ac = fm.load(_file(tmp_path, "  CL_alpha: 5.22", f"  CL_alpha: {slope}"))
    assert _slope_warnings(ac) == []


def test_a_fitted_lift_curve_is_checked_too(tmp_path):
    """lift: {alpha_1g: ...} fits CL_alpha = m g/(q S alpha_1g): 1 deg gives about 47."""
    path = _file(tmp_path, "  CL_alpha: 5.22\n  CL0: 0.6126", "  alpha_1g: 1 deg")
    (w,) = _slope_warnings(fm.load(path))
    assert w.path == "lift.alpha_1g" and "expected lift.alpha_1g to give a CL_alpha" in w.message


def test_coefficient_files_have_one_slope():
    assert _slope_warnings(fm.load(NT33A)) == []
    assert _slope_warnings(fm.load(DIMENSIONAL)) == []


def test_which_figure_uses_which_slope(tmp_path):
    """With lift.CL_alpha 2.0 (and Cm0, so that the trim solves lift and moment): d(alpha)/dn
    is the slope of the trim (the lift section's 2.0, checked by central differences,
    h = 1e-4, 1e-7 relative: truncation O(h^2)), n/alpha the derivatives' CL_alpha q S/(m g)."""
    path = _file(tmp_path, "  CL_alpha: 5.22", "  CL_alpha: 2.0")
    path.write_text(path.read_text().replace("longitudinal:\n", "longitudinal:\n  Cm0: 0.05\n"))
    ac = fm.load(path)
    d = L.derivatives(ac)
    t = L.elevator_trim(ac.longitudinal, d, ac.lift)
    assert d.CL_alpha == pytest.approx(IMPLIED, rel=1e-12)
    assert t.n_alpha == pytest.approx(IMPLIED * d.qbar * d.S / (d.m * d.g), rel=1e-12)
    h = 1e-4
    lo = L.derivatives(ac, ac.condition.replace(load_factor=1 - h)).alpha_e
    hi = L.derivatives(ac, ac.condition.replace(load_factor=1 + h)).alpha_e
    assert t.alpha_per_g == pytest.approx((hi - lo) / (2 * h), rel=1e-7)
    dlo = L.derivatives(ac, ac.condition.replace(load_factor=1 - h))
    dhi = L.derivatives(ac, ac.condition.replace(load_factor=1 + h))
    de_lo = L.elevator_trim(ac.longitudinal, dlo, ac.lift).delta_e
    de_hi = L.elevator_trim(ac.longitudinal, dhi, ac.lift).delta_e
    assert t.delta_e_per_g == pytest.approx((de_hi - de_lo) / (2 * h), rel=1e-7)
