"""Four BokehJS 3.9 behaviours that made each plot repaint cost style recalculations.

Found with a Chrome trace of Λ moves (``benchmarks/browser_trace.py``): one move repaints
six plots, and before these fixes the paints spent most of their time in forced style
recalculations (``getPropertyValue`` ~35 ms of JS and ~60 style recalculations per move):

* **Every renderer rewrites its ``<style>`` at every paint.** ``RendererView.paint`` calls
  ``update_position``, which sets the text of the renderer's position stylesheet
  (``core/dom`` ``InlineStyleSheet._update``) even when it is the same; any write dirties
  the document's style.
* **Every visual property read asks the computed style.** ``VisualProperties._get_css_value``
  (``core/visuals/visual``) reads ``getComputedStyle(el).getPropertyValue("--bk-...")`` for
  each line, fill, hatch and text property drawn, so that CSS custom properties can override
  a colour; with the style dirty, each read forces a recalculation.
* **A legend rebuilds its items' DOM at every data change** (a canvas, a label and an overlay
  element per item): it listens to any change reachable from its items, down to the data of
  the sources of the renderers they list, i.e. to every slider move; the new elements then
  invalidate the plot's layout.

The fixes, installed once per page by :func:`install` (a ``CustomJS`` run at Bokeh's
``document_ready``):

* a stylesheet's text is only written when it changes (the same text leaves the ``<style>``
  element and the cascade untouched, so nothing can see the difference);
* ``_get_css_value`` answers "not set" without reading the style: this page defines no
  ``--bk-*`` custom property (neither do Panel's nor Bokeh's own stylesheets, which a
  browser test checks), so the read could only ever return "";
* a legend rebuilds its items only when its entries change, compared the way the legend's
  own paint compares them (``_should_rerender_items``: same items, same labels), else it only
  refreshes their muted / hidden state; a change of the legend model itself still
  re-renders it whole;
* a plot's font size is read once per paint: ``PlotView.base_font_size`` reads
  ``getComputedStyle(plot).fontSize`` for each text it draws or measures (title, axis
  labels, tick labels, for their extents and their paint: ~8 reads per paint, ~7 ms of JS
  per Λ move); within one ``repaint`` / ``paint`` / ``compute_layout`` call the value is
  read once and kept, then dropped (a paint changes no font size; presentation mode's
  bigger text is read by the next paint).

All four patch private BokehJS internals: ``pyproject.toml`` pins ``bokeh>=3.9,<3.10``; the
script checks that each patched function exists (it leaves a missing one alone and says so
in the console) and lists what it patched in ``window.muIPaintFixes``.
``tests/app/test_paint_fixes_browser.py`` checks that they are installed and what they are
for: a repaint with nothing changed recalculates no style, a slider move rebuilds no legend,
a plot's paint reads its computed style at most once.
"""

from __future__ import annotations

from bokeh.models import CustomJS

__all__ = ["PAINT_FIXES_JS", "PATCHED", "install"]

#: What the script patches, in the order it reports them in ``window.muIPaintFixes``.
PATCHED = ("InlineStyleSheet._update", "VisualProperties._get_css_value",
           "LegendView._render_items", "PlotView.base_font_size")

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
    const legend = Bokeh.require("models/annotations/legend");
    const view = legend.LegendView && legend.LegendView.prototype;
    if (view && typeof view._render_items === "function" && typeof view.render === "function" &&
        "_should_rerender_items" in view) {
      const render_items = view._render_items, render = view.render;
      view.render = function () {
        this.muIRendering = true;
        try { return render.call(this); } finally { this.muIRendering = false; }
      };
      view._render_items = function () {
        if (this.muIRendering || this.entries.length == 0 || this._should_rerender_items) {
          return render_items.call(this);
        }
        for (const entry of this.entries) this._toggle_inactive(entry);
      };
      done.push("LegendView._render_items");
    }
    const canvas = Bokeh.require("models/plots/plot_canvas");
    const plot = canvas.PlotView && canvas.PlotView.prototype;
    const font = plot && Object.getOwnPropertyDescriptor(plot, "base_font_size");
    if (font && typeof font.get === "function" && typeof plot.repaint === "function" &&
        typeof plot.paint === "function" && typeof plot.compute_layout === "function") {
      const read = font.get;
      Object.defineProperty(plot, "base_font_size", {
        configurable: true,
        get() {
          if (!this.muIPainting) return read.call(this);
          if (!("muIFontSize" in this)) this.muIFontSize = read.call(this);
          return this.muIFontSize;
        },
      });
      for (const name of ["repaint", "paint", "compute_layout"]) {
        const method = plot[name];
        plot[name] = function (...args) {
          const outer = !this.muIPainting;
          if (outer) { this.muIPainting = true; delete this.muIFontSize; }
          try { return method.apply(this, args); } finally {
            if (outer) { this.muIPainting = false; delete this.muIFontSize; }
          }
        };
      }
      done.push("PlotView.base_font_size");
    }
  } catch (err) {
    console.warn("muI explorer: BokehJS paint fixes not installed:", err);
  }
  if (done.length < 4) {
    console.warn("muI explorer: BokehJS " + Bokeh.version + " lacks a patched function; " +
                 "installed: " + done.join(", "));
  }
  window.muIPaintFixes = done;
}
"""


def install(doc) -> None:
    """Run :data:`PAINT_FIXES_JS` in the browser when the Bokeh document ``doc`` is ready."""
    doc.js_on_event("document_ready", CustomJS(code=PAINT_FIXES_JS))
