"""Answer keys of Lab 4 (roads and ride): the track within a frequency band, wavelength and frequency, a bump ride.

No answer here counts wheels (a road's RMS, a frequency and a wavelength of the road, the body's bounce): every key
passes ``per_wheel=False``, leaving out the "per wheel or per axle?" unit slips (x 2, x 1/2, x sqrt 2, x 1/sqrt 2);
Exercise 1's own slip A^2 for A^2 / 2 (x sqrt 2) keeps its hint."""

import math

import numpy as np
import scipy.integrate as integrate

import vdm
from vdm.grading import verdict

BAND_LOW = ("lab4 band low [Hz]", 0.54, 0.99, 0.05)
BAND_HIGH = ("lab4 band high [Hz]", 1.84, 2.99, 0.05)
"""Exercise 1's band, drawn per student (``data.pick``). Its edges are 0.54 + 0.05 i and 1.84 + 0.05 i Hz and the
speeds are multiples of 6 km/h, so a harmonic at f_k = k V / 100 = k (V_kmh / 6) / 60 Hz is never nearer an
edge than 1/150 Hz: no harmonic is on an edge, and rounding cannot move one across."""


def band(data) -> tuple[float, float]:
    """The student's band of Exercise 1 [Hz]."""
    return data.pick(*BAND_LOW), data.pick(*BAND_HIGH)


def _told_apart(slips, tolerance):
    """``slips`` with the hints of wrong values that cannot be told apart at ``tolerance`` joined: a value within
    2 x ``tolerance`` of another slip's (e.g. V in km/h keeps the 100 m wave: nearly the whole track) names both."""
    out = []
    for value, hint in slips:
        hints = [h for v, h in slips if v and value and math.isclose(v, value, rel_tol=2 * tolerance)]
        out.append((value, " Or: ".join(dict.fromkeys(hints)) if hints else hint))
    return out


def _rms_mm(amplitude) -> float:
    return 1000 * float(np.sqrt(np.sum(np.asarray(amplitude) ** 2 / 2)))


def profile_rms_in_band(data, answer):
    """Exercise 1: the RMS elevation [mm] of the harmonics of the paper's track that reach the tyres within the
    student's band: f_k = V n_k, n_k = k / 100, variance sum of A_k^2 / 2 over the kept k."""
    track = vdm.roads.gillespie()
    low, high = band(data)

    def kept(speed):
        frequency = track.wavenumber * speed
        return (frequency >= low) & (frequency <= high)

    inside = kept(data.speed)
    expected = _rms_mm(track.amplitude[inside])
    n = np.linspace(low / data.speed, high / data.speed, 100_001)
    integral = 1000 * np.sqrt(integrate.trapezoid(track.psd(n), n))
    amplitudes = 1000 * np.sum(track.amplitude[inside])
    return verdict(
        answer,
        expected,
        "mm",
        0.01,
        slips=_told_apart(
            [
                (expected * np.sqrt(2), "the variance of A cos(...) is A^2 / 2, not A^2."),
                (
                    1000 * np.sqrt(track.variance),
                    "that is the whole track; keep only the harmonics that reach the tyres within your band.",
                ),
                (_rms_mm(track.amplitude[kept(data.speed_kmh)]), "the speed in m/s: n = f / V with V in m/s."),
                (integral, "that is the PSD integrated over the band; the question asks for the track's harmonics."),
                (amplitudes, "independent harmonics add their variances (A^2 / 2), not their amplitudes."),
                (amplitudes / np.sqrt(2), "independent harmonics add their variances (A^2 / 2), not their amplitudes."),
            ],
            0.01,
        ),
        per_wheel=False,
    )


def frequency_of_a_100_m_wave(data, answer):
    """Exercise 2: the frequency a 100 m wave excites at the student's speed [Hz]: f = V / lambda."""
    return verdict(
        answer,
        data.speed / 100.0,
        "Hz",
        0.01,
        slips=[
            (data.speed_kmh / 100.0, "the speed in m/s: f = V / lambda with V in m/s."),
            (100.0 / data.speed, "f = V / lambda, not lambda / V."),
        ],
        per_wheel=False,
    )


def wavelength_at_bounce(data, answer):
    """Exercise 3: the road wavelength that excites the first body mode at the student's speed [m]: lambda = V / f.

    To 0.5 %: f_1 rounded to three figures (0.06 %), the damped frequency for the undamped one (under 0.4 % on every
    student's car) and lambda to four figures pass."""
    f1, f2 = vdm.modal_analysis(data.vehicle).natural_frequency_hz[:2]
    return verdict(
        answer,
        data.speed / f1,
        "m",
        0.005,
        slips=[
            (data.speed_kmh / f1, "the speed in m/s: lambda = V / f with V in m/s."),
            (f1 / data.speed, "lambda = V / f, not f / V."),
            (data.speed / f2, "that is mode 2; the question asks for mode 1 (the lowest natural frequency)."),
        ],
        per_wheel=False,
    )


def bump_peak_bounce(data, answer):
    """Exercise 4: the largest body bounce over a 50 mm, 0.5 m bump at the student's speed [mm].

    To 1 %: the linear car is solved exactly between samples; a step four times finer or a longer run moves the
    peak by under 0.5 % (0.2 % for s001-s003)."""
    bump = vdm.roads.bump(0.05, 0.5, 5.0)
    expected = 1000 * np.max(np.abs(vdm.simulate(data.vehicle, bump, data.speed, 4.0).get("body")))
    paper = 1000 * np.max(np.abs(vdm.simulate(vdm.presets.paper(), bump, 10.0, 4.0).get("body")))
    return verdict(
        answer,
        expected,
        "mm",
        0.01,
        slips=[
            (paper, "that is the paper's car at 36 km/h: use your car and your speed."),
        ],
        per_wheel=False,
    )


KEYS = {
    "lab4-q1-test": profile_rms_in_band,
    "lab4-q2-test": frequency_of_a_100_m_wave,
    "lab4-q3-test": wavelength_at_bounce,
    "lab4-q4-test": bump_peak_bounce,
}
