"""Checkable exercises for the teaching labs (``notebooks/labs``).

An :class:`Exercise` knows how to compute its own answer from the model (no
hard-coded results) and says whether a student's answer is right, and if not,
why — without printing the answer.
"""

from __future__ import annotations

import math
from typing import Callable

__all__ = ["Exercise", "DesignTarget"]


class Exercise:
    """A numeric question with a tolerance and hints for the usual mistakes.

    Parameters
    ----------
    question : str
    solution : callable
        ``solution()`` returns the right answer (computed with vdm).
    unit : str
        Unit the answer is expected in.
    tolerance : float
        Relative tolerance (0.02 = 2 %).
    mistakes : dict, optional
        ``{factor: hint}``: if the answer is about ``factor`` x the right one,
        show the hint (for example ``{2.0: "per axle or per wheel?"}``).
    """

    def __init__(self, question: str, solution: Callable[[], float], unit: str, tolerance: float = 0.02, mistakes: dict | None = None):
        self.question, self._solution, self.unit, self.tolerance = question, solution, unit, tolerance
        self.mistakes = mistakes or {}

    def __repr__(self) -> str:
        return f"Exercise({self.question!r}, answer in {self.unit})"

    def verdict(self, answer) -> tuple[bool, str]:
        """``(right, message)`` for ``answer``; the message never contains the answer."""
        try:
            value = float(answer)
        except (TypeError, ValueError):
            return False, f"Give a number in {self.unit}, not {answer!r}."
        if not math.isfinite(value):
            return False, "Give a finite number."
        expected = self._solution()
        if math.isclose(value, expected, rel_tol=self.tolerance, abs_tol=1e-12):
            return True, f"Right (within {100 * self.tolerance:g} %)."
        if expected != 0 and value != 0:
            ratio = value / expected
            for factor, hint in self.mistakes.items():
                if math.isclose(ratio, factor, rel_tol=0.05):
                    return False, f"Not yet: {hint}"
        direction = "too high" if value > expected else "too low"
        return False, f"Not yet: {direction}. Check your units ({self.unit}) and the equation you used."

    def check(self, answer) -> bool:
        """Print whether ``answer`` is right and why; return True if it is."""
        right, message = self.verdict(answer)
        print(message)
        return right


class DesignTarget:
    """A design exercise: limits that a student's design must meet, checked with the model.

    ``measures(design)`` returns ``{name: value}``; ``limits`` is ``{name: (maximum, unit)}``.
    """

    def __init__(self, description: str, measures: Callable[..., dict], limits: dict):
        self.description, self._measures, self.limits = description, measures, limits

    def check(self, *design) -> bool:
        """Print each limit as met or not, with the design's value; True if all are met."""
        try:
            values = self._measures(*design)
        except (TypeError, ValueError) as error:
            print(f"That design is refused by the model: {error}")
            return False
        ok = True
        for name, (maximum, unit) in self.limits.items():
            met = values[name] <= maximum
            ok &= met
            print(f"{'✓' if met else '✗'} {name}: {values[name]:.3g} {unit} (limit {maximum:g} {unit})")
        print("All limits met: well done." if ok else "Not yet: change the spring and damper and try again.")
        return ok
