"""Lateral-directional modes: characteristic polynomial, named roots, mode figures, approximations.

The public function is :func:`modes` (``flightmech.modes``)::

    m = modes(aircraft, condition=None, *, aircraft_class=None, category=None)
    m.spiral.t_double, m.dutch_roll.zeta, m.levels.overall, m.to_dict()

It resolves the condition (``aircraft.condition`` when None), builds the derivatives and calls
:func:`analyse_modes`, which does for one flight condition:

* the characteristic polynomial det(sI - A) = s^4 + A1 s^3 + A2 s^2 + A3 s + A4 by the closed
  forms of note 001 §7 (:func:`closed_form_polynomial`, with the intermediate B_alpha, Q_pr,
  B_theta, A_beta, Q_pbeta, Q_rbeta, T_beta), checked against the coefficients from the
  eigenvalues of A (what ``numpy.poly(A)`` computes). A disagreement beyond :data:`POLY_RTOL`
  raises :class:`~flightmech.errors.AnalysisError`;
* the four roots, named robustly (:func:`name_roots`, rules below);
* for each mode (:class:`Mode`, its figures named by :data:`flightmech.registry.FIGURES`): root,
  real part, damped and natural frequency, damping ratio, time constant, time to half (or double)
  amplitude, period, cycles, |phi/beta| from the eigenvector (:func:`mode_metrics`);
* the approximations of note 001 §6 (pure roll, spiral, 2nd-order dutch roll, and the 3-state
  dutch-roll cubic) beside the full roots with the % error (:func:`approximations`). Two sets are
  computed: "uncoupled" (I_xz ignored, L_x/I_x and N_x/I_z, as the notes' §6 does) and "primed"
  (the I_xz-coupled derivatives of the state matrix);
* the spiral criterion Q_rbeta < 0 of the approximation beside the exact sign of A4, with a
  reason code where they disagree (:class:`SpiralCriterion`);
* each mode's :class:`~flightmech.registry.Stability` and the MIL-F-8785C Levels
  (:class:`Levels`, through :mod:`flightmech.handling`).

The results are facts (numbers, enumerations, codes, keys): the command line words them
(``flightmech_cli.modes_render``).

Batched API (for sweeps)
------------------------
Every step is vectorised over N points. There is no Python loop per point: loops run over the 4
roots or the fixed patterns only. A sweep point therefore equals the single-point result by
construction, because :func:`analyse_modes` is :func:`analyse_modes_batch` at N = 1.

* ``analyse_modes_batch(derivs) -> ModeBatch``. ``derivs`` is a
  :class:`~flightmech.lateral.LateralDerivatives` whose fields are scalars or arrays of one
  common shape S (as :func:`~flightmech.lateral.lateral_derivatives` returns for array
  conditions). The points are flattened to N = prod(S). ``ModeBatch`` holds, each with N rows:
  ``state_matrix`` (N, 4, 4); ``polynomial`` (:class:`PolynomialTerms`, fields (N,));
  ``numeric_coefficients`` (N, 5); ``polynomial_error`` (N, 4); ``classes``
  (:class:`RootClasses`: roots in slot order (N, 4), kind codes (N,), masks); ``metrics``
  (:class:`ModeMetrics`, fields (N, 4) in slot order); ``uncoupled`` and ``primed``
  (:class:`Approximations`, fields (N,)). ``ModeBatch.mode(name)`` gives the metrics of one named
  mode as (N,) arrays, NaN where the point has no such mode; the names are the lateral keys of
  :data:`flightmech.registry.MODES`.
  ``ModeBatch.pattern(i)`` gives the :class:`RootPattern` of point i.
* ``handling_batch(batch, aircraft_class, category) -> HandlingBatch``: Level arrays (N,) per
  requirement. 0 means not graded (no such mode); 1, 2, 3 are the Levels; 4 is worse than
  Level 3.
* Lower-level pieces: :func:`closed_form_polynomial` (broadcasts like the derivatives),
  :func:`eigen_batch` (batched ``numpy.linalg.eig`` of (N, 4, 4)), :func:`coefficients_from_roots`,
  :func:`sideslip_share`, :func:`classify_roots`, :func:`mode_metrics`, :func:`approximations`.

Conventions of the figures
--------------------------
* sigma = Re(s), omega_d = |Im(s)|, omega_n = |s|, zeta = -sigma/omega_n. A real root has
  zeta = +1 (decaying) or -1 (growing). zeta is NaN for a neutral real root (|sigma| <=
  NEUTRAL_TOL max|root|, zero to rounding).
* time constant tau = -1/sigma [s]: negative for a growing mode, inf for a neutral one.
* time to half amplitude ln 2/|sigma| for sigma < 0; time to double ln 2/sigma for sigma > 0. The
  other one is inf. A neutral root (``|sigma| <= NEUTRAL_TOL * max|root|``) has both inf: shown
  "neutral".
* period 2 pi/omega_d and cycles ln 2 omega_d/(2 pi |sigma|) (to half amplitude, or to double when
  growing) are NaN for a real root (not oscillatory); a neutral oscillation has inf cycles.
* |phi/beta| = |v_phi|/|v_beta| of the root's eigenvector (rad/rad); inf when v_beta = 0.

No operation here emits a numpy warning: divisions are guarded.

Root naming
-----------
:func:`name_roots` takes the four roots of det(sI - A) and, optionally, the state matrix A for
X = (phi, beta, p, r). It returns a :class:`RootPattern`. The rules:

1. **Real or complex.** A root is real when ``|Im| <= REAL_TOL * max|root|`` (``REAL_TOL`` =
   1e-6); its imaginary part is then set to zero. A pair that close to the real axis is a double
   real root broken up by rounding: its period would be a million times the fastest time scale.
   The roots given must be closed under conjugation (as the roots of a real polynomial are).
2. **Which roots form the dutch roll.** The dutch roll is the sideslip mode. With A, every root
   gets the *sideslip share* of its eigenvector, ``|beta| / (|phi| + |beta|)`` (both in rad). In
   the roll and spiral modes beta is small next to phi: the share is 0.001 to 0.05 in the bundled
   cases. In the dutch roll it is 0.06 to 0.46. The two roots of largest share are the dutch roll:
   a complex pair, or two real roots (an *overdamped* dutch roll). The other two roots are roll and
   spiral, or a coupled roll-spiral pair when they are complex.

   * 2 real roots + 1 pair: the notes' pattern ("standard") when the pair's share is at least
     that of both real roots. When it is below both, the pair is a roll-spiral oscillation and
     the real roots are an overdamped dutch roll ("roll_spiral_pair_overdamped_dutch_roll"). When
     it lies between them, no assignment is consistent: the modes are strongly coupled and none
     is named ("mixed"; ``RootPattern.share`` gives the shares). Without A, the notes' pattern
     is assumed (``shapes_used`` False).
   * 2 pairs ("roll_spiral_pair"): the pair of larger share is the dutch roll, the other the
     coupled roll-spiral (lateral phugoid). Without A, the pair of higher natural frequency is
     taken as the dutch roll (``by_frequency``: an assumption).
   * 4 real roots ("four_real"): the two of larger share are the overdamped dutch roll. Without A
     the roots cannot be told apart honestly. ``spiral`` and ``roll`` are then None.
3. **Roll and spiral.** Of the two real roots that are not the dutch roll, the spiral is the one
   nearest zero (``a``) and the roll the other (``b``). Two real roots are a two-time-scale pair
   (roll and spiral) whatever their signs, so an unstable roll or spiral keeps its name.
4. **Repeated roots** ("repeated"): two roots closer than ``REAL_TOL * max|root|``. The
   underlying pattern is named as above (:attr:`RootPattern.base_kind`), with two
   exceptions. Roll and spiral merged into a double root give ``roll_spiral = complex(s, 0)``
   (a critically damped roll-spiral pair), and ``spiral`` and ``roll`` are None. A critically
   damped dutch roll gives ``dutch_roll = complex(s, 0)``. These are the only cases where
   ``dutch_roll`` or ``roll_spiral`` has a zero imaginary part.
5. Anything else ("unclassified"; e.g. the roots are not closed under conjugation) is named
   nothing.

``RootPattern.roots`` holds the four roots in a fixed *slot* order. Slots 0-1 are the roll/spiral
group: (spiral, roll), or (roll-spiral upper, lower). Slots 2-3 are the dutch roll: (upper,
lower), or (slower, faster) real root. "four_real" without A is ordered by increasing |root|.

References
----------
note 001 §6 (approximations: pure roll §6.1, spiral §6.2, dutch roll §6.3); note 001 §7 (the
state equation, the closed-form A1..A4, and the three modes of the 4th-order equation: a large
negative real root for the roll, a real root near zero for the spiral, a complex pair for the
dutch roll); docs/model.md §3 (a robust tool must not assume the pattern; R7: Q_rbeta < 0 yet an
unstable spiral); MIL-F-8785C 3.3.1 (handling qualities, see :mod:`flightmech.handling`).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from . import registry
from .errors import AnalysisError, InputError, Problem
from .facts import Record, json_value, record, unit_key
from .registry import Stability
from .rounding import Bounded, cluster_roots, leaf, quartic_axis_pair, snap_axis, snap_origin

if TYPE_CHECKING:
    from .condition import FlightCondition
    from .handling import HandlingQualities
    from .lateral import LateralDerivatives
    from .liftrange import LiftRange
    from .longmodal import LongitudinalModes
    from .model import Aircraft, ConditionSpec

REAL_TOL = 1e-6
"""Relative tolerance (to the largest root modulus) for a real root and for a repeated root [-]."""

NEUTRAL_TOL = 1e-10
"""A root with ``|Re| <= NEUTRAL_TOL * max|root|`` is neutral (neither decays nor grows) [-]."""

KINDS = (
    "standard",
    "roll_spiral_pair",
    "four_real",
    "roll_spiral_pair_overdamped_dutch_roll",
    "mixed",
    "repeated",
    "unclassified",
)
"""Pattern names; the batch functions code them as indices into this tuple."""

(
    STANDARD,
    ROLL_SPIRAL_PAIR,
    FOUR_REAL,
    RS_OVERDAMPED,
    MIXED,
    REPEATED,
    UNCLASSIFIED,
) = range(len(KINDS))


@dataclass(frozen=True)
class RootPattern:
    """The four roots of the lateral-directional characteristic equation, named.

    Facts only: the command line words them (what was found, how it was named).

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`. "standard": 2 real roots + 1 complex pair, as in the notes.
        "roll_spiral_pair": two complex pairs, a coupled roll-spiral (lateral phugoid) and the
        dutch roll. "four_real": four real roots (an overdamped dutch roll).
        "roll_spiral_pair_overdamped_dutch_roll": a roll-spiral pair and two real dutch-roll roots.
        "mixed": 2 real roots + 1 pair whose mode shapes do not separate; nothing is named.
        "repeated": a repeated root. "unclassified": nothing could be named.
    spiral : complex or None
        a, the real root nearest zero of the roll/spiral group [1/s].
    roll : complex or None
        b, the other real root of that group (normally large and negative) [1/s].
    dutch_roll : complex or None
        u + i v with v > 0, the upper root of the dutch-roll pair [1/s]. v = 0 only for a
        critically damped (repeated) dutch roll. None when the dutch roll is overdamped.
    roll_spiral : complex or None
        Upper root of a coupled roll-spiral pair [1/s]. It has a zero imaginary part only when
        roll and spiral merge into a double root.
    roots : tuple of complex
        All four roots in slot order (see the module docstring) [1/s].
    base_kind : str
        The pattern before any repeated-root override (one of :data:`KINDS`).
    shapes_used : bool
        The names were decided from the eigenvectors (a state matrix was given).
    share : tuple of 4 float, or None
        Sideslip share ``|beta|/(|phi| + |beta|)`` of each slot's eigenvector; None without
        the state matrix.
    merged_roll_spiral, critical_dutch_roll : bool
        The repeated-root cases of rule 4 (roll and spiral merged into a double root; a
        critically damped dutch roll).
    other_repeat : bool
        Any other coincidence of two roots.
    by_frequency : bool
        Two pairs without eigenvectors: the dutch roll was taken as the higher-frequency pair.
    """

    kind: str
    spiral: complex | None
    roll: complex | None
    dutch_roll: complex | None
    roll_spiral: complex | None
    roots: tuple[complex, ...]
    base_kind: str = "unclassified"
    shapes_used: bool = False
    share: tuple[float, ...] | None = None
    merged_roll_spiral: bool = False
    critical_dutch_roll: bool = False
    other_repeat: bool = False
    by_frequency: bool = False

    def stabilities(self) -> tuple[tuple[complex, Stability], ...]:
        """Each root with Im >= 0 (a pair once, by its upper root) and its :class:`Stability`.

        A root is neutral when ``|Re| <= NEUTRAL_TOL * max|root|`` (zero to rounding).
        """
        scale = max((abs(z) for z in self.roots), default=0.0) or 1.0
        out = []
        for z in self.roots:
            if z.imag < 0:
                continue
            if z.real > NEUTRAL_TOL * scale:
                out.append((z, Stability.UNSTABLE))
            elif z.real < -NEUTRAL_TOL * scale:
                out.append((z, Stability.STABLE))
            else:
                out.append((z, Stability.NEUTRAL))
        return tuple(out)


@dataclass(frozen=True)
class RootClasses:
    """Vectorised result of :func:`classify_roots` for N points (arrays of shape (N,) or (N, 4)).

    Attributes
    ----------
    roots : ndarray, complex, (N, 4)
        The roots in slot order, near-real ones snapped to the real axis [1/s].
    slots : ndarray, int, (N, 4)
        ``roots[i] = snapped(input[i, slots[i]])``: where each slot's root came from.
    kind, base_kind : ndarray, int, (N,)
        Index into :data:`KINDS`. ``base_kind`` is the pattern before any repeated-root override.
    shapes_used : ndarray, bool, (N,)
        True where the names were decided from the eigenvectors (a state matrix was given).
    has_spiral_roll : ndarray, bool
        Slots 0 and 1 hold the spiral and the roll.
    has_roll_spiral : ndarray, bool
        Slots 0 and 1 hold a coupled roll-spiral pair, or a merged double root.
    dutch_roll_oscillatory : ndarray, bool
        Slots 2 and 3 hold the dutch-roll pair (upper, lower).
    dutch_roll_real : ndarray, bool
        Slots 2 and 3 hold two real dutch-roll roots (slower first). Also True for a critically
        damped one.
    merged_roll_spiral, critical_dutch_roll : ndarray, bool
        The repeated-root cases of rule 4.
    other_repeat : ndarray, bool
        Any other coincidence of two roots.
    share : ndarray, float, (N, 4)
        Sideslip share of each slot's eigenvector; NaN without a state matrix.
    by_frequency : ndarray, bool
        Two pairs without eigenvectors: the dutch roll was taken as the higher-frequency pair.
    """

    roots: np.ndarray
    slots: np.ndarray
    kind: np.ndarray
    base_kind: np.ndarray
    shapes_used: np.ndarray
    has_spiral_roll: np.ndarray
    has_roll_spiral: np.ndarray
    dutch_roll_oscillatory: np.ndarray
    dutch_roll_real: np.ndarray
    merged_roll_spiral: np.ndarray
    critical_dutch_roll: np.ndarray
    other_repeat: np.ndarray
    share: np.ndarray
    by_frequency: np.ndarray


def _take(a: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """``a[i, idx[i]]`` for (N, 4) ``a`` and (N,) ``idx``."""
    return a[np.arange(idx.size), idx]


def _sort2(lam: np.ndarray, i: np.ndarray, j: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices i, j reordered so that |lam[i]| <= |lam[j]| (slower first)."""
    swap = np.abs(_take(lam, i)) > np.abs(_take(lam, j))
    return np.where(swap, j, i), np.where(swap, i, j)


def sideslip_share(vectors: np.ndarray) -> np.ndarray:
    """Sideslip share ``|beta| / (|phi| + |beta|)`` of eigenvectors, X = (phi, beta, p, r).

    Parameters
    ----------
    vectors : ndarray, (N, 4, 4)
        Eigenvectors in columns, as returned by ``numpy.linalg.eig``.

    Returns
    -------
    ndarray, (N, 4)
        In [0, 1]; 0 where phi and beta are both zero.
    """
    phi = np.abs(vectors[:, 0, :])
    beta = np.abs(vectors[:, 1, :])
    total = phi + beta
    return np.divide(beta, total, out=np.zeros_like(total), where=total > 0)


def _partner(lam: np.ndarray, lower: np.ndarray, i: np.ndarray, taken=None) -> np.ndarray:
    """Index of the conjugate (a lower root) of the upper root at i, other than ``taken``."""
    free = lower if taken is None else lower & (np.arange(4) != taken[:, None])
    dist = np.where(free, np.abs(lam - np.conj(_take(lam, i))[:, None]), np.inf)
    return np.argmin(dist, axis=1)


def _two_real(lam, sh, shapes_used, isreal, upper, lower, absl):
    """2 real roots + 1 pair: standard, roll-spiral pair + overdamped dutch roll, or mixed."""
    real_order = np.argsort(np.where(isreal, absl, np.inf), axis=1, kind="stable")
    r0, r1 = real_order[:, 0], real_order[:, 1]  # by increasing |root|
    c_up = np.argmax(upper, axis=1)
    c_lo = _partner(lam, lower, c_up)
    pair_share, sh0, sh1 = _take(sh, c_up), _take(sh, r0), _take(sh, r1)
    pair_low = shapes_used & (pair_share < np.minimum(sh0, sh1))
    between = shapes_used & ~pair_low & (pair_share < np.maximum(sh0, sh1))
    slots = np.stack([r0, r1, c_up, c_lo], axis=1)
    slots[pair_low] = slots[pair_low][:, [2, 3, 0, 1]]  # the pair first
    return slots, np.select([pair_low, between], [RS_OVERDAMPED, MIXED], default=STANDARD)


def _two_pairs(lam, sh, shapes_used, upper, lower, absl):
    """2 pairs: the one of larger sideslip share (or, without shapes, |root|) is the dutch roll."""
    key = -(sh if shapes_used else absl)
    up_order = np.argsort(np.where(upper, key, np.inf), axis=1, kind="stable")
    u_dr, u_rs = up_order[:, 0], up_order[:, 1]
    l_dr = _partner(lam, lower, u_dr)
    l_rs = _partner(lam, lower, u_rs, l_dr)  # not l_dr again when the pairs coincide
    return np.stack([u_rs, l_rs, u_dr, l_dr], axis=1), ROLL_SPIRAL_PAIR


def _four_real(sh, shapes_used, snapped, absl):
    """4 real roots: the two of larger share are the overdamped dutch roll (slower first)."""
    if not shapes_used:
        return np.argsort(absl, axis=1, kind="stable"), FOUR_REAL
    sh_order = np.argsort(-sh, axis=1, kind="stable")
    d0, d1 = _sort2(snapped, sh_order[:, 0], sh_order[:, 1])
    s0, s1 = _sort2(snapped, sh_order[:, 2], sh_order[:, 3])
    return np.stack([s0, s1, d0, d1], axis=1), FOUR_REAL


def _slots_general(lam, sh, shapes_used, isreal, snapped, upper, lower, absl, nreal):
    """Slots and base pattern of each point (rules 2 and 3).

    All arguments are (N, 4) (``nreal`` (N,)); returns (slots (N, 4), base_kind (N,)). The
    points are grouped by their count of real roots and each group goes through its branch.
    """
    n = lam.shape[0]
    slots = np.empty((n, 4), dtype=np.intp)
    base_kind = np.full(n, UNCLASSIFIED)
    finite = np.isfinite(lam).all(axis=1)  # a NaN root: nothing is named
    todo = np.ones(n, dtype=bool)
    for count in (2, 0, 4):
        k = np.flatnonzero((nreal == count) & finite)
        if k.size == 0:
            continue
        pick = slice(None) if k.size == n else k  # the whole chunk in one group: no copies
        if count == 2:
            got = _two_real(
                lam[pick], sh[pick], shapes_used, isreal[pick], upper[pick], lower[pick],
                absl[pick],
            )  # fmt: skip
        elif count == 0:
            got = _two_pairs(lam[pick], sh[pick], shapes_used, upper[pick], lower[pick], absl[pick])
        else:
            got = _four_real(sh[pick], shapes_used, snapped[pick], absl[pick])
        slots[pick], base_kind[pick] = got
        todo[pick] = False
    rest = np.flatnonzero(todo)  # an odd count or a NaN root: sorted, not closed, not named
    slots[rest] = np.argsort(lam.real[rest], axis=1, kind="stable")
    return slots, base_kind


def classify_roots(roots, share=None) -> RootClasses:
    """Name the roots of N characteristic equations at once (array operations, no loop per point).

    Parameters
    ----------
    roots : array_like, complex, (N, 4)
        Roots of each point, in any order [1/s].
    share : array_like, float, (N, 4), optional
        Sideslip share of each root's eigenvector (:func:`sideslip_share`), same order as
        ``roots``. Without it the names follow the magnitudes only (module docstring, rule 2).

    Returns
    -------
    RootClasses

    References
    ----------
    note 001 §7 (naming of the roots); docs/model.md §3.
    """
    lam = np.asarray(roots, dtype=complex)
    if lam.ndim != 2 or lam.shape[1] != 4:
        raise ValueError(f"roots must have shape (N, 4), got {lam.shape}")
    # root-major memory (the four roots of the points are four rows): the reductions over the
    # roots of each point below then run along rows of N numbers
    lam = np.asfortranarray(lam)
    n = lam.shape[0]
    shapes_used = share is not None
    sh = np.zeros((n, 4)) if share is None else np.asfortranarray(share, dtype=float)
    absv = np.abs(lam)
    scale = np.max(absv, axis=1)
    tol = REAL_TOL * np.where(scale > 0, scale, 1.0)
    isreal = np.abs(lam.imag) <= tol[:, None]
    snapped = np.where(isreal, lam.real + 0.0, lam)  # (re + 0.0, +0.0) where real
    nreal = isreal.sum(axis=1)
    upper = ~isreal & (lam.imag > 0)
    lower = ~isreal & (lam.imag < 0)
    absl = np.abs(snapped)
    slots, base_kind = _slots_general(
        lam, sh, shapes_used, isreal, snapped, upper, lower, absl, nreal
    )
    ordered = np.take_along_axis(snapped, slots, axis=1)

    named = (base_kind != UNCLASSIFIED) & (base_kind != MIXED)
    group_real = named & ((base_kind == STANDARD) | ((base_kind == FOUR_REAL) & shapes_used))
    group_pair = named & ((base_kind == ROLL_SPIRAL_PAIR) | (base_kind == RS_OVERDAMPED))
    dr_osc = named & ((base_kind == STANDARD) | (base_kind == ROLL_SPIRAL_PAIR))
    dr_real = named & ((base_kind == RS_OVERDAMPED) | ((base_kind == FOUR_REAL) & shapes_used))

    def same(i: int, j: int) -> np.ndarray:
        """Slots i and j hold coincident roots (|difference| <= tol)."""
        return np.abs(ordered[:, i] - ordered[:, j]) <= tol

    eq01, eq23 = same(0, 1), same(2, 3)
    cross = same(0, 2) | same(0, 3) | same(1, 2) | same(1, 3)
    # For four_real without shapes the slots are just sorted reals: any equal pair is a repeat.
    repeated = (base_kind != UNCLASSIFIED) & (eq01 | eq23 | cross)
    merged = repeated & group_real & eq01
    critical = repeated & dr_real & eq23
    other = repeated & ~(merged | critical)
    kind = np.where(repeated & named, REPEATED, base_kind)
    return RootClasses(
        roots=ordered,
        slots=slots,
        kind=kind,
        base_kind=base_kind,
        shapes_used=np.full(n, shapes_used),
        has_spiral_roll=group_real & ~merged,
        has_roll_spiral=group_pair | merged,
        dutch_roll_oscillatory=dr_osc,
        dutch_roll_real=dr_real,
        merged_roll_spiral=merged,
        critical_dutch_roll=critical,
        other_repeat=other,
        share=np.take_along_axis(sh, slots, axis=1) if shapes_used else np.full(lam.shape, np.nan),
        by_frequency=np.full(n, not shapes_used) & (nreal == 0),
    )


def _pattern_at(c: RootClasses, i: int) -> RootPattern:
    """The :class:`RootPattern` of point i of a classification."""
    r = tuple(complex(z) for z in c.roots[i])
    spiral = roll = dutch = rs = None
    if c.has_spiral_roll[i]:
        spiral, roll = r[0], r[1]
    if c.has_roll_spiral[i]:
        rs = r[0] if c.merged_roll_spiral[i] else (r[0] if r[0].imag > 0 else r[1])
    if c.dutch_roll_oscillatory[i]:
        dutch = r[2] if r[2].imag > 0 else r[3]
    elif c.critical_dutch_roll[i]:
        dutch = complex(r[2].real, 0.0)
    shapes = bool(c.shapes_used[i])
    return RootPattern(
        kind=KINDS[int(c.kind[i])],
        spiral=spiral,
        roll=roll,
        dutch_roll=dutch,
        roll_spiral=rs,
        roots=r,
        base_kind=KINDS[int(c.base_kind[i])],
        shapes_used=shapes,
        share=tuple(float(x) for x in c.share[i]) if shapes else None,
        merged_roll_spiral=bool(c.merged_roll_spiral[i]),
        critical_dutch_roll=bool(c.critical_dutch_roll[i]),
        other_repeat=bool(c.other_repeat[i]),
        by_frequency=bool(c.by_frequency[i]),
    )


def _conjugate_closed(lam: np.ndarray) -> bool:
    scale = float(np.max(np.abs(lam))) or 1.0
    tol = REAL_TOL * scale
    unpaired = [z for z in lam if abs(z.imag) > tol and np.min(np.abs(lam - np.conj(z))) > 10 * tol]
    return not unpaired


def name_roots(roots, state_matrix=None) -> RootPattern:
    """Name the four roots of the lateral-directional characteristic equation.

    Parameters
    ----------
    roots : sequence of 4 complex
        The roots of det(sI - A) [1/s], in any order.
    state_matrix : array_like (4, 4), optional
        A for X = (phi, beta, p, r). With it the names are decided from the eigenvectors (sideslip
        share, module docstring rule 2). The roots must then be its eigenvalues.

    Returns
    -------
    RootPattern

    Raises
    ------
    InputError
        Not four finite roots, roots not closed under conjugation, or roots that are not the
        eigenvalues of ``state_matrix``.

    References
    ----------
    note 001 §7; docs/model.md §3.
    """
    lam = np.asarray(roots, dtype=complex).ravel()
    if lam.shape != (4,) or not np.all(np.isfinite(lam)):
        raise InputError(f"name_roots needs 4 finite roots (got {roots!r})")
    if not _conjugate_closed(lam):
        raise InputError(
            "the roots are not closed under complex conjugation, so they are not the roots of a "
            f"real characteristic polynomial (got {roots!r})"
        )
    share = None
    if state_matrix is not None:
        A = np.asarray(state_matrix, dtype=float)
        if A.shape != (4, 4) or not np.all(np.isfinite(A)):
            raise InputError("state_matrix must be a finite 4x4 array")
        ev, vec = np.linalg.eig(A)
        scale = max(float(np.max(np.abs(ev))), 1e-300)
        # Match each given root to the nearest eigenvalue (each eigenvalue used once).
        dist = np.abs(lam[:, None] - ev[None, :])
        match = np.full(4, -1)
        for k in np.argsort(dist.min(axis=1)):
            free = [j for j in range(4) if j not in match]
            j = free[int(np.argmin(dist[k, free]))]
            if dist[k, j] > 1e-6 * scale:
                raise InputError(
                    f"root {lam[k]:.6g} is not an eigenvalue of the state matrix (nearest "
                    f"{ev[j]:.6g})"
                )
            match[k] = j
        share = sideslip_share(vec[None, :, :])[:, match]
    return _pattern_at(classify_roots(lam[None, :], share), 0)


# ================================================================================================
# Characteristic polynomial (note 001 §7)
# ================================================================================================

POLY_RTOL = 1e-8
"""Largest accepted difference between the closed-form and the numeric coefficient A_k.

It is relative to ``max(e_k, 1e-6 rho^k)``. Here e_k is the k-th elementary symmetric function of
the root moduli (the size A_k would have without cancellation) and rho = max|root|. Rounding gives
about 1e-15 on the bundled cases.
"""


@dataclass(frozen=True)
class PolynomialTerms:
    """Closed-form coefficients of det(sI - A) and their intermediates (note 001 §7).

    Fields are floats for one point and arrays for a batch.

    Attributes
    ----------
    qe_tan_theta : q_e tan(theta_e) [1/s], the (1,1) element of A
    g_over_V : g / V_e [1/s]
    Yv_beta : Y_beta / V_e [1/s]
    B_alpha : l_beta s_alpha - n_beta c_alpha [1/s^2], with the sideslip row's p and -r entries
        s_alpha = sin(alpha_e) + Y_p/V_e and c_alpha = cos(alpha_e) - Y_r/V_e (the note's
        l_beta sin(alpha_e) - n_beta cos(alpha_e) when Y_p = Y_r = 0)
    Q_pr : l_p n_r - l_r n_p [1/s^2]
    B_theta : l_beta cos(theta_e) + n_beta sin(theta_e) [1/s^2]
    A_beta : Q_pbeta c_alpha + Q_rbeta s_alpha [1/s^3]
    Q_pbeta : l_p n_beta - l_beta n_p [1/s^3]
    Q_rbeta : l_r n_beta - l_beta n_r [1/s^3]
    T_beta : Q_rbeta cos(theta_e) - Q_pbeta sin(theta_e) [1/s^3]
    A1, A2, A3, A4 : coefficients [1/s, 1/s^2, 1/s^3, 1/s^4]
    Yv_p, Yv_r : Y_p / V_e, Y_r / V_e [-], the side force of p and r (0 in the notes' model)
    """

    qe_tan_theta: float
    g_over_V: float
    Yv_beta: float
    B_alpha: float
    Q_pr: float
    B_theta: float
    A_beta: float
    Q_pbeta: float
    Q_rbeta: float
    T_beta: float
    A1: float
    A2: float
    A3: float
    A4: float
    Yv_p: float = 0.0
    Yv_r: float = 0.0

    @property
    def coefficients(self) -> np.ndarray:
        """``(1, A1, A2, A3, A4)``, shape (..., 5)."""
        a1 = np.asarray(self.A1, dtype=float)
        return np.stack(
            [
                np.ones_like(a1),
                a1,
                *(np.asarray(x, dtype=float) for x in (self.A2, self.A3, self.A4)),
            ],
            axis=-1,
        )

    @property
    def A4_gravity(self):
        """The gravity part of A4, -(g/V_e) T_beta [1/s^4]."""
        return -self.g_over_V * self.T_beta

    @property
    def A4_pitch_rate(self):
        """The pitch-rate part of A4, q_e tan(theta_e) (A_beta + (Y_beta/V_e) Q_pr) [1/s^4]."""
        return self.qe_tan_theta * (self.A_beta + self.Yv_beta * self.Q_pr)


def _f(x):
    """Float for 0-d, array otherwise."""
    a = np.asarray(x, dtype=float)
    return float(a) if a.ndim == 0 else a


def polynomial_leaves(d) -> dict[str, np.ndarray]:
    """The numbers the closed-form A1..A4 are sums of products of (floats, broadcast shapes).

    ``ct``, ``st`` (cos, sin theta_e), ``s_al``, ``c_al`` (the sideslip row's sin(alpha_e) +
    Y_p/V and cos(alpha_e) - Y_r/V), ``qt`` (q_e tan(theta_e)) [1/s], ``gv`` (g/V) [1/s], ``yv``,
    ``yp``, ``yr`` (Y_beta/V [1/s], Y_p/V, Y_r/V [-]), ``lb``, ``lp``, ``lr``, ``nb``, ``np``,
    ``nr`` [1/s^2, 1/s] (:func:`polynomial_forms`).
    """
    th = np.asarray(d.theta, dtype=float)
    V = np.asarray(d.V, dtype=float)
    out = {
        "ct": np.cos(th),
        "st": np.sin(th),
        "s_al": d.sideslip_p,  # sin(alpha_e) + Y_p/V, the (beta, p) entry
        "c_al": d.sideslip_r,  # cos(alpha_e) - Y_r/V, minus the (beta, r) one
        "qt": np.asarray(d.q_e, dtype=float) * np.tan(th),  # q_e tan(theta_e)
        "gv": np.asarray(d.g, dtype=float) / V,  # g / V_e
        "yv": np.asarray(d.Y_beta, dtype=float) / V,  # Y_beta / V_e
        "yp": np.asarray(d.Y_p, dtype=float) / V,  # Y_p / V_e
        "yr": np.asarray(d.Y_r, dtype=float) / V,  # Y_r / V_e
        "lb": d.l_beta,
        "lp": d.l_p,
        "lr": d.l_r,
        "nb": d.n_beta,
        "np": d.n_p,
        "nr": d.n_r,
    }
    return {k: np.asarray(v, dtype=float) for k, v in out.items()}


def polynomial_forms(x) -> dict:
    """The closed forms of note 001 §7 for A1..A4 and their intermediates from the leaves ``x``
    (:func:`polynomial_leaves`), in any arithmetic with +, - and *: rounded values with their
    bounds (:class:`flightmech.rounding.Bounded`) or exact fractions (the tests).

    Returns the :class:`PolynomialTerms` fields by name (``Yv_p``, ``Yv_r`` are leaves).
    """
    lb, lp, lr, nb, np_, nr = (x[k] for k in ("lb", "lp", "lr", "nb", "np", "nr"))
    ct, st, s_al, c_al = x["ct"], x["st"], x["s_al"], x["c_al"]
    qt, gv, yv = x["qt"], x["gv"], x["yv"]
    B_alpha = lb * s_al - nb * c_al  # note 001 §7, B_alpha (sin, cos alpha_e -> s_al, c_al)
    Q_pr = lp * nr - lr * np_  # note 001 §7, Q_pr
    B_theta = lb * ct + nb * st  # note 001 §7, B_theta
    Q_pbeta = lp * nb - lb * np_  # note 001 §7, Q_pbeta
    Q_rbeta = lr * nb - lb * nr  # note 001 §7, Q_rbeta
    A_beta = Q_pbeta * c_al + Q_rbeta * s_al  # note 001 §7, A_beta (cos, sin -> c_al, s_al)
    T_beta = Q_rbeta * ct - Q_pbeta * st  # note 001 §7, T_beta
    A1 = -(yv + nr + lp) - qt  # note 001 §7, A1
    A2 = -B_alpha + Q_pr + yv * (lp + nr) + qt * (lp + nr + yv)  # note 001 §7, A2
    A3 = (
        -A_beta - yv * Q_pr - gv * B_theta + qt * (B_alpha - Q_pr - yv * (lp + nr))
    )  # note 001 §7, A3
    A4 = -gv * T_beta + qt * (A_beta + yv * Q_pr)  # note 001 §7, A4
    return {
        "qe_tan_theta": qt,
        "g_over_V": gv,
        "Yv_beta": yv,
        "B_alpha": B_alpha,
        "Q_pr": Q_pr,
        "B_theta": B_theta,
        "A_beta": A_beta,
        "Q_pbeta": Q_pbeta,
        "Q_rbeta": Q_rbeta,
        "T_beta": T_beta,
        "A1": A1,
        "A2": A2,
        "A3": A3,
        "A4": A4,
        "Yv_p": x["yp"],
        "Yv_r": x["yr"],
    }


def polynomial_bounds(d) -> dict[str, Bounded]:
    """:func:`polynomial_forms` of ``d`` with each value's sum of the magnitudes of its terms
    (before a value zero to rounding is made 0)."""
    return polynomial_forms({k: leaf(v) for k, v in polynomial_leaves(d).items()})


def closed_form_polynomial(d) -> PolynomialTerms:
    """Coefficients of the lateral-directional characteristic equation by note 001 §7.

    Parameters
    ----------
    d : LateralDerivatives
        Scalars or broadcastable arrays (V [m/s], alpha, theta [rad], q_e [rad/s], g [m/s^2],
        Y_beta [m/s^2], Y_p, Y_r [m/s per rad], primed l_x, n_x [1/s^2, 1/s]).

    Returns
    -------
    PolynomialTerms
        A value zero to rounding (below 64 eps times the sum of the magnitudes of its terms,
        :mod:`flightmech.rounding`) is exactly 0: A4 of a neutral spiral, Q_rbeta when
        l_r n_beta = l_beta n_r.

    Notes
    -----
    The side force of p and r enters A only through the p and r entries of the sideslip row,
    s_alpha = sin(alpha_e) + Y_p/V and -c_alpha = Y_r/V - cos(alpha_e); alpha_e appears nowhere
    else in A. The note's forms therefore hold with sin(alpha_e) -> s_alpha and
    cos(alpha_e) -> c_alpha in B_alpha and A_beta (derived by expanding det(sI - A); docs/model.md
    §3 gives the extra terms one by one). With Y_p = Y_r = 0 they are the note's forms, to the
    bit.

    References
    ----------
    note 001 §7, "Sendo os coeficientes das equações característica" (A0..A4 and B_alpha, Q_pr,
    B_theta, A_beta, Q_pbeta, Q_rbeta, T_beta), with the (1,1) element q_e tan(theta_e) without
    /V_e (docs/reference-cases.md, correction 10); extended to Y_p, Y_r != 0 (docs/model.md §3).
    docs/model.md §3 checks them against numpy.poly(A).
    """
    return _resolved_terms(polynomial_bounds(d))


def _resolved_terms(bounds: dict[str, Bounded]) -> PolynomialTerms:
    return PolynomialTerms(**{k: _f(v.resolved()) for k, v in bounds.items()})


def neutral_roots(roots, d) -> np.ndarray:
    """The eigenvalues (N, 4) of derivatives ``d`` (one point, or N points of one batch shape)
    with the roots the closed-form polynomial puts on the imaginary axis put there exactly: a
    root at the origin where A4 is zero to rounding, the real part of a pair +-i w where the
    quartic's Hurwitz determinant is (:mod:`flightmech.rounding`)."""
    b = polynomial_bounds(d)
    lam = np.asarray(roots, dtype=complex)
    n = lam.reshape(-1, 4).shape[0]

    def per_point(x) -> np.ndarray:  # a scalar or an array of the batch shape, as (N,)
        a = np.asarray(x, dtype=float)
        return np.broadcast_to(a.reshape(-1) if a.size == n else a.reshape(-1)[:1], (n,))

    coef = [b[k].resolved() for k in ("A1", "A2", "A3", "A4")]
    closed = np.stack([np.ones(n)] + [per_point(c) for c in coef], axis=-1)
    w2 = per_point(quartic_axis_pair(*(b[k] for k in ("A1", "A2", "A3", "A4"))))
    return snap_axis(snap_origin(lam.reshape(n, 4), closed), w2).reshape(lam.shape)


def coefficients_from_roots(roots) -> np.ndarray:
    """Monic polynomial coefficients from roots, batched: (N, 4) -> (N, 5), real part.

    The same product as ``numpy.poly``: for a state matrix, numpy.poly(A) is the polynomial of
    its eigenvalues.
    """
    lam = np.asarray(roots, dtype=complex)
    c = np.zeros(lam.shape[:-1] + (lam.shape[-1] + 1,), dtype=complex)
    c[..., 0] = 1.0
    for k in range(lam.shape[-1]):  # multiply by (s - lambda_k), one root at a time
        c[..., 1:] = c[..., 1:] - lam[..., k : k + 1] * c[..., :-1]
    return c.real


def eigen_batch(A) -> tuple[np.ndarray, np.ndarray]:
    """Batched eigen-decomposition of state matrices.

    Parameters
    ----------
    A : array_like, (N, 4, 4)
        State matrices for X = (phi, beta, p, r) [SI].

    Returns
    -------
    (eigenvalues (N, 4) complex [1/s], eigenvectors (N, 4, 4) complex, in columns)
        Eigenvalues closer than sqrt(eps) max|root| are one repeated root, listed once per
        multiplicity (:func:`flightmech.rounding.cluster_roots`); the eigenvectors are
        ``numpy.linalg.eig``'s.

    Raises
    ------
    AnalysisError
        When a matrix has a non-finite element.
    """
    A = np.asarray(A, dtype=float)
    bad = ~np.all(np.isfinite(A), axis=(-2, -1))
    if bad.any():
        where = np.flatnonzero(bad)
        raise AnalysisError(
            f"state matrix not finite at {where.size} point(s) (first index {int(where[0])}): "
            "check the derivatives and the flight condition"
        )
    lam, vec = np.linalg.eig(A)
    return cluster_roots(lam), vec.astype(complex)


# ================================================================================================
# Mode figures
# ================================================================================================

LN2 = float(np.log(2.0))


@dataclass(frozen=True)
class ModeMetrics:
    """Figures of every root, shape (N, 4) in slot order (see the module docstring).

    Attributes
    ----------
    eigenvalue : complex [1/s]
    sigma : real part [1/s]
    omega_d : damped frequency |Im| [rad/s]
    omega_n : natural frequency |s| [rad/s]
    zeta : damping ratio -sigma/omega_n [-] (NaN at s = 0)
    time_constant : -1/sigma [s] (inf when neutral)
    time_to_half : ln 2/(-sigma) [s] for a decaying root, else inf
    time_to_double : ln 2/sigma [s] for a growing root, else inf
    period : 2 pi/omega_d [s], NaN for a real root
    cycles : cycles to half (or double) amplitude [-], NaN for a real root, inf when neutral
    stability : int, -1 decaying, 0 neutral, +1 growing
    phi_beta : |phi/beta| of the eigenvector [-], NaN when no eigenvectors were given
    """

    eigenvalue: np.ndarray
    sigma: np.ndarray
    omega_d: np.ndarray
    omega_n: np.ndarray
    zeta: np.ndarray
    time_constant: np.ndarray
    time_to_half: np.ndarray
    time_to_double: np.ndarray
    period: np.ndarray
    cycles: np.ndarray
    stability: np.ndarray
    phi_beta: np.ndarray


def _div(a, b, where, fill):
    """a / b where ``where``, else ``fill``, with no warning."""
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    out = np.full_like(b, fill)  # in the memory order of b
    np.divide(a, b, out=out, where=where)
    return out


def mode_metrics(roots, phi_beta=None) -> ModeMetrics:
    """Figures of each root (vectorised).

    Parameters
    ----------
    roots : array_like, complex, (N, 4)
        [1/s]. A neutral root is judged against max|root| of its own row.
    phi_beta : array_like, (N, 4), optional
        |phi/beta| of each root's eigenvector.

    Returns
    -------
    ModeMetrics

    References
    ----------
    note 001 §7, Airbus application (T_1/2 = 0.693/|a|, T = 2 pi/omega); docs/model.md §3.
    """
    lam = np.asfortranarray(roots, dtype=complex)  # root-major memory, as in classify_roots
    sigma = lam.real
    omega_d = np.abs(lam.imag)
    omega_n = np.abs(lam)
    scale = np.max(omega_n, axis=-1, keepdims=True)
    ntol = NEUTRAL_TOL * np.where(scale > 0, scale, 1.0)
    decaying = sigma < -ntol
    growing = sigma > ntol
    neutral = ~decaying & ~growing
    osc = omega_d > 0
    # a neutral real root has no damping ratio: -sigma/|sigma| would be the sign of rounding
    zeta = _div(-sigma, omega_n, (omega_n > 0) & (osc | ~neutral), np.nan)
    tau = _div(-1.0, sigma, ~neutral, np.inf)
    t_half = _div(LN2, -sigma, decaying, np.inf)
    t_double = _div(LN2, sigma, growing, np.inf)
    period = _div(2 * np.pi, omega_d, osc, np.nan)
    cycles = _div(LN2 * omega_d, 2 * np.pi * np.abs(sigma), osc & ~neutral, np.nan)
    cycles = np.where(osc & neutral, np.inf, cycles)
    stability = np.where(decaying, -1, np.where(growing, 1, 0))
    pb = np.full(lam.shape, np.nan) if phi_beta is None else np.asarray(phi_beta, dtype=float)
    return ModeMetrics(
        eigenvalue=lam,
        sigma=sigma,
        omega_d=omega_d,
        omega_n=omega_n,
        zeta=zeta,
        time_constant=tau,
        time_to_half=t_half,
        time_to_double=t_double,
        period=period,
        cycles=cycles,
        stability=stability,
        phi_beta=pb,
    )


def phi_beta_ratio(vectors: np.ndarray) -> np.ndarray:
    """|phi/beta| of eigenvectors (N, 4, 4) -> (N, 4); inf where the beta component is zero."""
    phi = np.abs(vectors[:, 0, :])
    beta = np.abs(vectors[:, 1, :])
    return _div(phi, beta, beta > 0, np.inf)


# ================================================================================================
# Approximations of note 001 §6
# ================================================================================================

BASES = ("uncoupled", "primed")
"""Derivative sets for the approximations: I_xz ignored (note 001 §6) or the primed ones."""


@dataclass(frozen=True)
class Approximations:
    """The simplified-motion approximations of note 001 §6 (floats, or arrays for a batch).

    Attributes
    ----------
    basis : str
        "uncoupled": L_x/I_x and N_x/I_z, I_xz ignored, as note 001 §6 assumes (OX a principal
        axis); "primed": the I_xz-coupled l_x, n_x of the state matrix.
    l_beta, l_p, l_r, l_delta_a, n_beta, n_p, n_r : the derivatives used [1/s^2, 1/s]
    roll : pure-roll root s = l_p [1/s] (§6.1)
    roll_gain : -l_delta_a/l_p, steady roll rate per unit aileron step [(rad/s)/rad] (§6.1)
    Q_pr, Q_pbeta, Q_rbeta : [1/s^2, 1/s^3, 1/s^3] (§6.2)
    W_factor : 1 + (Y_beta/V)(Q_pr/Q_pbeta) [-]
    W : V + Y_beta Q_pr/Q_pbeta [m/s]
    spiral : a = -(g/W) Q_rbeta/Q_pbeta [1/s] (§6.2)
    omega_0 : sqrt(n_beta) [rad/s], NaN if n_beta <= 0 (§6.3)
    xi : -n_r/(2 omega_0) [-]
    dutch_roll : upper root of s^2 - n_r s + n_beta [1/s]; NaN when that quadratic has real roots
    dutch_roll_period : 2 pi/v [s]
    cubic_roll, cubic_dutch_roll : roots of the 3-state cubic
        (l_p - s)[s(n_r - s) - n_beta] + n_p(l_beta - s l_r) = 0 (§6.3, keeps n_p): the real root
        and the upper complex root [1/s]; NaN when the cubic has three real roots.
    """

    basis: str
    l_beta: float
    l_p: float
    l_r: float
    l_delta_a: float
    n_beta: float
    n_p: float
    n_r: float
    roll: float
    roll_gain: float
    Q_pr: float
    Q_pbeta: float
    Q_rbeta: float
    W_factor: float
    W: float
    spiral: float
    omega_0: float
    xi: float
    dutch_roll: complex
    dutch_roll_period: float
    cubic_roll: float
    cubic_dutch_roll: complex


def _c(x):
    a = np.asarray(x, dtype=complex)
    return complex(a) if a.ndim == 0 else a


def approximations(d, basis: str = "uncoupled") -> Approximations:
    """The approximations of note 001 §6 from a set of derivatives (broadcasts over arrays).

    Parameters
    ----------
    d : LateralDerivatives
    basis : {"uncoupled", "primed"}
        See :class:`Approximations`.

    Returns
    -------
    Approximations

    References
    ----------
    note 001 §6.1 (p = -(l_delta_a/l_p)(1 - e^{l_p t}) delta_a0), §6.2 (Q_pr, Q_pbeta, Q_rbeta,
    W = V + Y_beta Q_pr/Q_pbeta, a = -(g/W) Q_rbeta/Q_pbeta), §6.3 (the 3-state cubic, and without
    n_p: s = l_p and s^2 - n_r s + n_beta = 0, omega_0 = sqrt(n_beta), xi = -n_r/(2 sqrt(n_beta)));
    docs/model.md §3, R2-R4.
    """
    if basis == "uncoupled":
        lb, nb = d.uncoupled("beta")
        lp, np_ = d.uncoupled("p")
        lr, nr = d.uncoupled("r")
        lda, _ = d.uncoupled("delta_a")
    elif basis == "primed":
        lb, nb, lp, np_, lr, nr, lda = (
            d.l_beta,
            d.n_beta,
            d.l_p,
            d.n_p,
            d.l_r,
            d.n_r,
            d.l_delta_a,
        )
    else:
        raise InputError(f"basis must be one of {', '.join(BASES)} (got {basis!r})")
    lb, nb, lp, np_, lr, nr, lda = (
        np.asarray(x, dtype=float) for x in (lb, nb, lp, np_, lr, nr, lda)
    )
    V = np.asarray(d.V, dtype=float)
    Y = np.asarray(d.Y_beta, dtype=float)
    g = np.asarray(d.g, dtype=float)
    roll = lp  # note 001 §6.1: s = l_p
    roll_gain = _div(-lda, lp, lp != 0, np.nan)  # note 001 §6.1: -l_delta_a / l_p
    # note 001 §6.2: Q_pr = l_p n_r - l_r n_p, Q_pbeta = l_p n_beta - l_beta n_p,
    # Q_rbeta = l_r n_beta - l_beta n_r; zero to rounding is 0 (flightmech.rounding): the
    # Q_rbeta of a neutral spiral, and so its root a
    Q_pr, Q_pbeta, Q_rbeta = (
        np.asarray((leaf(a) * leaf(b) - leaf(c) * leaf(e)).resolved())
        for a, b, c, e in ((lp, nr, lr, np_), (lp, nb, lb, np_), (lr, nb, lb, nr))
    )
    ratio = _div(Q_pr, Q_pbeta, Q_pbeta != 0, np.nan)
    W = V + Y * ratio  # note 001 §6.2: W = V + Y_beta Q_pr / Q_pbeta
    W_factor = 1.0 + _div(Y, V, V != 0, np.nan) * ratio
    spiral = -_div(g, W, W != 0, np.nan) * _div(Q_rbeta, Q_pbeta, Q_pbeta != 0, np.nan) + 0.0
    omega_0 = np.sqrt(np.where(nb > 0, nb, np.nan))  # note 001 §6.3: omega_0 = sqrt(n_beta)
    xi = _div(-nr, 2 * omega_0, np.isfinite(omega_0), np.nan)  # xi = -n_r / (2 sqrt(n_beta))
    disc = nr * nr / 4 - nb  # roots of s^2 - n_r s + n_beta: n_r/2 +- sqrt(disc)
    v = np.sqrt(np.where(disc < 0, -disc, np.nan))
    dutch = nr / 2 + 1j * v
    dr_period = _div(2 * np.pi, v, np.isfinite(v), np.nan)
    # note 001 §6.3: s^3 - (l_p + n_r) s^2 + (Q_pr + n_beta) s - Q_pbeta = 0
    c1, c2, c3 = -(lp + nr), Q_pr + nb, -Q_pbeta
    c1, c2, c3 = np.broadcast_arrays(c1, c2, c3)
    shape = c1.shape
    comp = np.zeros((c1.size, 3, 3))
    comp[:, 0, 0], comp[:, 0, 1], comp[:, 0, 2] = -c1.ravel(), -c2.ravel(), -c3.ravel()
    comp[:, 1, 0] = comp[:, 2, 1] = 1.0
    finite = np.all(np.isfinite(comp), axis=(1, 2))
    comp[~finite] = 0.0
    r3 = np.linalg.eigvals(comp).astype(complex)
    sc = np.max(np.abs(r3), axis=1, keepdims=True)
    isreal = np.abs(r3.imag) <= REAL_TOL * np.where(sc > 0, sc, 1.0)
    one_real = (isreal.sum(axis=1) == 1) & finite
    k_real = np.argmax(isreal, axis=1)
    k_up = np.argmax(~isreal & (r3.imag > 0), axis=1)
    cubic_roll = np.where(one_real, _take(r3, k_real).real, np.nan).reshape(shape)
    cubic_dr = np.where(one_real, _take(r3, k_up), np.nan + 0j).reshape(shape)
    return Approximations(
        basis,
        *(_f(x) for x in (lb, lp, lr, lda, nb, np_, nr, roll, roll_gain, Q_pr, Q_pbeta, Q_rbeta)),
        *(_f(x) for x in (W_factor, W, spiral, omega_0, xi)),
        _c(dutch),
        _f(dr_period),
        _f(cubic_roll),
        _c(cubic_dr),
    )


# ================================================================================================
# The batch
# ================================================================================================


@dataclass(frozen=True)
class ModeBatch:
    """Modes of N flight conditions (see the module docstring, "Batched API").

    Attributes
    ----------
    shape : tuple
        Shape S of the input condition arrays (N = prod(S); () for one point).
    state_matrix : ndarray (N, 4, 4)
    polynomial : PolynomialTerms, fields (N,)
    numeric_coefficients : ndarray (N, 5)
        det(sI - A) from the eigenvalues (as numpy.poly(A)).
    polynomial_error : ndarray (N, 4)
        |closed form - numeric| / max(e_k, 1e-6 rho^k) for A1..A4 (see :data:`POLY_RTOL`).
    eigenvalues, eigenvectors : ndarray (N, 4), (N, 4, 4)
        As returned by numpy.linalg.eig (input order).
    classes : RootClasses
    metrics : ModeMetrics, slot order
    uncoupled, primed : Approximations, fields (N,)

    A sweep builds batches without the polynomial, the eigenvectors and the approximations: those
    fields are then None.
    """

    shape: tuple
    state_matrix: np.ndarray
    polynomial: PolynomialTerms | None
    numeric_coefficients: np.ndarray | None
    polynomial_error: np.ndarray | None
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray | None
    classes: RootClasses
    metrics: ModeMetrics
    uncoupled: Approximations | None
    primed: Approximations | None

    @property
    def size(self) -> int:
        """Number of points N."""
        return int(self.state_matrix.shape[0])

    @property
    def kind(self) -> np.ndarray:
        """Pattern name of each point, (N,) array of str."""
        return np.asarray(KINDS, dtype=object)[self.classes.kind]

    def present(self, name: str) -> tuple[np.ndarray, int]:
        """Mask (N,) of the points that have mode ``name``, and its slot."""
        c = self.classes
        masks = {
            "spiral": (c.has_spiral_roll, 0),
            "roll": (c.has_spiral_roll, 1),
            "roll_spiral": (c.has_roll_spiral, 0),
            "dutch_roll": (c.dutch_roll_oscillatory | c.critical_dutch_roll, 2),
            "dutch_roll_slow": (c.dutch_roll_real, 2),
            "dutch_roll_fast": (c.dutch_roll_real, 3),
        }
        if name not in masks:
            keys = ", ".join(registry.mode_keys("lateral"))
            raise InputError(f"unknown mode {name!r} (expected one of {keys})")
        return masks[name]

    def mode(self, name: str) -> dict[str, np.ndarray]:
        """Metrics of one named mode, each (N,), NaN (or 0 for ``stability``) where absent.

        For a pair the upper root (Im > 0) is reported.
        """
        mask, slot = self.present(name)
        m = self.metrics
        out: dict[str, np.ndarray] = {}
        for key in ModeMetrics.__dataclass_fields__:
            col = getattr(m, key)[:, slot]
            if key == "eigenvalue":  # the upper root: (Re, |Im|)
                upper = np.empty(col.shape, dtype=complex)
                upper.real = np.where(mask, col.real + 0.0, np.nan)
                upper.imag = np.where(mask, np.abs(col.imag), 0.0)
                col = upper
            elif key == "stability":
                col = np.where(mask, col, 0)
            else:
                col = np.where(mask, col, np.nan)
            out[key] = col
        out["present"] = mask
        return out

    def pattern(self, i: int = 0) -> RootPattern:
        """The :class:`RootPattern` of point i."""
        return _pattern_at(self.classes, i)


def _flatten(x, shape: tuple, n: int) -> np.ndarray:
    return np.broadcast_to(np.asarray(x, dtype=float), shape).reshape(n)


def analyse_modes_batch(d) -> ModeBatch:
    """Polynomial, roots, names, figures and approximations of N conditions at once.

    Parameters
    ----------
    d : LateralDerivatives
        Scalars or arrays of one common shape (the batch shape S).

    Returns
    -------
    ModeBatch

    Raises
    ------
    AnalysisError
        A non-finite state matrix, or closed-form coefficients that disagree with det(sI - A)
        beyond :data:`POLY_RTOL`.

    References
    ----------
    note 001 §6 and §7; docs/model.md §3.
    """
    A = np.asarray(d.state_matrix(), dtype=float)
    shape = A.shape[:-2]
    n = int(np.prod(shape)) if shape else 1
    A = A.reshape(n, 4, 4)
    terms = closed_form_polynomial(d)
    terms = PolynomialTerms(
        *(_flatten(getattr(terms, k), shape, n) for k in PolynomialTerms.__dataclass_fields__)
    )
    closed = terms.coefficients
    lam, vec = eigen_batch(A)
    lam = neutral_roots(lam, d)  # a root at 0, a pair +-i w where the polynomial says so
    numeric = coefficients_from_roots(lam)
    rho = np.max(np.abs(lam), axis=1, keepdims=True)
    e_k = coefficients_from_roots(-np.abs(lam))[:, 1:]
    floor = 1e-6 * rho ** np.arange(1, 5)
    denom = np.maximum(e_k, floor)
    diff = np.abs(closed[:, 1:] - numeric[:, 1:])
    err = np.where(denom > 0, diff / np.where(denom > 0, denom, 1.0), diff)
    bad = ~(err <= POLY_RTOL)
    if bad.any():
        i, k = np.argwhere(bad)[0]
        raise AnalysisError(
            f"closed-form characteristic polynomial (note 001 §7) disagrees with det(sI - A) at "
            f"point {int(i)}: A{int(k) + 1} = {closed[i, k + 1]:.10g} by the closed form, "
            f"{numeric[i, k + 1]:.10g} from the eigenvalues (relative difference "
            f"{err[i, k]:.3g} > {POLY_RTOL:g}); the state matrix and the closed forms are out of "
            "step"
        )
    classes = classify_roots(lam, sideslip_share(vec))
    pb = np.take_along_axis(phi_beta_ratio(vec), classes.slots, axis=1)
    metrics = mode_metrics(classes.roots, pb)

    def approx(basis: str) -> Approximations:
        a = approximations(d, basis)
        vals = {}
        for k in Approximations.__dataclass_fields__:
            v = getattr(a, k)
            if k == "basis":
                vals[k] = v
            elif np.iscomplexobj(v):
                vals[k] = np.broadcast_to(np.asarray(v, dtype=complex), shape).reshape(n)
            else:
                vals[k] = _flatten(v, shape, n)
        return Approximations(**vals)

    return ModeBatch(
        shape=shape,
        state_matrix=A,
        polynomial=terms,
        numeric_coefficients=numeric,
        polynomial_error=err,
        eigenvalues=lam,
        eigenvectors=vec,
        classes=classes,
        metrics=metrics,
        uncoupled=approx("uncoupled"),
        primed=approx("primed"),
    )


# ================================================================================================
# Handling qualities (MIL-F-8785C, through flightmech.handling)
# ================================================================================================

NOT_GRADED = 0
"""Level code of :class:`HandlingBatch` for a requirement that does not apply at a point."""


@dataclass(frozen=True)
class HandlingBatch:
    """MIL-F-8785C Levels of N points (int arrays (N,)).

    Level codes: 0 not graded (no such mode at the point), 1/2/3 the Levels, 4
    (:data:`~flightmech.handling.WORSE_THAN_LEVEL_3`) worse than Level 3.

    Attributes
    ----------
    aircraft_class, category : str
    dutch_roll_zeta, dutch_roll_omega_n, dutch_roll_phi_beta : the graded values (NaN where not
        graded). For an overdamped dutch roll omega_n = sqrt(s1 s2) and
        zeta = -(s1 + s2)/(2 omega_n), and |phi/beta| is the larger of the two roots' (handling
        module conventions). The values are NaN when s1 s2 <= 0 (a divergent real root: no
        omega_n, worse than Level 3).
    roll_time_constant : tau_R = -1/sigma_roll [s]
    spiral_time_to_double : [s], inf for a stable or neutral spiral
    roll_spiral_zeta, roll_spiral_omega_n : coupled roll-spiral pair [-, rad/s]
    dutch_roll, roll, spiral, roll_spiral : Level of each mode (worst of its requirements)
    overall : worst graded Level; 0 where nothing could be graded
    flight_phase : the Flight Phase given (MIL-F-8785C 1.4), None when none was; it applies as
        :func:`flightmech.handling.dutch_roll_levels` says
    """

    aircraft_class: str
    category: str
    dutch_roll_zeta: np.ndarray
    dutch_roll_omega_n: np.ndarray
    dutch_roll_phi_beta: np.ndarray
    roll_time_constant: np.ndarray
    spiral_time_to_double: np.ndarray
    roll_spiral_zeta: np.ndarray
    roll_spiral_omega_n: np.ndarray
    dutch_roll: np.ndarray
    roll: np.ndarray
    spiral: np.ndarray
    roll_spiral: np.ndarray
    overall: np.ndarray
    flight_phase: str | None = None


def _graded_values(batch: ModeBatch) -> dict[str, np.ndarray]:
    """The values MIL-F-8785C grades, with masks of where each is gradable."""
    c, m = batch.classes, batch.metrics
    r = c.roots
    osc = c.dutch_roll_oscillatory
    real = c.dutch_roll_real
    prod = (r[:, 2] * r[:, 3]).real
    wn_real = np.sqrt(np.where(real & (prod > 0), prod, np.nan))
    z_real = _div(-(r[:, 2] + r[:, 3]).real, 2 * wn_real, np.isfinite(wn_real), np.nan)
    dr_z = np.where(osc, m.zeta[:, 2], np.where(real, z_real, np.nan))
    dr_w = np.where(osc, m.omega_n[:, 2], np.where(real, wn_real, np.nan))
    dr_pb = np.where(
        osc, m.phi_beta[:, 2], np.where(real, np.fmax(m.phi_beta[:, 2], m.phi_beta[:, 3]), np.nan)
    )
    dr_present = osc | real
    dr_ok = dr_present & np.isfinite(dr_z) & (dr_w > 0) & np.isfinite(dr_pb)
    sr = c.has_spiral_roll
    rs = c.has_roll_spiral
    rs_z = np.where(rs, m.zeta[:, 0], np.nan)
    rs_w = np.where(rs, m.omega_n[:, 0], np.nan)
    return {
        "dr_present": dr_present,
        "dr_ok": dr_ok,
        "dr_zeta": dr_z,
        "dr_omega": dr_w,
        "dr_pb": dr_pb,
        "sr": sr,
        "tau": np.where(sr, m.time_constant[:, 1], np.nan),
        "t2": np.where(sr, m.time_to_double[:, 0], np.nan),
        "rs": rs,
        "rs_ok": rs & np.isfinite(rs_z) & (rs_w > 0),
        "rs_zeta": rs_z,
        "rs_omega": rs_w,
    }


def handling_batch(
    batch: ModeBatch, aircraft_class: str, category: str, flight_phase: str | None = None
) -> HandlingBatch:
    """MIL-F-8785C lateral-directional Levels of every point of a batch (vectorised).

    Parameters
    ----------
    batch : ModeBatch
    aircraft_class, category : str
        As accepted by :func:`flightmech.handling.normalise_class` / ``normalise_category``.
    flight_phase : str, optional
        The Flight Phase (:func:`flightmech.handling.normalise_flight_phase`), for Table VI's row
        of Flight Phases CO and GA.

    Returns
    -------
    HandlingBatch

    References
    ----------
    MIL-F-8785C 3.3.1.1 and Table VI (dutch roll), 3.3.1.2 and Table VII (roll mode),
    3.3.1.3 and Table VIII (spiral), 3.3.1.4 (coupled roll-spiral); see :mod:`flightmech.handling`.
    """
    from . import handling as hq

    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    phase = None if flight_phase is None else hq.normalise_flight_phase(flight_phase)
    v = _graded_values(batch)
    worse = hq.WORSE_THAN_LEVEL_3
    ok = v["dr_ok"]
    z = np.where(ok, v["dr_zeta"], 0.0)
    w = np.where(ok, v["dr_omega"], 1.0)
    pb = np.where(ok, v["dr_pb"], 0.0)

    def mask(level, ok_mask, present):
        return np.where(ok_mask, level, np.where(present, worse, NOT_GRADED)).astype(int)

    dr = mask(hq.dutch_roll_levels(z, w, pb, cls, cat, phase), ok, v["dr_present"])
    sr = v["sr"]
    roll = mask(hq.roll_levels(np.where(sr, v["tau"], 1.0), cls, cat), sr, sr)
    spiral = mask(hq.spiral_levels(np.where(sr, v["t2"], np.inf), cls, cat), sr, sr)
    rs_ok = v["rs_ok"]
    rs = mask(
        hq.roll_spiral_levels(
            np.where(rs_ok, v["rs_zeta"], 0.0), np.where(rs_ok, v["rs_omega"], 1.0), cat
        ),
        rs_ok,
        v["rs"],
    )
    overall = np.maximum.reduce([dr, roll, spiral, rs])
    return HandlingBatch(
        aircraft_class=cls,
        category=cat,
        dutch_roll_zeta=np.where(ok, v["dr_zeta"], np.nan),
        dutch_roll_omega_n=np.where(ok, v["dr_omega"], np.nan),
        dutch_roll_phi_beta=np.where(ok, v["dr_pb"], np.nan),
        roll_time_constant=v["tau"],
        spiral_time_to_double=v["t2"],
        roll_spiral_zeta=np.where(rs_ok, v["rs_zeta"], np.nan),
        roll_spiral_omega_n=np.where(rs_ok, v["rs_omega"], np.nan),
        dutch_roll=dr,
        roll=roll,
        spiral=spiral,
        roll_spiral=rs,
        overall=overall,
        flight_phase=phase,
    )


# ================================================================================================
# One condition
# ================================================================================================


class ModeForm(enum.Enum):
    """How a mode's roots come: one real root, a complex pair, a double real root, or one real
    root of an overdamped pair."""

    REAL = "real"
    PAIR = "pair"
    DOUBLE_ROOT = "double_root"
    """A critically damped dutch roll, or roll and spiral merged into a double real root."""
    OVERDAMPED = "overdamped"
    """One of the two real roots of an overdamped dutch roll (``dutch_roll_slow``/``_fast``)."""


@dataclass(frozen=True)
class Mode:
    """One mode of one condition (a complex pair is one mode, reported by its upper root).

    The figure fields are the keys of :data:`flightmech.registry.FIGURES`. A figure that does not
    apply is None (the period of a real root, T2 of a decaying mode, T½ of a growing one, ζ of a
    neutral real root); an infinite one is ``math.inf`` (T½ and T2 of a neutral root, the
    cycles of a neutral oscillation, |φ/β| with no sideslip).

    Attributes
    ----------
    key : str
        A key of :data:`flightmech.registry.MODES`, or :func:`flightmech.registry.unnamed_key`
        (``root_1``, ...) for a root that could not be named.
    form : ModeForm
    roots : tuple of complex
        The root, or the pair (upper first) [1/s].
    root : complex
        The root (upper root of a pair) [1/s].
    stability : Stability
        The sign of the real part (neutral when ``|sigma| <= NEUTRAL_TOL max|root|``).
    sigma : float
        Real part [1/s].
    omega_d : float or None
        Damped frequency |Im| [rad/s] of a pair.
    omega_n : float
        Natural frequency |root| [rad/s].
    zeta : float or None
        Damping ratio -sigma/omega_n [-] (+1 or -1 for a real root).
    time_constant : float or None
        -1/sigma [s] of a real root (negative when growing, inf when neutral).
    t_half, t_double : float or None
        Time to half amplitude ln 2/(-sigma) of a decaying mode, to double ln 2/sigma of a
        growing one [s].
    period : float or None
        2 pi/omega_d [s] of a pair.
    cycles : float or None
        Cycles to half (or double) amplitude of a pair [-].
    phi_beta : float or None
        |phi/beta| of the eigenvector [rad/rad].
    """

    key: str
    form: ModeForm
    roots: tuple[complex, ...]
    root: complex
    stability: Stability
    sigma: float
    omega_d: float | None
    omega_n: float
    zeta: float | None
    time_constant: float | None
    t_half: float | None
    t_double: float | None
    period: float | None
    cycles: float | None
    phi_beta: float | None

    @property
    def oscillatory(self) -> bool:
        """True for a complex pair."""
        return self.form is ModeForm.PAIR

    def to_dict(self) -> dict:
        """JSON-ready record (flightmech.facts): ``root``, then the figures (``t_half_s``, ...)."""
        head = [
            ("form", self.form.value),
            ("stability", self.stability.name.lower()),
            ("root", self.root),
        ]
        figures = [(unit_key(f.key, f.unit), getattr(self, f.key)) for f in registry.FIGURES]
        return _record(head + figures)


COMPARISON_METHODS = ("pure_roll", "spiral", "dutch_roll", "cubic")
"""The approximations of note 001 §6 compared: pure roll (§6.1), spiral (§6.2), the 2nd-order
dutch roll (§6.3) and the 3-state dutch-roll cubic (§6.3, keeps n_p)."""


@dataclass(frozen=True)
class ApproxComparison:
    """One quantity of an approximation of note 001 §6 beside the full model.

    Attributes
    ----------
    method : str
        One of :data:`COMPARISON_METHODS`.
    key : (str, str)
        (mode key, quantity): the quantity is a key of :data:`flightmech.registry.FIGURES`
        (``("roll", "sigma")``, ``("dutch_roll", "omega_n")``) or an intermediate of the
        approximation (``("roll", "gain")``, ``("spiral", "Q_rbeta")``, ``("spiral", "W")``).
    unit : str
        SI unit ("" for dimensionless).
    uncoupled, primed : float or None
        The approximation with I_xz ignored (as the notes) and with the primed derivatives; None
        where it does not exist (e.g. no complex root of the dutch-roll quadratic).
    full : float or None
        The same quantity from the full 4th-order roots; None when there is none to compare.
    error_uncoupled, error_primed : float or None
        100 (approximation - full)/|full| [%]; None without a full value or when the full value
        is zero to rounding (``full_is_zero``).
    full_is_zero : bool
        The full-model value is zero to rounding (``|full| <= NEUTRAL_TOL max|root|``, a neutral
        root): a relative error means nothing there.
    full_without_rate_side_force : float or None
        The same full-model quantity with Y_p = Y_r = 0; None when the aircraft has no side force
        of p or r (the approximations of note 001 §6 all neglect it).
    error_rate_side_force : float or None
        100 (full_without_rate_side_force - full)/|full| [%]: the part of the approximation's
        error that neglecting Y_p, Y_r accounts for (the approximations do not change with them);
        None as for the errors, or without a side force of p or r.
    """

    method: str
    key: tuple[str, str]
    unit: str
    uncoupled: float | None
    primed: float | None
    full: float | None
    error_uncoupled: float | None
    error_primed: float | None
    full_is_zero: bool = False
    full_without_rate_side_force: float | None = None
    error_rate_side_force: float | None = None

    def to_dict(self) -> dict:
        """JSON-ready record."""
        return _record(
            [
                ("method", self.method),
                ("mode", self.key[0]),
                ("quantity", self.key[1]),
                ("unit", self.unit),
                ("uncoupled", self.uncoupled),
                ("primed", self.primed),
                ("full", self.full),
                ("error_uncoupled_percent", self.error_uncoupled),
                ("error_primed_percent", self.error_primed),
                ("full_is_zero", self.full_is_zero),
                ("full_without_rate_side_force", self.full_without_rate_side_force),
                ("error_rate_side_force_percent", self.error_rate_side_force),
            ]
        )


SPIRAL_REASONS = ("other_unstable_root", "pitch_rate", "T_beta")
"""Why the approximate spiral criterion can disagree with the spiral root
(:attr:`SpiralCriterion.reason`): another real root is unstable too (A4 is the product of the four
roots, so its sign is not the spiral's); the q_e tan(theta_e) part of A4 dominates; or
T_beta = Q_rbeta cos(theta_e) - Q_pbeta sin(theta_e), not Q_rbeta, sets the sign of A4."""


@dataclass(frozen=True)
class SpiralCriterion:
    """The notes' spiral criterion Q_rbeta < 0 beside the exact sign of A4 and the spiral root.

    Attributes
    ----------
    Q_rbeta : l_r n_beta - l_beta n_r of the state matrix's derivatives [1/s^3]
    predicts_stable : bool, Q_rbeta < 0 (note 001 §6.2)
    A4, A4_gravity, A4_pitch_rate : A4 = -(g/V) T_beta + q_e tan(theta_e)(A_beta + (Y_beta/V) Q_pr)
        and its two parts [1/s^4]
    T_beta : [1/s^3]
    spiral : complex or None, the full model's spiral root [1/s] (None: no spiral root)
    stability : Stability or None, that root's
    agrees : bool or None
        Whether the prediction matches the root; None without a spiral root or for a neutral one
        (A4 zero to rounding: its sign means nothing).
    reason : str or None
        One of :data:`SPIRAL_REASONS` when they disagree.
    other_unstable : tuple of str
        Keys of the other unstable real roots (for ``reason == "other_unstable_root"``).
    """

    Q_rbeta: float
    predicts_stable: bool
    A4: float
    A4_gravity: float
    A4_pitch_rate: float
    T_beta: float
    spiral: complex | None
    stability: Stability | None
    agrees: bool | None
    reason: str | None = None
    other_unstable: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        """JSON-ready record."""
        return _record(
            [
                ("Q_rbeta_1_s3", self.Q_rbeta),
                ("predicts_stable", self.predicts_stable),
                ("A4_1_s4", self.A4),
                ("A4_gravity_1_s4", self.A4_gravity),
                ("A4_pitch_rate_1_s4", self.A4_pitch_rate),
                ("T_beta_1_s3", self.T_beta),
                ("spiral", self.spiral),
                ("stability", None if self.stability is None else self.stability.name.lower()),
                ("agrees", self.agrees),
                ("reason", self.reason),
                ("other_unstable", list(self.other_unstable) or None),
            ]
        )


@dataclass(frozen=True)
class Levels:
    """MIL-F-8785C Level of each requirement family (keys of
    :data:`flightmech.registry.REQUIREMENTS`) and the worst of them.

    1, 2, 3 are the Levels, :data:`flightmech.handling.WORSE_THAN_LEVEL_3` (4) is worse than
    Level 3, None is not graded (no class and category, or no such mode at the condition).
    """

    dutch_roll: int | None = None
    roll: int | None = None
    spiral: int | None = None
    roll_spiral: int | None = None
    overall: int | None = None

    def get(self, requirement: str) -> int | None:
        """The Level of one requirement family (a key of registry.REQUIREMENTS)."""
        registry.requirement_info(requirement)
        return getattr(self, requirement)

    def to_dict(self) -> dict:
        """JSON-ready record: requirement key -> Level code, not graded left out."""
        keys = (*registry.requirement_keys("lateral"), "overall")
        return _record((k, getattr(self, k)) for k in keys)


STATES = ("phi", "beta", "p", "r")
"""The states of the state matrix, in order (X = (phi, beta, p, r))."""


@dataclass(frozen=True)
class ModeAnalysis:
    """Everything :func:`modes` (or :func:`analyse_modes`) finds at one condition.

    Attributes
    ----------
    derivatives : LateralDerivatives
    condition : FlightCondition or None
        The resolved condition (None from :func:`analyse_modes`, which starts from derivatives).
    state_matrix : ndarray (4, 4) [SI], X = :data:`STATES`
    polynomial : PolynomialTerms (floats)
    numeric_coefficients : tuple of 5 floats, det(sI - A) from the eigenvalues
    polynomial_error : tuple of 4 floats, relative differences of A1..A4 (:data:`POLY_RTOL`)
    pattern : RootPattern
    modes : tuple of Mode, in the order of :data:`flightmech.registry.MODES`, then unnamed roots
    uncoupled, primed : Approximations
    comparisons : tuple of ApproxComparison
    spiral_criterion : SpiralCriterion
    aircraft_class, category : str or None
        The MIL-F-8785C class and category graded against (None: not graded).
    handling : HandlingQualities or None
        Each graded requirement; None when nothing was graded.
    levels : Levels
    batch : ModeBatch, the N = 1 batch this was built from
    """

    derivatives: LateralDerivatives
    condition: FlightCondition | None
    state_matrix: np.ndarray
    polynomial: PolynomialTerms
    numeric_coefficients: tuple[float, ...]
    polynomial_error: tuple[float, ...]
    pattern: RootPattern
    modes: tuple[Mode, ...]
    uncoupled: Approximations
    primed: Approximations
    comparisons: tuple[ApproxComparison, ...]
    spiral_criterion: SpiralCriterion
    aircraft_class: str | None
    category: str | None
    handling: HandlingQualities | None
    levels: Levels
    batch: ModeBatch
    longitudinal: LongitudinalModes | None = None
    """The longitudinal modes (:mod:`flightmech.longmodal`) when asked for (``axis``)."""
    lift_range: LiftRange | None = None
    """Whether the condition's CL_e = n m g/(q S) lies inside the lift model's range
    (:func:`flightmech.liftrange.lift_range`), set by :func:`modes` for an aircraft with a lift
    model (its trim); None without one."""

    def mode(self, key: str) -> Mode | None:
        """The mode with this key, or None."""
        return next((m for m in self.modes if m.key == key), None)

    @property
    def spiral(self) -> Mode | None:
        """The spiral mode, or None."""
        return self.mode("spiral")

    @property
    def roll(self) -> Mode | None:
        """The roll subsidence, or None."""
        return self.mode("roll")

    @property
    def dutch_roll(self) -> Mode | None:
        """The dutch roll (a pair, or a critically damped double root), or None."""
        return self.mode("dutch_roll")

    @property
    def roll_spiral(self) -> Mode | None:
        """A coupled roll-spiral pair (or merged double root), or None."""
        return self.mode("roll_spiral")

    def keys_by_stability(self, stability: Stability) -> tuple[str, ...]:
        """Keys of the modes of one stability, in order."""
        return tuple(m.key for m in self.modes if m.stability is stability)

    def to_dict(self) -> dict:
        """JSON-ready record (flightmech.facts scheme), the core of ``fm modes --format json``."""
        return _analysis_dict(self)


def _mode_at(batch: ModeBatch, slot: int, key: str, form: ModeForm) -> Mode:
    """The :class:`Mode` in one slot of point 0 of a batch."""
    m = batch.metrics
    z = complex(m.eigenvalue[0, slot])
    pair = form is ModeForm.PAIR
    if pair:
        z = complex(z.real, abs(z.imag))
    stability = Stability(int(m.stability[0, slot]))

    def fig(key: str, a: np.ndarray) -> float | None:
        """The figure, None where it does not apply (registry.figure_applies) or is NaN."""
        x = float(a[0, slot])
        return None if math.isnan(x) or not registry.figure_applies(key, pair, stability) else x

    return Mode(
        key=key,
        form=form,
        roots=(z, z.conjugate()) if pair else (z,),
        root=z,
        stability=stability,
        sigma=float(m.sigma[0, slot]),
        omega_d=fig("omega_d", m.omega_d),
        omega_n=float(m.omega_n[0, slot]),
        zeta=fig("zeta", m.zeta),
        time_constant=fig("time_constant", m.time_constant),
        t_half=fig("t_half", m.time_to_half),
        t_double=fig("t_double", m.time_to_double),
        period=fig("period", m.period),
        cycles=fig("cycles", m.cycles),
        phi_beta=fig("phi_beta", m.phi_beta),
    )


def _named_slots(c: RootClasses) -> dict[str, tuple[int, ModeForm]]:
    """Mode key -> (slot, form) of the modes named at point 0."""
    out: dict[str, tuple[int, ModeForm]] = {}
    if c.has_spiral_roll[0]:
        out["spiral"] = (0, ModeForm.REAL)
        out["roll"] = (1, ModeForm.REAL)
    if c.has_roll_spiral[0]:
        double = bool(c.merged_roll_spiral[0])
        out["roll_spiral"] = (0, ModeForm.DOUBLE_ROOT if double else ModeForm.PAIR)
    if c.dutch_roll_oscillatory[0]:
        out["dutch_roll"] = (2, ModeForm.PAIR)
    elif c.critical_dutch_roll[0]:
        out["dutch_roll"] = (2, ModeForm.DOUBLE_ROOT)
    elif c.dutch_roll_real[0]:
        out["dutch_roll_slow"] = (2, ModeForm.OVERDAMPED)
        out["dutch_roll_fast"] = (3, ModeForm.OVERDAMPED)
    return out


def _modes(batch: ModeBatch) -> tuple[Mode, ...]:
    """The modes of point 0: the named ones in registry order, else every root unnamed."""
    named = _named_slots(batch.classes)
    out = [
        _mode_at(batch, *named[key][:1], key, named[key][1])
        for key in registry.mode_keys("lateral")
        if key in named
    ]
    if not out:  # nothing named: every real root and every pair, unnamed
        k = 0
        for slot in range(4):
            z = complex(batch.classes.roots[0, slot])
            if z.imag < 0:
                continue
            k += 1
            form = ModeForm.PAIR if z.imag > 0 else ModeForm.REAL
            out.append(_mode_at(batch, slot, registry.unnamed_key(k), form))
    return tuple(out)


# The comparison rows: (method, mode, quantity, unit, approximation field (or a callable), the
# full model's mode and figure (None: nothing to compare)). Units of the figures from the registry.
def _fig_unit(key: str) -> str:
    return registry.figure_info(key).unit


_COMPARISONS = (
    ("pure_roll", "roll", "sigma", _fig_unit("sigma"), "roll", ("roll", "sigma")),
    ("pure_roll", "roll", "gain", "1/s", "roll_gain", None),
    ("spiral", "spiral", "Q_pr", "1/s^2", "Q_pr", None),
    ("spiral", "spiral", "Q_pbeta", "1/s^3", "Q_pbeta", None),
    ("spiral", "spiral", "Q_rbeta", "1/s^3", "Q_rbeta", None),
    ("spiral", "spiral", "W_factor", "", "W_factor", None),
    ("spiral", "spiral", "W", "m/s", "W", None),
    ("spiral", "spiral", "sigma", _fig_unit("sigma"), "spiral", ("spiral", "sigma")),
    ("dutch_roll", "dutch_roll", "omega_n", _fig_unit("omega_n"), "omega_0", ("dr", "omega_n")),
    ("dutch_roll", "dutch_roll", "zeta", _fig_unit("zeta"), "xi", ("dr", "zeta")),
    ("dutch_roll", "dutch_roll", "sigma", _fig_unit("sigma"), "dutch_roll.re", ("dr", "sigma")),
    (
        "dutch_roll",
        "dutch_roll",
        "omega_d",
        _fig_unit("omega_d"),
        "dutch_roll.im",
        ("dr", "omega_d"),
    ),
    (
        "dutch_roll",
        "dutch_roll",
        "period",
        _fig_unit("period"),
        "dutch_roll_period",
        ("dr", "period"),
    ),
    ("cubic", "roll", "sigma", _fig_unit("sigma"), "cubic_roll", ("roll", "sigma")),
    ("cubic", "dutch_roll", "sigma", _fig_unit("sigma"), "cubic_dutch_roll.re", ("dr", "sigma")),
    (
        "cubic",
        "dutch_roll",
        "omega_d",
        _fig_unit("omega_d"),
        "cubic_dutch_roll.im",
        ("dr", "omega_d"),
    ),
)


def _approx_value(a: Approximations, field: str) -> float | None:
    name, _, part = field.partition(".")
    v = getattr(a, name)
    x = float(getattr(v, "real" if part == "re" else "imag")) if part else float(v)
    return None if math.isnan(x) else x


def _err(approx: float | None, full: float | None) -> float | None:
    if approx is None or full is None or not math.isfinite(full) or full == 0:
        return None
    return 100.0 * (approx - full) / abs(full)


def _by_key(modes: tuple[Mode, ...]) -> dict:
    by = {m.key: m for m in modes}
    dr = by.get("dutch_roll")
    by["dr"] = dr if dr is not None and dr.oscillatory else None  # the pair only
    return by


def _full_value(by: dict, full_of) -> float | None:
    if full_of is None or by.get(full_of[0]) is None:
        return None
    return getattr(by[full_of[0]], full_of[1])


def _comparisons(
    u: Approximations,
    p: Approximations,
    modes: tuple[Mode, ...],
    scale: float,
    without_rate_side_force: tuple[Mode, ...] | None = None,
) -> tuple[ApproxComparison, ...]:
    """The comparison rows; ``without_rate_side_force``: the full model's modes with
    Y_p = Y_r = 0, given when the aircraft has a side force of p or r (the approximations
    neglect it, and the rows say how much of their error that is)."""
    by = _by_key(modes)
    by0 = None if without_rate_side_force is None else _by_key(without_rate_side_force)
    rows = []
    for method, mode, quantity, unit, field, full_of in _COMPARISONS:
        vu, vp = _approx_value(u, field), _approx_value(p, field)
        full = _full_value(by, full_of)
        zero = full is not None and math.isfinite(full) and abs(full) <= NEUTRAL_TOL * scale
        errors = (None, None) if zero else (_err(vu, full), _err(vp, full))
        full0 = None if by0 is None else _full_value(by0, full_of)
        side = (full0, None if zero else _err(full0, full))
        rows.append(
            ApproxComparison(method, (mode, quantity), unit, vu, vp, full, *errors, zero, *side)
        )
    return tuple(rows)


def _without_rate_side_force(d: LateralDerivatives) -> tuple[Mode, ...] | None:
    """The full model's modes with Y_p = Y_r = 0, or None when they are 0 already."""
    if d.Y_p == 0 and d.Y_r == 0:
        return None
    return _modes(analyse_modes_batch(replace(d, Y_p=0.0, Y_r=0.0)))


def _spiral_criterion(terms: PolynomialTerms, modes: tuple[Mode, ...]) -> SpiralCriterion:
    q, a4 = float(terms.Q_rbeta), float(terms.A4)
    grav, pitch = float(terms.A4_gravity), float(terms.A4_pitch_rate)
    facts = (q, q < 0, a4, grav, pitch, float(terms.T_beta))
    spiral = next((m for m in modes if m.key == "spiral"), None)
    if spiral is None:
        return SpiralCriterion(*facts, None, None, None)
    if spiral.stability is Stability.NEUTRAL:
        return SpiralCriterion(*facts, spiral.root, spiral.stability, None)
    agrees = (spiral.stability is Stability.STABLE) == (q < 0)
    if agrees:
        return SpiralCriterion(*facts, spiral.root, spiral.stability, True)
    # A4 is the product of the four roots: another unstable real root flips its sign
    others = tuple(m.key for m in modes if m.key != "spiral" and not m.oscillatory and m.sigma > 0)
    if len(others) % 2 == 1:
        reason = "other_unstable_root"
    elif abs(pitch) > abs(grav) and np.sign(pitch) == np.sign(a4):
        reason = "pitch_rate"
    else:
        reason = "T_beta"
    return SpiralCriterion(*facts, spiral.root, spiral.stability, False, reason, others)


def _grading(aircraft_class: str | None, category: str | None) -> tuple[str, str] | None:
    """The normalised (class, category), None when neither is given."""
    from . import handling as hq

    if aircraft_class is None and category is None:
        return None
    if aircraft_class is None or category is None:
        missing = "aircraft_class" if aircraft_class is None else "category"
        raise InputError(
            Problem(
                "MIL-F-8785C grading needs both a class and a category (expected both, or "
                f"neither, got no {missing})",
                missing,
                kind="parameter",
            )
        )
    checked = []
    for name, value, norm in (
        ("aircraft_class", aircraft_class, hq.normalise_class),
        ("category", category, hq.normalise_category),
    ):
        try:
            checked.append(norm(value))
        except InputError as exc:
            raise InputError(Problem(exc.problems[0].message, name, kind="parameter")) from None
    return checked[0], checked[1]


def _levels(batch: ModeBatch, cls: str, cat: str, phase: str | None) -> Levels:
    """The Levels of point 0 from :func:`handling_batch` (the sweep's grading, by construction)."""
    hb = handling_batch(batch, cls, cat, phase)

    def code(a: np.ndarray) -> int | None:
        lv = int(a[0])
        return None if lv == NOT_GRADED else lv

    return Levels(
        *(code(getattr(hb, k)) for k in (*registry.requirement_keys("lateral"), "overall"))
    )


def _handling(batch: ModeBatch, cls: str, cat: str, phase: str | None):
    """HandlingQualities of point 0 (through handling.lateral_levels), None if nothing named."""
    from . import handling as hq

    v = {k: x[0] for k, x in _graded_values(batch).items()}
    kwargs: dict = {}
    extra: list = []
    if v["dr_ok"]:
        kwargs["dutch_roll"] = (float(v["dr_zeta"]), float(v["dr_omega"]), float(v["dr_pb"]))
    elif v["dr_present"]:
        extra.append(hq.divergent_overdamped_dutch_roll())
    if v["sr"]:
        kwargs["roll_time_constant"] = float(v["tau"])
        kwargs["spiral_time_to_double"] = float(v["t2"])
    if v["rs_ok"]:
        kwargs["roll_spiral"] = (float(v["rs_zeta"]), float(v["rs_omega"]))
    elif v["rs"]:
        extra.append(hq.roll_spiral_double_root_at_zero())
    if not kwargs and not extra:
        return None
    hqr = (
        hq.lateral_levels(cls, cat, flight_phase=phase, **kwargs)
        if kwargs
        else hq.HandlingQualities(cls, cat, (), 1, (), phase)
    )
    reqs = hqr.requirements + tuple(extra)
    levels = [r.level for r in reqs]
    overall = None if any(lv is None for lv in levels) else max(levels)
    return replace(hqr, requirements=reqs, level=overall)


def analyse_modes(
    d: LateralDerivatives,
    *,
    aircraft_class: str | None = None,
    category: str | None = None,
    condition: FlightCondition | None = None,
    flight_phase: str | None = None,
) -> ModeAnalysis:
    """Lateral-directional modes of one flight condition, from its derivatives.

    Parameters
    ----------
    d : LateralDerivatives
        Scalar fields (one condition), e.g. from
        :func:`flightmech.lateral.lateral_derivatives` (which applies the load factor: q_e =
        g (n - 1)/V, alpha_e trimmed at n, theta_e = alpha_e, and the q_e terms of L_p, L_r, N_p,
        N_r).
    aircraft_class, category : str, optional
        MIL-F-8785C Class (I, II-C, II-L, III, IV) and Flight Phase Category (A, B, C). Give both
        to grade the handling qualities, or neither.
    condition : FlightCondition, optional
        The resolved condition of ``d``, kept in the result.
    flight_phase : str, optional
        MIL-F-8785C Flight Phase (1.4, e.g. ``"CO"``), for Table VI's row of Flight Phases CO
        and GA; graded only with a class and category.

    Returns
    -------
    ModeAnalysis

    Raises
    ------
    AnalysisError
        Non-finite state matrix, or closed-form polynomial disagreeing with det(sI - A).
    InputError
        Bad class or category, or only one of them given (the problem names the parameter), or
        array-valued derivatives (use :func:`analyse_modes_batch`).

    References
    ----------
    note 001 §6 (approximations), §7 (state equation, closed-form A1..A4, the modes and
    T_1/2); docs/model.md §3 and R3-R8; MIL-F-8785C 3.3.1.1-3.3.1.4.
    """
    if np.asarray(d.state_matrix()).shape != (4, 4):
        raise InputError("analyse_modes takes one condition; use analyse_modes_batch for arrays")
    grading = _grading(aircraft_class, category)
    batch = analyse_modes_batch(d)
    modes = _modes(batch)
    terms = PolynomialTerms(
        *(float(getattr(batch.polynomial, k)[0]) for k in PolynomialTerms.__dataclass_fields__)
    )
    u, p = _one_point(batch.uncoupled), _one_point(batch.primed)
    pattern = batch.pattern(0)
    scale = max(abs(z) for z in pattern.roots)
    return ModeAnalysis(
        derivatives=d,
        condition=condition,
        state_matrix=batch.state_matrix[0].copy(),
        polynomial=terms,
        numeric_coefficients=tuple(float(x) for x in batch.numeric_coefficients[0]),
        polynomial_error=tuple(float(x) for x in batch.polynomial_error[0]),
        pattern=pattern,
        modes=modes,
        uncoupled=u,
        primed=p,
        comparisons=_comparisons(u, p, modes, scale, _without_rate_side_force(d)),
        spiral_criterion=_spiral_criterion(terms, modes),
        aircraft_class=None if grading is None else grading[0],
        category=None if grading is None else grading[1],
        handling=None if grading is None else _handling(batch, *grading, flight_phase),
        levels=Levels() if grading is None else _levels(batch, *grading, flight_phase),
        batch=batch,
    )


def _one_point(a: Approximations) -> Approximations:
    """Point 0 of batched approximations, as floats and complex numbers."""
    vals = {}
    for k in Approximations.__dataclass_fields__:
        x = getattr(a, k)
        vals[k] = x if k == "basis" else (complex(x[0]) if np.iscomplexobj(x) else float(x[0]))
    return Approximations(**vals)


def modes(
    aircraft: Aircraft,
    condition: ConditionSpec | None = None,
    *,
    aircraft_class: str | None = None,
    category: str | None = None,
    axis: str | None = None,
) -> ModeAnalysis:
    """The lateral-directional modes of an aircraft at a flight condition, and the longitudinal
    ones (``.longitudinal``) when the file has a longitudinal section.

    Parameters
    ----------
    aircraft : Aircraft
        From :func:`flightmech.load`.
    condition : ConditionSpec, optional
        The flight condition as stated; ``aircraft.condition`` when None. It is resolved
        (atmosphere, trim at the load factor) as by
        :func:`flightmech.lateral.lateral_derivatives`.
    aircraft_class, category : str, optional
        MIL-F-8785C Class and Flight Phase Category; each defaults to the aircraft file's
        ``handling`` section. Neither (anywhere): no grading. The file's ``flight_phase`` applies
        when it belongs to the graded Category (:func:`flightmech.handling.lateral_levels`).
    axis : str, optional
        ``"lateral"`` (no longitudinal analysis) or ``"both"`` (the file must have a
        longitudinal section); None: both when the file has one. For the longitudinal axis
        alone, :func:`flightmech.longitudinal_modes`.

    Returns
    -------
    ModeAnalysis
        ``.spiral``, ``.roll``, ``.dutch_roll`` (Mode or None), ``.levels.overall``,
        ``.longitudinal`` (:class:`flightmech.longmodal.LongitudinalModes` or None),
        ``.to_dict()``.

    Raises
    ------
    InputError
        A bad condition, class or category (the problem names the parameter).
    AnalysisError
        No trim, a non-finite state matrix, or a closed-form polynomial out of step.

    Examples
    --------
    >>> import flightmech as fm
    >>> m = fm.modes(fm.load("mirage.yaml"))
    >>> round(m.dutch_roll.zeta, 5), m.levels.overall
    (0.16198, 2)
    """
    from .lateral import lateral_derivatives

    cls = aircraft_class if aircraft_class is not None else aircraft.handling.aircraft_class
    cat = category if category is not None else aircraft.handling.category
    _grading(cls, cat)  # before the trim: a bad class is an input error of the call
    both = False
    if axis is not None or aircraft.longitudinal is not None:  # else: no import of longmodal
        from .longmodal import axis_wanted

        both = axis_wanted(aircraft, axis)
    d, cond = lateral_derivatives(aircraft, condition)
    res = analyse_modes(
        d,
        aircraft_class=cls,
        category=cat,
        condition=cond,
        flight_phase=aircraft.handling.flight_phase,
    )
    if aircraft.lift is not None:
        from .liftrange import lift_range

        CL_e = float(d.load_factor) * d.m * float(d.g) / (float(d.qbar) * aircraft.geometry.S)
        res = replace(res, lift_range=lift_range(aircraft.lift, CL_e))
    if not both:
        return res
    from .longmodal import longitudinal_modes

    lon = longitudinal_modes(aircraft, condition, aircraft_class=cls, category=cat)
    return replace(res, longitudinal=lon)


# ------------------------------------------------------------------------------------------------
# JSON
# ------------------------------------------------------------------------------------------------

_APPROX_UNITS = {
    "l_beta": "1/s^2",
    "l_p": "1/s",
    "l_r": "1/s",
    "l_delta_a": "1/s^2",
    "n_beta": "1/s^2",
    "n_p": "1/s",
    "n_r": "1/s",
    "roll": "1/s",
    "roll_gain": "1/s",
    "Q_pr": "1/s^2",
    "Q_pbeta": "1/s^3",
    "Q_rbeta": "1/s^3",
    "W_factor": "",
    "W": "m/s",
    "spiral": "1/s",
    "omega_0": "rad/s",
    "xi": "",
    "dutch_roll": "1/s",
    "dutch_roll_period": "s",
    "cubic_roll": "1/s",
    "cubic_dutch_roll": "1/s",
}
"""SI unit of each field of :class:`Approximations` (its JSON key is :func:`unit_key`)."""

_TERM_UNITS = {
    "qe_tan_theta": "1/s",
    "g_over_V": "1/s",
    "Yv_beta": "1/s",
    "B_alpha": "1/s^2",
    "Q_pr": "1/s^2",
    "B_theta": "1/s^2",
    "A_beta": "1/s^3",
    "Q_pbeta": "1/s^3",
    "Q_rbeta": "1/s^3",
    "T_beta": "1/s^3",
    "Yv_p": "",
    "Yv_r": "",
}
"""SI unit of each intermediate of :class:`PolynomialTerms`."""


def _record(items) -> Record:
    """A JSON-ready record (flightmech.facts) that keeps its nulls when nested in another."""
    return Record(record(items))


def _approx_dict(a: Approximations) -> dict:
    return _record((unit_key(k, u), getattr(a, k)) for k, u in _APPROX_UNITS.items())


def _condition_dict(d: LateralDerivatives, cond: FlightCondition | None) -> dict:
    items = [
        ("V_m_s", d.V),
        ("rho_kg_m3", d.rho),
        ("alpha_e_rad", d.alpha),
        ("theta_e_rad", d.theta),
        ("load_factor", d.load_factor),
        ("q_e_rad_s", d.q_e),
        ("g_m_s2", d.g),
    ]
    if cond is not None:
        items += [("altitude_m", cond.altitude), ("mach", cond.mach)]
    return _record(items)


def _pattern_dict(p: RootPattern) -> dict:
    return _record(
        [
            ("kind", p.kind),
            ("base_kind", p.base_kind),
            ("roots", list(p.roots)),
            ("shapes_used", p.shapes_used),
            ("sideslip_share", None if p.share is None else list(p.share)),
            ("merged_roll_spiral", p.merged_roll_spiral),
            ("critical_dutch_roll", p.critical_dutch_roll),
            ("other_repeat", p.other_repeat),
            ("by_frequency", p.by_frequency),
        ]
    )


def _handling_dict(res: ModeAnalysis) -> dict:
    h = res.handling
    return Record(
        record(
            [
                ("aircraft_class", res.aircraft_class),
                ("category", res.category),
                ("flight_phase", None if h is None else h.flight_phase),
                ("levels", res.levels.to_dict()),
                ("requirements", [r.to_dict() for r in (() if h is None else h.requirements)]),
                ("notes", list(h.notes) if h is not None and h.notes else None),
            ]
        )
    )


def _analysis_dict(res: ModeAnalysis) -> dict:
    """The JSON record of a ModeAnalysis. Each part is made JSON-ready once, by its own
    ``record`` (a record passed through ``record`` again would lose its nulls)."""
    t = res.polynomial
    out = {
        "condition": _condition_dict(res.derivatives, res.condition),
        "state_matrix": {"states": list(STATES), "A": json_value(res.state_matrix.tolist())},
        "polynomial": {
            "closed_form": json_value([1.0, t.A1, t.A2, t.A3, t.A4]),
            "numeric": json_value(list(res.numeric_coefficients)),
            "relative_difference": json_value(list(res.polynomial_error)),
            "tolerance": POLY_RTOL,
            "intermediates": record(
                (unit_key(k, u), getattr(t, k)) for k, u in _TERM_UNITS.items()
            ),
        },
        "pattern": _pattern_dict(res.pattern),
        "modes": {m.key: m.to_dict() for m in res.modes},
        "stability": {s.name.lower(): list(res.keys_by_stability(s)) for s in Stability},
        "approximations": {
            "uncoupled": _approx_dict(res.uncoupled),
            "primed": _approx_dict(res.primed),
            "comparison": [c.to_dict() for c in res.comparisons],
        },
        "spiral_criterion": res.spiral_criterion.to_dict(),
    }
    if res.aircraft_class is not None:
        out["handling"] = _handling_dict(res)
    if res.lift_range is not None:
        out["lift_range"] = res.lift_range.to_dict()
    if res.longitudinal is not None:
        out["longitudinal"] = res.longitudinal.to_dict()
    return Record(out)
