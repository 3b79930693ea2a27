"""Road profiles: the paper's "Track" screen and discrete events for teaching.

Every road is elevation [m] against distance along the road [m], up
positive, callable on an array of distances: ``road(x)``. Each has a ``name``
and the ``parameters`` that made it (a dict, JSON-ready).

Spectral roads (:func:`gillespie`, :func:`iso8608`) are :class:`SpectralRoad`,
a :class:`HarmonicRoad` with a target PSD: a sum of harmonics::

    z(x) = sum_k A_k cos(2 pi n_k x + phi_k),  n_k = k / length,  k = 1..harmonics,
    A_k = sqrt(2 G(n_k) / length)

so the profile repeats every ``length`` metres and its variance is
``sum_k A_k^2 / 2 = sum_k G(n_k) / length`` (the one-sided PSD ``G`` times the
wavenumber step ``1/length``). Phases are uniform on [0, 2 pi) from
``numpy.random.default_rng(seed)``: the same seed gives the same road.
"""

from __future__ import annotations

import io
import math
import numbers
import os
from collections.abc import Callable

import numpy as np

from . import validation
from .iri import MINIMUM_LENGTH as IRI_MINIMUM_LENGTH
from .iri import iri

__all__ = [
    "Road",
    "HarmonicRoad",
    "SpectralRoad",
    "EventRoad",
    "SampledRoad",
    "gillespie",
    "gillespie_psd",
    "iso8608",
    "iso8608_psd",
    "ISO8608_CLASSES",
    "sine",
    "bump",
    "pothole",
    "step",
    "ramp",
    "profile",
    "from_csv",
    "MAX_PROFILE_POINTS",
    "MAX_HARMONICS",
    "iri",
]

#: Most harmonics a spectral road may have.
MAX_HARMONICS = 10_000

#: Most points a measured profile may have (CSV or arrays).
MAX_PROFILE_POINTS = 1_000_000

#: ISO 8608:2016 Table 1 (and Annex), geometric mean of ``Gd(n0)`` per class at
#: ``n0 = 0.1`` cycles/m [m^3]: A 16e-6, then x4 per class up to H.
ISO8608_CLASSES = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}

#: ISO 8608 reference wavenumber ``n0`` [cycles/m].
ISO8608_REFERENCE_WAVENUMBER = 0.1


def _real(name: str, value, unit: str, *, positive: bool = False, non_negative: bool = False) -> float:
    """A road parameter, checked by :func:`vdm.validation.real` (TypeError / ValueError naming it)."""
    return validation.real(name, value, unit, lower=0.0 if (positive or non_negative) else None, lower_open=positive)


def _harmonics(value) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(
            f"harmonics must be an integer from 1 to {MAX_HARMONICS:,}, got {value!r} of type {type(value).__name__}"
        )
    if not 1 <= value <= MAX_HARMONICS:
        raise ValueError(f"harmonics must be an integer from 1 to {MAX_HARMONICS:,}, got {value!r}")
    return int(value)


class Road:
    """A road profile: ``road(distance)`` gives the elevation [m].

    Attributes
    ----------
    name : str
        Human-readable description.
    parameters : dict
        The arguments that made the road (SI units).
    length : float
        Extent of interest [m]: the period of a harmonic road, the end of a
        sampled one, or a plotting extent for an event.
    shortest_feature : float or None
        Shortest wavelength or feature length on the road [m], used to choose
        a time step that resolves it; None for a discontinuity (step) or a
        sampled profile.
    """

    name: str
    parameters: dict
    length: float
    shortest_feature: float | None = None

    def __call__(self, distance) -> np.ndarray:
        return self.elevation(np.asarray(distance, dtype=float))

    def sample(self, start: float, step: float, count: int) -> np.ndarray:
        """Elevation [m] at the evenly spaced distances ``start + j step`` [m], ``j < count``."""
        return self(start + step * np.arange(count))

    def iri(self, spacing: float = 0.05) -> float:
        """International Roughness Index [m/km] over ``[0, length]`` sampled every ``spacing`` [m] (:func:`iri`).

        Raises ``ValueError`` for a road shorter than 11.25 m (the golden car's start).
        """
        spacing = _real("spacing", spacing, "m", positive=True)
        distance = np.arange(0.0, self.length, spacing)
        if distance.size < 2:
            raise ValueError(f"the road is {self.length:g} m long: the IRI needs at least {IRI_MINIMUM_LENGTH} m")
        return iri(distance, self(distance))

    def from_rest(self, distance) -> np.ndarray:
        """Elevation [m] for a car that starts at rest at distance 0: level at ``road(0)`` before it.

        A ride from rest (:func:`~vdm.simulate`, the animation of a transient)
        puts the rear axle at ``-L``; the road there is taken level, so the car
        starts in static equilibrium.
        """
        distance = np.asarray(distance, dtype=float)
        heights = self(distance)
        return np.where(distance < 0, float(self(np.array([0.0]))[0]), heights)

    def sample_from_rest(self, start: float, step: float, count: int) -> np.ndarray:
        """:meth:`from_rest` on the grid of :meth:`sample`."""
        heights = self.sample(start, step, count)
        before = start + step * np.arange(count) < 0
        if before.any():
            heights[before] = float(self(np.array([0.0]))[0])
        return heights

    def elevation(self, distance: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name}>"


class HarmonicRoad(Road):
    """A sum of cosines ``z(x) = sum_k A_k cos(2 pi n_k x + phi_k)`` [m].

    Parameters
    ----------
    wavenumber : array_like
        ``n_k`` [cycles/m], > 0.
    amplitude : array_like
        ``A_k`` [m], >= 0.
    phase : array_like
        ``phi_k`` [rad].
    name : str
    parameters : dict
    length : float
        Period of the profile [m].
    """

    def __init__(self, wavenumber, amplitude, phase, *, name: str, parameters: dict, length: float):
        arrays = [np.array(a, dtype=float, ndmin=1) for a in (wavenumber, amplitude, phase)]
        if len({a.shape for a in arrays}) != 1 or arrays[0].ndim != 1:
            raise ValueError("wavenumber, amplitude and phase must be 1-D arrays of one length")
        if not all(np.all(np.isfinite(a)) for a in arrays) or np.any(arrays[0] <= 0) or np.any(arrays[1] < 0):
            raise ValueError("wavenumbers must be finite and > 0, amplitudes finite and >= 0, phases finite")
        for a in arrays:
            a.setflags(write=False)
        self.wavenumber, self.amplitude, self.phase = arrays
        self.name, self.parameters, self.length = name, dict(parameters), float(length)
        self.shortest_feature = float(1.0 / self.wavenumber.max())

    def elevation(self, distance: np.ndarray) -> np.ndarray:
        flat = distance.ravel()
        out = np.empty(flat.shape)
        chunk = max(1, 4_000_000 // self.wavenumber.size)  # bound the (points x harmonics) matrix
        for start in range(0, flat.size, chunk):
            x = flat[start : start + chunk, None]
            out[start : start + chunk] = np.cos(2 * np.pi * self.wavenumber * x + self.phase) @ self.amplitude
        return out.reshape(distance.shape)

    def sample(self, start: float, step: float, count: int) -> np.ndarray:
        """Elevation on an evenly spaced grid, by :func:`vdm.synthesis.uniform_sum` (same sum, fewer cosines)."""
        from .synthesis import uniform_sum

        return uniform_sum(2 * np.pi * self.wavenumber, self.amplitude * np.exp(1j * self.phase), start, step, count)

    @property
    def variance(self) -> float:
        """Variance of the profile over one period, ``sum A_k^2 / 2`` [m^2]."""
        return float(np.sum(self.amplitude**2) / 2)


class SpectralRoad(HarmonicRoad):
    """A harmonic road synthesised from an elevation PSD ``G(n)``.

    Attributes
    ----------
    seed : int
        Seed of the phases.
    """

    def __init__(self, psd: Callable[[np.ndarray], np.ndarray], *, length, harmonics, seed, name, parameters):
        length = _real("length", length, "m", positive=True)
        harmonics = _harmonics(harmonics)
        if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        wavenumber = np.arange(1, harmonics + 1) / length
        amplitude = np.sqrt(2.0 * psd(wavenumber) / length)
        phase = np.random.default_rng(int(seed)).uniform(0.0, 2 * np.pi, harmonics)
        super().__init__(wavenumber, amplitude, phase, name=name, parameters=parameters, length=length)
        self._psd = psd
        self.seed = int(seed)

    def psd(self, wavenumber) -> np.ndarray:
        """Target one-sided elevation PSD ``G(n)`` [m^2 per cycle/m] at ``n`` [cycles/m]."""
        n = np.asarray(wavenumber, dtype=float)
        if np.any(~np.isfinite(n) | (n <= 0)):
            raise ValueError("wavenumber must be finite and > 0 cycles/m")
        return self._psd(n)


def gillespie_psd(wavenumber, roughness: float = 3.8e-6, cutoff: float = 0.164) -> np.ndarray:
    """Gillespie's road elevation PSD (Fundamentals of Vehicle Dynamics, SAE 1992, ch. 5, eq. 5-1).

    ``G(n) = G0 [1 + (n0 / n)^2] / (2 pi n)^2`` [m^2 per cycle/m], ``n`` the
    wavenumber [cycles/m], ``G0`` the roughness magnitude [m, i.e. cycles x m
    as the paper's Table I writes it] and ``n0`` the cutoff wavenumber [cycles/m].
    """
    n = np.asarray(wavenumber, dtype=float)
    return roughness * (1.0 + (cutoff / n) ** 2) / (2 * np.pi * n) ** 2


def gillespie(
    roughness: float = 3.8e-6, cutoff: float = 0.164, length: float = 100.0, harmonics: int = 50, seed: int = 0
) -> SpectralRoad:
    """The paper's track: Gillespie's PSD synthesised by harmonics (Table I).

    Parameters
    ----------
    roughness : float
        ``G0`` [m], > 0. Gillespie: 1.25e-5 ft = 3.81e-6 m for rough roads,
        1.25e-6 ft = 3.81e-7 m for smooth; Table I uses 3.8e-6.
    cutoff : float
        ``n0`` [cycles/m], > 0: 0.05 cycles/ft = 0.164 cycles/m for bituminous
        roads (Table I), 0.02 cycles/ft = 0.0656 cycles/m for Portland cement concrete.
    length : float
        Profile length and period [m], > 0 (Table I: 100 m).
    harmonics : int
        Number of harmonic terms, 1 to 10,000 (Table I: 50).
    seed : int
        Seed of the random phases, >= 0.
    """
    roughness = _real("roughness", roughness, "m", positive=True)
    cutoff = _real("cutoff", cutoff, "cycles/m", positive=True)
    parameters = dict(roughness=roughness, cutoff=cutoff, length=length, harmonics=harmonics, seed=seed)
    return SpectralRoad(
        lambda n: gillespie_psd(n, roughness, cutoff),
        length=length,
        harmonics=harmonics,
        seed=seed,
        name=f"Gillespie G0={roughness:.3g} m, n0={cutoff:.3g} c/m",
        parameters={"kind": "gillespie", **parameters},
    )


def iso8608_psd(wavenumber, gd_n0: float) -> np.ndarray:
    """ISO 8608 displacement PSD ``Gd(n) = Gd(n0) (n / n0)^-2`` [m^3], ``n0 = 0.1`` cycles/m."""
    n = np.asarray(wavenumber, dtype=float)
    return gd_n0 * (n / ISO8608_REFERENCE_WAVENUMBER) ** -2.0


def iso8608(
    road_class: str = "C", length: float = 100.0, harmonics: int = 50, seed: int = 0, gd_n0: float | None = None
) -> SpectralRoad:
    """An ISO 8608 class road (A very good ... H very poor), synthesised by harmonics.

    Parameters
    ----------
    road_class : str
        "A" to "H": ``Gd(n0)`` the class's geometric mean (A 16e-6 m^3, x4 per
        class). Ignored when ``gd_n0`` is given (pass ``road_class="custom"``).
    length, harmonics, seed
        As for :func:`gillespie`.
    gd_n0 : float, optional
        A custom ``Gd(n0)`` [m^3], > 0.
    """
    if gd_n0 is None:
        if road_class not in ISO8608_CLASSES:
            raise ValueError(f"road_class must be one of {', '.join(ISO8608_CLASSES)}, got {road_class!r}")
        level = ISO8608_CLASSES[road_class]
        label = f"ISO 8608 class {road_class}"
    else:
        level = _real("gd_n0", gd_n0, "m^3", positive=True)
        road_class = "custom"
        label = f"ISO 8608 Gd(n0)={level:.3g} m^3"
    return SpectralRoad(
        lambda n: iso8608_psd(n, level),
        length=length,
        harmonics=harmonics,
        seed=seed,
        name=label,
        parameters=dict(
            kind="iso8608", road_class=road_class, gd_n0=level, length=length, harmonics=harmonics, seed=seed
        ),
    )


def sine(amplitude: float = 0.01, wavelength: float = 5.0, length: float = 100.0) -> HarmonicRoad:
    """A pure sine ``z = a sin(2 pi x / wavelength)`` [m] (one harmonic, no PSD).

    ``length`` [m] is the track shown and travelled by default; it is rounded
    to whole wavelengths so the profile is periodic over it.
    """
    amplitude = _real("amplitude", amplitude, "m", non_negative=True)
    wavelength = _real("wavelength", wavelength, "m", positive=True)
    length = _real("length", length, "m", positive=True)
    periods = max(1, round(length / wavelength))
    return HarmonicRoad(
        [1.0 / wavelength],
        [amplitude],
        [-np.pi / 2],  # cos(t - pi/2) = sin(t)
        name=f"sine {1000 * amplitude:.3g} mm, {wavelength:.3g} m",
        parameters=dict(kind="sine", amplitude=amplitude, wavelength=wavelength, length=length),
        length=periods * wavelength,
    )


class EventRoad(Road):
    """A level road (elevation 0) with one event: bump, pothole, step or ramp.

    Built by :func:`bump`, :func:`pothole`, :func:`step`, :func:`ramp`;
    ``shape`` maps distance [m] to elevation [m].
    """

    def __init__(
        self, name: str, parameters: dict, length: float, shortest_feature, shape: Callable[[np.ndarray], np.ndarray]
    ):
        self.name, self.parameters, self.length = name, parameters, float(length)
        self.shortest_feature, self.shape = shortest_feature, shape

    def elevation(self, distance: np.ndarray) -> np.ndarray:
        return self.shape(distance)


def _event_extent(start: float, size: float) -> float:
    return start + size + max(20.0, start)


def bump(height: float = 0.05, length: float = 0.5, start: float = 5.0, shape: str = "half_sine") -> EventRoad:
    """A single bump of ``height`` [m] over ``length`` [m] starting at ``start`` [m].

    ``shape="half_sine"``: ``h sin(pi s / L)``; ``shape="cosine"``: ``h (1 - cos(2 pi s / L)) / 2``,
    with ``s = x - start`` in ``[0, L]``; level elsewhere.
    """
    height = _real("height", height, "m", positive=True)
    length = _real("length", length, "m", positive=True)
    start = _real("start", start, "m", non_negative=True)
    if shape not in ("half_sine", "cosine"):
        raise ValueError(f"shape must be 'half_sine' or 'cosine', got {shape!r}")

    def profile_(x):
        s = x - start
        inside = (s >= 0) & (s <= length)
        curve = np.sin(np.pi * s / length) if shape == "half_sine" else 0.5 * (1 - np.cos(2 * np.pi * s / length))
        return np.where(inside, height * curve, 0.0)

    return EventRoad(
        f"{shape.replace('_', '-')} bump {1000 * height:.3g} mm x {length:.3g} m",
        dict(kind="bump", height=height, length=length, start=start, shape=shape),
        _event_extent(start, length),
        length,
        profile_,
    )


def pothole(depth: float = 0.05, length: float = 0.6, start: float = 5.0) -> EventRoad:
    """A pothole: a cosine-shaped dip of ``depth`` [m] over ``length`` [m] from ``start`` [m].

    ``z = -d (1 - cos(2 pi s / L)) / 2`` for ``s = x - start`` in ``[0, L]``. The
    tyre is a point contact in this model, so it follows the dip fully
    (a real tyre bridges a short hole).
    """
    depth = _real("depth", depth, "m", positive=True)
    inverted = bump(depth, length, start, shape="cosine")
    return EventRoad(
        f"pothole {1000 * depth:.3g} mm x {inverted.parameters['length']:.3g} m",
        dict(kind="pothole", depth=depth, length=inverted.parameters["length"], start=inverted.parameters["start"]),
        inverted.length,
        inverted.shortest_feature,
        lambda x: -inverted.shape(x),
    )


def step(height: float = 0.02, start: float = 5.0) -> EventRoad:
    """A step of ``height`` [m] (negative: a step down) at ``start`` [m]: ``z = h`` for ``x >= start``."""
    height = _real("height", height, "m")
    start = _real("start", start, "m", non_negative=True)
    if height == 0:
        raise ValueError("height must be non-zero, got 0.0")
    return EventRoad(
        f"step {1000 * height:.3g} mm",
        dict(kind="step", height=height, start=start),
        _event_extent(start, 0.0),
        None,
        lambda x: np.where(x >= start, height, 0.0),
    )


def ramp(height: float = 0.05, length: float = 2.0, start: float = 5.0) -> EventRoad:
    """A linear ramp rising ``height`` [m] over ``length`` [m] from ``start`` [m], level after."""
    height = _real("height", height, "m")
    length = _real("length", length, "m", positive=True)
    start = _real("start", start, "m", non_negative=True)
    return EventRoad(
        f"ramp {1000 * height:.3g} mm over {length:.3g} m",
        dict(kind="ramp", height=height, length=length, start=start),
        _event_extent(start, length),
        length,
        lambda x: height * np.clip((x - start) / length, 0.0, 1.0),
    )


class SampledRoad(Road):
    """A measured profile, linearly interpolated between its samples.

    Outside the sampled range the road is flat at its end elevation (the
    first sample before it, the last after it).
    """

    def __init__(self, distance: np.ndarray, elevation: np.ndarray, name: str = "measured profile"):
        self.distance, self.heights = distance, elevation
        for a in (distance, elevation):
            a.setflags(write=False)
        self.name = name
        self.parameters = dict(
            kind="profile", points=int(distance.size), start=float(distance[0]), end=float(distance[-1])
        )
        self.length = float(distance[-1])
        self.shortest_feature = None

    def elevation(self, distance: np.ndarray) -> np.ndarray:
        return np.interp(distance, self.distance, self.heights)


def profile(distance, elevation, name: str = "measured profile") -> SampledRoad:
    """A road from samples: ``distance`` [m], strictly increasing; ``elevation`` [m].

    At least 2 and at most :data:`MAX_PROFILE_POINTS` (1,000,000) points.
    """
    x = np.array(distance, dtype=float, ndmin=1)
    z = np.array(elevation, dtype=float, ndmin=1)
    if x.ndim != 1 or x.shape != z.shape:
        raise ValueError(f"distance and elevation must be 1-D of one length, got shapes {x.shape} and {z.shape}")
    if x.size < 2:
        raise ValueError(f"a profile needs at least two points, got {x.size}")
    if x.size > MAX_PROFILE_POINTS:
        raise ValueError(f"a profile may have at most {MAX_PROFILE_POINTS:,} points, got {x.size:,}")
    bad = ~(np.isfinite(x) & np.isfinite(z))
    if np.any(bad):
        raise ValueError(f"point {int(np.flatnonzero(bad)[0])} is not finite")
    decreasing = np.flatnonzero(np.diff(x) <= 0)
    if decreasing.size:
        i = int(decreasing[0]) + 1
        raise ValueError(
            f"point {i}: distance {float(x[i])!r} m is not greater than the previous {float(x[i - 1])!r} m"
        )
    return SampledRoad(x, z, name)


def from_csv(source, name: str | None = None) -> SampledRoad:
    """A measured profile from a CSV file or text: ``distance, elevation`` in metres.

    Comma- or whitespace-separated, one point per line; a first line that is
    not numeric is taken as a header; blank lines and lines starting with ``#``
    are skipped.

    Parameters
    ----------
    source : str, os.PathLike, bytes or file-like
        A path, the file's bytes (as uploaded), or an open text file.

    Raises
    ------
    ValueError
        ``line N: ...`` naming the first bad line: not two numbers, distance
        not increasing; or fewer than two points, or more than 1,000,000.
    """
    if isinstance(source, bytes):
        text, label = source.decode("utf-8-sig", errors="replace"), "uploaded profile"
    elif isinstance(source, (str, os.PathLike)) and "\n" not in str(source):
        with open(source, encoding="utf-8-sig") as handle:
            text, label = handle.read(), os.path.basename(str(source))
    elif isinstance(source, str):
        text, label = source, "profile"
    else:
        text, label = source.read(), "profile"
    distances, elevations, previous = [], [], None
    for number, line in enumerate(io.StringIO(text), start=1):
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        fields = stripped.replace(",", " ").replace(";", " ").split()
        try:
            if len(fields) != 2:
                raise ValueError
            x, z = float(fields[0]), float(fields[1])
            if not (math.isfinite(x) and math.isfinite(z)):
                raise ValueError
        except ValueError:
            if not distances and number == _first_content_line(text):
                continue  # a header
            raise ValueError(
                f"line {number}: expected two numbers 'distance, elevation' in metres, got {stripped[:60]!r}"
            ) from None
        if previous is not None and x <= previous:
            raise ValueError(f"line {number}: distance {x!r} m is not greater than the previous {previous!r} m")
        if len(distances) == MAX_PROFILE_POINTS:
            raise ValueError(f"line {number}: a profile may have at most {MAX_PROFILE_POINTS:,} points")
        distances.append(x)
        elevations.append(z)
        previous = x
    if len(distances) < 2:
        raise ValueError(f"a profile needs at least two points, got {len(distances)}")
    return profile(distances, elevations, name or label)


def _first_content_line(text: str) -> int:
    for number, line in enumerate(io.StringIO(text), start=1):
        if line.strip() and not line.strip().startswith("#"):
            return number
    return 0


from .tracks import TwoTrack  # noqa: E402, F401  (a pair of the roads above; imported last: it needs Road)

__all__.append("TwoTrack")
