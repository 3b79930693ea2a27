"""Roads with two tracks: a left and a right wheel path, for models that roll."""

from __future__ import annotations

import dataclasses

from .roads import Road

__all__ = ["TwoTrack"]


@dataclasses.dataclass(frozen=True)
class TwoTrack:
    """A road whose left and right wheel paths differ: ``left`` and ``right`` profiles of the same length.

    Distances run along the road as for any :class:`~vdm.roads.Road`; the left path is under the
    wheels with ``y > 0`` (ISO 8855: y to the left), the right under ``y < 0``. A single-track road
    (any ``Road``) drives both sides alike.
    """

    left: Road
    right: Road

    def __post_init__(self):
        for side in ("left", "right"):
            road = getattr(self, side)
            if not isinstance(road, Road):
                raise TypeError(f"TwoTrack.{side} must be a vdm road (vdm.roads), got {type(road).__name__}")
        if abs(self.left.length - self.right.length) > 1e-9 * max(self.left.length, self.right.length):
            raise ValueError(
                f"TwoTrack.left and TwoTrack.right must have the same length, got {self.left.length:g} m and "
                f"{self.right.length:g} m"
            )

    @property
    def name(self) -> str:
        return f"left: {self.left.name}; right: {self.right.name}"

    @property
    def length(self) -> float:
        """[m]."""
        return self.left.length

    @property
    def shortest_feature(self) -> float | None:
        """The shorter of the two paths' shortest features [m] (``None`` if neither has one)."""
        features = [f for f in (self.left.shortest_feature, self.right.shortest_feature) if f]
        return min(features) if features else None

    def side(self, y: float) -> Road:
        """The path under a wheel at ``y`` [m] (> 0 left, < 0 right)."""
        if y == 0:
            raise ValueError("a wheel on the centre line (y = 0) has no track of a TwoTrack road: give it one road")
        return self.left if y > 0 else self.right
