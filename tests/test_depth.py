"""The depth coordinate Lambda (1 - y*) of plane shear, which resolves very thin layers.

Reference: the localised layer integrated directly in depth z (grain diameters below
the moving plate), from the balance of Sect. 4 written in z: tau/P0 = k1 = mu_s P*(z_c),
P* = 1 + eps z, and -du*/dz = sqrt(P*) I(k1/P*)/alpha (definition of I, Eq. 2), with
u* = 0 at z_c = Lambda_critical, with Lambda_critical from the independent reference
(tests/reference.py). mpmath at 30 digits; nothing taken from muI_core's closed form.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest
import reference as ref

from muI_core import GLASS_BEADS, plane_shear

mp.mp.dps = 30


def _u_of_depth(z, z_c, alpha, eps, rh):
    """u*(z) for the localised layer of thickness z_c, by quadrature in z."""
    mu_s, mu_2, I0 = (mp.mpf(rh.mu_s), mp.mpf(rh.mu_2), mp.mpf(rh.I0))
    alpha, eps, z_c = mp.mpf(alpha), mp.mpf(eps), mp.mpf(z_c)
    k1 = mu_s * (1 + eps * z_c)

    def rate(t):  # -du*/dz
        P = 1 + eps * t
        mu = k1 / P
        I = I0 * (mu - mu_s) / (mu_2 - mu) if rh.law == "full" else I0 * (mu - mu_s) / (mu_2 - mu_s)
        return mp.sqrt(P) * I / alpha

    return mp.quad(rate, [mp.mpf(z), z_c]) if z < z_c else mp.mpf(0)


@pytest.mark.parametrize("law", ["full", "linear"])
@pytest.mark.parametrize(("Lambda", "alpha", "eps"), [(1e5, 1e-6, 10.0), (1e5, 1e-5, 5.0),
                                                      (50.0, 0.01, 0.01)])
def test_thin_layer_profile_in_depth(Lambda, alpha, eps, law):
    rh = GLASS_BEADS.with_law(law)
    res = plane_shear(Lambda, alpha, eps, rh, n=41)
    assert res.regime == "localized"
    z = res.depth
    assert z[-1] == 0.0 and z[0] == Lambda
    assert np.all(np.diff(z) < 0)  # strictly decreasing even where y* rounds to 1
    layer = res.u > 0
    z_c = ref.lambda_critical_mp(alpha, eps, ref.rheo_of(rh))
    assert res.Lambda_critical == pytest.approx(float(z_c), rel=1e-9)
    # the layer's deepest grid point is the yield point, at depth Lambda_critical
    assert z[np.argmax(res.y >= res.y_c)] == pytest.approx(res.Lambda_critical, rel=1e-15)
    np.testing.assert_allclose(res.pressure, 1 + eps * z, rtol=1e-14)
    for zi, ui in zip(z[layer], res.u[layer], strict=True):
        expected = float(_u_of_depth(zi, z_c, alpha, eps, rh))
        assert abs(ui - expected) <= 1e-9, (zi, ui, expected)


def test_depth_of_whole_gap_and_no_gravity():
    for eps in (0.0, 0.01):
        res = plane_shear(4.0, 0.1, eps, n=5)
        np.testing.assert_array_equal(res.depth, 4.0 * (1 - res.y))  # Lambda (1 - y*)
