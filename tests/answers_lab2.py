"""The right answers of Lab 2 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

import math

from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]


def two_dof_nodes(car) -> tuple[float, float]:
    """Nodes [m, + forward of the CG] of the lower and higher body mode of the 2-DOF bounce-pitch model, in closed form.

    Body (m_v, J_v) on the axles' ride rates K = 2 k_s k_t / (k_s + k_t), massless wheels, no damping:
    K - omega^2 M = [[K_d + K_t - m w2, K_d l_d - K_t l_t], [K_d l_d - K_t l_t, K_d l_d^2 + K_t l_t^2 - J w2]];
    w2 = (alpha + gamma) / 2 -/+ sqrt(((alpha - gamma) / 2)^2 + beta^2 m / J) with alpha = (K_d + K_t) / m,
    beta = (K_d l_d - K_t l_t) / m, gamma = (K_d l_d^2 + K_t l_t^2) / J; the first row gives y_v / theta =
    -beta / (alpha - w2), so x = -y_v / theta = beta / (alpha - w2).
    """
    front, rear = car.front, car.rear
    rate_front, rate_rear = (
        2 * axle.spring_stiffness * axle.tire_stiffness / (axle.spring_stiffness + axle.tire_stiffness)
        for axle in (front, rear)
    )
    a, b, m, inertia = front.cg_distance, rear.cg_distance, car.mass, car.pitch_inertia
    alpha = (rate_front + rate_rear) / m
    beta = (rate_front * a - rate_rear * b) / m
    gamma = (rate_front * a**2 + rate_rear * b**2) / inertia
    root = math.sqrt(((alpha - gamma) / 2) ** 2 + beta**2 * m / inertia)
    return tuple(beta / (alpha - w2) for w2 in ((alpha + gamma) / 2 - root, (alpha + gamma) / 2 + root))


def answers(student: str) -> dict[str, float]:
    data = student_data(student)
    car = data.vehicle
    front, rear, wheelbase = car.front, car.rear, car.wheelbase
    front_sprung = car.mass * rear.cg_distance / wheelbase / 2
    target = data.pick("lab2 target ride frequency [Hz]", 1.00, 1.30, 0.01)
    rate = (2 * math.pi * target) ** 2 * front_sprung  # the ride rate the target needs [N/m]
    return {
        "q1": two_dof_nodes(car)[0],
        "q2": car.mass * front.cg_distance * rear.cg_distance,
        "q3": rate * front.tire_stiffness / (front.tire_stiffness - rate),  # spring in series with the tyre gives it
        "q4": math.sqrt((front.spring_stiffness + front.tire_stiffness) / front.unsprung_mass) / (2 * math.pi),
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", -1, "the sign"),
    ("q2", 1.1, "none of the usual slips"),
    ("q3", 1e-3, "newtons or kilonewtons?"),
    ("q4", 0.5, "per wheel or per axle?"),
]
