"""The outputs every response offers, as linear maps of the model's motion.

Each output is ``y = C_q q + C_v q' + D u`` with ``q = [y_v, theta, y_rd, y_rt]``
and ``u = [y_pd, y_pt]`` (see :mod:`vdm.model`). Signs follow the paper:

- suspension deflection ``y_sd - y_rd`` (front) and ``y_st - y_rt`` (rear) [m]:
  positive when the suspension **extends** (eq. 12, 13 without the damper);
- tyre force ``k_d (y_rd - y_pd)`` per wheel [N] (eq. 10, 11): positive when the
  tyre extends, i.e. a negative value is extra load on the road;
- suspension force ``k_sd (y_sd - y_rd) + c_sd (y_sd' - y_rd')`` per wheel [N]
  (eq. 12, 13): positive when the suspension is in tension (extending).

Forces are per wheel and dynamic (static preload excluded).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .parameters import Vehicle

__all__ = ["OUTPUT_NAMES", "QUANTITIES", "OutputMap", "output_map", "check_output", "check_quantity"]

#: Every output name, in display order.
OUTPUT_NAMES = (
    "body",
    "pitch",
    "front_body",
    "rear_body",
    "front_wheel",
    "rear_wheel",
    "front_road",
    "rear_road",
    "front_suspension_deflection",
    "rear_suspension_deflection",
    "front_tire_force",
    "rear_tire_force",
    "front_suspension_force",
    "rear_suspension_force",
)

#: Quantities a kinematic output can be asked for; forces only take "displacement".
QUANTITIES = ("displacement", "velocity", "acceleration")

#: Forces: only their value ("displacement" quantity) is offered.
FORCE_OUTPUTS = frozenset(name for name in OUTPUT_NAMES if name.endswith("_force"))

#: Outputs that are the road input itself (velocity needs the road's slope).
ROAD_OUTPUTS = frozenset({"front_road", "rear_road"})

_BASE_UNITS = {"pitch": "rad"}


def unit(name: str, quantity: str = "displacement") -> str:
    """SI unit of an output, e.g. ``unit("pitch", "velocity") == "rad/s"``."""
    check_output(name)
    check_quantity(name, quantity)
    if name in FORCE_OUTPUTS:
        return "N"
    base = _BASE_UNITS.get(name, "m")
    return {"displacement": base, "velocity": f"{base}/s", "acceleration": f"{base}/s^2"}[quantity]


def check_output(name: str) -> None:
    """Raise ``ValueError`` if ``name`` is not an output name."""
    if name not in OUTPUT_NAMES:
        raise ValueError(f"unknown output {name!r}; allowed: {', '.join(OUTPUT_NAMES)}")


def check_quantity(name: str, quantity: str) -> None:
    """Raise ``ValueError`` for an unknown quantity or a force asked for a rate."""
    if quantity not in QUANTITIES:
        raise ValueError(f"unknown quantity {quantity!r}; allowed: {', '.join(QUANTITIES)}")
    if name in FORCE_OUTPUTS and quantity != "displacement":
        raise ValueError(
            f"output {name!r} is a force: only quantity='displacement' (its value in N) "
            f"is offered, got {quantity!r}"
        )


@dataclasses.dataclass(frozen=True)
class OutputMap:
    """Rows of ``C_q`` (n, 4), ``C_v`` (n, 4) and ``D`` (n, 2), one per output name."""

    names: tuple[str, ...]
    position: np.ndarray
    velocity: np.ndarray
    road: np.ndarray

    def index(self, name: str) -> int:
        check_output(name)
        return self.names.index(name)


def output_map(vehicle: Vehicle) -> OutputMap:
    """The matrices of every output in :data:`OUTPUT_NAMES` for ``vehicle``."""
    l_d, l_t = vehicle.front.cg_distance, vehicle.rear.cg_distance
    front_deflection = np.array([1.0, l_d, -1.0, 0.0])  # y_sd - y_rd, eq. (1)
    rear_deflection = np.array([1.0, -l_t, 0.0, -1.0])  # y_st - y_rt, eq. (2)
    k_front, k_rear = vehicle.front.spring_stiffness, vehicle.rear.spring_stiffness
    c_front, c_rear = vehicle.front.damping, vehicle.rear.damping
    kt_front, kt_rear = vehicle.front.tire_stiffness, vehicle.rear.tire_stiffness
    zero4, zero2 = np.zeros(4), np.zeros(2)
    rows = {
        # name: (C_q, C_v, D)
        "body": ([1, 0, 0, 0], zero4, zero2),
        "pitch": ([0, 1, 0, 0], zero4, zero2),
        "front_body": ([1, l_d, 0, 0], zero4, zero2),
        "rear_body": ([1, -l_t, 0, 0], zero4, zero2),
        "front_wheel": ([0, 0, 1, 0], zero4, zero2),
        "rear_wheel": ([0, 0, 0, 1], zero4, zero2),
        "front_road": (zero4, zero4, [1, 0]),
        "rear_road": (zero4, zero4, [0, 1]),
        "front_suspension_deflection": (front_deflection, zero4, zero2),
        "rear_suspension_deflection": (rear_deflection, zero4, zero2),
        "front_tire_force": ([0, 0, kt_front, 0], zero4, [-kt_front, 0]),  # eq. (10)
        "rear_tire_force": ([0, 0, 0, kt_rear], zero4, [0, -kt_rear]),  # eq. (11)
        "front_suspension_force": (k_front * front_deflection, c_front * front_deflection, zero2),  # eq. (12)
        "rear_suspension_force": (k_rear * rear_deflection, c_rear * rear_deflection, zero2),  # eq. (13)
    }
    columns = [np.array([row[i] for row in rows.values()], dtype=float) for i in range(3)]
    for array in columns:
        array.setflags(write=False)
    return OutputMap(tuple(rows), *columns)
