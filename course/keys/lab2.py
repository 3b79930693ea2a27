"""Answer keys of Lab 2 (natural frequencies and modes): the pitch inertia for a node of the 2-DOF model, Olley's
dynamic index, a spring for a ride frequency, a tyre for a wheel-hop frequency."""

import dataclasses
import math

import numpy as np
import scipy.linalg
import scipy.optimize

import vdm
from vdm.grading import verdict

NODE_OFFSET = ("lab2 node offset from the axle [m]", -0.45, 0.45, 0.30)
"""Exercise 1's per-student draw, as the lab draws it: ``data.pick(*NODE_OFFSET)``, + beyond the axle, - inside it."""

TARGET_RIDE_FREQUENCY = ("lab2 target ride frequency [Hz]", 1.00, 1.30, 0.01)
"""Exercise 3's per-student target, as the lab draws it: ``data.pick(*TARGET_RIDE_FREQUENCY)``."""

TARGET_WHEEL_HOP_FREQUENCY = ("lab2 target wheel-hop frequency [Hz]", 8.0, 12.0, 0.1)
"""Exercise 4's per-student target, as the lab draws it: ``data.pick(*TARGET_WHEEL_HOP_FREQUENCY)``."""


def _series(axle):
    """Ride rate per wheel [N/m]: the suspension spring and the tyre in series."""
    return axle.spring_stiffness * axle.tire_stiffness / (axle.spring_stiffness + axle.tire_stiffness)


def target_node(data):
    """Exercise 1's node x* [m, + forward of the CG], as the lab prints it.

    The lower body mode's node lies on the side of the spring centre (x_1 = K_12 / (K_11 - m_v omega_1^2) with
    omega_1^2 < K_11 / m_v, so its sign is K_12's): x* is the drawn offset beyond (+) or inside (-) the axle on
    that side, never at the axle itself (where J_v = m_v l_d l_t, Exercise 2's answer).
    """
    car = data.vehicle
    offset = data.pick(*NODE_OFFSET)
    front, rear = (axle.wheels * _series(axle) for axle in (car.front, car.rear))
    if front * car.front.cg_distance > rear * car.rear.cg_distance:  # K_12 > 0: spring centre ahead of the CG
        return car.front.cg_distance + offset
    return -(car.rear.cg_distance + offset)


def _two_dof_nodes(car, rate=_series):
    """Nodes [m, + forward] of the lower and the higher body mode of the 2-DOF bounce-pitch model.

    The body (m_v, J_v) on one rate per axle, ``wheels * rate(axle)``, at l_d ahead of and l_t behind
    the CG; massless wheels, no damping. Solved numerically (scipy's symmetric-definite eigensolver).
    """
    front, rear = (axle.wheels * rate(axle) for axle in (car.front, car.rear))
    a, b = car.front.cg_distance, car.rear.cg_distance
    stiffness = np.array([[front + rear, front * a - rear * b], [front * a - rear * b, front * a**2 + rear * b**2]])
    _, shapes = scipy.linalg.eigh(stiffness, np.diag([car.mass, car.pitch_inertia]))
    return tuple(-shapes[0, k] / shapes[1, k] for k in range(2))  # x = -y_v / theta, lower mode first


def _inertia_for_node(car, node, mode=0, rate=_series, nodes=_two_dof_nodes):
    """The pitch inertia [kg m^2] that puts the node of body mode ``mode`` (0 lower, 1 higher) at ``node``, else None.

    A root search on the eigensolver's node over J_v (not the closed form the lab asks the students for), in
    0.2-5 times m_v l_d l_t.
    """
    unit = car.mass * car.front.cg_distance * car.rear.cg_distance

    def miss(inertia):
        return nodes(dataclasses.replace(car, pitch_inertia=inertia), rate)[mode] - node

    try:
        return scipy.optimize.brentq(miss, 0.2 * unit, 5 * unit, xtol=1e-9 * unit, rtol=1e-12)
    except ValueError:  # no sign change: no such inertia in the range
        return None


def _vdm_node(car, rate=None):
    """vdm's 4-DOF node of mode 1 (wheels and dampers included) [m]."""
    return (vdm.modal_analysis(car).node_position[0],)


def inertia_for_node(data, answer):
    """Exercise 1: the pitch inertia J_v [kg m^2] that puts the node of the LOWER body mode of the 2-DOF model at x*.

    Tolerance 0.5 %: the data and x* are exact, and four-figure working at every step lands within 0.16 % (600
    students). Slips: x* with the wrong sign (the J_v that puts -x* at a node: the HIGHER mode's, as the lower
    mode's node is on the spring centre's side; the same value as K_12 with its sign flipped); the springs without
    the tyres in series (the tyre scales both rates nearly alike: J_v moves by at most 5 %, and for about three cars
    in five by less than the tolerance, where it is not told apart); the lever arms swapped; Exercise 2's
    m_v l_d l_t (right only for a node at an axle, which x* never is; for the cars whose spring centre lies within
    4 cm of the CG, about one in twenty, J_v lies that close to it whatever x*, and passes); the J_v that puts vdm's
    4-DOF node at x* (a root search on ``vdm.modal_analysis``: within 0.5 % for about nine cars in ten, where it
    passes, named elsewhere). A slip within 1 % (twice the tolerance) of the answer is left out: an answer within
    the tolerance is then never nearer a slip than the answer (so right working always passes). Rates per wheel instead of per axle scale K and leave
    J_v = (K_22 - K_12 x) / omega^2 exactly where it is: no slip, the per-wheel unit slips are left out.
    """
    car = data.vehicle
    node = target_node(data)
    expected = _inertia_for_node(car, node)
    a, b = car.front.cg_distance, car.rear.cg_distance
    swapped = dataclasses.replace(
        car, front=dataclasses.replace(car.front, cg_distance=b), rear=dataclasses.replace(car.rear, cg_distance=a)
    )
    slips = [
        (_inertia_for_node(car, -node, mode=1), "the sign: x* is + forward of the CG (y_v = -x theta)."),
        (
            _inertia_for_node(car, node, rate=lambda axle: axle.spring_stiffness),
            "the tyre is in series with the spring: each wheel's ride rate is k_s k_t / (k_s + k_t).",
        ),
        (
            _inertia_for_node(swapped, node),
            "l_d is the front lever arm, l_t the rear one: K_12 = (front rate) l_d - (rear rate) l_t.",
        ),
        (car.mass * a * b, "m_v l_d l_t (DI = 1) puts the nodes at the axles; x* is not at an axle."),
        (
            _inertia_for_node(car, node, nodes=_vdm_node),
            "that J_v puts vdm's 4-DOF node (wheels and dampers included) at x*; the exercise asks for the 2-DOF model.",
        ),
    ]
    return verdict(
        answer,
        expected,
        "kg m^2",
        0.005,
        slips=[(value, hint) for value, hint in slips if value is not None and abs(value / expected - 1) > 0.01],
        per_wheel=False,
    )


def inertia_for_unit_index(data, answer):
    """Exercise 2: the pitch inertia that makes DI = J_v / (m_v l_d l_t) = 1 [kg m^2].

    Tolerance 0.5 %: the product of exact data moves one for one with each; 0.5 % still tells (L/2)^2
    apart wherever it differs by more (l_d below about 1.32 m). No wheels enter m_v l_d l_t, so no per-wheel slip
    can double or halve it: the per-wheel unit slips are left out.
    """
    car = data.vehicle
    expected = car.mass * car.front.cg_distance * car.rear.cg_distance
    return verdict(
        answer,
        expected,
        "kg m^2",
        0.005,
        slips=[
            (car.mass * car.wheelbase**2 / 4, "DI uses the product l_d l_t, not (L/2)^2."),
            (car.front.cg_distance * car.rear.cg_distance, "k^2 = J_v / m_v: multiply by the mass."),
        ],
        per_wheel=False,
    )


def spring_for_ride_frequency(data, answer):
    """Exercise 3: the front suspension spring per wheel [N/m] that gives the student's target front ride frequency.

    K_r = (2 pi f)^2 m_s with m_s = m_v l_t / L / 2, and the spring in series with the tyre:
    1 / k_s = 1 / K_r - 1 / k_t. Tolerance 0.5 %: k_s moves 2 k_t / (k_t - K_r) <= 2.7 times as fast as
    f, so four-figure working lands within 0.15 %; the nearest slip (the lever arms swapped) is at least 3.9 % off.
    """
    car = data.vehicle
    front = car.front
    target = data.pick(*TARGET_RIDE_FREQUENCY)

    def spring(sprung, omega):
        return 1 / (1 / (omega**2 * sprung) - 1 / front.tire_stiffness)

    sprung = car.mass * car.rear.cg_distance / car.wheelbase / front.wheels
    omega = 2 * math.pi * target
    return verdict(
        answer,
        spring(sprung, omega),
        "N/m",
        0.005,
        slips=[
            (omega**2 * sprung, "the tyre is in series with the spring: the ride rate is k_s k_t / (k_s + k_t)."),
            (spring(front.wheels * sprung, omega), "each axle has two wheels: per wheel or per axle?"),
            (
                spring(car.mass * car.front.cg_distance / car.wheelbase / front.wheels, omega),
                "the front wheel carries m_v l_t / L / 2: the lever arm of the OTHER axle.",
            ),
            (spring(sprung, target), "hertz or radians per second? The rate is omega^2 m_s with omega = 2 pi f."),
        ],
    )


def tyre_for_wheel_hop(data, answer):
    """Exercise 4: the front tyre stiffness per wheel k_d [N/m] that puts the front wheel-hop frequency (body held
    still) at the student's target: k_d = (2 pi f)^2 m_d - k_sd.

    Tolerance 0.5 %: the data and the target are exact; k_d moves 2 (k_d + k_sd) / k_d <= 2.43 times as fast as f, and
    four-figure working lands within 0.06 %; the nearest slip (the spring left out, k_sd / k_d >= 4.5 % off) is
    told apart. Slips: the suspension spring left out ((2 pi f)^2 m_d), f in Hz for omega (f^2 m_d - k_sd), Table
    I's 40 kg wheel, per axle (x 2, a unit slip), kN (a unit slip).
    """
    front = data.vehicle.front
    omega = 2 * math.pi * data.pick(*TARGET_WHEEL_HOP_FREQUENCY)
    expected = omega**2 * front.unsprung_mass - front.spring_stiffness
    return verdict(
        answer,
        expected,
        "N/m",
        0.005,
        slips=[
            (
                omega**2 * front.unsprung_mass,
                "with the body held still the wheel sits between BOTH springs: k_s + k_t = omega^2 m_u.",
            ),
            (
                (omega / (2 * math.pi)) ** 2 * front.unsprung_mass - front.spring_stiffness,
                "hertz or radians per second? omega = 2 pi f.",
            ),
            (
                omega**2 * 40.0 - front.spring_stiffness,
                "the wheel's mass: vdm's paper car has 50 kg per wheel (Table I prints 40 kg).",
            ),
        ],
    )


KEYS = {
    "lab2-q1-test": inertia_for_node,
    "lab2-q2-test": inertia_for_unit_index,
    "lab2-q3-test": spring_for_ride_frequency,
    "lab2-q4-test": tyre_for_wheel_hop,
}
