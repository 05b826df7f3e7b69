"""The longitudinal axis of a sweep: short period, phugoid and their Levels over arrays of points.

:class:`flightmech.sweeps.SweepPlan` calls :func:`evaluate_chunk` for every chunk of a sweep of
an aircraft with a longitudinal section (its lateral points are untouched). At the points of the
chunk, with the condition the lateral analysis resolved (the same trim):

1. the dimensional derivatives and A of :mod:`flightmech.longitudinal` broadcast over the points
   (:func:`~flightmech.longitudinal.derivatives_from_model`, the aircraft fields as arrays);
2. one ``numpy.linalg.eigvals`` call;
3. the roots named by the rules of :func:`flightmech.longmodal.name_roots` (its module docstring)
   in batch form (:func:`name_batch`), so that a sweep point equals the single-point analysis
   (:func:`flightmech.longitudinal_modes`) there, roots and figures; the names are the point's
   own (no tracking: the longitudinal rules do not order two real roots of one group by anything
   the point cannot decide);
4. the figures of :func:`flightmech.modal.mode_metrics` (the one formula of every figure), the
   grading inputs of :func:`flightmech.longmodal.grading_inputs` in batch form
   (:func:`graded_values`: a divergent root other than the phugoid's is worse than Level 3) and
   the element-wise MIL-F-8785C functions of :mod:`flightmech.handling` (the one set of bounds);
5. the lift model's range (:func:`flightmech.liftrange.lift_range`) at each point.

Level codes as the lateral batch's: 0 not graded, 1-3 the Level, 4 worse than Level 3.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from . import registry
from .facts import Columns, unit_key
from .liftrange import LiftRange, lift_range
from .longmodal import KINDS, eigenvalues
from .modal import REAL_TOL, mode_metrics
from .registry import STABILITY_KEYS, Stability, figure_applies

MODE_KEYS = registry.mode_keys("longitudinal")
"""The named longitudinal modes, in registry order."""

UNNAMED_KEYS = (registry.unnamed_key(1), registry.unnamed_key(2))
"""The two real roots a ``third_oscillation`` point leaves unnamed (in order of |s|)."""

KEYS = MODE_KEYS + UNNAMED_KEYS
"""Every mode key of a longitudinal sweep point."""

LEVEL_KEYS = (*registry.requirement_keys("longitudinal"), "overall")
"""The longitudinal Level arrays (registry order, then the worst of them)."""

FIGURE_KEYS = tuple(f.key for f in registry.FIGURES)
_METRIC = {"t_half": "time_to_half", "t_double": "time_to_double"}

CLASSICAL, SP_REAL, PH_REAL, THIRD, ALL_REAL = range(len(KINDS))


@dataclass(frozen=True, eq=False)
class LongitudinalBatch:
    """The longitudinal modes at the M points of a chunk (or a whole sweep).

    Attributes
    ----------
    roots : ndarray, complex, (M, 4)
        The eigenvalues of A (:data:`flightmech.longitudinal.STATES`) [1/s].
    kind : ndarray, int, (M,)
        Pattern code, index into :data:`flightmech.longmodal.KINDS`.
    modes : dict
        Mode key (:data:`KEYS`) -> figures, (M,) arrays: ``present``, ``eigenvalue`` (the upper
        root of a pair), ``stability`` (-1/0/+1) and each registry figure (NaN where the mode is
        absent or the figure does not apply, as the None of a single-point Mode).
    levels : dict or None
        :data:`LEVEL_KEYS` -> (M,) Level codes; None without a class and category.
    CL_e, CD_e : ndarray (M,)
        Lift and drag coefficients of the trim.
    n_alpha : ndarray (M,)
        n/alpha = CL_alpha q S/(m g) [g per rad].
    cap : ndarray (M,)
        CAP = omega_sp^2/(n/alpha) [1/s^2], NaN without a gradable short period.
    lift : LiftRange
        The lift model's range at each point (``lift.beyond`` the flag).
    graded : dict
        The graded values (:func:`graded_values`: ``phugoid_zeta``, ``phugoid_t_double``,
        ``short_period_zeta``, ``short_period_omega_n``, ``divergent``), (M,) arrays.
    """

    roots: np.ndarray
    kind: np.ndarray
    modes: dict[str, dict[str, np.ndarray]]
    levels: dict[str, np.ndarray] | None
    CL_e: np.ndarray
    CD_e: np.ndarray
    n_alpha: np.ndarray
    cap: np.ndarray
    lift: LiftRange
    graded: dict[str, np.ndarray]

    @property
    def size(self) -> int:
        return int(self.kind.size)

    def mode(self, key: str) -> dict[str, np.ndarray]:
        """Figures of one mode (M,) arrays, NaN where absent, ``present`` the mask."""
        return self.modes[key]


# ------------------------------------------------------------------------------------------------
# Naming (longmodal.name_roots in batch form)
# ------------------------------------------------------------------------------------------------


def _sorted_by_abs(values: np.ndarray, take: np.ndarray, mag: np.ndarray) -> np.ndarray:
    """The ``take`` entries of each row in order of ``mag`` (stable), NaN-padded at the end."""
    order = np.argsort(np.where(take, mag, np.inf), axis=1, kind="stable")
    out = np.where(take, values, np.nan + 0j)
    return np.take_along_axis(out, order, axis=1)


def name_batch(lam) -> tuple[np.ndarray, dict[str, tuple[np.ndarray, np.ndarray, bool]]]:
    """(kind codes (M,), key -> (root (M,), present (M,), pair)) of the roots (M, 4).

    The rules of :func:`flightmech.longmodal.name_roots`: a root is real when |Im| <= REAL_TOL
    max|s| of its row; reals and the upper roots of pairs are each ordered by |s|.
    """
    lam = np.asarray(lam, dtype=complex)
    scale = np.max(np.abs(lam), axis=1, keepdims=True)
    real = np.abs(lam.imag) <= REAL_TOL * np.maximum(scale, 1e-300)
    upper = ~real & (lam.imag > 0)
    R = _sorted_by_abs(lam.real + 0j, real, np.abs(lam.real))
    P = _sorted_by_abs(lam, upper, np.abs(lam))
    npairs = upper.sum(axis=1)
    one = npairs == 1
    p, r1, r2 = np.abs(P[:, 0]), np.abs(R[:, 0]), np.abs(R[:, 1])
    kind = np.full(lam.shape[0], ALL_REAL)
    kind[npairs == 2] = CLASSICAL
    kind[one & (p <= r1)] = SP_REAL
    kind[one & ~(p <= r1) & (p >= r2)] = PH_REAL
    kind[one & ~(p <= r1) & ~(p >= r2)] = THIRD
    k = {c: kind == c for c in range(len(KINDS))}
    named: dict[str, tuple[np.ndarray, np.ndarray, bool]] = {}

    def put(key, root, mask, pair):
        named[key] = (np.where(mask, root, np.nan + 0j), mask, pair)

    put("short_period", np.where(k[CLASSICAL], P[:, 1], P[:, 0]), k[CLASSICAL] | k[PH_REAL], True)
    put("phugoid", P[:, 0], k[CLASSICAL] | k[SP_REAL], True)
    put(
        "short_period_fast",
        np.where(k[ALL_REAL], R[:, 3], R[:, 1]),
        k[SP_REAL] | k[ALL_REAL],
        False,
    )
    put(
        "short_period_slow",
        np.where(k[ALL_REAL], R[:, 2], R[:, 0]),
        k[SP_REAL] | k[ALL_REAL],
        False,
    )
    put("phugoid_fast", R[:, 1], k[PH_REAL] | k[ALL_REAL], False)
    put("phugoid_slow", R[:, 0], k[PH_REAL] | k[ALL_REAL], False)
    put("third_oscillation", P[:, 0], k[THIRD], True)
    put(UNNAMED_KEYS[0], R[:, 0], k[THIRD], False)
    put(UNNAMED_KEYS[1], R[:, 1], k[THIRD], False)
    return kind, {key: named[key] for key in KEYS}


def _figures(z: np.ndarray, present: np.ndarray, pair: bool, scale: np.ndarray) -> dict:
    """The figures of one mode as :func:`flightmech.longmodal._mode` finds them, per point."""
    zz = np.where(present, z, scale[:, 0])  # any finite root where absent (masked below)
    row = np.stack([zz, np.conj(zz) if pair else zz, scale[:, 0], scale[:, 0]], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        m = mode_metrics(row)
    stability = m.stability[:, 0].astype(int)
    out: dict[str, np.ndarray] = {"present": present, "eigenvalue": z, "stability": stability}
    for key in FIGURE_KEYS:
        if key == "phi_beta":
            out[key] = np.full(z.shape, np.nan)  # a lateral figure: no longitudinal value
            continue
        v = np.asarray(getattr(m, _METRIC.get(key, key))[:, 0], dtype=float)
        ok = present & figure_applies(key, pair, stability)
        out[key] = np.where(ok, v, np.nan)
    out["_t_double"] = np.where(present, m.time_to_double[:, 0], np.nan)  # for the grading
    return out


# ------------------------------------------------------------------------------------------------
# Levels (longmodal.grading_inputs and handling's element-wise bounds)
# ------------------------------------------------------------------------------------------------


def _inf_where_nan(t2: np.ndarray) -> np.ndarray:
    """A time to double with inf where there is none (a decaying mode); inf stays inf."""
    return np.where(np.isnan(t2), np.inf, t2)


def _real_pair(a: dict, b: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """zeta, omega_n (NaN where s1 s2 <= 0) and the shorter time to double of two real roots."""
    s1, s2 = a["eigenvalue"].real, b["eigenvalue"].real
    prod = s1 * s2
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.where(prod > 0, np.sqrt(np.abs(prod)), np.nan)
        z = np.where(prod > 0, -(s1 + s2) / (2 * w), np.nan)
    t2 = np.fmin(_inf_where_nan(a["_t_double"]), _inf_where_nan(b["_t_double"]))
    return z, w, t2


def divergent(modes: dict) -> np.ndarray:
    """(M,) bool: a root other than the phugoid's diverges at the point (3.2.2.1): a real root of
    the short period, or a root of a third-oscillation pattern (:func:`flightmech.longmodal.
    grading_inputs`, batch form)."""
    keys = ("short_period_slow", "short_period_fast", "third_oscillation", *UNNAMED_KEYS)
    out = np.zeros(modes["phugoid"]["present"].shape, dtype=bool)
    for key in keys:
        m = modes[key]
        out |= m["present"] & (m["stability"] == int(Stability.UNSTABLE))
    return out


def graded_values(modes: dict) -> dict[str, np.ndarray]:
    """The values MIL-F-8785C grades at each point, :func:`flightmech.longmodal.grading_inputs`
    in batch form, (M,) arrays:

    * ``phugoid_zeta`` (NaN: none, or a split phugoid with s1 s2 <= 0), ``phugoid_t_double`` (inf
      when it decays, NaN without a phugoid), ``has_phugoid``;
    * ``short_period_zeta``, ``short_period_omega_n`` (an overdamped short period as a pair:
      omega_n = sqrt(s1 s2); NaN where there is none, s1 s2 <= 0 or a divergence),
      ``has_short_period`` (a short period, or a divergence, to grade);
    * ``divergent`` (:func:`divergent`).
    """
    ph, sp = modes["phugoid"], modes["short_period"]
    zs, _ws, t2s = _real_pair(modes["phugoid_slow"], modes["phugoid_fast"])
    zr, wr, _t2 = _real_pair(modes["short_period_slow"], modes["short_period_fast"])
    div = divergent(modes)
    nan = np.full(div.shape, np.nan)
    has_ph = ph["present"] | modes["phugoid_slow"]["present"]
    t2_ph = np.where(ph["present"], _inf_where_nan(ph["_t_double"]), t2s)
    return {
        "phugoid_zeta": np.where(ph["present"], ph["zeta"], zs),
        "phugoid_t_double": np.where(has_ph, t2_ph, nan),
        "has_phugoid": has_ph,
        "short_period_zeta": np.where(sp["present"], sp["zeta"], np.where(div, nan, zr)),
        "short_period_omega_n": np.where(sp["present"], sp["omega_n"], np.where(div, nan, wr)),
        "has_short_period": sp["present"] | modes["short_period_slow"]["present"] | div,
        "divergent": div,
    }


def grade(values: dict, n_alpha: np.ndarray, cls: str, cat: str) -> dict[str, np.ndarray]:
    """Level codes of :data:`LEVEL_KEYS` at each point (0 not graded, 4 worse than Level 3) of
    the :func:`graded_values`."""
    from .handling import (
        WORSE_THAN_LEVEL_3,
        phugoid_levels,
        short_period_damping_levels,
        short_period_frequency_levels,
    )

    has_ph = values["has_phugoid"]
    lev_ph = np.zeros(n_alpha.shape, dtype=int)
    if has_ph.any():
        lev_ph[has_ph] = phugoid_levels(
            values["phugoid_zeta"][has_ph], values["phugoid_t_double"][has_ph]
        )
    z_sp, w_sp = values["short_period_zeta"], values["short_period_omega_n"]
    has_sp = values["has_short_period"]
    ok = has_sp & np.isfinite(z_sp) & np.isfinite(w_sp) & (w_sp > 0) & (n_alpha > 0)
    lev_sp = np.where(has_sp, WORSE_THAN_LEVEL_3, 0)
    if ok.any():
        lev_sp[ok] = np.maximum(
            short_period_damping_levels(z_sp[ok], cat),
            short_period_frequency_levels(w_sp[ok], n_alpha[ok], cls, cat),
        )
    levels = {"phugoid": lev_ph, "short_period": lev_sp}
    levels["overall"] = np.maximum(lev_ph, lev_sp)
    return {k: levels[k] for k in LEVEL_KEYS}


# ------------------------------------------------------------------------------------------------
# A chunk
# ------------------------------------------------------------------------------------------------


def evaluate(aircraft, cond, m: int, aircraft_class=None, category=None) -> LongitudinalBatch:
    """The longitudinal modes of ``aircraft`` (array fields allowed) at the resolved condition
    ``cond`` (arrays over the m points), graded when both class and category are given."""
    from .longitudinal import derivatives_from_model, model_of, state_matrix

    model = model_of(aircraft)
    mass = aircraft.mass
    d = derivatives_from_model(
        model, aircraft.lift, m=mass.m, Iy=mass.Iy, S=aircraft.geometry.S, cond=cond
    )
    A = np.ascontiguousarray(np.broadcast_to(state_matrix(d), (m, 4, 4)))
    lam = eigenvalues(A)  # as longmodal's: a repeated root once per multiplicity, ...
    kind, named = name_batch(lam)
    scale = np.max(np.abs(lam), axis=1, keepdims=True)
    modes = {key: _figures(z, present, pair, scale) for key, (z, present, pair) in named.items()}

    def arr(x) -> np.ndarray:
        return np.broadcast_to(np.asarray(x, dtype=float), (m,)).copy()

    CL_e = arr(d.CL_e)
    n_alpha = arr(np.asarray(d.CL_alpha) * np.asarray(d.qbar) * d.S / (np.asarray(d.m) * d.g))
    values = graded_values(modes)
    levels = None
    if aircraft_class and category and aircraft.longitudinal is not None:
        levels = grade(values, n_alpha, aircraft_class, category)
    for fig in modes.values():
        del fig["_t_double"]
    return LongitudinalBatch(
        roots=lam,
        kind=kind,
        modes=modes,
        levels=levels,
        CL_e=CL_e,
        CD_e=arr(d.CD_e),
        n_alpha=n_alpha,
        cap=values["short_period_omega_n"] ** 2 / n_alpha,
        lift=lift_range(aircraft.lift, CL_e),
        graded={k: v for k, v in values.items() if not k.startswith("has_")},
    )


def evaluate_chunk(plan, index: tuple[np.ndarray, ...], cond, m: int) -> LongitudinalBatch:
    """The longitudinal batch of one chunk of a :class:`flightmech.sweeps.SweepPlan` of an aircraft
    with a longitudinal section: the aircraft at the chunk's field indices, the
    condition its lateral points were resolved at."""
    field_idx = tuple(index[i] for i, a in enumerate(plan.axes) if a.is_field)
    ac = plan.fields.aircraft(field_idx) if field_idx else plan.fields.base
    return evaluate(ac, cond, m, plan.aircraft_class, plan.category)


def join(batches) -> LongitudinalBatch:
    """The longitudinal batches of the chunks of one sweep, in order, as one."""

    def cat(get):
        return np.concatenate([get(b) for b in batches])

    first = batches[0]
    modes = {
        key: {f: cat(lambda b, key=key, f=f: b.modes[key][f]) for f in first.modes[key]}
        for key in first.modes
    }
    levels = None
    if first.levels is not None:
        levels = {k: cat(lambda b, k=k: b.levels[k]) for k in first.levels}
    lift = replace(
        first.lift,
        CL_e=cat(lambda b: b.lift.CL_e),
        alpha_linear=None
        if first.lift.alpha_linear is None
        else cat(lambda b: b.lift.alpha_linear),
        beyond=cat(lambda b: b.lift.beyond),
    )
    return LongitudinalBatch(
        roots=cat(lambda b: b.roots),
        kind=cat(lambda b: b.kind),
        modes=modes,
        levels=levels,
        CL_e=cat(lambda b: b.CL_e),
        CD_e=cat(lambda b: b.CD_e),
        n_alpha=cat(lambda b: b.n_alpha),
        cap=cat(lambda b: b.cap),
        lift=lift,
        graded={k: cat(lambda b, k=k: b.graded[k]) for k in first.graded},
    )


# ------------------------------------------------------------------------------------------------
# JSON records
# ------------------------------------------------------------------------------------------------


def figure_columns() -> tuple[tuple[str, str], ...]:
    """(registry key, unit-suffixed key) of the figures a longitudinal mode has (no |φ/β|)."""
    return tuple((f.key, unit_key(f.key, f.unit)) for f in registry.FIGURES if f.key != "phi_beta")


def point_columns(batch: LongitudinalBatch) -> Columns:
    """The per-point longitudinal facts as JSON columns (keys with unit suffixes)."""
    lift = batch.lift
    n = batch.size
    angle = lift.limit not in ("CL_max", "CL_ceiling")
    bound = np.broadcast_to(np.degrees(lift.bound) if angle else lift.bound, (n,))
    alpha_linear = np.full(n, np.nan) if lift.alpha_linear is None else lift.alpha_linear
    cols: dict[str, Any] = {
        "pattern": np.asarray(KINDS, dtype=object)[batch.kind],
        "CL_e": batch.CL_e,
        "CD_e": batch.CD_e,
        unit_key("alpha_linear", "deg"): np.degrees(alpha_linear),
        "lift_limit": np.full(n, lift.limit, dtype=object),
        unit_key("lift_bound", "deg" if angle else ""): bound,
        "lift_beyond": np.asarray(lift.beyond, dtype=bool),
        unit_key("n_alpha", "1/rad"): batch.n_alpha,
        unit_key("cap", "1/s^2"): batch.cap,
    }
    if batch.levels is not None:
        cols["level_overall"] = batch.levels["overall"]
    return Columns(n, cols)


def with_columns(columns: Columns, batch: LongitudinalBatch) -> Columns:
    """The JSON columns of a sweep's points with the longitudinal facts: the modes present added
    under ``modes`` (after the lateral ones), the point's facts under ``longitudinal``."""
    n = batch.size
    modes = dict(columns.members["modes"].members)
    for key in KEYS:
        m = batch.modes[key]
        if not m["present"].any():
            continue
        mc: dict[str, Any] = {"root": m["eigenvalue"]}
        for k, col in figure_columns():
            mc[col] = m[k]
        mc["stability"] = np.asarray(STABILITY_KEYS, dtype=object)[np.asarray(m["stability"]) + 1]
        info = registry.mode_info(key)
        if batch.levels is not None and info is not None and info.requirement is not None:
            mc["level"] = batch.levels[info.requirement]
        modes[key] = Columns(n, mc, np.asarray(m["present"], dtype=bool))
    members = {**columns.members, "modes": Columns(n, modes)}
    members["longitudinal"] = point_columns(batch)
    return Columns(n, members)
