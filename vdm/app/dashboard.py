"""The dashboard: the paper's six screens as tabs, sharing one :class:`~vdm.app.session.Session`."""

from __future__ import annotations

import ipywidgets as w

from .motion_screens import AnimationScreen, ModesScreen
from .ride_screen import RideScreen
from .response_screens import FrequencyScreen, ResponseScreen, TimeScreen, speed_control
from .session import Session
from .track_screen import TrackScreen
from .vehicle_screen import VehicleScreen
from .widgets import SharedFigure, guarded

STYLE = """
<style>
.vdm-table-ii td, .vdm-table-ii th, .vdm-modes td, .vdm-modes th, .vdm-stats td, .vdm-stats th { padding: 2px 8px; border-bottom: 1px solid #eee; }
.vdm-title { font-size: 20px; font-weight: 600; margin: 4px 0; }
</style>
"""


class Dashboard:
    """Build with ``Dashboard()``, show with ``display(dashboard.widget)`` or ``dashboard.show()``.

    Screens are built when first shown and refreshed only when their inputs
    changed (each result is computed once per change, in the session).
    """

    def __init__(self, session: Session | None = None):
        self.session = session or Session()
        speed = speed_control(self.session)
        self.live_figure = live_figure = SharedFigure()  # created once; the two response screens take turns
        self.screens = [
            VehicleScreen(self.session),
            TrackScreen(self.session),
            TimeScreen(self.session, speed, live_figure),
            FrequencyScreen(self.session, speed, live_figure),
            AnimationScreen(self.session),
            ModesScreen(self.session),
            RideScreen(self.session, speed, live_figure),
        ]
        self.tabs = w.Tab(children=[screen.widget for screen in self.screens])
        for index, screen in enumerate(self.screens):
            self.tabs.set_title(index, screen.title)
        self.tabs.observe(self._selected, names="selected_index")
        self.message = w.HTML()
        self.pin = w.Button(description="Pin as baseline", tooltip="draw the current design faintly on every screen, to compare changes with it")
        self.unpin = w.Button(description="Clear baseline", disabled=True)
        self.pin.on_click(lambda _: self._pin(self.session.vehicle))
        self.unpin.on_click(lambda _: self._pin(None))
        self.baseline_note = w.HTML()
        header = w.HTML(STYLE + "<div class='vdm-title'>vdm — vertical dynamics of a two-axle vehicle</div>"
                        "<small>4-DOF pitch-plane model of the VDM paper: body bounce and pitch, front and rear wheel hop.</small>")
        toolbar = w.HBox([self.pin, self.unpin, self.baseline_note], layout=w.Layout(align_items="center"))
        self.widget = w.VBox([header, toolbar, self.message, self.tabs, live_figure.box])
        self.tabs.selected_index = 0
        self.screens[0].show()

    def _selected(self, change) -> None:
        @guarded(lambda text: setattr(self.message, "value", text))
        def switch():
            for index, screen in enumerate(self.screens):
                if index != change["new"]:
                    screen.hide()
            selected = self.screens[change["new"]] if change["new"] is not None else None
            self.live_figure.set_visible(isinstance(selected, ResponseScreen))
            if selected is not None:
                selected.show()

        switch()

    def _pin(self, vehicle) -> None:
        self.session.update(baseline=vehicle)
        self.unpin.disabled = vehicle is None
        self.baseline_note.value = "<small>baseline pinned: drawn faintly (dotted) on every screen</small>" if vehicle is not None else ""

    def select(self, title: str) -> None:
        """Show the tab called ``title``."""
        self.tabs.selected_index = [s.title for s in self.screens].index(title)

    def show(self):
        from IPython.display import display

        display(self.widget)
        return self


def build(session: Session | None = None) -> Dashboard:
    """A dashboard on the paper's vehicle and track (or on ``session``)."""
    return Dashboard(session)
