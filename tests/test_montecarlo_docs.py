"""Every example of docs/montecarlo.md and docs/scaling.md runs (tests/docexamples.py; the
``--scheduler`` one on a local Dask cluster started here), the Python one prints what the page
says (number by number), and the figures the page quotes are those the command prints."""

from __future__ import annotations

import dataclasses

import pytest

from . import docexamples as D
from .conftest import run_fm

PAGES = ("docs/montecarlo.md", "docs/scaling.md")
EXAMPLES = [e for page in PAGES for e in D.examples(page)]
SCHEDULER = "tcp://127.0.0.1:8786"
"""The address of the scheduler in docs/scaling.md's example."""


def test_the_pages_have_examples():
    mc = D.examples("docs/montecarlo.md")
    assert sum(e.kind == "console" for e in mc) >= 7 and any(e.shown for e in mc if e.is_python)
    assert len(D.examples("docs/scaling.md")) >= 3
    assert any(SCHEDULER in e.source for e in EXAMPLES)


@pytest.fixture(scope="module")
def cluster():
    """A two-worker local Dask cluster, in place of the page's scheduler."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as c:
        yield c


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_example(example, tmp_path, request):
    if SCHEDULER in example.source:
        address = request.getfixturevalue("cluster").scheduler_address
        example = dataclasses.replace(example, source=example.source.replace(SCHEDULER, address))
    outcome = D.verify(example, tmp_path)
    assert example.is_python or outcome.run.out or outcome.files


def test_the_quoted_figures_are_printed():
    """The prose under the first example: P(unstable) 1 with its interval, the Levels'
    probabilities, the driver of zeta_d, and the same output with --workers 2."""
    first = D.examples("docs/montecarlo.md")[0]
    r = D.run(first).run
    assert r.code == 0
    rows = {" ".join(line.split()[:3]): line.split() for line in r.out.splitlines()}
    assert rows["spiral 1 0.99996"][3] == "1"  # P(unstable) = 1, interval 0.99996 to 1
    assert "Level 1 0.01811" in " ".join(r.out.split())
    assert "Level 2 0.98189" in " ".join(r.out.split())
    assert "n_r -0.99" in " ".join(r.out.split())  # the driver of zeta_d
    assert run_fm(*first.argv, "--workers", "2").out == r.out  # "digit for digit"


def test_the_pages_state_the_constants_of_the_code():
    """The switch point, bins, pilot and reservoir the pages quote are the module's."""
    from flightmech import montecarlo as mc

    assert mc.EXACT_LIMIT == 2_000_000 and mc.BINS == 2048 and mc.PILOT == 4096
    assert mc.RESERVOIR == 1048576 == 32 * mc.CHUNK
    for page in PAGES:
        text = (D.ROOT / page).read_text(encoding="utf-8")
        assert "2·10⁶ samples times swept values" in " ".join(text.split())
        assert "2048" in text and "4096" in text and "1048576" in text
