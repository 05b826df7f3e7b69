"""The data of the MIL-F-8785C level charts: Level regions and bounds as facts, no drawing.

The boundaries are read from the grading itself (:func:`flightmech.handling.lateral_levels`
returns each requirement's bounds as applied), so the chart draws the numbers the grading uses:

* :func:`dutch_roll_regions`: the dutch-roll zeta_d - omega_nd plane (3.3.1.1, Table VI). Level L
  is the region omega_nd > omega_min(L) and zeta_d > max(zeta_min(L), zw_min(L; omega) / omega),
  the zeta_d*omega_nd floor a curve; with |phi/beta|_d given, zw_min is raised where
  omega^2 |phi/beta|_d > 20 (rad/s)^2, as the grading raises it; for Class III a zeta_d of 0.7
  meets the zeta_d*omega_nd floor (Table VI, footnote *).
* :func:`number_line`: the roll-mode time constant (3.3.1.2, Table VII), the spiral's time to
  double (3.3.1.3, Table VIII) and a coupled roll-spiral's zeta*omega_n (3.3.1.4) as bands of
  Levels along one axis.

The drawing is :mod:`flightmech_cli.level_plot`. Each panel is keyed by its requirement family
(a key of :data:`flightmech.registry.REQUIREMENTS`), so that another axis's chart (the
short-period omega_sp - n/alpha chart) is one more panel function beside these.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from flightmech import handling as hq

WORSE = hq.WORSE_THAN_LEVEL_3
LEVELS = (1, 2, 3)

CLASS_III_ZETA_CAP = hq.CLASS_III_ZETA_CAP
"""zeta_d that meets the zeta_d*omega_nd floor for Class III (Table VI, footnote *): the one
number of the tables that :func:`flightmech.handling.lateral_levels` does not return as a
bound."""

PHI_BETA_THRESHOLD = hq.PHI_BETA_THRESHOLD
"""omega_nd^2 |phi/beta|_d above which the zeta_d*omega_nd floor is raised [(rad/s)^2]
(3.3.1.1)."""


@dataclass(frozen=True)
class DutchRollRegion:
    """The region of one Level in the zeta_d - omega_nd plane.

    Attributes
    ----------
    level : int
    zeta_min : float
        Table VI minimum zeta_d [-].
    zeta_omega_min : float or None
        Table VI minimum zeta_d*omega_nd [rad/s], before any |phi/beta| raise (None: "-").
    omega_min : float
        Table VI minimum omega_nd [rad/s].
    omega : ndarray (K,)
        Frequencies of the boundary curve, from omega_min to the chart's right edge [rad/s].
    zeta_floor : ndarray (K,)
        The least zeta_d of the Level at each omega (exclusive: the Level needs more).
    zeta_omega_floor : ndarray (K,)
        The zeta_d*omega_nd minimum as applied at each omega [rad/s] (0 where there is none).
    polygon : ndarray (K + 2, 2)
        (omega, zeta) vertices of the region, closed along the top of the chart.
    """

    level: int
    zeta_min: float
    zeta_omega_min: float | None
    omega_min: float
    omega: np.ndarray
    zeta_floor: np.ndarray
    zeta_omega_floor: np.ndarray
    polygon: np.ndarray


@dataclass(frozen=True)
class DutchRollChart:
    """The dutch-roll chart's boundaries for a Class and Category.

    ``phi_beta`` is the |phi/beta|_d the floors were raised for (None: drawn without the raise);
    ``raised`` tells whether the raise moves any floor inside the chart; ``flight_phase`` is the
    Flight Phase of the grading (None: none given); ``notes`` are codes: ``phi_beta_raise``
    (floors raised), ``phi_beta_raise_not_drawn`` (a sweep whose points have their own raise),
    ``class_iii_zeta_cap``, ``class_iii_omega_exception``, and the codes of the grading's notes
    on Table VI's row for Flight Phases CO and GA (``co_ga_row`` applied,
    ``co_ga_row_needs_flight_phase``, ``flight_phase_not_in_category``).
    """

    aircraft_class: str
    category: str
    flight_phase: str | None
    phi_beta: float | None
    raised: bool
    omega_range: tuple[float, float]
    zeta_range: tuple[float, float]
    regions: tuple[DutchRollRegion, ...]
    notes: tuple[str, ...]


@dataclass(frozen=True)
class Band:
    """One Level's stretch of a number line: ``lower`` < value < ``upper`` (ends per the rule)."""

    level: int
    lower: float
    upper: float


@dataclass(frozen=True)
class NumberLine:
    """A requirement with one bound per Level as bands along its axis.

    ``kind`` is ``"max"`` (no greater than the bound) or ``"min"`` (greater than it); ``bands``
    run from low to high values and cover the axis; Level :data:`WORSE` is worse than Level 3.
    """

    key: str
    family: str
    symbol: str
    unit: str
    kind: str
    bounds: tuple[float | None, ...]
    bands: tuple[Band, ...]
    reference: str


def _grading(cls: str, cat: str, omega=1.0, phi_beta=0.0, flight_phase=None):
    """The grading at one (omega, |phi/beta|), benign dutch roll damping, roll and spiral."""
    return hq.lateral_levels(
        cls,
        cat,
        dutch_roll=(0.5, omega, phi_beta),
        roll_time_constant=1.0,
        spiral_time_to_double=math.inf,
        flight_phase=flight_phase,
    )


def _requirements(cls: str, cat: str, omega=1.0, phi_beta=0.0, flight_phase=None) -> dict:
    """The graded requirements by key (:func:`_grading`, and a benign roll-spiral pair)."""
    out = {r.key: r for r in _grading(cls, cat, omega, phi_beta, flight_phase).requirements}
    rs = hq.lateral_levels(cls, cat, roll_spiral=(0.5, 1.0))
    out.update({r.key: r for r in rs.requirements})
    return out


def _zeta_omega_floors(cls, cat, omega: np.ndarray, phi_beta: float, phase=None) -> np.ndarray:
    """(3, K): the zeta_d*omega_nd minima as the grading applies them at each omega [rad/s]."""
    out = np.zeros((3, omega.size))
    for k, w in enumerate(omega):
        b = _requirements(cls, cat, float(w), phi_beta, phase)["dutch_roll_zeta_omega_n"].bounds
        out[:, k] = [0.0 if x is None else x for x in b]
    return out


def dutch_roll_regions(
    aircraft_class: str,
    category: str,
    *,
    phi_beta: float | None = None,
    flight_phase: str | None = None,
    omega_range: tuple[float, float] = (0.0, 4.0),
    zeta_range: tuple[float, float] = (-0.1, 1.0),
    points: int = 241,
) -> DutchRollChart:
    """The Level 1/2/3 regions of the dutch-roll zeta_d - omega_nd plane (Table VI).

    Parameters
    ----------
    aircraft_class, category : str
    phi_beta : float, optional
        |phi/beta|_d to raise the zeta_d*omega_nd floor for (3.3.1.1); None: no raise.
    flight_phase : str, optional
        The Flight Phase of the grading (Table VI's row of Flight Phases CO and GA).
    omega_range, zeta_range : (float, float)
        The chart's extent [rad/s], [-].
    points : int
        Points of each boundary curve.
    """
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    grading = _grading(cls, cat, flight_phase=flight_phase)
    base = _requirements(cls, cat, flight_phase=flight_phase)
    z_min = base["dutch_roll_zeta"].bounds
    zw_min = base["dutch_roll_zeta_omega_n"].bounds
    w_min = base["dutch_roll_omega_n"].bounds
    top = zeta_range[1]
    regions = []
    raised = False
    for i, level in enumerate(LEVELS):
        w = np.linspace(max(w_min[i], omega_range[0]), omega_range[1], points)
        zw = _zeta_omega_floors(cls, cat, w, phi_beta or 0.0, flight_phase)[i]
        base_zw = zw_min[i] or 0.0
        raised = raised or bool(np.any(zw > base_zw))
        need = zw / w
        if cls == "III":
            need = np.minimum(need, CLASS_III_ZETA_CAP)
        floor = np.maximum(z_min[i], need)
        polygon = np.vstack([[w[0], top], np.column_stack([w, floor]), [w[-1], top]])
        regions.append(DutchRollRegion(level, z_min[i], zw_min[i], w_min[i], w, floor, zw, polygon))
    notes = ["phi_beta_raise"] if raised else []
    if cls == "III":
        notes += ["class_iii_zeta_cap", "class_iii_omega_exception"]
    notes += [c for c in base["dutch_roll_zeta"].notes if c == "co_ga_row"]
    notes += [c for c in grading.notes if c in ("co_ga_row_needs_flight_phase",
                                                "flight_phase_not_in_category")]  # fmt: skip
    return DutchRollChart(cls, cat, grading.flight_phase, phi_beta, raised, omega_range,
                          zeta_range, tuple(regions), tuple(notes))  # fmt: skip


def _bands(kind: str, bounds) -> tuple[Band, ...]:
    """Bands low to high: for "max", Level 1 below b1 ... worse above b3; "min" the reverse."""
    b = [math.inf if x is None else float(x) for x in bounds]
    if kind == "max":
        edges = [0.0, *b, math.inf]
        levels = [1, 2, 3, WORSE]
    else:
        edges = [-math.inf, b[2], b[1], b[0], math.inf]
        levels = [WORSE, 3, 2, 1]
    bands = [Band(lev, edges[k], edges[k + 1]) for k, lev in enumerate(levels)]
    return tuple(x for x in bands if x.upper > x.lower)


def number_line(aircraft_class: str, category: str, key: str) -> NumberLine:
    """The bands of one single-bound requirement: ``roll_time_constant``, ``spiral_t_double``
    or ``roll_spiral_zeta_omega_n`` (keys of :class:`flightmech.handling.Requirement`)."""
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    r = _requirements(cls, cat)[key]
    return NumberLine(r.key, r.family, r.symbol, r.unit, r.kind, r.bounds, _bands(r.kind, r.bounds),
                      r.reference)  # fmt: skip


@dataclass(frozen=True)
class ChartPoints:
    """The graded values of one condition or of a sweep's points, arrays (P,), NaN where absent.

    ``*_level`` are Level codes (1-3, :data:`WORSE`, 0 not graded). ``order`` tells whether the
    points form a track (a one-parameter sweep, in order).
    """

    zeta: np.ndarray
    omega_n: np.ndarray
    phi_beta: np.ndarray
    dutch_roll_level: np.ndarray
    roll_time_constant: np.ndarray
    roll_level: np.ndarray
    spiral_time_to_double: np.ndarray
    spiral_level: np.ndarray
    roll_spiral_zeta_omega_n: np.ndarray
    roll_spiral_level: np.ndarray
    track: bool = False

    def raised(self) -> bool:
        """Whether the |phi/beta| raise applies at any point (omega^2 |phi/beta| > 20)."""
        x = self.omega_n**2 * self.phi_beta
        return bool(np.any(np.isfinite(x) & (x > PHI_BETA_THRESHOLD)))


def _code(level) -> int:
    return 0 if level is None else int(level)


def points_of_modes(res) -> ChartPoints:
    """The graded values of a :class:`flightmech.modal.ModeAnalysis` (one point)."""
    req = {r.key: r for r in (res.handling.requirements if res.handling else ())}
    nan = float("nan")

    def value(key):
        r = req.get(key)
        return nan if r is None else float(r.value)

    w = value("dutch_roll_omega_n")
    zw = req.get("dutch_roll_zeta_omega_n")
    pb = nan if zw is None or zw.phi_beta_product is None else zw.phi_beta_product / (w * w)
    lv = res.levels
    return ChartPoints(
        *(np.array([x]) for x in (value("dutch_roll_zeta"), w, pb, _code(lv.dutch_roll))),
        *(np.array([x]) for x in (value("roll_time_constant"), _code(lv.roll))),
        *(np.array([x]) for x in (value("spiral_t_double"), _code(lv.spiral))),
        *(np.array([x]) for x in (value("roll_spiral_zeta_omega_n"), _code(lv.roll_spiral))),
    )


class TrackSampler:
    """A sweep's sampler (``add(chunk)``, ``data()``) that also keeps the graded values of the
    same points for the level chart (:meth:`points`)."""

    def __init__(self, sampler):
        self.sampler = sampler
        self.parts: list[dict] = []
        self.long_parts: list[list] = []  # (n/alpha, omega_sp, zeta_sp, Level), phugoid, divergent
        self.aircraft_class = self.category = self.flight_phase = None

    def add(self, chunk) -> None:
        self.sampler.add(chunk)
        h = chunk.handling
        if h is None:
            return
        self.aircraft_class, self.category = h.aircraft_class, h.category
        self.flight_phase = h.flight_phase
        pick = (chunk.start + np.arange(chunk.size)) % self.sampler.stride == 0
        rs_zw = h.roll_spiral_zeta * h.roll_spiral_omega_n
        fields = (h.dutch_roll_zeta, h.dutch_roll_omega_n, h.dutch_roll_phi_beta, h.dutch_roll,
                  h.roll_time_constant, h.roll, h.spiral_time_to_double, h.spiral, rs_zw,
                  h.roll_spiral)  # fmt: skip
        self.parts.append([np.asarray(f)[pick] for f in fields])
        lon = chunk.longitudinal
        if lon is not None and lon.levels is not None:
            g = lon.graded
            rows = (lon.n_alpha, g["short_period_omega_n"], g["short_period_zeta"],
                    lon.levels["short_period"])  # fmt: skip
            phugoid = (g["phugoid_zeta"], g["phugoid_t_double"], lon.levels["phugoid"])
            self.long_parts.append(
                [np.column_stack([np.asarray(f)[pick] for f in fs]) for fs in (rows, phugoid)]
                + [np.asarray(g["divergent"])[pick]]
            )

    def longitudinal_points(self, track: bool) -> LongitudinalPoints | None:
        """The graded longitudinal points (None: no longitudinal axis, or no class and
        category)."""
        if not self.long_parts:
            return None
        rows = np.concatenate([p[0] for p in self.long_parts])
        phugoid = np.concatenate([p[1] for p in self.long_parts])
        divergent = np.concatenate([p[2] for p in self.long_parts])
        return track_points(rows, self.aircraft_class, self.category, phugoid=phugoid,
                            divergent=divergent, track=track)  # fmt: skip

    def data(self):
        return self.sampler.data()

    def points(self, track: bool) -> ChartPoints | None:
        """The graded points (None: the sweep had no class and category)."""
        if not self.parts:
            return None
        cols = [np.concatenate([p[k] for p in self.parts]) for k in range(10)]
        return ChartPoints(*cols, track=track)


def cloud_points(data: dict) -> ChartPoints | None:
    """The graded points of a Monte Carlo cloud (``Cloud.data()`` of ``fm sweep --sample``:
    each sample's mode figures and Levels); None when the run was not graded. The samples carry
    no |phi/beta|: the points are graded with it (their Levels are the run's), the regions are
    drawn without it."""
    levels = data.get("levels")
    if not levels:
        return None
    modes = data["modes"]
    n = next(iter(levels.values())).size

    def figure(key: str, name: str) -> np.ndarray:
        m = modes.get(key)
        if m is None:
            return np.full(n, np.nan)
        return np.where(m["present"], np.asarray(m[name], dtype=float), np.nan)

    def level(key: str) -> np.ndarray:
        got = levels.get(key)
        return np.zeros(n, int) if got is None else np.asarray(got, dtype=int)

    none = np.full(n, np.nan)
    return ChartPoints(figure("dutch_roll", "zeta"), figure("dutch_roll", "omega_n"), none,
                       level("dutch_roll"), figure("roll", "time_constant"), level("roll"),
                       figure("spiral", "t_double"), level("spiral"), none,
                       level("roll_spiral"), track=False)  # fmt: skip


def chart_range(points: ChartPoints, chart_omega: float = 4.0) -> tuple[tuple, tuple]:
    """(omega_range, zeta_range) that hold the points and the Table VI corners."""
    w = points.omega_n[np.isfinite(points.omega_n)]
    z = points.zeta[np.isfinite(points.zeta)]
    w_hi = max(chart_omega, 1.15 * float(w.max())) if w.size else chart_omega
    z_lo = min(-0.1, 1.1 * float(z.min())) if z.size else -0.1
    z_hi = max(1.0, 1.1 * float(z.max())) if z.size else 1.0
    return (0.0, w_hi), (z_lo, z_hi)


# ------------------------------------------------------------------------------------------------
# Longitudinal: the short-period omega_sp - n/alpha chart (3.2.2.1.1, Figures 1-3), the
# short-period damping (3.2.2.1.2, Table IV) and the phugoid damping (3.2.1.2)
# ------------------------------------------------------------------------------------------------

UNCERTAIN_CELLS = hq.UNCERTAIN_CELLS
"""The cells of the longitudinal tables the public transcriptions disagree on;
``short_period_frequency_level_3`` applies to every Category, the others are flagged by the
graded requirements' ``uncertain_bound`` note (as the graph-read n/alpha floors by their
``graph_read_bound`` note)."""

SHORT_PERIOD_KEYS = (
    "short_period_cap_min",
    "short_period_cap_max",
    "short_period_omega_n",
    "short_period_n_alpha",
)
"""The requirements of the omega_sp - n/alpha chart (keys of :class:`~flightmech.handling.
Requirement`)."""
DAMPING_KEYS = ("short_period_zeta_min", "short_period_zeta_max")


def _long_requirements(cls: str, cat: str) -> dict:
    """The graded longitudinal requirements by key, at a benign point (the bounds as applied)."""
    res = hq.longitudinal_levels(cls, cat, phugoid=(0.1, math.inf), short_period=(0.5, 2.0, 10.0))
    return {r.key: r for r in res.requirements}


@dataclass(frozen=True)
class ShortPeriodRegion:
    """The region of one Level in the omega_sp - n/alpha plane (boundaries inclusive).

    Attributes
    ----------
    level : int
    cap_min : float
        Minimum CAP = omega_sp^2/(n/alpha) [(rad/s)^2 per g/rad].
    cap_max : float or None
        Maximum CAP (None: no maximum, the region runs to the top of the chart).
    omega_min : float or None
        The omega_sp floor [rad/s] (None: none).
    n_alpha_min : float or None
        The n/alpha floor [g/rad], the region's left edge (None: none; Figure 3).
    n_alpha : ndarray (K,)
        Abscissae of the region's boundary, log-spaced with the corners [g/rad].
    omega_lower, omega_upper : ndarray (K,)
        Its lower boundary max(sqrt(cap_min n/alpha), omega_min) and upper sqrt(cap_max n/alpha)
        (the chart's top without a maximum) [rad/s].
    polygon : ndarray (2K, 2)
        (n/alpha, omega_sp) vertices: the lower boundary left to right, the upper back (empty
        when the region lies outside the chart).
    """

    level: int
    cap_min: float
    cap_max: float | None
    omega_min: float | None
    n_alpha_min: float | None
    n_alpha: np.ndarray
    omega_lower: np.ndarray
    omega_upper: np.ndarray
    polygon: np.ndarray


@dataclass(frozen=True)
class ShortPeriodChart:
    """The omega_sp - n/alpha chart's boundaries for a Class and Category.

    ``cap_lines`` are the distinct CAP bounds, low to high; ``floors`` the (Level, omega_sp)
    floors; ``n_alpha_floors`` the (Level, n/alpha) floors (Figure 3); ``notes`` are codes:
    ``uncertain_cap_min`` (the Category C Level 2 (and so Level 3) minimum CAP),
    ``uncertain_omega_floor`` (the Category C floors), ``uncertain_level_3`` (the Level 3
    frequency bound) (:data:`UNCERTAIN_CELLS`), ``graph_read_n_alpha`` (the n/alpha floors, read
    from the figure's graph: :data:`GRAPH_READ_CELLS`).
    """

    aircraft_class: str
    category: str
    n_alpha_range: tuple[float, float]
    omega_range: tuple[float, float]
    regions: tuple[ShortPeriodRegion, ...]
    cap_lines: tuple[float, ...]
    floors: tuple[tuple[int, float], ...]
    n_alpha_floors: tuple[tuple[int, float], ...]
    reference: str
    notes: tuple[str, ...]


def _region(level, lo, hi, wmin, namin, n_range, w_top, points) -> ShortPeriodRegion:
    left = max(n_range[0], namin or 0.0)
    corners = [(wmin or 0.0) ** 2 / c for c in (lo, hi) if c]
    x = np.geomspace(left, n_range[1], points) if left < n_range[1] else np.zeros(0)
    x = np.unique(np.concatenate([x, [c for c in corners if left < c < n_range[1]]]))
    lower = np.maximum(np.sqrt(lo * x), wmin or 0.0)
    upper = np.full(x.shape, float(w_top)) if hi is None else np.sqrt(hi * x)
    keep = upper >= lower * (1 - 1e-12)  # from the corner where the floor meets the CAP maximum
    x, lower, upper = x[keep], lower[keep], np.maximum(upper[keep], lower[keep])
    polygon = np.vstack([np.column_stack([x, lower]), np.column_stack([x, upper])[::-1]])
    return ShortPeriodRegion(level, lo, hi, wmin, namin, x, lower, upper, polygon)


def short_period_regions(
    aircraft_class: str,
    category: str,
    *,
    n_alpha_range: tuple[float, float] = (1.0, 100.0),
    omega_range: tuple[float, float] = (0.1, 40.0),
    points: int = 121,
) -> ShortPeriodChart:
    """The Level 1/2/3 regions of the short-period omega_sp - n/alpha plane (Figures 1-3).

    Level L is CAP_min(L) <= omega_sp^2/(n/alpha) <= CAP_max(L), omega_sp >= omega_min(L) and
    n/alpha >= n_alpha_min(L), the bounds as :func:`flightmech.handling.longitudinal_levels`
    applies them.

    Parameters
    ----------
    aircraft_class, category : str
    n_alpha_range, omega_range : (float, float)
        The chart's extent (log axes) [g/rad], [rad/s].
    points : int
        Log-spaced points of each boundary (the corners are added).
    """
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    req = _long_requirements(cls, cat)
    lo, hi = req["short_period_cap_min"], req["short_period_cap_max"]
    floor, n_floor = req.get("short_period_omega_n"), req.get("short_period_n_alpha")
    floors = floor.bounds if floor else (None, None, None)
    n_floors = n_floor.bounds if n_floor else (None, None, None)
    regions = tuple(
        _region(lev, lo.bounds[i], hi.bounds[i], floors[i], n_floors[i], n_alpha_range,
                omega_range[1], points)
        for i, lev in enumerate(LEVELS)
    )  # fmt: skip
    caps = sorted({c for c in (*lo.bounds, *hi.bounds) if c is not None})
    notes = []
    if "uncertain_bound" in lo.notes:
        notes.append("uncertain_cap_min")
    if floor and "uncertain_bound" in floor.notes:
        notes.append("uncertain_omega_floor")
    if "short_period_frequency_level_3" in UNCERTAIN_CELLS:
        notes.append("uncertain_level_3")
    if n_floor and "graph_read_bound" in n_floor.notes:
        notes.append("graph_read_n_alpha")

    def by_level(bounds):
        return tuple((lev, b) for lev, b in zip(LEVELS, bounds, strict=True) if b is not None)

    return ShortPeriodChart(cls, cat, n_alpha_range, omega_range, regions, tuple(caps),
                            by_level(floors), by_level(n_floors), lo.reference,
                            tuple(notes))  # fmt: skip


@dataclass(frozen=True)
class DampingLine:
    """A damping ratio's Level bands along its axis (bounds inclusive, as graded).

    ``minima``/``maxima`` are the bounds of Levels 1-3 (None: none); ``bands`` run from low to high
    values and cover the axis. For the phugoid, the band below zeta_p = 0 is Level 3 only when
    the time to double is at least ``t_double_min`` (worse otherwise): ``notes`` then holds
    ``phugoid_level_3_by_t_double``; ``uncertain_zeta_min`` flags the Category B Level 3 minimum.
    """

    key: str
    family: str
    symbol: str
    minima: tuple[float | None, ...]
    maxima: tuple[float | None, ...]
    bands: tuple[Band, ...]
    reference: str
    t_double_min: float | None = None
    notes: tuple[str, ...] = ()


def _two_sided_bands(minima, maxima, below: int) -> tuple[Band, ...]:
    """Bands low to high: the best Level L with minima[L] <= value <= maxima[L]; ``below`` under
    the lowest minimum."""
    edges = sorted({-math.inf, math.inf, *(b for b in (*minima, *maxima) if b is not None)})
    bands: list[Band] = []
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        mid = a + 1.0 if math.isinf(b) else (b - 1.0 if math.isinf(a) else 0.5 * (a + b))
        level = next(
            (lev for lev, lo, hi in zip(LEVELS, minima, maxima, strict=True)
             if (lo is None or mid >= lo) and (hi is None or mid <= hi)),
            below,
        )  # fmt: skip
        if bands and bands[-1].level == level:
            bands[-1] = Band(level, bands[-1].lower, b)
        else:
            bands.append(Band(level, a, b))
    return tuple(bands)


def short_period_damping_line(category: str, aircraft_class: str = "IV") -> DampingLine:
    """zeta_sp against Table IV (3.2.2.1.2); the Class does not enter."""
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    req = _long_requirements(cls, cat)
    lo, hi = req["short_period_zeta_min"], req["short_period_zeta_max"]
    notes = ("uncertain_zeta_min",) if "uncertain_bound" in lo.notes else ()
    bands = _two_sided_bands(lo.bounds, hi.bounds, WORSE)
    return DampingLine("short_period_zeta", lo.family, lo.symbol, lo.bounds, hi.bounds, bands,
                       lo.reference, None, notes)  # fmt: skip


def phugoid_line(aircraft_class: str = "IV", category: str = "A") -> DampingLine:
    """zeta_p against 3.2.1.2 (the same for every Class and Category): Level 1 zeta_p >= 0.04,
    Level 2 zeta_p >= 0, below that Level 3 when T2 >= 55 s."""
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    req = _long_requirements(cls, cat)
    z, t2 = req["phugoid_zeta"], req["phugoid_t_double"]
    t2_min = t2.bounds[2]
    bands = _two_sided_bands(z.bounds, (None, None, None), 3)
    return DampingLine("phugoid_zeta", z.family, z.symbol, z.bounds, (None, None, None), bands,
                       z.reference, t2_min, ("phugoid_level_3_by_t_double",))  # fmt: skip


@dataclass(frozen=True)
class LongitudinalPoints:
    """The graded longitudinal values of one condition or of a sweep's points, arrays (P,).

    NaN where absent (a divergent short period has no omega_sp and zeta_sp). ``*_level`` are Level
    codes (1-3, :data:`WORSE`, 0 not graded): ``frequency_level`` is the omega_sp - n/alpha chart's
    (CAP and floors), ``damping_level`` Table IV's, ``short_period_level`` the worse of the two.
    ``divergent`` (bool) flags the points where a root other than the phugoid's diverges (the
    core's fact: :attr:`flightmech.longmodal.GradingInputs.divergence`,
    :attr:`flightmech.longsweep.LongitudinalBatch.graded`): worse than Level 3, not drawn.
    """

    n_alpha: np.ndarray
    omega_sp: np.ndarray
    zeta_sp: np.ndarray
    frequency_level: np.ndarray
    damping_level: np.ndarray
    short_period_level: np.ndarray
    phugoid_zeta: np.ndarray
    phugoid_t_double: np.ndarray
    phugoid_level: np.ndarray
    divergent: np.ndarray
    track: bool = False


def _worst(reqs, keys) -> int:
    """The worst Level of these requirements (WORSE for a requirement worse than Level 3)."""
    got = [reqs[k] for k in keys if k in reqs]
    return max((WORSE if r.level is None else r.level for r in got), default=0)


def points_of_longitudinal(lon) -> LongitudinalPoints:
    """The graded values of a :class:`flightmech.longmodal.LongitudinalModes` (one point)."""
    from flightmech.longmodal import grading_inputs

    req = {r.key: r for r in (lon.handling.requirements if lon.handling else ())}
    graded = grading_inputs(lon.modes)
    ph, sp = graded.phugoid, graded.short_period
    nan = float("nan")
    z, w = (nan, nan) if sp is None else (nan if x is None else float(x) for x in sp)
    pz, pt = (nan, nan) if ph is None else (nan if x is None else float(x) for x in ph)
    drawn = sp is not None and sp[1] is not None  # a short period with an omega_sp
    freq = _worst(req, SHORT_PERIOD_KEYS) if drawn else _code(lon.levels.short_period)
    damp = _worst(req, DAMPING_KEYS) if drawn else _code(lon.levels.short_period)
    lv = lon.levels
    values = (lon.trim.n_alpha, w, z, freq, damp, _code(lv.short_period), pz, pt,
              _code(lv.phugoid), graded.divergence is not None)  # fmt: skip
    return LongitudinalPoints(*(np.array([x]) for x in values))


def track_points(
    rows, aircraft_class: str, category: str, *, phugoid=None, divergent=None, track: bool = True
) -> LongitudinalPoints:
    """The points of a sweep from rows (n/alpha [g/rad], omega_sp [rad/s], zeta_sp, Level).

    The chart's own Levels (CAP and floors; Table IV) are graded here by
    :func:`flightmech.handling.short_period_frequency_levels` and
    :func:`~flightmech.handling.short_period_damping_levels`; ``Level`` (the short period's, as
    the sweep graded it) is kept. Rows without omega_sp (NaN: no short period to grade) take the
    short period's Level. ``phugoid``: optional rows (zeta_p or NaN, T2 [s], Level);
    ``divergent``: optional flags (``LongitudinalBatch.graded["divergent"]``).
    """
    a = np.asarray(rows, dtype=float).reshape(-1, 4)
    na, w, z, level = a[:, 0], a[:, 1], a[:, 2], a[:, 3].astype(int)
    ok = np.isfinite(na) & np.isfinite(w) & np.isfinite(z) & (na > 0) & (w > 0)
    freq, damp = level.copy(), level.copy()
    if ok.any():
        freq[ok] = hq.short_period_frequency_levels(w[ok], na[ok], aircraft_class, category)
        damp[ok] = hq.short_period_damping_levels(z[ok], category)
    p = np.full((na.size, 3), np.nan) if phugoid is None else np.asarray(phugoid, float)
    p_level = np.zeros(na.size, int) if phugoid is None else p[:, 2].astype(int)
    div = np.zeros(na.size, bool) if divergent is None else np.asarray(divergent, bool)
    return LongitudinalPoints(na, w, z, freq, damp, level, p[:, 0], p[:, 1], p_level, div,
                              track=track)  # fmt: skip


def short_period_range(points: LongitudinalPoints) -> tuple[tuple, tuple]:
    """(n_alpha_range, omega_range) of the chart: 1-100 g/rad, 0.1-40 rad/s, wider for points."""
    na = points.n_alpha[np.isfinite(points.n_alpha) & (points.n_alpha > 0)]
    w = points.omega_sp[np.isfinite(points.omega_sp) & (points.omega_sp > 0)]
    n_lo = min(1.0, float(na.min()) / 1.5) if na.size else 1.0
    n_hi = max(100.0, float(na.max()) * 1.5) if na.size else 100.0
    w_lo = min(0.1, float(w.min()) / 1.5) if w.size else 0.1
    w_hi = max(40.0, float(w.max()) * 1.5) if w.size else 40.0
    return (n_lo, n_hi), (w_lo, w_hi)
