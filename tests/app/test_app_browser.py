"""End-to-end tests: the served explorer in headless Chromium (Playwright, sync API).

Each test opens the page of a ``panel serve app/explorer.py`` subprocess (see
``conftest.py``); the ``page`` fixture fails a test on any console or page
error and the ``server`` fixture fails the session if the server logged a
traceback. A screenshot is saved to ``artifacts/explorer.png``.
"""

from __future__ import annotations

import csv
import io
import math
import time
from pathlib import Path
from urllib.parse import parse_qs, urlparse

import pytest
from browser_helpers import (
    MESSAGE,
    STATUS,
    set_input,
    status_text,
    text_of,
    wait_status,
    wait_text,
)

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"

pytestmark = pytest.mark.browser


def drag_log_slider(page, css: str, target: float, lo: float, hi: float, steps: int = 15) -> None:
    """Drag the handle of a log-response slider to ``target`` with the mouse."""
    base = page.locator(f"{css} .noUi-base").first.bounding_box()
    handle = page.locator(f"{css} .noUi-handle").first.bounding_box()
    frac = (math.log10(target) - math.log10(lo)) / (math.log10(hi) - math.log10(lo))
    x0, y0 = handle["x"] + handle["width"] / 2, handle["y"] + handle["height"] / 2
    x1 = base["x"] + frac * base["width"]
    page.mouse.move(x0, y0)
    page.mouse.down()
    for i in range(1, steps + 1):
        page.mouse.move(x0 + (x1 - x0) * i / steps, y0)
        page.wait_for_timeout(30)
    page.mouse.up()


def test_page_loads_without_errors_and_has_every_control(server, page):
    page.open(server.url)  # first-load time is measured by benchmarks/browser_latency.py
    p = page.page
    for css in [".configuration-input", ".units-input", ".lambda-slider", ".alpha-slider",
                ".epsilon-slider", ".lambda-input", ".alpha-input", ".epsilon-input",
                ".law-input", ".preset-input", ".mu_s-input", ".mu_2-input", ".theta_s-input",
                ".theta_2-input", ".I0-input", ".phi_max-input", ".zeta-input",
                ".reset-button", ".csv-download", ".equations-card", STATUS]:
        assert p.locator(css).count() >= 1, f"{css} missing"
    # The four profile panels, the map, the Bokeh save tool.
    assert "Localised flow" in status_text(p)
    assert "Λ_critical = 9.96" in status_text(p)
    for name in ("profile", "map_image", "map_isolines", "map_point", "map_boundary"):
        assert p.evaluate(f"() => Bokeh.documents[0].get_model_by_name('{name}') != null")
    assert p.evaluate("""() => Bokeh.documents[0].all_models && [...Bokeh.documents[0].all_models]
        .some(m => m.type === 'SaveTool')""")
    # Poiseuille controls.
    p.get_by_role("button", name="Poiseuille", exact=True).click()
    wait_status(p, "plug in the centre")
    assert p.locator(".beta-slider").is_visible()
    assert p.locator(".beta-input").is_visible()
    assert "0.8739" in text_of(p, ".beta-slider")
    # SI mode shows the SI inputs and the numbers they give.
    p.get_by_role("button", name="SI", exact=True).click()
    p.locator(".si-card").wait_for(state="visible")
    for key in ("P0", "H", "d", "rho_s", "K"):
        assert p.locator(f".{key}-input").first.is_visible(), key
    assert "SI: u_max" in wait_status(p, "SI:")
    p.locator(".equations-card").click()
    ARTIFACTS.mkdir(exist_ok=True)
    p.screenshot(path=str(ARTIFACTS / "explorer-poiseuille-si.png"), full_page=True)


def test_dragging_lambda_across_critical_flips_regime(server, page):
    page.open(server.url)
    p = page.page
    before = page.source("profile")
    assert "Localised flow" in status_text(p)
    assert min(before["y"]) == 0 and before["u"][0] == 0
    drag_log_slider(p, ".lambda-slider", 5.0, 0.5, 500.0)
    text = wait_status(p, "Whole gap sheared")
    assert "Λ_critical = 9.96" in text
    after = page.source("profile")
    assert after["u"] != before["u"]
    # Whole gap sheared: the velocity is positive everywhere above the bottom plate.
    assert all(u > 0 for u in after["u"][1:])
    lam = float(p.locator(".lambda-input input").first.input_value())
    assert 3.0 < lam < 8.0
    # Back across Λ_critical: localised again, with a static bed.
    drag_log_slider(p, ".lambda-slider", 60.0, 0.5, 500.0)
    wait_status(p, "Localised flow")
    again = page.source("profile")
    assert sum(1 for u in again["u"] if u == 0) > 10
    ARTIFACTS.mkdir(exist_ok=True)
    p.screenshot(path=str(ARTIFACTS / "explorer.png"), full_page=True)


def test_beta_above_window_shows_message_and_keeps_plot(server, page):
    page.open(server.url + "?configuration=poiseuille")
    p = page.page
    wait_status(p, "plug in the centre")
    before = page.source("profile")
    set_input(p, ".beta-input", 1.3)
    assert "1.134" in wait_text(p, MESSAGE, "No steady state")
    assert page.source("profile")["u"] == before["u"]  # last valid state kept
    # Static channel below the window: the physical answer, u = 0.
    set_input(p, ".beta-input", 0.7)
    wait_status(p, "Static channel")
    assert all(u == 0 for u in page.source("profile")["u"])
    # μ2 <= μs typed in: a message, no crash.
    set_input(p, ".beta-input", 1.0)
    wait_status(p, "plug in the centre")
    set_input(p, ".mu_2-input", 0.2)
    wait_text(p, MESSAGE, "Invalid rheology")


def test_url_restores_state_and_rejects_bad_values(server, page):
    page.open(server.url + "?configuration=poiseuille&Lambda=30&beta=0.95&law=linear&I0=0.3")
    p = page.page
    wait_status(p, "plug in the centre")
    assert float(p.locator(".beta-input input").first.input_value()) == pytest.approx(0.95)
    assert float(p.locator(".lambda-input input").first.input_value()) == pytest.approx(30)
    assert float(p.locator(".I0-input input").first.input_value()) == pytest.approx(0.3)
    assert "linearised law" in status_text(p)
    # Moving a parameter writes it to the URL.
    set_input(p, ".beta-input", 1.01)
    p.wait_for_function("() => window.location.search.includes('beta=1.01')", timeout=10_000)
    query = parse_qs(urlparse(p.url).query)
    assert query["configuration"] == ["poiseuille"] and query["law"] == ["linear"]
    # Bad values: a readable message, the defaults, no crash.
    page.open(server.url + "?alpha=banana&Lambda=-3&mu_s=0.9&mu_2=0.5&configuration=cube")
    text = wait_text(p, ".url-message", "alpha=banana")
    assert "Lambda=-3" in text and "configuration=cube" in text and "rheology" in text
    assert float(p.locator(".alpha-input input").first.input_value()) == pytest.approx(0.158)
    assert float(p.locator(".mu_2-input input").first.input_value()) == pytest.approx(0.6435,
                                                                                       abs=1e-4)
    assert "Localised flow" in status_text(p)
    p.wait_for_function("() => !window.location.search.includes('banana')", timeout=10_000)


def test_csv_download_holds_plotted_numbers(server, page):
    page.open(server.url + "?Lambda=7")
    p = page.page
    wait_status(p, "Whole gap sheared")
    plotted = page.source("profile")
    with p.expect_download() as info:
        p.locator(".csv-download").get_by_text("Download profiles").click()
    text = info.value.path().read_text()
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    assert "# Lambda = 7.0" in text
    rows = list(csv.DictReader(io.StringIO("\n".join(lines))))
    assert len(rows) == len(plotted["y"])
    for key, col in (("y*", "y"), ("u*", "u"), ("Phi", "phi"), ("mu", "mu"), ("I", "I")):
        assert [float(r[key]) for r in rows] == pytest.approx(plotted[col], rel=1e-12, abs=1e-15)


def test_map_click_sets_alpha_epsilon(server, page):
    page.open(server.url)
    p = page.page
    alpha0 = float(p.locator(".alpha-input input").first.input_value())
    canvas = p.locator(".regime_map-view .bk-Canvas").first  # the map (left), by its view
    canvas.scroll_into_view_if_needed()
    box = canvas.bounding_box()
    p.mouse.click(box["x"] + box["width"] * 0.35, box["y"] + box["height"] * 0.5)
    p.wait_for_function(
        f"() => Number(Bokeh.documents[0].get_model_by_name('map_point').data.alpha[0]) "
        f"!== {alpha0}", timeout=10_000)
    alpha = float(p.locator(".alpha-input input").first.input_value())
    assert alpha != pytest.approx(alpha0)
    assert 1e-3 <= alpha <= 1


def test_every_slider_change_reaches_the_plotted_data(server, page):
    """Each of 15 slider moves comes back as new data in the profile's data source.

    The same round trip as benchmarks/browser_latency.py, checked for function
    only: its speed is measured there, beside Panel's own floor.
    """
    page.open(server.url)
    p = page.page
    times = p.evaluate(LATENCY_JS, {"slider": "lambda-slider", "source": "profile", "n": 15,
                                    "values": [0.9, 1.1, 1.3, 0.95, 1.2]})
    assert len(times) == 15 and all(t > 0 for t in times), times
    time.sleep(0.1)


#: Paper-figure frames (inside Panel's shadow roots) whose own Bokeh document has a Figure.
PAPER_FRAMES_JS = """() => {
  const frames = [];
  const walk = (root) => {
    for (const el of root.querySelectorAll("*")) {
      if (el.tagName === "IFRAME" && el.classList.contains("paper-figure")) frames.push(el);
      if (el.shadowRoot) walk(el.shadowRoot);
    }
  };
  walk(document);
  const drawn = frames.filter(f => {
    const B = f.contentWindow && f.contentWindow.Bokeh;
    return B && B.documents.length &&
      [...B.documents[0].all_models].some(m => m.type === "Figure");
  });
  return [frames.length, drawn.length, Math.min(...frames.map(f => f.offsetHeight))];
}"""


def test_paper_figures_tab_shows_every_figure(server, page):
    """The second tab shows the paper's figures (rendered once per server), without errors."""
    page.open(server.url)
    p = page.page
    p.get_by_text("Paper figures", exact=True).first.click()
    p.get_by_text("The paper, figure by figure").first.wait_for(state="visible", timeout=30_000)
    deadline = time.monotonic() + 60
    frames = drawn = 0
    while time.monotonic() < deadline:
        frames, drawn, height = p.evaluate(PAPER_FRAMES_JS)
        if frames >= 10 and drawn == frames and height > 300:
            break
        p.wait_for_timeout(200)
    # Ten figures in paper.figures.FIGURES, each drawn in its frame, sized to its content.
    assert frames >= 10 and drawn == frames and height > 300, (frames, drawn, height)
    ARTIFACTS.mkdir(exist_ok=True)
    p.screenshot(path=str(ARTIFACTS / "explorer-paper-tab.png"))


#: Set a slider's Bokeh model value in the browser and time until the named
#: ColumnDataSource's data changes (the server's answer has been applied).
LATENCY_JS = """async ({slider, source, n, values}) => {
  const doc = Bokeh.documents[0];
  const models = [...doc.all_models];
  const sl = models.find(m => m.css_classes && m.css_classes.includes(slider));
  const src = doc.get_model_by_name(source);
  const out = [];
  for (let i = 0; i < n; i++) {
    const v = values[i % values.length] + 1e-4 * i;
    const t0 = performance.now();
    const done = new Promise(resolve => {
      const cb = () => { src.properties.data.change.disconnect(cb); resolve(); };
      src.properties.data.change.connect(cb);
    });
    sl.value = v;
    await done;
    out.push(performance.now() - t0);
    await new Promise(r => setTimeout(r, 50));
  }
  return out;
}"""
