"""The closed-form antiderivative H of ``muI_core._kernels`` against multiple-precision quadrature.

H(rho) = int_0^rho h(r) dr with h(r) = (I/I0)(r) / (1 + kappa r)^(5/2), I/I0 = r/(1 - r) (full
law) or r (linear law), is the velocity of plane shear (Eq. 13 of the seed paper, rewritten in
the reduced friction rho; see the module docstring of ``_kernels``). The reference integrates h
with ``mp.quad`` at 30 digits, written here from that definition. Through ``plane_shear`` the
suite checks H to 1e-9 only; here it is checked to a few ulps, on both sides of the switch
between its two forms (log1pmx form below z = 0.165, log1p form above), for scalars, for
profiles (``increasing=True``: the switch found by bisection, the series as long as the
profile's largest z needs) and for unordered arrays (masks).
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import reference as ref
from hypothesis import given
from hypothesis import strategies as st

from muI_core import _kernels as K

EPS = np.finfo(float).eps


def _H_mp(rho: float, kappa: float, law: str):
    """int_0^rho h(r) dr by Gauss-Legendre quadrature at ref.DPS digits (h is smooth on [0, rho],
    rho < 1 for the full law)."""
    with mp.workdps(ref.DPS):
        k = mp.mpf(kappa)
        if law == "full":
            def h(r):
                return r / ((1 - r) * (1 + k * r) ** mp.mpf(2.5))
        else:
            def h(r):
                return r / (1 + k * r) ** mp.mpf(2.5)
        # pieces a decade long in kappa r: h changes scale at kappa r ~ 1 (linear law: rho
        # up to 1e6)
        breaks = [mp.mpf(10) ** j / k for j in range(-3, 10) if mp.mpf(10) ** j / k < rho]
        return mp.quad(h, [0, *breaks, mp.mpf(rho)], method=ref.QUAD_METHOD)


def _rho_of_z(z: float, kappa: float) -> float:
    """Reduced friction at which z = 2b(w - 1)/((b - w)(b + 1)) (w = sqrt(1 + kappa rho),
    b = sqrt(1 + kappa)) takes the value z: w = b (z(b + 1) + 2) / (z(b + 1) + 2b)."""
    b = math.sqrt(1.0 + kappa)
    w = b * (z * (b + 1.0) + 2.0) / (z * (b + 1.0) + 2.0 * b)
    return (w - 1.0) * (w + 1.0) / kappa


def _complement(rho: float) -> float:
    with mp.workdps(ref.DPS):
        return float(1 - mp.mpf(rho))


def _ulps(value, exact) -> float:
    return float(abs(mp.mpf(float(value)) - exact) / (abs(exact) * EPS))


@ref.ci_settings(max_examples=120)
@given(kappa=ref.log_uniform(1e-3, 1e3), z=ref.log_uniform(1e-6, 3.0),
       spread=st.floats(1.05, 2.0))
def test_full_law_H_against_quadrature(kappa, z, spread):
    """Both forms of H (full law): 8 ulps in the log1pmx form (z < 0.165; ~6 measured), 48 in
    the log1p form, whose first-order terms cancel (measured: up to ~33 ulps at z = 0.165 and
    ~44 at z = 0.1, the switch before, for kappa ~ 0.01)."""
    zs = np.array([z / spread, z, z * spread])
    rho = np.array([_rho_of_z(float(v), kappa) for v in zs])
    rho_c = np.array([_complement(r) for r in rho])
    exact = [_H_mp(r, kappa, "full") for r in rho]
    profile = K.antiderivative(rho, rho_c, kappa, "full", K.ArrayMath, increasing=True)
    masked = K.antiderivative(rho[::-1].copy(), rho_c[::-1].copy(), kappa, "full", K.ArrayMath)
    for i, (r, r_c) in enumerate(zip(rho, rho_c, strict=True)):
        tol = 8.0 if zs[i] < 0.16 else 48.0  # (z here is z of the float rho, to rounding)
        scalar = K.antiderivative(r, r_c, kappa, "full", K.ScalarMath)
        for name, value in (("scalar", scalar), ("profile", profile[i]),
                            ("masked", masked[::-1][i])):
            assert _ulps(value, exact[i]) <= tol, (name, kappa, zs[i], _ulps(value, exact[i]))


@ref.ci_settings(max_examples=40)
@given(kappa=ref.log_uniform(1e-3, 1e3), rho=ref.log_uniform(1e-8, 1e6))
def test_linear_law_H_against_quadrature(kappa, rho):
    exact = _H_mp(rho, kappa, "linear")
    assert _ulps(K.antiderivative(rho, 1.0, kappa, "linear", K.ScalarMath), exact) <= 4.0
    array = K.antiderivative(np.array([rho]), None, kappa, "linear", K.ArrayMath)
    assert _ulps(array[0], exact) <= 4.0


@ref.ci_settings(max_examples=60)
@given(z=ref.log_uniform(1e-8, 0.165), scale=ref.log_uniform(1e-3, 1e3))
def test_log1pmx_series_against_mpmath(z, scale):
    """scale (log(1 + z) - z) to 2 ulps, for the scalar series and the array series at the
    length chosen for this z (the shortest whose next term is below 1e-18 of the result)."""
    with mp.workdps(ref.DPS + 20):
        exact = mp.mpf(scale) * (mp.log1p(mp.mpf(z)) - mp.mpf(z))
    assert _ulps(scale * K._log1pmx(z), exact) <= 2.0
    for z_max in (z, 0.165):
        assert _ulps(K._log1pmx_array(np.array([z]), scale, z_max)[0], exact) <= 2.0
