"""Small building blocks of the screens: a number control with its error, figure display, safe callbacks."""

from __future__ import annotations

import functools
import html
import json
import logging
import math
from typing import Callable

import ipywidgets as w
import plotly.graph_objects as go

log = logging.getLogger("vdm.app")

ERROR_STYLE = "color:#b00020;font-size:12px;"
LABEL_WIDTH = "200px"
FIGURE_WIDGET_WIDTH = 1150  # px


def error_html(message: str) -> str:
    """The HTML of an error message shown beside a control (escaped, never a traceback)."""
    return f'<span class="vdm-error" style="{ERROR_STYLE}">⚠ {html.escape(message)}</span>' if message else ""


def guarded(report: Callable[[str], None]):
    """Decorate a widget callback so no exception escapes to the kernel or the page.

    Model errors (``ValueError``, ``TypeError``) are shown with their message;
    anything else is logged on the server and shown as a one-line internal error.
    """

    def decorate(callback):
        @functools.wraps(callback)
        def wrapper(*args, **kwargs):
            try:
                return callback(*args, **kwargs)
            except (ValueError, TypeError) as error:
                report(str(error))
            except Exception as error:  # noqa: BLE001 - the kernel must never die on a callback
                log.exception("callback %s failed", callback.__name__)
                report(f"internal error ({type(error).__name__}); the last good result is kept")
            return None

        return wrapper

    return decorate


class NumberControl:
    """A slider with a typed value beside it, a unit, and an error message slot.

    The user works in display units (kN/m, mm, km/h ...); ``apply`` receives the
    SI value (display value x ``to_si``). If ``apply`` raises ``ValueError`` or
    ``TypeError`` the message appears beside the control and the previous
    result stays. A typed value outside the slider's range widens the range:
    it is never clamped.

    Parameters
    ----------
    label, unit : str
        Shown left of the slider and right of the typed value.
    value, minimum, maximum, step : float
        In display units.
    to_si : float
        Factor from display unit to SI.
    apply : callable
        ``apply(si_value)``; may raise ``ValueError``/``TypeError``.
    integer : bool
        Pass whole numbers as ``int`` (a fractional typed value is passed as is, for the model to refuse).
    """

    def __init__(self, label: str, unit: str, value: float, minimum: float, maximum: float, step: float, *, to_si: float = 1.0, apply: Callable[[float], None] | None = None, integer: bool = False, tooltip: str = ""):
        self.to_si, self.integer, self._apply, self._busy = to_si, integer, apply, False
        self.slider = w.FloatSlider(value=value, min=min(minimum, value), max=max(maximum, value), step=step, readout=False, continuous_update=False, layout=w.Layout(width="170px"))
        self.text = w.FloatText(value=value, step=step, layout=w.Layout(width="95px"))
        self.label = w.HTML(f'<span title="{html.escape(tooltip)}">{label}</span>', layout=w.Layout(width=LABEL_WIDTH))
        self.unit = w.HTML(unit, layout=w.Layout(width="90px"))
        self.error = w.HTML("", layout=w.Layout(width="auto"))
        self.box = w.HBox([self.label, self.slider, self.text, self.unit, self.error], layout=w.Layout(align_items="center"))
        self.slider.observe(self._from_slider, names="value")
        self.text.observe(self._from_text, names="value")

    @property
    def value(self) -> float:
        """Current value in display units."""
        return self.text.value

    def si_value(self):
        """Current value in SI units (an ``int`` for an integer control with a whole value)."""
        value = self.text.value * self.to_si
        if self.integer and float(value).is_integer():
            return int(value)
        return value

    def set(self, value: float, *, notify: bool = False) -> None:
        """Show ``value`` (display units) without calling ``apply`` unless ``notify``."""
        self._busy = True
        try:
            self._widen(value)
            self.slider.value = value
            self.text.value = value
            self.error.value = ""
        finally:
            self._busy = False
        if notify:
            self._run()

    def show_error(self, message: str) -> None:
        self.error.value = error_html(message)

    def _widen(self, value: float) -> None:
        if math.isfinite(value):
            if value > self.slider.max:
                self.slider.max = value
            if value < self.slider.min:
                self.slider.min = value

    def _from_slider(self, change) -> None:
        if self._busy:
            return
        self._busy = True
        try:
            self.text.value = change["new"]
        finally:
            self._busy = False
        self._run()

    def _from_text(self, change) -> None:
        if self._busy:
            return
        self._busy = True
        try:
            self._widen(change["new"])
            if math.isfinite(change["new"]):
                self.slider.value = change["new"]
        finally:
            self._busy = False
        self._run()

    def _run(self) -> None:
        if self._apply is None:
            return
        try:
            self._apply(self.si_value())
        except (ValueError, TypeError) as error:
            self.show_error(str(error))
        except Exception as error:  # noqa: BLE001 - never let a callback kill the kernel
            log.exception("control %s failed", self.label.value)
            self.show_error(f"internal error ({type(error).__name__}); the last good result is kept")
        else:
            self.error.value = ""


def figure_bundle(figure: go.Figure) -> dict:
    """A display_data output of a plain figure, rendered by plotly's mime renderer (offline)."""
    spec = json.loads(figure.to_json())
    spec["config"] = {"displaylogo": False, "responsive": True}
    return {"output_type": "display_data", "data": {"application/vnd.plotly.v1+json": spec, "text/plain": "<plotly figure>"}, "metadata": {}}


def show_figure(output: w.Output, figure: go.Figure) -> None:
    """Replace what ``output`` shows with ``figure`` (a plain, client-side figure).

    Sets ``Output.outputs`` directly, which works from callbacks and threads alike.
    """
    output.outputs = (figure_bundle(figure),)


def sync_figure_widget(widget: go.FigureWidget, figure: go.Figure) -> None:
    """Make a live ``FigureWidget`` show ``figure``, in one batch update.

    Same trace count and types: the traces are updated in place (fast path,
    only changed properties travel); otherwise the traces are replaced.
    """
    new_traces = figure.data
    same_shape = len(widget.data) == len(new_traces) and all(a.type == b.type for a, b in zip(widget.data, new_traces))
    with widget.batch_update():
        if same_shape:
            for old, new in zip(widget.data, new_traces):
                spec = new.to_plotly_json()
                spec.pop("type", None)
                old.update(spec, overwrite=True)
        else:
            widget.data = []
            widget.add_traces(list(new_traces))
        widget.layout = figure.layout
        # an anywidget FigureWidget does not follow its container's width (plotly.py #5208)
        widget.layout.width = FIGURE_WIDGET_WIDTH
