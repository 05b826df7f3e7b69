"""Helpers that turn result dataclasses into JSON-ready records: one scheme for every command.

The scheme (docs/api.md, "JSON"):

* keys are ASCII snake case with the SI unit as a suffix, exactly as the CSV headers
  (``t_half_s``, ``omega_n_rad_s``, ``zeta``); see :func:`unit_key`;
* numbers are numbers: a value that does not apply (the period of a real root, the time to double
  of a decaying mode) is NaN or None in the dataclass and is left out of its record; a value that
  is infinite (the times of a neutral root) is ``null``;
* complex numbers are ``{"re": ..., "im": ...}``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from .units import format_unit_suffix

OMIT = object()
"""Marker returned by :func:`json_value` for a value to leave out of its record."""


def unit_key(name: str, unit: str) -> str:
    """The key of a quantity in CSV headers and JSON records: ``t_half`` + ``s`` -> ``t_half_s``;
    a name that ends with its unit already is not suffixed twice (``magnitude_db`` + ``dB`` ->
    ``magnitude_dB``, never ``magnitude_db_dB``)."""
    suffix = format_unit_suffix(unit) if unit else ""
    if not suffix:
        return name
    if name.lower().endswith("_" + suffix.lower()):
        return name[: len(name) - len(suffix)] + suffix
    return f"{name}_{suffix}"


def json_value(v: Any) -> Any:
    """A JSON-ready value: NaN/None -> :data:`OMIT`, +-inf -> None, complex -> {re, im}."""
    if v is None:
        return OMIT
    if isinstance(v, bool):
        return v
    if isinstance(v, complex):
        if math.isnan(v.real) or math.isnan(v.imag):
            return OMIT
        return {"re": json_value(v.real), "im": json_value(v.imag)}
    if isinstance(v, float) or type(v).__name__.startswith("float"):
        x = float(v)
        if math.isnan(x):
            return OMIT
        return None if math.isinf(x) else x
    if hasattr(v, "to_dict"):
        return v.to_dict()
    if isinstance(v, dict):
        return record(v.items())
    if isinstance(v, (list, tuple)):
        return [x for x in (json_value(e) for e in v) if x is not OMIT]
    if hasattr(v, "item"):  # numpy scalar
        return json_value(v.item())
    return v


def record(items: Iterable[tuple[str, Any]]) -> Record:
    """A JSON record from (key, value) pairs, with the values that do not apply left out.

    The result is a :class:`Record`: nested in another record it keeps its nulls (infinite
    values), where a plain dict's None values are read as values that do not apply.
    """
    out = Record()
    for k, v in items:
        j = json_value(v)
        if j is not OMIT:
            out[k] = j
    return out


class Record(dict):
    """A record that is already JSON-ready, nulls included (``Record(record(items))``).

    It is its own ``to_dict()``, so that :func:`json_value` passes it through unchanged when it
    is nested in another record or list (a plain dict there would go through :func:`record`
    again, which would read its nulls as values that do not apply and leave them out).
    """

    def to_dict(self) -> Record:
        return self
