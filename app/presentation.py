"""Presentation mode: ``?present=1`` or the "Present" button, for a projector in a classroom.

The sidebar of controls is hidden (a "Controls" toggle brings it back over the page),
every text of every Bokeh figure of the page is set to at least :data:`MIN_PLOT_TEXT_PX`
(titles, axis labels, tick labels, legends, labels, colour bars: every ``*text_font_size``
property of every model of the figures), line widths grow by :data:`LINE_WIDTH_FACTOR` and
figure heights by :data:`HEIGHT_FACTOR`, and
the status and lesson texts are set in :data:`PRESENT_TEXT_PX`, and the buttons a presenter
clicks (the mode's own and those of the layouts given to :meth:`Presentation.add_controls`,
e.g. the lesson's Prev / Next) get :data:`PRESENT_CONTROL_PX` text and
:data:`PRESENT_CONTROL_HEIGHT`. Leaving the mode restores each value that was changed.

The buttons are enlarged by two CSS custom properties set on their layout (inherited through
the shadow roots by :data:`CONTROL_STYLESHEET`, given to each button once): one change per
layout, not a re-render and re-layout per button (that tripled the time to enter and leave the
mode on a busy machine).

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
           "PRESENT_CONTROL_HEIGHT", "CONTROL_STYLESHEET", "font_px"]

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

#: Text [px] and height [px] of the buttons a presenter clicks from across a room (Bokeh's
#: buttons: 12 px text, 28 px tall). A button's ``min_width`` (not ``width``) lets it grow to
#: fit the larger text.
PRESENT_CONTROL_PX = 20
PRESENT_CONTROL_HEIGHT = 48
#: In each button's shadow root: text and height follow two custom properties of an ancestor,
#: Bokeh's own size where they are unset.
CONTROL_STYLESHEET = (".bk-btn { font-size: var(--present-control-font-size, var(--font-size)); "
                      "min-height: var(--present-control-height, 0px); }")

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
        self.button = pn.widgets.Button(label="Present", min_width=150,
                                        css_classes=["present-button"], margin=(5, 10))
        self.button.on_click(lambda event: setattr(self, "present", not self.present))
        self.controls_toggle = pn.widgets.Toggle(label="Controls", min_width=110, visible=False,
                                                 css_classes=["controls-toggle"], margin=(5, 5))
        self.controls_toggle.link(self, value="show_controls")
        self.control_layouts: list = []
        self.add_controls(pn.Row(self.button, self.controls_toggle, margin=0))
        self.param.watch(self._apply, ["present", "show_controls"])

    def add_controls(self, layout) -> None:
        """Also enlarge the buttons (and toggles) of the Panel ``layout`` in presentation mode."""
        if any(layout is known for known in self.control_layouts):
            return
        for widget in layout.select(lambda o: isinstance(o, pn.widgets.Button | pn.widgets.Toggle)):
            if CONTROL_STYLESHEET not in widget.stylesheets:
                widget.stylesheets = [*widget.stylesheets, CONTROL_STYLESHEET]
        self.control_layouts.append(layout)
        if self.present:
            self._style(layout, self._control_styles(), True)

    def __panel__(self):
        return self.control_layouts[0]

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
        for pane in self.texts:
            self._style(pane, {"font-size": f"{PRESENT_TEXT_PX}px"}, on)
        for layout in self.control_layouts:
            self._style(layout, self._control_styles(), on)

    @staticmethod
    def _control_styles() -> dict[str, str]:
        return {"--present-control-font-size": f"{PRESENT_CONTROL_PX}px",
                "--present-control-height": f"{PRESENT_CONTROL_HEIGHT}px"}

    def _style(self, obj, values: Mapping[str, str], on: bool) -> None:
        """Set (``on``) or restore the CSS ``values`` in ``obj.styles``, in one change.

        A style that was not set is restored as None, which BokehJS removes from the element
        (a key left out of ``styles`` would stay in the browser at its presentation value).
        """
        styles = dict(obj.styles)
        for name, value in values.items():
            key = (id(obj), name)
            if on:
                self._saved.setdefault(key, (obj, styles.get(name)))
                styles[name] = value
            elif key in self._saved:
                styles[name] = self._saved.pop(key)[1]
        obj.styles = styles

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
