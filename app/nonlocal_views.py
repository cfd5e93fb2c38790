r"""The nonlocal (NGF) model in the figures: overlay, log-velocity view, β_c(Λ) and h_stop(θ).

Bokeh only (the Panel controls are in :mod:`app.nonlocal_panel`). Nothing here names a
configuration: every figure reads the :class:`~app.solution.Solution` of the current
state, whose ``nonlocal_profile`` is set in the nonlocal model only.

* :class:`NonlocalProfiles` draws the nonlocal profile over the local one in the u, Φ, μ
  and I panels of :class:`app.plots.ProfileFigures` (the local lines stay, thinner and
  dashed, as the reference) and adds a log-scale view of u* and |γ̇*| where the
  exponential creep below the local yield point is visible over decades (values below
  :data:`LOG_FLOOR` are drawn at it).
* :class:`NonlocalBetaView` is the Poiseuille β view with the NGF flow threshold
  :math:`\beta_c(\Lambda)` (:func:`muI_core.nonlocal_flow_threshold`): a line at the current
  Λ, and a figure of β_c against Λ beside the local threshold :math:`\sqrt{2\mu_s}`.
* :class:`NonlocalFlowRuleView` is the incline's flow-rule view with the NGF stopping
  height :math:`h_{stop}(\theta)` (:func:`muI_core.h_stop`, Kamrin & Henann 2015,
  doi:10.1039/c4sm01838a) beside Pouliquen's measured one, the NGF Froude number against
  h/d, and the flow rule Fr against h/h_stop (Pouliquen 1999, doi:10.1063/1.869928).

Sources carry Bokeh ``name`` values (``"profile_nonlocal"``, ``"log_nonlocal"``,
``"beta_threshold"``, ``"flow_rule_ngf_h_stop"``...) for the tests.
"""

from __future__ import annotations

import math

import numpy as np
from bokeh.models import ColumnDataSource, HoverTool, Label, Range1d, Span
from bokeh.plotting import figure

import muI_core as core
from app.extra_views import BetaView, FlowRuleView
from app.plots import COLORS, MARK_STYLES, TOOLS, U_STAR, Y_STAR
from app.updates import set_changed

__all__ = ["LOG_FLOOR", "NONLOCAL_COLOR", "NonlocalProfiles", "NonlocalBetaView",
           "NonlocalFlowRuleView", "clipped"]

#: Smallest u* and |γ̇*| the log views draw: smaller values (zero in a static bed) sit on it.
LOG_FLOOR = 1e-12

#: The colour of every nonlocal line (Okabe-Ito reddish purple).
NONLOCAL_COLOR = COLORS["purple"]

#: The local lines in each model: the reference under the nonlocal lines is dashed and paler
#: (widths are left alone: presentation mode scales them).
_LOCAL_STYLE = {"local": dict(line_dash="solid", line_alpha=1.0),
                "nonlocal": dict(line_dash="dashed", line_alpha=0.75)}


def clipped(values) -> np.ndarray:
    """``|values|`` raised to :data:`LOG_FLOOR` (what a log axis can show).

    >>> clipped([0.0, -1e-3, 2e-15]).tolist()
    [1e-12, 0.001, 1e-12]
    """
    return np.maximum(np.abs(np.asarray(values, dtype=float)), LOG_FLOOR)


def _nonlocal(solution) -> bool:
    return solution.nonlocal_profile is not None


class NonlocalProfiles:
    """The nonlocal lines over :class:`app.plots.ProfileFigures` and the log-scale view.

    ``show(solution)`` draws the nonlocal profile (or hides it in the local model) and
    restyles the local lines as the dashed reference; the lines are drawn in y* and u* (the
    profiles' extra ranges :data:`app.plots.Y_STAR`, :data:`app.plots.U_STAR`), so they sit
    right on the SI axes too. ``figures`` are the log view: u (in the velocity panel's units)
    and |γ̇*| against the profiles' y axis (shared, zoomed with them), with their marks.
    """

    title = "Creep on a log scale (nonlocal model)"
    note = (f"The linear axes above hide what the nonlocal model changes most: below the "
            f"local yield point the velocity does not drop to zero but decays exponentially, "
            f"over one creep length per factor e. Values below {LOG_FLOOR:g} (zero in a local "
            f"static bed) are drawn at {LOG_FLOOR:g}.")

    def __init__(self, profiles, height: int = 320) -> None:
        self.profiles = profiles
        self._mode = "local"
        self.source = ColumnDataSource(data={k: [] for k in ("y", "u", "phi", "mu", "I")},
                                       name="profile_nonlocal")
        kw = dict(source=self.source, color=NONLOCAL_COLOR, line_width=2.5, visible=False,
                  y_range_name=Y_STAR)
        figs = {"u": profiles.fig_u, "phi": profiles.fig_phi, "mu": profiles.fig_mu,
                "I": profiles.fig_I}
        self.lines = {col: fig.line(col, "y", **kw, **({"legend_label": "nonlocal (NGF)",
                                                        "x_range_name": U_STAR}
                                                       if col == "u" else {}))
                      for col, fig in figs.items()}
        profiles.fig_u.add_tools(HoverTool(tooltips=[("y", "@y{0.0000}"),
                                                     ("u nonlocal", "@u{0.0000e}")],
                                           mode="hline", renderers=[self.lines["u"]]))
        self.u_item = next(item for item in profiles.fig_u.legend.items
                           if self.lines["u"] in item.renderers)
        self.u_item.visible = False
        self.local_item = next(item for item in profiles.fig_u.legend.items
                               if profiles.u_line in item.renderers)
        self._local_label = self.local_item.label
        # The log view: the local and nonlocal u and |γ̇*|, clipped at LOG_FLOOR, on the
        # profiles' axes (y and u in SI in SI mode; the marks in y*).
        self.log_local = ColumnDataSource(data={"y": [], "u": [], "rate": []}, name="log_local")
        self.log_nonlocal = ColumnDataSource(data={"y": [], "u": [], "rate": []},
                                             name="log_nonlocal")
        common = dict(y_range=profiles.y_range, height=height, tools=TOOLS, x_axis_type="log",
                      sizing_mode="stretch_width", min_width=250,
                      y_axis_label=profiles.fig_u.yaxis[0].axis_label,
                      extra_y_ranges={Y_STAR: profiles.y_star})
        self.fig_u = figure(title="Velocity, log scale", x_axis_label="u* (log)", **common)
        self.fig_rate = figure(title="Shear rate, log scale", x_axis_label="|γ̇*| (log)",
                               **common)
        for fig, col in ((self.fig_u, "u"), (self.fig_rate, "rate")):
            for name in ("static", "creep"):
                fig.hstrip(y0="y0", y1="y1", source=profiles.regions[name], line_alpha=0.0,
                           level="underlay", y_range_name=Y_STAR, **MARK_STYLES[name]["fill"])
            fig.hspan(y="y", source=profiles.edges, line_color=COLORS["ref"],
                      line_dash="dotdash", line_width=1.5, y_range_name=Y_STAR)
            local = fig.line(col, "y", source=self.log_local, color=COLORS["main"],
                             line_width=1.5, legend_label="local μ(I)",
                             **_LOCAL_STYLE["nonlocal"])
            ngf = fig.line(col, "y", source=self.log_nonlocal, color=NONLOCAL_COLOR,
                           line_width=2.5, legend_label="nonlocal (NGF)")
            fig.add_tools(HoverTool(renderers=[local, ngf], mode="hline", tooltips=[
                ("y", "@y{0.0000}"), (col, f"@{col}{{0.000e}}")]))
            fig.legend.location = "top_left"
            fig.legend.background_fill_alpha = 0.75
            fig.legend.label_text_font_size = "9pt"
        self.creep_label = Label(x=10, y=10, x_units="screen", y_units="screen", text="",
                                 text_font_size="10pt", text_color=NONLOCAL_COLOR,
                                 background_fill_color="white", background_fill_alpha=0.8,
                                 name="creep_label")
        self.fig_u.add_layout(self.creep_label)
        self.figures = [self.fig_u, self.fig_rate]

    def _style(self, mode: str) -> None:
        """Local lines solid (local model) or dashed and paler under the nonlocal ones."""
        if mode == self._mode:
            return
        self._mode = mode
        for renderer in self.profiles.lines.values():
            renderer.glyph.update(**_LOCAL_STYLE[mode])
        for line in self.lines.values():
            line.visible = mode == "nonlocal"
        self.u_item.visible = mode == "nonlocal"
        self.local_item.label = (self._local_label if mode == "local"
                                 else {"value": "local μ(I) (reference)"})

    def show(self, solution) -> None:
        """Draw ``solution``'s nonlocal profile (hidden in the local model)."""
        if solution.profile is None:
            return
        y_label = self.profiles.fig_u.yaxis[0].axis_label  # the profiles' axes (SI or not)
        for fig, x_label in ((self.fig_u, f"{self.profiles.fig_u.xaxis[0].axis_label} (log)"),
                             (self.fig_rate, "|γ̇*| (log)")):
            if fig.yaxis[0].axis_label != y_label:
                fig.yaxis[0].axis_label = y_label
            if fig.xaxis[0].axis_label != x_label:
                fig.xaxis[0].axis_label = x_label
        if not _nonlocal(solution):
            self._style("local")
            return
        self._style("nonlocal")
        p, r = solution.nonlocal_profile, solution.result
        self.source.data = {k: np.asarray(p[k], dtype=float)
                            for k in ("y", "u", "phi", "mu", "I")}
        ys, us = self.profiles.y_scale, self.profiles.u_scale  # y*, u* -> the axes' units
        self.log_local.data = {"y": np.asarray(r.y) * ys, "u": clipped(np.asarray(r.u) * us),
                               "rate": clipped(r.gamma_dot)}
        self.log_nonlocal.data = {"y": np.asarray(p["y"]) * ys,
                                  "u": clipped(np.asarray(p["u"]) * us),
                                  "rate": clipped(p["gamma_dot"])}
        creep = getattr(solution.nonlocal_result, "creep_length", 0.0)
        self.creep_label.text = f"creep length ℓ = {creep:.3g} d" if creep > 0 else ""


class NonlocalBetaView(BetaView):
    """The β view of the channel, with the NGF flow threshold β_c(Λ) beside √(2μs).

    Adds a line at β_c(Λ) of the current Λ on both β figures (nonlocal model only) and a
    third figure: β_c against Λ (log axis) for the current A and form, the local √(2μs)
    and the current (Λ, β).
    """

    note = ("Nonlocal model: the channel flows only above β_c(Λ), which lies above the local "
            "threshold √(2μs) and falls to it as the channel widens (Kamrin & Henann 2015).")

    def __init__(self, state=None, Lambda_range=(1.0, 1000.0), n_Lambda: int = 61,
                 **kwargs) -> None:
        super().__init__(state, **kwargs)
        self.Lambda_grid = np.geomspace(*Lambda_range, n_Lambda)
        self._threshold_key = None
        self.threshold_spans = []
        for fig in (self.fig_umax, self.fig_plug):
            span = Span(location=1.0, dimension="height", line_color=NONLOCAL_COLOR,
                        line_dash="dashed", line_width=2.5, visible=False)
            fig.add_layout(span)
            self.threshold_spans.append(span)
        self.threshold_label = Label(x=1.0, y=30, y_units="screen", text=" NGF β_c(Λ)",
                                     text_font_size="9pt", text_color=NONLOCAL_COLOR,
                                     visible=False)
        self.fig_plug.add_layout(self.threshold_label)
        self.fig_threshold = figure(
            title="Flow threshold β_c(Λ): nonlocal vs local", x_axis_type="log",
            x_axis_label="Λ = H/d", y_axis_label="β_c", x_range=Range1d(*Lambda_range),
            y_range=Range1d(self.beta[0], self.beta[-1], name="beta_threshold_range"),
            height=self.fig_umax.height, sizing_mode="stretch_width", min_width=300,
            tools=TOOLS)
        self.threshold = ColumnDataSource(data={"Lambda": [], "beta_c": []},
                                          name="beta_threshold")
        self.threshold_point = ColumnDataSource(data={"Lambda": [], "beta": []},
                                                name="beta_threshold_point")
        self.threshold_line = self.fig_threshold.line(
            "Lambda", "beta_c", source=self.threshold, color=NONLOCAL_COLOR, line_width=2.5,
            legend_label="NGF β_c(Λ): flows above")
        self.local_threshold = ColumnDataSource(data={"Lambda": [], "beta_c": []},
                                                name="beta_threshold_local")
        self.fig_threshold.line("Lambda", "beta_c", source=self.local_threshold,
                                color=COLORS["main"], line_width=2, line_dash="dashed",
                                legend_label="local √(2μs)")
        self.fig_threshold.scatter("Lambda", "beta", source=self.threshold_point, size=12,
                                   marker="circle_cross", fill_color=COLORS["flag"],
                                   line_color="white", line_width=2, legend_label="current (Λ, β)")
        self.fig_threshold.add_tools(HoverTool(renderers=[self.threshold_line], mode="vline",
                                               tooltips=[("Λ", "@Lambda{0.0}"),
                                                         ("β_c", "@beta_c{0.0000}")]))
        self.fig_threshold.legend.location = "top_right"
        self.fig_threshold.legend.label_text_font_size = "9pt"
        self.figures = [*self.figures, self.fig_threshold]

    def _set_threshold_range(self, beta: float, local: float, curve: bool) -> None:
        """β axis of the threshold figure: the β slider's range, widened to the lines and β.

        Set here rather than by a Bokeh DataRange1d, which BokehJS refits during the paint
        that follows each move of the point and then paints the figure again; this range
        only changes when β leaves it or the curves change.
        """
        values = [self.beta[0], self.beta[-1], local, beta]
        if curve:
            beta_c = np.asarray(self.threshold.data["beta_c"], dtype=float)
            values += list(beta_c[np.isfinite(beta_c)])
        lo, hi = min(values), max(values)
        pad = 0.05 * (hi - lo)
        set_changed(self.fig_threshold.y_range, start=lo - pad, end=hi + pad,
                    reset_start=lo - pad, reset_end=hi + pad)

    def refresh_threshold(self, A: float, form: str, rheology: core.Rheology) -> None:
        """Recompute β_c(Λ) over the Λ grid (no-op when A, the form and μs stay)."""
        key = (A, form, rheology.mu_s)
        if key == self._threshold_key:
            return
        self._threshold_key = key
        beta_c = [core.nonlocal_flow_threshold(L, rheology, A, form) for L in self.Lambda_grid]
        self.threshold.data = {"Lambda": self.Lambda_grid, "beta_c": np.array(beta_c)}

    def show(self, solution, rheology: core.Rheology) -> None:
        """The local β view, and in the nonlocal model β_c(Λ) at the current Λ and over Λ."""
        super().show(solution, rheology)
        params = solution.parameters
        local = [math.sqrt(2.0 * rheology.mu_s)] * 2
        if list(self.local_threshold.data["beta_c"]) != local:
            self.local_threshold.data = {"Lambda": self.Lambda_grid[[0, -1]], "beta_c": local}
        self.threshold_point.data = {"Lambda": [params["Lambda"]], "beta": [params["beta"]]}
        nr = solution.nonlocal_result
        shown = nr is not None
        self.threshold_line.visible = self.threshold_label.visible = shown
        for span in self.threshold_spans:
            span.visible = shown
        if shown:
            self.refresh_threshold(params["A"], params["form"], rheology)
        self._set_threshold_range(params["beta"], local[0], shown)
        if not shown:
            return
        for span in self.threshold_spans:
            span.location = nr.flow_threshold
        self.threshold_label.x = nr.flow_threshold


class NonlocalFlowRuleView(FlowRuleView):
    """The incline's flow-rule view with the NGF h_stop(θ), its Fr(h/d) and Fr(h/h_stop).

    In the nonlocal model: the NGF h_stop(θ)/d beside Pouliquen's on the (θ, h/d) plane,
    the NGF Froude number against h/d at the current slope, and a third figure, the flow
    rule Fr against h/h_stop: Pouliquen's Fr = β h/h_stop (each with its own h_stop).
    """

    #: Nodes of each solve of the NGF Froude curve: Fr within 2e-4 (relative) of n = 401's
    #: for 3 ≤ h/d ≤ 60 at 25°, invisible on the plot, at a quarter of the cost per slider move.
    CURVE_NODES = 101
    note = FlowRuleView.note + (" Switch the model to nonlocal (NGF): its layers thinner "
                                "than h_stop(θ) = (π/2) A d/√(tan θ − μs) stop.")

    def __init__(self, state=None, n_ngf: int = 60, **kwargs) -> None:
        super().__init__(state, **kwargs)
        self.ngf_Lambda = np.linspace(self.Lambda[0], self.Lambda[-1], n_ngf)
        self._ngf_key = self._ngf_h_stop_key = None
        self.ngf_fr = ColumnDataSource(data={"Lambda": [], "Fr": [], "x": []},
                                       name="flow_rule_ngf")
        self.ngf_h_stop = ColumnDataSource(data={"theta": [], "h_stop": []},
                                           name="flow_rule_ngf_h_stop")
        kw = dict(color=NONLOCAL_COLOR, line_width=2.5, visible=False)
        self.ngf_lines = [
            self.fig_fr.line("Lambda", "Fr", source=self.ngf_fr, **kw,
                             legend_label="nonlocal (NGF), same θ"),
            self.fig_phase.line("theta", "h_stop", source=self.ngf_h_stop, **kw,
                                legend_label="NGF h_stop(θ)/d")]
        self.fig_rule = figure(
            title="Flow rule: Fr vs h/h_stop (each with its own h_stop)",
            x_axis_label="h/h_stop(θ)", y_axis_label="Fr = ū/√(g h cos θ)",
            x_range=Range1d(0.0, 12.0), height=self.fig_fr.height, sizing_mode="stretch_width",
            min_width=300, tools=TOOLS)
        x = np.linspace(0.0, 12.0, 2)
        self.fig_rule.line(x, self.RULE.beta * x, color=COLORS["second"], line_dash="dashed",
                           line_width=2.5,
                           legend_label=f"Pouliquen (1999): Fr = {self.RULE.beta:g} h/h_stop")
        self.ngf_lines.append(self.fig_rule.line("x", "Fr", source=self.ngf_fr, **kw,
                                                 legend_label="NGF at the current θ"))
        self.rule_point = ColumnDataSource(data={"x": [], "Fr": []}, name="flow_rule_ngf_point")
        self.fig_rule.scatter("x", "Fr", source=self.rule_point, size=12, marker="circle_cross",
                              fill_color=COLORS["flag"], line_color="white", line_width=2,
                              legend_label="current state (NGF)")
        self.rule_note = Label(x=10, y=28, x_units="screen", y_units="screen",
                               text="local μ(I) has no h_stop: switch to the nonlocal model",
                               text_font_size="10pt", text_color="#333333",
                               background_fill_color="white", background_fill_alpha=0.8)
        self.fig_rule.add_layout(self.rule_note)
        self.fig_rule.legend.location = "top_left"
        self.fig_rule.legend.label_text_font_size = "9pt"
        self.figures = [*self.figures, self.fig_rule]

    def refresh_ngf(self, theta: float, A: float, form: str, rheology: core.Rheology) -> float:
        """Recompute the NGF curves (no-op when unchanged); return h_stop(θ)/d of NGF."""
        has_threshold = core.NGF_FORMS[form].has_threshold
        key = (A, form, rheology.mu_s)
        if key != self._ngf_h_stop_key:
            self._ngf_h_stop_key = key
            theta_grid = self.h_stop_curve.data["theta"]
            h = (core.h_stop(theta_grid, rheology, A) if has_threshold
                 else np.full(len(theta_grid), np.nan))
            self.ngf_h_stop.data = {"theta": theta_grid,
                                    "h_stop": np.where(np.isfinite(h), h, np.nan)}
        h_stop = float(core.h_stop(theta, rheology, A)) if has_threshold else 0.0
        key = (theta, A, form, rheology)
        if key != self._ngf_key:
            self._ngf_key = key
            fr = np.array([core.nonlocal_inclined_plane(theta, L, rheology, A, form,
                                                        n=self.CURVE_NODES).froude
                           for L in self.ngf_Lambda])
            x = (self.ngf_Lambda / h_stop if 0.0 < h_stop < math.inf
                 else np.full(fr.shape, np.nan))
            self.ngf_fr.data = {"Lambda": self.ngf_Lambda, "Fr": fr, "x": x}
        return h_stop

    def show(self, solution, rheology: core.Rheology) -> None:
        """The local flow rules, and in the nonlocal model the NGF curves and point."""
        super().show(solution, rheology)
        nr = solution.nonlocal_result
        for line in self.ngf_lines:
            line.visible = nr is not None
        if nr is None:
            self.rule_point.data = {"x": [], "Fr": []}
            self.rule_note.text = "local μ(I) has no h_stop: switch to the nonlocal model"
            return
        params = solution.parameters
        h_stop = self.refresh_ngf(params["theta"], params["A"], params["form"], rheology)
        if 0.0 < h_stop < math.inf:
            self.rule_point.data = {"x": [params["Lambda"] / h_stop], "Fr": [nr.froude]}
            self.rule_note.text = f"NGF h_stop = {h_stop:.3g} d at θ = {params['theta']:.4g}°"
        else:
            self.rule_point.data = {"x": [], "Fr": []}
            self.rule_note.text = ("θ ≤ θs: no layer flows" if h_stop == math.inf
                                   else f"form {params['form']} has no h_stop")
