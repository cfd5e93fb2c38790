"""Bokeh figures of the explorer; built once, then updated in place.

Every figure reads a :class:`bokeh.models.ColumnDataSource` that ``update``
methods overwrite (``source.data = ...``) and annotations whose properties they
change: a slider move never creates a figure or a renderer. The sources carry
Bokeh ``name`` values (``"profile"``, ``"map_point"``, ...) so that tests and the
latency benchmark can find them in the browser.

Palette: Okabe & Ito (Bokeh's ``Colorblind``), safe for the common colour-vision
deficiencies; images use Cividis.
"""

from __future__ import annotations

import math

import contourpy
import numpy as np
from bokeh.layouts import gridplot
from bokeh.models import (
    BoxAnnotation,
    ColorBar,
    ColumnDataSource,
    HoverTool,
    Label,
    LogColorMapper,
    Range1d,
    Span,
    Title,
)
from bokeh.palettes import Cividis256, Colorblind8
from bokeh.plotting import figure

import muI_core as core

__all__ = ["ProfileFigures", "RegimeMap", "BetaView", "COLORS"]

#: Okabe-Ito colours by role.
COLORS = {
    "main": Colorblind8[0],  # blue
    "second": Colorblind8[1],  # orange
    "flag": Colorblind8[5],  # vermillion
    "ref": Colorblind8[7],  # black
    "green": Colorblind8[3],  # bluish green
    "sky": Colorblind8[4],
    "purple": Colorblind8[6],
}
STATIC_FILL = "#999999"
PLUG_FILL = Colorblind8[4]

TOOLS = "pan,wheel_zoom,box_zoom,reset,save"

_PROFILE_COLUMNS = ("y", "u", "phi", "mu", "I", "u_linear", "phi_flagged")


def _empty_profile() -> dict[str, list]:
    return {k: [] for k in _PROFILE_COLUMNS}


def _contour_generator(x_log: np.ndarray, y_log: np.ndarray, z: np.ndarray):
    """A contourpy generator over a log-spaced grid, in log10 coordinates.

    In log10 coordinates the grid is uniform, so contourpy's linear interpolation
    between nodes is the right one.
    """
    return contourpy.contour_generator(x_log, y_log, z, name="serial")


def _contour_lines(gen, level: float) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Isolines ``z = level`` of a :func:`_contour_generator`, as lists of xs and ys."""
    xs, ys = [], []
    for line in gen.lines(level):
        if len(line) >= 2:
            xs.append(10.0 ** line[:, 0])
            ys.append(10.0 ** line[:, 1])
    return xs, ys


class ProfileFigures:
    """u*(y*), Φ(y*), μ(y*) and I(y*) side by side, sharing the y* axis.

    Marks: the static bed (plane shear) or the plug (Poiseuille) shaded on every
    panel, the yield line(s) y_c, μs and μ2 reference lines, Φmax and the 2 %
    band, and the linearised (Bingham) velocity profile for Poiseuille.
    """

    def __init__(self, height: int = 340) -> None:
        self.source = ColumnDataSource(data=_empty_profile(), name="profile")
        self.y_range = Range1d(0.0, 1.0, bounds=(0.0, 1.0), name="profile_y_range")
        common = dict(y_range=self.y_range, height=height, tools=TOOLS,
                      sizing_mode="stretch_width", min_width=200, y_axis_label="y* = y/H")
        self.fig_u = figure(title="Velocity", x_axis_label="u* = u/U0", **common)
        self.fig_phi = figure(title="Packing fraction", x_axis_label="Φ", **common)
        self.fig_mu = figure(title="Friction (stress ratio)", x_axis_label="μ = |τ|/P", **common)
        self.fig_I = figure(title="Inertial number", x_axis_label="I", **common)
        self.figures = [self.fig_u, self.fig_phi, self.fig_mu, self.fig_I]
        src = self.source
        line = dict(source=src, line_width=2.5)
        self.u_line = self.fig_u.line("u", "y", color=COLORS["main"], legend_label="μ(I) law",
                                      **line)
        self.u_linear_line = self.fig_u.line(
            "u_linear", "y", color=COLORS["second"], line_dash="dashed",
            legend_label="linearised (Bingham)", **line)
        self.fig_phi.line("phi", "y", color=COLORS["main"], **line)
        self.phi_flag_line = self.fig_phi.scatter(
            "phi_flagged", "y", source=src, color=COLORS["flag"], size=4,
            legend_label="> 2 % off Φmax")
        self.fig_mu.line("mu", "y", color=COLORS["main"], **line)
        self.fig_I.line("I", "y", color=COLORS["main"], **line)
        for fig, col, sym in ((self.fig_u, "u", "u*"), (self.fig_phi, "phi", "Φ"),
                              (self.fig_mu, "mu", "μ"), (self.fig_I, "I", "I")):
            fig.add_tools(HoverTool(tooltips=[("y*", "@y{0.0000}"), (sym, f"@{col}{{0.0000}}")],
                                    mode="hline", renderers=[fig.renderers[0]]))
        self.fig_u.add_tools(HoverTool(tooltips=[("y*", "@y{0.0000}"),
                                                 ("u* linearised", "@u_linear{0.0000}")],
                                       mode="hline", renderers=[self.u_linear_line]))
        # Regime marks, one set per panel.
        self.static_beds, self.plugs, self.yield_lines, self.yield_lines_top = [], [], [], []
        for fig in self.figures:
            bed = BoxAnnotation(bottom=0.0, top=0.0, fill_color=STATIC_FILL, fill_alpha=0.3,
                                line_alpha=0, visible=False)
            plug = BoxAnnotation(bottom=0.4, top=0.6, fill_color=PLUG_FILL, fill_alpha=0.25,
                                 line_alpha=0, visible=False)
            yc = Span(location=0.0, dimension="width", line_color=COLORS["ref"],
                      line_dash="dotdash", line_width=1.5, visible=False)
            yc_top = Span(location=1.0, dimension="width", line_color=COLORS["ref"],
                          line_dash="dotdash", line_width=1.5, visible=False)
            fig.add_layout(bed)
            fig.add_layout(plug)
            fig.add_layout(yc)
            fig.add_layout(yc_top)
            self.static_beds.append(bed)
            self.plugs.append(plug)
            self.yield_lines.append(yc)
            self.yield_lines_top.append(yc_top)
        self.region_label = Label(x=10, x_units="screen", y=0.0, text="", text_font_size="11pt",
                                  text_color="#333333", background_fill_color="white",
                                  background_fill_alpha=0.7, name="region_label")
        self.yc_label = Label(x=10, x_units="screen", y=0.0, y_offset=4, text="",
                              text_font_size="10pt", text_color=COLORS["ref"], name="yc_label")
        self.fig_u.add_layout(self.region_label)
        self.fig_u.add_layout(self.yc_label)
        self.mu_s_span = Span(location=0.0, dimension="height", line_color=COLORS["green"],
                              line_dash="dashed", line_width=2)
        self.mu_2_span = Span(location=0.0, dimension="height", line_color=COLORS["purple"],
                              line_dash="dashed", line_width=2)
        self.fig_mu.add_layout(self.mu_s_span)
        self.fig_mu.add_layout(self.mu_2_span)
        self.mu_labels = [Label(x=0, y=5, y_units="screen", text="μs", text_color=COLORS["green"],
                                text_font_size="10pt"),
                          Label(x=0, y=5, y_units="screen", text="μ₂",
                                text_color=COLORS["purple"], text_font_size="10pt")]
        for lab in self.mu_labels:
            self.fig_mu.add_layout(lab)
        self.phi_max_span = Span(location=0.6, dimension="height", line_color=COLORS["ref"],
                                 line_dash="dashed")
        self.phi_tol_span = Span(location=0.588, dimension="height", line_color=COLORS["flag"],
                                 line_dash="dotted", line_width=1.5)
        self.fig_phi.add_layout(self.phi_max_span)
        self.fig_phi.add_layout(self.phi_tol_span)
        for fig in self.figures:
            fig.xaxis.ticker.desired_num_ticks = 4
            if fig.legend:
                fig.legend.location = "bottom_right"
                fig.legend.background_fill_alpha = 0.7
                fig.legend.label_text_font_size = "9pt"
        self.fig_phi.legend.location = "top_left"
        self.u_linear_item = next(item for item in self.fig_u.legend.items
                                  if self.u_linear_line in item.renderers)
        # x ranges that always include the reference lines (μs, μ2, Φmax and its 2 % band).
        self.fig_phi.x_range = Range1d(0.58, 0.605, name="phi_range")
        self.fig_mu.x_range = Range1d(0.0, 1.0, name="mu_range")
        self.layout = gridplot([self.figures], toolbar_location="right", merge_tools=True,
                               sizing_mode="stretch_width")

    def update(self, solution, rheology: core.Rheology | None) -> None:
        """Show ``solution`` (a :class:`app.state.Solution`); keep the old data if it has none."""
        if solution.profile is None:
            return
        self.source.data = {k: np.asarray(solution.profile[k], dtype=float)
                            for k in _PROFILE_COLUMNS}
        res = solution.result
        shear = solution.configuration == "plane_shear"
        self.fig_u.xaxis.axis_label = "u* = u/U0" if shear else "u* = u/√(−K H/ρs)"
        self.u_linear_line.visible = not shear
        self.u_linear_item.visible = not shear
        # Legends where the curves are not: plane shear profiles leave the lower
        # right (u) / lower left (Φ) empty, channel profiles the centre left.
        self.fig_u.legend.location = "bottom_right" if shear else "center_left"
        self.fig_phi.legend.location = "bottom_left" if shear else "center_left"
        y_c = float(res.y_c)
        localized = shear and res.regime == "localized"
        sheared_channel = (not shear) and res.regime == "sheared"
        for bed, plug, yc, yc_top in zip(self.static_beds, self.plugs, self.yield_lines,
                                         self.yield_lines_top, strict=True):
            bed.update(top=y_c, visible=localized)
            if shear:
                plug.visible = False
            else:
                # A static channel is "all plug": shade the whole width.
                plug.update(bottom=y_c, top=1.0 - y_c, visible=True)
            yc.update(location=y_c, visible=localized or sheared_channel)
            yc_top.update(location=1.0 - y_c, visible=sheared_channel)
        if localized:
            self.region_label.update(y=y_c / 2, text="static bed")
            self.yc_label.update(y=y_c, text=f"y_c = {y_c:.3f}")
        elif shear:
            self.region_label.update(y=0.9, text="whole gap sheared")
            self.yc_label.update(text="")
        elif sheared_channel:
            self.region_label.update(y=0.5 + 0.5 * (0.5 - y_c), text="plug")
            self.yc_label.update(y=y_c, text=f"yield y* = {y_c:.3f}")
        else:
            self.region_label.update(y=0.75, text="static channel")
            self.yc_label.update(text="")
        if rheology is not None:
            phi, mu = solution.profile["phi"], solution.profile["mu"]
            lo = min(float(np.min(phi)), 0.975 * rheology.phi_max)
            hi = max(float(np.max(phi)), rheology.phi_max)
            pad = 0.04 * (hi - lo)
            self.fig_phi.x_range.update(start=lo - pad, end=hi + pad)
            lo = min(float(np.min(mu)), rheology.mu_s)
            hi = max(float(np.max(mu)), rheology.mu_2)
            pad = 0.05 * (hi - lo)
            self.fig_mu.x_range.update(start=lo - pad, end=hi + 2 * pad)
            self.mu_s_span.location = rheology.mu_s
            self.mu_2_span.location = rheology.mu_2
            self.mu_labels[0].x = rheology.mu_s
            self.mu_labels[1].x = rheology.mu_2
            self.phi_max_span.location = rheology.phi_max
            self.phi_tol_span.location = rheology.phi_max * 0.98


class RegimeMap:
    """Λ_critical over (α, ε), log–log, with its isolines, the fitted law and its error.

    ``refresh(rheology)`` recomputes the image (only when the rheology changes);
    ``update(alpha, epsilon, Lambda)`` moves the current point and redraws the
    isoline Λ_critical = Λ, the boundary between whole-gap and localised flow.
    """

    LEVELS = (1.0, 2.0, 4.0, 8.0, 16.0)
    ERROR_LEVELS = (0.01, 0.02, 0.05, 0.1, 0.2)
    A_FIT = 2.2

    def __init__(self, n: int = 256, alpha_range=(1e-3, 1.0), epsilon_range=(1e-4, 1.0),
                 height: int = 430) -> None:
        self.n = n
        self.alpha = np.logspace(math.log10(alpha_range[0]), math.log10(alpha_range[1]), n)
        self.epsilon = np.logspace(math.log10(epsilon_range[0]), math.log10(epsilon_range[1]), n)
        self.log_alpha, self.log_epsilon = np.log10(self.alpha), np.log10(self.epsilon)
        self._rheology: core.Rheology | None = None
        self._lc = None
        x_range = Range1d(*alpha_range, bounds=alpha_range)
        y_range = Range1d(*epsilon_range, bounds=epsilon_range)
        common = dict(x_axis_type="log", y_axis_type="log", x_range=x_range, y_range=y_range,
                      height=height, sizing_mode="stretch_width", min_width=300, tools=TOOLS,
                      x_axis_label="α = U0/√(P0/ρs)", y_axis_label="ε = ρ g d/P0")
        self.fig_map = figure(title="Λ_critical(α, ε): click to set α, ε", **common)
        self.fig_map.add_layout(Title(text="red: Λ_critical = Λ; localised above, whole gap below",
                                      text_font_size="9pt", text_font_style="italic"), "above")
        self.fig_err = figure(title="Relative error of Λ ≈ 2.2 √(α/ε) (paper Eq. 22)", **common)
        self.image_source = ColumnDataSource(
            data={"image": [np.zeros((2, 2))], "x": [alpha_range[0]], "y": [epsilon_range[0]],
                  "dw": [alpha_range[1] - alpha_range[0]],
                  "dh": [epsilon_range[1] - epsilon_range[0]]}, name="map_image")
        self.error_source = ColumnDataSource(data=dict(self.image_source.data), name="map_error")
        self.lc_mapper = LogColorMapper(palette=Cividis256, low=0.1, high=300)
        self.err_mapper = LogColorMapper(palette=Cividis256, low=1e-3, high=1.0)
        img = self.fig_map.image(image="image", x="x", y="y", dw="dw", dh="dh",
                                 source=self.image_source, color_mapper=self.lc_mapper)
        err_img = self.fig_err.image(image="image", x="x", y="y", dw="dw", dh="dh",
                                     source=self.error_source, color_mapper=self.err_mapper)
        self.fig_map.add_layout(ColorBar(color_mapper=self.lc_mapper, title="Λ_critical",
                                         width=12), "right")
        self.fig_err.add_layout(ColorBar(color_mapper=self.err_mapper, title="|error|",
                                         width=12), "right")
        self.fig_map.add_tools(HoverTool(renderers=[img], tooltips=[
            ("α", "$x{0.0000}"), ("ε", "$y{0.00000}"), ("Λ_critical", "@image{0.000}")]))
        self.fig_err.add_tools(HoverTool(renderers=[err_img], tooltips=[
            ("α", "$x{0.0000}"), ("ε", "$y{0.00000}"), ("relative error", "@image{0.0%}")]))
        self.iso_source = ColumnDataSource(data={"xs": [], "ys": [], "level": []},
                                           name="map_isolines")
        self.iso_labels = ColumnDataSource(data={"x": [], "y": [], "text": []})
        self.approx_source = ColumnDataSource(data={"xs": [], "ys": [], "level": []},
                                              name="map_approx")
        self.err_iso_source = ColumnDataSource(data={"xs": [], "ys": [], "level": []})
        self.err_labels = ColumnDataSource(data={"x": [], "y": [], "text": []})
        self.boundary_source = ColumnDataSource(data={"xs": [], "ys": []}, name="map_boundary")
        self.point_source = ColumnDataSource(data={"alpha": [], "epsilon": [], "Lc": []},
                                             name="map_point")
        self.fig_map.multi_line("xs", "ys", source=self.iso_source, color="white", line_width=1.5,
                                legend_label="exact isolines 1, 2, 4, 8, 16")
        self.fig_map.text("x", "y", "text", source=self.iso_labels, text_color="white",
                          text_font_size="10pt", text_baseline="bottom")
        self.fig_map.multi_line("xs", "ys", source=self.approx_source, color=COLORS["second"],
                                line_dash="dashed", line_width=1.5,
                                legend_label="2.2 √(α/ε) (Eq. 22)")
        self.fig_map.multi_line("xs", "ys", source=self.boundary_source, color=COLORS["flag"],
                                line_width=3.5, legend_label="Λ_critical = Λ: full | localised")
        for fig in (self.fig_map, self.fig_err):
            pt = fig.scatter("alpha", "epsilon", source=self.point_source, size=13,
                             marker="circle_cross", fill_color=COLORS["flag"],
                             line_color="white", line_width=2, legend_label="current (α, ε)")
            fig.add_tools(HoverTool(renderers=[pt], tooltips=[
                ("α", "@alpha{0.0000}"), ("ε", "@epsilon{0.00000}"), ("Λ_critical", "@Lc")]))
            fig.legend.location = "top_left"
        self.fig_err.multi_line("xs", "ys", source=self.err_iso_source, color="white",
                                line_width=1.5, legend_label="1, 2, 5, 10, 20 %")
        self.fig_err.text("x", "y", "text", source=self.err_labels, text_color="white",
                          text_font_size="10pt", text_baseline="bottom")
        for fig in (self.fig_map, self.fig_err):
            # Legend under the map (it would hide isolines inside), in a dark box so
            # that the white isoline samples stay visible.
            legend = fig.legend[0]
            fig.center.remove(legend)
            fig.add_layout(legend, "below")
            legend.update(background_fill_color="#333333", background_fill_alpha=1.0,
                          label_text_color="white", label_text_font_size="9pt",
                          border_line_alpha=0, ncols=2, location="center")
        self.layout = gridplot([[self.fig_map, self.fig_err]], toolbar_location="right",
                               merge_tools=True, sizing_mode="stretch_width")

    @staticmethod
    def _labels(xs, ys, texts) -> dict[str, list]:
        out = {"x": [], "y": [], "text": []}
        for x, y, t in zip(xs, ys, texts, strict=True):
            k = len(x) // 3
            out["x"].append(float(x[k]))
            out["y"].append(float(y[k]))
            out["text"].append(t)
        return out

    def refresh(self, rheology: core.Rheology) -> None:
        """Recompute the map for ``rheology`` (no-op when unchanged)."""
        if rheology == self._rheology:
            return
        self._rheology = rheology
        A, E = np.meshgrid(self.alpha, self.epsilon)
        with np.errstate(all="ignore"):
            lc = np.asarray(core.lambda_critical(A, E, rheology), dtype=float)
            approx = self.A_FIT * np.sqrt(A / E)
            err = np.abs(approx - lc) / lc
        self._lc = lc
        self._lc_contours = _contour_generator(self.log_alpha, self.log_epsilon, lc)
        err_contours = _contour_generator(self.log_alpha, self.log_epsilon, np.nan_to_num(err))
        geometry = {"x": [self.alpha[0]], "y": [self.epsilon[0]],
                    "dw": [self.alpha[-1] - self.alpha[0]],
                    "dh": [self.epsilon[-1] - self.epsilon[0]]}
        self.image_source.data = {"image": [lc], **geometry}
        self.error_source.data = {"image": [err], **geometry}
        finite = lc[np.isfinite(lc)]
        if finite.size:
            self.lc_mapper.update(low=float(finite.min()), high=float(finite.max()))
        xs, ys, levels, texts = [], [], [], []
        for level in self.LEVELS:
            lx, ly = _contour_lines(self._lc_contours, level)
            xs += lx
            ys += ly
            levels += [level] * len(lx)
            texts += [f"{level:g}"] * len(lx)
        self.iso_source.data = {"xs": xs, "ys": ys, "level": levels}
        self.iso_labels.data = self._labels(xs, ys, texts)
        # Fitted law: Λ = A √(α/ε) is the straight line ε = α (A/Λ)² in log-log.
        a = np.array([self.alpha[0], self.alpha[-1]])
        self.approx_source.data = {"xs": [a] * len(self.LEVELS),
                                   "ys": [a * (self.A_FIT / L) ** 2 for L in self.LEVELS],
                                   "level": list(self.LEVELS)}
        xs, ys, texts = [], [], []
        for level in self.ERROR_LEVELS:
            lx, ly = _contour_lines(err_contours, level)
            xs += lx
            ys += ly
            texts += [f"{level:.0%}"] * len(lx)
        self.err_iso_source.data = {"xs": xs, "ys": ys, "level": [0] * len(xs)}
        self.err_labels.data = self._labels(xs, ys, texts)
        self._boundary_lambda = None

    def update(self, alpha: float, epsilon: float, Lambda: float,
               Lambda_critical: float) -> None:
        """Mark the current (α, ε) and draw the isoline Λ_critical = Λ.

        Sources are only written when their content changes, so that moving Λ
        does not redraw the error map at all.
        """
        point = (alpha, epsilon, Lambda_critical)
        if point != getattr(self, "_point", None):
            self._point = point
            self.point_source.data = {"alpha": [alpha], "epsilon": [epsilon],
                                      "Lc": [Lambda_critical]}
        if self._lc is None or getattr(self, "_boundary_lambda", None) == Lambda:
            return
        self._boundary_lambda = Lambda
        xs, ys = _contour_lines(self._lc_contours, Lambda)
        self.boundary_source.data = {"xs": xs, "ys": ys}


class BetaView:
    """Poiseuille: u*_max(β) for both laws and the plug half-width vs β.

    The flow window [√(2μs), √(2μ2)) of the full law is shaded; the current β is a
    vertical line. ``refresh(Lambda, rheology)`` recomputes the curves.
    """

    def __init__(self, beta_range=(0.6, 1.6), n: int = 241, height: int = 300) -> None:
        self.beta = np.linspace(beta_range[0], beta_range[1], n)
        self._key = None
        common = dict(height=height, sizing_mode="stretch_width", min_width=300, tools=TOOLS,
                      x_axis_label="β = √(−K H/P0)", x_range=Range1d(*beta_range))
        self.fig_umax = figure(title="Maximum velocity u*_max(β)", y_axis_label="u*_max",
                               **common)
        self.fig_plug = figure(title="Plug half-width vs β", y_axis_label="plug half-width / H",
                               **common)
        self.fig_plug.x_range = self.fig_umax.x_range
        self.source = ColumnDataSource(data={"beta": [], "u_full": [], "u_linear": [],
                                             "plug_full": [], "plug_linear": []},
                                       name="beta_curves")
        kw = dict(source=self.source, line_width=2.5)
        r1 = self.fig_umax.line("beta", "u_full", color=COLORS["main"],
                                legend_label="full law (Eq. 28)", **kw)
        r2 = self.fig_umax.line("beta", "u_linear", color=COLORS["second"], line_dash="dashed",
                                legend_label="linearised (Eq. 30, sign fixed)", **kw)
        r3 = self.fig_plug.line("beta", "plug_linear", color=COLORS["second"], line_dash="dashed",
                                legend_label="simplified law μs/β² (no upper bound)", **kw)
        r4 = self.fig_plug.line("beta", "plug_full", color=COLORS["main"],
                                legend_label="full law (β < √(2μ₂))", **kw)
        for fig, rs in ((self.fig_umax, [r1, r2]), (self.fig_plug, [r3, r4])):
            fig.add_tools(HoverTool(renderers=rs, mode="vline", tooltips=[
                ("β", "@beta{0.000}"), ("u*_max full", "@u_full{0.0000}"),
                ("u*_max linearised", "@u_linear{0.0000}"),
                ("plug half-width", "@plug_linear{0.000}")]))
        self.windows, self.beta_spans = [], []
        for fig in (self.fig_umax, self.fig_plug):
            w = BoxAnnotation(left=0.87, right=1.13, fill_color=COLORS["green"], fill_alpha=0.12,
                              line_alpha=0)
            s = Span(location=1.0, dimension="height", line_color=COLORS["flag"], line_width=2.5)
            fig.add_layout(w)
            fig.add_layout(s)
            self.windows.append(w)
            self.beta_spans.append(s)
            fig.legend.location = "top_left"
            fig.legend.background_fill_alpha = 0.75
            fig.legend.label_text_font_size = "9pt"
        self.window_label = Label(x=0.88, y=10, y_units="screen", text="flow window (full law)",
                                  text_font_size="9pt", text_color=COLORS["green"])
        self.fig_plug.add_layout(self.window_label)
        self.layout = gridplot([[self.fig_umax, self.fig_plug]], toolbar_location="right",
                               merge_tools=True, sizing_mode="stretch_width")

    def refresh(self, Lambda: float, rheology: core.Rheology) -> None:
        """Recompute the β curves (no-op when Λ and the rheology are unchanged)."""
        key = (Lambda, rheology.with_law("full"))
        if key == self._key:
            return
        self._key = key
        full = rheology.with_law("full")
        linear = rheology.with_law("linear")
        beta_min, beta_max = core.poiseuille_beta_range(full)
        u_full = np.full(self.beta.shape, np.nan)
        u_lin = np.empty(self.beta.shape)
        for i, b in enumerate(self.beta):
            u_lin[i] = core.poiseuille(Lambda, float(b), linear, n=5).u_max
            if b < beta_max:
                u_full[i] = core.poiseuille(Lambda, float(b), full, n=5).u_max
        plug = np.minimum(full.mu_s / self.beta**2, 0.5)
        plug_full = np.where(self.beta < beta_max, plug, np.nan)
        self.source.data = {"beta": self.beta, "u_full": u_full, "u_linear": u_lin,
                            "plug_full": plug_full, "plug_linear": plug}
        for w in self.windows:
            w.update(left=beta_min, right=beta_max)
        self.window_label.x = beta_min + 0.01

    def update(self, beta: float) -> None:
        """Move the current-β line."""
        for s in self.beta_spans:
            s.location = beta
