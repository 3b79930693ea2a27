"""A driver's seat: the seat and its occupant as one mass on a spring and a damper on the floor."""

from __future__ import annotations

import dataclasses

from ..validation import non_negative, positive, real

__all__ = ["Seat"]


@dataclasses.dataclass(frozen=True)
class Seat:
    """Seat plus occupant as one mass ``mass`` on a cushion (``stiffness``, ``damping``) at ``(x, y)`` on the floor.

    The one-mass seat model of ride-comfort studies (e.g. the seat-occupant model behind ISO 10326-1's SEAT
    value): the floor under the seat moves with the body, the cushion carries the mass.

    Parameters
    ----------
    mass : float
        Seat and occupant [kg], > 0 (a seat of about 15 kg and the part of the occupant it carries).
    stiffness : float
        Cushion stiffness [N/m], > 0.
    damping : float
        Cushion damping [N s/m], >= 0.
    x : float
        Position forward of the body's centre of gravity [m] (negative: behind it).
    y : float
        Position to the left of the centre line [m] (ISO 8855 axes; a left-hand-drive driver sits at y > 0);
        ignored by the single-track models, whose body does not roll.
    """

    mass: float
    stiffness: float
    damping: float
    x: float
    y: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "mass", positive("Seat.mass", self.mass, "kg"))
        object.__setattr__(self, "stiffness", positive("Seat.stiffness", self.stiffness, "N/m"))
        object.__setattr__(self, "damping", non_negative("Seat.damping", self.damping, "N s/m"))
        object.__setattr__(self, "x", real("Seat.x", self.x, unit="m"))
        object.__setattr__(self, "y", real("Seat.y", self.y, unit="m"))

    def check_within(self, owner: str, front: float, rear: float, half_width: float | None = None) -> None:
        """Raise ``ValueError`` unless the seat is on the floor: ``-rear <= x <= front`` and ``|y| <= half_width`` [m]."""
        if not -rear <= self.x <= front:
            raise ValueError(
                f"{owner}.seat.x must lie on the body between the axles, {-rear:g} to {front:g} m from the CG, got {self.x:g} m"
            )
        if half_width is not None and abs(self.y) > half_width:
            raise ValueError(
                f"{owner}.seat.y must lie on the body within the track, -{half_width:g} to {half_width:g} m, got {self.y:g} m"
            )
