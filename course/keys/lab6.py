"""Answer keys of Lab 6 (nonlinear and active): the wheel load with passengers (by hand), pothole contact, bump-stop
force, skyhook comfort (with vdm)."""

import dataclasses

import vdm
from vdm import active, ride
from vdm.grading import finite_number, verdict

G = 9.80665  # standard gravity [m/s^2]


def judged(answer, expected, unit, tolerance, slips):
    """:func:`verdict` with the slips more than two tolerances from the right answer (nearer ones are left out:
    they would catch a right answer's rounding), the one nearest the answer first (two slips can be close)."""
    kept = [(wrong, hint) for wrong, hint in slips if abs(wrong - expected) > 2 * tolerance * abs(expected)]
    value, _ = finite_number(answer, unit)
    if value is not None:
        kept.sort(key=lambda slip: abs(slip[0] - value))
    return verdict(answer, expected, unit, tolerance, slips=kept)


def passengers(data) -> tuple[float, float]:
    """The student's two rear-seat passengers: each one's mass [kg] and how far behind the CG they sit [m], as the lab draws them."""
    mass = data.pick("lab6 rear passenger mass [kg]", 60, 100, 5)
    return mass, data.pick("lab6 rear passengers behind the CG [m]", 0.70, 1.10, 0.05)


def static_wheel_load(data, answer):
    """Exercise 1: the static load of one front tyre on the road with two rear passengers [N]:
    (m_v l_t + 2 m_p (l_t - a)) g / L / 2 + m_d g (moments about the rear axle, plus the wheel)."""
    car = data.vehicle
    mass, behind = passengers(data)
    total = car.mass + 2 * mass
    front_cg = (car.mass * car.front.cg_distance + 2 * mass * (car.front.cg_distance + behind)) / total
    loaded = dataclasses.replace(
        car,
        mass=total,
        front=dataclasses.replace(car.front, cg_distance=front_cg),
        rear=dataclasses.replace(car.rear, cg_distance=car.wheelbase - front_cg),
    )
    expected = vdm.static_deflection(loaded).front_wheel_load
    lt, ld, wheel = car.rear.cg_distance, car.front.cg_distance, car.front.unsprung_mass * G

    def per_wheel(moment, own=wheel):  # [kg m] about the rear axle -> [N] on one front tyre
        return moment * G / car.wheelbase / 2 + own

    body = car.mass * lt
    slips = [
        (per_wheel(body + 2 * mass * (lt - behind), own=0.0), "the wheel's own weight m_d g also rests on the tyre."),
        (
            per_wheel(body + 2 * mass * lt),
            "the passengers do not sit at the CG: their weight has its own lever arm about the rear axle.",
        ),
        (
            per_wheel(body + 2 * mass * (lt + behind)),
            "the passengers' lever arm about the rear axle: they sit behind the CG, not ahead of it.",
        ),
        (per_wheel(body + mass * (lt - behind)), "there are two passengers."),
        (
            per_wheel(body + 4 * mass * (lt - behind)),
            "each axle has two wheels: the passengers' share too is split between them.",
        ),
        (
            per_wheel(car.mass * ld + 2 * mass * (ld + behind)),
            "the front wheels carry m_v l_t / L of the body: the OTHER axle's lever arm.",
        ),
        (expected / G, "a load is a force in newtons, not a mass in kilograms: multiply by g."),
    ]
    return judged(answer, expected, "N", 0.003, slips)


def smallest_contact_force(data, answer):
    """Exercise 2: the smallest front contact force over the 60 mm pothole [N]: N_0 - max F_T."""
    car = data.vehicle
    response = vdm.simulate(car, vdm.roads.pothole(0.06, 0.6, 5.0), data.speed, 2.0)
    load = vdm.static_deflection(car).front_wheel_load
    peak = response.get("front_tire_force").max()
    expected = load - peak
    return verdict(
        answer,
        expected,
        "N",
        0.02,
        slips=[
            (-peak, "the contact force is the static load N_0 minus the dynamic tyre force: N_0 is missing."),
            (
                peak - load,
                "the sign: F_T is positive when the tyre extends, i.e. load taken OFF the road; the contact force is N_0 - F_T.",
            ),
            (
                load - response.get("rear_tire_force").max(),
                "that is the rear tyre; the question asks for the front one.",
            ),
            (
                load - response.get("front_tire_force").min(),
                "that is the largest contact force; the question asks for the smallest.",
            ),
        ],
    )


def bump_stop_force(data, answer):
    """Exercise 3: the largest front bump-stop force over the 50 mm bump [N]: k_b (|d| - e_b) beyond the clearance.

    Tolerance 2 %: the key's value is vdm's at the default time step, which the exercise asks for (and the hand check
    k_b (|d|_max - e_b) reproduces it from the same run). A finer step moves it, most at the highest speeds, where the
    stop is compressed only a few mm beyond its clearance: over the 600 students' own speeds the default step's force
    lies at most 1.45 % from a 16 times finer step's (s489 at 108 km/h: 690 against 700 N, 3.5 mm into the stop), and
    a 4 times finer step moves it at most 1.4 % (also over 36-108 km/h for 30 cars). So 2 % holds for any finer step.
    """
    car = data.vehicle
    stiffness = 10 * car.front.spring_stiffness
    stopped = dataclasses.replace(car, front=dataclasses.replace(car.front, bump_stop=vdm.Stop(0.020, stiffness)))
    bump = vdm.roads.bump(0.05, 0.5, 5.0)
    response = vdm.simulate(stopped, bump, data.speed, 2.0)
    expected = response.get("front_stop_force").max()
    compression = -response.get("front_suspension_deflection").min()
    free = -vdm.simulate(car, bump, data.speed, 2.0).get("front_suspension_deflection").min()
    return verdict(
        answer,
        expected,
        "N",
        0.02,
        slips=[
            (stiffness * compression, "the stop acts only on the travel BEYOND its clearance: k_b (|d| - e_b)."),
            (
                stiffness * (free - 0.020),
                "that uses the compression of the car without the stop; the stop itself reduces the compression.",
            ),
            (car.front.spring_stiffness * (compression - 0.020), "the stop's stiffness is 10 times the spring rate."),
        ],
    )


def skyhook_comfort(data, answer):
    """Exercise 4: a_w of the skyhook car (c_sky = 2000 N s/m) over 10 s of class C road [m/s^2]."""
    car = data.vehicle
    road = vdm.roads.iso8608("C")
    expected = ride.time_measures(
        vdm.simulate(car, road, data.speed, 10.0, controller=active.skyhook(2000)), car
    ).comfort
    passive = ride.time_measures(vdm.simulate(car, road, data.speed, 10.0), car).comfort
    psd = ride.weighted_rms(ride.random_response(car, road, data.speed), car)
    return verdict(
        answer,
        expected,
        "m/s^2",
        0.02,
        slips=[
            (passive, "that is the passive car's a_w; the question asks for the skyhook car."),
            (psd, "that is the passive linear car's a_w from the PSD; the question asks for the skyhook car's ride."),
        ],
        per_wheel=False,  # a seat's acceleration counts no wheels
    )


KEYS = {
    "lab6-q1-test": static_wheel_load,
    "lab6-q2-test": smallest_contact_force,
    "lab6-q3-test": bump_stop_force,
    "lab6-q4-test": skyhook_comfort,
}
