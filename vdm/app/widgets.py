"""Small building blocks of the screens: a number control with its error, figure display, safe callbacks."""

from __future__ import annotations

import base64
import functools
import html
import json
import logging
import math
from typing import Callable

import ipywidgets as w
from ipywidgets import widget_string  # HTMLStyle, DescriptionStyle are not exported at the top level
import numpy as np
import plotly.graph_objects as go
import plotly.utils

log = logging.getLogger("vdm.app")

ERROR_STYLE = "color:#b00020;font-size:12px;"
LABEL_WIDTH = "175px"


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


_SHARED: dict = {}


def shared(key: str, make: Callable[[], w.Widget]) -> w.Widget:
    """One widget (a Layout or a Style nobody changes) shared by every control that asks for ``key``.

    Every widget has its own Layout and Style model unless given one; the page's
    widget manager asks the kernel for the state of each model, so a dashboard of
    456 models took 40 s to come alive with 30 visitors starting at once. A
    control's fixed layouts and styles are shared instead (ipywidgets allows one
    Layout or Style for many widgets). Made on first use, per kernel, and made
    again if it was closed.
    """
    widget = _SHARED.get(key)
    if widget is None or widget.comm is None:
        widget = _SHARED[key] = make()
    return widget


def _fixed_layout(**spec) -> w.Layout:
    return shared("layout " + repr(sorted(spec.items())), lambda: w.Layout(**spec))


def parse_number(text: str) -> float:
    """The number a student typed: a decimal point or a decimal comma, nothing dropped.

    ``"1.5"``, ``"1,5"`` and ``" 2e3 "`` are numbers; ``"1,000.5"`` (two marks),
    ``""`` and ``"abc"`` raise ``ValueError`` saying why. ``inf`` and ``nan`` are
    returned as such for the model to refuse with its own message.
    """
    cleaned = text.strip().replace(" ", "")
    if not cleaned:
        raise ValueError("the field is empty: type a number")
    if "," in cleaned:
        if "." in cleaned or cleaned.count(",") > 1:
            raise ValueError(f"{text!r} mixes decimal marks: type one number with one decimal point or comma, e.g. 1.5")
        cleaned = cleaned.replace(",", ".")
    try:
        return float(cleaned)
    except ValueError:
        raise ValueError(f"{text!r} is not a number: type digits, e.g. 1.5") from None


def format_number(value: float) -> str:
    """A value as the field shows it: up to 10 significant digits, no trailing zeros."""
    return f"{value:.10g}"


WARNING_STYLE = "color:#8a5300;font-size:12px;"


class NumberControl:
    """A slider with a typed value beside it, a unit, and one message slot.

    The user works in display units (kN/m, mm, km/h ...); ``apply`` receives the
    SI value (display value x ``to_si``). Values change only by a deliberate
    entry (typed and Enter, or the field left) or a slider move: the field is a
    text field, so a scroll wheel over it changes nothing. A decimal comma is
    read as a decimal point; text that is not a number is refused with a
    message. If ``apply`` raises ``ValueError`` or ``TypeError`` its message
    appears beside the control, the field goes back to the value in use, and
    the previous result stays. A value outside the slider's range (the usual
    range) is taken, with a warning beside it; the slider keeps its range and
    rests at its end. Nothing is clamped: the value in use is the typed one.

    Parameters
    ----------
    label, unit : str
        Shown left of the slider and right of the typed value.
    value, minimum, maximum, step : float
        In display units; ``minimum`` to ``maximum`` is also the usual range warned outside of.
    to_si : float
        Factor from display unit to SI.
    apply : callable
        ``apply(si_value)``; may raise ``ValueError``/``TypeError``.
    integer : bool
        Pass whole numbers as ``int`` (a fractional typed value is passed as is, for the model to refuse).
    tooltip : str
        Shown when the pointer rests on the label.
    note : ipywidgets.Widget, optional
        Shown after the unit (e.g. the speed in m/s beside km/h); the owner keeps it up to date.
    usual : str
        What the usual range is usual for, in the warning ("for a car").
    """

    def __init__(self, label: str, unit: str, value: float, minimum: float, maximum: float, step: float, *, to_si: float = 1.0, apply: Callable[[float], None] | None = None, integer: bool = False, tooltip: str = "", note: w.Widget | None = None, usual: str = ""):
        self.to_si, self.integer, self.apply, self._busy = to_si, integer, apply, False
        self.unit_text, self.usual, self.note = unit, usual, note
        self._value = float(value)
        html_style = shared("HTMLStyle", widget_string.HTMLStyle)
        self.slider = w.FloatSlider(value=min(max(value, minimum), maximum), min=minimum, max=maximum, step=step, readout=False, continuous_update=False,
                                    layout=_fixed_layout(width="140px"), style=shared("SliderStyle", w.SliderStyle))
        self.text = w.Text(value=format_number(value), continuous_update=False, layout=_fixed_layout(width="95px"), style=shared("TextStyle", widget_string.TextStyle))
        self.label = w.HTML(f'<span title="{html.escape(tooltip)}">{label}</span>', layout=_fixed_layout(width=LABEL_WIDTH), style=html_style)
        self.unit = w.HTML(unit, layout=_fixed_layout(width="90px"), style=html_style)
        self.error = w.HTML("", layout=_fixed_layout(width="auto"), style=html_style)
        parts = [self.label, self.slider, self.text, self.unit] + ([note] if note is not None else []) + [self.error]
        self.box = w.HBox(parts, layout=_fixed_layout(align_items="center"))
        self.box.add_class("vdm-number")
        self.slider.observe(self._from_slider, names="value")
        self.text.observe(self._from_text, names="value")

    @property
    def value(self) -> float:
        """The value in use, in display units (the last one typed or slid that was accepted)."""
        return self._value

    def si_value(self):
        """The value in use in SI units (an ``int`` for an integer control with a whole value)."""
        value = self._value * self.to_si
        if self.integer and float(value).is_integer():
            return int(value)
        return value

    def set(self, value: float, *, notify: bool = False) -> None:
        """Show ``value`` (display units) as the value in use, without calling ``apply`` unless ``notify``."""
        previous = self._value
        self._value = float(value)
        self._show(self._value)
        self.error.value = self._warning(self._value)
        if notify:
            self._run(previous)

    def show_error(self, message: str) -> None:
        self.error.value = error_html(message)

    def _warning(self, value: float) -> str:
        low, high = self.slider.min, self.slider.max
        if not math.isfinite(value) or low <= value <= high:
            return ""
        where = f" {self.usual}" if self.usual else ""
        return (f'<span class="vdm-warning" style="{WARNING_STYLE}">⚠ {html.escape(format_number(value))} {html.escape(self.unit_text)} is outside the usual range'
                f'{html.escape(where)}: {format_number(low)}–{format_number(high)} {html.escape(self.unit_text)}; taken as typed</span>')

    def _show(self, value: float) -> None:
        """Put ``value`` in the field and the slider (at its end if outside its range), with no callback."""
        self._busy = True
        try:
            self.text.value = format_number(value)
            if math.isfinite(value):
                self.slider.value = min(max(value, self.slider.min), self.slider.max)
        finally:
            self._busy = False

    def _from_slider(self, change) -> None:
        if self._busy:
            return
        previous = self._value
        self._value = float(change["new"])
        self._show(self._value)
        self._run(previous)

    def _from_text(self, change) -> None:
        if self._busy:
            return
        try:
            typed = parse_number(change["new"])
        except ValueError as error:
            self.show_error(f"{error}; the value in use is still {format_number(self._value)} {self.unit_text}")
            self._show(self._value)
            return
        previous = self._value
        self._value = typed
        self._show(typed)
        self._run(previous)

    def _run(self, previous: float) -> None:
        """Apply the value in use; if the model refuses it, go back to ``previous`` and say why."""
        if self.apply is None:
            self.error.value = self._warning(self._value)
            return
        failed = []

        @guarded(lambda text: failed.append(text))
        def apply():
            self.apply(self.si_value())

        apply()
        if failed:
            refused = self._value
            self._value = previous
            self._show(previous)
            self.show_error(f"{failed[0]} (typed {format_number(refused)} {self.unit_text}; the value in use is still {format_number(previous)} {self.unit_text})")
        else:
            self.error.value = self._warning(self._value)


def on_upload(upload: w.FileUpload, parse: Callable[[str, bytes], object], accept: Callable[[object, str], None], report: Callable[[str], None]) -> None:
    """Wire a file upload: ``accept(parse(name, content), name)`` for the file chosen.

    ``parse`` may raise ``ValueError`` / ``TypeError`` (or ``RecursionError`` for a
    deeply nested JSON file): ``report`` then gets ``"<file name>: <message>"``
    and nothing is applied. Anything else is caught by :func:`guarded`.
    """

    @guarded(report)
    def changed(change) -> None:
        files = change["new"]
        if not files:
            return
        item = files[0]
        name = item.get("name") or "file"
        try:
            value = parse(name, bytes(item["content"]))
        except (ValueError, TypeError, RecursionError) as error:
            report(f"{name}: {error}")
            return
        accept(value, name)

    upload.observe(changed, names="value")


#: plotly's configuration of every figure: no logo, and no "Share chart" button (the JupyterLab renderer
#: turns plotly's send-to-cloud button on; the app is offline and read-only). PNG download stays.
FIGURE_CONFIG = {"displaylogo": False, "responsive": True, "showSendToCloud": False, "showEditInChartStudio": False,
                 "modeBarButtonsToRemove": ["sendDataToCloud", "editInChartStudio"], "toImageButtonOptions": {"format": "png", "scale": 2}}


def percent_cell(value: float, baseline: float) -> str:
    """A table cell: the change from ``baseline`` to ``value`` in percent of the baseline (blank if it is 0)."""
    return f"<td>{100 * (value - baseline) / baseline:+.1f} %</td>" if baseline else "<td></td>"


def difference_cells(value: float, baseline: float, digits: str = ".4g") -> str:
    """Two table cells: ``value - baseline`` and :func:`percent_cell`."""
    return f"<td>{value - baseline:+{digits}}</td>" + percent_cell(value, baseline)


def csv_text(columns: list[tuple[str, object]]) -> str:
    """CSV of equal-length columns, ``[("time [s]", values), ...]``: a header naming each column with its unit, then rows (NaN left empty)."""
    import csv
    import io

    arrays = [np.asarray(values).ravel() for _, values in columns]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([header for header, _ in columns])
    for row in zip(*arrays):
        writer.writerow(["" if isinstance(v, (float, np.floating)) and np.isnan(v) else f"{v:.10g}" if isinstance(v, (float, np.floating)) else v for v in row])
    return buffer.getvalue()


class CsvExport:
    """A "Download CSV" button for a figure's or table's data, built only when asked for.

    ``columns()`` returns ``[(header with unit, values), ...]`` in SI units; the
    click turns it into a download link beside the button (a data: URL, offline).
    The owner calls :meth:`reset` when the data change, so no stale file is offered.
    """

    def __init__(self, filename: str, columns: Callable[[], list[tuple[str, object]]], description: str = "Download CSV"):
        self.filename, self.columns = filename, columns
        self.button = w.Button(description=description, tooltip=f"the data of this view as {filename}, SI units, one column per quantity", layout=w.Layout(width="auto"))
        self.link = w.HTML()
        self.box = w.HBox([self.button, self.link], layout=w.Layout(align_items="center"))
        self.button.on_click(lambda _: self._build())

    def reset(self) -> None:
        self.link.value = ""

    def _build(self) -> None:
        @guarded(lambda text: setattr(self.link, "value", error_html(text)))
        def build():
            text = csv_text(self.columns())
            payload = base64.b64encode(text.encode()).decode()
            self.link.value = (f'<a download="{html.escape(self.filename)}" href="data:text/csv;base64,{payload}" style="margin:0 8px">'
                               f"⤓ {html.escape(self.filename)} ({len(text) / 1000:.0f} kB)</a>")

        build()


def figure_bundle(figure: go.Figure) -> dict:
    """A display_data output of a plain figure, rendered by plotly's mime renderer (offline)."""
    spec = json.loads(figure.to_json())
    spec["config"] = FIGURE_CONFIG
    return {"output_type": "display_data", "data": {"application/vnd.plotly.v1+json": spec, "text/plain": "<plotly figure>"}, "metadata": {}}


def show_figure(output: w.Output, figure: go.Figure) -> None:
    """Replace what ``output`` shows with ``figure`` (a plain, client-side figure).

    Sets ``Output.outputs`` directly, which works from callbacks and threads alike.
    """
    output.outputs = (figure_bundle(figure),)


def display_precision(values) -> np.ndarray:
    """``values`` as float32, the precision the live figure is sent with.

    plotly sends numpy arrays to the browser as binary typed arrays, so
    float32 halves every update; its 7 significant digits are more than any
    screen shows (relative error below 6e-8).
    """
    return np.asarray(values, dtype=np.float32)


def _paths(layout: dict, prefix: str = "") -> set[str]:
    """Every property path of a plotly layout (``"xaxis.type"``); lists (shapes, annotations) count as one."""
    paths = set()
    for key, value in layout.items():
        path = prefix + key
        paths |= _paths(value, path + ".") if isinstance(value, dict) and value else {path}
    return paths


def _absent_prefix(path: str, layout: dict) -> str:
    """The shortest prefix of ``path`` missing from ``layout``: a whole ``xaxis2``, not its ``xaxis2.title``."""
    parts, node = path.split("."), layout
    for depth, key in enumerate(parts):
        if not isinstance(node, dict) or key not in node:
            return ".".join(parts[:depth + 1])
        node = node[key]
    return path


def _column_width_widget():
    """A widget that reports the width [px] of the column it sits in (``.vdm-live``), as the browser lays it out.

    An anywidget (installed with plotly's FigureWidget, which is one): a few lines of JavaScript with a
    ResizeObserver, no file served. The live figure takes this width; plotly's FigureWidget does not
    follow its container by itself (plotly.py #5208).
    """
    import anywidget
    import traitlets

    class ColumnWidth(anywidget.AnyWidget):
        _esm = """
        export default { render({ model, el }) {
          el.style.height = "0px";
          const column = () => el.closest(".vdm-live") || el.parentElement;
          const report = () => { const box = column(); const width = box ? Math.round(box.clientWidth) : 0;
                                 if (width > 0 && width !== model.get("width")) { model.set("width", width); model.save_changes(); } };
          const observer = new ResizeObserver(report);
          requestAnimationFrame(() => { const box = column(); if (box) observer.observe(box); report(); });
          return () => observer.disconnect();
        } };
        """
        width = traitlets.Int(0).tag(sync=True)

    return ColumnWidth()


class SharedFigure:
    """One live ``FigureWidget`` that several screens take turns to draw into.

    Every FigureWidget ships the whole plotly.js bundle to the page (~5 MB,
    DESIGN.md); the time and frequency screens are never visible together,
    so they share one. It is displayed once, under the tabs, and shown only
    while one of its screens is selected: moving a FigureWidget view between
    containers broke its rendering ("Error setting state: gd.data must be an
    array" in the browser), so it never moves.
    """

    def __init__(self):
        self._widget: go.FigureWidget | None = None
        self.box = w.VBox([], layout=w.Layout(display="none"))
        self.box.add_class("vdm-live")
        self.owner = None
        self.key = None
        self._layout: dict | None = None
        self._styles: list[dict] = []

    @property
    def widget(self) -> go.FigureWidget:
        """The FigureWidget, created on first use (its bundle is sent to the page then)."""
        if self._widget is None:
            self._widget = go.FigureWidget()
            self._widget._config = FIGURE_CONFIG  # plotly's FigureWidget takes its plotly.js config from this synced trait
            self._column = _column_width_widget()
            self._column.observe(lambda change: self._fit(change["new"]), names="width")
            self.box.children = (self._column, self._widget)
        return self._widget

    def _fit(self, width: int) -> None:
        """Make the live figure as wide as its column [px] (reported by the browser)."""
        if width >= 200 and self._widget is not None and self._widget.layout.width != width:
            self._widget.layout.width = width

    def set_visible(self, visible: bool) -> None:
        self.box.layout.display = "" if visible else "none"

    def update_data(self, owner, key, series) -> bool:
        """Fast path: if ``owner`` drew the figure now shown with the same ``key``
        (everything but the data), send only the new (x, y) of each trace.

        Returns False (nothing sent) when a full :meth:`show` is needed.
        """
        if self.owner is not owner or key is None or key != self.key or len(series) != len(self.widget.data) or not series:
            return False
        with self.widget.batch_update():
            for trace, (x, y) in zip(self.widget.data, series):
                trace.x, trace.y = display_precision(x), display_precision(y)
        return True

    def show(self, owner, figure: go.Figure, key=None) -> None:
        """Make the widget show ``figure`` for ``owner``, sending as little as possible.

        Traces whose style is unchanged get only their new ``x``/``y`` (a
        restyle, as the control page's slider does); the layout is sent only
        when it differs from the one shown.
        """
        widget = self.widget
        column = getattr(self, "_column", None)
        figure.layout.width = column.width if column is not None and column.width >= 200 else None  # its column's width, as the browser reports it
        layout = figure.layout.to_plotly_json()
        same_types = len(widget.data) == len(figure.data) and all(a.type == b.type for a, b in zip(widget.data, figure.data))
        specs = [trace.to_plotly_json() for trace in figure.data]
        data = [{key: spec.pop(key) for key in ("x", "y") if key in spec} for spec in specs]
        specs = [json.dumps(spec, cls=plotly.utils.PlotlyJSONEncoder, sort_keys=True) for spec in specs]  # comparable, arrays included
        with widget.batch_update():
            if same_types and self.owner is owner:
                for old, style, previous, values in zip(widget.data, specs, self._styles, data):
                    if style != previous:
                        old.update({k: v for k, v in json.loads(style).items() if k != "type"}, overwrite=True)
                    for key, value in values.items():
                        setattr(old, key, value)
            else:
                widget.data = []
                for trace in figure.data:
                    trace.x, trace.y = display_precision(trace.x), display_precision(trace.y)
                widget.add_traces(list(figure.data))
        if layout != self._layout or self.owner is not owner:
            if self._layout is not None:
                # Assigning a layout sends only the new one: what the old one had and the new lacks (a second
                # subplot's axes, shapes, a log axis) would stay in the browser. Remove it there first, once
                # the traces that used it are gone (else plotly.js writes an axis type back).
                stale = sorted({_absent_prefix(path, layout) for path in _paths(self._layout) - _paths(layout)})
                if stale:
                    widget.plotly_relayout({path: None for path in stale})
            widget.layout = figure.layout
            self._layout = layout
        self._styles = specs
        self.owner, self.key = owner, key
