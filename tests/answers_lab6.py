"""The right answers of Lab 6 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

import dataclasses

import vdm
from vdm import ride, roads
from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]


def answers(student: str) -> dict[str, float]:
    """The wheel load with two rear passengers by moments about the rear axle, and the pothole, bump-stop and
    skyhook rides the exercises name (the car as it is: its own static wheel load)."""
    data = student_data(student)
    car = data.vehicle
    front, rear, wheelbase = car.front, car.rear, car.wheelbase
    passenger = data.pick("lab6 rear passenger mass [kg]", 60, 100, 5)
    behind = data.pick("lab6 rear passengers behind the CG [m]", 0.70, 1.10, 0.05)
    # moments about the rear axle: the passengers' arm is l_t - a
    front_axle = (car.mass * rear.cg_distance + 2 * passenger * (rear.cg_distance - behind)) * G / wheelbase
    wheel_load = car.mass * G * rear.cg_distance / wheelbase / 2 + front.unsprung_mass * G
    pothole = vdm.simulate(car, roads.pothole(0.06, 0.6, 5.0), data.speed, 2.0)
    stopped = dataclasses.replace(
        car, front=dataclasses.replace(front, bump_stop=vdm.Stop(0.020, 10 * front.spring_stiffness))
    )
    bump = vdm.simulate(stopped, roads.bump(0.05, 0.5, 5.0), data.speed, 2.0)
    compression = -bump.get("front_suspension_deflection").min()
    skyhook = vdm.simulate(car, roads.iso8608("C"), data.speed, 10.0, controller=vdm.active.skyhook(2000))
    return {
        "q1": front_axle / 2 + front.unsprung_mass * G,
        "q2": wheel_load - pothole.get("front_tire_force").max(),
        "q3": 10 * front.spring_stiffness * (compression - 0.020),
        "q4": ride.time_measures(skyhook, car).comfort,
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", 1 / G, "not a mass in kilograms"),
    ("q2", -1, "the sign"),
    ("q3", 2, "per wheel or per axle?"),
    ("q4", 1.1, "none of the usual slips"),
]
