"""The start-up / stop panel in the served page (headless Chromium).

Click Start-up: the frames play over the steady profile and the status gives muI_core's
time_to_steady; the player scrubs; moving a slider removes the line. And while one session
computes a sweep (16 start-ups), another session's slider round trip is painted first: the
server loop is not blocked by the computation.
"""

from __future__ import annotations

import numpy as np
import pytest
from browser_helpers import set_input, text_of, wait_status, wait_text

import muI_core as core

pytestmark = pytest.mark.browser

STATUS = ".transient-status"

#: The Panel Player's Bokeh model (found by CSS class): pause it, then go to frame ``value``.
SCRUB_JS = """(value) => {
  const player = [...Bokeh.documents[0].all_models].find(
    m => m.css_classes && m.css_classes.includes("transient-player"));
  player.direction = 0;
  player.value = value;
}"""

PLAYER_VALUE_JS = """() => [...Bokeh.documents[0].all_models].find(
    m => m.css_classes && m.css_classes.includes("transient-player")).value"""

LINE_VISIBLE_JS = """() => Bokeh.documents[0].get_model_by_name("transient_line").visible"""


def _frame_is(page, u, timeout=10_000):
    page.page.wait_for_function(
        """([u]) => {
          const d = Bokeh.documents[0].get_model_by_name("transient").data;
          return d.u != null && d.u.length === u.length
            && u.every((x, i) => Math.abs(d.u[i] - x) <= 1e-9 + 1e-9 * Math.abs(x));
        }""", arg=[list(map(float, u))], timeout=timeout)


def test_start_up_plays_scrubs_and_goes_away_with_a_slider(server, page):
    reference = core.start_up_plane_shear(20.0, 0.158, 0.00736)  # the page's defaults
    page.open(server.url)
    p = page.page
    p.locator(".transient-start_up button").click()
    text = wait_text(p, STATUS, "time to steady state")
    assert f"time to steady state {reference.time_to_steady:.3g}" in text
    assert "rho U0 H / P0" in text
    # It plays by itself (the player's timer in the browser), drawing the frames.
    p.wait_for_function(f"() => ({PLAYER_VALUE_JS})() > 5", timeout=10_000)
    assert p.evaluate(LINE_VISIBLE_JS)
    # Scrub: frame 50 is the core's u(y, t_50), and the status says its time.
    p.evaluate(SCRUB_JS, 50)
    _frame_is(page, reference.u[50])
    wait_text(p, STATUS, f"t = {reference.t[50]:.3g} of {reference.t[-1]:.3g}")
    np.testing.assert_allclose(page.source("transient")["y"], reference.y, rtol=1e-12)
    # The sweep followed the start-up: the core's time_to_steady at the sweep's own Lambdas.
    p.wait_for_function("() => Bokeh.documents[0].get_model_by_name('transient_sweep_Lambda')"
                        ".data.x.length > 10", timeout=20_000)
    sweep = page.source("transient_sweep_Lambda")
    k = len(sweep["x"]) // 2
    assert sweep["t"][k] == pytest.approx(core.start_up_plane_shear(
        sweep["x"][k], 0.158, 0.00736, n=101).time_to_steady, rel=1e-9)
    # A slider moves: the line of the old parameters goes, at once.
    set_input(p, ".lambda-input", 30)
    wait_status(p, "Λ = 30")
    p.wait_for_function(f"() => !({LINE_VISIBLE_JS})()", timeout=10_000)
    assert page.source("transient")["u"] == []
    assert text_of(p, STATUS).strip() == ""


def test_another_session_is_served_while_a_sweep_computes(server, chromium):
    from conftest import BrowserPage

    a, b = BrowserPage(chromium.new_page()), BrowserPage(chromium.new_page())
    try:
        # A cold cache: inputs no other test uses.
        a.open(server.url + "?configuration=poiseuille&Lambda=27&beta=1.0")
        b.open(server.url)
        a.page.locator(".transient-sweep-button button").click()
        wait_text(a.page, ".transient-sweep", "Computing the sweep")
        set_input(b.page, ".lambda-input", 7)
        wait_status(b.page, "Λ = 7")
        # B's change was painted while A's 16 start-ups were still running.
        assert a.source("transient_sweep_beta")["x"] == []
        wait_text(a.page, ".transient-sweep", "16 start-ups|1[2-5] start-ups", timeout=30_000)
        # (the data may arrive after the note: Panel sends a pane's change at once, Bokeh a
        # source's change when the callback ends)
        a.page.wait_for_function("() => Bokeh.documents[0].get_model_by_name("
                                 "'transient_sweep_beta').data.x.length >= 12", timeout=10_000)
    finally:
        for bp in (a, b):
            bp.page.close()
    assert not a.errors and not b.errors, a.errors + b.errors
