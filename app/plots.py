"""Bokeh figures of the profiles, shared by every configuration; built once, updated in place.

Every figure reads a :class:`bokeh.models.ColumnDataSource` that ``update``
overwrites (``source.data = ...``) and annotations whose properties it changes: a
slider move never creates a figure or a renderer. The sources carry Bokeh ``name``
values (``"profile"``, ``"region_ill_posed"``...) so that tests and the latency
benchmark can find them in the browser. The views that only one configuration has
are in :mod:`app.extra_views`.

The regime marks are drawn from ``result.regions()`` (named boolean masks along y):
one style per mark name in :data:`MARK_STYLES`, looped over, whatever the
configuration.

Each figure stands alone (its own toolbar, a minimum width): the page wraps them in a
flexible box, four in a row on a wide screen, one per row on a phone. In SI mode the
shared axes are in SI (``y`` in mm, ``u`` in m/s or mm/s by magnitude, stresses in Pa in
the friction panel's tooltip, all from the entry's ``to_si``): the ``"profile"`` source
then holds those numbers. Marks placed in the dimensionless y* = y/H (regions, yield
surfaces, lesson highlights) use the extra ranges :data:`Y_STAR` and :data:`U_STAR`, kept
proportional to the axes, so they need no conversion: an overlay drawn in y* (and u* on
the velocity panel) passes ``y_range_name=Y_STAR`` (``x_range_name=U_STAR``).

Palette: Okabe & Ito (Bokeh's ``Colorblind``), safe for the common colour-vision
deficiencies; images use Cividis.
"""

from __future__ import annotations

import numpy as np
from bokeh.models import ColumnDataSource, HoverTool, Label, Range1d, Span
from bokeh.palettes import Colorblind8
from bokeh.plotting import figure

import muI_core as core
from app.updates import set_changed, set_columns

__all__ = ["ProfileFigures", "COLORS", "MARK_STYLES", "MOVING_MARK", "intervals", "si_axes",
           "Y_STAR", "U_STAR"]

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

#: Render level of a mark that follows a slider over otherwise unchanged content (the
#: regime map's Λ_critical = Λ line and current point, the β lines, the start-up panel's
#: current mark): BokehJS draws the "overlay" level on a canvas of its own, so moving such a
#: mark repaints that canvas only, not the plot's image, curves, axes and labels.
MOVING_MARK = "overlay"

#: How each region of ``result.regions()`` is drawn, by mark name: the fill of its strips,
#: whether its ends are yield surfaces (drawn as lines) and its legend entry ('' for none,
#: the region is then named on the plot).
MARK_STYLES: dict[str, dict] = {
    "static": {"fill": dict(fill_color=STATIC_FILL, fill_alpha=0.3), "edges": True,
               "legend": ""},
    "plug": {"fill": dict(fill_color=PLUG_FILL, fill_alpha=0.25), "edges": True, "legend": ""},
    # nonlocal model: moving although mu <= mu_s (at rest in local mu(I)); app.nonlocal_views.
    # Hatched purple (the nonlocal lines' colour): a flat tint looked like the ill-posed
    # band, and yellow is the lessons' highlight. Painted only in the nonlocal model.
    "creep": {"fill": dict(fill_color=Colorblind8[6], fill_alpha=0.06, hatch_pattern="\\",
                           hatch_color=Colorblind8[6], hatch_alpha=0.5, hatch_scale=12,
                           hatch_weight=1.0), "edges": True,
              "legend": ""},
    # A flat translucent fill: a hatch pattern repainted on four canvases at every slider
    # move cost ~15 ms of the browser's frame (benchmarks/browser_latency.py, README).
    "ill_posed": {"fill": dict(fill_color=COLORS["flag"], fill_alpha=0.12),
                  "edges": False, "legend": "ill-posed μ(I) (red band)"},
}

_PROFILE_COLUMNS = ("y", "u", "phi", "mu", "I", "u_linear", "phi_flagged")
#: Stresses of the friction panel's tooltip in SI mode [Pa] (NaN where not shown).
_STRESS_COLUMNS = ("tau", "pressure")
#: Names of the extra ranges in the dimensionless y* (every panel) and u* (velocity panel).
Y_STAR, U_STAR = "y_star", "u_star"
#: Below this peak speed [m/s] the velocity axis is in mm/s.
MM_PER_S_BELOW = 0.1


def _empty_profile() -> dict[str, list]:
    return {k: [] for k in _PROFILE_COLUMNS + _STRESS_COLUMNS}


def _symbol(label: str) -> str:
    """The dimensional symbol of a dimensionless axis label: 'y* = y/H' -> 'y', 'z/h' -> 'z'."""
    return label.split("=")[-1].split("/")[0].strip()


def si_axes(solution) -> dict:
    """The SI axes of a solution in SI mode: what the profile panels plot.

    Returns ``y`` [mm] and ``u`` [m/s, or mm/s when the peak speed is below
    :data:`MM_PER_S_BELOW`] (arrays, from ``solution.si``, the entry's ``to_si``),
    ``u_unit``, the factors ``y_scale`` and ``u_scale`` from y*, u* to them (``u_scale``
    is 1 when nothing moves), and the stresses ``tau`` and ``pressure`` [Pa] that the
    ``to_si`` output has (shear stress: ``tau``, or the uniform ``shear_stress``).

    >>> import numpy as np
    >>> from types import SimpleNamespace
    >>> sol = SimpleNamespace(profile={"y": np.array([0.0, 1.0]), "u": np.array([0.0, 2.0])},
    ...                       si={"y": np.array([0.0, 0.01]), "u": np.array([0.0, 0.05])})
    >>> axes = si_axes(sol)
    >>> axes["y"].tolist(), axes["u"].tolist(), axes["u_unit"], axes["u_scale"]
    ([0.0, 10.0], [0.0, 50.0], 'mm/s', 25.0)
    """
    si, profile = solution.si, solution.profile
    y = np.asarray(si["y"], dtype=float) * 1e3
    u_si = np.asarray(si["u"], dtype=float)
    peak = float(np.max(np.abs(u_si)))
    factor, unit = (1e3, "mm/s") if peak < MM_PER_S_BELOW else (1.0, "m/s")
    u = u_si * factor
    u_star = float(np.max(np.abs(profile["u"])))
    n = y.size
    tau = si.get("tau", si.get("shear_stress"))
    return {"y": y, "u": u, "u_unit": unit,
            "y_scale": float(y[-1] / profile["y"][-1]),
            "u_scale": float(np.max(np.abs(u)) / u_star) if u_star > 0 else 1.0,
            "tau": np.full(n, np.nan) if tau is None else np.broadcast_to(tau, n) * 1.0,
            "pressure": np.asarray(si.get("pressure", np.full(n, np.nan)), dtype=float)}


def intervals(y: np.ndarray, mask: np.ndarray) -> tuple[list[float], list[float]]:
    """The runs of ``True`` in ``mask`` as ``(starts, ends)`` in ``y`` (grid points).

    >>> intervals(np.linspace(0, 1, 5), np.array([1, 1, 0, 0, 1], dtype=bool))
    ([0.0, 1.0], [0.25, 1.0])
    """
    m = np.asarray(mask, dtype=bool)
    if not m.any():
        return [], []
    change = np.diff(m.astype(np.int8))
    starts = np.flatnonzero(change == 1) + 1
    ends = np.flatnonzero(change == -1)
    if m[0]:
        starts = np.r_[0, starts]
    if m[-1]:
        ends = np.r_[ends, m.size - 1]
    return [float(y[i]) for i in starts], [float(y[i]) for i in ends]


class ProfileFigures:
    """u(y), Φ(y), μ(y) and I(y) side by side, sharing the y axis, for any configuration.

    Marks: every region of ``result.regions()`` shaded on every panel in its
    :data:`MARK_STYLES` style (static bed or layer, plug, ill-posed zones), the yield
    surfaces at the ends of resting regions, μs and μ2 reference lines, Φmax and the
    2 % band, and the configuration's reference velocity profile (the linearised /
    Bingham channel profile) when it has one.
    """

    def __init__(self, height: int = 340) -> None:
        self.source = ColumnDataSource(data=_empty_profile(), name="profile")
        self.y_range = Range1d(0.0, 1.0, bounds=(0.0, 1.0), name="profile_y_range")
        # y* and u* whatever the axes' units (see the module docstring).
        self.y_star = Range1d(0.0, 1.0, bounds=(0.0, 1.0), name="profile_y_star")
        self.u_star = Range1d(0.0, 1.0, name="profile_u_star")
        self.y_scale, self.u_scale = 1.0, 1.0
        common = dict(y_range=self.y_range, height=height, tools=TOOLS,
                      sizing_mode="stretch_width", min_width=240, y_axis_label="y* = y/H",
                      extra_y_ranges={Y_STAR: self.y_star})
        self.fig_u = figure(title="Velocity", x_axis_label="u* = u/U0",
                            x_range=Range1d(0.0, 1.0, name="u_range"),
                            extra_x_ranges={U_STAR: self.u_star}, **common)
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
        # One frame u(y, t) of a start-up or stop (app.transient_panel), hidden when idle.
        self.transient = ColumnDataSource(data={"y": [], "u": []}, name="transient")
        self.transient_line = self.fig_u.line("u", "y", source=self.transient, line_width=3,
                                              color=COLORS["flag"], legend_label="u(y, t)",
                                              visible=False, name="transient_line")
        phi_line = self.fig_phi.line("phi", "y", color=COLORS["main"], **line)
        self.phi_flag_line = self.fig_phi.scatter(
            "phi_flagged", "y", source=src, color=COLORS["flag"], size=4,
            legend_label="> 2 % off Φmax")
        mu_line = self.fig_mu.line("mu", "y", color=COLORS["main"], **line)
        I_line = self.fig_I.line("I", "y", color=COLORS["main"], **line)
        self.lines = {"u": self.u_line, "phi": phi_line, "mu": mu_line, "I": I_line}
        self.hovers = {}
        for col, renderer in self.lines.items():
            fig = {"u": self.fig_u, "phi": self.fig_phi, "mu": self.fig_mu, "I": self.fig_I}[col]
            self.hovers[col] = HoverTool(mode="hline", renderers=[renderer])
            fig.add_tools(self.hovers[col])
        self.hovers["u_linear"] = HoverTool(mode="hline", renderers=[self.u_linear_line])
        self.fig_u.add_tools(self.hovers["u_linear"])
        self._set_tooltips(None)
        # Regime marks: one source per mark name, drawn as full-width strips on every panel.
        self.regions = {name: ColumnDataSource(data={"y0": [], "y1": []}, name=f"region_{name}")
                        for name in MARK_STYLES}
        self.edges = ColumnDataSource(data={"y": []}, name="region_edges")
        self._regions_shown: dict[str, tuple] = {}
        for fig in self.figures:
            for name, style in MARK_STYLES.items():
                legend = ({"legend_label": style["legend"]}
                          if style["legend"] and fig is self.fig_u else {})
                fig.hstrip(y0="y0", y1="y1", source=self.regions[name], line_alpha=0.0,
                           level="underlay", y_range_name=Y_STAR, **style["fill"], **legend)
            fig.hspan(y="y", source=self.edges, line_color=COLORS["ref"], line_dash="dotdash",
                      line_width=1.5, y_range_name=Y_STAR)
        self.region_label = Label(x=10, x_units="screen", y=0.0, text="", text_font_size="11pt",
                                  text_color="#333333", background_fill_color="white",
                                  background_fill_alpha=0.7, name="region_label",
                                  y_range_name=Y_STAR)
        self.yc_label = Label(x=10, x_units="screen", y=0.0, y_offset=4, text="",
                              text_font_size="10pt", text_color=COLORS["ref"], name="yc_label",
                              y_range_name=Y_STAR)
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
        self.transient_item = next(item for item in self.fig_u.legend.items
                                   if self.transient_line in item.renderers)
        self.transient_item.visible = False
        # x ranges that always include the reference lines (μs, μ2, Φmax and its 2 % band).
        self.fig_phi.x_range = Range1d(0.58, 0.605, name="phi_range")
        # I's range is set with the data (_set_ranges), not a DataRange1d: BokehJS fits a
        # data range during the paint that follows new data, then paints the plot again.
        self.fig_I.x_range = Range1d(0.0, 1.0, name="I_range")
        self.fig_mu.x_range = Range1d(0.0, 1.0, name="mu_range")
        for fig in self.figures:
            fig.toolbar.autohide = True  # narrow panels: the toolbar shows on hover only

    def update(self, solution, entry: core.Configuration, view, rheology) -> None:
        """Show ``solution`` (an :class:`app.solution.Solution`) of configuration ``entry``.

        ``view`` is its :class:`app.views.ConfigurationView`. Keeps the old data when the
        solution has no profile.
        """
        if solution.profile is None:
            return
        data = {k: np.asarray(solution.profile[k], dtype=float) for k in _PROFILE_COLUMNS}
        n = data["y"].size
        y_label, u_label = entry.y_label, entry.u_label
        if solution.si is None:
            axes = None
            data.update({k: np.full(n, np.nan) for k in _STRESS_COLUMNS})
            self.y_scale, self.u_scale = 1.0, 1.0
        else:
            axes = si_axes(solution)
            self.y_scale, self.u_scale = axes["y_scale"], axes["u_scale"]
            data.update(y=axes["y"], u=axes["u"], u_linear=data["u_linear"] * self.u_scale,
                        tau=axes["tau"], pressure=axes["pressure"])
            y_label = f"{_symbol(entry.y_label)} [mm]"
            u_label = f"{_symbol(entry.u_label)} [{axes['u_unit']}]"
        set_columns(self.source, data)
        self._set_ranges(data)
        self._set_tooltips(axes, _symbol(entry.y_label))
        for fig in self.figures:
            set_changed(fig.yaxis[0], axis_label=y_label)
        set_changed(self.fig_u.xaxis[0], axis_label=u_label)
        has_reference = bool(view.reference_label)
        set_changed(self.u_linear_line, visible=has_reference)
        set_changed(self.u_linear_item, visible=has_reference)
        if has_reference:
            set_changed(self.u_linear_item, label={"value": view.reference_label})
        set_changed(self.fig_u.legend[0], location=view.legend_locations["u"])
        set_changed(self.fig_phi.legend[0], location=view.legend_locations["phi"])
        self._show_regions(solution, view)
        if rheology is not None:
            self._show_references(solution, rheology)

    def show_transient(self, y=None, u=None) -> None:
        """Draw one frame ``u(y)`` of a transient over the steady profile; no arguments: hide it.

        ``y``, ``u`` are dimensionless (the steady result's units), drawn in the axes of the
        profile (scaled to mm and m/s in SI mode).
        """
        shown = y is not None
        if not (shown or len(self.transient.data["y"]) or self.transient_line.visible):
            return  # already hidden: a slider move sends nothing for it
        self.transient.data = {
            "y": np.asarray(y if shown else [], dtype=float) * self.y_scale,
            "u": np.asarray(u if shown else [], dtype=float) * self.u_scale}
        self.transient_line.visible = self.transient_item.visible = shown

    def _set_ranges(self, data: dict) -> None:
        """The shared y range over the layer, the u range over both velocity profiles, I's.

        Each with its y* / u* twin in proportion, and as the Reset tool's target; I's range
        pads the data by 5 % on each side (what a Bokeh DataRange1d did).
        """
        y_end = float(data["y"][-1]) or 1.0
        set_changed(self.y_range, start=0.0, end=y_end, bounds=(0.0, y_end), reset_start=0.0,
                    reset_end=y_end)
        u = np.concatenate([data["u"], data["u_linear"][np.isfinite(data["u_linear"])]])
        lo, hi = min(float(np.min(u)), 0.0), float(np.max(u))
        pad = 0.04 * (hi - lo) if hi > lo else 1.0
        lo, hi = lo - (pad if lo < 0 else 0.0), hi + pad
        set_changed(self.fig_u.x_range, start=lo, end=hi, reset_start=lo, reset_end=hi)
        set_changed(self.u_star, start=lo / self.u_scale, end=hi / self.u_scale)
        inertial = data["I"][np.isfinite(data["I"])]
        lo, hi = (float(np.min(inertial)), float(np.max(inertial))) if inertial.size else (0, 1)
        pad = 0.05 * (hi - lo) if hi > lo else 0.05 * abs(hi) or 1.0
        set_changed(self.fig_I.x_range, start=lo - pad, end=hi + pad, reset_start=lo - pad,
                    reset_end=hi + pad)

    def _set_tooltips(self, axes: dict | None, y_symbol: str = "y") -> None:
        """Hover tooltips in the axes' units: y*, u* or y [mm], u [m/s | mm/s], stresses [Pa]."""
        if axes is None:
            y, fmt, form = ("y", "@y{0.0000}"), "{0.0000}", {}
            u_name = "u"
        else:
            y, fmt = (f"{y_symbol} [mm]", "@y{%.4g}"), "{%.4g}"
            form = {f"@{c}": "printf" for c in ("y", "u", "u_linear") + _STRESS_COLUMNS}
            u_name = f"u [{axes['u_unit']}]"
        names = {"u": u_name, "phi": "Φ", "mu": "μ", "I": "I", "u_linear": "u linearised"}
        for col, hover in self.hovers.items():
            fmt_col = fmt if col in ("u", "u_linear") else "{0.0000}"
            tips = [y, (names[col], f"@{col}{fmt_col}")]
            if col == "mu" and axes is not None:
                tips += [(f"{label} [Pa]", f"@{c}{{%.4g}}") for c, label in
                         (("tau", "|τ|"), ("pressure", "P"))
                         if np.isfinite(axes[c]).any()]
            set_changed(hover, tooltips=tips, formatters=form)

    def _show_regions(self, solution, view) -> None:
        y = np.asarray(solution.region_y)
        edges, label = [], None
        for name, mask in solution.regions().items():
            y0, y1 = intervals(y, mask)
            if self._regions_shown.get(name) != (y0, y1):
                self._regions_shown[name] = (y0, y1)
                self.regions[name].data = {"y0": y0, "y1": y1}
            if MARK_STYLES[name]["edges"]:
                edges += [e for e in y0 + y1 if 0.0 < e < 1.0]
                if y0 and label is None and name in view.region_labels:
                    label = (y0[0] + 0.75 * (y1[0] - y0[0]), view.region_labels[name])
        for name in set(self.regions) - set(solution.regions()):
            if self._regions_shown.get(name) != ([], []):
                self._regions_shown[name] = ([], [])
                self.regions[name].data = {"y0": [], "y1": []}
        edges = sorted(set(edges))
        if list(self.edges.data["y"]) != edges:
            self.edges.data = {"y": edges}
        if label is None:
            label = (0.9, view.region_labels.get(solution.regime, ""))
        set_changed(self.region_label, y=label[0], text=label[1])
        if edges:
            # Above the line, or below it near the top edge of the panel (not cut off there).
            below = edges[0] > 0.85
            text = (f"yield surface at {edges[0] * self.y_scale:.3g} mm"
                    if solution.si is not None else f"yield surface y = {edges[0]:.3f}")
            set_changed(self.yc_label, y=edges[0], text=text, y_offset=-4 if below else 4,
                        text_baseline="top" if below else "bottom")
        else:
            set_changed(self.yc_label, text="")

    def _show_references(self, solution, rheology) -> None:
        phi, mu = solution.profile["phi"], solution.profile["mu"]
        lo = min(float(np.min(phi)), 0.975 * rheology.phi_max)
        hi = max(float(np.max(phi)), rheology.phi_max)
        pad = 0.04 * (hi - lo)
        set_changed(self.fig_phi.x_range, start=lo - pad, end=hi + pad)
        lo = min(float(np.min(mu)), rheology.mu_s)
        hi = max(float(np.max(mu)), rheology.mu_2)
        pad = 0.05 * (hi - lo)
        set_changed(self.fig_mu.x_range, start=lo - pad, end=hi + 2 * pad)
        set_changed(self.mu_s_span, location=rheology.mu_s)
        set_changed(self.mu_2_span, location=rheology.mu_2)
        set_changed(self.mu_labels[0], x=rheology.mu_s)
        set_changed(self.mu_labels[1], x=rheology.mu_2)
        set_changed(self.phi_max_span, location=rheology.phi_max)
        set_changed(self.phi_tol_span, location=rheology.phi_max * 0.98)
