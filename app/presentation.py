"""Presentation mode: ``?present=1`` or the "Present" button, for a projector in a classroom.

The sidebar of controls is hidden (a "Controls" toggle brings it back over the page),
every text of every Bokeh figure of the page is set to at least :data:`MIN_PLOT_TEXT_PX`
(titles, axis labels, tick labels, legends, labels, colour bars: every ``*text_font_size``
property of every model of the figures), line widths grow by :data:`LINE_WIDTH_FACTOR` and
figure heights by :data:`HEIGHT_FACTOR`, and
the status and lesson texts are set in :data:`PRESENT_TEXT_PX`, and the controls a presenter
clicks (its own buttons and those given to :meth:`Presentation.add_controls`, e.g. the lesson's
Prev / Next) get :data:`PRESENT_CONTROL_PX` text, :data:`PRESENT_CONTROL_HEIGHT` and
:data:`CONTROL_WIDTH_FACTOR` times their width. Leaving the mode restores each value that was
changed.

:class:`Presentation` is an :class:`app.url.UrlPart`: ``present`` is kept in the URL like
the lesson's ``lesson`` and ``step``, so a projected link opens in presentation mode.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

import panel as pn
import param
from bokeh.models import Plot

from app import markup

__all__ = ["Presentation", "MIN_PLOT_TEXT_PX", "PRESENT_TEXT_PX", "PRESENT_CONTROL_PX",
           "PRESENT_CONTROL_HEIGHT", "font_px"]

#: Smallest text of a plot in presentation mode [px] (readable from the back of a room
#: at 1920x1080: 18 px is about a 1/60 of the height).
MIN_PLOT_TEXT_PX = 18
#: Status line and lesson texts in presentation mode [px].
PRESENT_TEXT_PX = 24
#: Plot text grows by this factor (and at least to :data:`MIN_PLOT_TEXT_PX`).
TEXT_FACTOR = 1.5
LINE_WIDTH_FACTOR = 1.6
#: Figures grow taller by this factor: the larger titles, ticks and legends take room that
#: would otherwise come out of the plotting area.
HEIGHT_FACTOR = 1.25

#: Text [px] and height [px] of the buttons and selects a presenter clicks from across a
#: room (a browser's default button is 13 px text, 31 px tall), and their growth in width.
PRESENT_CONTROL_PX = 20
PRESENT_CONTROL_HEIGHT = 48
CONTROL_WIDTH_FACTOR = 1.4

_PX_PER = {"px": 1.0, "pt": 4.0 / 3.0, "em": 16.0, "rem": 16.0}


def font_px(size: str) -> float:
    """A CSS font size in pixels ('9pt' -> 12.0); em and rem counted at 16 px.

    >>> font_px("9pt"), font_px("13px"), font_px("1.2em")
    (12.0, 13.0, 19.2)
    """
    m = re.fullmatch(r"\s*([\d.]+)\s*(px|pt|em|rem)\s*", size)
    if m is None:
        raise ValueError(f"font size {size!r} is not a number of px, pt, em or rem")
    return round(float(m[1]) * _PX_PER[m[2]], 6)


def _value(spec) -> object:
    """The fixed value of a Bokeh property (``v``, ``{'value': v}`` or ``value(v)``), else None."""
    if isinstance(spec, dict):
        return spec.get("value")
    if isinstance(spec, str | int | float):
        return spec
    return getattr(spec, "value", None)


class Presentation(pn.viewable.Viewer):
    """The "Present" button, the "Controls" toggle and the restyling of the page.

    Parameters
    ----------
    sidebar : Viewable
        Hidden in presentation mode unless the toggle shows it.
    figures : callable
        Returns the Bokeh models (figures, layouts) whose text and lines are enlarged.
    texts : iterable of panes
        HTML panes set in :data:`PRESENT_TEXT_PX` (status, lesson text).
    """

    present = param.Boolean(default=False, doc="Whether the page is in presentation mode.")
    show_controls = param.Boolean(default=False, doc="Controls shown in presentation mode.")

    def __init__(self, sidebar, figures, texts: Iterable, **params) -> None:
        super().__init__(**params)
        self.sidebar, self._figures, self.texts = sidebar, figures, list(texts)
        self._saved: dict[tuple[int, str], tuple[object, object]] = {}
        self.button = pn.widgets.Button(label="Present", width=150, css_classes=["present-button"],
                                        margin=(5, 10))
        self.button.on_click(lambda event: setattr(self, "present", not self.present))
        self.controls_toggle = pn.widgets.Toggle(label="Controls", width=110, visible=False,
                                                 css_classes=["controls-toggle"], margin=(5, 5))
        self.controls_toggle.link(self, value="show_controls")
        self.controls: list = [self.button, self.controls_toggle]
        self.param.watch(self._apply, ["present", "show_controls"])

    def add_controls(self, widgets: Iterable) -> None:
        """Also enlarge ``widgets`` (Panel buttons, selects) in presentation mode."""
        for widget in widgets:
            if all(widget is not known for known in self.controls):
                self.controls.append(widget)
                if self.present:
                    self._restyle_control(widget, True)

    def __panel__(self):
        return pn.Row(self.button, self.controls_toggle, margin=0)

    # ------------------------------------------------------------------ styling
    def _apply(self, *events) -> None:
        on = self.present
        self.button.label = "Exit presentation" if on else "Present"
        self.controls_toggle.visible = on
        self.sidebar.visible = not on or self.show_controls
        if any(e.name == "present" for e in events):
            if not on:
                self.controls_toggle.value = False  # the next presentation starts without
            with pn.io.hold():
                self._restyle(on)

    def _restyle(self, on: bool) -> None:
        for plot in self._plots():
            self._set(plot, "height", on, int, lambda v: round(v * HEIGHT_FACTOR))
        for model in self._models():
            for name in model.properties():
                if name.endswith("text_font_size"):
                    self._set(model, name, on, str, self._bigger_font)
                elif name == "line_width":
                    self._set(model, name, on, int | float, lambda v: v * LINE_WIDTH_FACTOR)
        size = f"{PRESENT_TEXT_PX}px"
        for pane in self.texts:
            styles = dict(pane.styles)
            key = (id(pane), "font-size")
            if on:
                self._saved.setdefault(key, (pane, styles.get("font-size")))
                styles["font-size"] = size
            elif key in self._saved:
                styles["font-size"] = self._saved.pop(key)[1]
            pane.styles = {k: v for k, v in styles.items() if v is not None}
        for widget in self.controls:
            self._restyle_control(widget, on)

    def _restyle_control(self, widget, on: bool) -> None:
        """Text size (a stylesheet in the widget's shadow root), height and width."""
        key = (id(widget), "control")
        if on and key not in self._saved:
            self._saved[key] = (widget, (widget.stylesheets, widget.height, widget.width))
            css = (f".bk-btn, .bk-input {{ font-size: {PRESENT_CONTROL_PX}px; "
                   f"min-height: {PRESENT_CONTROL_HEIGHT}px; }}")
            widget.param.update(
                stylesheets=[*widget.stylesheets, css],
                height=max(widget.height or 0, PRESENT_CONTROL_HEIGHT),
                width=None if widget.width is None else round(widget.width
                                                              * CONTROL_WIDTH_FACTOR))
        elif not on and key in self._saved:
            stylesheets, height, width = self._saved.pop(key)[1]
            widget.param.update(stylesheets=stylesheets, height=height, width=width)

    @staticmethod
    def _bigger_font(value: str) -> str:
        return f"{max(MIN_PLOT_TEXT_PX, round(TEXT_FACTOR * font_px(value)))}px"

    def _set(self, model, name: str, on: bool, kind, grow) -> None:
        key = (id(model), name)
        if on:
            value = _value(getattr(model, name))
            if key in self._saved or not isinstance(value, kind) or isinstance(value, bool):
                return
            try:
                new = grow(value)
            except ValueError:  # a size in units we do not scale (e.g. a percentage)
                return
            self._saved[key] = (model, getattr(model, name))
            setattr(model, name, new)
        elif key in self._saved:
            setattr(model, name, self._saved.pop(key)[1])

    def _plots(self) -> list:
        """The page's figures (a figure given inside a layout is found in it)."""
        return list({id(p): p for root in self._figures()
                     for p in root.select({"type": Plot})}.values())

    def _models(self) -> list:
        """Every model inside the page's figures (axes, titles, legends, glyphs, labels)."""
        seen: dict[int, object] = {}
        for plot in self._plots():
            for model in plot.references():
                seen.setdefault(id(model), model)
        return list(seen.values())

    # --------------------------------------------------------------------- URL
    url_parameters = ("present",)

    def url_query(self) -> dict[str, str]:
        """``{"present": "1"}`` in presentation mode, else nothing."""
        return {"present": "1"} if self.present else {}

    def read_url(self, query: Mapping[str, object]) -> list[str]:
        """Apply ``?present=1`` (or ``0``); absent means off. Returns what was rejected."""
        raw = query.get("present")
        if raw is None:
            self.present = False
            return []
        value = str(raw[-1] if isinstance(raw, list | tuple) and raw else raw)
        if value not in ("0", "1"):
            return [f'URL parameter "present={markup.shorten(value)}" was ignored: '
                    "expected 1 (presentation mode) or 0."]
        self.present = value == "1"
        return []
