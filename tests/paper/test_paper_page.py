"""app/paper_page.py: the figures as a Panel object for the app."""

from __future__ import annotations

import panel as pn

from app.paper_page import paper_tab
from paper import figures


def test_paper_tab():
    tab = paper_tab()
    assert isinstance(tab, pn.Column)
    bokeh_panes = [p for p in tab.objects if isinstance(p, pn.pane.Bokeh)]
    assert [p.name for p in bokeh_panes] == [s.name for s in figures.FIGURES]
    # fresh models on each call (one Bokeh document per session)
    again = [p for p in paper_tab().objects if isinstance(p, pn.pane.Bokeh)]
    assert bokeh_panes[0].object is not again[0].object
