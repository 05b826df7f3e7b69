"""The column writer of streamed CSV and JSON (cli/fastcsv.py, fm sweep --format csv/json).

The fast path (each distinct value once; orjson's float text where it is ``repr``'s) must give
the same bytes as the plain one-cell-at-a-time definition for every value, with and without the
``fast`` extra: property tests over random floats (the whole double range, subnormals, -0.0,
infinities, NaN as an empty cell, integer-valued floats), exhaustive edges (every power of two
and of ten, the ends of the fast range), and the sweep's own CSV and JSON against the plain
path and the API's records. Speed is measured by benchmarks/run.py (row 8), not here.
"""

from __future__ import annotations

import csv
import io
import json
import math
import sys
from contextlib import contextmanager
from unittest import mock

import numpy as np
import pytest
from flightmech_cli import fastcsv as F
from flightmech_cli.commands import sweep_render as R
from hypothesis import given, settings
from hypothesis import strategies as st

from flightmech import sweeps as S

from .conftest import AIRBUS, MACH2, MIRAGE, run_fm

HAS_ORJSON = F._orjson() is not None
PATHS = ["plain", "orjson"] if HAS_ORJSON else ["plain"]


@contextmanager
def path(name: str):
    """The writer with (``orjson``) or without (``plain``) the fast extra."""
    if name == "orjson":
        yield
        return
    with mock.patch.object(F, "_orjson", lambda: None):
        yield


def _both(fn):
    """``fn()`` on every path; the results must be equal, and are returned."""
    results = []
    for name in PATHS:
        with path(name):
            results.append(fn())
    for r in results[1:]:
        assert r == results[0]
    return results[0]


FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),  # everything, subnormals and -0.0 included
    st.floats(min_value=1e-300, max_value=1e300).flatmap(lambda x: st.sampled_from([x, -x])),
    st.floats(min_value=5e-5, max_value=2e-4),  # the lower end of the fast range
    st.floats(min_value=5e15, max_value=2e16),  # the upper end
    st.integers(min_value=-(2**60), max_value=2**60).map(float),  # integer-valued
    st.sampled_from([0.0, -0.0, math.inf, -math.inf, math.nan, 0.35, 0.1 + 0.2, 1.0, 1e16]),
)


def _plain_cells(values) -> list[bytes]:
    return [F.float_cell(x).encode() for x in values]


@settings(max_examples=300, deadline=None)
@given(st.lists(FLOATS, max_size=60))
def test_float_cells_are_the_plain_text(values):
    a = np.array(values, dtype=float)
    assert _both(lambda: F.float_cells(a)) == _plain_cells(values)


@settings(max_examples=200, deadline=None)
@given(st.lists(FLOATS, min_size=1, max_size=40), st.data())
def test_a_column_like_an_earlier_one_reuses_its_texts(values, data):
    """``sigma`` is the real part of the root: its cells are taken from the root's column, with
    empty cells where it has none."""
    a = np.array(values, dtype=float)
    holes = data.draw(st.lists(st.booleans(), min_size=a.size, max_size=a.size))
    b = np.where(holes, np.nan, a)

    def cells():
        like: list = []
        return F.float_cells(a, like=like), F.float_cells(b, like=like)

    assert _both(cells) == (_plain_cells(a.tolist()), _plain_cells(b.tolist()))


@settings(max_examples=200, deadline=None)
@given(st.lists(FLOATS, max_size=40))
def test_json_members_are_json_dumps(values):
    """JSON: a number as json.dumps writes it, ``null`` when infinite, left out when NaN."""
    a = np.array(values, dtype=float)
    pre = R._member("zeta")

    def plain(x):
        if x != x:
            return b""
        return pre + (b"null" if math.isinf(x) else json.dumps(x).encode())

    got = _both(lambda: F.float_cells(a, prefix=pre, special=R._json_special(pre)))
    assert got == [plain(x) for x in values]


def test_every_power_of_two_and_ten_and_the_ends_of_the_fast_range():
    """Exhaustive edges: the asymmetric rounding interval of a power of two, every decade, and
    the neighbours of the ends of the range where orjson's text is used."""
    twos = [2.0**k for k in range(-1074, 1024)]
    tens = [float(f"1e{k}") for k in range(-323, 309)]
    ends = []
    for edge in F.FAST_RANGE:
        x = edge
        for _ in range(50):
            ends += [x, -x]
            x = math.nextafter(x, 0.0)
        x = edge
        for _ in range(50):
            x = math.nextafter(x, math.inf)
            ends += [x, -x]
    values = twos + [-x for x in twos] + tens + [x * 3 for x in tens] + ends
    a = np.array(values)
    assert _both(lambda: F.float_cells(a)) == _plain_cells(values)


TEXTS = st.text(alphabet=st.sampled_from(list('ab ,"\n\rxé')), max_size=6)


@st.composite
def blocks(draw):
    n = draw(st.integers(min_value=0, max_value=30))
    kinds = draw(st.lists(st.sampled_from(["f", "i", "l", "b", "o"]), min_size=1, max_size=6))
    cols = []
    for k in kinds:
        if k == "f":
            cols.append(np.array(draw(st.lists(FLOATS, min_size=n, max_size=n)), dtype=float))
        elif k == "i":
            ints = st.integers(min_value=-(2**62), max_value=2**62)
            cols.append(np.array(draw(st.lists(ints, min_size=n, max_size=n)), dtype=np.int64))
        elif k == "l":  # a few small values, as Levels (fastcsv counts them through a table)
            lev = st.integers(min_value=-1, max_value=4)
            cols.append(np.array(draw(st.lists(lev, min_size=n, max_size=n)), dtype=np.int64))
        elif k == "b":
            cols.append(np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)), bool))
        else:
            words = draw(st.lists(TEXTS, min_size=n, max_size=n))
            cols.append(np.array(words + [None], dtype=object)[:n])
    return cols


@settings(max_examples=200, deadline=None)
@given(blocks())
def test_csv_lines_are_the_plain_rows(cols):
    assert _both(lambda: F.csv_lines(cols)) == F.csv_lines_plain(cols)


@settings(max_examples=50, deadline=None)
@given(blocks())
def test_csv_lines_read_back(cols):
    """The csv module reads the cells back: the texts, and floats equal to the values (the sign
    of zero included)."""
    n = len(cols[0])
    cols = [np.arange(n), *cols]  # a first column that is never empty
    rows = list(csv.reader(io.StringIO(F.csv_lines(cols))))
    assert len(rows) == n
    for j, c in enumerate(cols):
        got = [row[j] for row in rows]
        if c.dtype.kind == "f":
            back = np.array([float(t) if t else math.nan for t in got])
            assert np.array_equal(back, c, equal_nan=True)
            real = ~np.isnan(c)  # the sign of zero kept (a NaN has no sign to keep: an empty cell)
            assert np.array_equal(np.signbit(back[real]), np.signbit(c[real]))
        elif c.dtype == object:
            assert got == [str(v) for v in c]


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 70_000), st.lists(st.integers(0, 69_999), max_size=50))
def test_distinct_values_counted_through_a_table_are_those_of_unique(size, picks):
    """fastcsv._distinct: below TABLE possible values a table, not a sort; either way the
    distinct values in increasing order, a row of each, and each row's index among them, as
    np.unique."""
    key = np.array([p % size for p in picks], dtype=np.int64)
    rows, inverse = F._distinct(key, size)
    values, expected = np.unique(key, return_inverse=True)
    assert np.array_equal(key[rows], values)
    assert np.array_equal(inverse, expected.reshape(-1))


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(FLOATS, FLOATS), min_size=1, max_size=12), st.data())
def test_a_row_repeated_is_formatted_once_and_written_each_time(pairs, data):
    """Consecutive equal rows of a float run (a point's parameters on each mode row) are
    formatted once; equal means bit for bit: -0.0 after 0.0 is a new row, NaN rows repeat."""
    counts = data.draw(st.lists(st.integers(1, 4), min_size=len(pairs), max_size=len(pairs)))
    rows = [p for p, c in zip(pairs, counts, strict=True) for _ in range(c)]
    rows += [(0.0, 1.0), (-0.0, 1.0), (math.nan, math.nan), (math.nan, math.nan)]
    cols = [np.array([r[0] for r in rows]), np.array([r[1] for r in rows]), np.arange(len(rows))]
    assert _both(lambda: F.csv_lines(cols)) == F.csv_lines_plain(cols)


def test_columns_whose_combinations_are_too_many_are_written_one_by_one():
    """13 integer columns of 40 distinct values: 40^13 combinations do not number in an int64,
    so the run is not written as one text per row; the lines are the plain ones all the same."""
    rng = np.random.default_rng(1)
    cols = [rng.permutation(40) for _ in range(13)]
    assert F.coded_run_cells(cols) is None
    assert F.coded_run_cells(cols[:11]) is not None  # 40^11 < 2^62
    words = np.array(["a", "b,c"] * 20, dtype=object)
    for block in (cols, [*cols[:11], words, np.arange(40) % 2 == 0]):
        assert _both(lambda b=block: F.csv_lines(b)) == F.csv_lines_plain(block)


def test_write_csv_block_interface():
    """The interface a streamed command uses: a header once, then blocks of numpy columns."""
    buf = io.StringIO()
    names = ["sample", "zeta", "t_half_s", "stability", "ok"]
    F.write_csv_header(buf, names)
    for start in (0, 2):
        block = [
            np.arange(start, start + 2) + 1,
            np.array([0.35, 0.1 + 0.2]),
            np.array([math.inf, math.nan]),
            np.array(["stable", "UNSTABLE"], dtype=object),
            np.array([True, False]),
        ]
        F.write_csv_block(buf, names, block)
    assert buf.getvalue() == (
        "sample,zeta,t_half_s,stability,ok\n"
        "1,0.35,inf,stable,yes\n2,0.30000000000000004,,UNSTABLE,no\n"
        "3,0.35,inf,stable,yes\n4,0.30000000000000004,,UNSTABLE,no\n"
    )
    with pytest.raises(ValueError, match="2 column names for 1 arrays"):
        F.write_csv_block(buf, ["a", "b"], [np.zeros(2)])
    with pytest.raises(ValueError, match="different lengths"):
        F.write_csv_block(buf, ["a", "b"], [np.zeros(2), np.zeros(3)])


def test_an_orjson_that_writes_floats_otherwise_is_not_used():
    class Other:
        OPT_SERIALIZE_NUMPY = 0

        @staticmethod
        def dumps(a, option=0):
            return ("[" + ",".join(f"{x:.17g}" for x in a.tolist()) + "]").encode()

    F._orjson.cache_clear()
    try:
        with mock.patch.dict(sys.modules, {"orjson": Other}):
            assert F._orjson() is None
        F._orjson.cache_clear()
        with mock.patch.dict(sys.modules, {"orjson": None}):  # not installed
            assert F._orjson() is None
    finally:
        F._orjson.cache_clear()


# ------------------------------------------------------------------------------------------------
# The sweep's CSV and JSON
# ------------------------------------------------------------------------------------------------

SWEEPS = [
    (MIRAGE, {"load_factor": np.linspace(-1, 6, 71)}),
    (MACH2, {"load_factor": np.linspace(-1, 1, 5)}),
    (AIRBUS, {"load_factor": np.linspace(-1, 3, 7), "fields": {"mass.Ix": "5e6:6e6:3"}}),
]


def _chunks(file, kwargs, chunk=64):
    from flightmech.loader import load_aircraft

    ac = load_aircraft(file).aircraft
    cls = {} if ac.handling.aircraft_class else {"aircraft_class": "II-L", "category": "B"}
    return list(S.iter_sweep(ac, ac.condition, chunk=chunk, **cls, **kwargs))


@pytest.mark.parametrize(("file", "kwargs"), SWEEPS)
def test_sweep_csv_is_the_plain_rows(file, kwargs):
    chunks = _chunks(file, kwargs)
    columns = R.CsvColumns(chunks[0].plan)
    for chunk in chunks:
        values = columns.values(chunk)
        assert _both(lambda v=values: F.csv_lines(v)) == F.csv_lines_plain(values)


def test_sweep_csv_numbers_are_the_shortest_round_trip_text():
    """The pinned texts: n = -1 + 0.1 k prints as repr (``0.4``, not ``0.40000000000000013``
    unless that is the float), alpha_e and the figures read back to the same floats."""
    r = run_fm("sweep", "mirage.yaml", "-n", "-1:6:71", "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(r.out)))
    ns = [repr(float(x)) for x in np.linspace(-1, 6, 71)]
    assert sorted(set(row["n"] for row in rows), key=float) == sorted(ns, key=float)
    assert rows[0]["n"] == "-1.0" and rows[-1]["n"] == "6.0"
    for row in rows:
        for key in ("alpha_e_deg", "root_re_1_s", "zeta", "t_half_s", "period_s"):
            if row[key] not in ("", "inf"):
                assert repr(float(row[key])) == row[key]


@pytest.mark.parametrize(("file", "kwargs"), SWEEPS)
def test_sweep_json_is_json_dumps_of_the_records(file, kwargs):
    chunks = _chunks(file, kwargs)
    expected = ",\n".join(
        json.dumps(rec, ensure_ascii=False) for c in chunks for rec in c.records()
    )

    def text():
        return "".join(R.json_points(c, k == 0) for k, c in enumerate(chunks))

    assert _both(text) == expected


def test_sweep_json_of_points_alike_in_runs_and_alone():
    """The JSON writer's groups of alike points (one template each, a number the same at all of
    them written into it) and its runs (consecutive points of one group, one format each): a grid
    whose spiral is stable at Cl_r = 1 and unstable at Cl_r = 6 (the faster axis) for the lower
    load factors, so groups alternate in runs; chunks of 7 points, so some groups have one point
    (every number written into its template)."""
    from flightmech.loader import load_aircraft

    ac = load_aircraft(AIRBUS).aircraft
    chunks = list(
        S.iter_sweep(
            ac,
            fields={"aerodynamics.Cl_r": "1.0:6.0:2"},
            load_factor=np.linspace(-1, 6, 8),
            aircraft_class="II-L",
            category="B",
            chunk=7,
        )
    )
    layouts = [R._PointLayout(c, c.levels()) for c in chunks]
    sizes = []
    for lay in layouts:
        present = lay.values == lay.values
        group, first, runs = R._groups(np.column_stack([lay.codes, np.packbits(present, axis=1)]))
        sizes.append((first.size, runs.size, np.bincount(group).min()))
    assert any(runs > groups for groups, runs, _m in sizes)  # a group in two runs
    assert any(smallest == 1 for _g, _r, smallest in sizes)  # a group of one point
    expected = ",\n".join(
        json.dumps(rec, ensure_ascii=False) for c in chunks for rec in c.records()
    )

    def text():
        return "".join(R.json_points(c, k == 0) for k, c in enumerate(chunks))

    assert _both(text) == expected


@pytest.mark.parametrize("name", PATHS)
def test_sweep_json_parses_to_the_api_result(name):
    """fm sweep --format json: the points are the API's to_dict() content."""
    from flightmech.loader import load_aircraft

    with path(name):
        r = run_fm("sweep", "mach2.yaml", "-n", "-1:1:5", "--format", "json")
    assert r.code == 0, r.err
    ac = load_aircraft(MACH2).aircraft
    api = S.sweep(ac, load_factor=np.linspace(-1, 1, 5)).to_dict()
    assert json.loads(r.out)["points"] == json.loads(json.dumps(api["points"]))


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_sweep_output_the_same_with_and_without_the_extra(fmt):
    args = ("sweep", "airbus.yaml", "-n", "-1:6:300", "--set", "mass.Ix=5e6:6e6:2", "-f", fmt)
    outs = []
    for name in PATHS:
        with path(name):
            outs.append(run_fm(*args).out)
    assert all(o == outs[0] for o in outs)
    assert outs[0].count("\n") > 600
