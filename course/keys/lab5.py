"""Answer keys of Lab 5 (design trade-offs): a_w on ISO 8608 class C, the tyre force of a lift-off rate, lift-off, a design."""

import math

from scipy.stats import norm

import vdm
from vdm.grading import finite_number, verdict
from vdm.labs import DesignTarget
from vdm.statics import STANDARD_GRAVITY


def _analysis(data):
    return vdm.ride.random_response(data.vehicle, vdm.roads.iso8608("C"), data.speed)


def weighted_acceleration(data, answer):
    """Exercise 1: a_w, the Wk-weighted RMS acceleration at the seat [m/s^2] (ISO 2631-1).

    To 0.2 %: vdm's a_w is exact and the exercise asks for four figures (within 0.05 %); a looser tolerance would grade
    right numbers the notebook prints for other reasons (s003's a_w is 0.997 m/s^2, 0.3 % from the 1 of "1-1.6 Hz")."""
    car = data.vehicle
    analysis = _analysis(data)
    expected = vdm.ride.weighted_rms(analysis, car)
    unweighted = analysis.rms("body", "acceleration")
    at_72 = vdm.ride.weighted_rms(vdm.ride.random_response(car, vdm.roads.iso8608("C"), 20.0), car)
    return verdict(
        answer,
        expected,
        "m/s^2",
        0.002,
        slips=[
            (unweighted, "a_w is the Wk-WEIGHTED acceleration at the seat, not the plain RMS at the CG."),
            (at_72, "that is at 72 km/h: use your own speed."),
        ],
        per_wheel=False,  # a seat's acceleration counts no wheels
    )


LIFT_OFF = ("lab5 lift-off probability", 0.0001, 0.0010, 0.0001)
"""Exercise 2's lift-off probability P, drawn per student (``data.pick``): 0.01-0.1 % of the time. Below 0.1 % the
two-sided slip, Phi^-1(1 - P/2), stays 1.8 % or more from the wheel's weight left out and from a 40 kg wheel (at 2 %
they cross for some cars), so each slip gets its own hint."""


def rms_force_for_lift_off(data, answer):
    """Exercise 2: the RMS dynamic front tyre force sigma [N] at which a front wheel leaves the road a fraction P of
    the time: the contact force N0 + F is Gaussian, P = Phi(-N0 / sigma), so sigma = N0 / Phi^-1(1 - P), with N0
    the static front wheel load (sprung weight by the lever rule, per wheel, plus the wheel's own weight).

    To 0.5 %: the inputs are exact, Phi^-1 to three figures is within 0.2 %; the nearest slip (a 40 kg wheel) is 1.6 %
    away."""
    car = data.vehicle
    probability = data.pick(*LIFT_OFF)
    statics = vdm.static_deflection(car)
    wheel_load = statics.front_wheel_load
    sprung_only = statics.front_axle_load / car.front.wheels
    z = norm.isf(probability)
    expected = wheel_load / z
    return verdict(
        answer,
        expected,
        "N",
        0.005,
        slips=[
            (sprung_only / z, "the static wheel load N0 holds the wheel's own (unsprung) weight too."),
            (wheel_load / norm.isf(probability / 2), "one-sided: the wheel leaves the road only when the load falls."),
            (
                (wheel_load - (car.front.unsprung_mass - 40) * STANDARD_GRAVITY) / z,
                "the unsprung mass of your car is vdm.presets.paper()'s, 50 kg per wheel (Lab 1), not Table I's 40 kg.",
            ),
            (wheel_load * z, "P = Phi(-N0 / sigma): solve it for sigma."),
            (-expected, "the sign: an RMS force is positive."),
        ],
    )


RATIO_TOLERANCE = 0.01
"""Exercise 3 is graded on the load ratio r its answer implies, to 1 %: P = Phi(-1/r) magnifies r's error by (1/r) phi/Phi."""


def lift_off_probability(data, answer):
    """Exercise 3: the probability that the front wheel's load falls below zero, P = Phi(-1/r) [-].

    a relative error in r is (1/r) phi(1/r) / Phi(-1/r) times larger in P (12 at r = 0.3, 7 at 0.4, 26 at 0.2)
    per relative error in r, so a tolerance on P would fail a student who rounded r to
    three figures; the answer is graded as the ratio it implies, r = -1 / Phi^-1(P),
    within 1 %, and its slips (a percentage, the two-sided probability) on P itself.
    """
    holding = vdm.ride.road_holding(_analysis(data), data.vehicle)
    p, r = holding.front.lift_off_probability, holding.front.ratio
    value, problem = finite_number(answer, "-")
    if value is None:
        return False, problem
    for wrong, hint in (
        (100 * p, "a fraction, not a percentage."),
        (2 * p, "one-sided: the wheel leaves the road only when the load falls, P = Phi(-1/ratio)."),
    ):
        if math.isclose(value, wrong, rel_tol=0.05):
            return False, f"not right: {hint}"
    if not 0 < value < 0.5:
        return False, "not right: a probability of lift-off below one half, as a fraction between 0 and 0.5"
    implied = -1 / norm.ppf(value)
    right, message = verdict(implied, r, "-", RATIO_TOLERANCE)
    if right:
        return True, "right (the load ratio it implies is within 1 %)"
    return (
        False,
        "not right (the load ratio this probability implies is not within 1 % of yours); check P = Phi(-1/ratio)",
    )


def design_meets_target(data, answer):
    """Exercise 4: a spring scale and a damper scale whose design meets every limit of the target."""
    if not isinstance(answer, list) or len(answer) != 2:
        return False, "no design was given: two numbers, the spring scale and the damper scale"
    target = DesignTarget(data.vehicle, data.speed)
    try:
        failed = [check.label for check in target.checks(*answer) if not check.meets]
    except ValueError as error:
        return False, f"the design is not one the target can check: {error}"
    if failed:
        return False, "the design misses: " + ", ".join(failed)
    return True, "all limits met"


KEYS = {
    "lab5-q1-test": weighted_acceleration,
    "lab5-q2-test": rms_force_for_lift_off,
    "lab5-q3-test": lift_off_probability,
    "lab5-q4-test": design_meets_target,
}
