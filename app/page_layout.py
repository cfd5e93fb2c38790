"""The page's responsive layout: from a projector to a phone, without sideways scrolling.

* The page is a wrapping flex box: the sidebar of controls (:data:`SIDEBAR_WIDTH` px) beside
  the main column on a wide screen; below :data:`STACK_BELOW` px of viewport the sidebar
  takes the full width and stacks above the plots as a drawer :data:`DRAWER_HEIGHT` high
  that scrolls inside itself (CSS media queries in the components' ``stylesheets``, which
  Panel puts inside each component's shadow root).
* Figures sit in a CSS grid (:func:`figure_grid`): as many columns of at least
  :data:`FIGURE_MIN_WIDTH` px as fit (the four profiles: four in a row on a wide screen, two
  on a tablet, one on a phone), each figure stretched to its cell.
"""

from __future__ import annotations

from collections.abc import Sequence

import panel as pn

__all__ = ["SIDEBAR_WIDTH", "STACK_BELOW", "FIGURE_MIN_WIDTH", "figure_grid", "page_row",
           "sidebar_css", "MAIN_CSS"]

SIDEBAR_WIDTH = 390
#: Viewport width [px] below which the sidebar stacks above the plots.
STACK_BELOW = 1000
#: Height of the controls' drawer on a narrow screen (a CSS length).
DRAWER_HEIGHT = "40vh"
#: Narrowest cell of a figure grid [px] (a 390 px phone keeps one column with margins).
FIGURE_MIN_WIDTH = 300

#: The sidebar: fixed width beside the plots; on a narrow screen a full-width drawer above
#: them, scrolling inside itself, so that the lesson and the plots are on the first screen.
sidebar_css = f"""
:host {{ flex: 0 0 {SIDEBAR_WIDTH}px; max-width: 100%; }}
@media (max-width: {STACK_BELOW - 1}px) {{
  :host {{ flex: 1 1 100%; width: calc(100% - 10px) !important; max-height: {DRAWER_HEIGHT};
          overflow-y: auto; box-shadow: inset 0 -8px 8px -8px #888; }}
}}
"""

#: The main column takes the rest of the row, and never forces the page wider.
MAIN_CSS = """
:host { flex: 1 1 500px; min-width: 0 !important; max-width: 100%; }
"""

#: Columns of at least FIGURE_MIN_WIDTH and of 1/columns of the width, at most ``columns``.
_GRID_CSS = """
:host {{
  display: grid !important;
  grid-template-columns: repeat(auto-fill,
    minmax(min(100%, max({min}px, 100% / {columns} - 1px)), 1fr));
  width: calc(100% - 10px) !important;
}}
"""


def figure_grid(figures: Sequence, css_classes: Sequence[str] = ()) -> pn.Column:
    """The Bokeh ``figures`` in a grid of equal columns of at least :data:`FIGURE_MIN_WIDTH`.

    At most one row of all the figures, else as many columns as fit (4 profiles: 4, 2 or 1).

    A Column restyled as a CSS grid (its children are direct children of its shadow root;
    a FlexBox wraps them in one more element).
    """
    panes = [pn.pane.Bokeh(fig, sizing_mode="stretch_width", margin=(0, 2)) for fig in figures]
    css = _GRID_CSS.format(min=FIGURE_MIN_WIDTH, columns=len(figures))
    return pn.Column(*panes, sizing_mode="stretch_width", stylesheets=[css],
                     css_classes=list(css_classes))


def page_row(sidebar, main) -> pn.FlexBox:
    """Sidebar and main column side by side, wrapping to a stack on a narrow screen."""
    sidebar.stylesheets = [*sidebar.stylesheets, sidebar_css]
    main.stylesheets = [*main.stylesheets, MAIN_CSS]
    return pn.FlexBox(sidebar, main, flex_wrap="wrap", align_items="flex-start",
                      sizing_mode="stretch_width", css_classes=["page-row"])
