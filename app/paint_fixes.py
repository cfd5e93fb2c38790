"""Two BokehJS 3.9 behaviours that made every repaint of a plot force ~15 style recalculations.

Measured with a Chrome trace of Λ moves (``benchmarks/browser_trace.py``): one move repaints
six plots, and each plot's paint spent most of its time in forced style recalculations
(``getPropertyValue`` ~35 ms of JS per move, ~60 style recalculations per move). Two BokehJS
behaviours combine:

* **Every renderer rewrites its ``<style>`` at every paint.** ``RendererView.paint`` calls
  ``update_position``, which sets the ``textContent`` of the renderer's position stylesheet
  (``core/dom`` ``InlineStyleSheet._update``) even when the text is the same; any write
  dirties the document's style.
* **Every visual property read asks the computed style.** ``VisualProperties._get_css_value``
  (``core/visuals/visual``) reads ``getComputedStyle(el).getPropertyValue("--bk-...")`` for
  each line, fill, hatch and text property drawn, so that CSS custom properties can override
  a colour; with the style dirty, each read forces a recalculation.

The fixes, installed once per page by :func:`install` (a ``CustomJS`` run at Bokeh's
``document_ready``):

* a stylesheet's text is only written when it changes (the same text leaves the ``<style>``
  element and the cascade untouched, so nothing else can see the difference);
* ``_get_css_value`` answers "not set" without reading the style: this page defines no
  ``--bk-*`` custom property (neither do Panel's nor Bokeh's own stylesheets; a browser test
  checks the page's stylesheets), so the read could only ever return "".

Both patch private BokehJS internals: ``pyproject.toml`` pins ``bokeh>=3.9,<3.10``, the
script checks that each patched function exists (it leaves BokehJS untouched and says so in
the console otherwise) and records what it patched in ``window.muIPaintFixes``;
``tests/app/test_paint_fixes_browser.py`` checks that they are installed and that a repaint
with nothing changed no longer recalculates style.
"""

from __future__ import annotations

from bokeh.models import CustomJS

__all__ = ["PAINT_FIXES_JS", "PATCHED", "install"]

#: What the script patches, in the order it reports them in ``window.muIPaintFixes``.
PATCHED = ("InlineStyleSheet._update", "VisualProperties._get_css_value")

PAINT_FIXES_JS = """
if (window.muIPaintFixes == null) {
  const done = [];
  try {
    const dom = Bokeh.require("core/dom");
    const sheet = dom.InlineStyleSheet && dom.InlineStyleSheet.prototype;
    if (sheet && typeof sheet._update === "function") {
      const write = sheet._update;
      sheet._update = function (css) {
        if (this.el.textContent !== css) write.call(this, css);
      };
      done.push("InlineStyleSheet._update");
    }
    const visual = Bokeh.require("core/visuals/visual");
    const props = visual.VisualProperties && visual.VisualProperties.prototype;
    if (props && typeof props._get_css_value === "function") {
      props._get_css_value = function (_name) { return ""; };
      done.push("VisualProperties._get_css_value");
    }
  } catch (err) {
    console.warn("muI explorer: BokehJS paint fixes not installed:", err);
  }
  if (done.length < 2) {
    console.warn("muI explorer: BokehJS " + Bokeh.version + " lacks a patched function; " +
                 "installed: " + done.join(", "));
  }
  window.muIPaintFixes = done;
}
"""


def install(doc) -> None:
    """Run :data:`PAINT_FIXES_JS` in the browser when the Bokeh document ``doc`` is ready."""
    doc.js_on_event("document_ready", CustomJS(code=PAINT_FIXES_JS))
