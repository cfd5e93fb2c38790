"""The nonlocal (NGF) model in the app without a browser: state, URL, solution, views, CSV.

The nonlocal numbers the page shows must be those of muI_core's nonlocal solvers (checked
against independent references in tests/test_nonlocal_fluidity.py); the closed forms here
(h_stop of Kamrin & Henann 2015, the local threshold √(2μs)) are written out from the
equations, not imported.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math

import numpy as np
import pytest
from bokeh.document import Document

import muI_core as core
from app import markup
from app.explorer import Explorer
from app.state import ExplorerState
from app.views import VIEWS

NONLOCAL = {"model": "nonlocal"}


def _state(query) -> ExplorerState:
    state = ExplorerState()
    assert state.apply_query(query) == []
    return state


@pytest.fixture
def explorer():
    e = Explorer()
    e.__panel__().get_root(Document())
    return e


# ----------------------------------------------------------------------------- state, URL
def test_model_A_and_form_round_trip_through_the_url():
    state = _state({"configuration": "poiseuille", "model": "nonlocal", "A": "0.2",
                    "form": "hk2013"})
    assert (state.model, state.numbers.A, state.form) == ("nonlocal", 0.2, "hk2013")
    query = state.query()
    assert (query["model"], query["A"], query["form"]) == ("nonlocal", "0.2", "hk2013")
    again = _state(query)
    assert again.query() == query


def test_A_has_the_registry_bounds_and_scale():
    q = core.CONFIGURATIONS["plane_shear"].nonlocal_numbers[0]
    p = ExplorerState().numbers.param.A
    assert q.name == "A" and q.scale == "log"
    assert (p.bounds, p.inclusive_bounds, p.softbounds, p.default) == (
        q.bounds, q.inclusive_bounds, q.softbounds, q.default)


@pytest.mark.parametrize(("name", "raw", "expected"), [
    ("A", "0", "a number > 0"), ("A", "-1", "a number > 0"), ("A", "NaN", "a number > 0"),
    ("A", "inf", "a number > 0"), ("A", "true", "a number > 0"),
    ("model", "NGF", 'one of "local", "nonlocal"'),
    ("form", "kh2016", 'one of "kh2015", "hk2013"'),
    ("model", "<img src=x onerror=alert(1)>", 'one of "local", "nonlocal"'),
])
def test_bad_url_values_are_refused_with_a_message_and_escaped(name, raw, expected):
    state = ExplorerState()
    before = state.query()
    messages = state.apply_query({name: raw, "Lambda": "30"})
    assert len(messages) == 1 and f'"{name}=' in messages[0] and expected in messages[0]
    assert state.query() == {**before, "Lambda": "30.0"}  # the rest of the URL applies
    page = markup.paragraphs(messages)
    assert "<img" not in page and ("&lt;img" in page or "<" not in raw)


def test_a_refused_commit_leaves_the_state_as_before():
    state = _state(NONLOCAL)
    before = state.query()
    for change in ((state.numbers, "A", -1.0), (state, "form", "other"),
                   (state, "model", "nonlocal<b>")):
        problem = state.commit(change)
        assert "refused" in problem and state.refusal == problem
        assert state.query() == before


def test_a_nonlocal_solve_that_fails_refuses_the_switch(monkeypatch):
    """A failure of the nonlocal solver refuses the change: model, numbers, URL as before."""
    entry = core.CONFIGURATIONS["plane_shear"]

    def failing(**kwargs):
        raise core.ParameterError("A", kwargs["A"], "a value this solver accepts")

    monkeypatch.setitem(core.CONFIGURATIONS, "plane_shear",
                        dataclasses.replace(entry, nonlocal_solve=failing))
    state = ExplorerState()
    before = state.query()
    problem = state.commit((state, "model", "nonlocal"), (state.numbers, "A", 0.3))
    assert problem.startswith("model = nonlocal, A = 0.3 refused") and "Kept model = local" \
        in problem
    assert state.query() == before and state.solve().nonlocal_result is None


# ----------------------------------------------------------------------------- solution
@pytest.mark.parametrize("key", list(core.CONFIGURATIONS))
def test_every_configuration_shows_its_nonlocal_result(key):
    entry = core.CONFIGURATIONS[key]
    state = _state({"configuration": key, "model": "nonlocal", "A": "0.3"})
    sol = state.solve()
    expected = entry.solver("nonlocal")(**{q.name: getattr(state.numbers, q.name)
                                           for q in entry.inputs("nonlocal")},
                                        rheology=state.rheology.rheology(), n=401)
    assert sol.valid and type(sol.nonlocal_result) is type(expected)
    assert (sol.nonlocal_profile["u"] == expected.u).all()
    assert sol.regime == expected.regime and sol.result.regime in entry.regimes
    assert "**Nonlocal (NGF, kh2015, A = 0.3)**" in sol.status
    assert set(sol.regions()) == set(entry.nonlocal_marks) - {"ill_posed"}
    assert ExplorerState().solve().nonlocal_result is None  # local model: none


def test_creep_length_in_the_status_is_the_cores():
    state = _state({"Lambda": "40", **NONLOCAL})
    sol = state.solve()
    r = core.nonlocal_plane_shear(40.0, 0.158, 0.00736, n=401)
    assert sol.nonlocal_result.creep_length == r.creep_length > 0
    assert f"creep length ℓ = {r.creep_length:.3g} d" in sol.status
    # the creeping bed: moving (u > 0 above the plate) where μ ≤ μs, at rest in local μ(I)
    creep = sol.regions()["creep"]
    assert creep.any() and (r.mu[creep] <= core.GLASS_BEADS.mu_s).all()
    assert (sol.nonlocal_profile["u"][creep][1:] > 0).all()
    assert sol.result.regions()["static"].any()


def test_a_static_nonlocal_layer_is_said_and_warned():
    # Kamrin & Henann (2015): h_stop/d = (pi/2) A / sqrt(tan(theta) - mu_s) = 2.59 at 25 deg
    h_stop = 0.5 * math.pi * 0.48 / math.sqrt(math.tan(math.radians(25)) - core.GLASS_BEADS.mu_s)
    state = _state({"configuration": "inclined_plane", "theta": "25", "Lambda": "2",
                    **NONLOCAL})
    sol = state.solve()
    assert sol.regime == "static" and sol.result.regime == "flowing"
    assert f"h_stop(θ) = {h_stop:.3g} d" in sol.status and sol.severity == "warning"
    assert "at rest" in sol.message


def test_si_mode_gives_the_creep_length_in_mm():
    # the state's SI inputs (plane shear defaults) and the definitions of Sect. 4.1:
    # Lambda = H/d, alpha = U0/sqrt(P0/rho_s), epsilon = phi rho_s g d/P0; l [m] = l/d times d
    U0, P0, H, d, rho_s, phi, g = 0.1, 1000.0, 0.01, 0.5e-3, 2500.0, 0.6, 9.81
    state = _state({"units": "si", "U0": str(U0), "P0": str(P0), "H": str(H), "d": str(d),
                    "rho_s": str(rho_s), "phi": str(phi), "g": str(g), **NONLOCAL})
    r = core.nonlocal_plane_shear(H / d, U0 / math.sqrt(P0 / rho_s), phi * rho_s * g * d / P0,
                                  n=401)
    sol = state.solve()
    assert r.creep_length > 0
    assert f"creep length ℓ = {r.creep_length * d * 1e3:.3g} mm" in sol.status
    assert f"creep length ℓ = {r.creep_length:.3g} d" in sol.status  # still in grains too
    assert "SI (NGF)" not in _state(NONLOCAL).solve().status  # dimensionless mode: none


def test_si_mode_gives_h_stop_in_mm_and_the_channel_threshold_in_pa_per_m():
    # Kamrin & Henann (2015): h_stop/d = (pi/2) A / sqrt(tan(theta) - mu_s); h_stop [m] = that d
    d = 0.4e-3
    h_stop = 0.5 * math.pi * 0.48 / math.sqrt(math.tan(math.radians(25)) - core.GLASS_BEADS.mu_s)
    sol = _state({"configuration": "inclined_plane", "units": "si", "theta": "25", "d": str(d),
                  "h": "0.001", **NONLOCAL}).solve()
    assert sol.regime == "static"  # h = 1 mm < h_stop = 2.59 d = 1.04 mm
    assert f"h_stop = {h_stop * d * 1e3:.3g} mm for d = 0.4 mm (layer h = 1 mm)" in sol.status
    # channel: beta = sqrt(-K H/P0) flows iff beta > beta_c, i.e. |K| > beta_c^2 P0/H
    K, P0, H = -1e5, 1000.0, 0.01
    sol = _state({"configuration": "poiseuille", "units": "si", "K": str(K), "P0": str(P0),
                  "H": str(H), "d": "0.0005", **NONLOCAL}).solve()
    beta_c = core.nonlocal_flow_threshold(H / 0.0005)
    assert f"flows for |K| > {beta_c**2 * P0 / H:.4g} Pa/m (here 1e+05 Pa/m)" in sol.status


def test_csv_has_the_nonlocal_columns():
    sol = _state({"units": "si", **NONLOCAL}).solve()
    text = sol.to_csv()
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in text.splitlines() if not line.startswith("#")))))
    assert {"u*_nonlocal", "y*_nonlocal", "mu_nonlocal", "nonlocal_creep",
            "u_nonlocal [m/s]", "static", "u*"} <= set(rows[0])
    local_rows = [r for r in rows if r["u*"] != ""]
    nonlocal_rows = [r for r in rows if r["u*_nonlocal"] != ""]
    assert len(local_rows) == len(sol.profile["y"]) == len(rows)
    assert [float(r["u*_nonlocal"]) for r in nonlocal_rows] == sol.nonlocal_profile["u"].tolist()
    # SI: u = U0 u* with U0 = 0.1 m/s
    assert [float(r["u_nonlocal [m/s]"]) for r in nonlocal_rows] == pytest.approx(
        (0.1 * sol.nonlocal_profile["u"]).tolist(), rel=1e-12, abs=1e-300)


# ----------------------------------------------------------------------------- the page
def test_switching_the_model_draws_and_hides_the_overlay(explorer):
    panel, profiles = explorer.nonlocal_panel, explorer.profiles
    assert not panel.pane.visible and not panel.form.visible
    assert not panel.sliders["A"].visible and not panel.overlay.lines["u"].visible
    explorer.nonlocal_panel.model.value = "nonlocal"
    assert explorer.state.model == "nonlocal"
    assert panel.pane.visible and panel.form.visible and panel.sliders["A"].visible
    assert panel.overlay.lines["u"].visible
    assert profiles.u_line.glyph.line_dash == [6]  # "dashed": the local line is the reference
    sol = explorer.state.solve()
    assert list(panel.overlay.source.data["u"]) == sol.nonlocal_profile["u"].tolist()
    # the log view: |u*| raised to the floor 1e-12, the local static bed on it
    assert min(panel.overlay.log_local.data["u"]) == 1e-12
    assert panel.overlay.log_nonlocal.data["u"][1:].min() > 1e-12
    panel.sliders["A"].input.value = 0.1
    assert explorer.state.numbers.A == 0.1
    panel.model.value = "local"
    assert not panel.pane.visible and not panel.overlay.lines["u"].visible
    assert profiles.u_line.glyph.line_dash == [] and profiles.u_line.glyph.line_alpha == 1.0


def test_the_status_claims_no_ill_posed_band_that_the_nonlocal_plots_do_not_draw(explorer):
    """Local mu(I) at the lessons' state is ill-posed over most of its flowing layer (the
    I window of Barker et al. 2015 for glass beads, I in [0.0194, 0.852]): the local model
    draws the red band and says so; the nonlocal model draws none and says the note is
    about the local (dashed) profile."""
    s = explorer.state
    s.reset()
    assert s.commit((s.numbers, "Lambda", 20.0)) == ""
    assert explorer.profiles.regions["ill_posed"].data["y0"]  # drawn in local mu(I)
    assert "red band" in explorer.status.object
    assert s.commit((s, "model", "nonlocal")) == ""
    assert list(explorer.profiles.regions["ill_posed"].data["y0"]) == []
    assert "red band" not in explorer.status.object
    assert "Local μ(I) (dashed)" in explorer.status.object
    s.reset()


def test_beta_view_shows_the_nonlocal_threshold(explorer):
    explorer.state.commit((explorer.state, "configuration", "poiseuille"),
                          (explorer.state, "model", "nonlocal"))
    view = explorer.views["beta_view"]
    sol = explorer.state.solve()
    beta_c = sol.nonlocal_result.flow_threshold
    assert beta_c > math.sqrt(2 * core.GLASS_BEADS.mu_s)  # above the local threshold
    assert [s.location for s in view.threshold_spans] == [beta_c, beta_c]
    assert all(s.visible for s in view.threshold_spans)
    curve = view.threshold.data
    assert curve["beta_c"][0] == core.nonlocal_flow_threshold(curve["Lambda"][0], A=0.48)
    assert np.all(np.diff(curve["beta_c"]) < 0)  # falls toward sqrt(2 mu_s) as Lambda grows
    assert list(view.local_threshold.data["beta_c"]) == [math.sqrt(2 * core.GLASS_BEADS.mu_s)] * 2
    assert view.threshold_point.data == {"Lambda": [20.0], "beta": [1.0]}


def test_flow_rule_view_shows_the_ngf_h_stop(explorer):
    s = explorer.state
    s.commit((s, "configuration", "inclined_plane"), (s, "model", "nonlocal"),
             (s.numbers, "A", 0.6))
    view = explorer.views["flow_rule"]
    data = view.ngf_h_stop.data
    theta = np.asarray(data["theta"])
    closed_form = 0.5 * math.pi * 0.6 / np.sqrt(np.tan(np.radians(theta))
                                                - core.GLASS_BEADS.mu_s)
    assert np.asarray(data["h_stop"]) == pytest.approx(closed_form, rel=1e-12)
    assert all(line.visible for line in view.ngf_lines)
    fr = view.ngf_fr.data
    h_stop = 0.5 * math.pi * 0.6 / math.sqrt(math.tan(math.radians(25)) - core.GLASS_BEADS.mu_s)
    assert np.asarray(fr["x"]) == pytest.approx(np.asarray(fr["Lambda"]) / h_stop, rel=1e-12)
    assert np.all(np.asarray(fr["Fr"])[np.asarray(fr["Lambda"]) < h_stop] == 0)
    assert view.rule_point.data["x"] == [pytest.approx(20 / h_stop)]


def test_every_view_has_a_nonlocal_status():
    for key, view in VIEWS.items():
        entry = core.CONFIGURATIONS[key]
        nr, r = entry.run(kind="nonlocal"), entry.run()
        words = view.nonlocal_status(nr, r, entry.defaults(), core.GLASS_BEADS)
        assert words.text.startswith("<br>**Nonlocal (NGF, kh2015, A = 0.48)**")


def test_the_log_view_follows_the_si_axes(explorer):
    s = explorer.state
    assert not s.commit((s, "units", "si"), (s, "model", "nonlocal"))
    overlay = explorer.nonlocal_panel.overlay
    assert overlay.fig_u.yaxis[0].axis_label == explorer.profiles.fig_u.yaxis[0].axis_label \
        == "y [mm]"
    # H = 1 cm: the layer's top at 10 mm; u in m/s (U0 = 0.1 m/s), the plate's speed at the top
    assert overlay.log_nonlocal.data["y"][-1] == pytest.approx(10.0, rel=1e-12)
    assert overlay.log_nonlocal.data["u"][-1] == pytest.approx(0.1, rel=1e-12)
    assert "m/s" in overlay.fig_u.xaxis[0].axis_label
