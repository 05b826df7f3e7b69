"""Monte Carlo over uncertain fields (flightmech.montecarlo): exactness at zero width, the same
numbers on any number of workers and on a Dask cluster, Level probabilities equal to a loop of
single-point analyses, a known distribution (the decoupled roll root s = l_p), 1/sqrt(N)
convergence, and bad input."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import flightmech as fm
from flightmech.errors import InputError
from flightmech.montecarlo import (
    Accumulator,
    monte_carlo,
    parse_distribution,
    plan_monte_carlo,
    ranks,
    spearman,
    wilson,
)
from flightmech.registry import PAIR_FIGURES

MIRAGE_NR = {"derivatives.n_r": "normal(-0.6362, 20%)", "derivatives.l_r": "normal(0.24042, 20%)"}

DECOUPLED = """\
name: decoupled
description: roll decoupled from sideslip and yaw (l_beta = l_r = n_p = 0, Ixz = 0)
source: constructed for the tests
conventions:
  angle_basis: per_rad
  aileron: stick_left
  rudder: left_pedal
mass:
  Ix: 9000 kg*m^2
  Iy: 54000 kg*m^2
  Iz: 60000 kg*m^2
  Ixz: 0 kg*m^2
derivatives:
  primed: false
  Y_beta_V: -0.16223 1/s
  l_beta: 0 1/s^2
  n_beta: 5.9807 1/s^2
  l_p: -2.0 1/s
  n_p: 0 1/s
  l_r: 0 1/s
  n_r: -0.6362 1/s
  Y_delta_a_V: 0 1/s
  l_delta_a: -85.438 1/s^2
  n_delta_a: 0 1/s^2
  Y_delta_r_V: 2.0279e-2 1/s
  l_delta_r: 0 1/s^2
  n_delta_r: -3.4773 1/s^2
lift:
  alpha_1g: 3.838 deg
  alpha_zero_lift: 0.01733 deg
handling:
  class: IV
  category: A
condition:
  altitude: 30000 ft
  mach: 0.8
  load_factor: 1
"""


def _dump(r) -> str:
    return json.dumps(r.to_dict(), sort_keys=True)


def test_zero_width_is_fm_modes():
    ac = fm.load("mirage.yaml")
    m = fm.modes(ac, ac.condition.replace(load_factor=4))
    r = monte_carlo(
        "mirage.yaml",
        sample={
            "derivatives.n_r": "normal(-0.6362, 0)",
            "derivatives.l_r": "uniform(0.24042, 0.24042)",
        },
        samples=50,
        seed=3,
        load_factor=4,
    )
    for key in ("spiral", "roll", "dutch_roll"):
        mode = m.mode(key)
        for fig in ("sigma", "zeta", "omega_n", "t_half", "t_double", "period"):
            want = getattr(mode, fig)
            s = r.figure(key, fig)
            real = mode.root.imag == 0  # zeta, omega_n of a real root: no oscillation's
            if want is None or (fig in PAIR_FIGURES and real):  # every sample says so
                assert s.count[0] == 0 and s.not_applicable[0] == 1.0
                continue
            q = s.quantiles[0]
            assert q[0] == q[1] == q[2] == s.mean[0]  # one value at every sample
            # exactly: the file's values give the file's model (the ends of a zero-width range
            # are one load), and numpy's eigvals and eig run the same LAPACK QR iteration
            assert q[1] == want
            assert s.sem[0] == 0
    for req in ("dutch_roll", "roll", "spiral", "overall"):
        level = m.levels.overall if req == "overall" else m.levels.get(req)
        assert r.levels[req][level].probability[0] == 1.0
    assert r.unstable["spiral"].probability[0] == 1.0  # R7: the spiral diverges at n = 4


def test_same_numbers_on_any_number_of_workers(monkeypatch):
    from flightmech import parallel

    monkeypatch.setattr(parallel, "PAYBACK_WORK", 0.0)  # the pool starts, however short the run
    kw = dict(sample=MIRAGE_NR, samples=70_000, seed=11, load_factor=4)  # 3 chunks
    one = _dump(monte_carlo("mirage.yaml", **kw))
    assert _dump(monte_carlo("mirage.yaml", workers=2, **kw)) == one
    assert _dump(monte_carlo("mirage.yaml", workers=3, **kw)) == one


def test_same_numbers_on_a_dask_cluster():
    distributed = pytest.importorskip("distributed")
    kw = dict(sample=MIRAGE_NR, samples=40_000, seed=5, load_factor="1:4:2")
    local = _dump(monte_carlo("mirage.yaml", **kw))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        remote = _dump(monte_carlo("mirage.yaml", scheduler=cluster.scheduler_address, **kw))
    assert remote == local


def test_levels_equal_a_loop_of_single_point_analyses():
    sample = {"derivatives.n_r": "normal(-0.6362, 60%)", "derivatives.l_r": "normal(0.24042, 60%)"}
    plan = plan_monte_carlo("mirage.yaml", sample=sample, samples=300, seed=2, load_factor=2)
    acc = Accumulator(plan)
    for r in plan.run():
        acc.add(r)
    result = acc.result()
    x = plan.sampler.draw(0)
    counts: dict = {}
    for row in x:
        ac = fm.load(
            "mirage.yaml",
            overrides={n: repr(float(v)) for n, v in zip(plan.sampler.names, row, strict=True)},
        )
        m = fm.modes(ac, ac.condition.replace(load_factor=2))
        for req in ("dutch_roll", "roll", "spiral", "roll_spiral", "overall"):
            lv = m.levels.overall if req == "overall" else m.levels.get(req)
            key = (req, 0 if lv is None else lv)
            counts[key] = counts.get(key, 0) + 1
    assert len({k[1] for k in counts if k[0] == "overall"}) > 1  # the samples span Levels
    for req, by in result.levels.items():
        for code, p in by.items():
            assert int(p.count[0]) == counts.get((req, code), 0), (req, code)


def test_sampled_l_p_moves_the_decoupled_roll_root_one_to_one(tmp_path):
    path = tmp_path / "decoupled.yaml"
    path.write_text(DECOUPLED)
    mean, sd = -2.0, 0.2
    plan = plan_monte_carlo(
        str(path), sample={"derivatives.l_p": f"normal({mean}, {sd})"}, samples=20_000, seed=7
    )
    acc = Accumulator(plan)
    for r in plan.run():
        acc.add(r)
        lp = plan.sampler.draw(r.chunk)[:, 0]
        np.testing.assert_allclose(r.modes["roll"]["sigma"], lp, rtol=1e-12)  # s = l_p exactly
    s = acc.result().figure("roll", "sigma")
    from scipy.stats import norm

    n = int(s.count[0])
    for q, got in zip((0.05, 0.5, 0.95), s.quantiles[0], strict=True):
        want = mean + sd * norm.ppf(q)
        se = math.sqrt(q * (1 - q)) / (norm.pdf(norm.ppf(q)) / sd) / math.sqrt(n)  # of a quantile
        assert abs(got - want) < 4 * se
    assert abs(s.mean[0] - mean) < 4 * s.sem[0]


def test_quantiles_converge_at_the_root_n_rate(tmp_path):
    path = tmp_path / "decoupled.yaml"
    path.write_text(DECOUPLED)
    sems = []
    for n in (1_000, 10_000, 100_000):
        r = monte_carlo(str(path), sample={"derivatives.l_p": "normal(-2, 0.2)"}, samples=n, seed=1)
        s = r.figure("roll", "sigma")
        assert abs(s.mean[0] + 2) < 4 * s.sem[0]
        assert abs(s.quantiles[0][1] + 2) < 4 * s.sem[0] * math.sqrt(math.pi / 2)  # the median
        assert s.sem[0] * math.sqrt(n) == pytest.approx(0.2, rel=0.1)
        sems.append(s.sem[0])
    assert sems[0] / sems[2] == pytest.approx(10, rel=0.1)  # 1/sqrt(N)


def test_common_random_numbers_along_a_sweep():
    plan = plan_monte_carlo(
        "mirage.yaml", sample=MIRAGE_NR, samples=500, seed=4, load_factor="1:4:4"
    )
    tasks = plan.tasks()
    assert [t.swept for t in tasks] == [0, 1, 2, 3]
    assert len({t.chunk for t in tasks}) == 1  # the same chunk of samples at every n


def test_rank_correlation_copula():
    r = np.array([[1.0, 0.7], [0.7, 1.0]])
    sample = {"derivatives.n_r": "normal(-0.6362, 20%)", "derivatives.l_r": "uniform(0.2, 0.3)"}
    plan = plan_monte_carlo(
        "mirage.yaml", sample=sample, samples=40_000, seed=9, correlation=r, load_factor=4
    )
    x = plan.sampler.draw(0)
    assert spearman(ranks(x[:, 0]), ranks(x[:, 1])) == pytest.approx(0.7, abs=0.02)


def test_wilson_interval():
    lo, hi = wilson(np.array([0, 50, 100]), np.array([100, 100, 100]))
    assert lo[0] == 0 and hi[0] == pytest.approx(0.03699, abs=1e-5)  # Wilson 1927 at k = 0
    assert lo[1] == pytest.approx(0.40383, abs=1e-5) and hi[1] == pytest.approx(0.59617, abs=1e-5)
    assert hi[2] == 1


@pytest.mark.parametrize(
    "text, words",
    [
        ("gauss(1, 2)", "unknown distribution"),
        ("normal(1)", "expected 2 parameters"),
        ("normal(1, -0.1)", "negative standard deviation"),
        ("normal(1, x)", "not a number"),
        ("uniform(2, 1)", "A <= B"),
        ("triangular(1, 5, 3)", "A <= MODE <= B"),
        ("normal(1, 2, min=3, max=2)", "min= must be below max="),
        ("1.75", "not a distribution"),
    ],
)
def test_bad_distributions(text, words):
    with pytest.raises(InputError) as e:
        parse_distribution(text, "sample.x")
    assert words in str(e.value)
    assert e.value.problems[0].path == "sample.x"


def test_relative_sd_and_truncation():
    d = parse_distribution("normal(-7.5, 15%, min=-8) kg*m^2", "p")
    assert d.parameters == (-7.5, 1.125) and d.unit == "kg*m^2" and d.lower == -8
    z = np.random.default_rng(0).standard_normal(10_000)
    assert d.from_normal(z).min() >= -8


def test_non_physical_sample_is_refused():
    with pytest.raises(InputError) as e:
        monte_carlo(
            "mirage.yaml",
            sample={"mass.Ix": "uniform(6000, 9000)", "mass.Ixz": "uniform(1800, 23000)"},
            samples=2000,
            seed=1,
        )
    msg = str(e.value)
    assert "not physical" in msg and "Ix*Iz > Ixz^2" in msg and "min= / max=" in msg
    assert e.value.problems[0].path.startswith("sample.mass.")
