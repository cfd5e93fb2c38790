"""The BokehJS paint fixes of :mod:`app.paint_fixes`, checked by what they are for.

Served page, headless Chromium (fixtures in ``conftest.py``). Counts, not timings: style
recalculations are Chromium's own counter (CDP ``Performance.getMetrics``,
``RecalcStyleCount``), legend items are the DOM elements the legend view holds.
"""

from __future__ import annotations

import pytest
from browser_helpers import wait_status

from app.paint_fixes import PATCHED

pytestmark = pytest.mark.browser

#: Every plot view of the page (through layouts), as a list.
PLOT_VIEWS_JS = """
const views = [];
const walk = (v) => { views.push(v); for (const c of v.children_views()) walk(c); };
for (const root of Bokeh.index) walk(root);
const plots = views.filter(v => typeof v._actual_paint === "function" && v.is_displayed);
"""

#: Repaint every displayed plot with nothing changed; resolve after two animation frames.
REPAINT_ALL_JS = "async () => {" + PLOT_VIEWS_JS + """
  for (const pv of plots) pv.request_paint();
  for (let i = 0; i < 3; i++) await new Promise(r => requestAnimationFrame(r));
  return plots.length;
}"""

#: Keep the velocity panel's legend and its first item element in window.muILegend;
#: return its labels as the page shows them.
LEGEND_JS = "() => {" + PLOT_VIEWS_JS + """
  const pv = plots.find(p => p.model.title && p.model.title.text === "Velocity");
  const lv = [...pv.renderer_views.values()].find(v => v.model.type === "Legend");
  window.muILegend = {view: lv, first: lv.entries[0].el};
  return lv.entries.map(e => e.label_el.textContent);
}"""

#: Move a slider (CSS class) through its model, as a drag does; resolve once the new
#: profile is painted.
MOVE_JS = """async ([slider_class, value]) => {
  const doc = Bokeh.documents[0];
  const slider = [...doc.all_models].find(
      m => m.css_classes && m.css_classes.includes(slider_class));
  const source = doc.get_model_by_name("profile");
  const data = new Promise(r => source.properties.data.change.connect(() => r()));
  slider.value = value;
  await data;
  for (let i = 0; i < 3; i++) await new Promise(r => requestAnimationFrame(r));
}"""



def _count_calls_js(method: str, store: str) -> str:
    """JS counting, from now on, the calls of every displayed plot view's ``method``, by
    plot title, in ``window[store]`` (a second call restarts the counts)."""
    return "() => {" + PLOT_VIEWS_JS + f"""
  window.{store} = {{}};
  for (const pv of plots) {{
    const title = pv.model.title.text;
    window.{store}[title] = 0;
    if (pv.muICounting_{method}) continue;  // counting already (an earlier call)
    const call = pv.{method}.bind(pv);
    pv.{method} = (...args) => {{ window.{store}[title] = (window.{store}[title] || 0) + 1;
                                   return call(...args); }};
    pv.muICounting_{method} = true;
  }}
}}"""


#: Count the paints of every displayed plot, by title, from now on (window.muIPaints).
COUNT_PAINTS_JS = _count_calls_js("_actual_paint", "muIPaints")

#: Count, from now on, the computed-style reads of the displayed plots' own elements
#: (window.muIFontReads): what PlotView.base_font_size reads.
COUNT_FONT_READS_JS = "() => {" + PLOT_VIEWS_JS + """
  window.muIPlotEls = new Set(plots.map(pv => pv.el));
  window.muIFontReads = 0;
  if (window.muIComputedStyle == null) {
    const read = window.muIComputedStyle = window.getComputedStyle;
    window.getComputedStyle = function (el, ...rest) {
      if (window.muIPlotEls.has(el)) window.muIFontReads += 1;
      return read.call(this, el, ...rest);
    };
  }
}"""

#: Count, from now on, the repaints of each displayed plot's primary canvas (its image,
#: glyphs, axes and labels; the "overlay" level has a canvas of its own), by title.
COUNT_PRIMARY_JS = _count_calls_js("_paint_primary", "muIPrimary")

#: Whether any stylesheet of the page (documents and shadow roots, <style> elements and
#: adopted sheets) mentions a --bk-* custom property; the matching rule texts.
BK_CUSTOM_PROPERTIES_JS = """() => {
  const hits = [];
  const scan = (sheet) => {
    let rules;
    try { rules = sheet.cssRules; } catch (e) { return; }
    for (const rule of rules) if (rule.cssText.includes("--bk-")) hits.push(rule.cssText);
  };
  const walk = (root) => {
    for (const sheet of root.styleSheets || []) scan(sheet);
    for (const sheet of root.adoptedStyleSheets || []) scan(sheet);
    for (const el of root.querySelectorAll("*")) if (el.shadowRoot) walk(el.shadowRoot);
  };
  walk(document);
  return hits;
}"""


def _style_recalcs(cdp) -> float:
    metrics = cdp.send("Performance.getMetrics")["metrics"]
    return next(m["value"] for m in metrics if m["name"] == "RecalcStyleCount")


def test_paint_fixes_installed_and_doing_their_job(server, page):
    p = page.page
    page.open(server.url)
    assert p.evaluate("() => window.muIPaintFixes") == list(PATCHED)
    # The second fix answers "no CSS override" for every --bk-* property: none is defined.
    assert p.evaluate(BK_CUSTOM_PROPERTIES_JS) == []

    # A repaint with nothing changed rewrites no stylesheet: no style recalculation.
    # (Unpatched BokehJS rewrites each renderer's position style at every paint and
    # recalculates style dozens of times here.)
    cdp = p.context.new_cdp_session(p)
    cdp.send("Performance.enable")
    p.evaluate(REPAINT_ALL_JS)  # settle
    before = _style_recalcs(cdp)
    assert p.evaluate(REPAINT_ALL_JS) >= 6  # four profiles, the maps, the start-up plot
    assert _style_recalcs(cdp) - before <= 1

    # A Λ move repaints the legend's glyphs but keeps its item elements...
    labels = p.evaluate(LEGEND_JS)
    assert labels[0] == "μ(I) law"
    p.evaluate(MOVE_JS, ["lambda-slider", 1.4])
    assert p.evaluate("() => window.muILegend.view.entries[0].el === window.muILegend.first")
    _each_plot_painted_once_per_move(p, "lambda-slider", [1.3, 1.1, 1.5, 1.2])
    # A plot's paint reads its font size (computed style) once, not once per title, axis
    # label and tick labels, and again for their extents (unpatched: ~8 per paint).
    p.evaluate(COUNT_PAINTS_JS)
    p.evaluate(COUNT_FONT_READS_JS)
    for value in (1.4, 1.0):
        p.evaluate(MOVE_JS, ["lambda-slider", value])
    paints = sum(p.evaluate("() => window.muIPaints").values())
    assert paints >= 12  # six plots, two moves
    assert 0 < p.evaluate("() => window.muIFontReads") <= paints
    # Plots whose only change on a Λ move is a mark (app.plots.MOVING_MARK) repaint their
    # overlay canvas only: the regime map's image and the start-up curve are not redrawn.
    p.evaluate(COUNT_PRIMARY_JS)
    for value in (1.3, 1.1):
        p.evaluate(MOVE_JS, ["lambda-slider", value])
    primary = p.evaluate("() => window.muIPrimary")
    assert primary["Velocity"] == primary["Inertial number"] == 2, primary
    marks_only = [t for t in primary if t.startswith(("Λ_critical", "Start-up"))]
    assert len(marks_only) == 2, primary
    assert all(primary[t] == 0 for t in marks_only), primary
    # ...and a change of its entries still rebuilds it: Poiseuille names its own reference.
    p.get_by_role("button", name="Poiseuille", exact=True).click()
    wait_status(p, "plug in the")
    p.wait_for_timeout(300)
    shown = p.evaluate("() => window.muILegend.view.entries.map(e => e.label_el.textContent)")
    items = p.evaluate("""() => window.muILegend.view.model.items
        .filter(i => i.visible).map(i => i.label.value)""")
    assert shown == items
    assert shown != labels
    _each_plot_painted_once_per_move(p, "beta-slider", [0.95, 0.9, 1.1, 1.0])
    # The β figures' curves depend on Λ only: a β move repaints their β line (an overlay).
    p.evaluate(COUNT_PRIMARY_JS)
    p.evaluate(MOVE_JS, ["beta-slider", 0.92])
    primary = p.evaluate("() => window.muIPrimary")
    beta_figures = [t for t in primary if t.startswith(("Maximum velocity", "Plug half-width"))]
    assert len(beta_figures) == 2 and primary["Velocity"] == 1, primary
    assert all(primary[t] == 0 for t in beta_figures), primary


def _each_plot_painted_once_per_move(p, slider: str, values: list[float]) -> None:
    """No plot paints twice per move (a DataRange1d refitted after new data did: app.plots).

    The first of ``values`` is a warm-up move; each must differ from the one before.
    """
    p.evaluate(MOVE_JS, [slider, values[0]])  # newly shown views have settled after it
    p.evaluate(COUNT_PAINTS_JS)
    for value in values[1:]:
        p.evaluate(MOVE_JS, [slider, value])
    paints = p.evaluate("() => window.muIPaints")
    assert paints["Velocity"] == len(values) - 1, paints
    assert max(paints.values()) == len(values) - 1, paints
