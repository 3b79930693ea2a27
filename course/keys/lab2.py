"""Answer keys of Lab 2 (natural frequencies and modes): the 2-DOF node, Olley's dynamic index, a spring for a ride
frequency, wheel hop."""

import math

import numpy as np
import scipy.linalg

import vdm
from vdm.grading import verdict

TARGET_RIDE_FREQUENCY = ("lab2 target ride frequency [Hz]", 1.00, 1.30, 0.01)
"""Exercise 3's per-student target, as the lab draws it: ``data.pick(*TARGET_RIDE_FREQUENCY)``."""


def _series(axle):
    """Ride rate per wheel [N/m]: the suspension spring and the tyre in series."""
    return axle.spring_stiffness * axle.tire_stiffness / (axle.spring_stiffness + axle.tire_stiffness)


def _two_dof_nodes(car, rate=_series):
    """Nodes [m, + forward] of the lower and the higher body mode of the 2-DOF bounce-pitch model.

    The body (m_v, J_v) on one rate per axle, ``wheels * rate(axle)``, at l_d ahead of and l_t behind
    the CG; massless wheels, no damping. Solved numerically (scipy's symmetric-definite eigensolver),
    not by the closed form the lab asks the students for.
    """
    front, rear = (axle.wheels * rate(axle) for axle in (car.front, car.rear))
    a, b = car.front.cg_distance, car.rear.cg_distance
    stiffness = np.array([[front + rear, front * a - rear * b], [front * a - rear * b, front * a**2 + rear * b**2]])
    _, shapes = scipy.linalg.eigh(stiffness, np.diag([car.mass, car.pitch_inertia]))
    return tuple(-shapes[0, k] / shapes[1, k] for k in range(2))  # x = -y_v / theta, lower mode first


def lower_mode_node(data, answer):
    """Exercise 1: the node of the lower body mode of the 2-DOF bounce-pitch model [m], + forward of the CG.

    Tolerance 0.5 %: the students' data are exact, and working to four significant figures lands within
    0.5 % for about nine cars in ten; near a pure bounce or pure pitch mode (a node far outside the car or near
    the CG) the node moves up to hundreds of times faster than the springs, and the exercise says to keep full
    precision. vdm's 4-DOF node (one call) lies within 0.5 % of the 2-DOF node for about seven cars in ten
    (within 0.1 % for half): there it passes, as the wheels and dampers barely move the node; elsewhere it is
    named. The slip "rates per wheel, not per axle" does not move the node (a common factor on both rates
    changes the frequencies only), so it is no slip here: the per-wheel unit slips are left out.
    """
    car = data.vehicle
    lower, higher = _two_dof_nodes(car)
    springs_only, _ = _two_dof_nodes(car, rate=lambda axle: axle.spring_stiffness)
    return verdict(
        answer,
        lower,
        "m",
        0.005,
        slips=[
            (-lower, "the sign: + is forward of the CG (x = -y_v / theta)."),
            (higher, "that is the node of the higher body mode; the exercise asks for the lower one."),
            (springs_only, "the tyre is in series with the spring: each wheel's ride rate is k_s k_t / (k_s + k_t)."),
            (
                vdm.modal_analysis(car).node_position[0],
                "that is vdm's 4-DOF node (wheels and dampers included); the exercise asks for the 2-DOF model.",
            ),
        ],
        per_wheel=False,
    )


def inertia_for_unit_index(data, answer):
    """Exercise 2: the pitch inertia that makes DI = J_v / (m_v l_d l_t) = 1 [kg m^2].

    Tolerance 0.5 %: the product of exact data moves one for one with each; 0.5 % still tells (L/2)^2
    apart wherever it differs by more (l_d below about 1.32 m).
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


def front_wheel_hop(data, answer):
    """Exercise 4: the front wheel-hop frequency with the body held still [Hz]: sqrt((k_s + k_t) / m_d) / (2 pi).

    Tolerance 0.2 %: exact data, and four-figure working moves the root by 0.05 % at most. (vdm's coupled
    wheel-hop mode lies within 0.1 % of it for the students' cars: not told apart, and no slip.)
    """
    front = data.vehicle.front
    expected = math.sqrt((front.spring_stiffness + front.tire_stiffness) / front.unsprung_mass) / (2 * math.pi)
    tyre_only = math.sqrt(front.tire_stiffness / front.unsprung_mass) / (2 * math.pi)
    return verdict(
        answer,
        expected,
        "Hz",
        0.002,
        slips=[
            (tyre_only, "with the body held still the wheel sits between BOTH springs: k_s + k_t."),
        ],
    )


KEYS = {
    "lab2-q1-test": lower_mode_node,
    "lab2-q2-test": inertia_for_unit_index,
    "lab2-q3-test": spring_for_ride_frequency,
    "lab2-q4-test": front_wheel_hop,
}
