"""Independent reference computations for the paper tests.

Written directly from the paper's equations, with scipy quadrature and root
finding, and deliberately *not* sharing code with ``muI_core`` or
``paper.numerics``: the plane-shear critical height is solved in the physical
depth variable z (grain diameters below the moving plate) instead of the scaled
variable used elsewhere, and the Poiseuille velocity is integrated from the shear
stress balance.

Material: glass beads of Jop, Forterre & Pouliquen (2005), quoted in Sect. 1 of
the paper: mu_s = tan(20.9 deg), mu_2 = tan(32.76 deg), I0 = 0.279.
"""

from __future__ import annotations

import math
import warnings

from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

MU_S = math.tan(math.radians(20.9))  # paper Sect. 1
MU_2 = math.tan(math.radians(32.76))  # paper Sect. 1
I0 = 0.279  # paper Sect. 1
PHI_MAX, ZETA = 0.6, 0.2  # paper Eq. 5 and Sect. 1
KAPPA = (MU_2 - MU_S) / MU_S

_Q = {"epsabs": 0.0, "epsrel": 1e-12, "limit": 500}


def _quiet_quad(f, a, b, **kw):
    """quad without IntegrationWarning: near the ends of a root bracket the integrand is
    nearly singular (I -> inf at mu_2), and there only the sign of the mismatch matters."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        return quad(f, a, b, **kw, **_Q)[0]


def I_full(mu: float) -> float:
    """Inverse of Eq. 3: I = I0 (mu - mu_s)/(mu_2 - mu); 0 below mu_s."""
    if mu <= MU_S:
        return 0.0
    return I0 * (mu - MU_S) / (MU_2 - mu)


def I_linear(mu: float) -> float:
    """Inverse of Eq. 4: I = I0 (mu - mu_s)/(mu_2 - mu_s); 0 below mu_s."""
    return max(mu - MU_S, 0.0) * I0 / (MU_2 - MU_S)


def mu_full(I: float) -> float:
    """Eq. 3."""
    return MU_S + (MU_2 - MU_S) / (I0 / I + 1.0)


def lambda_c(alpha: float, eps: float) -> float:
    """Critical height: the layer z in [0, L] with mu(z=L) = mu_s carries u* from 1 to 0.

    With z the depth in grain diameters, P* = 1 + eps z, tau/P0 = mu_s (1 + eps L) and
    I = alpha |du*/dz| / sqrt(P*) (definition of I in the paper's scales), so
    alpha = integral_0^L sqrt(1 + eps z) I(mu_s (1 + eps L)/(1 + eps z)) dz.
    """
    def mismatch(L):
        k1 = MU_S * (1.0 + eps * L)
        val = _quiet_quad(lambda z: math.sqrt(1 + eps * z) * I_full(k1 / (1 + eps * z)), 0.0, L)
        return val - alpha

    hi = KAPPA / eps * (1 - 1e-14)  # top friction mu_s (1 + eps L) < mu_2
    lo = 1e-8 * math.sqrt(alpha / eps)
    return brentq(mismatch, lo, hi, xtol=1e-300, rtol=1e-14, maxiter=500)


def shear_k1(Lambda: float, alpha: float, eps: float) -> float:
    """Full-gap plane shear (Lambda < Lambda_c): k1 from integral_0^1 gdot* dy* = 1 (Eq. 12)."""
    def gdot(y, k1):
        P = 1 + eps * Lambda * (1 - y)
        return Lambda / alpha * math.sqrt(P) * I_full(k1 / P)

    def mismatch(k1):
        return _quiet_quad(gdot, 0.0, 1.0, args=(k1,)) - 1.0

    return brentq(mismatch, MU_S * (1 + eps * Lambda), MU_2 * (1 - 1e-10), xtol=1e-300,
                  rtol=1e-14)


def shear_u(y: float, Lambda: float, alpha: float, eps: float, k1: float) -> float:
    """u*(y*) = integral_0^y gdot* (full gap, u*(0) = 0)."""
    def gdot(t):
        P = 1 + eps * Lambda * (1 - t)
        return Lambda / alpha * math.sqrt(P) * I_full(k1 / P)

    return quad(gdot, 0.0, y, **_Q)[0]


def channel_u(y: float, Lambda: float, beta: float, law: str = "full") -> float:
    """Poiseuille u*(y*) for 0 <= y* <= 1/2: tau* = beta^2 (1/2 - y*), I = beta gdot*/Lambda."""
    inv = I_full if law == "full" else I_linear
    y_c = 0.5 - MU_S / beta ** 2
    if y_c <= 0:
        return 0.0
    return quad(lambda t: Lambda / beta * inv(beta ** 2 * (0.5 - t)), 0.0, min(y, y_c), **_Q)[0]


def channel_umax(Lambda: float, beta: float, law: str = "full") -> float:
    """Maximum velocity, the velocity of the plug."""
    return channel_u(0.5, Lambda, beta, law)


def channel_u_closed(y: float, Lambda: float, beta: float) -> float:
    """Full-law profile from integrating Eq. 26 by hand (for y <= y_c)."""
    b2 = beta ** 2
    return Lambda * I0 / beta ** 3 * ((MU_2 - MU_S) * math.log((MU_2 - b2 / 2 + b2 * y)
                                                               / (MU_2 - b2 / 2)) - b2 * y)


def bingham_umax(Lambda: float, beta: float) -> float:
    """Linear law: u*_m = Lambda I0 (beta^2 - 2 mu_s)^2 / (8 beta^3 (mu_2 - mu_s))."""
    return Lambda * I0 * (beta ** 2 - 2 * MU_S) ** 2 / (8 * beta ** 3 * (MU_2 - MU_S))
