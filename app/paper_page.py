"""The paper-reproduction page: every result figure of the paper, from :mod:`paper.figures`.

``paper_tab()`` returns a Panel object (one section per figure, caption below
each plot, a link to the claim-by-claim check), to be put into a tab of the
explorer or served alone: ``panel serve app/paper_page.py`` serves it at
``/paper_page``.
"""

from __future__ import annotations

import sys
from pathlib import Path

# `panel serve app/paper_page.py` runs this file as a script: make the repository
# root importable so that `paper` and `muI_core` resolve without installation.
_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)

import panel as pn  # noqa: E402

from paper import figures  # noqa: E402

__all__ = ["paper_tab", "INTRO_MARKDOWN"]

INTRO_MARKDOWN = """\
### The paper, figure by figure

Tankeo, Richard & Canot, *Analytical solution of the μ(I)-rheology for fully developed
granular flows in simple configurations*: every result figure regenerated from `muI_core`
(glass beads, μ_s = tan 20.9°, μ₂ = tan 32.76°, I₀ = 0.279). Where the paper's printed
parameter values contradict its own definitions, the figures use what the definitions
give and the caption says why. The claim-by-claim check (constants, closed forms, example
values, scaling laws) is in `docs/paper-check.md`; the same figures as standalone files:
`python -m paper.figures --out artifacts/figures`.
"""


def paper_tab() -> pn.viewable.Viewable:
    """All paper figures as one scrollable Panel column.

    Returns
    -------
    panel.Column
        Intro text, then one Bokeh pane (plot and caption) per figure of
        :data:`paper.figures.FIGURES`, in paper order. Fresh Bokeh models on every
        call, so each browser session gets its own.
    """
    panes = [pn.pane.Markdown(INTRO_MARKDOWN, sizing_mode="stretch_width")]
    for name, obj in figures.build_all(caption=True).items():
        panes.append(pn.pane.Bokeh(obj, name=name, margin=(10, 5, 25, 5)))
    return pn.Column(*panes, name="Paper figures", sizing_mode="stretch_width")


if __name__.startswith("bokeh"):
    pn.extension(notifications=False)
    paper_tab().servable(title="muI explorer: paper figures")
