"""Headless tests of presentation mode and of the SI axes (issue 12, items 2 and 4).

The SI axes are compared with ``muI_core.units``' converters called here from the state's
SI inputs, and with the velocity scale written from its definition (U0 for plane shear,
√(−K H/ρs) for the channel, √(g h) for the incline), not with the page's own arrays.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import muI_core as core
from app.presentation import CONTROL_STYLESHEET, MIN_PLOT_TEXT_PX, font_px
from app.solution import PROFILE_POINTS


@pytest.fixture
def explorer(page_explorer):
    page_explorer.state.configuration = "plane_shear"
    page_explorer.state.reset()
    page_explorer.presentation.present = False
    return page_explorer


def _font_sizes(explorer) -> dict:
    """Every fixed ``*text_font_size`` of every model of the page's figures, by (model, name)."""
    out = {}
    for fig in explorer._figures():
        for model in fig.references():
            for name in model.properties():
                if name.endswith("text_font_size"):
                    value = getattr(model, name)
                    value = value.get("value") if isinstance(value, dict) else value
                    if isinstance(value, str):
                        out[(model.id, name)] = value
    return out


def test_presentation_mode_enlarges_every_plot_text_and_restores_it(explorer):
    before = _font_sizes(explorer)
    widths = {r.id: r.glyph.line_width for r in explorer.profiles.lines.values()}
    heights = [f.height for f in explorer._figures()]
    lesson, presentation = explorer.lessons, explorer.presentation
    # The buttons a presenter clicks carry the rule whose custom properties the mode sets
    # (its effect, >= 18 px text and taller, is measured in the browser test).
    buttons = [lesson.prev_button, lesson.next_button, lesson.answer_button, presentation.button,
               presentation.controls_toggle]
    assert all(CONTROL_STYLESHEET in b.stylesheets for b in buttons)
    assert [presentation.__panel__(), lesson.controls] == presentation.control_layouts
    assert not any(layout.styles for layout in presentation.control_layouts)
    assert min(font_px(v) for v in before.values()) < MIN_PLOT_TEXT_PX  # else nothing to test
    explorer.presentation.present = True
    during = _font_sizes(explorer)
    assert during.keys() == before.keys()
    small = {k: v for k, v in during.items() if font_px(v) < MIN_PLOT_TEXT_PX}
    assert not small, small
    assert explorer.sidebar.visible is False
    assert explorer.presentation.button.label == "Exit presentation"
    assert all(font_px(p.styles["font-size"]) >= 20 for p in explorer.presentation.texts)
    assert all(r.glyph.line_width > widths[r.id] for r in explorer.profiles.lines.values())
    assert all(f.height > h for f, h in zip(explorer._figures(), heights, strict=True))
    for layout in presentation.control_layouts:
        assert font_px(layout.styles["--present-control-font-size"]) >= MIN_PLOT_TEXT_PX
        assert font_px(layout.styles["--present-control-height"]) >= 40
    # The controls stay reachable.
    explorer.presentation.controls_toggle.value = True
    assert explorer.sidebar.visible is True
    explorer.presentation.present = False
    assert _font_sizes(explorer) == before
    assert {r.id: r.glyph.line_width for r in explorer.profiles.lines.values()} == widths
    assert [f.height for f in explorer._figures()] == heights
    # unset again (None: BokehJS removes the property from the element)
    assert not any(any(layout.styles.values()) for layout in presentation.control_layouts)
    assert explorer.sidebar.visible is True and explorer.presentation.show_controls is False
    assert explorer.status.styles["font-size"] == "14px"


def test_presentation_url_part(explorer):
    part = explorer.presentation
    assert part.url_query() == {}
    assert part.read_url({"present": ["1"]}) == [] and part.present
    assert part.url_query() == {"present": "1"}
    messages = part.read_url({"present": ["<b>yes"]})
    assert "present=<b>yes" in messages[0] and part.present  # unchanged
    assert part.read_url({}) == [] and not part.present


def _velocity_scale(key: str, si: dict) -> float:
    """The velocity unit of each configuration, from its definition (README, physics.md)."""
    if key == "plane_shear":
        return si["U0"]
    if key == "poiseuille":
        return math.sqrt(-si["K"] * si["H"] / si["rho_s"])
    return math.sqrt(si["g"] * si["h"])


@pytest.mark.parametrize("key", list(core.CONFIGURATIONS))
def test_si_axes_are_the_converters_output(explorer, key):
    s = explorer.state
    s.configuration = key
    s.units = "si"
    src, figs = explorer.profiles.source.data, explorer.profiles
    inputs = s.si_inputs()
    entry = core.CONFIGURATIONS[key]
    numbers = {q.name: getattr(s.numbers, q.name) for q in entry.numbers}
    result = entry.solve(**numbers, rheology=s.rheology.rheology(), n=PROFILE_POINTS)
    si = {"plane_shear": lambda: core.units.plane_shear_si(result, inputs["U0"], inputs["H"],
                                                          inputs["P0"]),
          "poiseuille": lambda: core.units.poiseuille_si(result, inputs["K"], inputs["H"],
                                                        inputs["P0"], inputs["rho_s"]),
          "inclined_plane": lambda: core.units.inclined_plane_si(result, inputs["h"],
                                                                 g=inputs["g"])}[key]()
    u_si = np.asarray(result.u) * _velocity_scale(key, inputs)
    np.testing.assert_allclose(si["u"], u_si, rtol=1e-12)
    mm_per_s = np.max(np.abs(u_si)) < 0.1
    np.testing.assert_allclose(src["y"], si["y"] * 1e3, rtol=1e-12)
    np.testing.assert_allclose(src["u"], u_si * (1e3 if mm_per_s else 1.0), rtol=1e-12)
    height = inputs["h"] if key == "inclined_plane" else inputs["H"]
    assert src["y"][-1] == pytest.approx(height * 1e3, rel=1e-12)
    assert figs.y_range.end == pytest.approx(height * 1e3, rel=1e-12)
    labels = [f.yaxis[0].axis_label for f in figs.figures]
    assert all(lab.endswith("[mm]") for lab in labels), labels
    unit = "[mm/s]" if mm_per_s else "[m/s]"
    assert figs.fig_u.xaxis[0].axis_label.endswith(unit)
    tips = dict(figs.hovers["u"].tooltips)
    assert any(k.endswith("[mm]") for k in tips) and f"u {unit}" in tips
    # Stresses [Pa] where the converter gives them (the channel's τ; the shear's τ and P).
    mu_tips = dict(figs.hovers["mu"].tooltips)
    if "tau" in si or "shear_stress" in si:
        tau = si.get("tau", si.get("shear_stress"))
        np.testing.assert_allclose(src["tau"], np.broadcast_to(tau, len(src["y"])))
        assert "|τ| [Pa]" in mu_tips
    # Marks stay in y*: the y* twin range spans the layer whatever the axis unit.
    assert (figs.y_star.start, figs.y_star.end) == (0.0, 1.0)
    # Back to dimensionless: the axes and data are y*, u* again.
    s.units = "dimensionless"
    np.testing.assert_allclose(explorer.profiles.source.data["y"], result.y)
    np.testing.assert_allclose(explorer.profiles.source.data["u"], result.u)
    assert figs.fig_u.xaxis[0].axis_label == entry.u_label
    assert figs.y_range.end == 1.0


def test_plane_shear_top_plate_moves_at_U0_in_si(explorer):
    s = explorer.state
    s.units = "si"
    s.si.U0 = 0.05  # below 0.1 m/s: the axis is in mm/s
    u = explorer.profiles.source.data["u"]
    assert u[-1] == pytest.approx(50.0, rel=1e-9)  # the no-slip top plate: u = U0 = 50 mm/s
    assert explorer.profiles.fig_u.xaxis[0].axis_label == "u [mm/s]"


def test_highlights_name_the_extra_view_they_point_at(explorer):
    from app.lessons import REGIONS
    from app.views import VIEWS

    names = {cls.name for v in VIEWS.values() for cls in v.extra_views}
    sol = explorer.state.solve()  # plane shear, localised: every plane-shear highlight resolves
    views = {key: h.view for key, resolve in REGIONS.items() if (h := resolve(sol)) is not None}
    assert views["error_map"] == "regime_map" and views["static_bed"] == ""
    assert set(views.values()) - {""} <= names
    assert explorer.view_panes["regime_map"].css_classes == ["regime_map-view"]
