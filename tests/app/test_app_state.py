"""Headless tests of the explorer's state classes (no browser, no server)."""

from __future__ import annotations

import csv
import doctest
import io
import math
from urllib.parse import quote

import numpy as np
import param
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import muI_core as core
from app import state as state_module
from app.state import (
    GLASS_BEADS_NAME,
    PHI_TOLERANCE,
    ExplorerState,
    FlowNumbers,
    PhysicalUnits,
    RheologyParameters,
)


def test_doctests_of_the_state_module():
    result = doctest.testmod(state_module)
    assert result.failed == 0 and result.attempted > 0


@pytest.mark.parametrize("name", ["status", "views", "solution", "plots", "presentation"])
def test_doctests_of_the_app_modules(name):
    import importlib

    result = doctest.testmod(importlib.import_module(f"app.{name}"),
                             optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 0


def test_slider_ranges_cover_the_papers_figures():
    n = FlowNumbers.param
    assert n.Lambda.softbounds == (0.5, 500.0)
    assert n.alpha.softbounds == (1e-3, 1.0)
    assert n.epsilon.softbounds == (1e-4, 1.0)
    lo, hi = n.beta.softbounds
    beta_min, beta_max = core.poiseuille_beta_range(core.GLASS_BEADS)
    assert lo < beta_min < beta_max < hi  # static, flowing and no-steady-state all reachable


@pytest.mark.parametrize(("name", "bad"), [("Lambda", 0.0), ("Lambda", -1.0), ("alpha", 0.0),
                                           ("epsilon", -1e-3), ("beta", 0.0)])
def test_bounds_refuse_unphysical_numbers(name, bad):
    numbers = FlowNumbers()
    with pytest.raises(ValueError):
        setattr(numbers, name, bad)
    assert getattr(numbers, name) == FlowNumbers.param[name].default


def test_defaults_are_the_papers_section_4_3_example_in_si():
    si, numbers = PhysicalUnits(), FlowNumbers()
    shear = si.shear_numbers()
    assert shear.Lambda == pytest.approx(numbers.Lambda)
    assert shear.alpha == pytest.approx(numbers.alpha, rel=1e-3)
    assert shear.epsilon == pytest.approx(numbers.epsilon, rel=1e-3)
    assert si.channel_numbers().beta == pytest.approx(numbers.beta)


def test_rheology_angles_follow_coefficients_and_preset_turns_custom():
    r = RheologyParameters()
    assert r.preset == GLASS_BEADS_NAME
    assert r.rheology() == core.GLASS_BEADS
    assert r.theta_s == pytest.approx(20.9) and r.theta_2 == pytest.approx(32.76)
    r.mu_s = 0.5
    assert r.theta_s == pytest.approx(math.degrees(math.atan(0.5)))
    assert r.preset == "custom"
    r.theta_s = 20.9
    assert r.mu_s == pytest.approx(core.GLASS_BEADS.mu_s)
    assert r.preset == GLASS_BEADS_NAME
    r.param.update(I0=0.5, zeta=0.0)
    r.preset = GLASS_BEADS_NAME
    assert r.rheology() == core.GLASS_BEADS


def test_law_selector_offers_full_and_linearised():
    r = RheologyParameters()
    assert set(r.param.law.objects) == {"full", "linear"}
    r.law = "linear"
    assert r.rheology().law == "linear"


def test_plane_shear_regime_flips_at_lambda_critical():
    s = ExplorerState()
    lc = core.lambda_critical(s.numbers.alpha, s.numbers.epsilon)
    s.numbers.Lambda = 0.9 * lc
    below = s.solve()
    s.numbers.Lambda = 1.1 * lc
    above = s.solve()
    assert below.regime == "full" and "Whole gap sheared" in below.status
    assert above.regime == "localized" and "Localised flow" in above.status
    assert f"Λ_critical = {lc:.3g}" in above.status
    assert f"static bed below y* = {above.result.y_c:.3f}" in above.status
    assert not np.array_equal(below.profile["u"], above.profile["u"])
    bed = above.profile["y"] < above.result.y_c
    assert np.all(above.profile["u"][bed] == 0)


def test_profiles_have_every_plotted_column():
    sol = ExplorerState().solve()
    n = len(sol.profile["y"])
    assert set(sol.profile) == {"y", "u", "phi", "mu", "I", "u_linear", "phi_flagged"}
    assert all(len(v) == n for v in sol.profile.values())
    assert np.all(np.isnan(sol.profile["u_linear"]))  # no Bingham overlay in plane shear


def test_epsilon_zero_is_uniform_shear():
    s = ExplorerState()
    s.numbers.epsilon = 0.0
    sol = s.solve()
    assert sol.regime == "full" and "ε = 0" in sol.status
    np.testing.assert_allclose(sol.profile["u"], sol.profile["y"], atol=1e-12)


def test_poiseuille_window_static_and_no_steady_state():
    s = ExplorerState(configuration="poiseuille")
    beta_min, beta_max = core.poiseuille_beta_range(core.GLASS_BEADS)
    sheared = s.solve()
    assert sheared.regime == "sheared" and "plug half-width = 0.382 H" in sheared.status
    assert np.all(np.isfinite(sheared.profile["u_linear"]))
    s.numbers.beta = 0.95 * beta_min
    static = s.solve()
    assert static.regime == "static" and static.severity == "warning"
    assert np.all(static.profile["u"] == 0)
    s.numbers.beta = 1.05 * beta_max
    none = s.solve()
    assert none.profile is None and none.severity == "danger"
    assert "No steady state" in none.message and f"{beta_max:.4g}" in none.message
    s.rheology.law = "linear"
    assert s.solve().regime == "sheared"  # the linearised law has no upper bound


def test_invalid_rheology_gives_a_message_not_an_exception():
    s = ExplorerState()
    s.rheology.mu_2 = 0.9 * s.rheology.mu_s
    sol = s.solve()
    assert sol.profile is None and "Invalid rheology" in sol.message and "mu_2" in sol.message


def test_packing_fraction_flag():
    s = ExplorerState()
    assert not np.isfinite(s.solve().profile["phi_flagged"]).any()  # paper: < 2 % in shear
    s.configuration = "poiseuille"
    s.numbers.beta = 1.0  # wall I = I0 (0.5 - mu_s) / (mu_2 - 0.5) = 0.23: Phi = 0.554 > 0.5
    sol = s.solve()
    flagged = np.isfinite(sol.profile["phi_flagged"])
    assert flagged.any() and "constant-Φ" in sol.status
    phi = sol.profile["phi"]
    phi_max = s.rheology.phi_max
    np.testing.assert_array_equal(flagged, np.abs(phi - phi_max) > PHI_TOLERANCE * phi_max)


def test_si_mode_sets_numbers_and_reports_si_outputs():
    s = ExplorerState(units="si")
    s.si.U0 = 0.4
    expected = core.shear_numbers(0.4, s.si.P0, s.si.H, s.si.d, s.si.rho_s, s.si.phi, s.si.g)
    assert s.numbers.alpha == pytest.approx(expected.alpha)
    sol = s.solve()
    assert sol.si is not None and "SI: flowing layer" in sol.status
    s.configuration = "poiseuille"
    s.si.K = -8.0e4
    assert s.numbers.beta == pytest.approx(math.sqrt(8.0e4 * s.si.H / s.si.P0))
    assert "u_max" in s.solve().status and "m/s" in s.solve().status


def test_map_point_in_both_unit_modes():
    s = ExplorerState()
    s.set_map_point(0.02, 0.003)
    assert (s.numbers.alpha, s.numbers.epsilon) == (0.02, 0.003)
    s.units = "si"
    s.set_map_point(0.05, 0.01)
    assert s.numbers.alpha == pytest.approx(0.05) and s.numbers.epsilon == pytest.approx(0.01)
    s.set_map_point(float("nan"), -1.0)  # ignored
    assert s.numbers.alpha == pytest.approx(0.05)


def test_query_round_trip_restores_every_parameter():
    a = ExplorerState(configuration="poiseuille")
    a.numbers.param.update(Lambda=33.0, beta=0.97, alpha=0.02, epsilon=0.05)
    a.rheology.param.update(law="linear", I0=0.31, zeta=0.3, mu_s=0.4, mu_2=0.7)
    a.si.param.update(U0=0.2, K=-3e4)
    b = ExplorerState()
    assert b.apply_query(a.query()) == []
    assert b.parameters() == a.parameters()


def test_bad_query_values_are_reported_and_defaults_kept():
    s = ExplorerState()
    messages = s.apply_query({"alpha": "banana", "Lambda": -3, "beta": float("inf"),
                              "configuration": "cube", "epsilon": True, "nope": 1,
                              "mu_s": 0.9, "mu_2": 0.5, "I0": 0.3})
    text = "\n".join(messages)
    for key in ("alpha=banana", "Lambda=-3", "beta=inf", "configuration=cube", "epsilon=True",
                '"nope"', "rheology rejected"):
        assert key in text
    assert s.numbers.alpha == FlowNumbers.param.alpha.default
    assert s.configuration == "plane_shear"
    assert s.rheology.rheology() == core.GLASS_BEADS  # the whole rheology falls back
    assert s.solve().profile is not None


def test_url_messages_cut_long_keys_and_values_and_count_the_rest():
    long_key = "k" * 10_000
    s = ExplorerState()
    messages = s.apply_query({long_key: 1, "alpha": "v" * 5_000,
                              **{f"extra{i}": i for i in range(20)}})
    text = "\n".join(messages)
    assert long_key[:41] not in text and "k" * 40 + "…" in text
    assert "v" * 41 not in text and "v" * 40 + "…" in text
    assert len(messages) == 5 + 1 + 1  # five keys by name, the count of the rest, alpha
    assert "16 more unknown URL parameters" in text


def test_reset_restores_defaults_but_keeps_configuration():
    s = ExplorerState(configuration="poiseuille")
    s.numbers.beta = 1.05
    s.rheology.mu_s = 0.3
    s.units = "si"
    s.reset()
    assert s.configuration == "poiseuille" and s.units == "dimensionless"
    assert s.numbers.beta == 1.0 and s.rheology.rheology() == core.GLASS_BEADS


def test_csv_holds_the_profile_and_parameters():
    s = ExplorerState(configuration="poiseuille", units="si")
    sol = s.solve()
    text = sol.to_csv()
    assert "# beta = 1.0" in text and "# configuration = poiseuille" in text
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in text.splitlines() if not line.startswith("#")))))
    assert len(rows) == len(sol.profile["y"])
    np.testing.assert_array_equal([float(r["u*"]) for r in rows], sol.profile["u"])
    np.testing.assert_array_equal([float(r["u*_linearised"]) for r in rows],
                                  sol.profile["u_linear"])
    np.testing.assert_array_equal([float(r["u [m/s]"]) for r in rows], sol.si["u"])


def test_status_html_is_escaped():
    s = ExplorerState(configuration="poiseuille")
    html = s.solve().status_html
    assert "<b>" in html and "< β" not in html and "&lt;" in html


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(log_lambda=st.floats(math.log10(0.5), math.log10(500)),
       log_alpha=st.floats(-3, 0), log_epsilon=st.floats(-4, 0), beta=st.floats(0.6, 1.6),
       law=st.sampled_from(["full", "linear"]),
       configuration=st.sampled_from(["plane_shear", "poiseuille"]))
def test_any_slider_position_solves_or_explains(log_lambda, log_alpha, log_epsilon, beta, law,
                                                configuration):
    s = ExplorerState(configuration=configuration)
    s.rheology.law = law
    s.numbers.param.update(Lambda=10**log_lambda, alpha=10**log_alpha, epsilon=10**log_epsilon,
                           beta=beta)
    sol = s.solve()
    if sol.profile is None:
        assert sol.message and sol.severity == "danger"
    else:
        assert all(np.all(np.isfinite(sol.profile[k])) for k in ("y", "u", "phi", "mu", "I"))
        assert sol.status


def test_state_classes_are_parameterized_and_documented():
    for cls in (ExplorerState, RheologyParameters, FlowNumbers, PhysicalUnits):
        assert issubclass(cls, param.Parameterized) and cls.__doc__
        for name, p in cls.param.objects().items():
            if name != "name":
                assert p.doc, f"{cls.__name__}.{name} has no doc"


# --------------------------------------------------------------- issue 7: hardening
#: URL values that are not finite numbers, as the query string delivers them (strings).
NOT_NUMBERS = ["true", "false", "True", "NaN", "nan", "inf", "-inf", "Infinity", "1e999", "",
               " ", '{"a":1}', "[1, 2]", "0x10", "1,5", "null"]


@pytest.mark.parametrize("raw", NOT_NUMBERS)
@pytest.mark.parametrize("name", ["Lambda", "zeta", "epsilon", "U0", "K"])
def test_url_values_that_are_not_finite_numbers_are_refused(name, raw):
    s = ExplorerState()
    before = s.parameters()
    messages = s.apply_query(state_module.parse_query_string(f"?{name}={quote(raw)}"))
    assert len(messages) == 1 and f'"{name}=' in messages[0] and "ignored" in messages[0]
    assert s.parameters() == before


@pytest.mark.parametrize("raw", ["true", "1", "Plane_Shear", "plane shear", "[1]", ""])
def test_url_choices_must_be_one_of_the_values(raw):
    s = ExplorerState()
    messages = s.apply_query({"configuration": raw, "law": raw, "units": raw})
    assert len(messages) == 3 and s.parameters() == ExplorerState().parameters()


def test_repeated_url_keys_with_different_values_are_refused():
    s = ExplorerState()
    messages = s.apply_query(state_module.parse_query_string("?Lambda=30&Lambda=40&alpha=0.2"
                                                             "&alpha=0.2"))
    assert len(messages) == 1 and "given 2 times" in messages[0]
    assert s.numbers.Lambda == 20.0 and s.numbers.alpha == 0.2  # equal repeats are fine


def test_url_with_too_many_fields_is_not_read():
    with pytest.raises(ValueError):
        state_module.parse_query_string("?" + "&".join(f"k{i}=1" for i in range(1000)))


def test_query_of_the_state_holds_only_finite_numbers():
    s = ExplorerState()
    s.apply_query({"zeta": "NaN", "Lambda": "30"})
    query = s.query()
    assert query["Lambda"] == "30.0" and query["zeta"] == "0.2"
    assert all(math.isfinite(float(v)) for k, v in query.items()
               if k not in ("configuration", "units", "law", "model", "form"))


def _si_consistent(s: ExplorerState) -> bool:
    """The numbers are those the SI inputs give (muI_core.shear_numbers, channel_numbers)."""
    shear, channel = s.si.shear_numbers(), s.si.channel_numbers()
    n = s.numbers
    return (n.Lambda, n.alpha, n.epsilon, n.beta) == pytest.approx(
        (shear.Lambda, shear.alpha, shear.epsilon, channel.beta), rel=1e-12)


def test_si_change_that_gives_numbers_out_of_bounds_is_refused_as_a_whole():
    s = ExplorerState(units="si")
    before = s.parameters()
    # P0 = 1 mPa: epsilon = Phi rho_s g d / P0 = 7357 > 1000 (alpha = 158 alone would fit).
    message = s.commit((s.si, "P0", 0.001))
    assert message.startswith("P0 = 0.001 refused") and "epsilon" in message
    assert "Kept P0 = 1000" in message and s.refusal == message
    assert s.parameters() == before and _si_consistent(s)
    assert s.commit((s.si, "P0", 2000.0)) == "" and s.refusal == ""
    assert s.si.P0 == 2000.0 and _si_consistent(s)


def test_direct_si_assignment_that_cannot_convert_is_undone_and_raises():
    s = ExplorerState(units="si")
    before = s.parameters()
    with pytest.raises(ValueError, match="epsilon"):
        s.si.P0 = 0.001
    assert s.parameters() == before and _si_consistent(s)


def test_url_si_inputs_that_cannot_convert_fall_back_to_their_defaults():
    s = ExplorerState()
    # U0 = 1000 m/s: alpha = 1000 / sqrt(1000 / 2500) = 1581 > 1000.
    messages = s.apply_query({"units": "si", "U0": "1000"})
    assert any("SI inputs rejected" in m and "alpha" in m for m in messages)
    assert s.units == "si" and s.si.U0 == PhysicalUnits.param.U0.default and _si_consistent(s)
    assert "U0 = 0.1 m/s" in s.solve().status


def test_map_point_in_si_changes_both_inputs_or_neither():
    s = ExplorerState(units="si")
    before = s.parameters()
    assert "refused" in s.set_map_point(0.5, 1e-9)  # P0 = 7.4e6 kPa... U0 = 0.5 sqrt(P0/rho)
    assert s.parameters() == before


def test_angle_beyond_atan_of_the_largest_coefficient_is_refused_not_clipped():
    s = ExplorerState()
    message = s.commit((s.rheology, "theta_s", 89.99))
    assert message.startswith("theta_s = 89.99 refused")
    assert s.rheology.mu_s == pytest.approx(core.GLASS_BEADS.mu_s)
    assert s.rheology.theta_s == pytest.approx(20.9)


@pytest.mark.parametrize(("name", "value"), [
    ("Lambda", 1e-300), ("mu_s", 1e-300), ("theta_s", 1e-300), ("I0", 1e-300),
    ("epsilon", 1e-300), ("alpha", 1e-300), ("zeta", 1e-300), ("phi_max", 1e-300),
    ("beta", 1e-300)])
@pytest.mark.parametrize("configuration", ["plane_shear", "poiseuille"])
def test_tiny_values_are_solved_or_refused_never_crash(name, value, configuration):
    s = ExplorerState(configuration=configuration)
    owner = next(obj for obj, names in s.synced_objects() + [(s.rheology, ("theta_s",))]
                 if name in names)
    before = s.parameters()
    message = s.commit((owner, name, value))
    sol = s.solve()
    assert sol.valid
    if message:
        assert message.startswith(f"{name} = 1e-300 refused") and s.parameters() == before
    else:
        assert sol.profile is None or all(np.all(np.isfinite(sol.profile[k]))
                                          for k in ("y", "u", "phi", "mu", "I"))


def test_refusal_names_the_parameter_that_was_changed():
    # The core blames alpha (the plate's inertial number overflows); the user changed I0.
    s = ExplorerState()
    message = s.commit((s.rheology, "I0", 1e-20))
    assert message.startswith("I0 = 1e-20 refused:") and message.endswith("Kept I0 = 0.279.")
    assert ".." not in message
    s.numbers.alpha = 1e-3
    s.rheology.I0 = 1e-20
    message = s.commit((s.numbers, "epsilon", 1000.0))
    assert message.startswith("epsilon = 1000 refused:") and "Kept epsilon = 0.00736" in message


def test_reset_and_a_valid_edit_clear_the_last_refusal():
    s = ExplorerState()
    assert s.commit((s.numbers, "Lambda", -1.0))
    assert s.refusal
    assert s.commit((s.numbers, "alpha", 0.3)) == "" and s.refusal == ""
    assert s.commit((s.rheology, "mu_s", 10.0))
    s.reset()
    assert s.refusal == "" and s.rheology.mu_s == core.GLASS_BEADS.mu_s


def test_commit_is_one_redraw_and_solves_once():
    s = ExplorerState()
    revisions = []
    s.param.watch(lambda e: revisions.append((e.new, s.in_transaction)), "revision")
    s.commit((s.numbers, "Lambda", 7.0), (s.numbers, "alpha", 0.2))
    assert revisions == [(1, False)]
    assert s.solve() is s.solve()


@pytest.mark.parametrize(("Lambda", "flagged"), [(0.6, True), (1.0, True), (3.0, False)])
def test_gap_of_a_grain_or_less_is_flagged_as_beyond_the_continuum(Lambda, flagged):
    s = ExplorerState()
    s.numbers.Lambda = Lambda
    assert ("continuum" in s.solve().status) == flagged


def test_packing_fraction_far_below_a_real_packing_is_flagged_without_a_percentage():
    s = ExplorerState(configuration="poiseuille")
    s.rheology.zeta = 5.0
    s.numbers.beta = 1.12  # near sqrt(2 mu_2): I large at the walls, Phi = 0.6 - 5 I < 0.5
    sol = s.solve()
    phi_min = float(np.min(sol.profile["phi"]))
    assert phi_min < state_module.PHI_CONTINUUM_MIN
    assert "continuum" in sol.status and "departs from Φmax by up to" not in sol.status


# --------------------------------------------------------------- issue 8: the registry seam
def test_every_registry_entry_gets_its_parameters_url_keys_and_si_inputs():
    from app.views import VIEWS

    s = ExplorerState()
    query = s.query()
    assert set(VIEWS) == set(core.CONFIGURATIONS)
    assert set(ExplorerState.param.configuration.objects.values()) == set(core.CONFIGURATIONS)
    for key, entry in core.CONFIGURATIONS.items():
        for q in entry.numbers:
            p = FlowNumbers.param[q.name]
            assert (p.default, tuple(p.bounds), tuple(p.softbounds)) == (
                q.default, q.bounds, q.softbounds), (key, q.name)
            assert q.name in query, (key, q.name)
        for q in entry.si_quantities:
            owner = PhysicalUnits if q.name in PhysicalUnits.param else FlowNumbers
            assert owner.param[q.name].default == q.default, (key, q.name)
            assert q.name in query, (key, q.name)
        assert set(s.si_inputs(key)) == {q.name for q in entry.si_quantities}
        # Each SI default set gives the number defaults (the registry's own claim, in the app).
        converted = entry.to_numbers(**s.si_inputs(key))._asdict()
        assert converted == pytest.approx({n: getattr(s.numbers, n) for n in converted},
                                          rel=1e-3)


def test_view_code_names_no_configuration():
    """The page, the plots, the state and the solution loop over the registries."""
    import tokenize
    from pathlib import Path

    root = Path(state_module.__file__).parent
    keys = {repr(k) for k in core.CONFIGURATIONS} | {f'"{k}"' for k in core.CONFIGURATIONS}
    for name in ("explorer.py", "plots.py", "state.py", "solution.py", "url.py", "widgets.py"):
        with tokenize.open(root / name) as f:
            strings = [tok.string for tok in tokenize.generate_tokens(f.readline)
                       if tok.type == tokenize.STRING]
        assert not keys & set(strings), name
        text = (root / name).read_text()
        assert "shear =" not in text and "== \"poiseuille\"" not in text, name


def _I_of_slope(theta_deg, r=core.GLASS_BEADS):
    # I(mu) of the full law, Eq. 3 inverted by hand: I = I0 (mu - mu_s) / (mu_2 - mu).
    t = math.tan(math.radians(theta_deg))
    return r.I0 * (t - r.mu_s) / (r.mu_2 - t)


def test_inclined_plane_static_flowing_and_no_steady_state():
    s = ExplorerState(configuration="inclined_plane")
    s.numbers.theta = 18.0  # tan 18 deg = 0.325 < mu_s = 0.382
    static = s.solve()
    assert static.regime == "static" and np.all(static.profile["u"] == 0)
    assert static.severity == "warning" and "at rest" in static.message
    assert "At rest" in static.status and "20.9" in static.status
    s.numbers.theta = 25.0
    flowing = s.solve()
    assert flowing.regime == "flowing" and "Bagnold" in flowing.status
    # Bagnold profile, written from the momentum balance: u/sqrt(gh) at the surface is
    # (2/3) I Lambda sqrt(Phi cos theta).
    I = _I_of_slope(25.0)
    u_surface = 2 / 3 * I * 20.0 * math.sqrt(0.6 * math.cos(math.radians(25.0)))
    assert flowing.profile["u"][-1] == pytest.approx(u_surface, rel=1e-12)
    assert f"{I:.3g}" in flowing.status
    s.numbers.theta = 35.0  # tan 35 deg = 0.700 > mu_2 = 0.6435
    none = s.solve()
    assert none.profile is None and none.valid and none.severity == "danger"
    assert "No steady state" in none.message and "accelerates" in none.message
    assert "32.76" in none.message
    s.rheology.law = "linear"
    assert s.solve().regime == "flowing"  # the linearised law has no upper bound


def test_a_change_to_no_steady_state_is_applied_and_keeps_the_previous_profile_shown():
    s = ExplorerState(configuration="inclined_plane")
    assert s.commit((s.numbers, "theta", 35.0)) == ""  # applied (the physics has no answer)
    assert s.numbers.theta == 35.0 and s.solve().profile is None


@pytest.mark.parametrize(("theta", "ill_posed"), [(21.0, True), (25.0, False), (32.7, True)])
def test_inclined_plane_ill_posed_status(theta, ill_posed):
    # Barker et al. (2015): glass beads are well-posed for about 0.019 < I < 0.85 (issue 8).
    I = _I_of_slope(theta)
    assert (I < 0.019 or I > 0.86) == ill_posed and not 0.0185 < I < 0.0205
    s = ExplorerState(configuration="inclined_plane")
    s.numbers.theta = theta
    sol = s.solve()
    assert ("100% of the flowing layer is ill-posed" in sol.status) == ill_posed
    assert ("ill-posed" in sol.status) == ill_posed
    regions = sol.regions()
    assert bool(regions["ill_posed"].all()) == ill_posed and regions["ill_posed"].any() == ill_posed


def test_ill_posed_share_in_the_status_is_the_results():
    s = ExplorerState()
    sol = s.solve()
    share = sol.result.ill_posed_fraction
    assert 0 < share < 1 and f"{share:.0%} of the flowing layer is ill-posed" in sol.status
    assert "do not trust the profile there" in sol.status


def test_inclined_plane_in_si_units():
    s = ExplorerState(configuration="inclined_plane", units="si")
    assert s.commit((s.si, "h", 0.02)) == ""
    assert s.numbers.Lambda == pytest.approx(0.02 / s.si.d)  # Lambda = h/d
    assert s.commit((s.numbers, "theta", 27.0)) == ""  # the slope is its own slot in SI mode
    sol = s.solve()
    I = _I_of_slope(27.0)
    u_surface = (2 / 3 * I * (0.02 / s.si.d) * math.sqrt(0.6 * math.cos(math.radians(27.0)))
                 * math.sqrt(s.si.g * 0.02))
    assert sol.si["u_surface"] == pytest.approx(u_surface, rel=1e-12)
    assert f"surface velocity {u_surface:.3g} m/s" in sol.status
    # Switching configuration in SI mode: the channel's Lambda = H/d again.
    assert s.commit((s, "configuration", "poiseuille")) == ""
    assert s.numbers.Lambda == pytest.approx(s.si.H / s.si.d)


def test_inclined_plane_csv_and_url_round_trip():
    a = ExplorerState(configuration="inclined_plane", units="si")
    a.commit((a.numbers, "theta", 22.0), (a.si, "h", 0.004))
    text = a.solve().to_csv()
    assert "# configuration = inclined_plane" in text and "# theta = 22.0" in text
    assert "# y* = z/h, u* = u/√(g h)" in text
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in text.splitlines() if not line.startswith("#")))))
    sol = a.solve()
    assert len(rows) == len(sol.profile["y"])
    np.testing.assert_array_equal([float(r["u [m/s]"]) for r in rows], sol.si["u"])
    np.testing.assert_array_equal([float(r["ill_posed"]) for r in rows],
                                  sol.result.ill_posed.astype(float))
    assert "u*_linearised" not in rows[0]
    b = ExplorerState()
    assert b.apply_query(a.query()) == []
    assert b.parameters() == a.parameters() and b.solve().regime == "flowing"
