"""Speed of the nonlinear car (issue 13): a 10 s ride at the default sampling, nonlinear and controlled against linear.

Same process, same road (the paper's track, roads.gillespie(), at 72 km/h), the default time step of
vdm.simulate (1/20 of the fastest period); median of repeats. Prints each time and its ratio to the
linear exact solution. Target (issue 13): under 10x the linear one. Both paths keep a car's matrices
between rides (vdm.model.matrices, the regimes of vdm.nonlinear); one line rides a new car object each
time, so that its regimes are set up within the ride.

Run: ``.venv/bin/python benchmarks/nonlinear_speed.py [--repeats 5]``
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time

import vdm
from vdm import active, roads


def timed(function, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    car, road, speed, duration = vdm.presets.paper(), roads.gillespie(), 20.0, 10.0
    nonlinear_axles = dict(bump_stop=vdm.Stop(0.03, 2e5), rebound_stop=vdm.Stop(0.08, 1e5), damping_rebound=500.0, tire_lift_off=True)
    nonlinear = dataclasses.replace(car, front=dataclasses.replace(car.front, **nonlinear_axles), rear=dataclasses.replace(car.rear, **nonlinear_axles))
    cases = {
        "linear (exact, modal)": lambda: vdm.simulate(car, road, speed, duration),
        "stops + rebound damping + lift-off": lambda: vdm.simulate(nonlinear, road, speed, duration),
        # a car object never ridden before: its regimes' matrices are set up in the ride (a new design in the dashboard)
        "the same, a new car object each ride": lambda: vdm.simulate(dataclasses.replace(nonlinear), road, speed, duration),
        "skyhook 2000 N s/m (active)": lambda: vdm.simulate(car, road, speed, duration, controller=active.skyhook(2000.0)),
        "semi-active skyhook 100-3000 N s/m": lambda: vdm.simulate(car, road, speed, duration, controller=active.skyhook(2000.0, semi_active=True, c_min=100.0, c_max=3000.0)),
        "LQR (default weights)": lambda: vdm.simulate(car, road, speed, duration, controller=active.lqr(car)),
    }
    samples = vdm.simulate(car, road, speed, duration).time.size
    for case in cases.values():  # warm-up: imports, caches
        case()
    print(f"vdm nonlinear speed: {duration:g} s on {road.name} at {3.6 * speed:g} km/h, {samples} samples, median of {args.repeats}\n")
    baseline = timed(cases["linear (exact, modal)"], args.repeats)
    for name, case in cases.items():
        seconds = baseline if name.startswith("linear") else timed(case, args.repeats)
        print(f"  {name:<40} {1000 * seconds:8.1f} ms   {seconds / baseline:6.1f}x linear   (target < 10x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
