"""The histogram mode of the Monte Carlo summary (flightmech.montecarlo, --summary histogram):
its quantiles against the exact ones within the error bound it reports, the same numbers on 1
and 2 workers and on a Dask cluster, the counts, means and standard errors equal to the exact
mode's, the rank correlations over the reservoir, and the automatic switch."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flightmech import montecarlo as mc
from flightmech.montecarlo import histogram_quantiles, monte_carlo, plan_monte_carlo

from .conftest import run_fm

MIRAGE = {
    "derivatives.n_r": "normal(-0.6362, 20%)",
    "derivatives.l_r": "normal(0.24042, 20%)",
    "derivatives.l_p": "normal(-1.531, 15%)",
}
RUN = dict(sample=MIRAGE, samples=70_000, seed=7, load_factor="1:4:2")  # 3 chunks, 2 values


def _dump(r) -> str:
    return json.dumps(r.to_dict(), sort_keys=True)


@pytest.fixture(scope="module")
def both():
    exact = monte_carlo("mirage.yaml", summary="exact", **RUN)
    binned = monte_carlo("mirage.yaml", summary="histogram", **RUN)
    return exact, binned


def test_quantiles_within_the_stated_error(both):
    exact, binned = both
    assert binned.statistics.mode == "histogram" and exact.statistics.mode == "exact"
    checked = 0
    for e, h in zip(exact.figures, binned.figures, strict=True):
        assert (e.mode, e.figure) == (h.mode, h.figure)
        ok = e.count > 0
        q_e, q_h, err = e.quantiles[ok], h.quantiles[ok], h.quantile_error[ok]
        # the bound is rigorous; 1e-12 relative leaves room for np.quantile's own rounding
        assert np.all(np.abs(q_h - q_e) <= err + 1e-12 * np.abs(q_e)), (e.mode, e.figure)
        spread = (e.quantiles[:, 2] - e.quantiles[:, 0])[:, None]
        # The resolution where the pilot saw the figure at every sample: 2048 bins over 1.5
        # times the pilot's 0.1-99.9 % range, half a bin is ~7e-4 of the 5-95 % range of a
        # normal-like figure; 2e-3 allows the skew of T1/2. (Elsewhere, a time near a neutral
        # root or a figure of a few samples, the bins are coarser and the bound says so.)
        wide = (e.count == RUN["samples"]) & (spread[:, 0] > 0)
        got = h.quantile_error[wide]
        assert np.all(got <= 2e-3 * spread[wide]), (e.mode, e.figure, got, spread)
        checked += int(np.count_nonzero(wide))
    assert checked >= 10


def test_counts_means_and_standard_errors_equal_the_exact_mode(both):
    exact, binned = both
    for e, h in zip(exact.figures, binned.figures, strict=True):
        np.testing.assert_array_equal(e.count, h.count)
        for name in ("absent", "changed", "infinite", "not_applicable"):
            np.testing.assert_array_equal(getattr(e, name), getattr(h, name))
        np.testing.assert_allclose(h.mean, e.mean, rtol=1e-12, atol=0)
        np.testing.assert_allclose(h.sem, e.sem, rtol=1e-12, atol=0)
    for req, by in exact.levels.items():
        for code, p in by.items():
            np.testing.assert_array_equal(binned.levels[req][code].count, p.count)
    for key, p in exact.unstable.items():
        np.testing.assert_array_equal(binned.unstable[key].count, p.count)
    # below the reservoir the rank correlations are the exact mode's
    for a, b in zip(exact.correlations, binned.correlations, strict=True):
        np.testing.assert_array_equal(a.rho, b.rho)


def test_streaming_mean_is_the_mean_of_the_samples():
    """The chunk-wise moments merged in chunk order against numpy over all the values."""
    plan = plan_monte_carlo("mirage.yaml", **{**RUN, "load_factor": 4})
    r = plan.summarise(summary="exact")
    parts = list(plan.run())
    for f in r.figures:
        v = np.concatenate([p.modes[f.mode][f.figure] for p in parts])
        v = v[np.isfinite(v)]
        if f.count[0] != v.size or v.size < 2:
            continue
        assert f.mean[0] == pytest.approx(float(np.mean(v)), rel=1e-12, abs=1e-300)
        assert f.sem[0] == pytest.approx(float(np.std(v, ddof=1)) / math.sqrt(v.size), rel=1e-10)


def test_histogram_mode_is_the_same_on_1_and_2_workers(monkeypatch):
    from flightmech import parallel

    monkeypatch.setattr(parallel, "PAYBACK_WORK", 0.0)  # the pool starts, however short the run
    one = _dump(monte_carlo("mirage.yaml", summary="histogram", **RUN))
    assert _dump(monte_carlo("mirage.yaml", summary="histogram", workers=2, **RUN)) == one


def test_histogram_mode_is_the_same_on_a_dask_cluster():
    distributed = pytest.importorskip("distributed")
    kw = dict(RUN, samples=40_000)
    local = _dump(monte_carlo("mirage.yaml", summary="histogram", **kw))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        remote = monte_carlo(
            "mirage.yaml", summary="histogram", scheduler=cluster.scheduler_address, **kw
        )
    assert _dump(remote) == local


def test_rank_correlations_over_the_reservoir(monkeypatch):
    """With a reservoir of one chunk the rank correlations are those of the first chunk's
    samples: the exact ones of a run of that many samples."""
    monkeypatch.setattr(mc, "RESERVOIR", mc.CHUNK)
    kw = dict(sample=MIRAGE, seed=7, load_factor=4)
    binned = monte_carlo("mirage.yaml", samples=2 * mc.CHUNK + 5, summary="histogram", **kw)
    first = monte_carlo("mirage.yaml", samples=mc.CHUNK, summary="exact", **kw)
    assert binned.statistics.correlation_samples.tolist() == [mc.CHUNK]
    for a, b in zip(first.correlations, binned.correlations, strict=True):
        assert (a.mode, a.figure, a.parameter) == (b.mode, b.figure, b.parameter)
        np.testing.assert_array_equal(a.rho, b.rho)


def test_auto_switches_at_the_limit(monkeypatch):
    plan = plan_monte_carlo("mirage.yaml", sample=MIRAGE, samples=3000, seed=1, load_factor="1:4:2")
    assert plan.summary_mode() == "exact"  # 6000 samples times values
    monkeypatch.setattr(mc, "EXACT_LIMIT", 5999)
    assert plan.summary_mode() == "histogram" and plan.summary_mode("exact") == "exact"
    with pytest.raises(mc.InputError, match="summary"):
        plan.summary_mode("sorted")


def test_zero_width_is_exact_in_the_histogram_mode():
    sample = {"derivatives.n_r": "normal(-0.6362, 0)"}
    e = monte_carlo("mirage.yaml", sample=sample, samples=500, load_factor=4, summary="exact")
    h = monte_carlo("mirage.yaml", sample=sample, samples=500, load_factor=4, summary="histogram")
    for a, b in zip(e.figures, h.figures, strict=True):
        np.testing.assert_array_equal(a.quantiles, b.quantiles)
        np.testing.assert_array_equal(a.mean, b.mean)
        assert np.all(np.nan_to_num(b.quantile_error) == 0)


@settings(max_examples=150, deadline=None)
@given(
    st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=1, max_size=200),
    st.integers(0, 40),
    st.floats(-500, 500),
    st.floats(1e-3, 1e3),
)
def test_histogram_quantiles_bound_numpy_s(xs, bins, start, width):
    """The plain route: np.quantile of the values lies within the reported error bound."""
    v = np.array(xs)
    edges = start + width * np.arange(bins + 1) if bins else np.zeros(0)
    counts = np.bincount(np.searchsorted(edges, v, side="right"), minlength=edges.size + 1)
    est, err = histogram_quantiles(counts, edges, float(v.min()), float(v.max()))
    exact = np.quantile(v, mc.QUANTILES)
    for q, e, d in zip(exact, est, err, strict=True):
        assert abs(q - e) <= d + 1e-9 * max(1.0, abs(q))
        assert v.min() <= e <= v.max()


def test_cli_histogram_json_and_table():
    args = ("sweep", "mirage.yaml", "-n", "4", "--samples", "3000", "--seed", "1")
    args += ("--sample", "derivatives.n_r=normal(-0.6362, 20%)", "--summary", "histogram")
    r = run_fm(*args, "--format", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    assert data["statistics"]["mode"] == "histogram" and data["statistics"]["bins"] == 2048
    fig = data["summary"][0]["modes"]["spiral"]["figures"]["sigma"]
    assert {"q05_1_s", "q05_error_1_s", "q95_error_1_s"} <= set(fig)
    table = run_fm(*args)
    assert table.code == 0 and "± q" in table.out and "histograms of 2048 bins" in table.out
    bad = run_fm(*args[:-1], "sorted")
    assert bad.code == 2 and "--summary" in bad.err


@settings(max_examples=150, deadline=None)
@given(
    st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=1, max_size=120),
    st.lists(st.integers(0, 120), max_size=6),
)
def test_merged_moments_are_numpy_s(xs, cuts):
    """Chunk-wise (mean, M2) merged in order against numpy's mean and variance of all values."""
    v = np.array(xs)
    pieces = np.split(v, sorted({min(c, v.size) for c in cuts}))
    acc = (0, 0.0, 0.0)
    for p in pieces:
        acc = mc.merge_moments(acc, (p.size, *mc.chunk_moments(p)))
    n, mean, m2 = acc
    assert n == v.size
    scale = max(1.0, float(np.max(np.abs(v))))
    assert mean == pytest.approx(float(np.mean(v)), abs=1e-12 * scale)
    var = float(np.var(v)) * v.size
    assert m2 == pytest.approx(var, rel=1e-9, abs=1e-9 * scale * scale)
