"""How alike a road's left and right wheel paths are: coherence models, and two-track random roads.

The **coherence function** here is ``rho(n) = G_LR(n) / G(n)``: the cross-spectral
density of the two paths ``B`` metres apart over the PSD of either (the same
PSD on both), real and between 0 and 1 for these models. (Its square is the
magnitude-squared coherence ``|G_LR|^2 / (G_LL G_RR)`` a signal analyser shows.)

- ``"correlated"``: ``rho = 1``, both paths the same profile (the half car's road);
- ``"independent"``: ``rho = 0``;
- ``"isotropic"``: a surface whose statistics are the same in every direction
  (Robson, J. D., "Road surface description and vehicle response",
  Int. J. Vehicle Design 1(1), 1979; Kamash, K. M. A. and Robson, J. D., "The
  application of isotropy in road surface modelling", J. Sound Vib. 57(1), 1978):
  for ``G(n) ~ n^-w``, ``rho(n) = 2 / Gamma(nu) (pi n B)^nu K_nu(2 pi n B)``, ``nu = w / 2``
  (``K`` the modified Bessel function of the second kind); ``w = 2`` for ISO 8608
  gives ``rho = 2 pi n B K_1(2 pi n B)``;
- ``"parametric"``: the fitted model ``rho = [1 + (Omega B^a / Omega_p)^w]^-p``,
  ``Omega = 2 pi n`` [rad/m], with per-class parameters for ISO 8608 classes A-E
  (:data:`PARAMETRIC_CLASSES`, ``a = 1``, ``w = 2``) as Project Chrono's
  ``RandomSurfaceTerrain`` (R. Gericke) uses them, after Ammon, D., "Problems in
  road surface modelling", Vehicle System Dynamics 20(sup1), 1992, and Löhe, K.
  and Zehelein, T., on measured roads.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.special

from .roads import ISO8608_CLASSES, HarmonicRoad, SpectralRoad
from .tracks import TwoTrack
from .validation import positive

__all__ = ["COHERENCE_MODELS", "PARAMETRIC_CLASSES", "coherence", "two_track"]

#: The coherence models of :func:`coherence`, by name (module docstring).
COHERENCE_MODELS = ("correlated", "independent", "isotropic", "parametric")

#: ``(Omega_p [rad/m], p)`` of the parametric coherence per ISO 8608 class (a = 1, w = 2), as Project Chrono sets them.
PARAMETRIC_CLASSES = {"A": (8.5, 3.5), "B": (5.3, 2.2), "C": (3.0, 1.3), "D": (1.6, 0.8), "E": (0.8, 0.5)}


def _road_class(road) -> str:
    parameters = getattr(road, "parameters", {})
    if parameters.get("kind") != "iso8608" or parameters.get("road_class") not in PARAMETRIC_CLASSES:
        raise ValueError(
            "coherence 'parametric' has parameters for ISO 8608 classes "
            f"{', '.join(PARAMETRIC_CLASSES)} only (vdm.roads.iso8608), got {getattr(road, 'name', road)!r}"
        )
    return parameters["road_class"]


def _waviness(road) -> float:
    parameters = getattr(road, "parameters", {})
    if parameters.get("kind") != "iso8608":
        raise ValueError(
            "coherence 'isotropic' needs a power-law PSD G ~ n^-w: an ISO 8608 road (vdm.roads.iso8608), "
            f"got {getattr(road, 'name', road)!r}"
        )
    return 2.0  # ISO 8608: Gd(n) = Gd(n0) (n / n0)^-2


def coherence(model: str, wavenumber, separation: float, road=None) -> np.ndarray:
    """``rho(n)`` [-] of two paths ``separation`` metres apart at wavenumbers ``n`` [cycles/m] (module docstring).

    ``road`` is needed for ``"isotropic"`` (its PSD's slope) and ``"parametric"`` (its ISO 8608 class).
    """
    if model not in COHERENCE_MODELS:
        raise ValueError(f"coherence must be one of {', '.join(COHERENCE_MODELS)}, got {model!r}")
    n = np.asarray(wavenumber, dtype=float)
    separation = positive("track", separation, "m")
    if model == "correlated":
        return np.ones_like(n)
    if model == "independent":
        return np.zeros_like(n)
    if model == "isotropic":
        nu = _waviness(road) / 2
        argument = 2 * np.pi * n * separation
        return 2 / math.gamma(nu) * (argument / 2) ** nu * scipy.special.kv(nu, argument)
    omega_p, p = PARAMETRIC_CLASSES[_road_class(road)]
    return (1 + (2 * np.pi * n * separation / omega_p) ** 2) ** -p


def two_track(road: SpectralRoad, track: float, model: str = "isotropic", seed: int | None = None) -> TwoTrack:
    """A left and a right path ``track`` metres apart with ``road``'s PSD and the coherence ``model``.

    The left path is ``road`` itself. The right path's harmonic ``k`` is ``A_k Re[(rho_k e^{i phi_k}
    + sqrt(1 - rho_k^2) e^{i psi_k}) e^{i 2 pi n_k x}]``, ``psi_k`` independent phases (``seed``, default the
    road's seed + 1): over the ensemble of phases both paths have PSD ``G(n)`` and cross-spectrum
    ``rho(n) G(n)``, as the model says.
    """
    if not isinstance(road, SpectralRoad):
        raise TypeError(f"road must be a spectral road (vdm.roads.iso8608 or gillespie), got {type(road).__name__}")
    rho = coherence(model, road.wavenumber, track, road)
    other = np.random.default_rng(road.seed + 1 if seed is None else int(seed)).uniform(
        0, 2 * np.pi, road.wavenumber.size
    )
    blended = rho * np.exp(1j * road.phase) + np.sqrt(1 - rho**2) * np.exp(1j * other)
    right = HarmonicRoad(
        road.wavenumber,
        road.amplitude * np.abs(blended),
        np.angle(blended),
        name=f"{road.name}, right path ({model} coherence, {track:g} m)",
        parameters=dict(road.parameters, path="right", coherence=model, track=track),
        length=road.length,
    )
    return TwoTrack(road, right)


assert set(PARAMETRIC_CLASSES) <= set(ISO8608_CLASSES)
