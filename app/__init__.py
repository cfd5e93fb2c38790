"""Panel web explorer of the exact mu(I) solutions computed by :mod:`muI_core`.

The package is a thin view: :mod:`app.state` holds every piece of state in
``param.Parameterized`` classes (testable without a browser), :mod:`app.plots`
builds the Bokeh figures and updates their data sources in place, and
:mod:`app.explorer` assembles the page served by ``panel serve app/explorer.py``.
"""
