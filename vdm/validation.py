"""The one check every analysis argument that must be a positive number goes through."""

from __future__ import annotations

import math
import numbers


def positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float, or raise ``ValueError`` unless it is a finite real number > 0.

    The message names the argument, the unit and the value: ``"speed must be a
    finite number > 0 m/s, got 0.0"``. Nothing is clamped.
    """
    ok = not isinstance(value, bool) and isinstance(value, numbers.Real) and math.isfinite(value) and value > 0
    if not ok:
        raise ValueError(f"{name} must be a finite number > 0{' ' + unit if unit else ''}, got {value!r}")
    return float(value)
