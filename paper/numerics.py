r"""Independent numerical solutions used to check the paper's closed forms.

Nothing here calls the solvers of :mod:`muI_core`: every quantity is rebuilt
from the momentum balance with :func:`scipy.integrate.quad` and
:func:`scipy.optimize.brentq`, so agreement between these numbers, the paper's
formulas and :mod:`muI_core` is a genuine three-way check.

Plane shear (Sect. 4). The shear stress is uniform, :math:`\tau/P_0 = k_1`, and
:math:`P^* = 1 + \varepsilon\Lambda(1-y^*)`, so :math:`\mu = k_1/P^*` and

.. math::

    \dot\gamma^*(y^*) = \frac{\Lambda}{\alpha}\sqrt{P^*}\, I\!\left(\frac{k_1}{P^*}\right),

with :math:`I(\mu)` the inverse of the friction law (Eq. 12). With the depth
:math:`\xi = \varepsilon\Lambda(1-y^*)` and :math:`X = \varepsilon\Lambda_c`, the
condition "the layer of thickness :math:`\Lambda_c` carries :math:`u^*` from 1 to 0"
reads

.. math::

    \alpha\varepsilon = F(X) = \int_0^X \sqrt{1+\xi}\;
        I\!\left(\mu_s\frac{1+X}{1+\xi}\right) d\xi,

hence :math:`\Lambda_c = G(\alpha\varepsilon)/\varepsilon` with :math:`G = F^{-1}`.

Poiseuille (Sect. 5). :math:`\tau^* = \beta^2(1/2 - y^*)`, :math:`P^* = 1`,
:math:`\dot\gamma^* = (\Lambda/\beta)\, I(\tau^*)` where :math:`\tau^* > \mu_s`.
"""

from __future__ import annotations

import math
import warnings

from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

__all__ = [
    "inertial_number",
    "critical_F",
    "critical_G",
    "lambda_critical_quad",
    "plane_shear_k1_quad",
    "plane_shear_u_quad",
    "eq13_printed",
    "poiseuille_u_quad",
    "eq28_printed",
    "eq_umax_full_printed",
    "eq29_printed",
    "eq30_printed",
    "umax_bingham",
]

_QUAD = {"epsabs": 0.0, "epsrel": 1e-12, "limit": 400}


def inertial_number(mu, mu_s, mu_2, I0, law="full"):
    """Inverse friction law :math:`I(\\mu)`; zero below the yield threshold.

    Parameters
    ----------
    mu : float
        Stress ratio :math:`|\\tau|/P`.
    mu_s, mu_2, I0 : float
        Rheology constants.
    law : {"full", "linear"}
        Eq. (3) or Eq. (4).

    Returns
    -------
    float
        :math:`I \\ge 0` (``inf`` at or above :math:`\\mu_2` for the full law).
    """
    if mu <= mu_s:
        return 0.0
    if law == "linear":
        return I0 * (mu - mu_s) / (mu_2 - mu_s)
    if mu >= mu_2:
        return math.inf
    return I0 * (mu - mu_s) / (mu_2 - mu)


def critical_F(X, mu_s, mu_2, I0):
    """:math:`F(X) = \\alpha\\varepsilon` of the critical layer :math:`\\varepsilon\\Lambda_c = X`.

    Parameters
    ----------
    X : float
        :math:`\\varepsilon\\Lambda_c`, ``0 < X < (mu_2 - mu_s)/mu_s``.
    mu_s, mu_2, I0 : float
        Full-law constants.

    Returns
    -------
    float
    """
    kappa = (mu_2 - mu_s) / mu_s
    # I(mu_s (1+X)/(1+xi)) = I0 (X - xi) / (kappa - X + (1 + kappa) xi), exact algebra.
    def f(xi):
        return math.sqrt(1.0 + xi) * I0 * (X - xi) / (kappa - X + (1.0 + kappa) * xi)

    return quad(f, 0.0, X, **_QUAD)[0]


def critical_G(x, mu_s, mu_2, I0):
    """:math:`G(x) = \\varepsilon\\Lambda_c` at :math:`x = \\alpha\\varepsilon` (root of F).

    Parameters
    ----------
    x : float
        :math:`\\alpha\\varepsilon > 0` (up to about 3: beyond, G is kappa to rounding).
    mu_s, mu_2, I0 : float

    Returns
    -------
    float
    """
    kappa = (mu_2 - mu_s) / mu_s
    hi = kappa * (1.0 - 1e-15)
    # F(X) ~ I0 X^2 / (2 kappa) for small X: a bracket that scales with x.
    lo = min(0.5 * math.sqrt(2.0 * kappa * x / I0), 0.5 * kappa) * 1e-3
    return brentq(lambda X: critical_F(X, mu_s, mu_2, I0) - x, lo, hi,
                  xtol=1e-300, rtol=4e-15, maxiter=500)


def lambda_critical_quad(alpha, epsilon, mu_s, mu_2, I0):
    """Critical height :math:`\\Lambda_c = G(\\alpha\\varepsilon)/\\varepsilon` by quadrature."""
    return critical_G(alpha * epsilon, mu_s, mu_2, I0) / epsilon


def _shear_rate(y, k1, Lambda, alpha, epsilon, mu_s, mu_2, I0):
    P = 1.0 + epsilon * Lambda * (1.0 - y)
    return Lambda / alpha * math.sqrt(P) * inertial_number(k1 / P, mu_s, mu_2, I0)


def plane_shear_k1_quad(Lambda, alpha, epsilon, mu_s, mu_2, I0):
    """Shear stress :math:`k_1 = \\tau/P_0` of the plane-shear steady state.

    Returns
    -------
    k1 : float
    y_c : float
        Bottom of the flowing layer (0 when the whole gap flows).
    """
    if epsilon == 0.0:
        I = alpha / Lambda  # uniform shear, u* = y*
        return mu_s + (mu_2 - mu_s) * I / (I0 + I), 0.0
    Lc = lambda_critical_quad(alpha, epsilon, mu_s, mu_2, I0)
    if Lambda >= Lc:
        y_c = 1.0 - Lc / Lambda
        return mu_s * (1.0 + epsilon * Lc), y_c

    def mismatch(k1):
        # split at the yield point y*(k1 = mu_s P*) where the integrand has a kink
        y_yield = 1.0 - (k1 / mu_s - 1.0) / (epsilon * Lambda)
        pts = [y_yield] if 0.0 < y_yield < 1.0 else None
        with warnings.catch_warnings():
            # near k1 = mu_2 (bracket end) the integrand is nearly singular at y* = 1;
            # the value there only needs the right sign
            warnings.simplefilter("ignore", IntegrationWarning)
            return quad(_shear_rate, 0.0, 1.0,
                        args=(k1, Lambda, alpha, epsilon, mu_s, mu_2, I0),
                        points=pts, **_QUAD)[0] - 1.0

    lo = mu_s * (1.0 + epsilon * Lambda)
    hi = mu_2 * (1.0 - 1e-12)
    return brentq(mismatch, lo, hi, xtol=1e-300, rtol=4e-15, maxiter=500), 0.0


def plane_shear_u_quad(y, Lambda, alpha, epsilon, mu_s, mu_2, I0):
    """Velocity :math:`u^*(y^*)` of plane shear by quadrature of Eq. (12)."""
    k1, y_c = plane_shear_k1_quad(Lambda, alpha, epsilon, mu_s, mu_2, I0)
    if y <= y_c:
        return 0.0
    return quad(_shear_rate, y_c, y, args=(k1, Lambda, alpha, epsilon, mu_s, mu_2, I0),
                **_QUAD)[0]


def eq13_printed(y, k1, Lambda, alpha, epsilon, mu_s, mu_2, I0):
    """Eq. (13) of the paper, exactly as printed, with :math:`k_2 = 0`."""
    s = math.sqrt(Lambda * epsilon * (1.0 - y) + 1.0)
    log_term = (k1 ** 1.5 * I0 * (mu_s - mu_2) / (alpha * epsilon * mu_2 ** 2.5)
                * math.log((2 * mu_2 * s - 2 * math.sqrt(mu_2 * k1))
                           / (2 * mu_2 * s + 2 * math.sqrt(mu_2 * k1))))
    alg = 2 * I0 / (3 * alpha * epsilon * mu_2 ** 2) * (mu_2 * mu_s * s ** 3
                                                       + 3 * k1 * (mu_s - mu_2) * s)
    return log_term + alg


def poiseuille_u_quad(y, Lambda, beta, mu_s, mu_2, I0, law="full"):
    """Poiseuille velocity :math:`u^*(y^*)` for ``0 <= y <= 1/2`` by quadrature."""
    def rate(t):
        return Lambda / beta * inertial_number(beta ** 2 * (0.5 - t), mu_s, mu_2, I0, law)

    y_c = 0.5 - mu_s / beta ** 2
    if y_c <= 0.0:
        return 0.0
    return quad(rate, 0.0, min(y, y_c), **_QUAD)[0]


def eq28_printed(y, Lambda, beta, mu_s, mu_2, I0):
    """Full-law velocity of the lower half, the paper's Eq. (28) as printed (``y <= y_c``)."""
    b2 = beta ** 2
    arg = -(2 * b2 * y + 2 * mu_2 - b2) / (b2 - 2 * mu_2)
    return -Lambda * I0 / beta ** 3 * (b2 * y + (mu_s - mu_2) * math.log(arg))


def eq_umax_full_printed(Lambda, beta, mu_s, mu_2, I0):
    """Full-law maximum velocity, the unnumbered equation after Eq. (28), as printed."""
    b2 = beta ** 2
    return -Lambda * I0 / beta ** 3 * (b2 / 2 - mu_s
                                       + (mu_s - mu_2) * math.log((mu_2 - mu_s) / (mu_2 - b2 / 2)))


def eq29_printed(y, Lambda, beta, mu_s, mu_2, I0):
    """Bingham (linear-law) velocity, Eq. (29) as printed (``y <= y_c``)."""
    b2 = beta ** 2
    return I0 * Lambda / (2 * beta * (mu_s - mu_2)) * (b2 * y ** 2 + (2 * mu_s - b2) * y)


def eq30_printed(Lambda, beta, mu_s, mu_2, I0):
    """Bingham maximum velocity, Eq. (30) as printed (note the denominator mu_s - mu_2)."""
    return Lambda * I0 / (8 * beta ** 3) * (beta ** 2 - 2 * mu_s) ** 2 / (mu_s - mu_2)


def umax_bingham(Lambda, beta, mu_s, mu_2, I0):
    """Corrected Eq. (30), :math:`\\Lambda I_0(\\beta^2-2\\mu_s)^2/(8\\beta^3(\\mu_2-\\mu_s))`."""
    return Lambda * I0 / (8 * beta ** 3) * (beta ** 2 - 2 * mu_s) ** 2 / (mu_2 - mu_s)
