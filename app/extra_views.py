"""The extra views of the configurations: panels below the profiles, one class each.

Each class is listed in its configuration's entry of :data:`app.views.VIEWS`
(``extra_views``) and has the same small interface, so the explorer builds and
updates them in a loop:

* ``name`` (a key, and the CSS class ``<name>-view`` of its pane), ``title`` (its
  heading) and ``note`` (plain words under the heading, '' for none);
* ``__init__(state)``: builds the figures once (``figures``, each standalone: the page
  lays them out), keeps the state for clicks;
* ``show(solution, rheology)``: updates the view for the current state. It is only
  called while the view is visible, and rewrites a data source only when its content
  changes (the regime map is recomputed for a new rheology, never when Λ moves).

Sources carry Bokeh ``name`` values (``"map_point"``, ``"flow_rule_bagnold"``...) for
the tests and the latency benchmark.
"""

from __future__ import annotations

import logging
import math

import contourpy
import numpy as np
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
from bokeh.palettes import Cividis256
from bokeh.plotting import figure

import muI_core as core
from app.plots import COLORS, MOVING_MARK, TOOLS

__all__ = ["RegimeMap", "BetaView", "FlowRuleView"]

log = logging.getLogger("muI_explorer")

#: The fitted prefactor of Λ_critical ≈ A √(α/ε) (paper Eq. 22), from the core.
FIT_A = core.LAMBDA_CRITICAL_FIT_A


def _fitted_law(alpha, epsilon, rheology):
    """Λ_critical ≈ 2.2 √(α/ε) (``muI_core.lambda_critical_approx``, method "fit")."""
    return core.lambda_critical_approx(alpha, epsilon, rheology, method="fit")


def _u_max_curve(Lambda: float, beta: np.ndarray, rheology: core.Rheology) -> np.ndarray:
    """u*_max over an array of β (``muI_core.poiseuille_u_max``), NaN without a steady state."""
    return core.poiseuille_u_max(Lambda, beta, rheology, no_steady_state="nan")


def _contour_generator(x_log: np.ndarray, y_log: np.ndarray, z: np.ndarray):
    """A contourpy generator over a log-spaced grid, in log10 coordinates.

    In log10 coordinates the grid is uniform, so contourpy's linear interpolation
    between nodes is the right one. A finite field strictly monotone along both axes
    (Λ_critical grows with α and falls with ε) gets :class:`_MonotoneIsolines`, the
    same lines at a fraction of the cost (the boundary is redrawn on every Λ move).
    """
    if _MonotoneIsolines.applies(z):
        return _MonotoneIsolines(x_log, y_log, z)
    return contourpy.contour_generator(x_log, y_log, z, name="serial")


class _MonotoneIsolines:
    """Isolines of a field strictly monotone along both axes of a grid, as contourpy draws them.

    Each row and each column of such a field crosses a level at most once, and the isoline
    is one monotone curve: its vertices are those crossings, linearly interpolated between
    the two nodes of the edge (contourpy's rule), ordered along x. ``lines(level)`` has
    contourpy's form: a list of (n, 2) arrays of (x, y), here none or one.

    Parameters
    ----------
    x, y : numpy.ndarray
        Node coordinates along the columns (``z[:, i]``) and the rows (``z[j, :]``).
    z : numpy.ndarray
        The field, shape (len(y), len(x)), finite and strictly monotone along both axes
        (:meth:`applies`).
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> None:
        self.x, self.y, self.z = np.asarray(x, float), np.asarray(y, float), z
        self.x_rising = bool(z[0, -1] > z[0, 0])
        self.y_rising = bool(z[-1, 0] > z[0, 0])

    @staticmethod
    def applies(z: np.ndarray) -> bool:
        """Whether ``z`` is finite and strictly monotone along each axis (one sense each)."""
        if z.ndim != 2 or min(z.shape) < 2 or not np.isfinite(z).all():
            return False
        return all(bool((d > 0).all() or (d < 0).all())
                   for d in (np.diff(z, axis=1), np.diff(z, axis=0)))

    def lines(self, level: float) -> list[np.ndarray]:
        """The isoline ``z = level``: ``[]`` or ``[array of (x, y) vertices]``."""
        z, x, y = self.z, self.x, self.y
        # Nodes at or below the level: per row a prefix (z rising along x) or a suffix,
        # whose lengths give the columns' counts too (node (j, i) is below iff i is in
        # row j's run), without a second pass over the grid.
        in_row = np.count_nonzero(z <= level, axis=1)
        start = np.sort(x.size - in_row if not self.x_rising else in_row)
        edge = np.searchsorted(start, np.arange(x.size), side="right")
        in_column = edge if not self.x_rising else y.size - edge
        # Crossings of the edges along x (one per row), then along y (one per column).
        pts = []
        for field, nodes, across, count, rising, along_x in (
                (z, x, y, in_row, self.x_rising, True),
                (z.T, y, x, in_column, self.y_rising, False)):
            first = count - 1 if rising else field.shape[1] - count - 1
            rows = np.flatnonzero((first >= 0) & (first <= field.shape[1] - 2))
            i = first[rows]
            z0, z1 = field[rows, i], field[rows, i + 1]
            at = nodes[i] + (level - z0) / (z1 - z0) * (nodes[i + 1] - nodes[i])
            pts.append((at, across[rows]) if along_x else (across[rows], at))
        px = np.concatenate([pts[0][0], pts[1][0]])
        py = np.concatenate([pts[0][1], pts[1][1]])
        if px.size < 2:
            return []
        # Along the curve x and y both grow when z grows along one axis and falls along
        # the other, else y falls as x grows.
        order = np.lexsort((py if self.x_rising != self.y_rising else -py, px))
        return [np.column_stack([px[order], py[order]])]


def _contour_lines(gen, level: float) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Isolines ``z = level`` of a :func:`_contour_generator`, as lists of xs and ys."""
    xs, ys = [], []
    for line in gen.lines(level):
        if len(line) >= 2:
            xs.append(10.0 ** line[:, 0])
            ys.append(10.0 ** line[:, 1])
    return xs, ys




class RegimeMap:
    """Plane shear: Λ_critical over (α, ε), log–log, its isolines, the fitted law, its error.

    ``refresh(rheology)`` recomputes the image (only when the rheology changes);
    ``update(alpha, epsilon, Lambda)`` moves the current point and redraws the
    isoline Λ_critical = Λ, the boundary between whole-gap and localised flow. A click
    on either map picks (α, ε) (:meth:`app.state.ExplorerState.set_map_point`).
    """

    name = "regime_map"
    title = "Regime map (plane shear)"
    note = ""
    LEVELS = (1.0, 2.0, 4.0, 8.0, 16.0)
    ERROR_LEVELS = (0.01, 0.02, 0.05, 0.1, 0.2)

    def __init__(self, state=None, n: int = 256, alpha_range=(1e-3, 1.0),
                 epsilon_range=(1e-4, 1.0), height: int = 430) -> None:
        self.state = state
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
        self.fig_err = figure(title=f"Relative error of Λ ≈ {FIT_A:g} √(α/ε) (paper Eq. 22)",
                              **common)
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
                                legend_label=f"{FIT_A:g} √(α/ε) (Eq. 22)")
        self.fig_map.multi_line("xs", "ys", source=self.boundary_source, color=COLORS["flag"],
                                line_width=3.5, legend_label="Λ_critical = Λ: full | localised",
                                level=MOVING_MARK)
        for fig in (self.fig_map, self.fig_err):
            pt = fig.scatter("alpha", "epsilon", source=self.point_source, size=13,
                             marker="circle_cross", fill_color=COLORS["flag"],
                             line_color="white", line_width=2, legend_label="current (α, ε)",
                             level=MOVING_MARK)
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
                          border_line_alpha=0, ncols=1, location="center")  # fits 390 px
        self.figures = [self.fig_map, self.fig_err]
        # A second click within Bokeh's double-tap interval arrives as a doubletap.
        for fig in (self.fig_map, self.fig_err):
            fig.on_event("tap", self.on_tap)
            fig.on_event("doubletap", self.on_tap)

    def on_tap(self, event) -> None:
        """A click on either map picks (α, ε) (refused like a typed value when invalid)."""
        try:
            if self.state is not None and event.x is not None and event.y is not None:
                self.state.set_map_point(float(event.x), float(event.y))
        except (TypeError, ValueError) as err:  # a click must never break the session
            log.info("map click ignored: %s", err)

    def show(self, solution, rheology: core.Rheology) -> None:
        """Show the current (α, ε, Λ): the image only changes with the rheology."""
        n = solution.parameters
        self.refresh(rheology)
        if solution.result is not None:
            lc = solution.result.Lambda_critical
        else:
            lc = float(core.lambda_critical(n["alpha"], n["epsilon"], rheology))
        self.update(n["alpha"], n["epsilon"], n["Lambda"], lc)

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
            err = np.abs(_fitted_law(A, E, rheology) - lc) / lc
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
                                   "ys": [a * (FIT_A / L) ** 2 for L in self.LEVELS],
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

    name = "beta_view"
    title = "β view (Poiseuille)"
    note = ""

    def __init__(self, state=None, beta_range=None, n: int = 241, height: int = 300) -> None:
        if beta_range is None:
            beta_range = state.numbers.param.beta.softbounds if state is not None else (0.6, 1.6)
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
            s = Span(location=1.0, dimension="height", line_color=COLORS["flag"], line_width=2.5,
                     level=MOVING_MARK)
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
        self.figures = [self.fig_umax, self.fig_plug]

    def refresh(self, Lambda: float, rheology: core.Rheology) -> None:
        """Recompute the β curves (no-op when Λ and the rheology are unchanged)."""
        key = (Lambda, rheology.with_law("full"))
        if key == self._key:
            return
        self._key = key
        full = rheology.with_law("full")
        linear = rheology.with_law("linear")
        beta_min, beta_max = core.poiseuille_beta_range(full)
        u_full = _u_max_curve(Lambda, self.beta, full)
        u_lin = _u_max_curve(Lambda, self.beta, linear)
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

    def show(self, solution, rheology: core.Rheology) -> None:
        """Show the current β (the curves only change with Λ and the rheology)."""
        self.refresh(solution.parameters["Lambda"], rheology)
        self.update(solution.parameters["beta"])


class FlowRuleView:
    """Inclined plane: the flow rule Fr(h/d) of local μ(I) beside Pouliquen's measured one.

    Left: Fr against h/d at the current slope, Bagnold's straight line of local μ(I)
    (:func:`muI_core.bagnold_froude`) and Pouliquen's (1999) rule for glass beads,
    Fr = β h/h_stop(θ) above h_stop and 0 below (:func:`muI_core.pouliquen_froude`), with
    the current state marked. Right: where a layer flows in the (θ, h/d) plane:
    Pouliquen's h_stop(θ)/d curve (at rest below it) and local μ(I)'s threshold θs (at
    rest left of it, at any depth), with the current state marked.
    """

    name = "flow_rule"
    title = "Flow rule (inclined plane): local μ(I) vs Pouliquen (1999)"
    note = ("Local μ(I) has no h_stop: its stress ratio is tan θ at every depth, so a layer of "
            "any thickness flows as soon as θ > θs, however thin. Pouliquen's glass-bead "
            "layers thinner than h_stop(θ) stay at rest (shaded on the right), and the rules "
            "agree only for thick layers; the finite-size effect needs a nonlocal model. "
            "Pouliquen's values: β = 0.136, θ1 = 20.9°, θ2 = 32.76°, L = 0.825 mm for "
            "d = 0.53 mm beads (as used by Jop, Forterre & Pouliquen 2005).")
    RULE = core.POULIQUEN_GLASS_BEADS

    def __init__(self, state=None, Lambda_range=(0.0, 60.0), n: int = 241,
                 height: int = 320) -> None:
        self.state = state
        self.Lambda = np.linspace(Lambda_range[0], Lambda_range[1], n)[1:]
        self._key = self._point = self._threshold = None
        common = dict(height=height, sizing_mode="stretch_width", min_width=300, tools=TOOLS)
        self.fig_fr = figure(title="Froude number vs depth at the current slope",
                             x_axis_label="h/d", y_axis_label="Fr = ū/√(g h cos θ)",
                             x_range=Range1d(*Lambda_range), **common)
        self.fig_phase = figure(title="Where a layer flows: h_stop(θ)", x_axis_label="θ [°]",
                                y_axis_label="h/d", x_range=Range1d(18.0, 36.0),
                                y_range=Range1d(*Lambda_range), **common)
        self.bagnold = ColumnDataSource(data={"Lambda": [], "Fr": []}, name="flow_rule_bagnold")
        self.pouliquen = ColumnDataSource(data={"Lambda": [], "Fr": []},
                                          name="flow_rule_pouliquen")
        self.point = ColumnDataSource(data={"Lambda": [], "Fr": [], "theta": []},
                                      name="flow_rule_point")
        kw = dict(line_width=2.5)
        r1 = self.fig_fr.line("Lambda", "Fr", source=self.bagnold, color=COLORS["main"],
                              legend_label="local μ(I): Fr = ⅖ I(tan θ) √Φ h/d (Bagnold)", **kw)
        r2 = self.fig_fr.line("Lambda", "Fr", source=self.pouliquen, color=COLORS["second"],
                              line_dash="dashed",
                              legend_label="Pouliquen (1999): Fr = β h/h_stop(θ)", **kw)
        self.fig_fr.scatter("Lambda", "Fr", source=self.point, size=12, marker="circle_cross",
                            fill_color=COLORS["flag"], line_color="white", line_width=2,
                            legend_label="current state")
        self.fig_fr.add_tools(HoverTool(renderers=[r1, r2], mode="vline", tooltips=[
            ("h/d", "@Lambda{0.0}"), ("Fr", "@Fr{0.000}")]))
        self.h_stop_span = Span(location=0.0, dimension="height", line_color=COLORS["second"],
                                line_dash="dotted", line_width=1.5, visible=False)
        self.fig_fr.add_layout(self.h_stop_span)
        self.fr_note = Label(x=10, y=28, x_units="screen", y_units="screen", text="",
                             text_font_size="10pt", text_color="#333333",
                             background_fill_color="white", background_fill_alpha=0.8)
        self.fig_fr.add_layout(self.fr_note)
        # Right panel: Pouliquen's h_stop(θ)/d (fixed) and mu(I)'s threshold θs.
        theta = np.linspace(self.RULE.theta_1 + 0.05, self.RULE.theta_2, 200)[:-1]
        h_stop = core.pouliquen_h_stop(theta, self.RULE) / self.RULE.d
        top = Lambda_range[1]
        self.h_stop_curve = ColumnDataSource(
            data={"theta": theta, "h_stop": np.minimum(h_stop, 10 * top), "top": np.full(
                theta.shape, 10 * top)}, name="flow_rule_h_stop")
        self.fig_phase.varea(x="theta", y1=0.0, y2="h_stop", source=self.h_stop_curve,
                             fill_color=COLORS["second"], fill_alpha=0.15,
                             legend_label="at rest in experiments (h < h_stop)")
        hs = self.fig_phase.line("theta", "h_stop", source=self.h_stop_curve,
                                 color=COLORS["second"], line_dash="dashed", line_width=2.5,
                                 legend_label="Pouliquen's h_stop(θ)/d")
        self.fig_phase.add_tools(HoverTool(renderers=[hs], mode="vline", tooltips=[
            ("θ", "@theta{0.00}°"), ("h_stop/d", "@h_stop{0.0}")]))
        self.theta_s_span = Span(location=core.GLASS_BEADS.theta_s, dimension="height",
                                 line_color=COLORS["main"], line_width=2.5)
        self.theta_2_span = Span(location=core.GLASS_BEADS.theta_2, dimension="height",
                                 line_color=COLORS["purple"], line_width=1.5, line_dash="dotted")
        self.fig_phase.add_layout(self.theta_s_span)
        self.fig_phase.add_layout(self.theta_2_span)
        self.phase_labels = [
            Label(x=core.GLASS_BEADS.theta_s, y=top * 0.9, text=" μ(I): flows right of θs",
                  text_font_size="9pt", text_color=COLORS["main"]),
            Label(x=core.GLASS_BEADS.theta_2, y=top * 0.8, text=" θ₂", text_font_size="9pt",
                  text_color=COLORS["purple"])]
        for label in self.phase_labels:
            self.fig_phase.add_layout(label)
        self.fig_phase.scatter("theta", "Lambda", source=self.point, size=12,
                               marker="circle_cross", fill_color=COLORS["flag"],
                               line_color="white", line_width=2, legend_label="current (θ, h/d)")
        for fig in (self.fig_fr, self.fig_phase):
            fig.legend.location = "top_left"
            fig.legend.background_fill_alpha = 0.75
            fig.legend.label_text_font_size = "9pt"
        self.fig_phase.legend.location = "top_right"
        self.figures = [self.fig_fr, self.fig_phase]

    def refresh(self, theta: float, rheology: core.Rheology) -> None:
        """Recompute both flow rules at slope ``theta`` (no-op when θ and the rheology stay)."""
        key = (theta, rheology)
        if key == self._key:
            return
        self._key = key
        try:
            fr = core.bagnold_froude(theta, self.Lambda, rheology)
        except core.NoSteadyStateError:
            fr = np.full(self.Lambda.shape, np.nan)
        self.bagnold.data = {"Lambda": self.Lambda, "Fr": fr}
        rule = self.RULE
        if rule.theta_1 < theta < rule.theta_2:
            h = self.Lambda * rule.d
            self.pouliquen.data = {"Lambda": self.Lambda,
                                   "Fr": core.pouliquen_froude(theta, h, rule)}
            h_stop = core.pouliquen_h_stop(theta, rule) / rule.d
            self.h_stop_span.update(location=h_stop, visible=True)
            self.fr_note.text = f"Pouliquen: at rest below h_stop = {h_stop:.3g} d"
        else:
            self.pouliquen.data = {"Lambda": [], "Fr": []}
            self.h_stop_span.visible = False
            self.fr_note.text = (f"θ = {theta:.4g}° is outside Pouliquen's range "
                                 f"({rule.theta_1:g}°, {rule.theta_2:g}°)")
        threshold = core.inclined_plane_theta_range(rheology)
        if threshold != self._threshold:
            self._threshold = threshold
            self.theta_s_span.location = threshold[0]
            self.phase_labels[0].x = threshold[0]
            self.theta_2_span.update(location=threshold[1], visible=math.isfinite(threshold[1])
                                     and threshold[1] < 90.0)
            self.phase_labels[1].update(x=min(threshold[1], 90.0),
                                        visible=rheology.law == "full")

    def show(self, solution, rheology: core.Rheology) -> None:
        """Mark the current state (its Froude number) and the rules at its slope.

        Without a steady state the last one stays marked (as in the profiles).
        """
        if solution.result is None:
            return
        theta, Lambda = solution.parameters["theta"], solution.parameters["Lambda"]
        self.refresh(theta, rheology)
        point = (theta, Lambda, solution.result.froude)
        if point != self._point:
            self._point = point
            self.point.data = {"Lambda": [Lambda], "Fr": [solution.result.froude],
                               "theta": [theta]}
