"""The μ(I) explorer page: ``panel serve app/explorer.py`` serves it at ``/explorer``.

:class:`Explorer` is a ``pn.viewable.Viewer`` over an :class:`app.state.ExplorerState`:
widgets write into the state, and one refresh method pushes
:meth:`~app.state.ExplorerState.solve`'s result into the Bokeh data sources of
:mod:`app.plots` (in place; figures are built once). The URL query string
mirrors every parameter (:mod:`app.url`); bad values in it are reported on the
page and ignored. Every edit is one all-or-nothing change of the state
(:meth:`~app.state.ExplorerState.commit`).

Nothing here names a configuration: the sliders, SI boxes and extra-view panes are built
by looping over :data:`muI_core.CONFIGURATIONS` and :data:`app.views.VIEWS`, and each
refresh shows those of the current configuration (the hidden views are not redrawn).
"""

from __future__ import annotations

import io
import logging
import math
import sys
from pathlib import Path

# `panel serve app/explorer.py` runs this file as a script: make the repository
# root importable so that `app` and `muI_core` resolve without installation.
_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)

import panel as pn  # noqa: E402
import param  # noqa: E402
from bokeh.core.property.validation import validate  # noqa: E402

import muI_core as core  # noqa: E402
from app import markup, paint_fixes, patch_messages, sessions  # noqa: E402
from app.equations import EQUATIONS_MARKDOWN  # noqa: E402
from app.lesson_panel import LessonPanel  # noqa: E402
from app.nonlocal_panel import NonlocalPanel  # noqa: E402
from app.page_layout import SIDEBAR_WIDTH, figure_grid, page_row  # noqa: E402
from app.plots import ProfileFigures  # noqa: E402
from app.presentation import Presentation  # noqa: E402
from app.snippet_panel import CopyAsPython  # noqa: E402
from app.solution import Solution  # noqa: E402
from app.state import ExplorerState  # noqa: E402
from app.transient_panel import TransientPanel  # noqa: E402
from app.updates import set_changed  # noqa: E402
from app.url import bind_url  # noqa: E402
from app.views import VIEWS  # noqa: E402
from app.widgets import HTMLText, ParameterInput, ParameterSlider, bind_choice  # noqa: E402

__all__ = ["Explorer", "sync_with_url", "create_app"]

log = logging.getLogger("muI_explorer")

pn.extension(notifications=False)

_WINDOW_TRACK_CSS = """
.noUi-base {{ background: linear-gradient(to right, #d9d9d9 0%, #d9d9d9 {a:.2f}%,
  #9fd8c4 {a:.2f}%, #9fd8c4 {b:.2f}%, #f2b8a0 {b:.2f}%, #f2b8a0 100%); }}
.noUi-connect {{ background: transparent; }}
"""


class Explorer(pn.viewable.Viewer):
    """The page: sidebar of controls, then status, profiles, the configuration's views, equations.

    Parameters
    ----------
    state : ExplorerState, optional
        The state to view (a fresh default one if omitted).
    """

    state = param.ClassSelector(class_=ExplorerState, doc="The state this page shows.")
    url_messages = param.List(default=[], doc="Problems found in the URL query string.")

    def __init__(self, **params) -> None:
        params.setdefault("state", ExplorerState())
        super().__init__(**params)
        s = self.state
        self.solution: Solution | None = None
        self.profiles = ProfileFigures()
        # The extra views of every configuration, built once (app.views.VIEWS).
        self.views = {cls.name: cls(s) for key in core.CONFIGURATIONS
                      for cls in VIEWS[key].extra_views}
        self._build_widgets()
        self.nonlocal_panel = NonlocalPanel(self)  # the model switch and the log view
        self._build_layout()
        # Direct assignments (tests, scripts) redraw at once; a change through
        # state.commit redraws once, when its revision moves (see _refresh).
        for obj, names in s.synced_objects():
            obj.param.watch(self._refresh, list(names))
        s.param.watch(self._refresh, ["revision", "refusal"])
        self.param.watch(self._refresh, ["url_messages"])
        self._refresh()

    # ----------------------------------------------------------------- widgets
    def _commit(self, owner: param.Parameterized, name: str, value: object) -> str:
        """Every user edit: one all-or-nothing change of the state (the widgets' commit).

        The document is held meanwhile: every model the change touches (plots, status,
        number boxes, the URL) goes to the browser in one message.
        """
        with pn.io.hold():
            return self.state.commit((owner, name, value))

    def _choice(self, widget_class, owner: param.Parameterized, name: str, label: str,
                **kwargs) -> pn.widgets.Widget:
        options = dict(owner.param[name].get_range())
        if list(options) == list(options.values()):
            options = list(options)
        widget = widget_class(label=label, options=options, value=getattr(owner, name),
                              css_classes=[f"{name}-input"], **kwargs)
        return bind_choice(widget, owner, name, self._commit)

    def _build_widgets(self) -> None:
        s, n, r, si = self.state, self.state.numbers, self.state.rheology, self.state.si
        commit = self._commit
        radio = pn.widgets.RadioButtonGroup
        self.configuration = self._choice(radio, s, "configuration", "Configuration",
                                          color="primary")
        self.units = self._choice(radio, s, "units", "Units")
        # One slider per number of the registry (a name shared by configurations is one).
        quantities = {}
        for entry in core.CONFIGURATIONS.values():
            for q in entry.numbers:
                quantities.setdefault(q.name, q)
        self.sliders = {
            name: ParameterSlider(n, name, _slider_label(q), log=q.scale == "log",
                                  steps=_slider_steps(q), key=name.lower(), commit=commit)
            for name, q in quantities.items()}
        self.law = self._choice(radio, r, "law", "Law")
        self.preset = self._choice(pn.widgets.Select, r, "preset", "Material preset")
        labels = {"mu_s": "μs", "mu_2": "μ₂", "theta_s": "θs [°]", "theta_2": "θ₂ [°]",
                  "I0": "I₀", "phi_max": "Φmax", "zeta": "ζ"}
        self.rheology_inputs = {k: ParameterInput(r, k, v, commit=commit)
                                for k, v in labels.items()}
        # One box per SI input of the registry (the slope θ is its number's slider).
        si_quantities = {}
        for entry in core.CONFIGURATIONS.values():
            for q in entry.si_quantities:
                if q.name in si.param:
                    si_quantities.setdefault(q.name, q)
        self.si_inputs = {name: ParameterInput(si, name, q.label, fmt="0.[000000]",
                                               commit=commit)
                          for name, q in si_quantities.items()}
        self.si_numbers = pn.pane.HTML("", disable_math=True, css_classes=["si-numbers"],
                                       margin=(0, 10))
        self.reset_button = pn.widgets.Button(label="Reset", color="warning",
                                              css_classes=["reset-button"], width=110)
        self.reset_button.on_click(lambda event: self.state.reset())
        self.download = pn.widgets.FileDownload(
            callback=self._csv, filename="muI_profiles.csv", label="Download profiles (CSV)",
            color="success", css_classes=["csv-download"], width=220)

    def _build_layout(self) -> None:
        self.si_card = pn.Card(
            pn.pane.Markdown("SI inputs set the numbers above (sliders follow).", margin=(0, 5)),
            pn.FlexBox(*self.si_inputs.values()), self.si_numbers,
            title="Physical units (SI)", sizing_mode="stretch_width", css_classes=["si-card"])
        ri = self.rheology_inputs
        rheology_card = pn.Card(
            self.preset, self.law,
            pn.Row(ri["mu_s"], ri["mu_2"], ri["I0"]),
            pn.Row(ri["theta_s"], ri["theta_2"]),
            pn.Row(ri["phi_max"], ri["zeta"]),
            title="Rheology μ(I), Φ(I)", sizing_mode="stretch_width", collapsed=False,
            css_classes=["rheology-card"])
        self.sidebar = pn.Column(
            pn.pane.Markdown("## μ(I) explorer\nExact steady μ(I) flows", margin=(0, 10)),
            self.configuration, self.units, *self.sliders.values(), self.nonlocal_panel.controls,
            self.si_card, rheology_card,
            pn.Row(self.reset_button, self.download),
            width=SIDEBAR_WIDTH, styles={"background": "#f5f6f8", "border-radius": "6px"},
            css_classes=["sidebar"], scroll=False)
        # Messages hold user text (URL keys and values, typed numbers): plain text escaped
        # into HTML by app.markup, in panes that render no Markdown and no math.
        self.url_alert = pn.pane.HTML("", disable_math=True, visible=False,
                                      css_classes=["url-message"], sizing_mode="stretch_width",
                                      styles=markup.banner_styles("warning"))
        self.message = pn.pane.HTML("", disable_math=True, visible=False,
                                    css_classes=["page-message"], sizing_mode="stretch_width",
                                    styles=markup.banner_styles("danger"))
        # Updated on every slider move: an HTML pane without math rendering only sets
        # innerHTML in the browser (a Bokeh Div re-lays out the page, ~15 ms).
        # Height reserved for four lines: the plots and the map below do not move when
        # the status rewraps (a fifth line, e.g. SI + three warnings, still grows it).
        self.status = HTMLText("", disable_math=True, sizing_mode="stretch_width",
                               css_classes=["regime-status"], margin=(5, 10),
                               styles={"font-size": "14px", "line-height": "1.45",
                                       "min-height": f"{4 * 1.45}em"})
        self.profile_pane = figure_grid(self.profiles.figures, ["profile-figures"])
        # One pane per extra view; only the current configuration's are visible (and drawn).
        # A pane gets its contents when first shown (_render): the views of the other
        # configurations (~240 Bokeh models) stay out of the page until then, which makes
        # the page lighter to load and every message cheaper (Bokeh indexes each model).
        self._view_contents = {
            name: [pn.pane.Markdown(f"### {view.title}", margin=(0, 10)),
                   *([pn.pane.Markdown(view.note, margin=(0, 10), styles={"font-size": "13px"})]
                     if view.note else []),
                   figure_grid(view.figures)]
            for name, view in self.views.items()}
        self.view_panes = {
            name: pn.Column(sizing_mode="stretch_width", css_classes=[f"{name}-view"],
                            visible=False)
            for name in self.views}
        self.equations = pn.Card(pn.pane.Markdown(EQUATIONS_MARKDOWN),
                                 title="Equations and the meaning of each number",
                                 collapsed=True, sizing_mode="stretch_width",
                                 css_classes=["equations-card"])
        self.history_slot = pn.Column(width=0, height=0, margin=0)  # app.url's component
        self.lessons = LessonPanel(self)  # its ?lesson=&step= are read by sync_with_url
        self.copy_python = CopyAsPython(self)
        self.transient = TransientPanel(self)  # start-up / stop animations, off the loop
        self.presentation = Presentation(  # its ?present=1 is read by sync_with_url
            self.sidebar, self._figures,
            [self.status, self.lessons.text, self.lessons.answer, self.lessons.position,
             *(contents[0] for contents in self._view_contents.values())])  # the views' titles
        self.main = pn.Column(self.history_slot, self.presentation, self.lessons,
                              self.url_alert, self.message, self.status, self.profile_pane,
                              self.nonlocal_panel.pane, self.transient,
                              *self.view_panes.values(), self.copy_python, self.equations,
                              sizing_mode="stretch_width", css_classes=["main-column"])
        self._layout = page_row(self.sidebar, self.main)

    def __panel__(self):
        return self._layout

    def _figures(self) -> list:
        """Every Bokeh figure of the page: the profiles and the extra views."""
        return [*self.profiles.figures, *self.nonlocal_panel.figures,
                *(f for v in self.views.values() for f in v.figures), *self.transient.figures]

    def page(self) -> pn.Tabs:
        """The explorer and, in a second tab built only when first opened, the paper figures."""
        def paper():
            from app.paper_page import paper_tab  # imports Bokeh figure code only on demand

            return paper_tab()

        return pn.Tabs(("Explorer", self), ("Paper figures", pn.panel(paper, defer_load=True)),
                       dynamic=True, sizing_mode="stretch_width")

    # --------------------------------------------------------------- callbacks
    def _csv(self) -> io.StringIO:
        """The profiles currently plotted, as CSV (FileDownload callback)."""
        if self.solution is None:
            return io.StringIO("# no profile\n")
        return io.StringIO(self.solution.to_csv())

    def _refresh(self, *events) -> None:
        """Push the current state into widgets and data sources; never raises.

        Skipped while the state applies a change (its end moves ``revision``).
        Bokeh's property validation is off meanwhile (its documented switch for update
        callbacks, :func:`bokeh.core.property.validation.validate`): every value drawn
        comes from a validated state through this code, never from the browser, and
        checking the types of ~40 assignments was ~10 % of a move's server time
        (``tests/app/test_refresh_cost.py`` re-validates what it stored).
        """
        if self.state.in_transaction:
            return
        try:
            with pn.io.hold(), validate(False):
                self._render()
        except Exception as err:  # never let a traceback reach the page or the log
            log.warning("refresh failed: %s: %s", type(err).__name__, err)
            self.message.param.update(
                object=markup.paragraphs([f"The page could not be updated ({err}); "
                                          "the last valid state is shown."]), visible=True)

    def _render(self) -> None:
        s = self.state
        key = s.configuration
        entry, view = core.CONFIGURATIONS[key], VIEWS[key]
        si_mode = s.units == "si"
        sol = s.solve()
        try:
            rheology = s.rheology.rheology()
        except core.MuIError:
            rheology = None
        # Controls of the current configuration; a number that is also an SI input (θ)
        # stays editable in SI mode.
        numbers = {q.name: q for q in entry.numbers}
        si_names = {q.name for q in entry.si_quantities}
        for name, slider in self.sliders.items():
            slider.visible = name in numbers
            slider.disabled = si_mode and name not in si_names
            if name in numbers and (view.window is None or view.window.number != name):
                slider.label = _slider_label(numbers[name])
        set_changed(self.si_card, visible=si_mode)
        for name, box in self.si_inputs.items():
            set_changed(box.input, visible=name in si_names)
        # Profiles (kept on the last valid state when there is no solution).
        if sol.profile is not None:
            self.profiles.update(sol, entry, view, rheology)
            self.solution = sol
            self.status.object = sol.status_html
        elif self.solution is None or self.solution.configuration != sol.configuration:
            self.profiles.source.data = {k: [] for k in self.profiles.source.data}
            self.solution = None
            self.status.object = "<b>No profile to show</b> (see the message above)."
        self.nonlocal_panel.show(sol, entry)
        set_changed(self.download, filename=f"muI_{key}_profiles.csv")
        # Messages.
        messages = [s.refusal] if s.refusal else []
        messages += [sol.message] if sol.message else []
        set_changed(
            self.message, object=markup.paragraphs(messages), visible=bool(messages),
            styles=markup.banner_styles(sol.severity if sol.message else "danger"))
        set_changed(self.url_alert, object=markup.paragraphs(self.url_messages),
                    visible=bool(self.url_messages))
        if si_mode:
            set_changed(self.si_numbers, object=markup.paragraphs([", ".join(
                f"{q.symbol} = {getattr(s.numbers, q.name):.4g}" for q in entry.numbers)]))
        # Extra views: only the current configuration's are visible and redrawn.
        current = {cls.name for cls in view.extra_views}
        for name, pane in self.view_panes.items():
            if name in current and not pane.objects:
                pane.objects = self._view_contents[name]
            set_changed(pane, visible=name in current)
        if rheology is None:
            return
        for name in current:
            self.views[name].show(sol, rheology)
        if view.window is not None:
            self._style_window(view.window, rheology)

    def _style_window(self, window, rheology: core.Rheology) -> None:
        """Paint a number's flow window on its slider track and state it in the title."""
        lo, hi = window.bounds(rheology)
        slider = self.sliders[window.number].slider
        start, end = slider.start, slider.end

        def pct(x: float) -> float:
            return 100.0 * min(max((x - start) / (end - start), 0.0), 1.0)

        css = _WINDOW_TRACK_CSS.format(a=pct(lo), b=pct(hi) if math.isfinite(hi) else 100.0)
        title = window.title.format(lo=f"{lo:.4g}",
                                    hi=f"{hi:.4g}" if math.isfinite(hi) and hi < 90 else "∞")
        if slider.stylesheets != [css]:
            slider.stylesheets = [css]
        self.sliders[window.number].label = title


def _slider_label(q: core.Quantity) -> str:
    """A slider's title from its registry quantity: its definition, cut at the colon if long."""
    text = q.description.rstrip(".")
    return text if len(text) <= 50 else text.split(":")[0]


def _slider_steps(q: core.Quantity) -> int:
    """Slider steps across the softbounds: the quantity's step on a linear slider, else 400."""
    lo, hi = q.softbounds
    if q.scale == "log" or not q.step:
        return 400
    return max(int(round((hi - lo) / q.step)), 1)


def sync_with_url(explorer: Explorer) -> list[str]:
    """Restore the state from the URL query string, then keep the URL in sync (:mod:`app.url`).

    Every value is validated by :meth:`ExplorerState.apply_query`; rejected ones
    are reported (and stored in ``explorer.url_messages``) and the current values
    kept. The lesson panel's ``?lesson=&step=`` and presentation mode's ``?present=1``
    are read first. The address bar
    then shows the validated state, each user gesture adds one history entry, and
    browser Back/Forward brings the page back to that entry.
    Returns the messages. Outside a server (no ``pn.state.location``) it does nothing.
    """
    loc = pn.state.location
    if loc is None:
        return []

    def show(messages: list[str]) -> None:
        explorer.url_messages = messages

    explorer.history_slot.objects = [bind_url(explorer.state, loc.search, show,
                                              parts=[explorer.lessons,
                                                     explorer.presentation],
                                              sliders=[s.slider for s in (
                                                  *explorer.sliders.values(),
                                                  *explorer.nonlocal_panel.sliders.values())])]
    return explorer.url_messages


def create_app() -> Explorer:
    """The explorer of one browser session, synced with its URL."""
    explorer = Explorer()
    try:
        sync_with_url(explorer)
    except Exception as err:  # a malformed URL must never break the page
        log.warning("URL ignored: %s", err)
        explorer.url_messages = [f"The URL could not be read ({err}); defaults are shown."]
    sessions.track(explorer)
    if pn.state.curdoc is not None:
        patch_messages.install(pn.state.curdoc)  # cheaper messages (~700 models)
    return explorer


#: Content-Security-Policy of the page (a <meta> element: Panel 1.9 offers no hook for
#: response headers). Bokeh renders the document from inline scripts and compiles
#: CustomJS with Function() (Panel also loads blob: modules it creates itself), so
#: 'unsafe-inline', 'unsafe-eval' and blob: scripts must stay: the
#: policy cannot stop an inline handler that an injection would add (escaping does,
#: app.markup). It does stop such code from loading anything or sending anything
#: anywhere but this server: scripts, styles, images, fonts and connections (the
#: websocket included) are same-origin only, and <base>, plugins and form posts to
#: other sites are refused. frame-ancestors can only be sent as a header: see the
#: README's Security section.
CONTENT_SECURITY_POLICY = "; ".join([
    "default-src 'self'",
    "script-src 'self' 'unsafe-inline' 'unsafe-eval' blob:",
    "style-src 'self' 'unsafe-inline'",
    "img-src 'self' data: blob:",
    "font-src 'self' data:",
    "connect-src 'self'",
    "frame-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'self'",
])

#: Panel extends its base page template with this (a string template of a document).
PAGE_TEMPLATE = (
    "{% block preamble %}"
    f'<meta http-equiv="Content-Security-Policy" content="{CONTENT_SECURITY_POLICY}">'
    '<meta name="referrer" content="same-origin">'
    "{{ super() }}{% endblock %}"
)


if pn.state.served:
    pn.state.curdoc.template = PAGE_TEMPLATE
    paint_fixes.install(pn.state.curdoc)
    create_app().page().servable(title="μ(I) explorer")
