"""The model switch "local μ(I) | nonlocal (NGF)" and the log-scale creep view of the page.

:class:`NonlocalPanel` holds the Panel side of :mod:`app.nonlocal_views`: a sidebar card
(``controls``) with the model switch, the nonlocal numbers of the registry (the amplitude
A, a log slider with the bounds of its :class:`muI_core.Quantity`) and the NGF form, the
last two shown in the nonlocal model only; and the pane of the log view (``pane``), shown
in the nonlocal model only. Every control commits through the explorer
(:meth:`app.state.ExplorerState.commit`, all or nothing): a value the nonlocal solver
refuses leaves the page as it was. The explorer places both and calls :meth:`show` from
its refresh.
"""

from __future__ import annotations

import panel as pn

import muI_core as core
from app.nonlocal_views import NonlocalProfiles
from app.page_layout import figure_grid
from app.updates import set_changed
from app.widgets import ParameterSlider

__all__ = ["NonlocalPanel"]


def _nonlocal_quantities() -> dict[str, core.Quantity]:
    """The nonlocal numbers of the registry, once per name (the amplitude A)."""
    out: dict[str, core.Quantity] = {}
    for entry in core.CONFIGURATIONS.values():
        for q in entry.nonlocal_numbers:
            out.setdefault(q.name, q)
    return out


class NonlocalPanel:
    """Model controls for the sidebar and the log view for the main column of one page."""

    def __init__(self, explorer) -> None:
        state = explorer.state
        self.state = state
        radio = pn.widgets.RadioButtonGroup
        self.model = explorer._choice(radio, state, "model", "Model", color="primary")
        self.sliders = {
            name: ParameterSlider(state.numbers, name, f"{q.symbol}: {q.description.split(':')[0]}",
                                  log=q.scale == "log", key=f"ngf-{name.lower()}",
                                  commit=explorer._commit)
            for name, q in _nonlocal_quantities().items()}
        self.form = explorer._choice(radio, state, "form", "NGF form")
        self.note = pn.pane.Markdown(
            "Nonlocal granular fluidity: the fluidity spreads over about A grain diameters "
            "(0.48 for glass beads); A → 0 gives back local μ(I) with the linearised law. "
            "Forms: kh2015 (Kamrin & Henann 2015, with flow thresholds and h_stop), hk2013 "
            "(Henann & Kamrin 2013).", margin=(0, 10), styles={"font-size": "12px"}, visible=False)
        self.controls = pn.Card(self.model, *self.sliders.values(), self.form, self.note,
                                title="Model", sizing_mode="stretch_width",
                                css_classes=["model-card"])
        self.overlay = NonlocalProfiles(explorer.profiles)
        # The log view's contents join the page when first shown (as the extra views do).
        self._contents = [
            pn.pane.Markdown(f"### {self.overlay.title}", margin=(0, 10)),
            pn.pane.Markdown(self.overlay.note, margin=(0, 10), styles={"font-size": "13px"}),
            figure_grid(self.overlay.figures)]
        self.pane = pn.Column(sizing_mode="stretch_width", css_classes=["nonlocal-view"],
                              visible=False)

    @property
    def figures(self) -> list:
        """The Bokeh figures of the log view (for the page's presentation mode)."""
        return self.overlay.figures

    def show(self, solution, entry: core.Configuration) -> None:
        """Show the controls of the current model and draw ``solution``'s nonlocal side."""
        nonlocal_mode = self.state.model != "local"
        available = entry.solver("nonlocal") is not None
        set_changed(self.model, visible=available or nonlocal_mode)
        for name, slider in self.sliders.items():
            slider.visible = nonlocal_mode and name in {q.name for q in entry.nonlocal_numbers}
        set_changed(self.form, visible=nonlocal_mode)
        set_changed(self.note, visible=nonlocal_mode)
        self.overlay.show(solution)
        if solution.profile is not None:
            shown = solution.nonlocal_profile is not None
            if shown and not self.pane.objects:
                self.pane.objects = self._contents
            set_changed(self.pane, visible=shown)
