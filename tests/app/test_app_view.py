"""Headless tests of the page object: widgets bound to the state, sources updated in place."""

from __future__ import annotations

import html
import math

import numpy as np
import panel as pn
import pytest
from bokeh.document import Document

import muI_core as core
from app.cli import EXPLORER, command
from app.explorer import Explorer, create_app, sync_with_url
from app.widgets import ParameterSlider


@pytest.fixture
def explorer():
    e = Explorer()
    e.__panel__().get_root(Document())  # attach the Bokeh models, as a served page does
    return e


def test_explorer_is_a_viewer_with_a_layout(explorer):
    assert isinstance(explorer, pn.viewable.Viewer)
    layout = explorer.__panel__()  # wraps to a stack on a narrow screen (app.page_layout)
    assert isinstance(layout, pn.FlexBox) and layout.flex_wrap == "wrap"
    assert layout.objects == [explorer.sidebar, explorer.main]


def test_every_control_exists(explorer):
    assert set(explorer.sliders) == {"Lambda", "alpha", "epsilon", "beta", "theta"}
    assert set(explorer.rheology_inputs) == {"mu_s", "mu_2", "theta_s", "theta_2", "I0",
                                             "phi_max", "zeta"}
    assert set(explorer.si_inputs) == {"U0", "P0", "H", "d", "rho_s", "phi", "g", "K", "h"}
    assert explorer.configuration.options == {"plane shear": "plane_shear",
                                              "Poiseuille": "poiseuille",
                                              "inclined plane": "inclined_plane"}
    assert isinstance(explorer.download, pn.widgets.FileDownload)
    assert isinstance(explorer.reset_button, pn.widgets.Button)
    assert explorer.equations.collapsed


def test_log_sliders_cover_decades_and_edit_the_state(explorer):
    lam = explorer.sliders["Lambda"]
    assert (lam.slider.start, lam.slider.end) == pytest.approx((math.log10(0.5), math.log10(500)))
    lam.slider.value = 1.0
    assert explorer.state.numbers.Lambda == pytest.approx(10.0)
    assert lam.input.value == pytest.approx(10.0)
    explorer.sliders["alpha"].input.value = 0.05
    assert explorer.state.numbers.alpha == 0.05
    assert explorer.sliders["alpha"].slider.value == pytest.approx(math.log10(0.05))
    explorer.state.numbers.epsilon = 1e-3  # e.g. from the URL
    assert explorer.sliders["epsilon"].slider.value == pytest.approx(-3)


def test_bad_typed_value_is_reported_not_raised(explorer):
    explorer.sliders["Lambda"].input.value = 0.0
    assert explorer.state.numbers.Lambda == 20.0
    assert "Lambda" in explorer.message.object and explorer.message.visible
    explorer.sliders["Lambda"].input.value = 25.0
    assert not explorer.message.visible


def test_slider_moves_update_sources_in_place_never_rebuild(explorer):
    source, figures = explorer.profiles.source, list(explorer.profiles.figures)
    renderers = [list(f.renderers) for f in figures]
    u_before = np.array(source.data["u"])
    for value in (1.5, 1.0, 0.7):
        explorer.sliders["Lambda"].slider.value = value
    assert explorer.profiles.source is source
    assert explorer.profiles.figures == figures
    assert [list(f.renderers) for f in figures] == renderers
    assert [p.object for p in explorer.profile_pane] == explorer.profiles.figures
    assert not np.array_equal(source.data["u"], u_before)


def test_regime_marks_follow_the_regime(explorer):
    n = explorer.state.numbers
    lc = core.lambda_critical(n.alpha, n.epsilon)
    n.Lambda = 2 * lc
    bed = explorer.profiles.regions["static"]
    assert bed.data["y0"] == [0.0] and bed.data["y1"][0] == pytest.approx(0.5, rel=1e-6)
    assert "Localised flow" in explorer.status.object
    n.Lambda = 0.5 * lc
    assert bed.data["y0"] == [] and "Whole gap sheared" in explorer.status.object
    # The isoline Λ_critical = Λ on the map and the current point.
    regime_map = explorer.views["regime_map"]
    assert regime_map.point_source.data["alpha"] == [n.alpha]
    assert len(regime_map.boundary_source.data["xs"]) >= 1
    assert len(regime_map.iso_source.data["xs"]) >= 5


def test_poiseuille_view_and_beta_window(explorer):
    explorer.state.configuration = "poiseuille"
    panes, sliders = explorer.view_panes, explorer.sliders
    assert panes["beta_view"].visible and not panes["regime_map"].visible
    assert sliders["beta"].visible and not sliders["alpha"].visible
    assert not sliders["epsilon"].visible and sliders["Lambda"].visible
    lo, hi = core.poiseuille_beta_range(core.GLASS_BEADS)
    beta_view = explorer.views["beta_view"]
    assert beta_view.windows[0].left == pytest.approx(lo)
    assert beta_view.windows[0].right == pytest.approx(hi)
    slider = explorer.sliders["beta"].slider
    assert f"{lo:.4g}" in slider.label and f"{hi:.4g}" in slider.label
    assert slider.stylesheets and "linear-gradient" in slider.stylesheets[0]
    plug = explorer.profiles.regions["plug"].data
    assert plug["y0"] == [pytest.approx(0.5 - core.GLASS_BEADS.mu_s)]
    assert plug["y1"] == [pytest.approx(0.5 + core.GLASS_BEADS.mu_s)]
    assert np.all(np.isfinite(explorer.profiles.source.data["u_linear"]))
    data = beta_view.source.data
    assert np.nanmax(data["u_full"]) > np.nanmax(data["u_linear"][data["beta"] < hi])


def test_beta_above_window_keeps_last_plot_and_shows_message(explorer):
    explorer.state.configuration = "poiseuille"
    u = np.array(explorer.profiles.source.data["u"])
    explorer.sliders["beta"].input.value = 1.3
    assert explorer.message.visible and "No steady state" in explorer.message.object
    np.testing.assert_array_equal(explorer.profiles.source.data["u"], u)
    explorer.sliders["beta"].input.value = 1.0
    assert not explorer.message.visible


def test_map_tap_sets_alpha_epsilon(explorer):
    class Tap:
        x, y = 0.03, 0.002

    explorer.views["regime_map"].on_tap(Tap())
    assert (explorer.state.numbers.alpha, explorer.state.numbers.epsilon) == (0.03, 0.002)
    Tap.x = None
    explorer.views["regime_map"].on_tap(Tap())  # ignored, no exception


def test_csv_download_is_the_plotted_profile(explorer):
    text = explorer._csv().getvalue()
    body = [line for line in text.splitlines() if not line.startswith("#")]
    assert body[0].split(",")[:5] == ["y*", "u*", "Phi", "mu", "I"]
    first = [float(v) for v in body[1].split(",")]
    assert first[0] == explorer.profiles.source.data["y"][0]
    assert len(body) - 1 == len(explorer.profiles.source.data["y"])


def test_reset_button(explorer):
    explorer.state.numbers.alpha = 0.5
    explorer.reset_button.clicks += 1
    assert explorer.state.numbers.alpha == 0.158


def test_invalid_rheology_message_in_page(explorer):
    explorer.rheology_inputs["mu_2"].input.value = 0.2
    assert "Invalid rheology" in explorer.message.object
    explorer.rheology_inputs["mu_2"].input.value = 0.6
    assert not explorer.message.visible


@pytest.mark.parametrize("payload", ["`<img src=x onerror=alert(7)>`", "<b id=pwn>x</b>",
                                     "](javascript:alert(1))", "&lt;b&gt;", "$$x$$ {{7*7}}"])
def test_user_text_in_messages_reaches_the_page_escaped(explorer, payload):
    explorer.url_messages = explorer.state.apply_query({payload: 1, "alpha": payload})
    text = explorer.url_alert.object
    assert isinstance(explorer.url_alert, pn.pane.HTML) and explorer.url_alert.disable_math
    assert "<img" not in text and "<b " not in text and "&lt;b&gt;" not in text
    stripped = text.replace("<p>", "").replace("</p>", "")
    assert "<" not in stripped and ">" not in stripped
    assert payload[:40] in html.unescape(stripped)


def test_url_sync_is_a_no_op_without_a_server():
    assert pn.state.location is None or not pn.state.location.search
    explorer = Explorer()
    before = explorer.state.query()
    assert sync_with_url(explorer) == []
    assert explorer.state.query() == before and explorer.url_messages == []
    assert isinstance(create_app(), Explorer)


def test_parameter_slider_linear_mode():
    from app.state import FlowNumbers

    n = FlowNumbers()
    s = ParameterSlider(n, "beta", "β")
    s.slider.value = 1.1
    assert n.beta == pytest.approx(1.1)
    n.beta = 5.0  # beyond the slider's range: the box shows it, the slider pins
    assert s.input.value == 5.0 and s.slider.value == s.slider.end


def test_cli_runs_panel_serve_on_the_explorer():
    cmd = command(["--port", "5999", "--show"])
    assert cmd[1:4] == ["-m", "panel", "serve"]
    assert cmd[4] == str(EXPLORER) and EXPLORER.name == "explorer.py" and EXPLORER.exists()
    assert cmd[-3:] == ["--port", "5999", "--show"]


# --------------------------------------------------------------- issue 7: hardening
def _shown(explorer):
    """What the page shows: every box, the status, the plotted velocity, the SI line."""
    boxes = {k: w.input.value for k, w in {**explorer.sliders, **explorer.rheology_inputs,
                                           **explorer.si_inputs}.items()}
    return (boxes, explorer.status.object, list(explorer.profiles.source.data["u"]),
            explorer.si_numbers.object, explorer.units.value, explorer.configuration.value)


def test_refused_si_input_leaves_every_control_plot_and_status_as_before(explorer):
    explorer.units.value = "si"
    before, params = _shown(explorer), explorer.state.parameters()
    explorer.si_inputs["P0"].input.value = 0.001  # epsilon = 7357 > 1000
    assert _shown(explorer) == before and explorer.state.parameters() == params
    assert explorer.message.visible and "P0 = 0.001 refused" in explorer.message.object
    explorer.si_inputs["H"].input.value = 0.02  # a valid edit of another field
    assert not explorer.message.visible and explorer.state.numbers.Lambda == pytest.approx(40)


@pytest.mark.parametrize(("key", "value"), [("mu_s", 10.0), ("phi_max", 1.5), ("beta", 101.0),
                                            ("d", 2.0), ("theta_s", 89.99), ("Lambda", -1.0)])
def test_out_of_range_typed_value_is_refused_with_the_reason_and_the_box_reset(explorer, key,
                                                                              value):
    widgets = {**explorer.sliders, **explorer.rheology_inputs, **explorer.si_inputs}
    box = widgets[key].input
    assert box.start is None and box.end is None  # the browser must not clamp silently
    used = box.value
    box.value = value
    assert box.value == used
    text = html.unescape(explorer.message.object)
    assert f"{key} = {value:g} refused" in text and f"Kept {key} = " in text


def test_reset_clears_the_message_of_a_refused_field(explorer):
    explorer.rheology_inputs["mu_s"].input.value = 10.0
    assert explorer.message.visible
    explorer.reset_button.clicks += 1
    assert not explorer.message.visible


def test_refused_switch_puts_the_buttons_back(explorer):
    explorer.state.si.U0 = 1000.0  # dimensionless mode: kept, not converted
    explorer.units.value = "si"  # alpha = 1581 > 1000
    assert explorer.units.value == "dimensionless" and explorer.state.units == "dimensionless"
    assert "units = si refused" in html.unescape(explorer.message.object)


@pytest.mark.parametrize("name", ["Lambda", "mu_s", "theta_s", "I0", "epsilon", "alpha"])
def test_tiny_typed_values_never_give_an_internal_error(explorer, name):
    widgets = {**explorer.sliders, **explorer.rheology_inputs}
    widgets[name].input.value = 1e-300
    text = explorer.message.object + explorer.status.object
    assert "Internal error" not in text and "could not be updated" not in text
    sol = explorer.state.solve()
    assert sol.valid


def test_two_quick_map_clicks_both_apply(explorer):
    class Tap:
        def __init__(self, x, y):
            self.x, self.y = x, y

    regime_map = explorer.views["regime_map"]
    regime_map.on_tap(Tap(0.03, 0.002))
    regime_map.on_tap(Tap(0.05, 0.004))  # Bokeh sends the second as a doubletap
    assert (explorer.state.numbers.alpha, explorer.state.numbers.epsilon) == (0.05, 0.004)
    events = {cb for fig in (regime_map.fig_map, regime_map.fig_err)
              for cb in fig._event_callbacks}
    assert {"tap", "doubletap"} <= events


# --------------------------------------------------------------- issue 8: third configuration
def _tan(deg):
    return math.tan(math.radians(deg))


def test_inclined_plane_controls_views_and_theta_window(explorer):
    explorer.configuration.value = "inclined_plane"
    s, sliders, panes = explorer.state, explorer.sliders, explorer.view_panes
    assert s.configuration == "inclined_plane"
    assert sliders["theta"].visible and sliders["Lambda"].visible
    assert not (sliders["alpha"].visible or sliders["beta"].visible)
    assert panes["flow_rule"].visible
    assert not (panes["regime_map"].visible or panes["beta_view"].visible)
    theta = sliders["theta"].slider
    lo, hi = theta.start, theta.end
    assert lo < core.GLASS_BEADS.theta_s < core.GLASS_BEADS.theta_2 < hi  # both sides reachable
    assert "20.9" in theta.label and "32.76" in theta.label
    assert theta.stylesheets and "linear-gradient" in theta.stylesheets[0]
    assert "h/d" in sliders["Lambda"].label and explorer.download.filename.endswith(
        "inclined_plane_profiles.csv")
    note = panes["flow_rule"].objects[1].object
    assert "no h_stop" in note and "however thin" in note
    explorer.units.value = "si"
    assert not sliders["theta"].disabled and sliders["Lambda"].disabled  # θ is its own SI input
    assert explorer.si_inputs["h"].input.visible and not explorer.si_inputs["K"].input.visible


def test_moving_theta_through_the_window(explorer):
    explorer.configuration.value = "inclined_plane"
    box = explorer.sliders["theta"].input
    regions = explorer.profiles.regions
    box.value = 18.0
    assert "At rest" in explorer.status.object and explorer.message.visible
    assert regions["static"].data["y0"] == [0.0] and regions["static"].data["y1"] == [1.0]
    assert np.all(np.asarray(explorer.profiles.source.data["u"]) == 0)
    box.value = 21.0  # I = 0.002: below the well-posed window, the whole layer is a red band
    assert regions["ill_posed"].data == {"y0": [0.0], "y1": [1.0]}
    assert regions["static"].data["y0"] == [] and "ill-posed" in explorer.status.object
    box.value = 25.0
    assert regions["ill_posed"].data["y0"] == [] and not explorer.message.visible
    u = np.array(explorer.profiles.source.data["u"])
    box.value = 35.0
    assert explorer.state.numbers.theta == 35.0
    assert "No steady state" in explorer.message.object and "accelerates" in explorer.message.object
    np.testing.assert_array_equal(explorer.profiles.source.data["u"], u)  # last steady state
    box.value = 30.0
    assert not explorer.message.visible


def test_flow_rule_view_against_the_two_rules_written_out(explorer):
    explorer.configuration.value = "inclined_plane"
    explorer.sliders["theta"].input.value = 24.0
    explorer.sliders["Lambda"].input.value = 30.0
    view = explorer.views["flow_rule"]
    r = core.GLASS_BEADS
    # Local mu(I), Bagnold: Fr = (2/5) I(tan theta) Lambda sqrt(Phi), with I from Eq. 3.
    I = r.I0 * (_tan(24) - r.mu_s) / (r.mu_2 - _tan(24))
    Lam = np.asarray(view.bagnold.data["Lambda"])
    np.testing.assert_allclose(view.bagnold.data["Fr"], 0.4 * I * Lam * math.sqrt(r.phi_max),
                               rtol=1e-12)
    # Pouliquen (1999) with Jop et al.'s glass-bead values (issue 8): beta = 0.136,
    # theta_1 = 20.9, theta_2 = 32.76 deg, L = 0.825 mm, d = 0.53 mm.
    h_stop = 0.825e-3 * (_tan(32.76) - _tan(24)) / (_tan(24) - _tan(20.9))
    h = Lam * 0.53e-3
    expected = np.where(h > h_stop, 0.136 * h / h_stop, 0.0)
    np.testing.assert_allclose(view.pouliquen.data["Fr"], expected, rtol=1e-12)
    assert view.h_stop_span.location == pytest.approx(h_stop / 0.53e-3, rel=1e-12)
    assert view.point.data["Lambda"] == [30.0] and view.point.data["theta"] == [24.0]
    assert view.point.data["Fr"][0] == pytest.approx(0.4 * I * 30 * math.sqrt(r.phi_max))


def test_a_slider_move_rewrites_only_what_changed(explorer):
    regime_map, beta_view = explorer.views["regime_map"], explorer.views["beta_view"]
    flow_rule = explorer.views["flow_rule"]
    image, error = regime_map.image_source.data["image"][0], regime_map.error_source.data
    hidden = (beta_view.source.data, flow_rule.bagnold.data)
    ill_posed = explorer.profiles.regions["ill_posed"]
    explorer.sliders["Lambda"].input.value = 30.0
    explorer.sliders["Lambda"].input.value = 35.0
    assert regime_map.image_source.data["image"][0] is image  # the map waits for the rheology
    assert regime_map.error_source.data is error
    assert (beta_view.source.data, flow_rule.bagnold.data) == hidden  # hidden views: untouched
    assert beta_view.source.data is hidden[0] and flow_rule.bagnold.data is hidden[1]
    explorer.configuration.value = "inclined_plane"
    data = ill_posed.data
    explorer.sliders["Lambda"].input.value = 40.0  # the layer's I does not depend on its depth
    assert ill_posed.data is data
    bagnold = flow_rule.bagnold.data
    explorer.sliders["Lambda"].input.value = 45.0  # only the current point moves
    assert flow_rule.bagnold.data is bagnold and flow_rule.point.data["Lambda"] == [45.0]


def test_every_mark_of_every_configuration_has_a_style():
    from app.plots import MARK_STYLES

    for entry in core.CONFIGURATIONS.values():
        assert set(entry.marks) <= set(MARK_STYLES), entry.key
        assert set(entry.run().regions()) <= set(MARK_STYLES), entry.key
