"""The latency floor: a bare Panel page with one slider and one line.

Served next to the explorer by ``benchmarks/browser_latency.py``: the time from
a slider change to new data in this page's ColumnDataSource is what Panel and
Bokeh themselves cost, the floor the explorer is compared with.
"""

import numpy as np
import panel as pn
from bokeh.models import ColumnDataSource
from bokeh.plotting import figure

pn.extension(notifications=False)

x = np.linspace(0.0, 1.0, 401)
source = ColumnDataSource(data={"x": x, "y": x}, name="floor")
fig = figure(height=300, sizing_mode="stretch_width")
fig.line("x", "y", source=source)
slider = pn.widgets.FloatSlider(name="p", start=0.1, end=3.0, step=0.001, value=1.0,
                                css_classes=["floor-slider"])


def _update(event) -> None:
    source.data = {"x": x, "y": x**event.new}


slider.param.watch(_update, "value")
pn.Column(slider, pn.pane.Bokeh(fig, sizing_mode="stretch_width")).servable(title="floor")
