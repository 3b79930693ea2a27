"""Speed of the design sweep: 40 x 40 spring x damper designs, all three ride measures.

Baseline, in the same process: the same measures design by design with
``vdm.ride.random_response`` (4 x 4 solve per frequency, one design at a time),
on a 5 x 5 sub-grid, scaled to 1600 designs. Prints seconds and the ratio.

Run: ``.venv/bin/python benchmarks/ride_sweep.py``
"""

import time

import numpy as np

import vdm
from vdm import ride, roads


def main() -> None:
    vehicle, road, speed = vdm.presets.paper(), roads.iso8608("C"), 20.0
    springs, dampers = np.geomspace(0.5, 2.0, 40), np.geomspace(0.5, 4.0, 40)
    ride.sweep(vehicle, road, speed, springs[:2], dampers[:2])  # warm-up (first numpy allocations)
    times = []
    for _ in range(5):
        start = time.perf_counter()
        ride.sweep(vehicle, road, speed, springs, dampers, points=400)
        times.append(time.perf_counter() - start)
    vectorised = float(np.median(times))

    start = time.perf_counter()
    for s in springs[::8]:
        for d in dampers[::8]:
            design = ride.scaled(vehicle, s, d)
            one = ride.random_response(design, road, speed, points=400)
            ride.weighted_rms(one, design), ride.road_holding(one, design), ride.working_space(one, 0.1)
    per_design = (time.perf_counter() - start) / 25
    print(f"40 x 40 sweep, 400 frequencies: {vectorised:.3f} s (median of 5)")
    print(f"one design at a time: {1000 * per_design:.1f} ms per design -> {1600 * per_design:.2f} s for 1600")
    print(f"speed-up: {1600 * per_design / vectorised:.1f}x")


if __name__ == "__main__":
    main()
