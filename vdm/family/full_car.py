"""The full car: bounce, pitch and roll of the body on four corners, with anti-roll bars (7 DOF; 8 with a seat).

Coordinates ``q = [body, pitch, roll, front_left_wheel, front_right_wheel,
rear_left_wheel, rear_right_wheel]``, from static equilibrium:

- ``body`` [m] at the centre of gravity, up positive;
- ``pitch`` [rad], nose up positive (the paper's sign, Fig. 1);
- ``roll`` [rad], positive when the left side rises (a right-hand rotation about the forward x
  axis, ISO 8855, whose y axis points left);
- the four wheels [m], up positive.

The body point at ``x`` forward of the CG and ``y`` to its left is at
``body + x pitch + y roll`` (small angles: eq. 1-2 with the roll term).
The corners are at ``(+l_d, +t_f/2)``, ``(+l_d, -t_f/2)``, ``(-l_t, +t_r/2)``,
``(-l_t, -t_r/2)``; each is a per-wheel suspension and tyre
(:mod:`vdm.family.assembly`). An anti-roll bar of rate ``k_b`` [N m/rad] resists
the axle's relative roll, the angle ``(d_left - d_right) / t`` between body and
axle (``d`` the suspension deflections, ``t`` the track): it stores
``V = k_b ((d_left - d_right) / t)^2 / 2``, so ``K += (k_b / t^2) a^T a`` with
``a`` the row of ``d_left - d_right``. Seen at one wheel, a bar adds ``k_b / t^2``
[N/m] against the other wheel's opposite motion.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..parameters import Axle, Vehicle
from ..validation import non_negative, positive
from .assembly import Corner, assemble
from .description import Contact, Coordinate, ModelDescription, spring_matrix
from .seat import Seat

__all__ = ["FullCar"]

WHEELS = ("front_left", "front_right", "rear_left", "rear_right")


@dataclasses.dataclass(frozen=True)
class FullCar:
    """A two-axle car with roll: the body's bounce, pitch and roll and four wheels.

    Parameters
    ----------
    mass : float
        Body (sprung) mass [kg], > 0.
    pitch_inertia, roll_inertia : float
        Body moments of inertia about the CG [kg m^2], > 0.
    front, rear : vdm.Axle
        Per-wheel values of each axle, which must carry two wheels (``wheels=2``).
    front_track, rear_track : float
        Distance between the axle's wheel centres [m], > 0.
    front_anti_roll, rear_anti_roll : float
        Anti-roll bar rate [N m/rad of the axle's relative roll], >= 0 (default 0: none).
    seat : Seat, optional
        A seat on the floor at ``(seat.x, seat.y)``, which must lie between the axles and within the
        narrower track.
    """

    mass: float
    pitch_inertia: float
    roll_inertia: float
    front: Axle
    rear: Axle
    front_track: float
    rear_track: float
    front_anti_roll: float = 0.0
    rear_anti_roll: float = 0.0
    seat: Seat | None = None

    def __post_init__(self):
        owner = "FullCar"
        object.__setattr__(self, "mass", positive(f"{owner}.mass", self.mass, "kg"))
        for name in ("pitch_inertia", "roll_inertia"):
            object.__setattr__(self, name, positive(f"{owner}.{name}", getattr(self, name), "kg m^2"))
        for name in ("front", "rear"):
            axle = getattr(self, name)
            if not isinstance(axle, Axle):
                raise TypeError(f"{owner}.{name} must be a vdm.Axle, got {type(axle).__name__}")
            if axle.wheels != 2:
                raise ValueError(f"{owner}.{name}.wheels must be 2 (a left and a right wheel), got {axle.wheels}")
        for name in ("front_track", "rear_track"):
            object.__setattr__(self, name, positive(f"{owner}.{name}", getattr(self, name), "m"))
        for name in ("front_anti_roll", "rear_anti_roll"):
            object.__setattr__(self, name, non_negative(f"{owner}.{name}", getattr(self, name), "N m/rad"))
        if self.seat is not None:
            if not isinstance(self.seat, Seat):
                raise TypeError(f"{owner}.seat must be a vdm.Seat or None, got {type(self.seat).__name__}")
            self.seat.check_within(
                owner, self.front.cg_distance, self.rear.cg_distance, min(self.front_track, self.rear_track) / 2
            )

    @classmethod
    def from_vehicle(
        cls,
        vehicle: Vehicle,
        roll_inertia: float,
        front_track: float,
        rear_track: float,
        front_anti_roll: float = 0.0,
        rear_anti_roll: float = 0.0,
        seat: Seat | None = None,
    ) -> FullCar:
        """The half car ``vehicle`` given a width: its per-wheel values on a left and a right wheel of each axle."""
        return cls(
            vehicle.mass,
            vehicle.pitch_inertia,
            roll_inertia,
            vehicle.front,
            vehicle.rear,
            front_track,
            rear_track,
            front_anti_roll,
            rear_anti_roll,
            seat,
        )

    @property
    def wheelbase(self) -> float:
        """``l_d + l_t`` [m]."""
        return self.front.cg_distance + self.rear.cg_distance

    def description(self) -> ModelDescription:
        """The model's matrices, contacts and outputs (module docstring)."""
        l_d, l_t = self.front.cg_distance, self.rear.cg_distance
        half_f, half_r = self.front_track / 2, self.rear_track / 2
        coordinates = [
            Coordinate("body", "m", "body bounce at the centre of gravity, up positive"),
            Coordinate("pitch", "rad", "body pitch, nose up positive"),
            Coordinate("roll", "rad", "body roll, left side up positive (ISO 8855)"),
        ] + [Coordinate(f"{w}_wheel", "m", f"{w.replace('_', ' ')} wheel, up positive") for w in WHEELS]
        positions = [(l_d, half_f), (l_d, -half_f), (-l_t, half_r), (-l_t, -half_r)]
        axles = [self.front, self.front, self.rear, self.rear]
        corners = [
            Corner(Contact(name, x, y), 3 + k, axle.spring_stiffness, axle.damping, axle.tire_stiffness)
            for k, (name, (x, y), axle) in enumerate(zip(WHEELS, positions, axles, strict=True))
        ]

        def body_point(x, y):
            return [1.0, x, y, 0.0, 0.0, 0.0, 0.0]

        bars = np.zeros((7, 7))
        for rate, track, left, right in (
            (self.front_anti_roll, self.front_track, 0, 1),
            (self.rear_anti_roll, self.rear_track, 2, 3),
        ):
            stretch = [np.array(body_point(*positions[k])) - np.eye(7)[3 + k] for k in (left, right)]
            bars += spring_matrix(stretch[0] - stretch[1], rate / track**2)
        return assemble(
            "full car",
            coordinates,
            [self.mass, self.pitch_inertia, self.roll_inertia]
            + [self.front.unsprung_mass] * 2
            + [self.rear.unsprung_mass] * 2,
            body_point,
            corners,
            extra_stiffness=bars,
            patterns=[
                ("bounce", [1, 0, 0, 0, 0, 0, 0]),
                ("pitch", [0, 1, 0, 0, 0, 0, 0]),
                ("roll", [0, 0, 1, 0, 0, 0, 0]),
                ("front wheel hop in phase", [0, 0, 0, 1, 1, 0, 0]),
                ("front wheel hop out of phase", [0, 0, 0, 1, -1, 0, 0]),
                ("rear wheel hop in phase", [0, 0, 0, 0, 0, 1, 1]),
                ("rear wheel hop out of phase", [0, 0, 0, 0, 0, 1, -1]),
            ],
            seat=self.seat,
        )
