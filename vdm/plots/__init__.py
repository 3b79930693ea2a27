"""Figures of vdm results: pure functions, a result in, a ``plotly.graph_objects.Figure`` out.

Every function takes the result, keyword options and (where it applies) a
``baseline`` result to draw faintly, and returns the figure. Units are in the
axis titles and hover text. Needs the ``plot`` extra (plotly).
"""

from .animation import MAX_FRAMES, drive, mode
from .car import pose, schematic
from .responses import frequency_response, time_response
from .road import profile, psd

__all__ = ["schematic", "pose", "frequency_response", "time_response", "profile", "psd", "drive", "mode", "MAX_FRAMES"]

from .ride import ride_psd, trade_off  # noqa: E402

__all__ += ["ride_psd", "trade_off"]
