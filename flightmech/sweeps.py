"""Vectorised parameter sweeps of the lateral-directional modes.

A sweep varies one or two parameters over ``START:STOP:COUNT`` ranges (two give a grid) and, at
every point, finds the four roots of det(sI - A), names them, computes the figures of every mode
and, when the aircraft has a MIL-F-8785C class and category, the Levels. The parameters are

* condition parameters: the load factor ``n`` (``q_e = g (n - 1)/V``, alpha_e trimmed at n,
  theta_e = alpha_e; note 001 §7), the Mach number, the true airspeed, the geopotential altitude;
* any numeric field of the aircraft file by its dotted path (``aerodynamics.Cn_beta``,
  ``derivatives.l_p``, ``mass.Ix``), the file being rebuilt by the loader with the field replaced.

How the points are computed (no Python loop per point)
------------------------------------------------------
1. **Aircraft fields** (:class:`FieldTable`). For a field parameter the loader builds the
   aircraft at the two end values and at two probe values in between. Every conversion the loader
   applies to one value (units, per-deg to per-rad, b/2V to l/V, sign conventions, stability to
   body axes, primed to unprimed derivatives) is linear in that value, so the numeric fields of
   the model are an affine function of it: they are then interpolated exactly from the two ends
   (the probes must match the interpolation to 1e-10 relative, which also bounds the error).
   Where the map is not affine (``lift.alpha_1g``, the reference area of a derivative-level
   file, ``geometry.l`` with b/2V rates, ``derivatives.reference.*``...), the probes show it and
   the aircraft is rebuilt once per value of that parameter (a loop over the values of one
   parameter, not over the points of the grid).
2. **Condition and derivatives.** The fields of :class:`~flightmech.model.ConditionSpec` and of
   the aircraft become arrays over the points of a chunk; :func:`~flightmech.lateral.
   lateral_derivatives` (atmosphere, trim, q_e terms, primed derivatives) and
   :meth:`~flightmech.lateral.LateralDerivatives.state_matrix` broadcast over them.
3. **Roots and names.** The eigenvalues of the chunk's (N, 4, 4) matrices come from one
   ``numpy.linalg.eigvals`` call. The eigenvectors are not needed in full: the naming of
   :func:`flightmech.modal.classify_roots` uses the sideslip share ``|beta|/(|phi|+|beta|)`` and
   the Levels use ``|phi/beta|``, and both follow from the structure of A (rows 2 and 3 give p and
   r per unit beta, row 1 gives phi; :func:`_phi_beta_components`). Where that closed form is
   degenerate (a mode without sideslip, e.g. a decoupled roll) the point falls back to
   ``numpy.linalg.eig``. Naming (:func:`flightmech.modal.classify_roots`), figures
   (:func:`flightmech.modal.mode_metrics`) and Levels (:func:`flightmech.modal.handling_batch`)
   are the modes module's own batched functions: the sweep has no classifier of its own, so a
   sweep point equals ``fm modes`` at that point.
   The work arrays hold one row per root (shape (4, points), so that every operation runs over
   long contiguous arrays); the eigenvector components and the matching of the tracker go block
   by block (:data:`EIGEN_BLOCK`, :data:`MATCH_BLOCK` points) to stay in the cache. Layout and
   blocks change the order in which the points are visited, not a result.
4. **Tracking** (:func:`track_roots`). Names must not jump where two roots cross. The roots are
   followed from point to point along the sweep by the assignment (of the 24 permutations of 4
   roots) that is nearest to a linear extrapolation of the two previous points, a vectorised
   fixed-point iteration over the whole chunk, and the permutations are composed by a prefix scan.
   The names of the first point of the notes' pattern are carried along the tracks: where the
   classifier puts the same roots in the same groups (roll/spiral, dutch roll) but orders them
   differently (after a crossing of the roll and spiral roots, say), the tracked order is kept.
   Where it regroups them, its names are taken and the point is marked ``renamed``.
5. **Chunks.** Points are processed in chunks (:data:`CHUNK` points) and yielded one chunk at a
   time, so a 10^6-point sweep streams with bounded memory; the tracker carries the last two
   points from one chunk to the next.

References
----------
note 001 §7 (the state equation, the roots and their naming, the effect of q_e = g (n - 1)/V);
docs/model.md §3 (a robust tool must not assume the pattern of the roots); MIL-F-8785C 3.3.1 through
:mod:`flightmech.modal` and :mod:`flightmech.handling`.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, fields, replace

import numpy as np

from . import units as U
from .errors import InputError, Problem, TrimError
from .model import Aircraft, ConditionSpec

CHUNK = 32768
"""Points per chunk [-]: bounds the memory of a sweep (about 60 MB of work arrays per chunk)."""

MAX_POINTS = 20_000_000
"""Largest number of points of one sweep [-]."""

MAX_SWEPT = 2
"""At most two swept parameters (a line or a grid)."""

AFFINE_RTOL = 1e-10
"""Relative tolerance of the affinity check of a field parameter (see the module docstring)."""

PROBES = (0.381966011250105, 0.7236067977499789)
"""Fractions of the range where the affinity of a field parameter is probed."""

VECTOR_RTOL = 1e-8
"""Largest relative residual of the closed-form eigenvector before falling back to eig [-]."""

CONDITION_PARAMETERS = {
    # name: (option, symbol, display unit, accepted dimensions, CSV/JSON name)
    "load_factor": ("--load-factor", "n", "", (U.DIMENSIONLESS,), "n"),
    "mach": ("--mach", "M", "", (U.DIMENSIONLESS, U.MACH), "mach"),
    "speed": ("--speed", "V", "m/s", (U.SPEED, U.MACH), "V"),
    "altitude": ("--altitude", "H", "m", (U.LENGTH,), "altitude"),
}
"""The condition parameters a sweep can vary."""

MODE_KEYS = (
    "spiral",
    "roll",
    "roll_spiral",
    "dutch_roll",
    "dutch_roll_slow",
    "dutch_roll_fast",
)
"""Named modes, in the order of the rows of a point (as :func:`flightmech.modal.analyse_modes`)."""

MODE_LABELS = {
    "spiral": "spiral",
    "roll": "roll subsidence",
    "roll_spiral": "coupled roll-spiral",
    "dutch_roll": "dutch roll",
    "dutch_roll_slow": "dutch roll, slow root (overdamped)",
    "dutch_roll_fast": "dutch roll, fast root (overdamped)",
    "root": "root (not named)",
}
"""Display names of the modes."""

LEVEL_OF = {
    "spiral": "spiral",
    "roll": "roll",
    "roll_spiral": "roll_spiral",
    "dutch_roll": "dutch_roll",
    "dutch_roll_slow": "dutch_roll",
    "dutch_roll_fast": "dutch_roll",
}
"""Which Level of :class:`flightmech.modal.HandlingBatch` grades each mode."""


# ------------------------------------------------------------------------------------------------
# Parameters and ranges
# ------------------------------------------------------------------------------------------------

_RANGE_RE = re.compile(r"^\s*(.*?)\s*:\s*(.*?)\s*:\s*([^:]*?)\s*$")
_NUMBER_UNIT_RE = re.compile(r"^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$")


def parse_range(text: str, name: str) -> tuple[str, str, int] | None:
    """Split ``START:STOP:COUNT``; None when ``text`` is a single value.

    Parameters
    ----------
    text : str
        The value as typed, e.g. ``"-1:6:71"`` or ``"0:40000ft:41"``.
    name : str
        Option or field named in messages.

    Returns
    -------
    (start text, stop text, count) or None

    Raises
    ------
    InputError
        Malformed range or a count that is not a whole number from 1 to :data:`MAX_POINTS`.
    """
    if ":" not in text:
        return None
    m = _RANGE_RE.match(text)
    if m is None or not m.group(1) or not m.group(2) or not m.group(3):
        raise InputError(
            Problem(
                f'invalid range (expected START:STOP:COUNT such as -1:6:71, got "{text}")', name
            )
        )
    start, stop, count_text = m.groups()
    try:
        count = int(count_text)
    except ValueError:
        raise InputError(
            Problem(
                f'invalid count (expected a whole number of points, got "{count_text}" in '
                f'"{text}")',
                name,
            )
        ) from None
    if not 1 <= count <= MAX_POINTS:
        raise InputError(
            Problem(f"invalid count (expected 1 to {MAX_POINTS} points, got {count})", name)
        )
    return start, stop, count


@dataclass(frozen=True)
class SweepAxis:
    """One parameter of a sweep.

    Attributes
    ----------
    name : str
        A condition parameter of :data:`CONDITION_PARAMETERS` (``load_factor``, ``mach``,
        ``speed``, ``altitude``) or the dotted path of a field of the aircraft file.
    values : ndarray
        Condition parameters: SI values [-, -, m/s, m]. Fields: the numbers as typed, in
        :attr:`unit`.
    unit : str
        Display unit of :attr:`values` ("" for none).
    texts : tuple of str
        Fields only: each value as given to the loader (number and unit).
    """

    name: str
    values: np.ndarray
    unit: str = ""
    texts: tuple[str, ...] = ()

    @property
    def is_field(self) -> bool:
        """True for a field of the aircraft file, False for a condition parameter."""
        return self.name not in CONDITION_PARAMETERS

    @property
    def size(self) -> int:
        """Number of values."""
        return int(self.values.size)

    @property
    def symbol(self) -> str:
        """Display symbol: n, M, V, H, or the last part of the field path (``Cn_beta``)."""
        return CONDITION_PARAMETERS[self.name][1] if not self.is_field else self.name.split(".")[-1]

    @property
    def key(self) -> str:
        """CSV/JSON column base name: n, mach, V, altitude or the field path."""
        return CONDITION_PARAMETERS[self.name][4] if not self.is_field else self.name


def condition_axis(name: str, text: str) -> SweepAxis:
    """A condition parameter from ``START:STOP:COUNT`` or a single value.

    Each end may carry a unit (``0:40000ft:41``, ``FL100:FL400:31``, ``200kt:300kt:11``); a bare
    start takes the unit of the stop. ``--speed`` values in Mach make a Mach axis.

    Raises
    ------
    InputError
        Naming the option: bad range, bad unit, ends of different dimensions.
    """
    if name not in CONDITION_PARAMETERS:
        raise ValueError(f"not a condition parameter: {name!r}")
    option, _sym, unit, dims, _key = CONDITION_PARAMETERS[name]
    rng = parse_range(text, option)
    start, stop, count = rng if rng is not None else (text, text, 1)
    qstop = _parse(stop, option, dims)
    if _NUMBER_UNIT_RE.match(start) and not _NUMBER_UNIT_RE.match(start).group(2) and qstop.unit:
        start = f"{start} {qstop.unit}"
    qstart = _parse(start, option, dims)
    if qstart.dimension != qstop.dimension:
        raise InputError(
            Problem(
                f"range ends of different kinds (expected both in {qstop.dimension}, got "
                f'"{qstart.text}" and "{qstop.text}")',
                option,
            )
        )
    if qstart.dimension == U.MACH and name == "speed":
        name, unit = "mach", ""
    values = (
        np.linspace(qstart.value, qstop.value, count) if count > 1 else np.array([qstart.value])
    )
    return SweepAxis(name, values, unit)


def _parse(text: str, option: str, dims) -> U.Quantity:
    try:
        return U.parse_quantity(text, dims)
    except InputError as exc:
        raise InputError(Problem(exc.problems[0].message, option)) from None


def field_axis(path: str, text: str) -> SweepAxis:
    """A field of the aircraft file from ``START:STOP:COUNT`` or a single value.

    The numbers are spaced linearly as typed; a unit (``8000:10000kg*m^2:5``) is kept and the
    loader converts each value as it would the file's own text.

    Raises
    ------
    InputError
        Naming ``--set PATH``: bad range, an end that is not a number, different units at the two
        ends.
    """
    where = f"--set {path}"
    rng = parse_range(text, where)
    if rng is None:
        return SweepAxis(path, np.array([np.nan]), "", (text.strip(),))
    start, stop, count = rng
    ends = []
    for t in (start, stop):
        m = _NUMBER_UNIT_RE.match(t)
        if m is None:
            raise InputError(
                Problem(f'not a number (expected "NUMBER" or "NUMBER UNIT", got "{t}")', where)
            )
        ends.append((float(m.group(1)), m.group(2)))
    (a, ua), (b, ub) = ends
    if not (math.isfinite(a) and math.isfinite(b)):
        raise InputError(Problem(f'not a finite number (got "{text}")', where))
    if ua and ub and ua != ub:
        raise InputError(
            Problem(
                f'different units at the two ends (expected one unit, got "{ua}", "{ub}")', where
            )
        )
    unit = ua or ub
    values = np.linspace(a, b, count) if count > 1 else np.array([a])
    return SweepAxis(path, values, unit, tuple(_value_text(v, unit) for v in values))


def _value_text(v: float, unit: str) -> str:
    return f"{float(v)!r} {unit}".strip()


# ------------------------------------------------------------------------------------------------
# Aircraft fields as arrays
# ------------------------------------------------------------------------------------------------

_SECTIONS = ("geometry", "mass", "aero", "lift", "condition")


def _leaves(ac: Aircraft) -> dict[tuple[str, str], object]:
    """The numeric (and flag) fields of the sections of a model that a field can change."""
    out: dict[tuple[str, str], object] = {}
    for sec in _SECTIONS:
        obj = getattr(ac, sec)
        if obj is None:
            out[(sec, "")] = None
            continue
        for f in fields(obj):
            out[(sec, f.name)] = getattr(obj, f.name)
    return out


def _numeric(v) -> bool:
    return isinstance(v, float | int) and not isinstance(v, bool)


@dataclass(frozen=True)
class FieldTable:
    """The aircraft at every combination of the values of the field parameters.

    Attributes
    ----------
    base : Aircraft
        The aircraft at the first value of every field parameter.
    varying : dict
        ``(section, field) -> ndarray`` of shape (K1[, K2]) over the values of the field
        parameters, for the fields that change.
    shape : tuple
        (K1[, K2]).
    methods : tuple of str
        Per field parameter: "interpolated" (affine, from 2 loads) or "rebuilt" (one load per
        value).
    warnings : tuple of Problem
        Loader warnings met on the way (each once).
    """

    base: Aircraft
    varying: dict
    shape: tuple
    methods: tuple[str, ...]
    warnings: tuple[Problem, ...] = ()

    def aircraft(self, index: tuple[np.ndarray, ...]) -> Aircraft:
        """The aircraft with array fields at the given indices (one index array per axis)."""
        if not self.varying:
            return self.base
        changes: dict[str, dict[str, np.ndarray]] = {}
        for (sec, name), arr in self.varying.items():
            changes.setdefault(sec, {})[name] = arr[index]
        ac = self.base
        for sec, vals in changes.items():
            ac = replace(ac, **{sec: replace(getattr(ac, sec), **vals)})
        return ac


def field_paths(path: str) -> list[str]:
    """Dotted paths of every scalar value of an aircraft file (for "did you mean")."""
    from .loader import parse_yaml, read_text, resolve_path

    root = parse_yaml(read_text(resolve_path(path), str(path)), str(path))
    out: list[str] = []

    def walk(node, prefix: str) -> None:
        if node.kind == "map":
            for k, v in node.value.items():
                walk(v, f"{prefix}.{k}" if prefix else k)
        elif node.kind == "scalar" and prefix:
            out.append(prefix)

    walk(root, "")
    return out


def check_field_paths(path: str, names: Sequence[str]) -> None:
    """Raise an InputError with a "did you mean" for every path that is not a field of the file.

    A path whose last part is the name of exactly one field elsewhere in the file is pointed to
    it (``lateral.Cn_beta`` -> ``aerodynamics.Cn_beta``).
    """
    from .loader import did_you_mean

    known = field_paths(path)
    problems = []
    for name in names:
        if name in known:
            continue
        leaf = name.rsplit(".", 1)[-1]
        same_leaf = [k for k in known if k.rsplit(".", 1)[-1] == leaf]
        hint = same_leaf[0] if len(same_leaf) == 1 else did_you_mean(name, known)
        if hint is None:
            hint = did_you_mean(leaf, [k.rsplit(".", 1)[-1] for k in known])
            hint = next((k for k in known if k.endswith("." + hint)), None) if hint else None
        extra = f', did you mean "{hint}"?' if hint else " (fm check FILE lists the fields)"
        problems.append(
            Problem(f'no field "{name}" in the file (expected a field path{extra})', "--set", path)
        )
    if problems:
        raise InputError(problems)


def _load(path: str, overrides: dict[str, str]) -> tuple[Aircraft, tuple[Problem, ...]]:
    from .loader import load_aircraft

    loaded = load_aircraft(path, overrides=overrides or None)
    return loaded.aircraft, loaded.warnings


def _affine(ends: tuple[dict, dict], probes: Sequence[tuple[float, dict]]) -> bool:
    """True when every field of the probes is the interpolation of the ends (or unchanged)."""
    e0, e1 = ends
    if e0.keys() != e1.keys():
        return False
    for key, v0 in e0.items():
        v1 = e1[key]
        if _numeric(v0) and _numeric(v1):
            for t, probe in probes:
                vp = probe.get(key)
                if not _numeric(vp):
                    return False
                interp = v0 + t * (v1 - v0)
                scale = max(abs(v0), abs(v1), abs(vp), 1e-300)
                if abs(interp - vp) > AFFINE_RTOL * scale:
                    return False
        elif v0 != v1 or any(probe.get(key) != v0 for _, probe in probes):
            return False
    return True


def _line(
    path: str, axis: SweepAxis, fixed: dict[str, str], warnings: dict[str, Problem]
) -> tuple[list[dict], str]:
    """Leaves of the aircraft at every value of one field axis (other fields fixed)."""

    def leaves_at(text: str) -> dict:
        ac, warns = _load(path, {**fixed, axis.name: text})
        for w in warns:
            warnings.setdefault(str(w), w)
        return _leaves(ac)

    k = axis.size
    first = leaves_at(axis.texts[0])
    if k == 1:
        return [first], "single value"
    last = leaves_at(axis.texts[-1])
    v0, v1 = float(axis.values[0]), float(axis.values[-1])
    probes = [(t, leaves_at(_value_text(v0 + t * (v1 - v0), axis.unit))) for t in PROBES]
    if _affine((first, last), probes):
        out = []
        for i, v in enumerate(axis.values):
            t = (float(v) - v0) / (v1 - v0)
            if i == 0:
                out.append(first)
            elif i == k - 1:
                out.append(last)
            else:
                out.append(
                    {
                        key: (a + t * (last[key] - a) if _numeric(a) else a)
                        for key, a in first.items()
                    }
                )
        return out, "interpolated"
    return [first] + [leaves_at(t) for t in axis.texts[1:-1]] + [last], "rebuilt"


def field_table(
    path: str, axes: Sequence[SweepAxis], fixed: dict[str, str] | None = None
) -> FieldTable:
    """Build the aircraft over the values of up to two field parameters.

    Parameters
    ----------
    path : str
        Aircraft file (bare names resolve to the bundled files).
    axes : sequence of SweepAxis
        Field parameters (0, 1 or 2).
    fixed : dict, optional
        Single-value field overrides (path -> text) applied to every load.

    Returns
    -------
    FieldTable

    Raises
    ------
    InputError
        Unknown paths (with "did you mean"), or a value the loader rejects.
    """
    fixed = dict(fixed or {})
    warnings: dict[str, Problem] = {}
    if not axes:
        ac, warns = _load(path, fixed)
        return FieldTable(ac, {}, (), (), tuple(warns))
    if len(axes) > 2:
        raise InputError(f"at most two field parameters can be swept (got {len(axes)})")
    if len(axes) == 1:
        rows, method = _line(path, axes[0], fixed, warnings)
        grid = [rows]  # grid[j][i]: j over the (absent) second axis
        methods = (method,)
        shape = (axes[0].size,)
    else:
        # the longer axis by interpolation, one line per value of the shorter one
        long_i = 0 if axes[0].size >= axes[1].size else 1
        short = axes[1 - long_i]
        grid, methods_seen = [], set()
        for text in short.texts:
            rows, method = _line(path, axes[long_i], {**fixed, short.name: text}, warnings)
            grid.append(rows)
            methods_seen.add(method)
        method_long = "rebuilt" if "rebuilt" in methods_seen else "interpolated"
        method_short = "rebuilt" if short.size > 1 else "single value"
        methods = (method_long, method_short) if long_i == 0 else (method_short, method_long)
        shape = (axes[0].size, axes[1].size)
    base_leaves = grid[0][0]
    varying: dict = {}
    for key, v in base_leaves.items():
        if not _numeric(v):
            continue
        if len(axes) == 1:
            arr = np.array([row[key] for row in grid[0]], dtype=float)
        else:
            arr = np.array([[row[key] for row in line] for line in grid], dtype=float)
            if long_i == 0:
                arr = arr.T  # grid[j][i] -> [i, j]
        if np.any(arr != arr.flat[0]):
            varying[key] = arr
    base, _ = _load(path, {**fixed, **{a.name: a.texts[0] for a in axes}})
    for key in varying:
        if key[1] == "":
            raise InputError("a field parameter removes a whole section of the model")
    return FieldTable(base, varying, shape, tuple(methods), tuple(warnings.values()))


# ------------------------------------------------------------------------------------------------
# Root tracking
# ------------------------------------------------------------------------------------------------

_PERMS = np.array(list(itertools.permutations(range(4))), dtype=np.intp)
"""The 24 permutations of 4 roots."""
SPARSE_EVENTS = 64
"""Up to this many reordering steps per chunk, the permutations are composed step by step."""
_PERM_FLAT = np.arange(4) * 4 + _PERMS
"""Flat indices into a (4, 4) distance matrix of each permutation's entries."""
MATCH_BLOCK = 4096
"""Point pairs per block of :func:`_best_match` (its (4, 4, block) work arrays fit the cache)."""
_ROOT = np.arange(4)[:, None]
"""Root indices as a column, to compare with rows of indices."""

# Tracking works on "rows": arrays (4, ...) with one row per root (or per track) and the points
# along the last axis, so that every operation runs over long contiguous arrays. A permutation
# of each point is then a (4, ...) int array: row s holds the image of s.


def _squared_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b|^2 of complex arrays, as (Re a - Re b)^2 + (Im a - Im b)^2."""
    d = np.subtract(a.real, b.real)
    np.square(d, out=d)
    di = np.subtract(a.imag, b.imag)
    np.square(di, out=di)
    d += di
    return d


def _separation(roots: np.ndarray) -> np.ndarray:
    """Squared distance from each root to the nearest other root of its point: rows (4, ...)."""
    q = {}
    for i, j in itertools.combinations(range(4), 2):
        q[i, j] = q[j, i] = _squared_distance(roots[i], roots[j])
    sep = np.empty(roots.shape)
    for s in range(4):
        a, b, c = (q[s, j] for j in range(4) if j != s)
        np.minimum(np.minimum(a, b), c, out=sep[s])
    return sep


CLEAR_MATCH = 0.05
"""A point whose every root lies within sqrt(CLEAR_MATCH) ~ 0.22 of its gap to the other roots
from its reference is matched by the identity without searching (see :func:`_best_match`)."""


def _best_match(
    reference: np.ndarray, roots: np.ndarray, separation: np.ndarray | None = None
) -> np.ndarray:
    """Permutation p minimising sum_s |roots[p[s]] - reference[s]|^2, for every point.

    ``reference`` and ``roots`` are rows (4, M) (root s of point m at [s, m]); returns (4, M)
    int. Where the nearest root of every reference is a different one, that is the optimum (the
    nearest root is the first of the nearest in index order); only the other points (near
    collisions) search the 24 permutations.

    A point where every reference s is within ``CLEAR_MATCH`` (squared) of the gap between root
    s and the other roots (``separation``, :func:`_separation` of ``roots``) is the identity: root
    s is then nearer to reference s than any other root by a factor above 3, far beyond
    rounding, so the search would give the same. Only the other points are searched.
    """
    m = reference.shape[1]
    best = np.empty((4, m), dtype=np.intp)
    best[...] = _ROOT
    if separation is None:
        separation = _separation(roots)
    clear = (_squared_distance(reference, roots) < CLEAR_MATCH * separation) & (separation > 1e-290)
    clear &= separation < 1e290  # no overflow or underflow in the distances
    search = ~np.logical_and.reduce(clear, axis=0)
    if search.all():
        _search(reference, roots, best)
    elif search.any():
        k = np.flatnonzero(search)
        out = np.empty((4, k.size), dtype=np.intp)
        _search(reference[:, k], roots[:, k], out)
        best[:, k] = out
    return best


def _search(reference: np.ndarray, roots: np.ndarray, best: np.ndarray) -> None:
    """:func:`_best_match` by distances, into ``best`` (4, M), block by block."""
    m = reference.shape[1]
    for k in range(0, m, MATCH_BLOCK):
        blk = slice(k, k + MATCH_BLOCK)
        # squared distances (4 references, 4 roots, b), real and imaginary parts apart
        dist = _squared_distance(reference[:, None, blk], roots[None, :, blk])
        b = best[:, blk]
        if np.isnan(dist).any():  # argmin's rule for NaN (the first NaN wins), on the block
            b[...] = np.argmin(dist, axis=1)
        else:
            b[...] = 0
            low = dist[:, 0].copy()
            for j in (1, 2, 3):  # argmin over the roots, the first one on a tie
                np.copyto(b, j, where=dist[:, j] < low)
                np.minimum(low, dist[:, j], out=low)
        seen = np.bitwise_or.reduce(np.left_shift(1, b), axis=0)
        clash = seen != 0b1111
        if clash.any():
            d = dist[:, :, clash].reshape(16, -1).T
            cost = d[:, _PERM_FLAT].sum(axis=-1)  # (K, 24)
            b[:, clash] = _PERMS[np.argmin(cost, axis=-1)].T


def _inverse(perm: np.ndarray) -> np.ndarray:
    """Inverse of permutations given as rows (4, ...)."""
    inv = np.full(perm.shape, 3, dtype=np.intp)
    for s in (2, 1, 0):
        np.copyto(inv, s, where=perm[s] == _ROOT.reshape((4,) + (1,) * (perm.ndim - 1)))
    return inv


def _take_rows(rows: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """``out[s, ..., m] = rows[idx[s, ..., m], ..., m]``: pick along the root axis."""
    flat = np.ascontiguousarray(rows).reshape(4, -1)
    i = idx.reshape(4, -1)
    n = flat.shape[1]
    return np.take(flat.reshape(-1), i * n + np.arange(n)).reshape(idx.shape)


def _compose_scan(steps: np.ndarray) -> np.ndarray:
    """Prefix composition of permutations along the last axis.

    ``steps[:, ..., k]`` (rows) maps the raw index of each root at point k to its raw index at
    point k + 1. Returns ``idx`` (4, ..., L), L = K + 1, with ``idx[:, ..., 0]`` the identity and
    ``idx[s, ..., k]`` the raw index at point k of the root that is raw index s at point 0
    (Hillis-Steele doubling, log2(L) vectorised rounds).
    """
    shape = steps.shape[1:-1]
    moves = np.any(steps != _ROOT.reshape((4,) + (1,) * (steps.ndim - 1)), axis=0)
    lines = steps.reshape(4, -1, steps.shape[-1])
    n, length = lines.shape[1], lines.shape[2] + 1
    idx = np.empty((4, n, length), dtype=np.intp)
    idx[...] = _ROOT[:, :, None]
    if moves.sum() <= SPARSE_EVENTS:
        # Usually the eigenvalue order barely changes along a sweep: apply the few steps that
        # reorder the roots to the runs of points after them (a loop over those steps only).
        for line, k in zip(*np.nonzero(moves.reshape(n, -1)), strict=True):
            idx[:, line, k + 1 :] = lines[:, line, k][idx[:, line, k]][:, None]
        return idx.reshape((4,) + shape + (length,))
    idx[:, :, 1:] = lines
    d = 1
    while d < length:
        idx[:, :, d:] = np.take_along_axis(idx[:, :, d:], idx[:, :, :-d], axis=0)
        d *= 2
    return idx.reshape((4,) + shape + (length,))


def _track(R: np.ndarray, passes: int = 8) -> np.ndarray:
    """:func:`track_roots` on rows: ``R`` (4, ..., L) complex -> ``idx`` (4, ..., L) int."""
    length = R.shape[-1]
    if length == 1:
        return np.broadcast_to(_ROOT.reshape((4,) + (1,) * (R.ndim - 1)), R.shape).copy()

    gap = _separation(R)  # of each root to the others of its point

    def match(ref: np.ndarray, first: int) -> np.ndarray:  # ref against the points first..L-1
        shape = ref.shape
        raw, sep = (x[..., first:].reshape(4, -1) for x in (R, gap))
        return _best_match(ref.reshape(4, -1), raw, sep).reshape(shape)

    steps = match(R[..., :-1], 1)  # raw at k -> raw at k + 1
    for _ in range(passes):
        if length < 3:
            break
        prev = steps[..., :-1]  # raw index at k-1 -> raw index at k (k = 1 .. L-2)
        here = R[..., 1:-1]
        predicted = 2 * here - R[..., :-2]  # right where prev is the identity
        moved = np.any(prev != _ROOT.reshape((4,) + (1,) * (prev.ndim - 1)), axis=0)
        if moved.any():  # elsewhere the root at k-1 of each raw index at k
            inv = _inverse(prev[:, moved])  # raw index at k -> raw index at k-1
            before = _take_rows(R[..., :-2][:, moved], inv)
            predicted[:, moved] = 2 * here[:, moved] - before
        new = steps.copy()
        new[..., 1:] = match(predicted, 2)
        if np.array_equal(new, steps):
            break
        steps = new
    return _compose_scan(steps)


def track_roots(roots: np.ndarray, *, passes: int = 8) -> np.ndarray:
    """Follow the roots along a sweep so that each track is continuous.

    Parameters
    ----------
    roots : ndarray, complex, (..., L, 4)
        Roots at L consecutive points of one or more lines (leading axes), in any order [1/s].
    passes : int
        Most refinement passes of the extrapolated matching.

    Returns
    -------
    ndarray, int, (..., L, 4)
        ``idx[..., k, s]``: the index in ``roots[..., k, :]`` of the root on track s, where track s
        starts at ``roots[..., 0, s]``.

    Notes
    -----
    Step 1 matches each point to the previous one by nearest distance. Step 2 predicts each root
    at point k by linear extrapolation of its positions at k - 2 and k - 1 (through the step-1
    match of k - 2 to k - 1) and matches the roots at k to the predictions; it is repeated with
    the new matches until nothing changes (each pass only uses the local match of the step
    before, so an error does not propagate). Extrapolation is what keeps two roots that cross
    within one step on their own tracks: by distance alone they would swap.
    """
    R = np.asarray(roots, dtype=complex)
    idx = _track(np.ascontiguousarray(np.moveaxis(R, -1, 0)), passes)
    return np.ascontiguousarray(np.moveaxis(idx, 0, -1))


# ------------------------------------------------------------------------------------------------
# Modes of a chunk
# ------------------------------------------------------------------------------------------------


ENTRY_BLOCK = 2048
"""Matrices per block when the state matrices are transposed to rows of entries (fits the cache)."""

EIGEN_BLOCK = 4096
"""Matrices per block of the eigenvector components in :func:`_eigen` (work arrays in the cache)."""


def _entries(A: np.ndarray) -> np.ndarray:
    """The entries of (N, 4, 4) matrices as 16 contiguous rows: ``E[4 i + j] = A[:, i, j]``."""
    n = A.shape[0]
    flat = A.reshape(n, 16)
    E = np.empty((16, n))
    for k in range(0, n, ENTRY_BLOCK):  # block by block: a plain transposed copy misses the cache
        E[:, k : k + ENTRY_BLOCK] = flat[k : k + ENTRY_BLOCK].T
    return E


def _phi_beta_components(E: np.ndarray, S: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """|phi| and |beta| of the eigenvector of each root, from the structure of A.

    With X = (phi, beta, p, r) rows 2 and 3 of (A - s I) v = 0 do not contain phi: with
    beta = det2 = (l_p - s)(n_r - s) - l_r n_p they give p = -((n_r - s) l_beta - l_r n_beta),
    r = -((l_p - s) n_beta - n_p l_beta), and row 1 gives phi (its coefficient g cos(theta)/V is
    never zero). Row 0 is then satisfied for an eigenvalue; its residual flags the degenerate
    points (returned mask) where the eigenvector has to come from numpy.linalg.eig.

    Parameters
    ----------
    E : ndarray, (16, N)
        Entries of the state matrices (:func:`_entries`).
    S : ndarray, complex, (K, N)
        The roots of each point, one row per root [1/s] (K = 4, or fewer: the rows wanted).

    Returns
    -------
    (|phi| (K, N), |beta| (K, N), bad (N,) bool)
    """

    def e(i, j):
        return E[4 * i + j]

    k, m = S.shape
    Q = np.empty((5, k, m), dtype=complex)
    phi, beta, p, r, res = Q  # res: the residual of row 0
    u = np.subtract(e(2, 2), S)  # l_p - s
    w = np.subtract(e(3, 3), S)  # n_r - s
    np.multiply(u, w, out=beta)
    beta -= e(2, 3) * e(3, 2)  # beta = det2
    # p = -(w l_beta - l_r n_beta) as l_r n_beta - w l_beta: the same value (rounding is
    # symmetric; only the sign of a zero could differ, and only magnitudes are used), r alike
    np.multiply(w, e(2, 1), out=p)
    np.subtract(e(2, 3) * e(3, 1), p, out=p)
    np.multiply(u, e(3, 1), out=r)
    np.subtract(e(3, 2) * e(2, 1), r, out=r)
    np.subtract(e(1, 1), S, out=u)
    np.multiply(u, beta, out=phi)
    phi += np.multiply(e(1, 2), p, out=w)
    phi += np.multiply(e(1, 3), r, out=w)
    phi *= -1.0 / e(1, 0)  # what complex division by a real does: times its reciprocal
    np.subtract(e(0, 0), S, out=u)
    np.multiply(u, phi, out=res)
    res += np.multiply(e(0, 1), beta, out=w)
    res += np.multiply(e(0, 2), p, out=w)
    res += np.multiply(e(0, 3), r, out=w)

    phi_abs, beta_abs = np.abs(Q[:2])
    parts = Q.view(float).reshape(5, k, m, 2)
    np.multiply(parts, parts, out=parts)  # (Q is not needed any more)
    sq = np.add(parts[..., 0], parts[..., 1])  # |z|^2 of phi, beta, p, r, res
    size2 = sq[0] + sq[1]  # |v|^2
    size2 += sq[2]
    size2 += sq[3]
    norm_a = np.maximum.reduce(np.abs(E), axis=0)
    structure = (e(2, 0) == 0) & (e(3, 0) == 0) & (e(1, 0) != 0)
    ok = (size2 > 0) & (sq[4] <= (VECTOR_RTOL * norm_a) ** 2 * size2)
    bad = ~structure | ~np.all(ok, axis=0)
    return phi_abs, beta_abs, bad


def _distinct_rows(S: np.ndarray) -> tuple[list[int], list[int]]:
    """Rows of roots (4, M) to compute, and for each root the computed row that gives it.

    Where row j is the conjugate of row j - 1 at every point (numpy.linalg.eigvals returns a
    complex pair as neighbours, in a fixed place along a smooth sweep), its components are
    those of row j - 1: every operation of :func:`_phi_beta_components` commutes with
    conjugation (rounding is symmetric), and only magnitudes are kept.
    """
    for j in (1, 2, 3):
        if np.array_equal(S[j], np.conj(S[j - 1])):
            rows = [i for i in range(4) if i != j]
            return rows, [rows.index(i if i != j else j - 1) for i in range(4)]
    return [0, 1, 2, 3], [0, 1, 2, 3]


def _eigen(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues, sideslip shares and |phi/beta| of (N, 4, 4) matrices (batched).

    One ``numpy.linalg.eigvals`` call; the eigenvector components go block by block
    (:data:`EIGEN_BLOCK` matrices, so that their work arrays stay in the cache). The results are
    column-major (N, 4) arrays (transposes of one row per root).
    """
    from .modal import eigen_batch, phi_beta_ratio, sideslip_share

    try:
        lam = np.linalg.eigvals(A)
    except np.linalg.LinAlgError:  # eigvals refuses non-finite matrices
        if not np.isfinite(A).all():
            eigen_batch(A)  # raises the modes module's AnalysisError
        raise
    n = A.shape[0]
    S = np.ascontiguousarray(np.asarray(lam, dtype=complex).T)  # (4, N)
    share = np.zeros((4, n))
    pb = np.full((4, n), np.inf)
    bad = np.empty(n, dtype=bool)
    for k in range(0, n, EIGEN_BLOCK):
        blk = slice(k, k + EIGEN_BLOCK)
        rows = _distinct_rows(S[:, blk])
        phi, beta, bad[blk] = _phi_beta_components(_entries(A[blk]), S[rows[0], blk])
        phi, beta = phi[rows[1]], beta[rows[1]]
        total = phi + beta
        np.divide(beta, total, out=share[:, blk], where=total > 0)
        np.divide(phi, beta, out=pb[:, blk], where=beta > 0)
    lam, share, pb = S.T, share.T, pb.T
    if bad.any():
        lam_b, vec_b = eigen_batch(A[bad])
        lam[bad] = lam_b
        share[bad] = sideslip_share(vec_b)
        pb[bad] = phi_beta_ratio(vec_b)
    return lam, share, pb


@dataclass(frozen=True)
class SweepChunk:
    """The results at a run of consecutive points of a sweep (arrays over its M points).

    Attributes
    ----------
    start : int
        Flat index of the first point (C order over the grid).
    index : tuple of ndarray
        Grid index of each point along each swept axis, (M,) each.
    parameters : dict
        Axis key -> (M,) values (SI for condition parameters, as typed for fields).
    batch : flightmech.modal.ModeBatch
        The modes of the points, with the slots in the tracked order: ``batch.mode(key)`` gives
        the figures of one mode as (M,) arrays (NaN where absent), ``batch.kind`` the pattern.
        Its ``polynomial``, ``numeric_coefficients``, ``polynomial_error``, ``eigenvectors`` and
        approximations are not computed (None): they are ``fm modes``' business.
    handling : flightmech.modal.HandlingBatch or None
        MIL-F-8785C Levels when the aircraft has a class and a category.
    renamed : ndarray, bool, (M,)
        Points where the classifier regrouped the roots, so its names were taken instead of the
        tracked ones.
    alpha, q_e : ndarray (M,)
        Trimmed angle of attack [rad] and pitch rate [rad/s].
    """

    start: int
    index: tuple[np.ndarray, ...]
    parameters: dict
    batch: object
    handling: object
    renamed: np.ndarray
    alpha: np.ndarray
    q_e: np.ndarray

    @property
    def size(self) -> int:
        """Number of points."""
        return int(self.renamed.size)


# ------------------------------------------------------------------------------------------------
# The sweep
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Sweep:
    """A planned sweep: the aircraft (per field value), the base condition and the axes.

    Build with :func:`plan_sweep`; run with :meth:`run` (chunks) or :func:`sweep` (all at once).

    Attributes
    ----------
    fields : FieldTable
    condition : ConditionSpec
        The condition with the fixed options applied.
    axes : tuple of SweepAxis
        The swept parameters (count > 1), one or two; the grid is in C order over them.
    fixed : tuple of SweepAxis
        Parameters given a single value (already applied).
    aircraft_class, category : str or None
        MIL-F-8785C class and category for the Levels (both or neither).
    chunk : int
        Points per chunk.
    """

    fields: FieldTable
    condition: ConditionSpec
    axes: tuple[SweepAxis, ...]
    fixed: tuple[SweepAxis, ...] = ()
    aircraft_class: str | None = None
    category: str | None = None
    chunk: int = CHUNK
    notes: tuple[str, ...] = field(default=())

    @property
    def shape(self) -> tuple[int, ...]:
        """Grid shape (one entry per swept axis)."""
        return tuple(a.size for a in self.axes)

    @property
    def size(self) -> int:
        """Number of points."""
        return int(np.prod(self.shape)) if self.axes else 1

    @property
    def aircraft(self) -> Aircraft:
        """The aircraft at the first value of every field parameter."""
        return self.fields.base

    # -- evaluation ------------------------------------------------------------------------------
    def _field_axes(self) -> list[int]:
        return [i for i, a in enumerate(self.axes) if a.is_field]

    def derivatives(self, index: tuple[np.ndarray, ...]):
        """Derivatives (arrays over the points) at grid indices, one (M,) array per axis."""
        from .condition import trim
        from .lateral import lateral_derivatives

        field_idx = tuple(index[i] for i in self._field_axes())
        ac = self.fields.aircraft(field_idx) if field_idx else self.fields.base
        spec = self.condition
        m = int(np.size(index[0])) if index else 1
        varying_condition = {
            name: arr[field_idx]
            for (sec, name), arr in self.fields.varying.items()
            if sec == "condition"
        }
        if varying_condition:
            spec = replace(spec, **varying_condition)
        changes = {}
        for i, axis in enumerate(self.axes):
            if not axis.is_field:
                changes[axis.name] = axis.values[index[i]]
        if changes:
            spec = replace(spec, **changes)
        if any(sec == "lift" for sec, _ in self.fields.varying) and spec.alpha is None:
            # flightmech.condition.trim takes a scalar lift model: trim once per distinct lift
            # model (values of the field parameters), vectorised over the other points.
            spec = replace(spec, alpha=self._trim_by_group(ac, spec, m, trim))
        d, cond = lateral_derivatives(ac, spec)
        return d, cond

    def _trim_by_group(self, ac: Aircraft, spec: ConditionSpec, m: int, trim) -> np.ndarray:
        """Trimmed alpha [rad] when the lift model varies over the points."""
        from .condition import air_data

        def full(x) -> np.ndarray:
            return np.broadcast_to(np.asarray(x, dtype=float), (m,))

        density, speed, _a, _mach = air_data(spec)
        qbar = full(0.5 * np.asarray(density) * np.asarray(speed) ** 2)
        n = full(spec.load_factor)
        names = [f.name for f in fields(ac.lift) if _numeric_like(getattr(ac.lift, f.name))]
        cols = {k: full(getattr(ac.lift, k)) for k in names}
        cols.update(_m=full(ac.mass.m), _S=full(ac.geometry.S), _g=full(spec.g))
        keys = list(cols)
        _, first, inverse = np.unique(
            np.stack([cols[k] for k in keys], axis=1),
            axis=0,
            return_index=True,
            return_inverse=True,
        )
        inverse = inverse.ravel()
        alpha = np.empty(m)
        for group, j in enumerate(first):  # one trim per distinct lift model
            sel = inverse == group
            lift = replace(ac.lift, **{k: float(cols[k][j]) for k in names})
            tr = trim(
                lift,
                mass=float(cols["_m"][j]),
                area=float(cols["_S"][j]),
                dynamic_pressure=qbar[sel],
                load_factor=n[sel],
                g=float(cols["_g"][j]),
            )
            alpha[sel] = tr.alpha
        return alpha

    def describe_point(self, flat: int) -> str:
        """The parameter values of a point, for messages: ``n = 2.5, M = 0.6``."""
        if not self.axes:
            return "the single point"
        idx = np.unravel_index(flat, self.shape)
        parts = []
        for a, i in zip(self.axes, idx, strict=True):
            v = float(a.values[i])
            parts.append(f"{a.symbol} = {v:.6g}{(' ' + a.unit) if a.unit else ''}")
        return ", ".join(parts)

    def _derivatives_checked(self, index: tuple[np.ndarray, ...], flat: np.ndarray):
        """:meth:`derivatives`, with a TrimError that names the first point without trim."""
        try:
            return self.derivatives(index)
        except TrimError as exc:
            lo, hi = 0, int(np.size(flat))
            while hi - lo > 1:  # bisect the first failing point (log2(M) vectorised calls)
                mid = (lo + hi) // 2
                try:
                    self.derivatives(tuple(i[lo:mid] for i in index))
                    lo = mid
                except TrimError:
                    hi = mid
            point = self.describe_point(int(flat[lo]))
            raise TrimError(f"{exc} (sweep point {int(flat[lo]) + 1}: {point})") from None

    def modes(self, index: tuple[np.ndarray, ...], flat: np.ndarray | None = None):
        """Raw modes at grid indices: (derivatives, eigenvalues, shares, |phi/beta|)."""
        if flat is None:
            flat = np.ravel_multi_index(index, self.shape) if self.axes else np.zeros(1, int)
        d, cond = self._derivatives_checked(index, flat)
        A = np.asarray(d.state_matrix(), dtype=float).reshape(-1, 4, 4)
        lam, share, pb = _eigen(A)
        return d, cond, A, lam, share, pb

    # -- run ---------------------------------------------------------------------------------------
    def run(self, progress: Callable[[int, int], None] | None = None) -> Iterator[SweepChunk]:
        """Yield the results chunk by chunk, in C order over the grid.

        Parameters
        ----------
        progress : callable, optional
            Called as ``progress(done, total)`` after each chunk.
        """
        from .modal import STANDARD, classify_roots

        shape = self.shape if self.axes else (1,)
        rows, cols = (1, shape[0]) if len(shape) == 1 else shape
        total = rows * cols

        def grid_index(i: np.ndarray, j: np.ndarray) -> tuple[np.ndarray, ...]:
            if not self.axes:
                return (np.zeros(i.size, dtype=np.intp),)
            return (j,) if len(shape) == 1 else (i, j)

        def anchored(idx: np.ndarray, classes, points: np.ndarray) -> np.ndarray:
            """Relabel tracks (rows (4, L)) so that at the anchor (first point of the notes'
            pattern among ``points``, else the first) track s is the classifier's slot s."""
            standard = points[classes.kind[points] == STANDARD]
            a = int(standard[0]) if standard.size else int(points[0])
            perm = np.argsort(idx[:, a])[classes.slots[a]]
            return idx[perm]

        # Tracks are rows (4, lines, points): tracked[s, line, k] is the raw index at point k of
        # the root on track s (see _track).
        start_order = None
        if rows > 1:  # the first column, tracked along axis 0, gives each row its start
            i0 = np.arange(rows)
            j0 = np.zeros(rows, dtype=np.intp)
            *_, lam0, share0, _pb0 = self.modes(grid_index(i0, j0), i0 * cols)
            idx0 = _track(np.ascontiguousarray(lam0.T))
            start_order = anchored(idx0, classify_roots(lam0, share0), np.arange(rows))

        seg = cols if cols <= self.chunk else self.chunk
        rows_per = max(1, self.chunk // cols) if seg == cols else 1
        done = 0
        prefix: dict[int, np.ndarray] = {}  # row -> its last (<= 2) points in track order (4, p)
        for r0 in range(0, rows, rows_per):
            r1 = min(rows, r0 + rows_per)
            for c0 in range(0, cols, seg):
                c1 = min(cols, c0 + seg)
                ii, jj = np.meshgrid(np.arange(r0, r1), np.arange(c0, c1), indexing="ij")
                nr, nc = ii.shape
                flat = (ii * cols + jj).ravel()
                index = grid_index(ii.ravel(), jj.ravel())
                d, cond, A, lam, share, pb = self.modes(index, flat)
                classes = classify_roots(lam, share)
                X = np.ascontiguousarray(lam.T).reshape(4, nr, nc)  # the roots as rows
                if c0 == 0:
                    rel = _track(X)  # relative to the raw order at column 0 of each row
                    if start_order is None:  # a line: anchor in this first chunk
                        tracked = anchored(rel[:, 0], classes, np.arange(nc))[:, None]
                    else:
                        order = start_order[:, r0:r1, None]
                        tracked = np.take_along_axis(rel, np.broadcast_to(order, rel.shape), 0)
                else:  # continue each row from its last two points
                    pre = np.stack([prefix[r] for r in range(r0, r1)], axis=1)
                    tracked = _track(np.concatenate([pre, X], axis=2))[:, :, pre.shape[2] :]
                last = _take_rows(X[:, :, -2:], tracked[:, :, -2:])
                for k, r in enumerate(range(r0, r1)):
                    prefix[r] = last[:, k]
                yield self._assemble(
                    flat, index, cond, A, lam, share, pb, classes, tracked.reshape(4, -1)
                )
                done += flat.size
                if progress is not None:
                    progress(done, total)
            for r in range(r0, r1):
                prefix.pop(r, None)

    def _assemble(self, flat, index, cond, A, lam, share, pb, c, tracked) -> SweepChunk:
        """Reorder by the tracks, compute the figures and the Levels of a chunk.

        ``tracked`` (4, M): the raw index of each track's root at every point.
        """
        from .modal import (
            ModeBatch,
            RootClasses,
            handling_batch,
            mode_metrics,
        )

        slots = c.slots
        col = [np.ascontiguousarray(slots[:, s]) for s in range(4)]
        # Tracked order inside each group of the classifier, where the groups agree.
        agree = (np.minimum(tracked[0], tracked[1]) == np.minimum(col[0], col[1])) & (
            np.maximum(tracked[0], tracked[1]) == np.maximum(col[0], col[1])
        )
        named = c.has_spiral_roll | c.has_roll_spiral | c.dutch_roll_oscillatory | c.dutch_roll_real
        real01 = agree & c.has_spiral_roll
        real23 = agree & c.dutch_roll_real & ~c.critical_dutch_roll
        rows = np.empty((4, flat.size), dtype=slots.dtype)
        for s, use in ((0, real01), (1, real01), (2, real23), (3, real23)):
            rows[s] = np.where(use, tracked[s], col[s])
        final = rows.T
        renamed = named & ~agree
        # Where the tracks keep the classifier's order and its slots are a permutation, the
        # roots and shares are the classifier's; elsewhere they are reordered.
        seen = np.bitwise_or.reduce(np.left_shift(1, slots.T), axis=0)
        moved = (rows != slots.T).any(axis=0) | (seen != 0b1111)
        roots, share_f = c.roots, c.share
        if moved.any():
            k = np.flatnonzero(moved)
            perm = np.argsort(slots[k], axis=1)  # raw index -> classifier slot
            pos = np.take_along_axis(perm, final[k], axis=1)  # final slot -> classifier slot
            roots, share_f = roots.copy(), share_f.copy()
            roots[k] = np.take_along_axis(c.roots[k], pos, axis=1)
            share_f[k] = np.take_along_axis(share[k], final[k], axis=1)
        classes = RootClasses(
            roots=roots,
            slots=final,
            kind=c.kind,
            base_kind=c.base_kind,
            shapes_used=c.shapes_used,
            has_spiral_roll=c.has_spiral_roll,
            has_roll_spiral=c.has_roll_spiral,
            dutch_roll_oscillatory=c.dutch_roll_oscillatory,
            dutch_roll_real=c.dutch_roll_real,
            merged_roll_spiral=c.merged_roll_spiral,
            critical_dutch_roll=c.critical_dutch_roll,
            other_repeat=c.other_repeat,
            share=share_f,
            by_frequency=c.by_frequency,
        )
        metrics = mode_metrics(roots, _take_rows(pb.T, rows).T)
        batch = ModeBatch(
            shape=(flat.size,),
            state_matrix=A,
            polynomial=None,
            numeric_coefficients=None,
            polynomial_error=None,
            eigenvalues=lam,
            eigenvectors=None,
            classes=classes,
            metrics=metrics,
            uncoupled=None,
            primed=None,
        )
        handling = None
        if self.aircraft_class and self.category:
            handling = handling_batch(batch, self.aircraft_class, self.category)
        params = {}
        for k, axis in enumerate(self.axes):
            params[axis.key] = axis.values[index[k]]
        m = flat.size
        return SweepChunk(
            start=int(flat[0]),
            index=tuple(index) if self.axes else (),
            parameters=params,
            batch=batch,
            handling=handling,
            renamed=renamed,
            alpha=np.broadcast_to(np.asarray(cond.alpha, dtype=float), (m,)).copy(),
            q_e=np.broadcast_to(np.asarray(cond.pitch_rate, dtype=float), (m,)).copy(),
        )


def _numeric_like(v) -> bool:
    return v is not None and not isinstance(v, bool | str)


def plan_sweep(
    path: str,
    axes: Sequence[SweepAxis],
    condition: ConditionSpec | None = None,
    *,
    fixed_fields: dict[str, str] | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    chunk: int = CHUNK,
) -> Sweep:
    """Plan a sweep of an aircraft file.

    Parameters
    ----------
    path : str
        Aircraft file (bare names resolve to the bundled files).
    axes : sequence of SweepAxis
        Every parameter given; those with one value are fixed, the others (at most two) swept.
    condition : ConditionSpec, optional
        The base condition (the file's own by default) with the single-value options applied.
    fixed_fields : dict, optional
        Single-value field overrides (path -> text), besides the single-value field axes.
    aircraft_class, category : str, optional
        MIL-F-8785C class and category; the file's handling section by default.
    chunk : int
        Points per chunk.

    Returns
    -------
    Sweep

    Raises
    ------
    InputError
        More than two swept parameters, a parameter given twice, unknown field paths, too many
        points, or any problem of the file at a swept value.
    """
    names = [a.name for a in axes]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"parameter given twice: {', '.join(dup)}")
    if {"mach", "speed"} <= set(names):
        raise InputError(
            Problem("give Mach or speed, not both (expected one of --mach, --speed)", "--speed")
        )
    swept = tuple(a for a in axes if a.size > 1)
    single = tuple(a for a in axes if a.size == 1)
    if len(swept) > MAX_SWEPT:
        raise InputError(
            f"at most {MAX_SWEPT} parameters can be swept (a line or a grid), got {len(swept)}: "
            + ", ".join(a.symbol for a in swept)
        )
    size = int(np.prod([a.size for a in swept])) if swept else 1
    if size > MAX_POINTS:
        raise InputError(f"too many points (expected at most {MAX_POINTS}, got {size})")
    fixed = dict(fixed_fields or {})
    field_single = {a.name: a.texts[0] for a in single if a.is_field}
    all_field_names = [a.name for a in axes if a.is_field] + list(fixed)
    if all_field_names:
        check_field_paths(path, all_field_names)
    table = field_table(path, [a for a in swept if a.is_field], {**fixed, **field_single})
    ac = table.base
    spec = condition if condition is not None else ac.condition
    for a in single:
        if not a.is_field:
            spec = replace(spec, **{a.name: float(a.values[0])})
    cls = aircraft_class or ac.handling.aircraft_class
    cat = category or ac.handling.category
    if (cls is None) != (cat is None):
        cls = cat = None
    return Sweep(table, spec, swept, single, cls, cat, chunk)


@dataclass(frozen=True)
class SweepResult:
    """All chunks of a sweep joined (for sweeps that fit in memory)."""

    sweep: Sweep
    chunks: tuple[SweepChunk, ...]

    def mode(self, key: str) -> dict[str, np.ndarray]:
        """Figures of one mode over all points, (N,) arrays (NaN where absent)."""
        parts = [c.batch.mode(key) for c in self.chunks]
        return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}

    def parameter(self, key: str) -> np.ndarray:
        """Values of one parameter over all points."""
        return np.concatenate([c.parameters[key] for c in self.chunks])

    def concat(self, attr: str) -> np.ndarray:
        """A per-point array attribute of the chunks joined (``renamed``, ``alpha``, ``q_e``)."""
        return np.concatenate([getattr(c, attr) for c in self.chunks])

    @property
    def kind(self) -> np.ndarray:
        """Pattern name of each point."""
        return np.concatenate([c.batch.kind for c in self.chunks])

    def levels(self, key: str) -> np.ndarray | None:
        """A Level array of :class:`flightmech.modal.HandlingBatch` over all points, or None."""
        if self.chunks[0].handling is None:
            return None
        return np.concatenate([getattr(c.handling, key) for c in self.chunks])


def sweep(plan: Sweep, progress: Callable[[int, int], None] | None = None) -> SweepResult:
    """Run a planned sweep and keep every chunk."""
    return SweepResult(plan, tuple(plan.run(progress)))


# ------------------------------------------------------------------------------------------------
# Figure
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SweepPlotData:
    """What :func:`plot_sweep` draws (arrays over the points kept).

    Attributes
    ----------
    axes : tuple of SweepAxis
    parameters : dict
        Axis key -> (P,) values.
    roots : ndarray, complex, (P, 4)
        All roots [1/s].
    modes : dict
        Mode key -> {"eigenvalue", "zeta", "omega_n", "period", "time_to_half",
        "time_to_double", "present"} (P,) arrays.
    """

    axes: tuple
    parameters: dict
    roots: np.ndarray
    modes: dict


PLOT_LINES = 6
"""Most values of the second parameter of a grid drawn as lines in the panels."""


def plot_sweep(data: SweepPlotData, path: str, *, title: str = "") -> None:
    """Root locus coloured by the parameter and figures-versus-parameter panels.

    Left: every root in the complex plane [1/s], coloured by the first swept parameter. Right:
    the damping ratio, the time to half amplitude, the time to double amplitude and the period of
    each mode against that parameter (one line per mode; for a grid, one line per value of the
    second parameter, at most :data:`PLOT_LINES`). matplotlib is imported here only.

    Raises
    ------
    InputError
        matplotlib missing, or the file cannot be written.
    """
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise InputError(
            Problem("matplotlib is needed for --plot (pip install 'flightmech[plot]')", "--plot")
        ) from None
    ax0 = data.axes[0]
    x = np.asarray(data.parameters[ax0.key], dtype=float)
    xlabel = f"{ax0.symbol} [{ax0.unit}]" if ax0.unit else ax0.symbol
    fig = plt.figure(figsize=(13, 7.5), layout="constrained")
    grid = fig.add_gridspec(2, 3, width_ratios=(1.35, 1, 1))
    locus = fig.add_subplot(grid[:, 0])
    panels = [fig.add_subplot(grid[i, j]) for i in range(2) for j in (1, 2)]
    roots = data.roots
    xs = np.repeat(x, roots.shape[1])
    sc = locus.scatter(roots.real.ravel(), roots.imag.ravel(), c=xs, s=6, cmap="viridis")
    locus.axhline(0, color="0.6", lw=0.6)
    locus.axvline(0, color="0.6", lw=0.6)
    locus.set_xlabel("real part σ [1/s]")
    locus.set_ylabel("imaginary part ω [rad/s]")
    locus.set_title("root locus")
    locus.grid(True, alpha=0.3)
    fig.colorbar(sc, ax=locus, label=xlabel)
    for key, m in data.modes.items():  # mark the first point of each named mode
        ev = m["eigenvalue"][m["present"]]
        if ev.size:
            locus.annotate(
                MODE_LABELS.get(key, key),
                (ev[0].real, abs(ev[0].imag)),
                textcoords="offset points",
                xytext=(4, 6),
                fontsize=8,
            )
    if len(data.axes) > 1:
        ax1 = data.axes[1]
        y = np.asarray(data.parameters[ax1.key], dtype=float)
        levels = np.unique(y)
        pick = levels[np.unique(np.linspace(0, levels.size - 1, PLOT_LINES).round().astype(int))]
        groups = [
            (y == v, f"{ax1.symbol} = {v:.4g}{(' ' + ax1.unit) if ax1.unit else ''}") for v in pick
        ]
    else:
        groups = [(np.ones(x.size, dtype=bool), "")]
    spec = (
        ("zeta", "damping ratio ζ of the pairs [-]", False),
        ("time_to_half", "time to half amplitude [s]", True),
        ("time_to_double", "time to double amplitude [s]", True),
        ("period", "period [s]", False),
    )
    styles = ("-", "--", ":", "-.", (0, (5, 1)), (0, (1, 1)))
    colours = {
        "spiral": "tab:blue",
        "roll": "tab:orange",
        "roll_spiral": "tab:purple",
        "dutch_roll": "tab:green",
        "dutch_roll_slow": "tab:olive",
        "dutch_roll_fast": "tab:red",
    }
    for panel, (fig_key, label, log) in zip(panels, spec, strict=True):
        drawn = False
        for key, m in data.modes.items():
            vals = np.asarray(m[fig_key], dtype=float)
            if fig_key == "zeta":  # a real root's zeta (+-1) says nothing: pairs only
                vals = np.where(np.isfinite(np.asarray(m["period"], dtype=float)), vals, np.nan)
            for g, (sel, glabel) in enumerate(groups):
                ok = sel & m["present"] & np.isfinite(vals)
                if not ok.any():
                    continue
                order = np.argsort(x[ok], kind="stable")
                name = MODE_LABELS.get(key, key) + (f", {glabel}" if glabel else "")
                panel.plot(
                    x[ok][order],
                    vals[ok][order],
                    linestyle=styles[g % len(styles)],
                    color=colours.get(key, "0.3"),
                    label=name,
                    lw=1.4,
                )
                drawn = True
        panel.set_xlabel(xlabel)
        panel.set_ylabel(label)
        panel.grid(True, alpha=0.3)
        if log and drawn:
            panel.set_yscale("log")
        if drawn:
            panel.legend(fontsize=7)
        else:
            panel.text(
                0.5,
                0.5,
                "none in this sweep",
                ha="center",
                va="center",
                transform=panel.transAxes,
                color="0.4",
            )
    if title:
        fig.suptitle(title)
    try:
        fig.savefig(path, dpi=110)
    except OSError as exc:
        raise InputError(
            Problem(f"cannot write the figure ({exc.strerror})", "--plot", path)
        ) from None
    finally:
        plt.close(fig)
