"""Answer keys of Lab 1 (static equilibrium): the lever rule with a load outside the wheelbase, the spring centre
where K_12 vanishes (eq. 1-2, 5, 12), series springs."""

import dataclasses

import scipy.optimize

import vdm
from vdm.grading import finite_number, verdict

G = 9.80665  # standard gravity [m/s^2]
LUGGAGE_TOLERANCE = 0.003  # the luggage moves Exercises 1-2 by 0.8 % or more: 2.7 tolerances; the inputs are exact


def judged(answer, expected, unit, tolerance, slips):
    """:func:`verdict` with the slips more than two tolerances from the right answer (nearer ones are left out:
    they would catch a right answer's rounding), the one nearest the answer first (two slips can be close)."""
    kept = [(wrong, hint) for wrong, hint in slips if abs(wrong - expected) > 2 * tolerance * abs(expected)]
    value, _ = finite_number(answer, unit)
    if value is not None:
        kept.sort(key=lambda slip: abs(slip[0] - value))
    return verdict(answer, expected, unit, tolerance, slips=kept)


def boot_load(data) -> tuple[float, float]:
    """The student's luggage: its mass [kg] and how far behind the rear axle its weight acts [m], as the lab draws them."""
    mass = data.pick("lab1 boot load [kg]", 40, 100, 5)
    return mass, data.pick("lab1 boot load behind the rear axle [m]", 0.60, 1.00, 0.05)


def loaded(data):
    """The car with its luggage as vdm sees it: one body of mass m_v + m_b, its CG moved back (moments about the front axle)."""
    car = data.vehicle
    mass, behind = boot_load(data)
    total = car.mass + mass
    front_cg = (car.mass * car.front.cg_distance + mass * (car.wheelbase + behind)) / total
    return dataclasses.replace(
        car,
        mass=total,
        front=dataclasses.replace(car.front, cg_distance=front_cg),
        rear=dataclasses.replace(car.rear, cg_distance=car.wheelbase - front_cg),
    )


def front_spring_deflection(data, answer):
    """Exercise 1: one front spring's static deflection with the luggage [mm]: (m_v l_t - m_b e) g / L / 2 / k_sd."""
    car = data.vehicle
    mass, behind = boot_load(data)
    lt, ld = car.rear.cg_distance, car.front.cg_distance
    expected = 1000 * vdm.static_deflection(loaded(data)).front_spring

    def per_spring(moment):  # [kg m] about the rear axle -> [mm] on one front spring
        return 1000 * moment * G / car.wheelbase / 2 / car.front.spring_stiffness

    slips = [
        (per_spring(car.mass * lt), "the luggage is left out: its weight acts on both axles."),
        (
            per_spring(car.mass * lt + mass * behind),
            "the luggage's moment about the rear axle: it sits behind the rear axle, outside the wheelbase, "
            "not between the axles.",
        ),
        (
            per_spring(car.mass * ld - mass * behind),
            "the front axle carries m_v g l_t / L of the body: the lever arm of the OTHER axle.",
        ),
        (
            per_spring(car.mass * ld + mass * (car.wheelbase + behind)),
            "that is the rear axle's share of the weights; the question asks for a front spring.",
        ),
    ]
    return judged(answer, expected, "mm", LUGGAGE_TOLERANCE, slips)


def rear_tyre_deflection(data, answer):
    """Exercise 2: one rear tyre's static deflection with the luggage [mm]: body and luggage shares plus its own wheel."""
    car = data.vehicle
    mass, behind = boot_load(data)
    rear, wheelbase = car.rear, car.wheelbase
    expected = 1000 * vdm.static_deflection(loaded(data)).rear_tire

    def per_tyre(moment, wheel=True):  # [kg m] about the front axle -> [mm] on one rear tyre
        load = moment * G / wheelbase / 2 + (rear.unsprung_mass * G if wheel else 0.0)
        return 1000 * load / rear.tire_stiffness

    body = car.mass * car.front.cg_distance
    luggage = mass * (wheelbase + behind)
    slips = [
        (per_tyre(body + luggage, wheel=False), "the tyre also carries its own wheel's (unsprung) weight."),
        (per_tyre(body), "the luggage is left out: its weight acts on the axles too."),
        (
            per_tyre(body + mass * (wheelbase - behind)),
            "the luggage's moment about the front axle: it sits behind the rear axle, outside the wheelbase, "
            "not between the axles.",
        ),
        (
            per_tyre(body + mass * wheelbase),
            "the luggage's share by the lever rule: it sits behind the rear axle, so the rear axle's share of its "
            "weight is not simply its weight.",
        ),
        (per_tyre(body + 2 * luggage), "each axle has two wheels: the luggage's share too is split between them."),
        (
            per_tyre(car.mass * car.rear.cg_distance + luggage),
            "the rear axle carries m_v g l_d / L of the body: the lever arm of the OTHER axle.",
        ),
    ]
    return judged(answer, expected, "mm", LUGGAGE_TOLERANCE, slips)


def spring_centre(data, answer):
    """Exercise 3: the CG position l_d [m] (wheelbase and springs kept) at which K_12 = 0: the spring centre."""
    car = data.vehicle
    wheelbase = car.wheelbase

    def coupling(front_cg):
        moved = dataclasses.replace(
            car,
            front=dataclasses.replace(car.front, cg_distance=front_cg),
            rear=dataclasses.replace(car.rear, cg_distance=wheelbase - front_cg),
        )
        return vdm.matrices(moved).stiffness[0, 1]

    expected = scipy.optimize.brentq(coupling, 1e-3 * wheelbase, (1 - 1e-3) * wheelbase, xtol=1e-12)
    ksd, kst = car.front.spring_stiffness, car.rear.spring_stiffness
    kd, kt = car.front.tire_stiffness, car.rear.tire_stiffness
    front_rate, rear_rate = ksd * kd / (ksd + kd), kst * kt / (kst + kt)
    slips = [
        (
            wheelbase - expected,
            "each spring acts at its own axle's lever arm (k_sd with l_d, k_st with l_t), and l_d is measured "
            "from the front axle.",
        ),
        (kst * car.rear.cg_distance / ksd, "the wheelbase is kept: moving the CG changes l_t = L - l_d too."),
        (expected - car.front.cg_distance, "l_d is measured from the front axle, not from the CG as it is now."),
        (-expected, "the sign: l_d is a distance, positive behind the front axle."),
        (
            rear_rate * wheelbase / (front_rate + rear_rate),
            "K_12 is an entry of the suspension springs (eq. 5 with eq. 12): the tyres do not enter it.",
        ),
    ]
    return judged(answer, expected, "m", 0.005, slips)


def passenger_sink(data, answer):
    """Exercise 4: how far the body above the front axle sinks under 80 kg at the CG [mm] (spring and tyre in series)."""
    car = data.vehicle
    heavier = dataclasses.replace(car, mass=car.mass + 80)
    before, after = vdm.static_deflection(car), vdm.static_deflection(heavier)
    expected = 1000 * ((after.front_spring + after.front_tire) - (before.front_spring + before.front_tire))
    share = 80 * G * car.rear.cg_distance / car.wheelbase / 2  # [N] on one front wheel
    slips = [
        (1000 * (after.front_spring - before.front_spring), "the tyre deflects too: spring and tyre in series."),
        (
            expected * car.front.cg_distance / car.rear.cg_distance,
            "the front axle takes the share l_t / L of a load at the CG.",
        ),
        (
            1000 * share / (car.front.spring_stiffness + car.front.tire_stiffness),
            "spring and tyre are in series, not in parallel: their compliances 1/k add.",
        ),
    ]
    return judged(answer, expected, "mm", 0.01, slips)


KEYS = {
    "lab1-q1-test": front_spring_deflection,
    "lab1-q2-test": rear_tyre_deflection,
    "lab1-q3-test": spring_centre,
    "lab1-q4-test": passenger_sink,
}
