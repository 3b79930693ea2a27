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


def axle_rates(car, series: bool = True) -> tuple[float, float]:
    """The front and rear axle rates [N/m]: two wheels, each spring and tyre in series (``series=False``: springs only)."""
    return tuple(
        2
        * (
            a.spring_stiffness * a.tire_stiffness / (a.spring_stiffness + a.tire_stiffness)
            if series
            else a.spring_stiffness
        )
        for a in (car.front, car.rear)
    )


def target_node(data) -> float:
    """Exercise 1's x* [m, + forward]: the drawn offset beyond (+) or inside (-) the axle on the spring centre's side
    (the side of the sign of K_12 = K_d l_d - K_t l_t, where the lower mode's node always lies)."""
    car = data.vehicle
    offset = data.pick("lab2 node offset from the axle [m]", -0.45, 0.45, 0.30)
    front, rear = axle_rates(car)
    ahead = front * car.front.cg_distance - rear * car.rear.cg_distance > 0
    return car.front.cg_distance + offset if ahead else -(car.rear.cg_distance + offset)


def inertia_for_node(car, node: float, series: bool = True) -> float:
    """The pitch inertia [kg m^2] for which ``node`` is a node of a body mode of the 2-DOF model, by hand.

    Mode shape y_v = -x theta: row 1 of K q = omega^2 M q gives omega^2 = (K_11 x - K_12) / (m_v x), row 2
    J_v = (K_22 - K_12 x) / omega^2.
    """
    front, rear = axle_rates(car, series)
    a, b = car.front.cg_distance, car.rear.cg_distance
    k11, k12, k22 = front + rear, front * a - rear * b, front * a**2 + rear * b**2
    omega2 = (k11 * node - k12) / (car.mass * node)
    return (k22 - k12 * node) / omega2


def answers(student: str) -> dict[str, float]:
    data = student_data(student)
    car = data.vehicle
    front, rear, wheelbase = car.front, car.rear, car.wheelbase
    front_sprung = car.mass * rear.cg_distance / wheelbase / 2
    target = data.pick("lab2 target ride frequency [Hz]", 1.00, 1.30, 0.01)
    rate = (2 * math.pi * target) ** 2 * front_sprung  # the ride rate the target needs [N/m]
    hop = data.pick("lab2 target wheel-hop frequency [Hz]", 8.0, 12.0, 0.1)
    return {
        "q1": inertia_for_node(car, target_node(data)),
        "q2": car.mass * front.cg_distance * rear.cg_distance,
        "q3": rate * front.tire_stiffness / (front.tire_stiffness - rate),  # spring in series with the tyre gives it
        "q4": (2 * math.pi * hop) ** 2 * front.unsprung_mass - front.spring_stiffness,  # k_t = omega^2 m_u - k_s
    }


# (question, factor applied to the right answer, words the feedback must hold)
def _sign_slip(student: str) -> float:
    """J_v(-x*) / J_v(x*) for ``student``: the factor that hands in x* with the wrong sign."""
    data = student_data(student)
    node = target_node(data)
    return inertia_for_node(data.vehicle, -node) / inertia_for_node(data.vehicle, node)


SLIPS = [
    ("q1", _sign_slip("slips"), "the sign"),
    ("q2", 1.1, "none of the usual slips"),
    ("q3", 1e-3, "newtons or kilonewtons?"),
    ("q4", 2.0, "per wheel or per axle?"),
]
