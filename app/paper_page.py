"""The paper-reproduction page: every result figure of the paper, from :mod:`paper.figures`.

``paper_tab()`` returns a Panel object (one section per figure, caption below
each plot, a link to the claim-by-claim check), to be put into a tab of the
explorer or served alone: ``panel serve app/paper_page.py`` serves it at
``/paper_page``.

The figures are the same for every user, and building them costs ~1.5 s of CPU
(plus as much to serialise). So they are rendered **once per server process**,
in a background thread started at the first opening of the tab, into standalone
HTML pages (:func:`figure_pages`); each session then embeds those pages in
``<iframe srcdoc>`` elements, which costs the server loop nothing but sending
text. BokehJS is loaded by each frame from the server's own ``static/`` route.
Each figure scales down to a narrow window (a phone): :func:`_fit_width`.
"""

from __future__ import annotations

import html
import sys
import threading
from concurrent.futures import Future
from pathlib import Path

# `panel serve app/paper_page.py` runs this file as a script: make the repository
# root importable so that `paper` and `muI_core` resolve without installation.
_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)

import panel as pn  # noqa: E402
from panel.io.state import set_curdoc  # noqa: E402

from paper import figures  # noqa: E402

__all__ = ["paper_tab", "INTRO_MARKDOWN"]

INTRO_MARKDOWN = """\
### The paper, figure by figure

Tankeo, Richard & Canot, *Analytical solution of the μ(I)-rheology for fully developed
granular flows in simple configurations*: every result figure regenerated from `muI_core`
(glass beads, μ_s = tan 20.9°, μ₂ = tan 32.76°, I₀ = 0.279). Where the paper's printed
parameter values contradict its own definitions, the figures use what the definitions
give and the caption says why. The claim-by-claim check (constants, closed forms, example
values, scaling laws) is in `docs/paper-check.md`; the same figures as standalone files:
`python -m paper.figures --out artifacts/figures`.
"""


#: Makes the frame as tall as its content once BokehJS has drawn it (srcdoc frames are
#: same-origin, so the page may size its own frame element).
_FIT_FRAME = """<style>html, body { height: auto !important; }</style>
<script>
addEventListener("load", () => {
  const fit = () => {
    const frame = window.frameElement;
    if (frame) frame.style.height = (document.body.scrollHeight + 8) + "px";
  };
  new ResizeObserver(fit).observe(document.body);
  setTimeout(fit, 300);
});
</script>"""

_lock = threading.Lock()
_pages: Future | None = None


#: Narrowest a plot gets before a row of plots wraps [px] (a phone is 320-430 px wide).
_MIN_PLOT_WIDTH = 260


def _fit_width(obj) -> None:
    """Let a figure (a Bokeh layout of fixed-size plots and captions) fit a narrow window.

    Each plot scales to the width available, at most its designed width and keeping its aspect
    ratio; a row of plots wraps once they would be narrower than :data:`_MIN_PLOT_WIDTH`;
    captions follow the width. On a wide screen the figure is as designed.
    """
    from bokeh.models import LayoutDOM, Plot, Row

    for model in obj.select({"type": LayoutDOM}):
        if isinstance(model, Plot) and model.width is not None:
            model.update(sizing_mode="scale_width", max_width=model.width,
                         min_width=min(model.width, _MIN_PLOT_WIDTH))
        elif model.width is not None:  # a caption
            model.update(sizing_mode="stretch_width", max_width=model.width)
        else:  # a row or column
            model.sizing_mode = "stretch_width"
            if isinstance(model, Row):
                model.stylesheets = [*model.stylesheets, ":host { flex-wrap: wrap; }"]


def _render(future: Future) -> None:
    """Build every figure and write it as a standalone HTML page (runs in a worker thread)."""
    from bokeh.embed import file_html
    from bokeh.resources import Resources

    try:
        # "./static/...": BokehJS from the serving Bokeh server, relative to the page.
        resources = Resources(mode="server", root_url="./")
        pages = {}
        for name, obj in figures.build_all(caption=True).items():
            _fit_width(obj)
            page = file_html(obj, resources=resources, title=name)
            pages[name] = page.replace("</body>", _FIT_FRAME + "</body>")
        future.set_result(pages)
    except Exception as err:  # shown in the tab, never raised into the server loop
        future.set_exception(err)


def figure_pages() -> Future:
    """The standalone HTML page of every figure, as a future (rendered once per process).

    The first call starts the rendering in a daemon thread and returns at once;
    later calls return the same future.
    """
    global _pages
    with _lock:
        if _pages is None:
            _pages = Future()
            threading.Thread(target=_render, args=(_pages,), name="paper-figures",
                             daemon=True).start()
        return _pages


def _frames(pages: dict[str, str]) -> list[pn.viewable.Viewable]:
    return [pn.pane.HTML(f'<iframe class="paper-figure" title="{html.escape(name)}" '
                         f'srcdoc="{html.escape(page, quote=True)}" '
                         'style="width: 100%; height: 560px; border: 0"></iframe>',
                         name=name, sizing_mode="stretch_width", margin=(10, 5, 25, 5))
            for name, page in pages.items()]


def paper_tab() -> pn.viewable.Viewable:
    """All paper figures as one scrollable Panel column.

    Returns
    -------
    panel.Column
        Intro text, then one frame (plot and caption) per figure of
        :data:`paper.figures.FIGURES`, in paper order. Returns at once: while the
        figures are first rendered (once per process, off the server loop) the
        column says so, and fills itself when they are ready.
    """
    intro = pn.pane.Markdown(INTRO_MARKDOWN, sizing_mode="stretch_width")
    waiting = pn.pane.HTML("<p><i>Rendering the paper's figures (once per server)…</i></p>",
                           css_classes=["paper-waiting"])
    col = pn.Column(intro, waiting, name="Paper figures", sizing_mode="stretch_width")
    future = figure_pages()

    def fill(*args) -> None:
        try:
            col.objects = [intro, *_frames(future.result())]
        except Exception as err:
            col.objects = [intro, pn.pane.Str(f"The figures could not be rendered: {err}")]

    if future.done():
        fill()
    else:
        doc = pn.state.curdoc
        if doc is None:
            future.result()
            fill()
        else:
            def fill_in_session() -> None:
                with set_curdoc(doc):
                    fill()

            def schedule(f: Future) -> None:
                # Bokeh's add_next_tick_callback is thread-safe: fill in the session's loop.
                try:
                    doc.add_next_tick_callback(fill_in_session)
                except Exception:  # the session closed meanwhile: nothing to fill
                    pass

            future.add_done_callback(schedule)
    return col


if __name__.startswith("bokeh"):
    pn.extension(notifications=False)
    paper_tab().servable(title="muI explorer: paper figures")
