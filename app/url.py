"""The URL query string and the browser's history, both ways, for one session.

* On load the query string is read as plain strings (:func:`app.state.parse_query_string`,
  never Panel's JSON-like decoding, which turns ``true`` into a boolean and logs
  unparsable values). The page's own parameters (``?lesson=NAME&step=K``, see
  :class:`UrlPart`) are read first, then the state's by
  :meth:`app.state.ExplorerState.apply_query`, so a value in the URL wins over a
  lesson step's.
* The address bar then shows the canonical query (``history.replaceState``:
  rejected values such as ``NaN`` vanish at once, no history entry is added).
* Every applied change writes the new query, except the ticks of a slider drag: the
  query is written when the drag ends (the slider's ``value_throttled`` arrives).
  One user *gesture* (a pointer press or a key press: a slider drag, a typed number
  with Enter, a click on Next) makes one
  history entry: its first change is a ``pushState``, every later change until the
  next gesture a ``replaceState`` of that entry. Dragging a slider over 40 ticks thus
  leaves one entry, on the value the user let go at, and an animated lesson step
  leaves one, on the step's state. Changes nobody asked for add none; a refused
  change leaves the query, hence the URL, as it was.
* Browser Back / Forward (``popstate``) sends the query of that entry to the server,
  which applies it from the defaults, so the page follows the address bar.

Panel's ``pn.state.location.sync`` is not used: it writes URL values into the
parameters before any check, and its history entries cannot follow Back/Forward.
:class:`BrowserHistory` is the only code of the page that writes the history.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Protocol
from urllib.parse import urlencode

import param
from panel.reactive import ReactiveHTML

from app.state import ExplorerState, parse_query_string
from app.widgets import ImmediateFloatSlider

__all__ = ["BrowserHistory", "UrlPart", "bind_url", "canonical_search"]


class BrowserHistory(ReactiveHTML):
    """An invisible component that keeps the address bar and the state in step."""

    search = param.String(default="", doc="Query string of the page ('?a=1&b=2'), to the URL.")
    popped = param.String(default="", doc="Query string the browser went Back/Forward to.")
    pops = param.Integer(default=0, doc="Counts Back/Forward moves (one event per move).")

    _template = '<div id="history" style="display: none"></div>'

    # Panel sends string properties HTML-sanitized ("&" as "&amp;"): `search` is decoded
    # as RCDATA text (a detached <textarea>, which creates no element); it holds only
    # validated numbers, choice and lesson names, never user text.
    # `state.fresh`: a gesture happened since the last entry was pushed.
    _scripts = {
        "render": """
          state.decode = (s) => {
            const t = document.createElement("textarea");
            t.innerHTML = s;
            return t.value;
          };
          const search = state.decode(data.search);
          if (window.location.search !== search)
            window.history.replaceState(window.history.state, "",
              window.location.pathname + search + window.location.hash);
          state.fresh = false;
          state.gesture = () => { state.fresh = true; };
          document.addEventListener("pointerdown", state.gesture, true);
          document.addEventListener("keydown", state.gesture, true);
          state.onpop = () => {
            state.fresh = false;
            data.popped = window.location.search;
            data.pops = data.pops + 1;
          };
          window.addEventListener("popstate", state.onpop);
        """,
        "search": """
          const search = state.decode(data.search);
          if (window.location.search === search) return;
          const url = window.location.pathname + search + window.location.hash;
          if (state.fresh) {
            state.fresh = false;
            window.history.pushState({}, "", url);
          } else {
            window.history.replaceState(window.history.state, "", url);
          }
        """,
        "remove": """
          window.removeEventListener("popstate", state.onpop);
          document.removeEventListener("pointerdown", state.gesture, true);
          document.removeEventListener("keydown", state.gesture, true);
        """,
    }

    def __init__(self, **params) -> None:
        params.setdefault("width", 0)
        params.setdefault("height", 0)
        params.setdefault("margin", 0)
        super().__init__(**params)


class UrlPart(Protocol):
    """A part of the page with URL parameters of its own (e.g. the lesson panel).

    ``url_parameters`` names them (also the names of its ``param`` parameters that
    change them); ``url_query()`` gives their canonical values (empty when unset);
    ``read_url(query)`` applies them from a query (only its own keys, each a list of
    strings, absent ones meaning unset) and returns the readable problems.
    """

    url_parameters: tuple[str, ...]
    param: param.parameterized.Parameters

    def url_query(self) -> dict[str, str]: ...

    def read_url(self, query: Mapping[str, list[str]]) -> list[str]: ...


def canonical_search(state: ExplorerState, parts: Sequence[UrlPart] = ()) -> str:
    """The query string of ``state`` and ``parts``: every URL parameter, validated values only."""
    query = state.query()
    for part in parts:
        query.update(part.url_query())
    return "?" + urlencode(query)


def _read(state: ExplorerState, parts: Sequence[UrlPart], search: str, *,
          from_defaults: bool) -> list[str]:
    try:
        query = parse_query_string(search)
    except ValueError:
        return ["The URL has too many parameters and was not read; the current state is kept."]
    messages = []
    for part in parts:
        own = {k: query.pop(k) for k in part.url_parameters if k in query}
        messages += part.read_url(own)
    if query or from_defaults:
        messages += state.apply_query(query, from_defaults=from_defaults)
    return messages


def bind_url(state: ExplorerState, search: str, on_messages: Callable[[list[str]], None],
             parts: Sequence[UrlPart] = (), sliders: Sequence[ImmediateFloatSlider] = ()
             ) -> BrowserHistory:
    """Apply the query string ``search`` to ``state`` (and ``parts``), keep the URL in sync.

    ``on_messages`` receives the readable problems of the URL read at load and at
    every Back/Forward. While one of ``sliders`` is dragged (``moving``) the URL
    waits: it is written once, when the drag ends, with the value let go at (the
    history entry a drag makes holds that value anyway), which saves the server a
    URL message per tick. Returns the component to put into the page.
    """
    on_messages(_read(state, parts, search, from_defaults=False))
    history = BrowserHistory(search=canonical_search(state, parts))

    def changed(*events) -> None:
        if not state.in_transaction and not any(s.moving for s in sliders):
            history.search = canonical_search(state, parts)

    for slider in sliders:
        slider.on_settle(changed)

    def popped(event) -> None:
        on_messages(_read(state, parts, history.popped, from_defaults=True))
        history.search = canonical_search(state, parts)

    state.param.watch(changed, ["revision"])
    for obj, names in state.synced_objects():
        obj.param.watch(changed, list(names))
    for part in parts:
        part.param.watch(changed, list(part.url_parameters))
    history.param.watch(popped, ["pops"])
    return history
