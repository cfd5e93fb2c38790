"""The nonlocal (NGF) model in the served page (headless Chromium).

Switch to the nonlocal model: the nonlocal line over the local one, the log view, the
creep length in the status; the URL both ways (``?model=nonlocal&A=...``); a refused A
leaves controls, plots, status and URL as they were. Screenshots in ``artifacts/``.

Reference values: the creep length and the profile of the nonlocal result are those of
``muI_core.nonlocal_plane_shear`` (itself checked against an independent finite-difference
reference in tests/test_nonlocal_fluidity.py); here the page must show the same numbers.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from browser_helpers import MESSAGE, set_input, status_text, text_of, wait_status, wait_text

import muI_core as core

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"

pytestmark = pytest.mark.browser


def test_switch_to_nonlocal_shows_creep(server, page):
    page.open(server.url)
    p = page.page
    assert not p.locator(".nonlocal-view").is_visible()
    assert not p.locator(".ngf-a-slider").is_visible()
    p.locator(".model-input").get_by_role("button", name="nonlocal (NGF)").click()
    text = wait_status(p, r"creep length ℓ = [\d.]+ d")
    expected = core.nonlocal_plane_shear(20.0, 0.158, 0.00736, n=401)
    assert f"ℓ = {expected.creep_length:.3g} d" in text
    assert p.locator(".nonlocal-view").is_visible() and p.locator(".ngf-a-slider").is_visible()
    p.wait_for_function("() => window.location.search.includes('model=nonlocal')")
    nonlocal_line = page.source("profile_nonlocal")
    assert nonlocal_line["u"] == pytest.approx(expected.u.tolist(), rel=1e-12, abs=1e-300)
    # The log view: u clipped at 1e-12 (the local static bed sits on it), the NGF bed above.
    log_local, log_nonlocal = page.source("log_local"), page.source("log_nonlocal")
    assert min(log_local["u"]) == 1e-12 and min(log_nonlocal["u"][1:]) > 1e-6  # u*(0) = 0
    label = p.evaluate("() => Bokeh.documents[0].get_model_by_name('creep_label').text")
    assert label == f"creep length ℓ = {expected.creep_length:.3g} d"
    assert page.source("region_creep")["y0"] == [0] and page.source("region_static")["y0"] == []
    p.screenshot(path=str(ARTIFACTS / "explorer-nonlocal-plane_shear.png"), full_page=True)
    # A -> small: the local (linearised-law) profile comes back, the creep length shrinks.
    set_input(p, ".ngf-a-input", 0.05)
    text = wait_status(p, r"A = 0\.05\)")
    p.wait_for_function("() => window.location.search.includes('A=0.05')")
    small = core.nonlocal_plane_shear(20.0, 0.158, 0.00736, A=0.05, n=401)
    assert f"ℓ = {small.creep_length:.3g} d" in text and small.creep_length < 1.0


def test_nonlocal_url_round_trip_and_refusal(server, page):
    page.open(server.url + "?configuration=poiseuille&model=nonlocal&A=0.3&form=hk2013")
    p = page.page
    text = wait_status(p, r"Nonlocal \(NGF, hk2013, A = 0\.3\)")
    assert "u*_max" in text and float(p.locator(".ngf-a-input input").input_value()) == 0.3
    assert "hk2013" in text_of(p, ".form-input")
    # A refused value: A = -1 is outside A > 0; everything stays as it was.
    before = {"status": status_text(p), "url": p.evaluate("() => window.location.search"),
              "line": page.source("profile_nonlocal")}
    set_input(p, ".ngf-a-input", -1)
    refusal = wait_text(p, MESSAGE, "refused")
    assert "A = -1 refused" in refusal and "Kept A = 0.3" in refusal
    p.wait_for_timeout(300)
    assert float(p.locator(".ngf-a-input input").input_value()) == 0.3
    assert status_text(p) == before["status"]
    assert p.evaluate("() => window.location.search") == before["url"]
    assert page.source("profile_nonlocal") == before["line"]
    # kh2015 on the incline: a layer thinner than h_stop stops; the flow-rule view has NGF.
    page.open(server.url + "?configuration=inclined_plane&model=nonlocal&theta=25&Lambda=2")
    text = wait_status(p, r"at rest: h_stop\(θ\) = 2\.59 d")
    assert "although local μ(I) lets it flow" in text
    assert len(page.source("flow_rule_ngf_h_stop")["h_stop"]) > 100
    p.screenshot(path=str(ARTIFACTS / "explorer-nonlocal-inclined_plane.png"), full_page=True)
