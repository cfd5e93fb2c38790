"""The served page under crafted URLs and inputs (issue 7), in headless Chromium.

Every test listens for dialogs (an ``alert()`` that ran) and searches the whole
DOM, shadow roots included, for elements only an injection could create; the
session's ``server`` fixture fails if the server logged a traceback or an error.
"""

from __future__ import annotations

from pathlib import Path
from urllib.parse import quote

import pytest
from browser_helpers import (
    MESSAGE,
    injected,
    set_input,
    status_text,
    text_of,
    wait_status,
    wait_text,
)

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"

pytestmark = pytest.mark.browser


#: (query string, text the banner must show literally). The first is the issue's report.
CRAFTED = [
    ("Lambda=" + quote("`<img src=x onerror=alert(7)>"), "<img src=x onerror=alert(7)>"),
    (quote("`<img src=x onerror=alert(8)>`") + "=1", "<img src=x onerror=alert(8)>"),
    ("alpha=" + quote("<b id=pwn>bold</b>"), "<b id=pwn>bold</b>"),
    ("configuration=" + quote("](javascript:alert(9))"), "](javascript:alert(9))"),
    (quote("<svg/onload=alert(10)>") + "=" + quote("{{7*7}} $$x$$"), "<svg/onload=alert(10)>"),
]


@pytest.mark.parametrize(("query", "shown"), CRAFTED)
def test_crafted_url_is_shown_as_text_never_run(server, page, dialogs, query, shown):
    page.open(f"{server.url}?{query}")
    p = page.page
    text = wait_text(p, ".url-message", "ignored")
    assert shown[:40] in text  # the user's text, literally
    p.wait_for_timeout(300)  # let an injected onerror/onload fire if there were one
    assert dialogs == []
    assert injected(p) == []


def test_long_keys_are_cut_and_their_number_capped(server, page, dialogs):
    key = "k" * 10_000
    extra = "&".join(f"x{i}=1" for i in range(30))
    page.open(f"{server.url}?{key}=1&{extra}")
    text = wait_text(page.page, ".url-message", "more unknown URL parameters")
    assert "k" * 40 + "…" in text and "k" * 41 not in text
    assert len(text) < 1200
    ARTIFACTS.mkdir(exist_ok=True)
    page.page.goto(server.url + "?Lambda=" + quote("`<img src=x onerror=alert(7)>")
                   + "&" + quote("<b id=pwn>") + "=" + "v" * 300)
    wait_text(page.page, ".url-message", "ignored")
    page.page.screenshot(path=str(ARTIFACTS / "explorer-crafted-url.png"))
    assert dialogs == [] and injected(page.page) == []
    assert "pwn" in text_of(page.page, ".url-message")


def box_value(p, css: str) -> float:
    return float(p.locator(f"{css} input").first.input_value())


def test_url_values_that_are_not_numbers_are_refused_and_leave_the_url(server, page, dialogs):
    page.open(server.url + "?Lambda=true&zeta=false&epsilon=NaN&alpha=1e999&beta="
              "&mu_s=%7B%22a%22%3A1%7D&I0=%5B1%2C2%5D&configuration=true&Lambda=3")
    p = page.page
    text = wait_text(p, ".url-message", "ignored")
    for shown in ("Lambda", "zeta=false", "epsilon=NaN", "alpha=1e999", "beta=", 'mu_s={"a":1}',
                  "I0=[1,2]", "configuration=true"):
        assert shown in text, shown
    p.wait_for_function("() => window.location.search.includes('zeta=0.2')")
    search = p.evaluate("() => window.location.search").lower()
    assert "nan" not in search and "true" not in search and "inf" not in search
    assert box_value(p, ".lambda-input") == 20 and box_value(p, ".zeta-input") == 0.2


def test_refused_si_input_leaves_controls_plots_status_and_url(server, page, dialogs):
    page.open(server.url + "?units=si")
    p = page.page
    wait_status(p, "SI: flowing layer")
    status, profile = status_text(p), page.source("profile")
    url = p.evaluate("() => window.location.search")
    set_input(p, ".P0-input", 0.001)
    assert "P0 = 0.001 refused" in wait_text(p, MESSAGE, "refused")
    p.wait_for_timeout(300)
    assert box_value(p, ".P0-input") == 1000
    assert status_text(p) == status and page.source("profile") == profile
    assert p.evaluate("() => window.location.search") == url
    # The second case: a URL whose SI inputs give alpha = 1581 > 1000.
    page.open(server.url + "?units=si&U0=1000")
    assert "SI inputs rejected" in wait_text(p, ".url-message", "rejected")
    assert "U0 = 0.1 m/s" in status_text(p) and box_value(p, ".U0-input") == 0.1
    p.wait_for_function("() => window.location.search.includes('U0=0.1&')")


def test_out_of_range_typed_value_says_why_and_shows_the_value_used(server, page):
    page.open(server.url + "?configuration=poiseuille")
    p = page.page
    for css, value, used in ((".mu_s-input", 10, 0.3819), (".phi_max-input", 1.5, 0.6),
                             (".beta-input", 101, 1.0)):
        set_input(p, css, value)
        text = wait_text(p, MESSAGE, f"= {value} refused")
        assert "Kept" in text
        for _ in range(20):
            if box_value(p, css) == pytest.approx(used, abs=1e-4):
                break
            p.wait_for_timeout(100)
        assert box_value(p, css) == pytest.approx(used, abs=1e-4)
        set_input(p, ".lambda-input", 25 + value)  # a valid edit elsewhere clears the message
        p.locator(MESSAGE).first.wait_for(state="hidden")


def test_tiny_typed_values_never_show_an_internal_error(server, page, dialogs):
    """The core refuses 1e-300 (ParameterError) or solves it; the page never says 'Internal'."""
    page.open(server.url)
    p = page.page
    for css in (".lambda-input", ".mu_s-input", ".theta_s-input", ".I0-input",
                ".epsilon-input"):
        set_input(p, css, "1e-300")
        p.wait_for_timeout(500)
        text = status_text(p) + text_of(p, MESSAGE)
        assert "Internal error" not in text and "could not be updated" not in text, css
        assert "Λ_critical" in status_text(p)


def test_browser_back_and_forward_bring_the_page_along(server, page):
    page.open(server.url)
    p = page.page
    for value in (30, 40):
        set_input(p, ".lambda-input", value)
        p.wait_for_function(f"() => window.location.search.includes('Lambda={value}.0')")
    p.go_back()
    wait_status(p, "Λ = 30 ")
    assert box_value(p, ".lambda-input") == 30 and "Lambda=30.0" in p.url
    p.go_forward()
    wait_status(p, "Λ = 40 ")
    assert box_value(p, ".lambda-input") == 40


def map_canvas(p):
    canvas = p.locator(".regime_map-view .bk-Canvas").first  # the map (left of the map pane)
    canvas.scroll_into_view_if_needed()
    return canvas


def test_two_map_clicks_100_ms_apart_both_apply(server, page):
    """Bokeh sends a second click within its double-tap interval as a doubletap, not a tap."""
    page.open(server.url)
    p = page.page
    box = map_canvas(p).bounding_box()
    y = box["y"] + box["height"] * 0.5

    def click_and_wait(frac: float) -> float:
        before = box_value(p, ".alpha-input")
        p.mouse.click(box["x"] + box["width"] * frac, y)
        for _ in range(50):
            if box_value(p, ".alpha-input") != before:
                break
            p.wait_for_timeout(100)
        return box_value(p, ".alpha-input")

    alpha_a = click_and_wait(0.6)  # the alpha of a single click at 0.6 of the width
    click_and_wait(0.3)
    p.mouse.click(box["x"] + box["width"] * 0.15, y)
    p.wait_for_timeout(100)
    p.mouse.click(box["x"] + box["width"] * 0.6, y)  # the second, 100 ms later
    for _ in range(30):
        if box_value(p, ".alpha-input") == alpha_a:
            break
        p.wait_for_timeout(100)
    assert box_value(p, ".alpha-input") == alpha_a


def test_map_does_not_move_when_the_status_rewraps(server, page):
    page.open(server.url)
    p = page.page
    y0 = map_canvas(p).bounding_box()["y"]
    for value in (5, 300, 0.8):  # whole gap, localised, a gap below a grain (one more line)
        set_input(p, ".lambda-input", value)
        p.wait_for_timeout(600)
        assert map_canvas(p).bounding_box()["y"] == pytest.approx(y0, abs=1), value


def test_opening_the_paper_tab_does_not_stall_another_session(serve, chromium):
    """While session B opens the paper tab for the first time on a fresh server (the figures
    render then), session A's slider round trips go on: the rendering runs off the loop.

    Before the fix one opening made another session's round trip ~1.1 s instead of ~0.09 s.
    """
    from test_app_browser import LATENCY_JS

    with serve("paper-stall") as srv:
        a, b = chromium.new_page(), chromium.new_page()
        try:
            for p in (a, b):
                p.goto(srv.url)
                p.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0 && "
                                    "Bokeh.documents[0].get_model_by_name('profile') != null")
            b.get_by_text("Paper figures", exact=True).first.click()
            times = a.evaluate(LATENCY_JS, {"slider": "lambda-slider", "source": "profile",
                                            "n": 12, "values": [0.9, 1.1, 1.3, 0.95, 1.2]})
            b.get_by_text("The paper, figure by figure").first.wait_for(state="visible")
        finally:
            a.close()
            b.close()
    print("round trips during the first rendering [ms]:", [round(t) for t in times])
    assert max(times) < 1500, times  # loose: a loaded 2-core machine; before: 1.1-5.3 s


#: Try to send data to another origin from the page, as injected code would; return the
#: CSP directives the browser reported as violated.
EXFILTRATE_JS = """async () => {
  const violated = [];
  document.addEventListener("securitypolicyviolation", e => violated.push(e.effectiveDirective));
  const img = document.createElement("img");
  img.src = "http://127.0.0.2:9/beacon.png?cookie=1";
  document.body.appendChild(img);
  try { new WebSocket("ws://127.0.0.2:9/"); } catch (e) { violated.push("ws: " + e.name); }
  try { await fetch("http://127.0.0.2:9/"); } catch (e) { /* reported as a violation */ }
  const s = document.createElement("script");
  s.src = "http://127.0.0.2:9/evil.js";
  document.head.appendChild(s);
  await new Promise(r => setTimeout(r, 500));
  img.remove();
  return violated;
}"""


def test_content_security_policy_keeps_injected_code_from_reaching_other_origins(server, page):
    page.open(server.url)
    violated = page.page.evaluate(EXFILTRATE_JS)
    page.errors.clear()  # the browser logs each blocked request as a console error
    for directive in ("img-src", "connect-src", "script-src-elem"):
        assert any(v.startswith(directive) or v.startswith("ws:") and directive == "connect-src"
                   for v in violated), (directive, violated)
