"""Vehicle parameters: the inputs of the paper's "Vehicle" screen (Fig. 3, Table I).

Two frozen dataclasses, validated when they are built:

- :class:`Axle` holds one axle's geometry and its **per-wheel** (per-corner)
  spring, damper, tyre and unsprung mass, as a spec sheet gives them, plus how
  many wheels the axle carries.
- :class:`Vehicle` holds the sprung body (mass, pitch inertia) and its two axles.

Everything is in SI units (kg, kg m^2, m, N/m, N s/m). Vary a design with
:func:`dataclasses.replace`; nothing is ever clamped or defaulted silently.
"""

from __future__ import annotations

import dataclasses
import json
from typing import Any

from .validation import non_negative, positive, whole_number

__all__ = ["Axle", "Vehicle"]

#: Version tag written into saved designs, checked on load.
FORMAT = "vdm.vehicle/1"


def _check_positive(owner: str, name: str, value: Any, unit: str) -> float:
    return positive(f"{owner}.{name}", value, unit)


def _check_non_negative(owner: str, name: str, value: Any, unit: str) -> float:
    return non_negative(f"{owner}.{name}", value, unit)


@dataclasses.dataclass(frozen=True)
class Axle:
    """One axle of the pitch-plane model, with per-wheel suspension and tyre.

    The model lumps an axle's wheels into one: its per-axle stiffness,
    damping and unsprung mass are the per-wheel values times ``wheels``
    (see :attr:`axle_spring_stiffness` and friends).

    Parameters
    ----------
    cg_distance : float
        Horizontal distance from the body's centre of gravity to this axle
        [m], > 0 (the paper's ``l_d`` for the front axle, ``l_t`` for the rear).
    unsprung_mass : float
        Unsprung (wheel, hub, brake, part of the links) mass **per wheel**
        [kg], > 0 (the paper's ``m_d``, ``m_t`` divided by ``wheels``).
    spring_stiffness : float
        Suspension spring rate **per wheel**, at the wheel [N/m], > 0.
    damping : float
        Viscous damping coefficient of the damper **per wheel**, at the
        wheel [N s/m], >= 0 (0 gives an undamped suspension).
    tire_stiffness : float
        Vertical tyre stiffness **per wheel** [N/m], > 0.
    tire_radius : float
        Undeformed tyre radius [m], > 0 (the paper's ``r_d``, ``r_r``, eq. 14).
    spring_free_height : float
        Free (unloaded) height of the suspension [m], > 0 (the paper's
        ``s_d``, ``s_r``, eq. 14). Used for drawing and static heights only.
    wheels : int
        Number of wheels the axle carries, a positive integer (2 for a car
        axle, 1 for a motorcycle).

    Raises
    ------
    TypeError
        A field is not a real number (``wheels``: not an integer).
    ValueError
        A field is not finite or outside its allowed range; the message
        names the field, the value and the range.
    """

    cg_distance: float
    unsprung_mass: float
    spring_stiffness: float
    damping: float
    tire_stiffness: float
    tire_radius: float
    spring_free_height: float
    wheels: int = 2

    #: Unit of every field, as saved in JSON files.
    UNITS = {
        "cg_distance": "m",
        "unsprung_mass": "kg per wheel",
        "spring_stiffness": "N/m per wheel",
        "damping": "N s/m per wheel",
        "tire_stiffness": "N/m per wheel",
        "tire_radius": "m",
        "spring_free_height": "m",
        "wheels": "count",
    }

    def __post_init__(self) -> None:
        owner = "Axle"
        for name in ("cg_distance", "tire_radius", "spring_free_height"):
            object.__setattr__(
                self, name, _check_positive(owner, name, getattr(self, name), "m")
            )
        object.__setattr__(
            self,
            "unsprung_mass",
            _check_positive(owner, "unsprung_mass", self.unsprung_mass, "kg"),
        )
        for name in ("spring_stiffness", "tire_stiffness"):
            object.__setattr__(
                self, name, _check_positive(owner, name, getattr(self, name), "N/m")
            )
        object.__setattr__(
            self, "damping", _check_non_negative(owner, "damping", self.damping, "N s/m")
        )
        # 2.0 from a JSON file or a slider is fine; 2.5 is not
        object.__setattr__(self, "wheels", whole_number("Axle.wheels", self.wheels, lower=1))

    # Per-axle (lumped) values used by the model: per-wheel value x wheels.
    @property
    def axle_unsprung_mass(self) -> float:
        """Unsprung mass of the whole axle [kg] (the paper's ``m_d`` or ``m_t``)."""
        return self.unsprung_mass * self.wheels

    @property
    def axle_spring_stiffness(self) -> float:
        """Spring rate of the whole axle [N/m] (the paper's ``k_sd`` or ``k_st``)."""
        return self.spring_stiffness * self.wheels

    @property
    def axle_damping(self) -> float:
        """Damping of the whole axle [N s/m] (the paper's ``c_sd`` or ``c_st``)."""
        return self.damping * self.wheels

    @property
    def axle_tire_stiffness(self) -> float:
        """Tyre stiffness of the whole axle [N/m] (the paper's ``k_d`` or ``k_t``)."""
        return self.tire_stiffness * self.wheels

    def to_dict(self) -> dict[str, float | int]:
        """Fields as a plain dict (SI units, see :attr:`UNITS`)."""
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Vehicle:
    """The two-axle vehicle of the paper's 4-DOF pitch-plane model (Fig. 1).

    Parameters
    ----------
    mass : float
        Whole sprung (body) mass [kg], > 0 (the paper's ``m_v``).
    pitch_inertia : float
        Pitch moment of inertia of the whole body about its centre of
        gravity [kg m^2], > 0 (the paper's ``J_v``).
    front, rear : Axle
        The front and rear axles; ``front.cg_distance`` is the paper's
        ``l_d``, ``rear.cg_distance`` its ``l_t``.

    Raises
    ------
    TypeError
        ``mass`` or ``pitch_inertia`` is not a real number, or an axle is
        not an :class:`Axle`.
    ValueError
        ``mass`` or ``pitch_inertia`` is not finite or not > 0.
    """

    mass: float
    pitch_inertia: float
    front: Axle
    rear: Axle

    UNITS = {"mass": "kg", "pitch_inertia": "kg m^2"}

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", _check_positive("Vehicle", "mass", self.mass, "kg"))
        object.__setattr__(
            self,
            "pitch_inertia",
            _check_positive("Vehicle", "pitch_inertia", self.pitch_inertia, "kg m^2"),
        )
        for name in ("front", "rear"):
            axle = getattr(self, name)
            if not isinstance(axle, Axle):
                raise TypeError(
                    f"Vehicle.{name} must be an Axle, got {type(axle).__name__}"
                )

    @property
    def wheelbase(self) -> float:
        """Distance between the axles, ``l_d + l_t`` [m]."""
        return self.front.cg_distance + self.rear.cg_distance

    # ----------------------------------------------------------------- JSON
    def to_dict(self) -> dict[str, Any]:
        """The design as a JSON-ready dict.

        SI units throughout; the ``"units"`` entry documents them and is
        ignored on load. Per-wheel values are per wheel, as in :class:`Axle`.
        """
        return {
            "format": FORMAT,
            "mass": self.mass,
            "pitch_inertia": self.pitch_inertia,
            "front": self.front.to_dict(),
            "rear": self.rear.to_dict(),
            "units": {**self.UNITS, "front/rear": dict(Axle.UNITS)},
        }

    @classmethod
    def from_dict(cls, data: Any) -> "Vehicle":
        """Build a vehicle from :meth:`to_dict` output.

        Raises
        ------
        ValueError
            A key is missing or unknown, or the format tag is not ``vdm.vehicle/1``;
            also any field validation error (see :class:`Axle`, :class:`Vehicle`).
        TypeError
            ``data`` or an axle entry is not a dict, or a value is not a number.
        """
        if not isinstance(data, dict):
            raise TypeError(f"a vehicle must be a JSON object, got {type(data).__name__}")
        fmt = data.get("format", FORMAT)
        if fmt != FORMAT:
            raise ValueError(f"unknown vehicle format {fmt!r}; expected {FORMAT!r}")
        body = {k: v for k, v in data.items() if k not in ("format", "units")}
        _check_keys("vehicle", body, {"mass", "pitch_inertia", "front", "rear"}, set())
        axles = {}
        for name in ("front", "rear"):
            entry = body[name]
            if not isinstance(entry, dict):
                raise TypeError(f"vehicle.{name} must be a JSON object, got {type(entry).__name__}")
            fields = {f.name for f in dataclasses.fields(Axle)}
            _check_keys(f"vehicle.{name}", entry, fields - {"wheels"}, {"wheels"})
            axles[name] = Axle(**entry)
        return cls(mass=body["mass"], pitch_inertia=body["pitch_inertia"], **axles)

    def to_json(self, indent: int = 2) -> str:
        """The design as a JSON string (see :meth:`to_dict`)."""
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_json(cls, text: str | bytes) -> "Vehicle":
        """Build a vehicle from a JSON string; malformed JSON raises ``ValueError``."""
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise ValueError(f"not valid JSON: {error}") from None
        return cls.from_dict(data)


def _check_keys(where: str, data: dict, required: set[str], optional: set[str]) -> None:
    missing = sorted(required - data.keys())
    unknown = sorted(data.keys() - required - optional)
    if missing:
        raise ValueError(f"{where} is missing {', '.join(missing)}")
    if unknown:
        raise ValueError(
            f"{where} has unknown field(s) {', '.join(unknown)}; "
            f"allowed: {', '.join(sorted(required | optional))}"
        )
