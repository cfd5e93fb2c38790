"""Browser tests of presentation mode, the phone / tablet layout and the SI axes (issue 12).

Served page, headless Chromium (fixtures in ``conftest.py``). Bokeh draws plot text on a
canvas: its sizes are read from the models of the served document
(``Bokeh.documents[0]``); HTML text is measured with ``getComputedStyle``. The
screenshots of every lesson step at both sizes are ``scripts/lesson_screenshots.py``.
"""

from __future__ import annotations

import re
import time

import numpy as np
import pytest
from browser_helpers import STATUS, wait_status, wait_text

import muI_core as core
from app.lessons import load_lessons

#: The lesson whose steps point at the regime map's error (highlight "error_map").
LESSON_TITLE = load_lessons()["fit_fails"].title

pytestmark = pytest.mark.browser

#: Every fixed *text_font_size of every model of the document, in px (pt x 4/3).
FONT_SIZES_JS = """() => {
  const out = [];
  for (const m of Bokeh.documents[0].all_models) {
    for (const name of Object.keys(m.properties)) {
      if (!name.endsWith("text_font_size")) continue;
      let v = m[name];
      if (v != null && typeof v === "object") v = v.value;
      if (typeof v !== "string") continue;
      const r = /^([\\d.]+)(px|pt)$/.exec(v);
      if (r) out.push([m.type, name, parseFloat(r[1]) * (r[2] === "pt" ? 4 / 3 : 1)]);
    }
  }
  return out;
}"""

#: Bounding boxes [left, right] of every drawn canvas (the plots), through shadow roots.
CANVASES_JS = """() => {
  const out = [];
  const walk = (root) => {
    for (const el of root.querySelectorAll("*")) {
      if (el.tagName === "CANVAS") {
        const r = el.getBoundingClientRect();
        if (r.width > 0 && r.height > 0) out.push([r.left, r.right]);
      }
      if (el.shadowRoot) walk(el.shadowRoot);
    }
  };
  walk(document);
  return out;
}"""

#: The paper-figure frames: [frames, frames with a drawn canvas, the [left, right] of every
#: drawn canvas inside them in page coordinates] (through shadow roots and into the frames).
PAPER_CANVASES_JS = """() => {
  const frames = [];
  const boxes = [];
  const walk = (root, found) => {
    for (const el of root.querySelectorAll("*")) {
      found(el);
      if (el.shadowRoot) walk(el.shadowRoot, found);
    }
  };
  walk(document, (el) => {
    if (el.tagName === "IFRAME" && el.classList.contains("paper-figure")) frames.push(el);
  });
  let drawn = 0;
  for (const frame of frames) {
    const doc = frame.contentDocument;
    if (!doc || !doc.body) continue;
    const left = frame.getBoundingClientRect().left;
    const mine = [];
    walk(doc, (el) => {
      if (el.tagName !== "CANVAS") return;
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) mine.push([left + r.left, left + r.right]);
    });
    if (mine.length) drawn += 1;
    boxes.push(...mine);
  }
  return [frames.length, drawn, boxes];
}"""

#: The computed font size [px] of the first element of class `css` (through shadow roots).
COMPUTED_FONT_JS = """(css) => {
  const find = (root) => {
    for (const el of root.querySelectorAll("*")) {
      if (el.classList && el.classList.contains(css)) return el;
      if (el.shadowRoot) { const f = find(el.shadowRoot); if (f) return f; }
    }
    return null;
  };
  const el = find(document);
  const inner = el.shadowRoot ? el.shadowRoot.querySelector("div") || el : el;
  return parseFloat(getComputedStyle(inner).fontSize);
}"""


#: The computed font size [px] of an element (a button inside a widget's shadow root).
BUTTON_FONT_JS = "(el) => parseFloat(getComputedStyle(el).fontSize)"


def _axis_labels(p) -> list[str]:
    return p.evaluate("""() => [...Bokeh.documents[0].all_models]
        .filter(m => m.type === "LinearAxis" && m.axis_label)
        .map(m => m.axis_label)""")


def test_present_mode_has_big_plot_text_no_sidebar_and_exits(server, page):
    p = page.page
    p.set_viewport_size({"width": 1920, "height": 1080})
    page.open(server.url + "?present=1&lesson=shear_band&step=3")
    wait_text(p, ".lesson-position", "Step 3 of")
    p.locator(".sidebar").wait_for(state="hidden")
    sizes = p.evaluate(FONT_SIZES_JS)
    assert len(sizes) > 40  # titles, axes, legends, labels of 4 profiles + the maps
    small = [s for s in sizes if s[2] < 18]
    assert not small, small
    assert p.evaluate(COMPUTED_FONT_JS, "regime-status") >= 20
    assert p.evaluate(COMPUTED_FONT_JS, "lesson-text") >= 20
    # The lesson buttons a presenter clicks: >= 18 px text, taller than a default button.
    buttons = [p.locator(f"{css} button") for css in (".lesson-prev", ".lesson-next",
                                                        ".lesson-show-answer")]
    assert all(b.evaluate(BUTTON_FONT_JS) >= 18 for b in buttons)
    assert all(b.bounding_box()["height"] >= 40 for b in buttons)
    # The four profiles side by side across the screen, inside it.
    boxes = p.evaluate(CANVASES_JS)
    assert all(0 <= left and right <= 1920 for left, right in boxes)
    assert p.evaluate("() => window.location.search").endswith("present=1")
    # The controls are reachable, then the mode is left: sidebar back, URL without present.
    p.locator(".controls-toggle button").click()
    p.locator(".sidebar").wait_for(state="visible")
    p.locator(".present-button button").click()
    p.wait_for_function("() => !window.location.search.includes('present')", timeout=10_000)
    assert p.locator(".present-button button").inner_text() == "Present"
    assert min(s[2] for s in p.evaluate(FONT_SIZES_JS)) < 18  # normal sizes again
    p.wait_for_function(f"(el) => ({BUTTON_FONT_JS})(el) < 18",
                        arg=buttons[1].element_handle(), timeout=10_000)
    assert all(b.bounding_box()["height"] < 40 for b in buttons)
    # a text that had no size of its own loses the presentation's (not left at 24 px)
    assert p.evaluate(COMPUTED_FONT_JS, "lesson-position") < 20
    p.set_viewport_size({"width": 1600, "height": 1300})


@pytest.mark.parametrize("width,height", [(390, 844), (768, 1024)])
def test_small_screens_do_not_scroll_sideways(server, page, width, height):
    """Every configuration (its profiles and extra views) fits the width of a phone, a tablet."""
    p = page.page
    p.set_viewport_size({"width": width, "height": height})
    page.open(server.url)
    for button, status in (("plane shear", "Localised flow"), ("Poiseuille", "plug in the"),
                           ("inclined plane", "Flowing layer")):
        p.get_by_role("button", name=button, exact=True).click()
        wait_status(p, status)
        p.wait_for_timeout(500)  # the newly shown views are laid out
        scroll, inner = p.evaluate(
            "() => [document.documentElement.scrollWidth, window.innerWidth]")
        assert scroll <= inner == width, button
        boxes = p.evaluate(CANVASES_JS)
        assert len(boxes) >= 6, button  # 4 profiles and two extra figures at least
        outside = [b for b in boxes if b[0] < 0 or b[1] > width + 0.5]
        assert not outside, (button, outside)
    # The sidebar is stacked above the plots, full width.
    sidebar = p.locator(".sidebar").first.bounding_box()
    status = p.locator(STATUS).first.bounding_box()
    assert sidebar["y"] + sidebar["height"] <= status["y"]
    assert sidebar["width"] >= width - 30
    # The paper-figures tab: each figure (fixed-size plots of up to 1200 px) scales to the width.
    p.get_by_text("Paper figures", exact=True).first.click()
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        frames, drawn, boxes = p.evaluate(PAPER_CANVASES_JS)
        if frames >= 10 and drawn == frames:
            break
        p.wait_for_timeout(250)
    assert frames >= 10 and drawn == frames, (frames, drawn)
    p.wait_for_timeout(500)  # the plots have scaled to their frames
    frames, drawn, boxes = p.evaluate(PAPER_CANVASES_JS)
    outside = [b for b in boxes if b[0] < -0.5 or b[1] > width + 0.5]
    assert not outside, outside
    assert p.evaluate("() => document.documentElement.scrollWidth") <= width
    p.set_viewport_size({"width": 1600, "height": 1300})


def test_si_axes_in_the_browser(server, page):
    """Axis labels in SI and the plotted numbers equal to the core's SI converter's."""
    page.open(server.url + "?configuration=poiseuille&units=si&K=-100000&H=0.01&P0=1000"
                           "&rho_s=2500")
    p = page.page
    text = wait_status(p, "SI:")
    assert re.search(r"u_max = [\d.]+ m/s", text)
    labels = _axis_labels(p)
    assert "y [mm]" in labels and "u [m/s]" in labels and "y* = y/H" not in labels
    data = page.source("profile")
    Lambda, beta = core.channel_numbers(-1e5, 1e3, 0.01, 0.0005, 2500.0)
    result = core.poiseuille(Lambda, beta, n=401)
    si = core.units.poiseuille_si(result, -1e5, 0.01, 1e3, 2500.0)
    np.testing.assert_allclose(data["y"], si["y"] * 1e3, rtol=1e-9)
    np.testing.assert_allclose(data["u"], si["u"], rtol=1e-9)
    tips = p.evaluate("""() => [...Bokeh.documents[0].all_models]
        .filter(m => m.type === "HoverTool").map(m => JSON.stringify(m.tooltips))""")
    assert any("u [m/s]" in t and "y [mm]" in t for t in tips)
    assert any("|τ| [Pa]" in t for t in tips)


def test_a_step_pointing_at_a_map_scrolls_it_into_sight_on_a_projector(server, page):
    p = page.page
    p.set_viewport_size({"width": 1920, "height": 1080})
    page.open(server.url + "?lesson=shear_band&step=5&present=1")
    wait_text(p, ".lesson-position", "Step 5 of")
    wait_text(p, ".lesson-text", "Look at")
    assert p.evaluate("() => window.scrollY") == 0
    box = p.locator(".regime_map-view").first.bounding_box()
    assert box["y"] + box["height"] > 1080  # below the fold: the test can fail
    p.locator(".lesson-picker select").select_option(label=LESSON_TITLE)
    wait_text(p, ".lesson-text", "Look at")
    p.wait_for_function("() => window.scrollY > 0", timeout=10_000)
    p.wait_for_timeout(800)  # the smooth scroll has ended
    box = p.locator(".regime_map-view").first.bounding_box()
    assert box["y"] + box["height"] <= 1080 + 1
    p.set_viewport_size({"width": 1600, "height": 1300})
