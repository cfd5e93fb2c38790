"""The regime map's fast isolines (``app.extra_views._MonotoneIsolines``) against contourpy.

The reference is contourpy's serial generator (an independent, well-kept marching-squares
implementation) over the same grid: the fast path must give the same vertices (to rounding),
for fields rising or falling along either axis, at levels across and outside the field's
range, and must not be used for a field it does not apply to.
"""

from __future__ import annotations

import contourpy
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import muI_core as core
from app.extra_views import RegimeMap, _contour_generator, _MonotoneIsolines

_MAP = RegimeMap(n=96)


def _reference(x, y, z, level):
    gen = contourpy.contour_generator(x, y, z, name="serial")
    return [line for line in gen.lines(level) if len(line) >= 2]


@settings(max_examples=60, deadline=None)
@given(mu_s=st.floats(0.1, 0.6), dmu=st.floats(0.01, 1.0), I0=st.floats(0.01, 3.0),
       flip=st.sampled_from([(1, 1), (1, -1), (-1, 1), (-1, -1)]), u=st.floats(-0.1, 1.1))
def test_same_vertices_as_contourpy(mu_s, dmu, I0, flip, u):
    _MAP.refresh(core.Rheology(mu_s, mu_s + dmu, I0))
    z = _MAP._lc[::flip[0], ::flip[1]]
    x, y = _MAP.log_alpha, _MAP.log_epsilon
    # Levels from below the minimum to above the maximum (log-uniform in the field).
    level = float(np.exp(np.log(z.min()) + u * (np.log(z.max()) - np.log(z.min()))))
    ours, ref = _MonotoneIsolines(x, y, z).lines(level), _reference(x, y, z, level)
    assert len(ours) == len(ref) <= 1
    if ref:
        a, b = ours[0], ref[0]
        assert a.shape == b.shape
        a = a if np.allclose(a[0], b[0], atol=1e-12) else a[::-1]  # contourpy's direction
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)


def test_regime_map_uses_it_and_falls_back_otherwise():
    _MAP.refresh(core.Rheology(0.38, 0.64, 0.279))
    assert isinstance(_MAP._lc_contours, _MonotoneIsolines)
    x = np.linspace(-1, 1, 40)
    X, Y = np.meshgrid(x, x)
    bowl = X**2 + Y**2  # not monotone: contourpy's closed circle
    assert not _MonotoneIsolines.applies(bowl)
    assert not isinstance(_contour_generator(x, x, bowl), _MonotoneIsolines)
    with_nan = _MAP._lc.copy()
    with_nan[3, 5] = np.nan
    assert not _MonotoneIsolines.applies(with_nan)
