"""The lesson panel: pick a lesson, step through it, and watch the explorer follow.

:class:`LessonPanel` is a ``pn.viewable.Viewer`` over an explorer (anything with a
``state``, an :class:`app.state.ExplorerState`, and optionally ``profiles``, the
:class:`app.plots.ProfileFigures` it draws on). The logic is :class:`app.lessons.LessonRunner`;
this module only shows it: the texts of the lesson files reach the page escaped, a step
moves the controls through a bounded number of frames (one periodic callback, stopped
when a new step starts), and a document key listener (:class:`KeyboardNavigation`) turns
the arrow keys and Page Up / Page Down into previous / next, like a slide deck.

Deep links: ``?lesson=NAME&step=K`` (K from 1) open a lesson at a step. The panel is a
:class:`app.url.UrlPart`: :func:`app.url.bind_url` reads these two parameters *before*
the state's (state values also present in the URL, a user's change after the step, win
over the step's), writes them with the state's, and hands them back on Back / Forward.
Each step's state is applied by :meth:`app.state.ExplorerState.commit` (all or nothing).
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Mapping

import panel as pn
import param
from bokeh.models import BoxAnnotation, Span
from panel.reactive import ReactiveHTML

from app import markup
from app.lessons import Highlight, Lesson, LessonRunner, load_lessons
from app.plots import U_STAR, Y_STAR

__all__ = ["LessonPanel", "KeyboardNavigation", "ProfileHighlight", "ScrollIntoView"]

log = logging.getLogger("muI_explorer")

HIGHLIGHT_FILL = "#f0e442"  # Okabe-Ito yellow: distinct from the grey bed and the sky plug
HIGHLIGHT_LINE = "#d55e00"
PANELS = ("u", "phi", "mu", "I")


class KeyboardNavigation(ReactiveHTML):
    """A document ``keydown`` listener: → / Page Down next, ← / Page Up previous.

    Keys typed into a text field, a select or a focused slider handle are left alone,
    as are keys with Ctrl / Alt / Meta. ``on_action(callback)`` receives ``"next"``,
    ``"prev"``, ``"first"`` (Home) or ``"last"`` (End). Only while ``active`` (a lesson
    is open) are the keys taken from the page.

    A ``ReactiveHTML`` (scripts compiled by Bokeh, as :class:`app.url.BrowserHistory`),
    not a ``JSComponent``: Panel fetches a JSComponent's module from a ``blob:`` URL,
    which the page's Content-Security-Policy (``connect-src 'self'``) refuses.
    """

    active = param.Boolean(default=False, doc="Whether the keys navigate (a lesson is open).")
    action = param.String(default="", doc="The last navigation key's action, from the browser.")
    presses = param.Integer(default=0, doc="Counts navigation key presses (one event each).")

    _template = '<div id="keys" style="display: none"></div>'

    _scripts = {
        "render": """
          const KEYS = {ArrowRight: "next", PageDown: "next", ArrowLeft: "prev",
                        PageUp: "prev", Home: "first", End: "last"};
          const editing = (event) => event.composedPath().some((el) =>
            el instanceof Element && (["INPUT", "TEXTAREA", "SELECT"].includes(el.tagName)
              || el.isContentEditable || el.getAttribute("role") === "slider"));
          state.handler = (event) => {
            const action = KEYS[event.key];
            if (!data.active || !action || event.ctrlKey || event.altKey || event.metaKey
                || editing(event)) return;
            event.preventDefault();
            data.action = action;
            data.presses = data.presses + 1;
          };
          document.addEventListener("keydown", state.handler);
        """,
        "remove": """document.removeEventListener("keydown", state.handler);""",
    }

    def __init__(self, **params) -> None:
        params.setdefault("height", 0)
        params.setdefault("width", 0)
        params.setdefault("margin", 0)
        super().__init__(**params)
        self._callbacks = []
        self.param.watch(self._pressed, ["presses"])

    def on_action(self, callback) -> None:
        """Call ``callback(action)`` for each navigation key."""
        self._callbacks.append(callback)

    def _pressed(self, event) -> None:
        if self.action in ("next", "prev", "first", "last"):
            for callback in self._callbacks:
                callback(self.action)


class ScrollIntoView(ReactiveHTML):
    """Scrolls the page to the component of CSS class ``target`` each time ``requests`` moves.

    Only on a screen at least ``min_width`` px wide (a projector, a desktop), where the lesson
    text stays in sight above; a phone's page is one column the reader scrolls anyway.
    """

    target = param.String(default="", doc="CSS class of the component to bring into sight.")
    requests = param.Integer(default=0, doc="Counts the scroll requests (one event each).")
    min_width = param.Integer(default=1000, doc="Narrowest viewport that scrolls [px].")

    _template = '<div id="scroll" style="display: none"></div>'

    _scripts = {
        "requests": """
          if (window.innerWidth < data.min_width || !data.target) return;
          const find = (root) => {
            for (const el of root.querySelectorAll("*")) {
              if (el.classList && el.classList.contains(data.target)) return el;
              if (el.shadowRoot) { const found = find(el.shadowRoot); if (found) return found; }
            }
            return null;
          };
          const el = find(document);
          if (el) el.scrollIntoView({behavior: "smooth", block: "nearest"});
        """,
    }

    def __init__(self, **params) -> None:
        params.setdefault("height", 0)
        params.setdefault("width", 0)
        params.setdefault("margin", 0)
        super().__init__(**params)

    def show(self, css_class: str) -> None:
        """Bring the component of class ``css_class`` into sight."""
        self.param.update(target=css_class, requests=self.requests + 1)


class ProfileHighlight:
    """One band and two lines added to the profile figures, showing a :class:`Highlight`."""

    def __init__(self, profiles) -> None:
        figures = list(getattr(profiles, "figures", []))
        self.bands, self.lines, self.vlines = [], [], {}
        for name, fig in zip(PANELS, figures, strict=False):
            # Placed in y* (and u* on the velocity panel) whatever the axes' units.
            band = BoxAnnotation(fill_color=HIGHLIGHT_FILL, fill_alpha=0.35,
                                 line_color=HIGHLIGHT_LINE, line_dash="dashed", line_width=2,
                                 visible=False, name="lesson_band", y_range_name=Y_STAR)
            line = Span(dimension="width", line_color=HIGHLIGHT_LINE, line_width=4,
                        visible=False, name="lesson_line", y_range_name=Y_STAR)
            vline = Span(dimension="height", line_color=HIGHLIGHT_LINE, line_width=4,
                         visible=False, name=f"lesson_{name}_line",
                         **({"x_range_name": U_STAR} if name == "u" else {}))
            for mark in (band, line, vline):
                fig.add_layout(mark)
            self.bands.append(band)
            self.lines.append(line)
            self.vlines[name] = vline

    def show(self, highlight: Highlight | None) -> None:
        kind = highlight.kind if highlight else "none"
        for band in self.bands:
            band.update(bottom=highlight.bottom if kind == "y_band" else 0.0,
                        top=highlight.top if kind == "y_band" else 0.0, visible=kind == "y_band")
        for line in self.lines:
            line.update(location=highlight.bottom if kind == "y_line" else 0.0,
                        visible=kind == "y_line")
        for name, vline in self.vlines.items():
            here = kind == "x_line" and highlight.panel == name
            vline.update(location=highlight.bottom if here else 0.0, visible=here)


class LessonPanel(pn.viewable.Viewer):
    """Lesson picker, step texts, question and answer, Prev / Next, keyboard navigation.

    Parameters
    ----------
    explorer : object
        Has ``state`` (:class:`app.state.ExplorerState`), optionally ``profiles``
        and ``url_messages``.
    lessons : mapping of str to Lesson, optional
        Default: :func:`app.lessons.load_lessons`.
    """

    lesson = param.Selector(default=None, objects=[None], allow_None=True,
                            doc="Name of the open lesson (None: no lesson).")
    step = param.Integer(default=None, bounds=(1, None), allow_None=True,
                         doc="Current step, counted from 1 (as in ?step=K).")
    frames = param.Integer(default=12, bounds=(1, 60),
                           doc="Frames of the transition to a step's state.")
    period = param.Integer(default=40, bounds=(10, 1000), doc="Milliseconds between frames.")

    def __init__(self, explorer, lessons: dict[str, Lesson] | None = None, **params) -> None:
        self.explorer = explorer
        self.lessons = dict(load_lessons() if lessons is None else lessons)
        super().__init__(**params)
        self.param.lesson.objects = [None, *self.lessons]
        self.runner: LessonRunner | None = None
        self._callback = None
        self._frames: list[dict[str, str]] = []
        self.highlight = ProfileHighlight(getattr(explorer, "profiles", None))
        self._build()
        self.param.watch(self._on_lesson, "lesson")
        self.param.watch(self._on_step, "step")
        # A user's change during a lesson: the highlight follows (e.g. y_c of a new Λ).
        explorer.state.param.watch(self._follow_state, ["revision"])

    # ------------------------------------------------------------------ layout
    def _build(self) -> None:
        options = {"Choose a lesson…": None,
                   **{lesson.title: name for name, lesson in self.lessons.items()}}
        self.picker = pn.widgets.Select(options=options, value=self.lesson, width=300,
                                        css_classes=["lesson-picker"], margin=(5, 10))
        self.picker.param.watch(lambda e: setattr(self, "lesson", e.new), "value")
        # min_width: a button grows with its text in presentation mode (app.presentation)
        self.prev_button = pn.widgets.Button(label="◀ Prev", min_width=90,
                                             css_classes=["lesson-prev"], margin=(5, 5))
        self.next_button = pn.widgets.Button(label="Next ▶", min_width=90, color="primary",
                                             css_classes=["lesson-next"], margin=(5, 5))
        self.answer_button = pn.widgets.Button(label="Show answer", min_width=130,
                                               css_classes=["lesson-show-answer"], margin=(5, 5))
        self.prev_button.on_click(lambda e: self.go("prev"))
        self.next_button.on_click(lambda e: self.go("next"))
        self.answer_button.on_click(lambda e: self._show_answer())
        self.position = pn.pane.HTML("", css_classes=["lesson-position"], margin=(12, 10))
        self.text = pn.pane.HTML("", css_classes=["lesson-text"], sizing_mode="stretch_width",
                                 margin=(0, 10), disable_math=True,
                                 styles={"font-size": "15px", "line-height": "1.45"})
        self.answer = pn.pane.HTML("", css_classes=["lesson-answer"], visible=False,
                                   sizing_mode="stretch_width", margin=(0, 10),
                                   disable_math=True, styles={"font-size": "15px"})
        self.keys = KeyboardNavigation()
        self.keys.on_action(self.go)
        self.scroller = ScrollIntoView()
        self.controls = pn.FlexBox(self.picker, self.prev_button, self.position,
                                   self.next_button, self.answer_button, self.keys,
                                   self.scroller,
                                   align_items="center", sizing_mode="stretch_width")
        self.card = pn.Card(self.controls, self.text, self.answer, title="Lessons",
                            collapsed=True, sizing_mode="stretch_width",
                            css_classes=["lesson-card"], margin=(5, 5))
        self._render_text()

    def __panel__(self):
        # Called when the explorer lays out its page, after building its presentation mode:
        # a presenter clicks these buttons from across the room.
        presentation = getattr(self.explorer, "presentation", None)
        if presentation is not None:
            presentation.add_controls(self.controls)
        return self.card

    # ------------------------------------------------------------- navigation
    def go(self, action: str) -> None:
        """``"next"``, ``"prev"``, ``"first"`` or ``"last"`` (no-op without a lesson)."""
        if self.runner is None:
            return
        index = {"next": self.runner.next_index(), "prev": self.runner.prev_index(),
                 "first": 0, "last": len(self.runner) - 1}[action]
        self.step = index + 1

    def _on_lesson(self, event) -> None:
        self.picker.value = self.lesson
        if self.lesson is None:
            self._stop()
            self.runner = None
            self.highlight.show(None)
            self._render_text()
            return
        self.runner = LessonRunner(self.explorer.state, self.lessons[self.lesson])
        self.card.collapsed = False
        if self.step == 1:
            self._on_step(None)
        else:
            self.step = 1

    def _on_step(self, event) -> None:
        if self.runner is None or self.step is None:
            return
        if self.step > len(self.runner):  # e.g. ?step=99 sent again by the browser: ignored
            self.step = self.runner.index + 1
            return
        index = self.step - 1
        self._transition(index, animate=event is not None and self.frames > 1)

    def _transition(self, index: int, animate: bool) -> None:
        """Move the state to step ``index``: frame by frame when served, else at once."""
        self._stop()
        runner = self.runner
        runner.index = index
        self._render_text()
        if not animate or pn.state.curdoc is None or pn.state.curdoc.session_context is None:
            runner.goto(index)
            self._finish()
            return
        self._frames = runner.frames(index, self.frames)
        self._callback = pn.state.add_periodic_callback(self._next_frame, period=self.period,
                                                        count=len(self._frames))

    def _next_frame(self) -> None:
        if not self._frames or self.runner is None:
            self._stop()
            return
        try:
            self.runner.apply(self._frames.pop(0))
        except Exception as err:  # a frame must never break the session
            log.warning("lesson frame skipped: %s", err)
        if not self._frames:
            self._stop()
            self._finish()

    def _stop(self) -> None:
        if self._callback is not None:
            self._callback.stop()
            self._callback = None
        self._frames = []

    def _follow_state(self, event) -> None:
        if self.runner is not None and self._callback is None:
            self.highlight.show(self.runner.highlight())

    def _finish(self) -> None:
        highlight = self.runner.highlight() if self.runner else None
        self.highlight.show(highlight)
        self._render_text()
        if highlight is not None and highlight.view:
            self.scroller.show(f"{highlight.view}-view")  # the view pane's class (explorer)
        transient = getattr(self.explorer, "transient", None)  # app.transient_panel
        if self.runner is not None and self.runner.step.action and transient is not None:
            pn.state.execute(functools.partial(transient.run, self.runner.step.action))

    def _show_answer(self) -> None:
        self.answer.visible = True
        self.answer_button.disabled = True

    # ------------------------------------------------------------------ texts
    def _render_text(self) -> None:
        self.keys.active = self.runner is not None
        self.answer.visible = False
        self.answer_button.disabled = self.runner is None
        self.prev_button.disabled = self.runner is None or self.runner.index == 0
        self.next_button.disabled = self.runner is None or self.runner.index == len(
            self.runner) - 1
        if self.runner is None:
            self.position.object = ""
            self.text.object = ("<p>Guided tours of the μ(I) flows: pick a lesson, then use "
                                "Prev / Next or the arrow keys.</p>")
            self.answer.object = ""
            return
        lesson, step = self.runner.lesson, self.runner.step
        self.position.object = f"Step {self.runner.index + 1} of {len(self.runner)}"
        if self._callback is not None:
            look = "(the controls are moving to this step…)"
        else:
            highlight = self.runner.highlight()
            look = highlight.text if highlight else "the plots (no highlighted region here)"
        parts = [markup.element("h3", step.title, "lesson-step-title"),
                 markup.element("p", step.notice, "lesson-notice"),
                 markup.element("p", look, "lesson-highlight", label="Look at:"),
                 markup.element("p", step.question, "lesson-question", label="Question:")]
        if self.runner.index == 0:
            parts.insert(0, markup.element("p", lesson.summary, "lesson-summary",
                                           label=lesson.title + ":"))
        self.text.object = "\n".join(parts)
        self.answer.object = markup.element("p", step.answer, "lesson-answer-text",
                                            label="Answer:")

    # --------------------------------------------------------------------- URL
    url_parameters = ("lesson", "step")

    def url_query(self) -> dict[str, str]:
        """The URL parameters of the panel (empty without a lesson)."""
        if self.lesson is None:
            return {}
        return {"lesson": self.lesson, "step": str(self.step or 1)}

    def read_url(self, query: Mapping[str, object]) -> list[str]:
        """Open ``?lesson=NAME&step=K`` (values strings or lists of them), or close the lesson.

        Returns what was rejected. The step's state is applied at once (no animation):
        a link or a Back / Forward shows where it leads.
        """
        def last(value: object) -> str:
            return str(value[-1] if isinstance(value, list | tuple) and value else value)

        if "lesson" not in query:
            if self.lesson is not None:
                with param.parameterized.discard_events(self):
                    self.lesson, self.step = None, None
                self._on_lesson(None)
            return []
        name = last(query["lesson"])
        if name not in self.lessons:
            return [f'URL parameter "lesson={markup.shorten(name)}" names no lesson and was '
                    "ignored; lessons: " + ", ".join(self.lessons) + "."]
        messages = []
        count = len(self.lessons[name].steps)
        raw = last(query.get("step", "1"))
        try:
            step = int(raw)
            if not 1 <= step <= count:
                raise ValueError(step)
        except ValueError:
            messages.append(f'URL parameter "step={markup.shorten(raw)}" was ignored: expected '
                            f"a whole number from 1 to {count}; the lesson opens at step 1.")
            step = 1
        with param.parameterized.discard_events(self):
            self.lesson, self.step = name, step
        self.picker.value = name
        if self.runner is None or self.runner.lesson.name != name:
            self.runner = LessonRunner(self.explorer.state, self.lessons[name])
        self.card.collapsed = False
        self._transition(step - 1, animate=False)
        return messages
