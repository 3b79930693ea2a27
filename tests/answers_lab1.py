"""The right answers of Lab 1 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]


def answers(student: str) -> dict[str, float]:
    """Moments about the axles with the luggage behind the rear axle, the spring centre, series springs."""
    data = student_data(student)
    car = data.vehicle
    front, rear, wheelbase = car.front, car.rear, car.wheelbase
    boot = data.pick("lab1 boot load [kg]", 40, 100, 5)
    behind = data.pick("lab1 boot load behind the rear axle [m]", 0.60, 1.00, 0.05)
    # moments about the rear axle: the front axle carries (m_v l_t - m_b e) g / L
    front_axle_load = (car.mass * rear.cg_distance - boot * behind) * G / wheelbase
    # moments about the front axle: the rear axle carries (m_v l_d + m_b (L + e)) g / L
    rear_axle_load = (car.mass * front.cg_distance + boot * (wheelbase + behind)) * G / wheelbase
    rear_tyre_load = rear_axle_load / 2 + rear.unsprung_mass * G
    # K_12 = 2 (k_sd l_d - k_st l_t) = 0 with l_t = L - l_d
    centre = rear.spring_stiffness * wheelbase / (front.spring_stiffness + rear.spring_stiffness)
    passenger_share = 80 * G * rear.cg_distance / wheelbase / 2
    return {
        "q1": 1000 * front_axle_load / 2 / front.spring_stiffness,
        "q2": 1000 * rear_tyre_load / rear.tire_stiffness,
        "q3": centre,
        "q4": 1000 * passenger_share * (1 / front.spring_stiffness + 1 / front.tire_stiffness),
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", 2, "per wheel or per axle?"),
    ("q2", 1.1, "none of the usual slips"),
    ("q3", 1000, "millimetres or metres?"),
    ("q4", 1e-3, "millimetres or metres?"),
]
