"""The refresh path of a slider move: no batching delay, one message, only what changed.

The speed itself is measured in ``benchmarks/`` (``load.py``: server CPU per move and
messages per move beside a bare Panel page; ``browser_latency.py``: change -> painted
frame). These tests check the mechanisms those figures rest on, including the private
Panel API they use (Panel is pinned to 1.9.x in ``pyproject.toml``): each fails if
Panel stops honouring it, and a stock Panel widget is the control showing it can fail.
"""

from __future__ import annotations

import asyncio
import math
import sys
import time
from pathlib import Path

import panel as pn
import pytest
from bokeh.document import Document

from app.widgets import HTMLText, ImmediateFloatSlider, NumberBox

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import load  # noqa: E402


class _ServedDocument:
    """What ``Syncable._server_change`` sees of a served document: a session, a loop."""

    session_context = True

    def __init__(self) -> None:
        self.timeouts: list[int] = []

    def add_timeout_callback(self, callback, timeout_ms: int) -> None:
        self.timeouts.append(timeout_ms)


def _scheduling(widget_class, monkeypatch, pauses=(0.0,)) -> list:
    """How Panel schedules browser changes of ``value`` sent after ``pauses`` [s]:
    'now' or the debounce delay [ms] of each."""
    how = []
    monkeypatch.setattr(pn.state, "execute", lambda cb, schedule="auto": how.append("now"))
    doc = _ServedDocument()
    widget = widget_class(start=0.0, end=1.0, value=0.5)
    try:
        for k, pause in enumerate(pauses):
            time.sleep(pause)
            widget._events.clear()  # the previous change has been processed
            widget._server_change(doc, "ref", None, "value", 0.5, 0.6 + 0.01 * k)
            how += doc.timeouts
            doc.timeouts.clear()
    finally:
        pn.state._change_callbacks.pop(doc, None)
    return how


def test_single_slider_moves_skip_panels_batching_delay(monkeypatch):
    debounce = pn.widgets.FloatSlider._debounce  # 50 ms in Panel 1.9
    assert _scheduling(ImmediateFloatSlider, monkeypatch, (0.0, 0.1, 0.1)) == ["now"] * 3
    # Control: Panel's own slider waits for its debounce.
    assert _scheduling(pn.widgets.FloatSlider, monkeypatch) == [debounce]


def test_the_ticks_of_a_fast_drag_are_batched_as_panel_does(monkeypatch):
    debounce = pn.widgets.FloatSlider._debounce
    ticks = _scheduling(ImmediateFloatSlider, monkeypatch, (0.0, 0.005, 0.005, 0.2))
    assert ticks == ["now", debounce, debounce, "now"]


def test_a_slider_move_does_not_touch_the_process_wide_busy_flag(monkeypatch):
    added = []
    monkeypatch.setattr(pn.state, "_add_busy_event", added.append)
    monkeypatch.setattr(pn.state, "_remove_busy_event", lambda event_id: None)
    ImmediateFloatSlider(start=0.0, end=1.0, value=0.5)._process_events({"value": 0.7})
    assert added == []
    stock = pn.widgets.FloatSlider(start=0.0, end=1.0, value=0.5)  # control
    stock._process_events({"value": 0.7})
    assert len(added) == 1 and stock.value == 0.7


@pytest.mark.parametrize("events", [{"value": 0.7}, {"value_throttled": 0.7},
                                    {"value": 0.7, "value_throttled": 0.7}])
def test_slider_values_are_processed_as_panel_does_without_unlocking_every_parameter(
        events, monkeypatch):
    import panel.reactive

    unlocked = []
    real = panel.reactive.edit_readonly
    monkeypatch.setattr(panel.reactive, "edit_readonly",
                        lambda obj: unlocked.append(obj) or real(obj))
    seen = {}
    sliders = {"ours": ImmediateFloatSlider(start=0.0, end=1.0, value=0.5),
               "stock": pn.widgets.FloatSlider(start=0.0, end=1.0, value=0.5)}  # control
    for key, slider in sliders.items():
        slider.param.watch(lambda *evs, key=key: seen.setdefault(key, []).extend(
            (e.name, e.new) for e in evs), ["value", "value_throttled"])
        slider._process_events(dict(events))
    assert seen["ours"] == seen["stock"] and seen["ours"]
    ours, stock = ({k: v for k, v in s.param.values().items() if k != "name"}
                   for s in sliders.values())
    assert ours == stock
    assert unlocked == [sliders["stock"]]  # Panel's unlocks every parameter, ours does not
    # The locked parameter is locked again (Panel's may leave this instance's copy of it
    # unlocked: the copy is made while the class's parameter is unlocked).
    assert sliders["ours"].param["value_throttled"].constant
    assert type(sliders["ours"]).param["value_throttled"].constant


def test_the_url_waits_for_the_end_of_a_drag_then_holds_the_value_let_go_at():
    from app.explorer import Explorer
    from app.url import bind_url

    explorer = Explorer()
    sliders = {name: s.slider for name, s in explorer.sliders.items()}
    history = bind_url(explorer.state, "", lambda messages: None, sliders=list(sliders.values()))
    start = history.search
    drag = sliders["Lambda"]
    for x in (0.5, 0.6, 0.7):  # ticks of a drag: the state follows, the URL waits
        drag._process_events({"value": x})
        assert history.search == start and drag.moving
    assert explorer.state.numbers.Lambda == pytest.approx(10**0.7, rel=1e-3)
    drag._process_events({"value_throttled": 0.7})  # let go
    assert not drag.moving and "Lambda=5.012" in history.search
    # A click sends both at once: written at once; so is a change from elsewhere.
    drag._process_events({"value": 0.0, "value_throttled": 0.0})
    assert "Lambda=1.0&" in history.search
    explorer.state.commit((explorer.state.numbers, "alpha", 0.2))
    assert "alpha=0.2&" in history.search


@pytest.mark.parametrize("change", [{"value": 2.5}, {"visible": False, "disabled": True},
                                    {"stylesheets": [".bk-input { color: red; }"]}])
def test_widgets_that_skip_the_design_send_what_panels_own_send(change):
    ours, stock = NumberBox(value=1.0), pn.widgets.FloatInput(value=1.0)  # control
    slider = ImmediateFloatSlider(start=0.0, end=3.0, value=1.0)
    stock_slider = pn.widgets.FloatSlider(start=0.0, end=3.0, value=1.0)
    for a, b in ((ours, stock), (slider, stock_slider)):
        models = [w.get_root(Document()) for w in (a, b)]
        for w in (a, b):
            w.param.update(**change)
        sent = [m.properties_with_values(include_defaults=False) for m in models]
        for k in set(sent[0]) | set(sent[1]):
            if k != "stylesheets":
                assert str(sent[0].get(k)) == str(sent[1].get(k)), k
        assert [_sheet(s) for s in sent[0]["stylesheets"]] == [
            _sheet(s) for s in sent[1]["stylesheets"]]


def _sheet(sheet) -> str:
    """A stylesheet by its content (its model id differs from page to page)."""
    return sheet if isinstance(sheet, str) else getattr(sheet, "url", None) or sheet.css


@pytest.mark.parametrize("text", ["<b>Flowing</b> layer", "a < b & c", "<script>x</script>"])
def test_html_text_shows_what_panels_html_pane_shows(text):
    ours, stock = HTMLText("", disable_math=True), pn.pane.HTML("", disable_math=True)
    models = [p.get_root(Document()) for p in (ours, stock)]
    before = models[0].properties_with_values(include_defaults=False)
    ours.object = stock.object = text
    assert models[0].text == models[1].text != ""
    after = models[0].properties_with_values(include_defaults=False)
    assert {k for k in after if after[k] != before.get(k)} == {"text"}


async def _one_move(session: load.ProtocolSession, slider: str, value: float) -> tuple:
    """Send one move; the PATCH-DOC messages answering it and the seconds to the first."""
    t0 = time.perf_counter()
    await session._send("PATCH-DOC", {"events": [
        {"kind": "ModelChanged", "model": {"id": slider}, "attr": "value", "new": value}]})
    patches, first = [], None
    while True:
        try:
            header, content, _ = await asyncio.wait_for(session._read_message(), 0.5)
        except TimeoutError:
            return patches, first
        if header["msgtype"] == "PATCH-DOC":
            patches.append(content)
            first = first or time.perf_counter() - t0


async def _moves(url: str, values: list[float]) -> tuple[list, list, dict]:
    session = load.ProtocolSession(url)
    await session.open()
    session._reader.cancel()
    try:
        slider = session.find(css_class="lambda-slider")
        out = [await _one_move(session, slider, v) for v in values]
        return [p for p, _ in out], [t for _, t in out], session.models
    finally:
        await session.close()


def test_one_move_is_one_message_sent_at_once_with_only_the_changed_columns(server):
    values = [math.log10(v) for v in (12.0, 15.0, 25.0, 40.0, 18.0, 30.0, 22.0, 35.0)]
    patches, seconds, models = load.run_sync(_moves(server.url.rsplit("/", 1)[0], values))
    # One PATCH-DOC per move: plots, status, number box and URL held together.
    assert [len(p) for p in patches] == [1] * len(values), patches
    names = {mid: m["attributes"].get("name") for mid, m in models.items()}
    for (content,) in patches:
        changed = {(names.get(ev["model"]["id"]), ev.get("attr")): ev
                   for ev in content["events"] if "model" in ev}
        profile = changed[("profile", "data")]
        # Plane shear has no reference curve (u_linear is NaN throughout): never resent.
        assert "u_linear" not in profile["cols"] and profile["cols"], profile["cols"]
    # Panel's batching would hold every change >= 50 ms before processing it: the
    # fastest of these moves must come back sooner (a floor, not a speed figure).
    assert min(seconds) < pn.widgets.FloatSlider._debounce / 1e3, seconds
