"""Speed of the nonlinear car (issue 13): a 10 s ride at the default sampling, nonlinear and controlled against linear.

Same process, same road (the paper's track, roads.gillespie(), at 72 km/h), the default time step of
vdm.simulate (1/20 of the fastest period); median of repeats. Prints each time and its ratio to the
linear exact solution. Target (issue 13): under 10x the linear one. Both paths keep a design's matrices
between rides (vdm.model.matrices, the regimes of vdm.nonlinear, both keyed by the design's values); two
lines ride a new design each time (the mass 0.01 kg more), as a dashboard's first ride after a change
does, so that the matrices are set up within the ride: the nonlinear one is compared with the linear one.

Run: ``.venv/bin/python benchmarks/nonlinear_speed.py [--repeats 5]``
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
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
    designs = itertools.count(1)
    new_design = lambda vehicle: dataclasses.replace(vehicle, mass=vehicle.mass + 0.01 * next(designs))  # noqa: E731 - never ridden before
    cases = {
        "linear (exact, modal)": lambda: vdm.simulate(car, road, speed, duration),
        "stops + rebound damping + lift-off": lambda: vdm.simulate(nonlinear, road, speed, duration),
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
        print(f"  {name:<44} {1000 * seconds:8.1f} ms   {seconds / baseline:6.1f}x linear   (target < 10x)")
    # a new design each ride: its matrices (the linear car's) and regimes (the nonlinear car's) set up in the ride
    new_linear = timed(lambda: vdm.simulate(new_design(car), road, speed, duration), args.repeats)
    new_nonlinear = timed(lambda: vdm.simulate(new_design(nonlinear), road, speed, duration), args.repeats)
    print(f"\n  {'linear, a new design each ride':<44} {1000 * new_linear:8.1f} ms   {new_linear / new_linear:6.1f}x")
    print(f"  {'stops + rebound + lift-off, a new design':<44} {1000 * new_nonlinear:8.1f} ms   {new_nonlinear / new_linear:6.1f}x the new linear design"
          f"   ({new_nonlinear / baseline:.1f}x the kept linear one)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
