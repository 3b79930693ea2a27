"""The right answers of Lab 3 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

import math

import numpy as np

import vdm
from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]


def answers(student: str) -> dict[str, float]:
    data = student_data(student)
    car = data.vehicle
    front, rear, wheelbase = car.front, car.rear, car.wheelbase
    front_sprung = car.mass * rear.cg_distance / wheelbase / 2
    modes = vdm.modal_analysis(car)
    fine = vdm.frequency_response(car, np.linspace(5.0, 15.0, 40_001))
    zeta = data.pick("lab3 target damping ratio", 0.20, 0.40, 0.01)
    return {
        "q1": 3.6 * 2 * modes.natural_frequency_hz[0] * wheelbase,  # f L / V = 1/2 [km/h]
        "q2": fine.peaks("front_wheel")[-1],
        "q3": front.damping / (2 * math.sqrt(front.spring_stiffness * front_sprung)),
        "q4": 2 * zeta * math.sqrt(front.spring_stiffness * front_sprung),
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", 1 / 3.6, "kilometres per hour or metres per second?"),
    ("q2", 2 * math.pi, "hertz or radians per second?"),
    ("q3", 2, "the 2 is missing"),
    ("q4", 1 / (2 * math.pi), "with omega_n in rad/s, not f_n in Hz"),
]
