"""The aircraft model: frozen dataclasses, SI units and radians, one internal convention.

Whatever form an aircraft file uses (coefficients on ``l`` or on ``b``, per rad or per deg,
body or stability axes, primed or unprimed dimensional derivatives), the loader converts it once
into an :class:`Aircraft` with

* inertias in **body axes** (x forward, y right, z down), ``Ixz`` as in the notes
  (``I_x p' - I_xz r' = L``);
* lateral coefficients :class:`LateralAero` **per rad**, moments referred to the reference length
  ``l`` and rates normalised by ``p l / V`` and ``r l / V`` (the notes' convention, docs/model.md
  §1);
* the notes' control signs: ``delta_a > 0`` is stick to the left (``Cl_delta_a < 0``),
  ``delta_r > 0`` is left pedal (``Cn_delta_r < 0``).

A derivative-level file (the Mirage of note 001 gives only dimensional derivatives) is converted to
the same coefficients referred to its geometry, or, when the file gives none, to a unit reference
``S = 1 m^2``, ``l = 1 m`` (then ``Cl_beta`` is ``L_beta / q`` in m^3, and so on); the flag
:attr:`Geometry.unit_reference` says so.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

AERO_KEYS = (
    "CY_beta",
    "CY_delta_a",
    "CY_delta_r",
    "Cl_beta",
    "Cl_p",
    "Cl_r",
    "Cl_delta_a",
    "Cl_delta_r",
    "Cn_beta",
    "Cn_p",
    "Cn_r",
    "Cn_delta_a",
    "Cn_delta_r",
)


@dataclass(frozen=True)
class Geometry:
    """Reference geometry.

    Attributes
    ----------
    S : float
        Reference area [m^2].
    l : float
        Reference length of the lateral coefficients [m] (the notes' ``l``).
    b, c : float or None
        Span and mean chord [m], when given.
    unit_reference : bool
        True when the file gave no geometry and the coefficients are referred to S = 1 m^2,
        l = 1 m (derivative-level files).
    """

    S: float
    l: float
    b: float | None = None
    c: float | None = None
    unit_reference: bool = False


@dataclass(frozen=True)
class MassProperties:
    """Mass and inertias in body axes.

    Attributes
    ----------
    m : float
        Mass [kg].
    Ix, Iy, Iz : float
        Moments of inertia about the body axes [kg*m^2].
    Ixz : float
        Product of inertia [kg*m^2], sign as in ``I_x p' - I_xz r' = L`` (note 001 §7).
    """

    m: float
    Ix: float
    Iy: float
    Iz: float
    Ixz: float = 0.0


@dataclass(frozen=True)
class LateralAero:
    """Lateral aerodynamic coefficients, body axes, per rad, l-normalised rates, notes' signs.

    Rate derivatives are per unit of the non-dimensional rates ``p l / V`` and ``r l / V``.
    The model has no ``CY_p``, ``CY_r`` (docs/model.md §1).
    """

    CY_beta: float
    CY_delta_a: float
    CY_delta_r: float
    Cl_beta: float
    Cl_p: float
    Cl_r: float
    Cl_delta_a: float
    Cl_delta_r: float
    Cn_beta: float
    Cn_p: float
    Cn_r: float
    Cn_delta_a: float
    Cn_delta_r: float


@dataclass(frozen=True)
class LiftModel:
    """What the longitudinal trim at a load factor needs.

    ``CL = CL0 + CL_alpha * alpha``; drag ``CD = CD0 + k CL^2`` when ``CD0`` is given; the thrust
    line at ``alpha + thrust_angle`` to the velocity (the notes' ``alpha_F``). Trim at the lowest
    point of a pull-up (gamma = 0): ``L + F sin(alpha + alpha_F) = n m g``,
    ``F cos(alpha + alpha_F) = D`` (note 001, fictitious aircraft; docs/reference-cases.md, case
    R8). Without drag data
    the thrust is not modelled and ``L = n m g``.

    Attributes
    ----------
    CL0 : float
        Lift coefficient at zero alpha [-].
    CL_alpha : float
        Lift-curve slope [1/rad].
    CD0, k : float or None
        Drag polar [-]; None when the file gives no drag.
    thrust_angle : float
        Angle of the thrust line to the body reference, alpha_F [rad].
    fitted : bool
        True when the lift curve was fitted from a stated trim alpha (derivative-level files).
    """

    CL0: float
    CL_alpha: float
    CD0: float | None = None
    k: float = 0.0
    thrust_angle: float = 0.0
    fitted: bool = False


@dataclass(frozen=True)
class ControlLimits:
    """Maximum control deflections |delta_a|, |delta_r| [rad]; None when not given."""

    delta_a: float | None = None
    delta_r: float | None = None


@dataclass(frozen=True)
class HandlingSpec:
    """MIL-F-8785C aircraft class (I, II-C, II-L, III, IV) and flight-phase category (A, B, C)."""

    aircraft_class: str | None = None
    category: str | None = None


@dataclass(frozen=True)
class ConditionSpec:
    """A flight condition as stated (before the atmosphere and trim are applied).

    Any field may be None; :func:`flightmech.condition.resolve_condition` fills what it can and
    reports what is missing.

    Attributes
    ----------
    altitude : float or None
        Geopotential (pressure) altitude [m].
    mach : float or None
        Mach number [-].
    speed : float or None
        True airspeed [m/s].
    density : float or None
        Air density [kg/m^3], overriding the atmosphere.
    speed_of_sound : float or None
        Speed of sound [m/s], overriding the atmosphere.
    alpha : float or None
        Angle of attack at the reference point [rad]; trimmed when None.
    theta : float or None
        Pitch angle [rad]; equal to alpha (gamma = 0) when None.
    load_factor : float
        Load factor n [-] (1: level flight; n != 1: lowest point of a pull-up or push-over).
    g : float
        Acceleration of gravity [m/s^2].
    thrust : float or None
        Thrust [N] stated as an input (echoed; used only when the lift model has no drag).
    """

    altitude: float | None = None
    mach: float | None = None
    speed: float | None = None
    density: float | None = None
    speed_of_sound: float | None = None
    alpha: float | None = None
    theta: float | None = None
    load_factor: float = 1.0
    g: float = 9.80665
    thrust: float | None = None

    def updated(self, **changes: float | None) -> ConditionSpec:
        """Return a copy with the given fields replaced (None values are ignored)."""
        return replace(self, **{k: v for k, v in changes.items() if v is not None})


@dataclass(frozen=True)
class Conventions:
    """The conventions the file declared (echoed in outputs); the model itself is converted."""

    form: str = "coefficients"  # "coefficients" or "derivatives"
    rate_normalisation: str = "l/V"  # "l/V" or "b/2V"
    angle_basis: str = "per_rad"  # "per_rad" or "per_deg"
    inertia_axes: str = "body"  # "body" or "stability"
    aero_axes: str = "body"
    stability_alpha: float | None = None  # [rad]
    aileron: str = "stick_left"  # meaning of delta_a > 0 in the file
    rudder: str = "left_pedal"  # meaning of delta_r > 0 in the file
    primed: bool | None = None  # derivative-level files: primed (Ixz-coupled) or per unit inertia


@dataclass(frozen=True)
class Provenance:
    """Where one resolved value came from (for ``fm check``)."""

    path: str
    value: float | str
    unit: str
    text: str
    line: int = 0
    note: str = ""


@dataclass(frozen=True)
class Aircraft:
    """A complete aircraft model, in the internal convention (see the module docstring)."""

    name: str
    geometry: Geometry
    mass: MassProperties
    aero: LateralAero
    lift: LiftModel | None
    condition: ConditionSpec
    description: str = ""
    source: str = ""
    limits: ControlLimits = field(default_factory=ControlLimits)
    handling: HandlingSpec = field(default_factory=HandlingSpec)
    conventions: Conventions = field(default_factory=Conventions)
    provenance: tuple[Provenance, ...] = ()
    origin: str = ""

    def with_condition(self, condition: ConditionSpec) -> Aircraft:
        """Return a copy flying at another default condition."""
        return replace(self, condition=condition)


def aero_from_mapping(values: dict[str, float]) -> LateralAero:
    """Build :class:`LateralAero` from a mapping with all :data:`AERO_KEYS`."""
    return LateralAero(**{k: float(values[k]) for k in AERO_KEYS})


def field_names(cls: type) -> tuple[str, ...]:
    """Names of the fields of a dataclass, in order."""
    return tuple(f.name for f in fields(cls))
