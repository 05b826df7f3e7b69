"""Reading the single-point analysis (``analyse_modes``) the same way whichever form its Mode has
(the root as ``root`` or ``eigenvalue``, the stability as a Stability or a word, the times as
``t_half`` or ``time_to_half``), so that the sweep tests compare against it field by field."""

from __future__ import annotations

import math

from flightmech.registry import Stability

FIGURE_NAMES = {"t_half": "time_to_half", "t_double": "time_to_double"}
WORDS = {Stability.STABLE: "stable", Stability.NEUTRAL: "neutral", Stability.UNSTABLE: "UNSTABLE"}


def root(mode) -> complex:
    """The mode's root (upper root of a pair) [1/s]."""
    return complex(mode.root if hasattr(mode, "root") else mode.eigenvalue)


def stability(mode) -> Stability:
    """The mode's stability as the registry's enumeration."""
    s = mode.stability
    if isinstance(s, str):
        return {"stable": Stability.STABLE, "neutral": Stability.NEUTRAL}.get(s, Stability.UNSTABLE)
    return Stability(s)


def stability_word(mode) -> str:
    """The word of the CSV: stable, neutral, UNSTABLE."""
    return WORDS[stability(mode)]


def figure(mode, key: str) -> float:
    """A figure of the registry (``t_half``) as a float; NaN where it does not apply."""
    v = getattr(mode, key) if hasattr(mode, key) else getattr(mode, FIGURE_NAMES[key])
    return math.nan if v is None else float(v)


def level(single, family: str) -> int:
    """Level of a requirement family or ``overall`` (0: not graded, 4: worse than Level 3)."""
    levels = getattr(single, "levels", None)
    if levels is not None:
        v = getattr(levels, family)
        return 0 if v is None else int(v)
    from flightmech.modal import handling_batch

    h = single.handling
    if h is None:
        return 0
    if family == "overall":
        return 4 if h.level is None else int(h.level)
    return int(getattr(handling_batch(single.batch, h.aircraft_class, h.category), family)[0])
