"""Answer keys of Lab 3 (frequency response): wheelbase filtering, the wheel's peak, damping ratio and damper."""

import math

import numpy as np

import vdm
from vdm.grading import verdict

TARGET_DAMPING_RATIO = ("lab3 target damping ratio", 0.20, 0.40, 0.01)
"""Exercise 4's per-student target, as the lab draws it: ``data.pick(*TARGET_DAMPING_RATIO)``."""


def antiphase_speed(data, answer):
    """Exercise 1: the highest speed at which the inputs under the axles are in anti-phase at mode 1's frequency [km/h].

    V = 2 f_1 L (f L / V = 1/2). Tolerance 0.2 %: V is proportional to f_1, which vdm gives to many figures
    (f_1 >= 0.6 Hz to three decimals is within 0.1 %); 0.2 % tells mode 2's frequency apart (at least 1.3 %
    above mode 1's for the students' cars). The exercise asks for mode 1's natural frequency; its damped frequency
    lies 0.03-0.36 % below it over 600 students' cars, so it is named where told apart (more than 0.2 % off, about
    one car in six) and passes elsewhere. No wheels enter V = 2 f_1 L: the per-wheel unit slips are left out.
    """
    car = data.vehicle
    frequencies = vdm.modal_analysis(car).natural_frequency_hz
    expected = 3.6 * 2 * frequencies[0] * car.wheelbase
    return verdict(
        answer,
        expected,
        "km/h",
        0.002,
        slips=[
            (
                expected / 2,
                "f L / V = 1 puts the inputs in phase; anti-phase is half a wavelength per wheelbase, f L / V = 1/2.",
            ),
            (expected / 3, "f L / V = 3/2 is anti-phase too, but a lower speed: the highest is f L / V = 1/2."),
            (3.6 * 2 * frequencies[1] * car.wheelbase, "that is mode 2's frequency; the exercise asks for mode 1."),
            (
                3.6 * 2 * vdm.modal_analysis(car).damped_frequency_hz[0] * car.wheelbase,
                "that is mode 1's damped frequency; the exercise asks for its natural frequency.",
            ),
        ],
        per_wheel=False,
    )


def front_wheel_peak(data, answer):
    """Exercise 2: the frequency of the front wheel's response peak near wheel hop [Hz].

    Tolerance 0.02 %: over the students' cars the peak lies 0.06-0.28 % below the wheel-hop
    mode's damped frequency, so a wider one would pass that frequency as the peak. The
    exercise asks for a step of 0.001 Hz or finer, which finds the peak to 0.006 %. (For a
    few cars the rear wheel peaks within 0.02 % of the front: that slip is then not told apart.)
    """
    car = data.vehicle
    response = vdm.frequency_response(car, np.linspace(5.0, 15.0, 40_001))
    expected = response.peaks("front_wheel")[-1]
    modes = vdm.modal_analysis(car)
    hop = modes.mode("front wheel hop")
    return verdict(
        answer,
        expected,
        "Hz",
        0.0002,
        slips=[
            (response.peaks("rear_wheel")[-1], "that is the rear wheel's peak; the question asks for the front wheel."),
            (
                modes.natural_frequency_hz[hop],
                "that is the wheel-hop mode's natural frequency; the amplitude peak of the response is not at it (damping and the body move it).",
            ),
            (
                modes.damped_frequency_hz[hop],
                "that is the wheel-hop mode's damped frequency; the amplitude peak of the response is elsewhere.",
            ),
        ],
    )


def _front_sprung_mass(car, lever=None):
    """Sprung mass per front wheel by the lever rule [kg]: m_v l_t / L / 2 (``lever`` for another arm)."""
    return car.mass * (car.rear.cg_distance if lever is None else lever) / car.wheelbase / car.front.wheels


def front_damping_ratio(data, answer):
    """Exercise 3: the front quarter car's damping ratio zeta = c / (2 sqrt(k m)) [-], rigid tyre.

    Tolerance 1 %: zeta moves half as fast as k and m_s, so four-figure working lands within 0.1 %;
    the nearest slip (the lever arms swapped, a factor sqrt(l_t / l_d) >= 1.017) stays apart.
    """
    car = data.vehicle
    front = car.front
    sprung = _front_sprung_mass(car)
    expected = front.damping / (2 * math.sqrt(front.spring_stiffness * sprung))
    series = front.spring_stiffness * front.tire_stiffness / (front.spring_stiffness + front.tire_stiffness)
    return verdict(
        answer,
        expected,
        "-",
        0.01,
        slips=[
            (front.damping / math.sqrt(front.spring_stiffness * sprung), "zeta = c / (2 sqrt(k m)): the 2 is missing."),
            (
                front.damping
                / (2 * math.sqrt(front.spring_stiffness * _front_sprung_mass(car, car.front.cg_distance))),
                "the front wheel carries m_v l_t / L / 2: the OTHER axle's lever arm.",
            ),
            (
                front.damping / (2 * math.sqrt(series * sprung)),
                "this quarter car has a rigid tyre: the suspension spring alone, not in series with the tyre.",
            ),
        ],
    )


def damper_for_zeta(data, answer):
    """Exercise 4: the front damper per wheel that gives the student's target zeta [N s/m]: c = 2 zeta sqrt(k m).

    Tolerance 1 %: as Exercise 3 (c moves half as fast as k and m_s; the target is exact); the lever arms
    swapped (>= 1.7 % off) stay apart.
    """
    car = data.vehicle
    front = car.front
    zeta = data.pick(*TARGET_DAMPING_RATIO)
    sprung = _front_sprung_mass(car)
    expected = 2 * zeta * math.sqrt(front.spring_stiffness * sprung)
    return verdict(
        answer,
        expected,
        "N s/m",
        0.01,
        slips=[
            (expected / (2 * math.pi), "c = 2 zeta sqrt(k m) = 2 zeta m omega_n with omega_n in rad/s, not f_n in Hz."),
            (expected / 2, "c = 2 zeta sqrt(k m): the 2 is missing."),
            (
                2 * zeta * math.sqrt(front.spring_stiffness * _front_sprung_mass(car, car.front.cg_distance)),
                "the front wheel carries m_v l_t / L / 2: the OTHER axle's lever arm.",
            ),
        ],
    )


KEYS = {
    "lab3-q1-test": antiphase_speed,
    "lab3-q2-test": front_wheel_peak,
    "lab3-q3-test": front_damping_ratio,
    "lab3-q4-test": damper_for_zeta,
}
