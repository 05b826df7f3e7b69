"""The next chunk computed while this one is written (flightmech.parallel.ahead), and each
chunk's text written while the next is made (flightmech_cli.fastcsv.written_behind).

``fm sweep`` computes each next chunk on a background thread while it writes the current one
(benchmarks/run.py, row 9: the writers within 2x the table). The plain form is a loop over the
chunks; these tests pin the threaded one against it: the same items in the same order, an error
where its item would have come, at most one item computed ahead, the source closed when the
consumer stops, and a sweep's chunks bit for bit the same.
"""

from __future__ import annotations

import errno
import io
import os
import threading
import time

import numpy as np
import pytest
from flightmech_cli import fastcsv as F
from hypothesis import given, settings
from hypothesis import strategies as st

from flightmech import sweeps as S
from flightmech.parallel import ahead

from .conftest import AIRBUS, MIRAGE, run_fm


class Source:
    """An iterator of 0, 1, ... that records how far it has been taken and can fail."""

    def __init__(self, n: int, fail_at: int | None = None):
        self.n, self.fail_at = n, fail_at
        self.produced = 0
        self.closed = False
        self.threads: set[str] = set()

    def __iter__(self):
        return self

    def __next__(self) -> int:
        self.threads.add(threading.current_thread().name)
        if self.produced == self.fail_at:
            raise ZeroDivisionError(f"item {self.produced}")
        if self.produced >= self.n:
            raise StopIteration
        self.produced += 1
        return self.produced - 1

    def close(self) -> None:
        self.closed = True


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 40), st.one_of(st.none(), st.integers(0, 45)))
def test_the_items_and_the_error_are_those_of_the_plain_loop(n, fail_at):
    def collect(items):
        got = []
        try:
            for x in items:
                got.append(x)
        except ZeroDivisionError as exc:
            got.append(str(exc))
        return got

    assert collect(ahead(Source(n, fail_at))) == collect(Source(n, fail_at))


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 30), st.data())
def test_one_item_ahead_at_most_and_the_source_closed_on_stop(n, data):
    source = Source(n)
    taken = data.draw(st.integers(0, n))
    items = ahead(source)
    for k in range(taken):
        assert next(items) == k
        assert source.produced <= k + 2  # the caller's item and the next one
    items.close()
    assert source.produced <= taken + 1
    assert source.closed == (taken > 0)  # closed before its first item, nothing was started
    assert all(name.startswith("flightmech-ahead") for name in source.threads)


def test_no_thread_is_left_running():
    before = threading.active_count()
    items = ahead(Source(5))
    next(items)
    items.close()
    assert list(ahead(Source(3))) == [0, 1, 2]
    assert threading.active_count() == before


@pytest.mark.parametrize("chunk", [7, 64, 1000])
def test_a_sweep_computed_ahead_is_the_same_bit_for_bit(chunk):
    kwargs = {"load_factor": np.linspace(-1, 6, 301), "fields": {"mass.Ix": "5e6:6e6:3"}}
    plain = list(S.iter_sweep(str(AIRBUS), chunk=chunk, **kwargs))
    threaded = list(S.iter_sweep(str(AIRBUS), chunk=chunk, ahead=True, **kwargs))
    assert len(plain) == len(threaded)
    for a, b in zip(plain, threaded, strict=True):
        assert a.start == b.start
        assert np.array_equal(a.batch.classes.roots, b.batch.classes.roots, equal_nan=True)
        assert np.array_equal(a.tracked, b.tracked)
        assert a.records() == b.records()


def test_progress_is_called_in_order():
    calls = []
    n = np.linspace(1, 4, 50)
    progress = lambda done, total: calls.append((done, total))  # noqa: E731
    list(S.iter_sweep(str(MIRAGE), load_factor=n, chunk=16, ahead=True, progress=progress))
    assert [d for d, _t in calls] == sorted(d for d, _t in calls)
    assert calls[-1] == (50, 50)


def test_a_trim_failure_in_a_later_chunk_ends_the_command(tmp_path):
    """mach2 at M 0.5 trims down to n ~ -33.5: point 33681 of this sweep is in its second chunk
    (32768 points a chunk), which is computed while the first is written. Exit 1 with the point
    named, no output file, no thread left."""
    before = threading.active_count()
    out = tmp_path / "s.csv"
    r = run_fm("sweep", "mach2.yaml", "-n", "1:-40:40000", "--mach", "0.5", "-f", "csv", "-o", out)
    assert r.code == 1
    assert "no longitudinal trim" in r.err and "sweep point 33681" in r.err
    assert not out.exists() and list(tmp_path.iterdir()) == []
    assert threading.active_count() == before


def test_monte_carlo_chunks_computed_ahead_are_the_same():
    from flightmech.montecarlo import plan_monte_carlo

    sample = {"derivatives.n_r": "normal(-0.6362, 20%)", "derivatives.l_r": "uniform(0.2, 0.3)"}
    plan = plan_monte_carlo(
        str(MIRAGE), sample=sample, samples=900, seed=3, load_factor=[2.0, 4.0], chunk=256
    )
    plain = list(plan.run(full=True))
    threaded = list(plan.run(full=True, ahead=True))
    assert [(r.swept, r.chunk, r.start) for r in plain] == [
        (r.swept, r.chunk, r.start) for r in threaded
    ]
    for a, b in zip(plain, threaded, strict=True):
        assert np.array_equal(a.kind, b.kind)
        for key, figures in a.modes.items():
            for name, values in figures.items():
                assert np.array_equal(values, b.modes[key][name], equal_nan=True), (key, name)
        roots = a.sweep_chunk.batch.classes.roots, b.sweep_chunk.batch.classes.roots
        assert np.array_equal(*roots, equal_nan=True)


# ------------------------------------------------------------------------------------------------
# Each block written while the next is made (flightmech_cli.fastcsv.written_behind)
# ------------------------------------------------------------------------------------------------


class Stream(io.TextIOBase):
    """A text stream that records its writes (by the thread that made them) and can fail."""

    def __init__(self, fail_at: int | None = None, delay: float = 0.0):
        self.parts: list[str] = []
        self.threads: set[str] = set()
        self.fail_at, self.delay = fail_at, delay

    def write(self, text: str) -> int:
        time.sleep(self.delay)
        self.threads.add(threading.current_thread().name)
        if len(self.parts) == self.fail_at:
            raise OSError(errno.ENOSPC, "No space left on device")
        self.parts.append(text)
        return len(text)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.text(max_size=20), max_size=12))
def test_blocks_are_written_in_order_by_the_writing_thread(blocks):
    stream = Stream()
    with F.written_behind(stream) as write:
        for b in blocks:
            write(b.encode())
    assert "".join(stream.parts) == "".join(blocks)
    assert all(name.startswith("flightmech-write") for name in stream.threads)


@pytest.mark.parametrize("fail_at", [0, 1, 3])
def test_a_failed_write_is_raised_at_the_next_write_or_at_the_end(fail_at):
    stream = Stream(fail_at=fail_at)
    written = 0
    with pytest.raises(OSError, match="No space left"), F.written_behind(stream) as write:
        for k in range(4):
            write(f"block {k}\n".encode())
            written += 1
    assert written >= fail_at + 1  # the error came at a later write or at the end
    assert len(stream.parts) == fail_at


def test_the_bodys_error_wins_and_the_write_in_flight_is_waited_for():
    stream = Stream(fail_at=1, delay=0.05)
    with pytest.raises(ZeroDivisionError), F.written_behind(stream) as write:
        write(b"first\n")
        write(b"second\n")  # fails on the thread, after the delay
        raise ZeroDivisionError
    assert stream.parts == ["first\n"] and len(stream.threads) == 1


def test_a_full_device_is_a_problem_of_the_output_whatever_the_writer():
    """/dev/full refuses every write: streamed (CSV, JSON, the Monte Carlo CSV, written on the
    writing thread) or not, the same located message and exit 2, never an internal error."""
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full here")
    sweep = ("sweep", "airbus.yaml", "-n", "-1:6:50000")
    mc = ("sweep", "mirage.yaml", "-n", "4", "--sample", "derivatives.n_r=normal(-0.6, 20%)")
    for args in (
        (*sweep, "-f", "csv"),
        (*sweep, "-f", "json"),
        sweep,
        (*mc, "--samples", "20000", "-f", "csv"),
        ("modes", "airbus.yaml"),
    ):
        r = run_fm(*args, "-o", "/dev/full")
        assert r.code == 2, (args, r.err)
        assert r.err == '--output: cannot write "/dev/full" (No space left on device)\n', args


def test_the_system_refusing_is_not_called_a_bug_in_fm(monkeypatch):
    """An OSError that reaches the error boundary (here: the analysis's own, raised on purpose)
    is the system's: exit 1 with its words, not "internal error"."""
    from flightmech_cli.commands import modes

    def refuse(*a, **k):
        raise OSError(errno.EIO, "Input/output error", "some.file")

    monkeypatch.setattr(modes, "analyse", refuse)
    r = run_fm("modes", "airbus.yaml")
    assert r.code == 1 and r.err == "error: Input/output error (some.file)\n", r.err
