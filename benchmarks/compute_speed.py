"""Speed of one dashboard recompute for a new design: vdm against the plain scipy way.

One recompute (issue "The core, once more"): the modes, a 1000-point frequency
response (in phase, 0-20 Hz), the steady state over the paper's track
(``roads.gillespie()``) at 20 m/s for 5 s on the steady state's own default
grid, and a 5 s transient at 1 ms from rest on the same track.

The plain way, in the same process, on the same designs: ``scipy.linalg.eig``
of the state matrix for the modes, ``numpy.linalg.solve`` per frequency for the
frequency response, and ``scipy.signal.lsim`` for both time responses (road
inputs evaluated directly, rear delayed by L/V, level before the start).
Every repeat uses a design never seen before (the damper changes by 0.01 %),
so no per-design cache carries over from one repeat to the next.

Prints the median time per stage and in all, and the ratio plain / vdm
(target: at least 10). Then the same for the full car with roll
(:class:`vdm.family.FullCar`, the paper's car 1.5 m wide with a front anti-roll
bar; 7 DOF, 4 road inputs) through :mod:`vdm.family`, against the plain way on the
same full car's matrices, and the full car's recompute over the half car's
(target: at most 3).

Run: ``.venv/bin/python benchmarks/compute_speed.py [--repeats 30]``
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time

import numpy as np
import scipy.linalg
import scipy.signal

import vdm
from vdm import family, model, roads
from vdm.outputs import output_map

SPEED = 20.0  # m/s
DURATION = 5.0  # s
TRANSIENT_STEP = 1e-3  # s
FREQUENCIES = np.linspace(0.0, 20.0, 1000)  # Hz


def new_design(base, k: int):
    """A design no cache has seen: the front damper changed by k x 0.01 % (a Vehicle or a FullCar)."""
    return dataclasses.replace(base, front=dataclasses.replace(base.front, damping=base.front.damping * (1 + 1e-4 * k)))


# ------------------------------------------------------------------ vdm
def vdm_stages(vehicle, road, steady_rate):
    return {
        "modes": lambda: vdm.modal_analysis(vehicle),
        "frequency response": lambda: vdm.frequency_response(vehicle, FREQUENCIES, "in_phase"),
        "steady state": lambda: vdm.steady_state_response(
            vehicle, road, SPEED, duration=DURATION, sample_rate=steady_rate
        ),
        "transient": lambda: vdm.simulate(vehicle, road, SPEED, DURATION, dt=TRANSIENT_STEP),
    }


def family_stages(car, road, steady_rate):
    return {
        "modes": lambda: family.modes(car),
        "frequency response": lambda: family.frequency_response(car, FREQUENCIES, "in_phase"),
        "steady state": lambda: family.steady_state_response(
            car, road, SPEED, duration=DURATION, sample_rate=steady_rate
        ),
        "transient": lambda: family.simulate(car, road, SPEED, DURATION, dt=TRANSIENT_STEP),
    }


def plain_full_car_stages(car, road, steady_rate):
    """The plain way on the full car: its matrices assembled afresh, then scipy as for the half car."""
    state = {}

    def build():
        d = car.description()  # not vdm.family.describe's cache
        n = d.size
        inverse_mass = np.linalg.inv(d.mass)
        state["A"] = np.block([[np.zeros((n, n)), np.eye(n)], [-inverse_mass @ d.stiffness, -inverse_mass @ d.damping]])
        state["B"] = np.vstack([np.zeros_like(d.input_stiffness), inverse_mass @ d.input_stiffness])
        state["d"] = d
        state["C"] = np.array([np.concatenate([r.q_row, r.velocity_row]) for r in d.outputs])
        state["D"] = np.array([r.input_row for r in d.outputs])

    def modes():
        build()
        eigenvalues = scipy.linalg.eig(state["A"], right=False)
        return np.abs(eigenvalues) / (2 * np.pi), -eigenvalues.real / np.abs(eigenvalues)

    def frequency_response():
        d, u = state["d"], np.ones(len(state["d"].contacts))  # in phase
        force = d.input_stiffness @ u
        omega = 2 * np.pi * FREQUENCIES
        q = np.empty((omega.size, d.size), dtype=complex)
        for i, w in enumerate(omega):  # one n x n solve per frequency
            q[i] = np.linalg.solve(d.stiffness - w**2 * d.mass + 1j * w * d.damping, force)
        return np.hstack([q, 1j * omega[:, None] * q]) @ state["C"].T + state["D"] @ u

    def ride(step):
        d = state["d"]
        t = np.arange(int(np.floor(DURATION / step + 1e-9)) + 1) * step
        lag = max(c.x for c in d.contacts) - np.array([c.x for c in d.contacts])
        u = np.column_stack([road.from_rest(SPEED * t - behind) for behind in lag])
        x0 = np.concatenate([np.linalg.solve(d.stiffness, d.input_stiffness @ u[0]), np.zeros(d.size)])
        system = scipy.signal.StateSpace(state["A"], state["B"], state["C"], state["D"])
        return scipy.signal.lsim(system, u, t, X0=x0, interp=True)

    return {
        "modes": modes,
        "frequency response": frequency_response,
        "steady state": lambda: ride(1.0 / steady_rate),
        "transient": lambda: ride(TRANSIENT_STEP),
    }


# ------------------------------------------------------------------ the plain way
def _uncached(function):
    """The function without vdm's per-design cache (where it has one)."""
    return getattr(function, "__wrapped__", function)


def plain_stages(vehicle, road, steady_rate):
    state = {}

    def build():
        state["m"] = _uncached(model.matrices)(vehicle)  # built afresh, not from vdm's cache
        outputs = _uncached(output_map)(vehicle)
        state["C"], state["D"] = np.hstack([outputs.position, outputs.velocity]), outputs.road

    def modes():
        build()
        eigenvalues = scipy.linalg.eig(state["m"].state, right=False)
        return np.abs(eigenvalues) / (2 * np.pi), -eigenvalues.real / np.abs(eigenvalues)

    def frequency_response():
        m, u = state["m"], np.array([1.0, 1.0])  # in phase
        force = m.input_stiffness @ u
        omega = 2 * np.pi * FREQUENCIES
        q = np.empty((omega.size, 4), dtype=complex)
        for i, w in enumerate(omega):  # the only loop: one 4 x 4 solve per frequency
            q[i] = np.linalg.solve(m.stiffness - w**2 * m.mass + 1j * w * m.damping, force)
        return np.hstack([q, 1j * omega[:, None] * q]) @ state["C"].T + state["D"] @ u

    def ride(step):
        t = np.arange(int(np.floor(DURATION / step + 1e-9)) + 1) * step
        front = SPEED * t
        u = np.column_stack(
            [
                road(front),
                np.where(front - vehicle.wheelbase < 0, road(np.array([0.0]))[0], road(front - vehicle.wheelbase)),
            ]
        )
        m = state["m"]
        x0 = np.concatenate([np.linalg.solve(m.stiffness, m.input_stiffness @ u[0]), np.zeros(4)])
        system = scipy.signal.StateSpace(m.state, m.input, state["C"], state["D"])
        return scipy.signal.lsim(system, u, t, X0=x0, interp=True)

    return {
        "modes": modes,
        "frequency response": frequency_response,
        "steady state": lambda: ride(1.0 / steady_rate),
        "transient": lambda: ride(TRANSIENT_STEP),
    }


def run(stages_of, base, road, steady_rate, first, repeats):
    times = {}
    for k in range(first, first + repeats):
        for name, stage in stages_of(new_design(base, k), road, steady_rate).items():
            start = time.perf_counter()
            stage()
            times.setdefault(name, []).append(time.perf_counter() - start)
    return times


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args(argv)
    base, road = vdm.presets.paper(), roads.gillespie()
    probe = vdm.steady_state_response(base, road, SPEED, duration=DURATION)
    steady_rate = 1.0 / float(probe.time[1] - probe.time[0])  # the steady state's own default grid
    run(vdm_stages, base, road, steady_rate, 10_000, 3)  # warm-up: imports, first allocations
    run(plain_stages, base, road, steady_rate, 20_000, 3)
    ours = run(vdm_stages, base, road, steady_rate, 0, args.repeats)
    plain = run(plain_stages, base, road, steady_rate, 0, args.repeats)  # the same designs

    print(
        f"one dashboard recompute for a new design (median of {args.repeats}; steady state {probe.time.size} samples at {steady_rate:.0f} Hz, "
        f"transient {int(DURATION / TRANSIENT_STEP) + 1} samples at 1 ms)\n"
    )
    print(f"{'stage':<20}{'vdm [ms]':>10}{'plain [ms]':>12}{'ratio':>8}")
    total_ours = total_plain = 0.0
    for name in ours:
        a, b = 1000 * statistics.median(ours[name]), 1000 * statistics.median(plain[name])
        total_ours, total_plain = total_ours + a, total_plain + b
        print(f"{name:<20}{a:>10.2f}{b:>12.2f}{b / a:>8.1f}")
    print(f"{'total':<20}{total_ours:>10.2f}{total_plain:>12.2f}{total_plain / total_ours:>8.1f}   (target >= 10)")
    half_total = total_ours

    full = family.FullCar.from_vehicle(base, 550.0, 1.5, 1.5, front_anti_roll=8000.0)
    run(family_stages, full, road, steady_rate, 10_000, 3)
    run(plain_full_car_stages, full, road, steady_rate, 20_000, 3)
    ours = run(family_stages, full, road, steady_rate, 0, args.repeats)
    plain = run(plain_full_car_stages, full, road, steady_rate, 0, args.repeats)
    print("\nthe full car with roll (vdm.family.FullCar: 7 DOF, 4 road inputs), the same stages\n")
    print(f"{'stage':<20}{'vdm [ms]':>10}{'plain [ms]':>12}{'ratio':>8}")
    total_ours = total_plain = 0.0
    for name in ours:
        a, b = 1000 * statistics.median(ours[name]), 1000 * statistics.median(plain[name])
        total_ours, total_plain = total_ours + a, total_plain + b
        print(f"{name:<20}{a:>10.2f}{b:>12.2f}{b / a:>8.1f}")
    print(f"{'total':<20}{total_ours:>10.2f}{total_plain:>12.2f}{total_plain / total_ours:>8.1f}   (target >= 10)")
    print(f"full car / half car recompute: {total_ours / half_total:.2f}   (target <= 3)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
