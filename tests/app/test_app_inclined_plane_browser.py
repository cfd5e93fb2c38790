"""The third configuration, the inclined plane, in the served page (headless Chromium).

Select it, move θ through its flow window (static, flowing, ill-posed, no steady state),
check the flow-rule view, the URL both ways and the CSV file; and a screenshot of each
configuration at 1440x900 in ``artifacts/``.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import pytest
from browser_helpers import MESSAGE, set_input, status_text, text_of, wait_status, wait_text

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"

pytestmark = pytest.mark.browser

#: Set the Bokeh model of a slider (found by CSS class) to a value, as a drag ends there:
#: its value, then (the handle let go) its value_throttled, which writes the URL.
SET_SLIDER_JS = """({slider, value}) => {
  const sl = [...Bokeh.documents[0].all_models].find(
    m => m.css_classes && m.css_classes.includes(slider));
  sl.value = value;
  sl.value_throttled = value;
}"""


def box_value(p, css: str) -> float:
    return float(p.locator(f"{css} input").first.input_value())


def test_inclined_plane_through_its_window(server, page):
    page.open(server.url)
    p = page.page
    p.get_by_role("button", name="inclined plane", exact=True).click()
    text = wait_status(p, r"Flowing layer \(Bagnold")
    assert "Bagnold" in text and "20.9" in text and "32.76" in text
    assert p.locator(".theta-slider").is_visible() and not p.locator(".alpha-slider").is_visible()
    assert "32.76" in text_of(p, ".theta-slider")
    assert "no h_stop" in text_of(p, ".flow_rule-view")
    p.wait_for_function("() => window.location.search.includes('configuration=inclined_plane')")
    # Below theta_s: at rest, u = 0, the whole layer shaded as static.
    set_input(p, ".theta-input", 18)
    wait_status(p, "At rest")
    assert "at rest" in wait_text(p, MESSAGE, "at rest")
    assert all(u == 0 for u in page.source("profile")["u"])
    assert page.source("region_static") == {"y0": [0], "y1": [1]}
    # Just above theta_s: flowing, I = 0.002, ill-posed across the layer (red band).
    set_input(p, ".theta-input", 21)
    wait_status(p, "100% of the flowing layer is ill-posed")
    assert page.source("region_ill_posed") == {"y0": [0], "y1": [1]}
    assert page.source("region_static") == {"y0": [], "y1": []}
    # A slider drag into the middle of the window: well-posed.
    p.evaluate(SET_SLIDER_JS, {"slider": "theta-slider", "value": 26.0})
    text = wait_status(p, r"Flowing layer.*I = 0\.1")
    assert "ill-posed" not in text and page.source("region_ill_posed")["y0"] == []
    p.wait_for_function("() => window.location.search.includes('theta=26')")
    theta = box_value(p, ".theta-input")
    assert 25.9 < theta < 26.1
    profile = page.source("profile")
    point = page.source("flow_rule_point")
    assert point["theta"] == [pytest.approx(theta)] and point["Lambda"] == [20]
    # Fr of the Bagnold profile: (2/5) I Lambda sqrt(Phi) with I = I0 (t - mu_s)/(mu_2 - t).
    t = math.tan(math.radians(theta))
    I = 0.279 * (t - math.tan(math.radians(20.9))) / (math.tan(math.radians(32.76)) - t)
    assert point["Fr"][0] == pytest.approx(0.4 * I * 20 * math.sqrt(0.6), rel=1e-3)
    assert len(page.source("flow_rule_pouliquen")["Fr"]) > 100
    # Above theta_2: no steady state, the message says the layer accelerates, plots kept.
    set_input(p, ".theta-input", 35)
    text = wait_text(p, MESSAGE, "No steady state")
    assert "accelerates" in text and "32.76" in text
    p.wait_for_timeout(300)
    assert page.source("profile")["u"] == profile["u"]
    p.wait_for_function("() => window.location.search.includes('theta=35')")


def test_inclined_plane_url_round_trip_and_csv(server, page):
    page.open(server.url + "?configuration=inclined_plane&theta=27.5&Lambda=30&units=si&h=0.015")
    p = page.page
    text = wait_status(p, "SI: surface velocity")
    assert box_value(p, ".theta-input") == 27.5 and box_value(p, ".h-input") == 0.015
    assert box_value(p, ".lambda-input") == 30  # Lambda = h/d = 0.015 / 0.0005
    assert "Flowing layer" in text
    plotted = page.source("profile")
    with p.expect_download() as info:
        p.locator(".csv-download").get_by_text("Download profiles").click()
    assert info.value.suggested_filename == "muI_inclined_plane_profiles.csv"
    body = info.value.path().read_text()
    assert "# configuration = inclined_plane" in body and "# theta = 27.5" in body
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in body.splitlines() if not line.startswith("#")))))
    assert len(rows) == len(plotted["y"])
    # SI mode plots the SI profiles (y in mm; u in m/s here, the surface moving at ~0.3 m/s).
    assert [float(r["u [m/s]"]) for r in rows] == pytest.approx(plotted["u"], rel=1e-12,
                                                                abs=1e-15)
    assert [1e3 * float(r["y [m]"]) for r in rows] == pytest.approx(plotted["y"], rel=1e-12)
    assert {"ill_posed", "static", "u [m/s]"} <= set(rows[0])
    # Back to the page this URL described.
    set_input(p, ".theta-input", 29)
    p.wait_for_function("() => window.location.search.includes('theta=29')")
    p.go_back()
    p.wait_for_function("() => window.location.search.includes('theta=27.5')")
    for _ in range(50):
        if box_value(p, ".theta-input") == 27.5:
            break
        p.wait_for_timeout(100)
    assert box_value(p, ".theta-input") == 27.5


@pytest.mark.parametrize("query", ["", "?configuration=poiseuille",
                                   "?configuration=inclined_plane&theta=21.5"])
def test_screenshot_of_each_configuration_at_1440x900(server, chromium, query):
    p = chromium.new_page()
    p.set_viewport_size({"width": 1440, "height": 900})
    try:
        p.goto(server.url + query)
        p.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0 && "
                            "Bokeh.documents[0].get_model_by_name('profile') != null && "
                            "Bokeh.documents[0].get_model_by_name('profile').data.y.length > 0")
        p.wait_for_timeout(1500)
        assert status_text(p)
        name = query.split("configuration=")[-1].split("&")[0] if query else "plane_shear"
        ARTIFACTS.mkdir(exist_ok=True)
        p.screenshot(path=str(ARTIFACTS / f"explorer-{name}-1440x900.png"), full_page=True)
    finally:
        p.set_viewport_size({"width": 1600, "height": 1300})
        p.close()
