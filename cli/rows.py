"""CSV rows and JSON records from numpy columns, a block of rows at a time: the text of
``fm sweep --format csv|json`` and of the per-sample CSV of a Monte Carlo run.

* **Numbers** are written in full: a float as the shortest text that reads back as the same
  float (``repr``: ``0.35``, ``-0.0``, ``1e-05``, ``1e+16``), an integer in decimal. Formatting
  the floats is most of the work (``repr`` takes 0.2-0.4 us a value, a 10^5-point sweep has
  about 2*10^6 distinct ones), so a value is formatted once where it repeats plainly: a value
  equal, bit for bit, to the one in the row before it (a point's parameters on each of its mode
  rows) and a column equal in magnitude to an earlier one of the block wherever it has a value
  (sigma is the real part of the root, omega_n its magnitude for a real root) reuse those texts.
* **CSV**: NaN (a figure that does not apply) is an empty cell, an infinite value ``inf`` or
  ``-inf``, a flag ``yes``/``no``, a text quoted as RFC 4180 when it holds a comma, a quote or a
  line break.
* **JSON**: the records of :class:`flightmech.facts.Columns`, each exactly
  ``json.dumps(record, ensure_ascii=False)`` of :meth:`~flightmech.facts.Columns.records`: a
  NaN member left out, an infinite one ``null``, a complex one ``{"re": …, "im": …}``.

The writing itself goes through the one writer (:func:`flightmech_cli.output.open_output`); the
memory is a block's text (:data:`BLOCK` rows), whatever the size of the chunk.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import TextIO

import numpy as np

from flightmech.facts import Columns

BLOCK = 4096
"""Rows formatted at once [-]: bounds the memory of the texts."""

CSV_SPECIAL = {"nan": "", "inf": "inf", "-inf": "-inf"}
JSON_SPECIAL = {"nan": "", "inf": "null", "-inf": "null"}
"""The text of NaN (``""``: an empty cell, a member left out) and of the infinities."""


def objects(items) -> np.ndarray:
    """A 1-D object array of the items as they are."""
    out = np.empty(len(items), dtype=object)
    out[:] = items
    return out


def float_texts(values: np.ndarray, special: dict, seen: list | None = None) -> np.ndarray:
    """The text of each float (an object array): ``repr`` of a finite value, ``special`` of
    NaN and the infinities.

    A value equal, bit for bit, to the one in the row before it reuses its text. ``seen``
    collects the (bits, texts) of the float columns of a block: a column whose values have the
    magnitudes of an earlier column's wherever it has a value (σ is the real part of the root,
    ω_n its magnitude for a real root) takes that column's texts, the sign flipped where the
    signs differ (``repr(-x)`` is ``"-" + repr(x)``)."""
    a = np.asarray(values, dtype=np.float64)
    bits = a.view(np.int64)
    here = ~np.isnan(a)
    finite = np.isfinite(a)
    out = _seen_texts(bits, here, seen or ())
    if out is None:
        new = np.ones(a.size, dtype=bool)
        new[1:] = bits[1:] != bits[:-1]
        new &= finite
        out = objects(["", *map(float.__repr__, a[new].tolist())])[np.cumsum(new)]
        if seen is not None:
            seen.append((bits, out))
    if not finite.all():
        out[~here] = special["nan"]
        out[a == np.inf] = special["inf"]
        out[a == -np.inf] = special["-inf"]
    return out


MAGNITUDE = np.int64(0x7FFF_FFFF_FFFF_FFFF)
"""The bits of a float but its sign."""


def _seen_texts(bits: np.ndarray, here: np.ndarray, seen) -> np.ndarray | None:
    """The texts of a column from an earlier one of the same magnitudes where it has values
    (:func:`float_texts`), or None."""
    first = np.flatnonzero(here)[:1]
    magnitude = bits & MAGNITUDE
    for other, texts in seen:
        if not np.array_equal(other[first] & MAGNITUDE, magnitude[first]):
            continue  # the usual case, told at one value
        if not np.array_equal(other[here] & MAGNITUDE, magnitude[here]):
            continue
        out = texts.copy()
        flip = np.flatnonzero(here & (other != bits))
        out[flip] = [t[1:] if t[0] == "-" else "-" + t for t in texts[flip].tolist()]
        return out
    return None


def _words(values: np.ndarray, fmt) -> np.ndarray:
    """``fmt(v)`` of each element of an object array, once per distinct value."""
    items = values.tolist()
    texts = {v: fmt(v) for v in set(items)}
    return objects(list(map(texts.__getitem__, items)))


def text_cell(text: str) -> str:
    """A text cell, quoted as the csv module would (RFC 4180) when it holds , " or a newline."""
    if any(ch in text for ch in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def csv_cells(values: np.ndarray, seen: list | None = None) -> np.ndarray:
    """The CSV cells of one column (an object array), by its dtype (the module docstring);
    ``seen`` as :func:`float_texts`."""
    a = np.asarray(values)
    if a.dtype == bool:
        return objects(["no", "yes"])[a.astype(np.intp)]
    if a.dtype.kind == "f":
        return float_texts(a, CSV_SPECIAL, seen)
    if a.dtype.kind in "iu":
        return objects(list(map(str, a.tolist())))
    return _words(a, lambda v: text_cell(str(v)))


def csv_header(names: Sequence[str]) -> str:
    """The header line: the column names, comma separated."""
    return ",".join(text_cell(n) for n in names) + "\n"


def csv_rows(arrays: Sequence[np.ndarray]) -> str:
    """The CSV lines of a block of columns (1-D, one length), each ending in a newline."""
    if not len(arrays) or not len(arrays[0]):
        return ""
    seen: list = []
    cells = [csv_cells(a, seen).tolist() for a in arrays]
    return "\n".join(map(",".join, zip(*cells, strict=True))) + "\n"


def write_csv(stream: TextIO, arrays: Sequence[np.ndarray]) -> None:
    """Write the CSV lines of columns, :data:`BLOCK` rows at a time."""
    n = len(arrays[0]) if len(arrays) else 0
    for i in range(0, n, BLOCK):
        stream.write(csv_rows([a[i : i + BLOCK] for a in arrays]))


def _json_values(values: np.ndarray, seen: list) -> tuple[np.ndarray, np.ndarray]:
    """The JSON text of each value of a column that is not complex, and where it is not left out
    (NaN, None)."""
    a = np.asarray(values)
    if a.dtype == bool:
        return objects(["false", "true"])[a.astype(np.intp)], np.ones(a.size, dtype=bool)
    if a.dtype.kind == "f":
        return float_texts(a, JSON_SPECIAL, seen), ~np.isnan(a)
    if a.dtype.kind in "iu":
        return objects(list(map(str, a.tolist()))), np.ones(a.size, dtype=bool)
    texts = _words(a, lambda v: "" if v is None else json.dumps(v, ensure_ascii=False))
    return texts, texts != ""


def _pieces(columns: Columns, here: np.ndarray, seen: list) -> list[np.ndarray]:
    """The text of the rows of an object in pieces (object arrays, to be joined row by row):
    ``{``, each member's name (``, "key": `` after a member present in the row) and value,
    ``}``; every piece ``""`` in a row that does not have the object, or the member, and no piece
    for a member that no row has."""
    if columns.present is not None:
        here = here & columns.present
    out = [objects(["", "{"])[here.astype(np.intp)]]
    earlier = np.zeros(columns.size, dtype=bool)  # a member before this one is in the row
    for key, value in columns.members.items():
        if isinstance(value, np.ndarray) and value.dtype.kind == "c":
            ok = ~(np.isnan(value.real) | np.isnan(value.imag))
            value = Columns(columns.size, {"re": value.real, "im": value.imag}, ok)
        if isinstance(value, Columns):
            ok = here if value.present is None else here & value.present
            pieces = _pieces(value, ok, seen) if ok.any() else []
        else:
            texts, ok = _json_values(value, seen)
            ok &= here
            pieces = [texts if ok.all() else np.where(ok, texts, "")]
        if ok.any():
            name = json.dumps(key, ensure_ascii=False) + ": "
            out.append(objects(["", name, ", " + name])[ok * (1 + earlier)])
            out += pieces
            earlier |= ok
    out.append(objects(["", "}"])[here.astype(np.intp)])
    return out


def json_records(columns: Columns) -> list[str]:
    """The JSON text of each row of records held as columns: ``json.dumps(record,
    ensure_ascii=False)`` of each of :meth:`~flightmech.facts.Columns.records`."""
    pieces = _pieces(columns, np.ones(columns.size, dtype=bool), [])
    pieces = [p.tolist() for p in pieces]
    return list(map("".join, zip(*pieces, strict=True)))


def sliced(columns: Columns, start: int, stop: int) -> Columns:
    """The rows ``start:stop`` of records held as columns."""

    def part(v):
        return sliced(v, start, stop) if isinstance(v, Columns) else v[start:stop]

    present = None if columns.present is None else columns.present[start:stop]
    members = {k: part(v) for k, v in columns.members.items()}
    return Columns(max(0, min(stop, columns.size) - start), members, present)


def write_json_records(stream: TextIO, columns: Columns, first: bool) -> None:
    """Write the JSON records of the rows, ``,\\n`` between them (and before the first unless
    ``first``), :data:`BLOCK` rows at a time."""
    for i in range(0, columns.size, BLOCK):
        text = ",\n".join(json_records(sliced(columns, i, i + BLOCK)))
        stream.write(text if first and i == 0 else ",\n" + text)
