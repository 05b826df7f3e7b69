"""Cells of numpy columns as text, a block at a time: the writer behind streamed CSV and JSON.

A streamed sweep writes ~10^5 rows a block, most of its cells floats at full precision, and the
cost is the number formatting, not the analysis. This module formats whole columns:

* **Floats.** The text of a float is the shortest one that reads back as the same float
  (Python's ``repr``: at most 17 significant digits, ``0.35`` and not ``0.35000000000000003``,
  ``1e-05``, ``1e+16``); NaN (a figure that does not apply) an empty cell, ``inf``/``-inf`` for
  an infinite one. With the optional extra ``pip install 'flightmech[fast]'`` (orjson, a C-level
  JSON writer with a shortest round-trip float formatter) a column is formatted by one
  ``orjson.dumps`` of the whole array, whose text is ``repr``'s for ``1e-4 <= |x| < 1e16`` and
  zeros; every other value (NaN, infinite, very small or large) is then replaced by its
  ``repr``, once per distinct value, and without the extra every value goes through ``repr``,
  once per distinct value of the column. A column whose values equal those of an earlier float
  column of the block (``sigma`` is the real part of the root) reuses its texts. With the
  extra, consecutive float columns are written as one 2-D block (a row's cells in one text,
  :func:`float_run_cells`).
* **Integers, flags, text.** Each distinct value once (levels, modes, patterns, stabilities take
  a handful of values); flags ``yes``/``no``; text quoted as RFC 4180 when it holds a comma, a
  quote or a line break. Consecutive columns of these are written as one text per row, each
  distinct combination of their values once (:func:`coded_run_cells`).

The texts are exactly those of the plain, one-cell-at-a-time definition (:func:`cell_text`,
:func:`csv_lines_plain`) for every value, with or without the extra:
``tests/test_sweep_output.py`` checks it with property tests.

The interface of the block writer (for any command that streams rows, e.g. the per-sample CSV
of a Monte Carlo run)::

    write_csv_header(stream, columns)           # once: the names, comma separated
    write_csv_block(stream, columns, arrays)    # per block: one 1-D array per column

``columns`` are the CSV names (unit-suffixed, :func:`flightmech.facts.unit_key`), ``arrays`` the
numpy arrays of one block in the same order, all of one length: float (full precision, NaN ->
empty, inf -> ``inf``), integer, bool (``yes``/``no``) or object/str (text). The memory is the
block's text (about 250 bytes a row for a sweep): the caller bounds it by its block size.
:func:`float_cells` with its own ``special`` texts gives JSON numbers (``null`` for an infinite
value), as ``fm sweep --format json`` uses it to fill one template per group of alike points
(:mod:`flightmech_cli.commands.sweep_render`), and with a ``prefix`` JSON members
(``, "zeta": 0.0894``).
"""

from __future__ import annotations

import codecs
import contextlib
import functools
import itertools
import math
import os
from collections.abc import Callable, Iterator, Sequence
from typing import TextIO

import numpy as np

FAST_RANGE = (1e-4, 1e16)
"""Magnitudes where orjson's float text is ``repr``'s (fixed notation; zeros too)."""


# ------------------------------------------------------------------------------------------------
# The plain definitions (one cell at a time)
# ------------------------------------------------------------------------------------------------


def float_cell(x: float) -> str:
    """A float as a CSV cell: the shortest text that reads back as the same float (``repr``),
    empty for NaN, ``inf``/``-inf`` for infinite."""
    x = float(x)  # numpy's repr is np.float64(...)
    return "" if x != x else repr(x)


def text_cell(text: str) -> str:
    """A text cell, quoted as the csv module would (RFC 4180) when it holds , " or a newline."""
    if any(ch in text for ch in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def cell_text(v) -> str:
    """One cell of a numpy column, plain: floats :func:`float_cell`, flags ``yes``/``no``,
    integers ``str``, anything else :func:`text_cell` of its ``str``."""
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        return float_cell(v)
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return text_cell(str(v))


def csv_lines_plain(arrays: Sequence[np.ndarray]) -> str:
    """The CSV lines of a block, one cell at a time (the reference of :func:`csv_lines`)."""
    if not arrays or not len(arrays[0]):
        return ""
    rows = zip(*(np.asarray(a, dtype=object).tolist() for a in arrays), strict=True)
    return "".join(",".join(cell_text(v) for v in row) + "\n" for row in rows)


# ------------------------------------------------------------------------------------------------
# The fast path (whole columns)
# ------------------------------------------------------------------------------------------------


PROBES = (
    0.35,
    0.1 + 0.2,
    -0.0,
    0.0,
    1.0,
    -12.0,
    1e-4,
    0.00012345678901234567,
    123456789.0,
    9999999999999998.0,
    1234567890123456.8,
    -221.79076239254485,
    2.0**-13,
    1 / 3,
)
"""Values whose orjson text is checked against ``repr`` before orjson is used (edges of
:data:`FAST_RANGE`, integers, 16 and 17 significant digits): a version of orjson that writes
any of them otherwise is not used."""


@functools.cache
def _orjson():
    """orjson when the ``fast`` extra is installed and writes floats as ``repr`` does, else
    None."""
    try:
        import orjson
    except ImportError:
        return None
    text = orjson.dumps(np.array(PROBES), option=orjson.OPT_SERIALIZE_NUMPY)
    if text[1:-1].decode().split(",") != [repr(x) for x in PROBES]:
        return None
    return orjson


def _dumps(values: np.ndarray) -> bytes:
    """orjson's text of an array: ``[1.5,0.35,-2.0]``, ``[[1.5,0.35],[-2.0,null]]``."""
    oj = _orjson()
    return oj.dumps(np.ascontiguousarray(values), option=oj.OPT_SERIALIZE_NUMPY)


def _split(text: bytes, sep: bytes, edge: int) -> list[bytes]:
    """The pieces of orjson's text of a non-empty array between ``sep`` (``,`` for the values
    of a 1-D array, ``],[`` for the rows of a 2-D one), without its ``edge`` brackets at each end
    (cut from the end pieces, not from the whole text: one copy less)."""
    parts = text.split(sep)
    parts[0] = parts[0][edge:]
    parts[-1] = parts[-1][:-edge]
    return parts


def objects(items: Sequence) -> np.ndarray:
    """A 1-D object array of the items as they are (a list of bytes given to numpy directly
    would first become a fixed-width bytes array)."""
    out = np.empty(len(items), dtype=object)
    out[:] = items
    return out


def distinct_texts(values: np.ndarray, fmt: Callable) -> np.ndarray:
    """``fmt(v)`` for every element of a 1-D array, computed once per distinct value (an object
    array). Floats are told apart by their bits: ``-0.0`` is not ``0.0``."""
    a = np.ascontiguousarray(values)
    if a.size == 0:
        return np.empty(0, dtype=object)
    key = a.view(np.int64) if a.dtype == np.float64 else a
    uniq, inverse = np.unique(key, return_inverse=True)
    if a.dtype == np.float64:
        uniq = uniq.view(np.float64)
    texts = np.empty(uniq.size, dtype=object)
    texts[:] = [fmt(v) for v in uniq.tolist()]
    return texts[inverse.reshape(-1)]


def _csv_special(x: float) -> bytes:
    return float_cell(x).encode()


def float_cells(
    values: np.ndarray,
    *,
    prefix: bytes = b"",
    special: Callable[[float], bytes] = _csv_special,
    like: list | None = None,
) -> list[bytes]:
    """The cells of a float column: ``prefix`` + the shortest round-trip text of each value, and
    ``special(x)`` (the whole cell) for the values outside :data:`FAST_RANGE` or every value
    without the ``fast`` extra; ``special`` must be ``prefix + repr(x)`` for a finite ``x``.

    ``like`` collects (values, cells) of the columns formatted with the same prefix and special:
    a column equal to one of them wherever it is not NaN reuses its cells.
    """
    v = np.ascontiguousarray(values, dtype=np.float64)
    ok = v == v
    bits = v.view(np.int64)
    probe = np.flatnonzero(ok)[:8]
    for other, cells in like or ():
        if other.shape != v.shape or not np.array_equal(bits[probe], other.view(np.int64)[probe]):
            continue
        if np.array_equal(bits[ok], other.view(np.int64)[ok]):
            if ok.all():
                return cells
            out = objects(cells)
            out[~ok] = special(float("nan"))
            return out.tolist()
    out = _float_cells(v, prefix, special)
    if like is not None:
        like.append((v, out))
    return out


def _float_cells(v: np.ndarray, prefix: bytes, special: Callable) -> list[bytes]:
    if v.size == 0:
        return []
    a = np.abs(v)
    fast = ((a >= FAST_RANGE[0]) & (a < FAST_RANGE[1])) | (a == 0)
    if _orjson() is None or not fast.any():
        return distinct_texts(v, special).tolist()
    text = _dumps(v)  # every value (NaN and infinite as null): the others are replaced below
    if prefix:  # the prefix before each value (it may hold commas: cut at a NUL instead)
        cells = (prefix + text[1:-1].replace(b",", b"\0" + prefix)).split(b"\0")
    else:
        cells = _split(text, b",", 1)
    slow = np.flatnonzero(~fast)
    for i, cell in zip(slow.tolist(), distinct_texts(v[slow], special).tolist(), strict=True):
        cells[i] = cell
    return cells


def int_cells(values: np.ndarray, *, prefix: bytes = b"") -> list[bytes]:
    """The cells of an integer column: ``prefix`` + the decimal text of each value."""
    a = np.ascontiguousarray(values, dtype=np.int64)
    if a.size == 0:
        return []
    if _orjson() is not None:
        text = _dumps(a)
        if prefix:
            return (prefix + text[1:-1].replace(b",", b"\0" + prefix)).split(b"\0")
        return _split(text, b",", 1)
    return distinct_texts(a, lambda x: prefix + str(x).encode()).tolist()


def object_cells(values: np.ndarray, fmt: Callable[[object], bytes]) -> list[bytes]:
    """``fmt(v)`` of each element of an object (or text) array, once per distinct value."""
    items = np.asarray(values, dtype=object).tolist()
    texts = {v: fmt(v) for v in dict.fromkeys(items)}
    return list(map(texts.__getitem__, items))


def column_cells(a: np.ndarray, like: list | None = None) -> list[bytes]:
    """The CSV cells of one column (UTF-8), by its dtype (see the module docstring)."""
    a = np.asarray(a)
    if a.dtype == bool:
        return np.where(a, b"yes", b"no").tolist()
    if a.dtype.kind == "f":
        return float_cells(a, like=like)
    if a.dtype.kind in "iu":
        return int_cells(a)
    return object_cells(a, lambda v: text_cell(str(v)).encode())


def join_rows(columns: Sequence[list[bytes]], end: bytes = b"\n") -> bytes:
    """Cells (one list per column) as lines: the cells of a row joined by commas, ``\n``
    between the rows and ``end`` after the last. One format of all the rows at once (no text
    per row is made: a third faster than joining each row, then the rows)."""
    if not columns or not len(columns[0]):
        return end
    row = b",".join([b"%s"] * len(columns)) + b"\n"
    text = row * len(columns[0]) % tuple(itertools.chain.from_iterable(zip(*columns, strict=True)))
    return text if end == b"\n" else text[:-1] + end


def float_run_cells(arrays: Sequence[np.ndarray]) -> list[bytes]:
    """The cells of consecutive float columns, a row's cells joined by commas (``1.5,,0.35``):
    the rows of orjson's text of the 2-D block (NaN is ``null`` there, an empty cell here), and
    the rows that hold a value outside :data:`FAST_RANGE` (not zero, not NaN) replaced by their
    cells one by one. A row equal to the one before it, bit for bit (a point's parameters on
    each of its mode rows), is formatted once. Needs the ``fast`` extra."""
    block = np.ascontiguousarray(np.column_stack(arrays), dtype=np.float64)
    if block.shape[0] == 0:
        return []
    new = changed_rows(block.view(np.int64))  # bit for bit: -0.0 after 0.0 is a new row
    if new.all():
        return _block_rows(block)
    rows = objects(_block_rows(block[new]))
    return rows[np.cumsum(new) - 1].tolist()


def changed_rows(rows: np.ndarray) -> np.ndarray:
    """Which rows of a 2-D array differ from the row before them (the first row does)."""
    new = np.ones(rows.shape[0], dtype=bool)
    new[1:] = (rows[1:] != rows[:-1]).any(axis=1)
    return new


def _block_rows(block: np.ndarray) -> list[bytes]:
    """The rows of a 2-D float block as texts (:func:`float_run_cells`)."""
    a = np.abs(block)
    nan = a != a
    fast = ((a >= FAST_RANGE[0]) & (a < FAST_RANGE[1])) | (a == 0) | nan
    slow = np.flatnonzero(~fast.all(axis=1))
    text = _dumps(block)  # [[1.5,null,0.35],[...]]: the rows between "],["
    if nan.any():  # NaN: an empty cell. orjson's numbers hold no n, u or l: deleting those
        text = text.translate(None, b"nul")  # bytes deletes exactly the nulls (faster than replace)
    rows = _split(text, b"],[", 2)
    if slow.size:
        columns = [float_cells(block[slow, j]) for j in range(block.shape[1])]
        for i, row in zip(slow.tolist(), join_rows(columns, end=b"").split(b"\n"), strict=True):
            rows[i] = row
    return rows


def _codes(a: np.ndarray) -> tuple[np.ndarray, list[bytes]]:
    """(codes, texts) of a column that is not float: its cells are ``texts[codes]`` (the texts of
    :func:`column_cells`, each distinct value once)."""
    if a.dtype == bool:
        return a.astype(np.int64), [b"no", b"yes"]
    if a.dtype.kind in "iu":
        a = a.astype(np.int64)
        low = int(a.min()) if a.size else 0
        rows, inverse = _distinct(a - low, int(a.max()) - low + 1 if a.size else 0)
        return inverse, [str(v).encode() for v in a[rows].tolist()]
    items = np.asarray(a, dtype=object).tolist()
    index = {v: k for k, v in enumerate(dict.fromkeys(items))}  # as object_cells: by value
    codes = np.fromiter(map(index.__getitem__, items), dtype=np.int64, count=len(items))
    return codes, [text_cell(str(v)).encode() for v in index]


def coded_run_cells(arrays: Sequence[np.ndarray]) -> list[bytes] | None:
    """The cells of consecutive columns that are not float (words, flags, levels), a row's cells
    joined by commas (``roll,roll subsidence,standard,no``): each distinct combination of values
    once. None when the combinations are too many to number in an int64 (the caller writes the
    columns one by one)."""
    coded = [_codes(np.asarray(a)) for a in arrays]
    size = math.prod(len(texts) for _c, texts in coded)  # the combinations there can be
    if size >= 2**62:
        return None
    key = np.zeros(len(coded[0][0]), dtype=np.int64)
    for codes, texts in coded:  # mixed radix: one number per combination
        key = key * len(texts) + codes
    rows, inverse = _distinct(key, size)
    combos = [b",".join(texts[codes[i]] for codes, texts in coded) for i in rows.tolist()]
    return objects(combos)[inverse].tolist()


TABLE = 1 << 16
"""Below this many possible values, :func:`_distinct` counts through a table instead of sorting."""


def _distinct(key: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """(a row of each distinct value in increasing order, the index of each row's value among
    them) of integers ``0 <= key < size``: ``np.unique(key, return_index=True,
    return_inverse=True)`` but for the row picked, through a table of ``size`` entries when it
    is small (no sort: a block's levels and word combinations take a few values)."""
    if size > TABLE:
        _u, rows, inverse = np.unique(key, return_index=True, return_inverse=True)
        return rows, inverse.reshape(-1)
    seen = np.zeros(size, dtype=bool)
    seen[key] = True
    row = np.zeros(size, dtype=np.int64)
    row[key] = np.arange(key.size)  # some row holding each value
    return row[seen], (np.cumsum(seen) - 1)[key]


def _parts(arrays: Sequence[np.ndarray]) -> list[list[bytes]]:
    """The cells of a block: a run of two or more float columns as one part (with the extra), a
    run of two or more other columns as one part, the other columns one by one."""
    like: list = []
    parts = []
    for floats, group in itertools.groupby(arrays, key=lambda a: np.asarray(a).dtype.kind == "f"):
        run = list(group)
        cells = None
        if len(run) >= 2 and floats and _orjson() is not None:
            cells = float_run_cells(run)
        elif len(run) >= 2 and not floats:
            cells = coded_run_cells(run)
        if cells is not None:
            parts.append(cells)
        else:
            parts += [column_cells(a, like) for a in run]
    return parts


def csv_bytes(arrays: Sequence[np.ndarray]) -> bytes:
    """:func:`csv_lines` in UTF-8."""
    if not arrays or not len(arrays[0]):
        return b""
    return join_rows(_parts(arrays))


def csv_lines(arrays: Sequence[np.ndarray]) -> str:
    """The CSV lines of a block of columns (equal lengths), each ending in a newline; exactly
    :func:`csv_lines_plain`."""
    return csv_bytes(arrays).decode()


def write_text(stream: TextIO, data: bytes | Sequence[bytes]) -> None:
    """Write UTF-8 text (one bytes, or pieces written one after the other) to a text stream:
    straight to its byte buffer when it is a UTF-8 file that does not translate newlines (a file
    of :func:`flightmech_cli.output.open_output`, stdout), decoded otherwise."""
    pieces = [data] if isinstance(data, bytes) else data
    buffer = getattr(stream, "buffer", None)
    encoding = getattr(stream, "encoding", None) or ""
    try:
        utf8 = codecs.lookup(encoding).name == "utf-8"
    except LookupError:
        utf8 = False
    if buffer is not None and utf8 and os.linesep == "\n":
        stream.flush()
        buffer.writelines(pieces)
    else:
        stream.write(b"".join(pieces).decode())


@contextlib.contextmanager
def written_behind(stream: TextIO) -> Iterator[Callable[[bytes | Sequence[bytes]], None]]:
    """A ``write(data)`` of UTF-8 blocks to ``stream`` (:func:`write_text`) done on a background
    thread, one block behind: the caller formats the next block while the operating system takes
    this one (a write releases the interpreter lock). At most two blocks are held (the one being
    written and the caller's). Nothing else may write to ``stream`` inside the ``with``; at its
    end the last block is written. An error of a write (a full disk, a closed pipe) is raised at
    the next ``write`` or at the end; when the body raises, the block in flight is waited for and
    the body's error is the one raised."""
    from concurrent.futures import ThreadPoolExecutor

    pending = None
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="flightmech-write") as pool:

        def write(data: bytes | Sequence[bytes]) -> None:
            nonlocal pending
            if pending is not None:
                pending.result()
            pending = pool.submit(write_text, stream, data)

        try:
            yield write
        except BaseException:
            if pending is not None:
                pending.exception()  # waited for; the body's error is the one that counts
            raise
        if pending is not None:
            pending.result()


def write_csv_header(stream: TextIO, columns: Sequence[str]) -> None:
    """The header line: the column names (unit-suffixed CSV names), comma separated."""
    stream.write(",".join(text_cell(c) for c in columns) + "\n")


def write_csv_block(stream: TextIO, columns: Sequence[str], arrays: Sequence[np.ndarray]) -> None:
    """Write one block of rows: ``arrays[k]`` is the column named ``columns[k]`` (1-D, all of
    one length). Cells as :func:`cell_text`; rows end in ``\\n``."""
    if len(columns) != len(arrays):
        raise ValueError(f"{len(columns)} column names for {len(arrays)} arrays")
    sizes = {np.shape(a) for a in arrays}
    if len(sizes) > 1:
        raise ValueError(f"columns of different lengths in one block: {sorted(sizes)}")
    write_text(stream, csv_bytes(arrays))
