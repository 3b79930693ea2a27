"""The right answers of Lab 5 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

from statistics import NormalDist

from vdm import ride, roads
from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]


def answers(student: str) -> dict[str, float]:
    data = student_data(student)
    car = data.vehicle
    analysis = ride.random_response(car, roads.iso8608("C"), data.speed)
    holding = ride.road_holding(analysis, car)
    # Exercise 2 by hand: the static front wheel load by the lever rule, per wheel, with the wheel's own weight,
    # and the Gaussian P = Phi(-N0 / sigma) solved for sigma
    probability = data.pick("lab5 lift-off probability", 0.0001, 0.0010, 0.0001)
    wheel_load = car.mass * G * car.rear.cg_distance / car.wheelbase / 2 + car.front.unsprung_mass * G
    return {
        "q1": ride.weighted_rms(analysis, car),
        "q2": wheel_load / NormalDist().inv_cdf(1 - probability),
        "q3": holding.front.lift_off_probability,
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", 1.1, "none of the usual slips"),
    ("q2", 2, "per wheel or per axle?"),
    ("q3", 100, "not a percentage"),
]
