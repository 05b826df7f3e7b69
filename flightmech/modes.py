"""Lateral-directional modes: characteristic polynomial, roots named robustly, mode figures.

The root-naming part (this section) is used by the transfer-function and response modules too.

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
note 001 §7 (the three modes of the 4th-order characteristic equation: a large negative real root
for the roll, a real root near zero for the spiral, a complex pair for the dutch roll);
MODEL.md §3 (a robust tool must not assume the pattern).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InputError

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
    note 001 §7 (naming of the roots); MODEL.md §3.
    """
    lam = np.asarray(roots, dtype=complex)
    if lam.ndim != 2 or lam.shape[1] != 4:
        raise ValueError(f"roots must have shape (N, 4), got {lam.shape}")
    n = lam.shape[0]
    shapes_used = share is not None
    sh = np.zeros(lam.shape) if share is None else np.asarray(share, dtype=float)
    scale = np.max(np.abs(lam), axis=1)
    tol = REAL_TOL * np.where(scale > 0, scale, 1.0)
    isreal = np.abs(lam.imag) <= tol[:, None]
    snapped = np.where(isreal, lam.real + 0j, lam)
    nreal = isreal.sum(axis=1)
    upper = ~isreal & (lam.imag > 0)
    lower = ~isreal & (lam.imag < 0)
    absl = np.abs(snapped)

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
    ordered = np.take_along_axis(snapped, slots, axis=1)

    named = (base_kind != UNCLASSIFIED) & (base_kind != MIXED)
    group_real = named & ((base_kind == STANDARD) | ((base_kind == FOUR_REAL) & shapes_used))
    group_pair = named & ((base_kind == ROLL_SPIRAL_PAIR) | (base_kind == RS_OVERDAMPED))
    dr_osc = named & ((base_kind == STANDARD) | (base_kind == ROLL_SPIRAL_PAIR))
    dr_real = named & ((base_kind == RS_OVERDAMPED) | ((base_kind == FOUR_REAL) & shapes_used))

    def same(i: int, j: int) -> np.ndarray:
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
    note 001 §7; MODEL.md §3.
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
