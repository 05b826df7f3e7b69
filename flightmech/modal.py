"""Lateral-directional modes: characteristic polynomial, named roots, mode figures, approximations.

What :func:`analyse_modes` does for one flight condition:

* the characteristic polynomial det(sI - A) = s^4 + A1 s^3 + A2 s^2 + A3 s + A4 by the closed
  forms of note 001 §7 (:func:`closed_form_polynomial`, with the intermediate B_alpha, Q_pr,
  B_theta, A_beta, Q_pbeta, Q_rbeta, T_beta), checked against the coefficients from the
  eigenvalues of A (what ``numpy.poly(A)`` computes). A disagreement beyond :data:`POLY_RTOL`
  raises :class:`~flightmech.errors.AnalysisError`;
* the four roots, named robustly (:func:`name_roots`, rules below);
* for each mode: eigenvalue, real part, damped and natural frequency, damping ratio, time
  constant, time to half (or double) amplitude, period, cycles, |phi/beta| from the eigenvector
  (:func:`mode_metrics`);
* the approximations of note 001 §6 (pure roll, spiral, 2nd-order dutch roll, and the 3-state
  dutch-roll cubic) beside the full roots with the % error (:func:`approximations`). Two sets are
  computed: "uncoupled" (I_xz ignored, L_x/I_x and N_x/I_z, as the notes' §6 does) and "primed"
  (the I_xz-coupled derivatives of the state matrix);
* the spiral criterion Q_rbeta < 0 of the approximation beside the exact sign of A4;
* the verdict (which modes are stable) and the MIL-F-8785C Levels (:mod:`flightmech.handling`).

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
  mode as (N,) arrays, NaN where the point has no such mode. The names are "spiral", "roll",
  "dutch_roll", "roll_spiral", "dutch_roll_slow" and "dutch_roll_fast".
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
     is named ("mixed"; the description gives the shares). Without A, the notes' pattern is
     assumed and the description says so.
   * 2 pairs ("roll_spiral_pair"): the pair of larger share is the dutch roll, the other the
     coupled roll-spiral (lateral phugoid). Without A, the pair of higher natural frequency is
     taken as the dutch roll, and the description says it is an assumption.
   * 4 real roots ("four_real"): the two of larger share are the overdamped dutch roll. Without A
     the roots cannot be told apart honestly. ``spiral`` and ``roll`` are then None and the
     description says so.
3. **Roll and spiral.** Of the two real roots that are not the dutch roll, the spiral is the one
   nearest zero (``a``) and the roll the other (``b``). Two real roots are a two-time-scale pair
   (roll and spiral) whatever their signs, so an unstable roll or spiral keeps its name.
4. **Repeated roots** ("repeated"): two roots closer than ``REAL_TOL * max|root|``. The
   underlying pattern is named as above (see :attr:`RootPattern.description`), with two
   exceptions. Roll and spiral merged into a double root give ``roll_spiral = complex(s, 0)``
   (a critically damped roll-spiral pair), and ``spiral`` and ``roll`` are None. A critically
   damped dutch roll gives ``dutch_roll = complex(s, 0)``. These are the only cases where
   ``dutch_roll`` or ``roll_spiral`` has a zero imaginary part.
5. Anything else ("unclassified"; e.g. the roots are not closed under conjugation) is named
   nothing.

The description always lists what was found, including every unstable root.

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

from dataclasses import dataclass

import numpy as np

from .errors import AnalysisError, InputError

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
    description : str
        Plain words: what was found, how it was named, which roots are unstable.
    """

    kind: str
    spiral: complex | None
    roll: complex | None
    dutch_roll: complex | None
    roll_spiral: complex | None
    roots: tuple[complex, ...]
    description: str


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
    return np.take_along_axis(a, idx[:, None], axis=1)[:, 0]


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


_FIRST = np.array([(c & -c).bit_length() - 1 if c else 0 for c in range(16)], dtype=np.intp)
"""Index of the lowest set bit of a 4-bit root mask (0 for an empty mask)."""
_LAST = np.array([c.bit_length() - 1 if c else 0 for c in range(16)], dtype=np.intp)
"""Index of the highest set bit of a 4-bit root mask (0 for an empty mask)."""
_MODERATE = 1e300
"""Largest root modulus of the closed-form branch of :func:`classify_roots` [1/s] (distances
between such roots cannot overflow)."""


def _mask_code(mask: np.ndarray) -> np.ndarray:
    """4-bit code (N,) of an (N, 4) boolean mask: bit k set when column k is True."""
    m = mask.view(np.uint8)
    return m[:, 0] | (m[:, 1] << 1) | (m[:, 2] << 2) | (m[:, 3] << 3)


def _flat(a: np.ndarray) -> np.ndarray:
    """The (4N,) flat view of a column-major (N, 4) array: element (i, s) at s N + i."""
    return np.asfortranarray(a).T.reshape(-1)


def _slots_general(lam, sh, shapes_used, isreal, snapped, upper, lower, absl, nreal):
    """Slots and base pattern of points of any configuration (rules 2 and 3, every branch).

    All arguments are (K, 4) (``nreal`` (K,)) for the K points given; returns (slots (K, 4),
    base_kind (K,)).
    """
    n = lam.shape[0]

    def partner(i: np.ndarray) -> np.ndarray:
        """Index of the conjugate (a lower root) of the upper root at i."""
        target = np.conj(_take(lam, i))
        dist = np.where(lower, np.abs(lam - target[:, None]), np.inf)
        return np.argmin(dist, axis=1)

    # Real roots by increasing |root|; non-real ones last.
    real_order = np.argsort(np.where(isreal, absl, np.inf), axis=1, kind="stable")
    r0, r1 = real_order[:, 0], real_order[:, 1]

    # -- 2 real + 1 pair -----------------------------------------------------------------------
    c_up = np.argmax(upper, axis=1)
    c_lo = partner(c_up)
    pair_share = _take(sh, c_up)
    pair_low = shapes_used & (pair_share < np.minimum(_take(sh, r0), _take(sh, r1)))
    between = shapes_used & ~pair_low & (pair_share < np.maximum(_take(sh, r0), _take(sh, r1)))
    slots_2r = np.where(
        pair_low[:, None],
        np.stack([c_up, c_lo, r0, r1], axis=1),
        np.stack([r0, r1, c_up, c_lo], axis=1),
    )
    kind_2r = np.select([pair_low, between], [RS_OVERDAMPED, MIXED], default=STANDARD)

    # -- 2 pairs ---------------------------------------------------------------------------------
    key = -(sh if shapes_used else absl)
    up_order = np.argsort(np.where(upper, key, np.inf), axis=1, kind="stable")
    u_dr, u_rs = up_order[:, 0], up_order[:, 1]
    slots_0r = np.stack([u_rs, partner(u_rs), u_dr, partner(u_dr)], axis=1)

    # -- 4 real ------------------------------------------------------------------------------------
    if shapes_used:
        sh_order = np.argsort(-sh, axis=1, kind="stable")
        d0, d1 = _sort2(snapped, sh_order[:, 0], sh_order[:, 1])
        s0, s1 = _sort2(snapped, sh_order[:, 2], sh_order[:, 3])
        slots_4r = np.stack([s0, s1, d0, d1], axis=1)
    else:
        slots_4r = real_order

    # -- odd count (not closed under conjugation): by real part -------------------------------
    slots_odd = np.argsort(lam.real, axis=1, kind="stable")

    case = np.select(
        [nreal == 2, nreal == 0, nreal == 4], [0, 1, 2], default=3
    )  # per point, which branch applies
    slots = np.select(
        [case[:, None] == 0, case[:, None] == 1, case[:, None] == 2],
        [slots_2r, slots_0r, slots_4r],
        default=slots_odd,
    )
    base_kind = np.select(
        [case == 0, case == 1, case == 2],
        [kind_2r, np.full(n, ROLL_SPIRAL_PAIR), np.full(n, FOUR_REAL)],
        default=UNCLASSIFIED,
    )
    return slots, base_kind


def _slots_notes(sh, shapes_used, isreal, upper, lower, absl):
    """Slots and base pattern where the roots are 2 real ones and one conjugate pair.

    The closed form of the "2 real + 1 pair" branch of :func:`_slots_general` for points with
    exactly one upper and one lower root of moderate size: the pair's partner is then the only
    lower root, and the real roots ordered by |root| (ties in index order) are its stable sort.
    Column-major (N, 4) arguments; the values at other points are meaningless. Returns
    (slots (N, 4), base_kind (N,), pair_low (N,): the pair in slots 0-1).
    """
    rows = np.arange(sh.shape[0])
    n = rows.size
    code = _mask_code(isreal)
    i = np.take(_FIRST, code)  # the two real roots, i < j
    j = np.take(_LAST, code)
    c_up = np.take(_FIRST, _mask_code(upper))
    c_lo = np.take(_FIRST, _mask_code(lower))
    at_i, at_j, at_up = i * n + rows, j * n + rows, c_up * n + rows  # positions in _flat
    flat_absl, flat_sh = _flat(absl), _flat(sh)
    swap = np.take(flat_absl, at_i) > np.take(flat_absl, at_j)
    r0, r1 = np.where(swap, j, i), np.where(swap, i, j)
    sh_i, sh_j = np.take(flat_sh, at_i), np.take(flat_sh, at_j)
    sh_r0, sh_r1 = np.where(swap, sh_j, sh_i), np.where(swap, sh_i, sh_j)
    pair_share = np.take(flat_sh, at_up)
    pair_low = shapes_used & (pair_share < np.minimum(sh_r0, sh_r1))
    between = shapes_used & ~pair_low & (pair_share < np.maximum(sh_r0, sh_r1))
    slots = np.empty((4, n), dtype=np.intp)
    slots[0] = np.where(pair_low, c_up, r0)
    slots[1] = np.where(pair_low, c_lo, r1)
    slots[2] = np.where(pair_low, r0, c_up)
    slots[3] = np.where(pair_low, r1, c_lo)
    kind = np.select([pair_low, between], [RS_OVERDAMPED, MIXED], default=STANDARD)
    return slots.T, kind, pair_low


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
        Its (N, 4) arrays are column-major (each slot's column contiguous).

    Notes
    -----
    The points with the notes' configuration (2 real roots and one conjugate pair) take a closed
    form of rule 2 (:func:`_slots_notes`); every other point goes through the general branches
    (:func:`_slots_general`). Both give the same slots there, so the result does not depend on
    which points are batched together.

    References
    ----------
    note 001 §7 (naming of the roots); docs/model.md §3.
    """
    lam = np.asarray(roots, dtype=complex)
    if lam.ndim != 2 or lam.shape[1] != 4:
        raise ValueError(f"roots must have shape (N, 4), got {lam.shape}")
    n = lam.shape[0]
    shapes_used = share is not None
    # Column-major: every operation below runs over the contiguous column of one root.
    lam = np.asfortranarray(lam)
    sh = np.zeros((n, 4), order="F") if share is None else np.asfortranarray(share, dtype=float)
    absv = np.abs(lam)
    scale = np.max(absv, axis=1)
    tol = REAL_TOL * np.where(scale > 0, scale, 1.0)
    isreal = np.abs(lam.imag) <= tol[:, None]
    snapped = np.where(isreal, lam.real + 0.0, lam)  # (re + 0.0, +0.0) where real
    nreal = isreal.sum(axis=1)
    upper = ~isreal & (lam.imag > 0)
    lower = ~isreal & (lam.imag < 0)
    absl = np.where(isreal, np.abs(lam.real), absv)  # |snapped|: hypot(x, 0) = |x|
    case = np.select(
        [nreal == 2, nreal == 0, nreal == 4], [0, 1, 2], default=3
    )  # per point, which branch applies

    notes = (
        (case == 0)
        & (upper.sum(axis=1) == 1)
        & (lower.sum(axis=1) == 1)
        & (scale <= _MODERATE)  # also False for NaN
    )
    slots, base_kind, pair_low = _slots_notes(sh, shapes_used, isreal, upper, lower, absl)
    k = None if notes.all() else np.flatnonzero(~notes)
    if k is not None:
        s_k, b_k = _slots_general(
            *(np.ascontiguousarray(a[k]) for a in (lam, sh)),
            shapes_used,
            *(np.ascontiguousarray(a[k]) for a in (isreal, snapped, upper, lower, absl)),
            nreal[k],
        )
        slots = np.asfortranarray(slots)
        slots[k] = s_k
        base_kind[k] = b_k
    at = slots.T * n + np.arange(n)  # positions of the slots' roots in _flat
    ordered = np.take(_flat(snapped), at).T

    named = (base_kind != UNCLASSIFIED) & (base_kind != MIXED)
    group_real = named & ((base_kind == STANDARD) | ((base_kind == FOUR_REAL) & shapes_used))
    group_pair = named & ((base_kind == ROLL_SPIRAL_PAIR) | (base_kind == RS_OVERDAMPED))
    dr_osc = named & ((base_kind == STANDARD) | (base_kind == ROLL_SPIRAL_PAIR))
    dr_real = named & ((base_kind == RS_OVERDAMPED) | ((base_kind == FOUR_REAL) & shapes_used))

    # Coincident roots (|difference| <= tol). In the notes' configuration only the two real
    # roots can coincide: the pair's roots are more than 2 tol apart in Im, and a real root is
    # more than tol from a non-real one in Im, while |z| >= |Im z|.
    def real_pair(a: int, b: int) -> np.ndarray:
        return np.abs(ordered[:, a].real - ordered[:, b].real) <= tol

    eq01 = ~pair_low & real_pair(0, 1)
    eq23 = pair_low & real_pair(2, 3)
    cross = np.zeros(n, dtype=bool)
    if k is not None:
        o_k, tol_k = ordered[k], tol[k]

        def same(i: int, j: int) -> np.ndarray:
            return np.abs(o_k[:, i] - o_k[:, j]) <= tol_k

        eq01[k], eq23[k] = same(0, 1), same(2, 3)
        cross[k] = same(0, 2) | same(0, 3) | same(1, 2) | same(1, 3)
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
        share=np.take(_flat(sh), at).T if shapes_used else np.full(lam.shape, np.nan),
        by_frequency=np.full(n, not shapes_used) & (case == 1),
    )


def _fmt_root(z: complex, digits: int = 5) -> str:
    if z.imag == 0:
        return f"{z.real:.{digits}g}"
    return f"{z.real:.{digits}g} ± {abs(z.imag):.{digits}g}i"


def _describe(c: RootClasses, i: int) -> str:
    """Plain-words description of point i of a classification."""
    r = c.roots[i]
    base = KINDS[int(c.base_kind[i])]
    shapes = bool(c.shapes_used[i])
    parts: list[str] = []
    sh = c.share[i]
    if base == "standard" and c.merged_roll_spiral[i]:
        parts.append(
            f"a double real root and 1 complex pair: roll-spiral {_fmt_root(r[0])} (double), "
            f"dutch roll {_fmt_root(r[2])}"
        )
    elif base == "standard":
        parts.append(
            f"2 real roots and 1 complex pair, the notes' pattern: spiral {_fmt_root(r[0])}, "
            f"roll {_fmt_root(r[1])}, dutch roll {_fmt_root(r[2])}"
        )
        if not shapes:
            parts.append("named by the notes' pattern (no state matrix given to check mode shapes)")
    elif base == "mixed":
        parts.append(
            f"2 real roots ({_fmt_root(r[0])}, {_fmt_root(r[1])}) and 1 complex pair "
            f"({_fmt_root(r[2])}) whose mode shapes do not separate: the sideslip share "
            f"|beta|/(|phi|+|beta|) of the pair, {sh[2]:.3g}, lies between those of the real "
            f"roots ({sh[0]:.3g}, {sh[1]:.3g}); the modes are strongly coupled and none is named"
        )
    elif base == "roll_spiral_pair":
        parts.append(
            f"two complex pairs: a coupled roll-spiral oscillation (lateral phugoid) "
            f"{_fmt_root(r[0])} and the dutch roll {_fmt_root(r[2])}; there are no separate roll "
            "and spiral modes"
        )
        if shapes:
            parts.append(
                f"the dutch roll is the pair with more sideslip in its eigenvector (sideslip "
                f"share {sh[2]:.3g} against {sh[0]:.3g})"
            )
        if c.by_frequency[i]:
            parts.append(
                "assumed: the higher-frequency pair is taken as the dutch roll (no state matrix "
                "given to decide by mode shape)"
            )
    elif base == "four_real":
        if shapes:
            parts.append(
                f"four real roots: the dutch roll is overdamped ({_fmt_root(r[2])} and "
                f"{_fmt_root(r[3])}, the two roots with the most sideslip: share {sh[2]:.3g}, "
                f"{sh[3]:.3g}); spiral {_fmt_root(r[0])}, roll {_fmt_root(r[1])} (share "
                f"{sh[0]:.3g}, {sh[1]:.3g})"
            )
        else:
            parts.append(
                "four real roots ("
                + ", ".join(_fmt_root(z) for z in r)
                + "): without the state matrix the overdamped dutch-roll roots cannot be told "
                "from the roll and spiral roots, so none is named"
            )
    elif base == "roll_spiral_pair_overdamped_dutch_roll":
        parts.append(
            f"one complex pair with little sideslip, a coupled roll-spiral oscillation "
            f"{_fmt_root(r[0])} (sideslip share {sh[0]:.3g}), and two real roots with more, an "
            f"overdamped dutch roll ({_fmt_root(r[2])} and {_fmt_root(r[3])}: {sh[2]:.3g}, "
            f"{sh[3]:.3g})"
        )
    else:
        parts.append(
            "roots not closed under complex conjugation: not named ("
            + ", ".join(_fmt_root(z) for z in r)
            + ")"
        )
    if c.merged_roll_spiral[i]:
        parts.append(
            f"roll and spiral have merged into a double root {_fmt_root(r[0])} (a critically "
            "damped roll-spiral pair)"
        )
    if c.critical_dutch_roll[i]:
        parts.append(f"the dutch roll is critically damped (double root {_fmt_root(r[2])})")
    if c.other_repeat[i]:
        parts.append("two or more roots coincide (repeated root)")
    scale = float(np.max(np.abs(r))) or 1.0
    unstable = [z for z in r if z.real > NEUTRAL_TOL * scale and z.imag >= 0]
    neutral = [z for z in r if abs(z.real) <= NEUTRAL_TOL * scale and z.imag >= 0]
    if unstable:
        word = "root" if len(unstable) == 1 else "roots"
        parts.append(f"unstable {word}: " + ", ".join(_fmt_root(z) for z in unstable))
    if neutral:
        parts.append("neutral (zero real part): " + ", ".join(_fmt_root(z) for z in neutral))
    if not unstable and not neutral:
        parts.append("all roots stable")
    return "; ".join(parts)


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
    return RootPattern(
        kind=KINDS[int(c.kind[i])],
        spiral=spiral,
        roll=roll,
        dutch_roll=dutch,
        roll_spiral=rs,
        roots=r,
        description=_describe(c, i),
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
    B_alpha : l_beta sin(alpha_e) - n_beta cos(alpha_e) [1/s^2]
    Q_pr : l_p n_r - l_r n_p [1/s^2]
    B_theta : l_beta cos(theta_e) + n_beta sin(theta_e) [1/s^2]
    A_beta : Q_pbeta cos(alpha_e) + Q_rbeta sin(alpha_e) [1/s^3]
    Q_pbeta : l_p n_beta - l_beta n_p [1/s^3]
    Q_rbeta : l_r n_beta - l_beta n_r [1/s^3]
    T_beta : Q_rbeta cos(theta_e) - Q_pbeta sin(theta_e) [1/s^3]
    A1, A2, A3, A4 : coefficients [1/s, 1/s^2, 1/s^3, 1/s^4]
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


def closed_form_polynomial(d) -> PolynomialTerms:
    """Coefficients of the lateral-directional characteristic equation by note 001 §7.

    Parameters
    ----------
    d : LateralDerivatives
        Scalars or broadcastable arrays (V [m/s], alpha, theta [rad], q_e [rad/s], g [m/s^2],
        Y_beta [m/s^2], primed l_x, n_x [1/s^2, 1/s]).

    Returns
    -------
    PolynomialTerms

    References
    ----------
    note 001 §7, "Sendo os coeficientes das equações característica" (A0..A4 and B_alpha, Q_pr,
    B_theta, A_beta, Q_pbeta, Q_rbeta, T_beta), with the (1,1) element q_e tan(theta_e) without
    /V_e (docs/reference-cases.md, correction 10). docs/model.md §3 checks them against
    numpy.poly(A).
    """
    al = np.asarray(d.alpha, dtype=float)
    th = np.asarray(d.theta, dtype=float)
    V = np.asarray(d.V, dtype=float)
    lb, lp, lr = d.l_beta, d.l_p, d.l_r
    nb, np_, nr = d.n_beta, d.n_p, d.n_r
    yv = np.asarray(d.Y_beta, dtype=float) / V  # Y_beta / V_e
    qt = np.asarray(d.q_e, dtype=float) * np.tan(th)  # q_e tan(theta_e)
    gv = np.asarray(d.g, dtype=float) / V  # g / V_e
    B_alpha = lb * np.sin(al) - nb * np.cos(al)  # note 001 §7, B_alpha
    Q_pr = lp * nr - lr * np_  # note 001 §7, Q_pr
    B_theta = lb * np.cos(th) + nb * np.sin(th)  # note 001 §7, B_theta
    Q_pbeta = lp * nb - lb * np_  # note 001 §7, Q_pbeta
    Q_rbeta = lr * nb - lb * nr  # note 001 §7, Q_rbeta
    A_beta = Q_pbeta * np.cos(al) + Q_rbeta * np.sin(al)  # note 001 §7, A_beta
    T_beta = Q_rbeta * np.cos(th) - Q_pbeta * np.sin(th)  # note 001 §7, T_beta
    A1 = -(yv + nr + lp) - qt  # note 001 §7, A1
    A2 = -B_alpha + Q_pr + yv * (lp + nr) + qt * (lp + nr + yv)  # note 001 §7, A2
    A3 = (
        -A_beta - yv * Q_pr - gv * B_theta + qt * (B_alpha - Q_pr - yv * (lp + nr))
    )  # note 001 §7, A3
    A4 = -gv * T_beta + qt * (A_beta + yv * Q_pr)  # note 001 §7, A4
    return PolynomialTerms(
        *(_f(x) for x in (qt, gv, yv, B_alpha, Q_pr, B_theta, A_beta, Q_pbeta, Q_rbeta, T_beta)),
        *(_f(x) for x in (A1, A2, A3, A4)),
    )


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
    return lam.astype(complex), vec.astype(complex)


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
    """a / b where ``where``, else ``fill``, with no warning.

    The result has the memory order of the operands (a column-major batch stays column-major).
    """
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    out = np.full_like(b if all(b.strides) or not all(a.strides) else a, fill, dtype=float)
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
    lam = np.asarray(roots, dtype=complex)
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
    Q_pr = lp * nr - lr * np_  # note 001 §6.2, Q_pr
    Q_pbeta = lp * nb - lb * np_  # note 001 §6.2, Q_pbeta
    Q_rbeta = lr * nb - lb * nr  # note 001 §6.2, Q_rbeta
    ratio = _div(Q_pr, Q_pbeta, Q_pbeta != 0, np.nan)
    W = V + Y * ratio  # note 001 §6.2: W = V + Y_beta Q_pr / Q_pbeta
    W_factor = 1.0 + _div(Y, V, V != 0, np.nan) * ratio
    spiral = -_div(g, W, W != 0, np.nan) * _div(Q_rbeta, Q_pbeta, Q_pbeta != 0, np.nan)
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

MODE_NAMES = ("spiral", "roll", "dutch_roll", "roll_spiral", "dutch_roll_slow", "dutch_roll_fast")
"""Names accepted by :meth:`ModeBatch.mode`."""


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
    """

    shape: tuple
    state_matrix: np.ndarray
    polynomial: PolynomialTerms
    numeric_coefficients: np.ndarray
    polynomial_error: np.ndarray
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    classes: RootClasses
    metrics: ModeMetrics
    uncoupled: Approximations
    primed: Approximations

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
            raise InputError(f"unknown mode {name!r} (expected one of {', '.join(MODE_NAMES)})")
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
            if key == "eigenvalue":
                col = np.where(mask, col.real + 1j * np.abs(col.imag), np.nan + 0j)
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
    lam, vec = eigen_batch(A)
    numeric = coefficients_from_roots(lam)
    closed = terms.coefficients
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


def handling_batch(batch: ModeBatch, aircraft_class: str, category: str) -> HandlingBatch:
    """MIL-F-8785C lateral-directional Levels of every point of a batch (vectorised).

    Parameters
    ----------
    batch : ModeBatch
    aircraft_class, category : str
        As accepted by :func:`flightmech.handling.normalise_class` / ``normalise_category``.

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
    v = _graded_values(batch)
    worse = hq.WORSE_THAN_LEVEL_3
    ok = v["dr_ok"]
    z = np.where(ok, v["dr_zeta"], 0.0)
    w = np.where(ok, v["dr_omega"], 1.0)
    pb = np.where(ok, v["dr_pb"], 0.0)

    def mask(level, ok_mask, present):
        return np.where(ok_mask, level, np.where(present, worse, NOT_GRADED)).astype(int)

    dr = mask(hq.dutch_roll_levels(z, w, pb, cls, cat), ok, v["dr_present"])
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
    )


# ================================================================================================
# One condition
# ================================================================================================


@dataclass(frozen=True)
class Mode:
    """One mode of one condition (a complex pair is one mode, reported by its upper root).

    Attributes
    ----------
    key : str
        "spiral", "roll", "dutch_roll", "roll_spiral", "dutch_roll_slow", "dutch_roll_fast", or
        "root_1".. for roots that could not be named.
    name : str
        Display name, e.g. "dutch roll" or "dutch roll (critically damped)".
    roots : tuple of complex
        The root, or the pair (upper first) [1/s].
    eigenvalue : complex
        The root (upper root of a pair) [1/s].
    oscillatory : bool
    sigma, omega_d, omega_n, zeta, time_constant, time_to_half, time_to_double, period, cycles :
        float, see :class:`ModeMetrics` [1/s, rad/s, rad/s, -, s, s, s, s, -]
    stability : str
        "stable", "neutral" or "UNSTABLE".
    phi_beta : float
        |phi/beta| of the eigenvector [-].
    """

    key: str
    name: str
    roots: tuple[complex, ...]
    eigenvalue: complex
    oscillatory: bool
    sigma: float
    omega_d: float
    omega_n: float
    zeta: float
    time_constant: float
    time_to_half: float
    time_to_double: float
    period: float
    cycles: float
    stability: str
    phi_beta: float


@dataclass(frozen=True)
class ApproxComparison:
    """One row of the approximations table: the note 001 §6 formula beside the full model.

    Attributes
    ----------
    key, quantity, symbol, unit : str
    uncoupled, primed : float
        The approximation with I_xz ignored (as the notes) and with the primed derivatives.
    full : float or None
        The same quantity from the full 4th-order roots; None when there is none to compare.
    error_uncoupled, error_primed : float or None
        100 (approximation - full)/|full| [%].
    reference : str
    """

    key: str
    quantity: str
    symbol: str
    unit: str
    uncoupled: float
    primed: float
    full: float | None
    error_uncoupled: float | None
    error_primed: float | None
    reference: str


@dataclass(frozen=True)
class SpiralCriterion:
    """The notes' spiral criterion beside the exact sign of A4.

    Attributes
    ----------
    Q_rbeta : l_r n_beta - l_beta n_r of the state matrix's derivatives [1/s^3]
    predicts_stable : bool, Q_rbeta < 0 (note 001 §6.2)
    A4, A4_gravity, A4_pitch_rate : A4 = -(g/V) T_beta + q_e tan(theta_e)(A_beta + (Y_beta/V) Q_pr)
        and its two parts [1/s^4]
    T_beta : [1/s^3]
    spiral : complex or None, the full model's spiral root [1/s]
    stable : bool or None, whether that root decays (None when there is no spiral root)
    agrees : bool or None
    text : str
    """

    Q_rbeta: float
    predicts_stable: bool
    A4: float
    A4_gravity: float
    A4_pitch_rate: float
    T_beta: float
    spiral: complex | None
    stable: bool | None
    agrees: bool | None
    text: str


@dataclass(frozen=True)
class Verdict:
    """Which modes are stable (names from :attr:`Mode.name`)."""

    stable: tuple[str, ...]
    neutral: tuple[str, ...]
    unstable: tuple[str, ...]
    text: str


@dataclass(frozen=True)
class ModeAnalysis:
    """Everything :func:`analyse_modes` finds at one condition.

    Attributes
    ----------
    derivatives : LateralDerivatives
    state_matrix : ndarray (4, 4) [SI]
    polynomial : PolynomialTerms (floats)
    numeric_coefficients : tuple of 5 floats, det(sI - A) from the eigenvalues
    polynomial_error : tuple of 4 floats, relative differences of A1..A4 (:data:`POLY_RTOL`)
    pattern : RootPattern
    modes : tuple of Mode
    uncoupled, primed : Approximations
    comparisons : tuple of ApproxComparison
    spiral_criterion : SpiralCriterion
    verdict : Verdict
    handling : HandlingQualities or None
    handling_note : str, why handling qualities were not graded, or caveats
    batch : ModeBatch, the N = 1 batch this was built from
    """

    derivatives: object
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
    verdict: Verdict
    handling: object
    handling_note: str
    batch: ModeBatch

    def mode(self, key: str) -> Mode | None:
        """The mode with this key, or None."""
        for m in self.modes:
            if m.key == key:
                return m
        return None


_STABILITY = {-1: "stable", 0: "neutral", 1: "UNSTABLE"}


def _mode_at(batch: ModeBatch, slot: int, key: str, name: str, pair: bool) -> Mode:
    m = batch.metrics
    z = complex(m.eigenvalue[0, slot])
    if pair:
        z = complex(z.real, abs(z.imag))
        roots = (z, z.conjugate())
    else:
        roots = (z,)
    return Mode(
        key=key,
        name=name,
        roots=roots,
        eigenvalue=z,
        oscillatory=bool(m.omega_d[0, slot] > 0),
        sigma=float(m.sigma[0, slot]),
        omega_d=float(m.omega_d[0, slot]),
        omega_n=float(m.omega_n[0, slot]),
        zeta=float(m.zeta[0, slot]),
        time_constant=float(m.time_constant[0, slot]),
        time_to_half=float(m.time_to_half[0, slot]),
        time_to_double=float(m.time_to_double[0, slot]),
        period=float(m.period[0, slot]),
        cycles=float(m.cycles[0, slot]),
        stability=_STABILITY[int(m.stability[0, slot])],
        phi_beta=float(m.phi_beta[0, slot]),
    )


def _modes(batch: ModeBatch) -> tuple[Mode, ...]:
    c = batch.classes
    out: list[Mode] = []
    if c.has_spiral_roll[0]:
        out += [_mode_at(batch, 0, "spiral", "spiral", False)]
        out += [_mode_at(batch, 1, "roll", "roll subsidence", False)]
    if c.has_roll_spiral[0]:
        if c.merged_roll_spiral[0]:
            out.append(_mode_at(batch, 0, "roll_spiral", "roll-spiral (double real root)", False))
        else:
            out.append(_mode_at(batch, 0, "roll_spiral", "coupled roll-spiral", True))
    if c.dutch_roll_oscillatory[0]:
        out.append(_mode_at(batch, 2, "dutch_roll", "dutch roll", True))
    elif c.critical_dutch_roll[0]:
        out.append(_mode_at(batch, 2, "dutch_roll", "dutch roll (critically damped)", False))
    elif c.dutch_roll_real[0]:
        out.append(
            _mode_at(batch, 2, "dutch_roll_slow", "dutch roll, slow root (overdamped)", False)
        )
        out.append(
            _mode_at(batch, 3, "dutch_roll_fast", "dutch roll, fast root (overdamped)", False)
        )
    if not out:  # nothing named: every real root and every pair, unnamed
        k = 0
        for slot in range(4):
            z = complex(c.roots[0, slot])
            if z.imag < 0:
                continue
            k += 1
            pair = z.imag > 0
            what = "complex pair" if pair else "real root"
            out.append(_mode_at(batch, slot, f"root_{k}", f"{what} {k} (not named)", pair))
    return tuple(out)


def _err(approx: float, full: float | None) -> float | None:
    if full is None or not np.isfinite(full) or full == 0 or not np.isfinite(approx):
        return None
    return float(100.0 * (approx - full) / abs(full))


def _comparisons(batch: ModeBatch, modes: tuple[Mode, ...]) -> tuple[ApproxComparison, ...]:
    by = {m.key: m for m in modes}
    spiral, roll, dr = by.get("spiral"), by.get("roll"), by.get("dutch_roll")
    dr_osc = dr if dr is not None and dr.oscillatory else None
    u, p = batch.uncoupled, batch.primed

    def val(a: Approximations, k: str):
        return getattr(a, k)[0]

    def row(key, quantity, symbol, unit, f, full, ref):
        vu, vp = float(f(u)), float(f(p))
        return ApproxComparison(
            key, quantity, symbol, unit, vu, vp, full, _err(vu, full), _err(vp, full), ref
        )

    def full_of(m: Mode | None, attr: str) -> float | None:
        return None if m is None else float(getattr(m, attr))

    s61, s62, s63 = "note 001 §6.1", "note 001 §6.2", "note 001 §6.3"
    rows = [
        row(
            "roll",
            "roll root",
            "s = l_p",
            "1/s",
            lambda a: val(a, "roll"),
            full_of(roll, "sigma"),
            s61,
        ),
        row(
            "roll_gain",
            "roll gain",
            "-l_δa/l_p",
            "1/s",
            lambda a: val(a, "roll_gain"),
            None,
            s61,
        ),
        row("Q_pr", "Q_pr", "l_p n_r - l_r n_p", "1/s^2", lambda a: val(a, "Q_pr"), None, s62),
        row(
            "Q_pbeta", "Q_pβ", "l_p n_β - l_β n_p", "1/s^3", lambda a: val(a, "Q_pbeta"), None, s62
        ),
        row(
            "Q_rbeta", "Q_rβ", "l_r n_β - l_β n_r", "1/s^3", lambda a: val(a, "Q_rbeta"), None, s62
        ),
        row(
            "W_factor",
            "W/V",
            "1 + (Y_β/V) Q_pr/Q_pβ",
            "",
            lambda a: val(a, "W_factor"),
            None,
            s62,
        ),
        row("W", "W", "V + Y_β Q_pr/Q_pβ", "m/s", lambda a: val(a, "W"), None, s62),
        row(
            "spiral",
            "spiral root",
            "a = -(g/W) Q_rβ/Q_pβ",
            "1/s",
            lambda a: val(a, "spiral"),
            full_of(spiral, "sigma"),
            s62,
        ),
        row(
            "omega_0",
            "DR ω_0",
            "sqrt(n_β)",
            "rad/s",
            lambda a: val(a, "omega_0"),
            full_of(dr_osc, "omega_n"),
            s63,
        ),
        row(
            "xi",
            "DR ξ",
            "-n_r/(2 sqrt(n_β))",
            "",
            lambda a: val(a, "xi"),
            full_of(dr_osc, "zeta"),
            s63,
        ),
        row(
            "dutch_roll_u",
            "DR u",
            "n_r/2",
            "1/s",
            lambda a: val(a, "dutch_roll").real,
            full_of(dr_osc, "sigma"),
            s63,
        ),
        row(
            "dutch_roll_v",
            "DR v",
            "sqrt(n_β - n_r²/4)",
            "rad/s",
            lambda a: val(a, "dutch_roll").imag,
            full_of(dr_osc, "omega_d"),
            s63,
        ),
        row(
            "dutch_roll_period",
            "DR period",
            "2π/v",
            "s",
            lambda a: val(a, "dutch_roll_period"),
            full_of(dr_osc, "period"),
            s63,
        ),
        row(
            "cubic_roll",
            "roll (cubic)",
            "3-state cubic",
            "1/s",
            lambda a: val(a, "cubic_roll"),
            full_of(roll, "sigma"),
            s63,
        ),
        row(
            "cubic_dutch_roll_u",
            "DR u (cubic)",
            "3-state cubic",
            "1/s",
            lambda a: val(a, "cubic_dutch_roll").real,
            full_of(dr_osc, "sigma"),
            s63,
        ),
        row(
            "cubic_dutch_roll_v",
            "DR v (cubic)",
            "3-state cubic",
            "rad/s",
            lambda a: val(a, "cubic_dutch_roll").imag,
            full_of(dr_osc, "omega_d"),
            s63,
        ),
    ]
    return tuple(rows)


def _g(x: float) -> str:
    return f"{x + 0.0:.5g}"  # + 0.0: no "-0"


def _spiral_criterion(terms: PolynomialTerms, modes: tuple[Mode, ...]) -> SpiralCriterion:
    q = float(terms.Q_rbeta)
    a4 = float(terms.A4)
    grav = float(terms.A4_gravity)
    pitch = float(terms.A4_pitch_rate)
    spiral = next((m for m in modes if m.key == "spiral"), None)
    predicts = q < 0
    head = (
        f"spiral criterion of the approximation (note 001 §6.2): Q_rβ = l_r n_β - l_β n_r = "
        f"{_g(q)} {'<' if q < 0 else '>='} 0, which predicts a "
        f"{'stable' if predicts else 'divergent'} spiral. "
    )
    exact = (
        f"Exactly, A4 = -(g/V) T_β + q_e tanθ_e (A_β + (Y_β/V) Q_pr) = {_g(grav)} + "
        f"({_g(pitch)}) = {_g(a4)}"
    )
    if spiral is None:
        return SpiralCriterion(
            q,
            predicts,
            a4,
            grav,
            pitch,
            float(terms.T_beta),
            None,
            None,
            None,
            head + exact + "; there is no separate spiral root to judge.",
        )
    stable = spiral.stability == "stable"
    root = f"the spiral root is {spiral.sigma:+.5g} ({spiral.stability})"
    if spiral.stability == "neutral":
        return SpiralCriterion(
            q,
            predicts,
            a4,
            grav,
            pitch,
            float(terms.T_beta),
            spiral.eigenvalue,
            False,
            None,
            head
            + exact
            + f"; {root}: A4 is zero to rounding, so neither Q_rβ nor the sign of A4 decides the "
            "spiral (the sign of a rounding error means nothing).",
        )
    agrees = stable == predicts
    if agrees:
        tail = (
            f"; {root}, as predicted. Q_rβ is only the approximation: A4 = a b ω_D², so with a "
            "decaying roll root the spiral is stable exactly when A4 > 0 (at q_e = 0, T_β < 0)."
        )
    else:
        # A4 is the product of the four roots: another unstable real root flips its sign
        others = [m for m in modes if m.key != "spiral" and not m.oscillatory and m.sigma > 0]
        if len(others) % 2 == 1:
            why = (
                f"another real root is unstable too ({', '.join(m.name for m in others)}), and A4 "
                "is the product of the four roots, so its sign is not the spiral's"
            )
        elif abs(pitch) > abs(grav) and np.sign(pitch) == np.sign(a4):
            why = "the q_e tanθ_e part of A4 dominates"
        else:
            why = "T_β = Q_rβ cosθ_e - Q_pβ sinθ_e, not Q_rβ, sets the sign of A4"
        tail = (
            f"; yet {root}: {why}. Q_rβ is only the approximation (it drops q_e and takes "
            "φ' = p); judging the spiral by it would mislabel it."
        )
    return SpiralCriterion(
        q,
        predicts,
        a4,
        grav,
        pitch,
        float(terms.T_beta),
        spiral.eigenvalue,
        stable,
        agrees,
        head + exact + tail,
    )


def _verdict(modes: tuple[Mode, ...]) -> Verdict:
    groups: dict[str, list[str]] = {"stable": [], "neutral": [], "UNSTABLE": []}
    details: list[str] = []
    for m in modes:
        groups[m.stability].append(m.name)
        if m.stability == "UNSTABLE":
            details.append(f"{m.name}: time to double {m.time_to_double:.3g} s")
    parts = []
    if groups["UNSTABLE"]:
        parts.append("UNSTABLE: " + "; ".join(details))
    if groups["neutral"]:
        parts.append("neutral: " + ", ".join(groups["neutral"]))
    if groups["stable"]:
        parts.append("stable: " + ", ".join(groups["stable"]))
    text = (
        ("all modes stable: " + ", ".join(groups["stable"]))
        if not (groups["UNSTABLE"] or groups["neutral"])
        else " | ".join(parts)
    )
    return Verdict(
        tuple(groups["stable"]), tuple(groups["neutral"]), tuple(groups["UNSTABLE"]), text
    )


def _handling(batch: ModeBatch, aircraft_class, category):
    """HandlingQualities of point 0 (through handling.lateral_levels), and a note."""
    from . import handling as hq

    if aircraft_class is None and category is None:
        return None, (
            "handling qualities not graded: no MIL-F-8785C class and category (give them in the "
            "aircraft file's handling section or with --class and --category)"
        )
    if aircraft_class is None or category is None:
        missing = "class" if aircraft_class is None else "category"
        raise InputError(
            f"MIL-F-8785C grading needs both a class and a category (the {missing} is missing)"
        )
    cls, cat = hq.normalise_class(aircraft_class), hq.normalise_category(category)
    v = {k: x[0] for k, x in _graded_values(batch).items()}
    kwargs: dict = {}
    extra: list = []
    notes: list[str] = []
    if v["dr_ok"]:
        kwargs["dutch_roll"] = (float(v["dr_zeta"]), float(v["dr_omega"]), float(v["dr_pb"]))
        if batch.classes.dutch_roll_real[0]:
            notes.append(
                "overdamped dutch roll graded with omega_nd = sqrt(s1 s2), "
                "zeta_d = -(s1 + s2)/(2 omega_nd) and the larger |phi/beta| of the two roots"
            )
    elif v["dr_present"]:
        extra.append(
            hq.Requirement(
                name="dutch roll",
                symbol="zeta_d, omega_nd",
                unit="",
                value=float("nan"),
                kind="min",
                bounds=(None, None, None),
                level=None,
                reference="MIL-F-8785C 3.3.1.1, Table VI",
                note="overdamped dutch roll with a non-negative real root (s1 s2 <= 0): no "
                "natural frequency, divergent in yaw; worse than Level 3",
            )
        )
    if v["sr"]:
        kwargs["roll_time_constant"] = float(v["tau"])
        kwargs["spiral_time_to_double"] = float(v["t2"])
    if v["rs_ok"]:
        kwargs["roll_spiral"] = (float(v["rs_zeta"]), float(v["rs_omega"]))
    elif v["rs"]:
        extra.append(
            hq.Requirement(
                name="roll-spiral zeta*omega",
                symbol="zeta_RS*omega_RS",
                unit="rad/s",
                value=0.0,
                kind="min",
                bounds=(0.5, 0.3, 0.15),
                level=None,
                reference="MIL-F-8785C 3.3.1.4",
                note="roll-spiral double root at zero: not gradable, taken as worse than Level 3",
            )
        )
    if not kwargs and not extra:
        return None, (
            "handling qualities not graded: the roots could not be named as modes ("
            + batch.pattern(0).kind
            + ")"
        )
    if kwargs:
        hqr = hq.lateral_levels(cls, cat, **kwargs)
    else:
        hqr = hq.HandlingQualities(cls, cat, (), 1, ())
    reqs = hqr.requirements + tuple(extra)
    levels = [r.level for r in reqs]
    overall = None if any(lv is None for lv in levels) else max(levels)
    missing = []
    if not v["dr_present"]:
        missing.append("dutch roll")
    if not (v["sr"] or v["rs"]):
        missing.append("roll and spiral")
    if missing:
        notes.append("not graded (modes not named): " + ", ".join(missing))
    result = hq.HandlingQualities(cls, cat, reqs, overall, hqr.notes + tuple(notes))
    return result, "; ".join(notes)


def analyse_modes(d, *, aircraft_class: str | None = None, category: str | None = None):
    """Lateral-directional modes of one flight condition.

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

    Returns
    -------
    ModeAnalysis

    Raises
    ------
    AnalysisError
        Non-finite state matrix, or closed-form polynomial disagreeing with det(sI - A).
    InputError
        Bad class or category, or only one of them given, or array-valued derivatives (use
        :func:`analyse_modes_batch`).

    References
    ----------
    note 001 §6 (approximations), §7 (state equation, closed-form A1..A4, the modes and
    T_1/2); docs/model.md §3 and R3-R8; MIL-F-8785C 3.3.1.1-3.3.1.4.
    """
    if np.asarray(d.state_matrix()).shape != (4, 4):
        raise InputError("analyse_modes takes one condition; use analyse_modes_batch for arrays")
    batch = analyse_modes_batch(d)
    modes = _modes(batch)
    terms = PolynomialTerms(
        *(float(getattr(batch.polynomial, k)[0]) for k in PolynomialTerms.__dataclass_fields__)
    )

    def one(a: Approximations) -> Approximations:
        vals = {}
        for k in Approximations.__dataclass_fields__:
            x = getattr(a, k)
            vals[k] = x if k == "basis" else (complex(x[0]) if np.iscomplexobj(x) else float(x[0]))
        return Approximations(**vals)

    handling, note = _handling(batch, aircraft_class, category)
    return ModeAnalysis(
        derivatives=d,
        state_matrix=batch.state_matrix[0].copy(),
        polynomial=terms,
        numeric_coefficients=tuple(float(x) for x in batch.numeric_coefficients[0]),
        polynomial_error=tuple(float(x) for x in batch.polynomial_error[0]),
        pattern=batch.pattern(0),
        modes=modes,
        uncoupled=one(batch.uncoupled),
        primed=one(batch.primed),
        comparisons=_comparisons(batch, modes),
        spiral_criterion=_spiral_criterion(terms, modes),
        verdict=_verdict(modes),
        handling=handling,
        handling_note=note,
        batch=batch,
    )
