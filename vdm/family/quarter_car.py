"""The quarter car: one corner's sprung and unsprung mass, the first ride model every course teaches."""

from __future__ import annotations

import dataclasses

from ..parameters import Stop
from ..validation import non_negative, positive
from .assembly import Corner, assemble
from .description import Contact, Coordinate, ModelDescription
from .seat import Seat

__all__ = ["QuarterCar"]


@dataclasses.dataclass(frozen=True)
class QuarterCar:
    """Two masses, ``body`` on the suspension and ``wheel`` on the tyre (2 DOF; 3 with a seat).

    Coordinates ``q = [body, wheel]`` [m], up positive from static equilibrium. The equations are the
    half car's eq. (7) and the body's share of eq. (5) for one corner::

        m_s body''  = -k_s (body - wheel) - c_s (body' - wheel')
        m_u wheel'' =  k_s (body - wheel) + c_s (body' - wheel') - k_t (wheel - u)

    Parameters
    ----------
    sprung_mass : float
        Body mass carried by this corner [kg], > 0.
    unsprung_mass : float
        Wheel, hub and brake [kg], > 0.
    spring_stiffness, tire_stiffness : float
        [N/m], > 0.
    damping : float
        [N s/m], >= 0 (the bump value when ``damping_rebound`` is set).
    damping_rebound, bump_stop, rebound_stop, tire_lift_off :
        The nonlinear options of :class:`vdm.Axle`, with the same meaning and units.
    seat : Seat, optional
        A seat on the body (its ``x``, ``y`` are ignored: the quarter car's body is one point).
    """

    sprung_mass: float
    unsprung_mass: float
    spring_stiffness: float
    damping: float
    tire_stiffness: float
    damping_rebound: float | None = None
    bump_stop: Stop | None = None
    rebound_stop: Stop | None = None
    tire_lift_off: bool = False
    seat: Seat | None = None

    def __post_init__(self):
        owner = "QuarterCar"
        object.__setattr__(self, "sprung_mass", positive(f"{owner}.sprung_mass", self.sprung_mass, "kg"))
        object.__setattr__(self, "unsprung_mass", positive(f"{owner}.unsprung_mass", self.unsprung_mass, "kg"))
        for name in ("spring_stiffness", "tire_stiffness"):
            object.__setattr__(self, name, positive(f"{owner}.{name}", getattr(self, name), "N/m"))
        object.__setattr__(self, "damping", non_negative(f"{owner}.damping", self.damping, "N s/m"))
        if self.damping_rebound is not None:
            object.__setattr__(
                self, "damping_rebound", non_negative(f"{owner}.damping_rebound", self.damping_rebound, "N s/m")
            )
        for name in ("bump_stop", "rebound_stop"):
            stop = getattr(self, name)
            if stop is not None and not isinstance(stop, Stop):
                raise TypeError(f"{owner}.{name} must be a vdm.Stop or None, got {type(stop).__name__}")
        if not isinstance(self.tire_lift_off, bool):
            raise TypeError(f"{owner}.tire_lift_off must be True or False, got {self.tire_lift_off!r}")
        if self.seat is not None and not isinstance(self.seat, Seat):
            raise TypeError(f"{owner}.seat must be a vdm.Seat or None, got {type(self.seat).__name__}")

    def description(self) -> ModelDescription:
        """The model's matrices, contact and outputs (:mod:`vdm.family.assembly`)."""
        coordinates = [
            Coordinate("body", "m", "sprung mass, up positive"),
            Coordinate("wheel", "m", "unsprung mass, up positive"),
        ]
        corner = Corner(Contact("", 0.0, 0.0), 1, self.spring_stiffness, self.damping, self.tire_stiffness)
        return assemble(
            "quarter car",
            coordinates,
            [self.sprung_mass, self.unsprung_mass],
            lambda x, y: [1.0, 0.0],
            [corner],
            patterns=[("bounce", [1, 0]), ("wheel hop", [0, 1])],
            seat=self.seat,
        )
