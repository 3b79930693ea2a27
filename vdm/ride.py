"""Ride quality on random roads: comfort (ISO 2631-1), road holding, working space,
flat-ride checks (Olley) and the road's own roughness (IRI).

The three measures a suspension designer trades off (the paper's refs. [3], [7],
[9]): body vibration felt by the occupants, dynamic tyre load (road holding),
and suspension travel (working space). numpy and scipy only.

Random-vibration theory (linear system, stationary Gaussian road): a road with
one-sided elevation PSD ``G(n)`` [m^2 per cycle/m] driven at ``V`` [m/s] gives
the front tyre the temporal PSD ``S_u(f) = G(f / V) / V`` [m^2/Hz] (since
``G dn = S_u df`` with ``f = V n``). The rear tyre sees the same road ``L / V``
later (eq. 9), fully correlated, so each output's PSD is
``S_y(f) = |H_front(f) + H_rear(f) exp(-i 2 pi f L / V)|^2 S_u(f)`` and its RMS
``sqrt(integral S_y df)`` over the band.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import scipy.linalg

from .frequency import check_speed, excitation_vector, frequency_response
from .outputs import check_output, check_quantity
from .parameters import Vehicle
from .statics import static_deflection
from .time_response import TimeResponse, propagate
from .validation import positive

__all__ = [
    "ISO8608_BAND",
    "RandomResponse",
    "random_response",
    "weighting",
    "weighted_rms",
    "weighted_history",
    "vibration_dose_value",
    "crest_factor",
    "comfort_reactions",
    "road_holding",
    "tensile_tyre_contact",
    "working_space",
    "flat_ride",
    "iri",
    "compare",
    "measures",
    "sweep",
    "Sweep",
    "scaled",
    "DEFAULT_SEAT_BEHIND_FRONT_AXLE",
]

#: Wavenumber band [cycles/m] of the random analysis by default: the range over
#: which ISO 8608 (clause 5, Table 1) defines road PSDs, 0.011 to 2.83 cycles/m.
ISO8608_BAND = (0.011, 2.83)

#: Driver's seat (hip point) position behind the front axle [m], typical of
#: passenger cars; the default seat of :func:`weighted_rms`.
DEFAULT_SEAT_BEHIND_FRONT_AXLE = 1.3


# --------------------------------------------------------------------- random response
@dataclasses.dataclass(frozen=True)
class RandomResponse:
    """Response PSDs of every output to a random road at constant speed.

    Attributes
    ----------
    frequency_hz : ndarray
        Temporal frequencies [Hz], log-spaced over the band.
    speed : float
        [m/s]
    band : tuple of float
        Wavenumber band [cycles/m] integrated over.
    input_psd : ndarray
        One-sided PSD of the front road input, ``G(f/V) / V`` [m^2/Hz].
    frf : FrequencyResponse
        The ``"road"`` frequency response at ``speed`` on this grid.
    """

    frequency_hz: np.ndarray
    speed: float
    band: tuple
    input_psd: np.ndarray
    frf: object

    def psd(self, name: str, quantity: str = "displacement") -> np.ndarray:
        """One-sided response PSD per Hz of an output [unit^2/Hz] (e.g. (m/s^2)^2/Hz)."""
        return np.abs(self.frf.get(name, quantity)) ** 2 * self.input_psd

    def rms(self, name: str, quantity: str = "displacement") -> float:
        """RMS of an output over the band, ``sqrt(integral psd df)`` (trapezoid rule)."""
        return float(np.sqrt(np.trapezoid(self.psd(name, quantity), self.frequency_hz)))

    def point_acceleration_psd(self, position: float) -> np.ndarray:
        """PSD [(m/s^2)^2/Hz] of the vertical acceleration of the body point ``position`` [m]
        ahead of the CG: ``y_v'' + x theta''`` (eq. 1 at any x)."""
        value = self.frf.get("body", "acceleration") + position * self.frf.get("pitch", "acceleration")
        return np.abs(value) ** 2 * self.input_psd


def random_response(vehicle: Vehicle, road, speed: float, band: tuple = ISO8608_BAND, points: int = 3000) -> RandomResponse:
    """Response of every output to a random road given by its elevation PSD.

    Parameters
    ----------
    vehicle : Vehicle
    road : object with ``psd(wavenumber)``
        E.g. :func:`vdm.roads.gillespie` or :func:`vdm.roads.iso8608`: one-sided
        elevation PSD [m^2 per cycle/m] at wavenumbers [cycles/m].
    speed : float
        [m/s], finite and > 0.
    band : (float, float)
        Wavenumbers [cycles/m] integrated over, ``0 < low < high``; ISO 8608's range by default.
    points : int
        Log-spaced grid points over the band (>= 100).
    """
    speed = check_speed(speed)
    frequency, input_psd = _road_input(road, speed, band, points)
    frf = frequency_response(vehicle, frequency, "road", speed=speed)
    return RandomResponse(frequency, speed, (float(band[0]), float(band[1])), input_psd, frf)


def _road_input(road, speed: float, band: tuple, points: int) -> tuple[np.ndarray, np.ndarray]:
    """Temporal frequencies [Hz] over the wavenumber band, and the front input PSD ``G(f/V) / V`` [m^2/Hz]."""
    if not hasattr(road, "psd"):
        raise TypeError(f"road must have a psd(wavenumber) method (a spectral road), got {type(road).__name__}")
    low, high = band
    if not (0 < low < high and math.isfinite(high)):
        raise ValueError(f"band must be two wavenumbers 0 < low < high cycles/m, got {band!r}")
    if not isinstance(points, int) or points < 100:
        raise ValueError(f"points must be an integer >= 100, got {points!r}")
    wavenumber = np.geomspace(low, high, points)
    return wavenumber * speed, np.asarray(road.psd(wavenumber), dtype=float) / speed


# --------------------------------------------------------------------- ISO 2631-1 comfort
#: Filter parameters of ISO 2631-1:1997 Annex A (Table A.2) [Hz, -].
WEIGHTINGS = {
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, Q4=0.63, f5=2.37, Q5=0.91, f6=3.35, Q6=0.91),
    "Wd": dict(f1=0.4, f2=100.0, f3=2.0, f4=2.0, Q4=0.63),
}


def _weighting_polynomials(name: str):
    """Numerator and denominator (in s) of the weighting, the product of Annex A's filters.

    band limiting (A.2.1-A.2.2): high pass ``s^2 / (s^2 + sqrt2 w1 s + w1^2)``,
    low pass ``w2^2 / (s^2 + sqrt2 w2 s + w2^2)``; acceleration-velocity transition
    (A.2.3): ``(1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)``; upward step (A.2.4):
    ``(s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2)``. The step is written with
    unit gain above f6 (and (f5/f6)^2 below f5): that normalisation reproduces
    the standard's Table 3 (tests/test_ride.py checks it band by band).
    """
    if name not in WEIGHTINGS:
        raise ValueError(f"unknown weighting {name!r}; allowed: {', '.join(WEIGHTINGS)}")
    p = WEIGHTINGS[name]
    w = {k: 2 * np.pi * v for k, v in p.items() if k.startswith("f")}
    num = np.polymul([1, 0, 0], [w["f2"] ** 2])
    den = np.polymul([1, math.sqrt(2) * w["f1"], w["f1"] ** 2], [1, math.sqrt(2) * w["f2"], w["f2"] ** 2])
    num = np.polymul(num, [1 / w["f3"], 1])
    den = np.polymul(den, [1 / w["f4"] ** 2, 1 / (p["Q4"] * w["f4"]), 1])
    if "f5" in p:
        num = np.polymul(num, [1, w["f5"] / p["Q5"], w["f5"] ** 2])
        den = np.polymul(den, [1, w["f6"] / p["Q6"], w["f6"] ** 2])
    return num, den


def weighting(name: str, frequency_hz) -> np.ndarray:
    """Complex gain of ISO 2631-1 frequency weighting ``"Wk"`` (vertical, whole body)
    or ``"Wd"`` (horizontal) at ``frequency_hz`` [Hz] (Annex A)."""
    num, den = _weighting_polynomials(name)
    s = 2j * np.pi * np.asarray(frequency_hz, dtype=float)
    return np.polyval(num, s) / np.polyval(den, s)


def weighted_rms(response: RandomResponse, vehicle: Vehicle, position: float | None = None, name: str = "Wk") -> float:
    """Frequency-weighted RMS acceleration ``a_w`` [m/s^2] (ISO 2631-1 clause 6.4.2, eq. 2).

    ``a_w = sqrt(integral |W(f)|^2 S_a(f) df)`` at the body point ``position`` [m]
    ahead of the CG (0: the CG); default the driver's seat,
    :data:`DEFAULT_SEAT_BEHIND_FRONT_AXLE` behind the front axle.
    """
    if position is None:
        position = vehicle.front.cg_distance - DEFAULT_SEAT_BEHIND_FRONT_AXLE
    psd = response.point_acceleration_psd(position) * np.abs(weighting(name, response.frequency_hz)) ** 2
    return float(np.sqrt(np.trapezoid(psd, response.frequency_hz)))


def weighted_history(time: np.ndarray, acceleration: np.ndarray, name: str = "Wk") -> np.ndarray:
    """The weighted acceleration time history [m/s^2]: the Annex A filter applied in the time domain.

    Simulated exactly for an input linear between samples (:func:`scipy.signal.lsim`
    on the analog filter), so it holds at any sample rate.
    """
    num, den = _weighting_polynomials(name)
    import scipy.signal  # deferred: scipy.signal costs 76 MB per kernel and the first screen does not need it

    _, weighted, _ = scipy.signal.lsim((num, den), np.asarray(acceleration, dtype=float), np.asarray(time, dtype=float))
    return weighted


def vibration_dose_value(time: np.ndarray, weighted: np.ndarray) -> float:
    """VDV = (integral a_w^4 dt)^(1/4) [m/s^1.75] (ISO 2631-1 clause 6.3.2, eq. 5)."""
    return float(np.trapezoid(np.asarray(weighted) ** 4, time) ** 0.25)


def crest_factor(weighted: np.ndarray) -> float:
    """Peak over RMS of a weighted history (ISO 2631-1 clause 6.2.1); above 9 the basic method may underestimate."""
    weighted = np.asarray(weighted)
    return float(np.max(np.abs(weighted)) / np.sqrt(np.mean(weighted**2)))


#: ISO 2631-1 Annex C.2.3 comfort reactions to a_w [m/s^2] (the bands overlap).
COMFORT_BANDS = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
]


def comfort_reactions(a_w: float) -> list[str]:
    """The ISO 2631-1 Annex C reactions whose band contains ``a_w`` [m/s^2] (one or two)."""
    if not (math.isfinite(a_w) and a_w >= 0):
        raise ValueError(f"a_w must be a finite number >= 0 m/s^2, got {a_w!r}")
    return [label for low, high, label in COMFORT_BANDS if (low <= a_w < high) or (low == 0 and a_w < high)]


# --------------------------------------------------------------------- road holding, working space
def road_holding(response: RandomResponse, vehicle: Vehicle) -> dict:
    """RMS dynamic tyre load over static wheel load, and the probability of wheel lift-off.

    The dynamic tyre force (eq. 10-11, positive = extension = load taken off
    the road) is Gaussian with standard deviation ``sigma``; the wheel lifts off
    where it exceeds the static wheel load ``F0``: ``P = Q(F0 / sigma)``, the
    Gaussian upper tail (``0.5 erfc(F0 / (sigma sqrt 2))``).

    Returns
    -------
    dict
        For ``"front"`` and ``"rear"``: ``rms_force`` [N per wheel], ``static_load``
        [N per wheel], ``ratio`` (-) and ``lift_off_probability`` (-).
    """
    statics = static_deflection(vehicle)
    result = {}
    for side, load in (("front", statics.front_wheel_load), ("rear", statics.rear_wheel_load)):
        sigma = response.rms(f"{side}_tire_force")
        result[side] = dict(
            rms_force=sigma, static_load=load, ratio=sigma / load,
            lift_off_probability=float(0.5 * math.erfc(load / (sigma * math.sqrt(2)))) if sigma > 0 else 0.0,
        )
    return result


def tensile_tyre_contact(response: TimeResponse, vehicle: Vehicle) -> dict:
    """Where a time response's tyre would have to pull on the road (wheel lift-off).

    The linear model keeps the tyre spring attached, so its force may go
    tensile; a real wheel leaves the road there. Returns, per side, a boolean
    array over ``response.time`` and the fraction of time concerned.
    """
    statics = static_deflection(vehicle)
    result = {}
    for side, load in (("front", statics.front_wheel_load), ("rear", statics.rear_wheel_load)):
        lifted = response.get(f"{side}_tire_force") > load
        result[side] = dict(lifted=lifted, fraction=float(np.mean(lifted)), first_time=float(response.time[lifted][0]) if lifted.any() else None)
    return result


def measures(response: RandomResponse, vehicle: Vehicle, travel: float = 0.1) -> tuple[float, float, float]:
    """The three numbers of a design's point on the trade-off map (as :func:`sweep` computes them).

    Returns ``(a_w at the driver's seat [m/s^2], the larger front/rear RMS tyre
    load over static load [-], the larger front/rear 3-sigma suspension deflection [m])``.
    """
    holding = road_holding(response, vehicle)
    space = working_space(response, travel)
    return (weighted_rms(response, vehicle), max(holding["front"]["ratio"], holding["rear"]["ratio"]),
            max(space["front"]["three_sigma"], space["rear"]["three_sigma"]))


def working_space(response: RandomResponse, travel: float) -> dict:
    """RMS and 3-sigma suspension deflection against the available ``travel`` [m] (> 0).

    Returns, per side: ``rms`` [m], ``three_sigma`` [m], ``travel`` [m],
    ``ratio`` (3 sigma / travel) and ``meets`` (3 sigma <= travel).
    """
    travel = positive("travel", travel, "m")
    result = {}
    for side in ("front", "rear"):
        rms = response.rms(f"{side}_suspension_deflection")
        result[side] = dict(rms=rms, three_sigma=3 * rms, travel=float(travel), ratio=3 * rms / travel, meets=3 * rms <= travel)
    return result


# --------------------------------------------------------------------- flat ride (Olley)
def flat_ride(vehicle: Vehicle) -> dict:
    """Olley's flat-ride rules of thumb, as summarised by Gillespie (1992, ch. 5).

    Ride frequency of an axle: ``f = sqrt(K_r / m_s) / 2 pi`` with the ride rate
    ``K_r = k_s k_t / (k_s + k_t)`` per wheel and the sprung mass per wheel
    ``m_s = m_v l_other / L / wheels``. Dynamic index ``DI = k^2 / (a b)`` with
    ``k = sqrt(J_v / m_v)`` the pitch radius of gyration [m].

    Returns
    -------
    dict
        Each entry: ``value``, ``rule`` (text) and ``meets`` (bool).
    """
    from .modes import modal_analysis

    def ride(axle, other):
        rate = axle.spring_stiffness * axle.tire_stiffness / (axle.spring_stiffness + axle.tire_stiffness)
        sprung = vehicle.mass * other.cg_distance / vehicle.wheelbase / axle.wheels
        return rate, math.sqrt(rate / sprung) / (2 * math.pi)

    front_rate, front_f = ride(vehicle.front, vehicle.rear)
    rear_rate, rear_f = ride(vehicle.rear, vehicle.front)
    modes = modal_analysis(vehicle)
    bounce, pitch = (modes.natural_frequency_hz[modes.mode(label)] for label in ("bounce", "pitch"))
    index = vehicle.pitch_inertia / vehicle.mass / (vehicle.front.cg_distance * vehicle.rear.cg_distance)
    return {
        "front_ride_frequency_hz": dict(value=front_f, rule="about 1 to 1.5 Hz for passenger cars", meets=0.9 <= front_f <= 1.5),
        "rear_ride_frequency_hz": dict(value=rear_f, rule="about 1 to 1.5 Hz for passenger cars", meets=0.9 <= rear_f <= 1.5),
        "front_to_rear_frequency_ratio": dict(value=front_f / rear_f, rule="front lower than rear (front ride rate about 30 % lower): ratio < 1", meets=front_f < rear_f),
        "pitch_to_bounce_frequency_ratio": dict(value=max(pitch, bounce) / min(pitch, bounce), rule="pitch and bounce close: ratio below 1.2", meets=max(pitch, bounce) / min(pitch, bounce) < 1.2),
        "dynamic_index": dict(value=index, rule="near 1 (front and rear independent); 0.8 to 1.2 taken as near", meets=0.8 <= index <= 1.2),
        "body_frequencies_below_1_3_hz": dict(value=max(bounce, pitch), rule="neither bounce nor pitch above 1.3 Hz", meets=max(bounce, pitch) <= 1.3),
    }


# --------------------------------------------------------------------- IRI
#: The "golden car" of the IRI (World Bank Technical Paper 46; ASTM E1926), per unit sprung mass.
GOLDEN_CAR = dict(k1=653.0, k2=63.3, c=6.0, mu=0.15)
IRI_SPEED = 80 / 3.6  # m/s
IRI_BASE = 0.25  # m, moving-average base length
IRI_INITIALISATION = 11.0  # m


def golden_car_transition(step: float) -> tuple[np.ndarray, np.ndarray]:
    """Sayers' discrete transition ``ST = exp(A dx/V)`` and ``PR = A^-1 (ST - I) B`` of the golden car.

    States ``[z_s, z_s', z_u, z_u']`` (slopes, per unit sprung mass), input the
    profile slope; ``step`` is the profile interval [m].
    """
    k1, k2, c, mu = (GOLDEN_CAR[k] for k in ("k1", "k2", "c", "mu"))
    a = np.array([[0, 1, 0, 0], [-k2, -c, k2, c], [0, 0, 0, 1], [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]])
    b = np.array([0, 0, 0, k1 / mu])
    transition = scipy.linalg.expm(a * step / IRI_SPEED)
    return transition, np.linalg.solve(a, (transition - np.eye(4)) @ b)


def iri(distance, elevation) -> float:
    """International Roughness Index [m/km] of a sampled profile (ASTM E1926).

    The profile is resampled at 0.25 m, smoothed by the 250 mm moving average
    (its slope over one base length), the golden car runs over it at 80 km/h,
    initialised with the mean slope of the first 11 m, and the IRI is the mean
    absolute relative slope ``|z_s' - z_u'|`` x 1000.
    """
    x = np.asarray(distance, dtype=float)
    z = np.asarray(elevation, dtype=float)
    if x.ndim != 1 or x.shape != z.shape or x.size < 2 or np.any(np.diff(x) <= 0):
        raise ValueError("distance and elevation must be 1-D of one length, distance strictly increasing")
    if x[-1] - x[0] < IRI_INITIALISATION + IRI_BASE:
        raise ValueError(f"the profile must be longer than {IRI_INITIALISATION + IRI_BASE} m for the IRI, got {x[-1] - x[0]:g} m")
    grid = np.arange(x[0], x[-1] + 1e-9, IRI_BASE)
    heights = np.interp(grid, x, z)
    slope = np.diff(heights) / IRI_BASE  # 250 mm moving average = slope over one base
    transition, response = golden_car_transition(IRI_BASE)
    initial = int(round(IRI_INITIALISATION / IRI_BASE))
    start = (heights[initial] - heights[0]) / IRI_INITIALISATION
    states = propagate(transition, np.outer(slope, response), np.array([start, 0.0, start, 0.0]))[1:]
    return 1000.0 * float(np.mean(np.abs(states[:, 2] - states[:, 0])))


# --------------------------------------------------------------------- design sweeps
@dataclasses.dataclass(frozen=True)
class Sweep:
    """Comfort, road holding and working space over a grid of spring and damper scales.

    Attributes
    ----------
    spring_scale, damping_scale : ndarray, shape (n,), (m,)
        Factors applied to both axles' springs and dampers.
    comfort : ndarray, shape (n, m)
        Wk-weighted RMS acceleration at the driver's seat [m/s^2].
    road_holding : ndarray, shape (n, m)
        The larger of front and rear RMS dynamic tyre load over static wheel load (-).
    working_space : ndarray, shape (n, m)
        The larger of front and rear 3-sigma suspension deflection [m].
    """

    spring_scale: np.ndarray
    damping_scale: np.ndarray
    comfort: np.ndarray
    road_holding: np.ndarray
    working_space: np.ndarray

    def design(self, vehicle: Vehicle, i: int, j: int) -> Vehicle:
        """The vehicle at grid point ``(i, j)``."""
        return scaled(vehicle, float(self.spring_scale[i]), float(self.damping_scale[j]))


def scaled(vehicle: Vehicle, spring_scale: float, damping_scale: float) -> Vehicle:
    """``vehicle`` with both axles' springs times ``spring_scale`` and dampers times ``damping_scale``."""
    axles = {
        side: dataclasses.replace(getattr(vehicle, side), spring_stiffness=getattr(vehicle, side).spring_stiffness * spring_scale, damping=getattr(vehicle, side).damping * damping_scale)
        for side in ("front", "rear")
    }
    return dataclasses.replace(vehicle, **axles)


def sweep(vehicle: Vehicle, road, speed: float, spring_scale, damping_scale, band: tuple = ISO8608_BAND, points: int = 400, seat: float | None = None) -> Sweep:
    """The three ride measures for every (spring, damper) scale pair, all designs at once.

    Each wheel's equation (eq. 7, 8) is condensed onto its body point, leaving
    the 2 x 2 body problem of eq. (5)-(6), solved in closed form for all
    designs x frequencies at once (array arithmetic, no loop, no matrix
    solve); ``points`` log-spaced frequencies over the band. Independent of
    the 4 x 4 solve of :func:`vdm.frequency_response`, which the tests compare it with.
    """
    speed = check_speed(speed)
    springs = np.asarray(spring_scale, dtype=float).ravel()
    dampers = np.asarray(damping_scale, dtype=float).ravel()
    if springs.size < 1 or dampers.size < 1 or np.any(springs <= 0) or np.any(dampers < 0):
        raise ValueError("spring_scale must be > 0 and damping_scale >= 0, each at least one value")
    front, rear = vehicle.front, vehicle.rear
    l_d, l_t = front.cg_distance, rear.cg_distance
    frequency, input_psd = _road_input(road, speed, band, points)
    omega = 2 * np.pi * frequency
    u_front, u_rear = excitation_vector("road", omega, vehicle.wheelbase, speed).T  # eq. (9)
    w2 = omega**2
    k_scale, c_scale = (a[:, :, None] for a in np.meshgrid(springs, dampers, indexing="ij"))  # (n, m, 1)

    def axle(side, u):
        """Condense one wheel (eq. 7 or 8) onto its body point: F = a y_s - b u."""
        ax = getattr(vehicle, side)
        z = (ax.axle_spring_stiffness * k_scale + 1j * omega * ax.axle_damping * c_scale)  # suspension impedance
        d = ax.axle_tire_stiffness + z - w2 * ax.axle_unsprung_mass
        return z * (d - z) / d, z * ax.axle_tire_stiffness / d * u, z / d, ax.axle_tire_stiffness / d * u

    a_f, b_f, gain_f, road_f = axle("front", u_front)
    a_r, b_r, gain_r, road_r = axle("rear", u_rear)
    # eq. (5)-(6) for the body alone, 2 x 2, solved by Cramer's rule for every design and frequency
    a11 = -w2 * vehicle.mass + a_f + a_r
    a12 = a_f * l_d - a_r * l_t
    a22 = -w2 * vehicle.pitch_inertia + a_f * l_d**2 + a_r * l_t**2
    r1, r2 = b_f + b_r, l_d * b_f - l_t * b_r
    det = a11 * a22 - a12**2
    bounce, pitch = (r1 * a22 - a12 * r2) / det, (a11 * r2 - a12 * r1) / det
    body_front, body_rear = bounce + l_d * pitch, bounce - l_t * pitch
    q = np.stack([bounce, pitch, gain_f * body_front + road_f, gain_r * body_rear + road_r], axis=-1)  # (n, m, f, 4)
    road_input = np.stack([u_front, u_rear], axis=-1)

    def rms(values):
        return np.sqrt(np.trapezoid(np.abs(values) ** 2 * input_psd, frequency, axis=-1))

    seat = l_d - DEFAULT_SEAT_BEHIND_FRONT_AXLE if seat is None else seat
    seat_acceleration = -(omega**2) * (q[..., 0] + seat * q[..., 1]) * weighting("Wk", frequency)
    statics = static_deflection(vehicle)
    tyre_front = front.tire_stiffness * (q[..., 2] - road_input[:, 0])  # eq. (10), per wheel
    tyre_rear = rear.tire_stiffness * (q[..., 3] - road_input[:, 1])
    holding = np.maximum(rms(tyre_front) / statics.front_wheel_load, rms(tyre_rear) / statics.rear_wheel_load)
    space = 3 * np.maximum(rms(q[..., 0] + l_d * q[..., 1] - q[..., 2]), rms(q[..., 0] - l_t * q[..., 1] - q[..., 3]))
    return Sweep(springs, dampers, rms(seat_acceleration), holding, space)


# --------------------------------------------------------------------- comparing designs
def compare(baseline: RandomResponse, design: RandomResponse, names=None, quantity: str = "displacement") -> dict:
    """Output-by-output RMS of two designs on the same road and speed, and their ratio."""
    from .outputs import FORCE_OUTPUTS, OUTPUT_NAMES

    names = names or [n for n in OUTPUT_NAMES if quantity == "displacement" or n not in FORCE_OUTPUTS]
    result = {}
    for name in names:
        check_output(name)
        check_quantity(name, quantity)
        a, b = baseline.rms(name, quantity), design.rms(name, quantity)
        result[name] = dict(baseline=a, design=b, ratio=b / a if a else math.inf)
    return result
