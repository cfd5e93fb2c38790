"""A slider (linear or logarithmic response) with a number box, bound to one parameter.

Panel's ``EditableFloatSlider`` has no logarithmic response, so
:class:`ParameterSlider` pairs Panel's own ``FloatSlider`` (moving over log10 of
the value when ``log=True``, its ticks formatted back to the value) with a
``FloatInput`` for exact typing. The slider covers the parameter's
``softbounds``; the box accepts anything within its ``bounds``. Both follow the
parameter when it changes elsewhere (URL, reset, SI inputs, map clicks).

Every value a user enters goes through a ``commit(owner, name, value) -> str``
function (:meth:`app.state.ExplorerState.commit` in the explorer), which applies
it or returns why not. A refused value is never left in a box: the box is set
back to the value actually used. The number boxes carry no ``start``/``end``, so
the browser does not clamp an out-of-range number silently either; the server
refuses it with a reason.

The slider is a :class:`ImmediateFloatSlider`: Panel processes its value as soon as it
arrives instead of after its 50 ms batching delay (``Syncable._debounce``), a private
Panel API pinned in ``pyproject.toml`` and checked by ``tests/app/test_app_view.py``.
"""

from __future__ import annotations

import math
import time
import typing
from collections.abc import Callable

import panel as pn
import param
from bokeh.models import CustomJSTickFormatter
from param.parameterized import _syncing

from app.updates import set_changed

__all__ = ["HTMLText", "ImmediateFloatSlider", "NumberBox", "ParameterSlider", "ParameterInput",
           "bind_choice", "direct_commit"]

#: The browser events of a slider that :meth:`ImmediateFloatSlider._process_value_events` takes.
_VALUE_EVENTS = frozenset({"value", "value_throttled"})

_LOG_FORMAT = "return Number(Math.pow(10, tick).toPrecision(3)).toString();"

Commit = Callable[[param.Parameterized, str, object], str]


def direct_commit(owner: param.Parameterized, name: str, value: object) -> str:
    """Set ``owner.<name> = value``; '' or the reason it was refused (a :data:`Commit`)."""
    try:
        setattr(owner, name, value)
    except ValueError as err:
        return f"{name} = {value!r} refused: {err}"
    return ""


def bind_choice(widget: pn.widgets.Widget, owner: param.Parameterized, pname: str,
                commit: Commit = direct_commit) -> pn.widgets.Widget:
    """Bind a choice widget (radio buttons, select) to ``owner.<pname>`` through ``commit``.

    A refused choice (e.g. switching to SI units whose inputs give no valid
    state) puts the widget back on the current value.
    """
    syncing = False

    def from_owner(*events) -> None:
        nonlocal syncing
        syncing = True
        try:
            widget.value = getattr(owner, pname)
        finally:
            syncing = False

    def from_widget(event) -> None:
        if not syncing and commit(owner, pname, event.new):
            from_owner()

    widget.param.watch(from_widget, "value")
    owner.param.watch(from_owner, pname)
    return widget


class _DesignOnlyForStyles:
    """Mixin: a change that is not of ``stylesheets`` skips the design's parameters.

    On every parameter change Panel computes the parameters of the page's design (its
    theme: modifiers of every property, stylesheets) for the model (``Reactive.
    _update_properties``, Panel 1.9) only to prepend its stylesheets when the change is
    of ``stylesheets``; for a value it sends the same properties without them
    (``Syncable._update_properties``), ~0.4 ms of server time less per change.
    """

    def _update_properties(self, *events: param.parameterized.Event, doc) -> dict:
        if any(event.name == "stylesheets" for event in events):
            return super()._update_properties(*events, doc=doc)
        return self._process_param_change({event.name: event.new for event in events})


class NumberBox(_DesignOnlyForStyles, pn.widgets.FloatInput):
    """Panel's ``FloatInput`` that follows a slider at the cost of its value only."""


class ImmediateFloatSlider(_DesignOnlyForStyles, pn.widgets.FloatSlider):
    """Panel's ``FloatSlider`` whose isolated value changes skip Panel's batching delay.

    Panel holds every browser change of a widget for ``_debounce`` (50 ms) before its
    watchers run, except the properties listed in ``_priority_changes``
    (``panel.reactive.Syncable._server_change`` reads it once per change it schedules,
    Panel 1.9). Here ``value`` is listed when the previous change was scheduled more
    than ``_debounce`` ago: a single move (a click on the track, a key press, the
    first tick of a drag) is processed at once, while the ticks of a fast drag are
    batched as Panel does, at most one update per 50 ms, so that the browser is not
    sent more frames than it can paint. Changes arriving while one is processed
    merge into one either way (Panel queues them in ``_events``).
    """

    # Nor does a move raise Panel's process-wide busy flag (``pn.state.busy``, for loading
    # indicators, which this page has none of): its bookkeeping cost ~2 ms per move.
    _busy__ignore: typing.ClassVar[list[str]] = ["value"]

    def __init__(self, **params) -> None:
        super().__init__(**params)
        self._last_scheduled = -math.inf
        #: A browser gesture is under way: its ``value`` arrived, its ``value_throttled``
        #: (sent when the handle is let go, or with the value of a click or key press)
        #: not yet.
        self.moving = False
        self._on_settle: list[Callable[[], None]] = []

    def on_settle(self, callback: Callable[[], None]) -> None:
        """Call ``callback()`` when a gesture ends (its ``value_throttled`` has arrived)."""
        self._on_settle.append(callback)

    def _process_events(self, events: dict[str, typing.Any]) -> None:
        settles = "value_throttled" in events
        self.moving = not settles and ("value" in events or self.moving)
        if events.keys() <= _VALUE_EVENTS and not pn.config.throttled:
            self._process_value_events(events)
        else:
            super()._process_events(events)
        if settles:
            for callback in self._on_settle:
                callback()

    def _process_value_events(self, events: dict[str, typing.Any]) -> None:
        """Panel's ``Reactive._process_events`` (Panel 1.9) for a value from the browser.

        The same steps, but Panel makes every parameter of the widget writable around the
        change (``edit_readonly``: four ``Parameter.__setattr__`` per parameter, ~0.3 ms
        per move), where this unlocks only those that are locked (``value_throttled``),
        for as long. No busy flag either way (``_busy__ignore``), no debug log line.
        """
        doc = pn.state.curdoc
        if events and doc:
            self._in_process__events[doc] = events
        # This instance's own copies (self.param[name]): a class's parameter is never unlocked.
        locked = [(p, p.readonly, p.constant) for p in (
            self.param[name] for name, p in self.param.objects("existing").items()
            if p.readonly or p.constant)]
        try:
            params = self._process_property_change(events)
            for p, _, _ in locked:
                p.readonly = p.constant = False
            with _syncing(self, list(params)):
                self.param.update(**params)
        finally:
            for p, readonly, constant in locked:
                p.readonly, p.constant = readonly, constant
            if doc and doc in self._in_process__events:
                del self._in_process__events[doc]

    @property
    def _priority_changes(self) -> list[str]:
        now = time.monotonic()
        isolated = now - self._last_scheduled > self._debounce / 1e3
        self._last_scheduled = now
        return ["value"] if isolated else []


class HTMLText(pn.pane.HTML):
    """Panel's ``HTML`` pane whose ``object`` changes send the new text only.

    On every change of ``object`` Panel's pane recomputes each property of its Bokeh
    model (design, styles, stylesheets) and assigns them all again
    (``HTMLBasePane._update``, Panel 1.9), most of the server's cost of a status line
    that changes on every slider move. The text goes through the pane's own
    transformation (``_transform_object``: sanitizing if asked, then escaping for the
    model), so the browser shows exactly what the stock pane would.
    """

    def _update(self, ref: str, model) -> None:
        text = self._transform_object(self.object)["object"]
        if model.text != text:
            model.text = text


class ParameterSlider(pn.viewable.Viewer):
    """Slider + number box for the numeric parameter ``owner.<pname>``.

    Parameters
    ----------
    owner : param.Parameterized
    pname : str
        Name of a ``param.Number`` with finite ``softbounds``.
    label : str
        Slider title (symbol and meaning).
    log : bool
        Logarithmic response (for ranges spanning decades).
    steps : int
        Number of slider steps across the range.
    key : str
        CSS class suffix: the slider gets ``<key>-slider``, the box ``<key>-input``.
    commit : callable
        ``commit(owner, pname, value) -> str``: applies a value, or returns why not.
    """

    def __init__(self, owner: param.Parameterized, pname: str, label: str, *, log: bool = False,
                 steps: int = 400, key: str | None = None, commit: Commit = direct_commit,
                 **params) -> None:
        super().__init__(**params)
        self.owner, self.pname, self.log, self.commit = owner, pname, log, commit
        p = owner.param[pname]
        lo, hi = p.softbounds
        self._start, self._end = (math.log10(lo), math.log10(hi)) if log else (lo, hi)
        key = key or pname
        fmt = CustomJSTickFormatter(code=_LOG_FORMAT) if log else "0[.]000"
        self.slider = ImmediateFloatSlider(
            label=label, start=self._start, end=self._end,
            step=(self._end - self._start) / steps, value=self._to_slider(getattr(owner, pname)),
            format=fmt, show_value=False, sizing_mode="stretch_width", margin=(5, 5, 5, 10),
            css_classes=[f"{key}-slider"])
        self.input = NumberBox(
            value=getattr(owner, pname), width=105, margin=(18, 5, 5, 5),
            css_classes=[f"{key}-input"], format="0.[0000]")
        self._syncing = False
        self._slider_origin = False
        self.slider.param.watch(self._from_slider, "value")
        self.input.param.watch(self._from_input, "value")
        owner.param.watch(self._from_owner, pname)
        self._layout = pn.Row(self.slider, self.input, sizing_mode="stretch_width", margin=0)

    def __panel__(self):
        return self._layout

    @property
    def visible(self) -> bool:
        return self._layout.visible

    @visible.setter
    def visible(self, value: bool) -> None:
        if self._layout.visible != value:
            self._layout.visible = value

    @property
    def label(self) -> str:
        return self.slider.label

    @label.setter
    def label(self, value: str) -> None:
        if self.slider.label != value:
            self.slider.label = value

    @property
    def disabled(self) -> bool:
        return self.slider.disabled

    @disabled.setter
    def disabled(self, value: bool) -> None:
        set_changed(self.slider, disabled=value)
        set_changed(self.input, disabled=value)

    def _to_slider(self, value: float) -> float:
        x = math.log10(value) if (self.log and value > 0) else (self._start if self.log else value)
        return min(max(x, self._start), self._end)

    def _set_owner(self, value) -> bool:
        return not self.commit(self.owner, self.pname, value)

    def _from_slider(self, event) -> None:
        if self._syncing:
            return
        value = float(f"{10.0 ** event.new:.4g}") if self.log else round(event.new, 6)
        # The slider is where the change came from: do not push a rounded value back
        # to it mid-drag (only the number box follows).
        self._slider_origin = True
        try:
            ok = self._set_owner(value)
        finally:
            self._slider_origin = False
        if not ok:
            self._from_owner()

    def _from_input(self, event) -> None:
        if self._syncing or event.new is None:
            if event.new is None and not self._syncing:
                self._from_owner()
            return
        if not self._set_owner(event.new):
            self._from_owner()

    def _from_owner(self, *events) -> None:
        value = getattr(self.owner, self.pname)
        self._syncing = True
        try:
            self.input.value = value
            x = self._to_slider(value)
            moved = not math.isclose(x, self.slider.value, rel_tol=0, abs_tol=1e-9)
            if moved and not self._slider_origin:
                self.slider.value = x
        finally:
            self._syncing = False


class ParameterInput(pn.viewable.Viewer):
    """A number box bound to ``owner.<pname>`` through ``commit``; never raises on bad input.

    Panel's ``from_param`` would let a value outside the parameter's bounds raise
    inside the server callback (and the browser clamp it silently to the box's
    range); this box hands every value to ``commit`` and, when refused, shows the
    parameter's value again.
    """

    def __init__(self, owner: param.Parameterized, pname: str, label: str, *,
                 key: str | None = None, width: int = 110, fmt: str = "0.[0000]",
                 commit: Commit = direct_commit, **params) -> None:
        super().__init__(**params)
        self.owner, self.pname, self.commit = owner, pname, commit
        p = owner.param[pname]
        self.input = NumberBox(
            label=label, value=getattr(owner, pname), step=p.step or 0.01,
            width=width, css_classes=[f"{key or pname}-input"], format=fmt,
            description=p.doc)
        self._syncing = False
        self.input.param.watch(self._from_input, "value")
        owner.param.watch(self._from_owner, pname)

    def __panel__(self):
        return self.input

    def _from_input(self, event) -> None:
        if self._syncing:
            return
        if event.new is None or self.commit(self.owner, self.pname, event.new):
            self._from_owner()

    def _from_owner(self, *events) -> None:
        self._syncing = True
        try:
            self.input.value = getattr(self.owner, self.pname)
        finally:
            self._syncing = False
