r"""Critical height :math:`\Lambda_{critical}` of plane shear with gravity (Sect. 4.3-4.4).

Above a depth :math:`\Lambda_{critical}\,d` below the moving plate the stress
ratio :math:`\tau/P` falls below :math:`\mu_s` and the material is static.

The exact value follows from the localised solution alone: with the yield
point at the bottom of the flowing layer, :math:`k_1 = \mu_s P^*(y_c)`, and the
top friction is :math:`\mu_{top} = k_1 = \mu_s (1 + \varepsilon\Lambda_{critical})`.
Writing :math:`\rho_{top} = (\mu_{top}-\mu_s)/(\mu_2-\mu_s)`, so that
:math:`\varepsilon\Lambda_{critical} = \kappa\,\rho_{top}`, the condition
:math:`u^*(1) = 1` on the closed-form velocity (Eq. 13) reads

.. math::

    \alpha\,\varepsilon = I_0\,\kappa\,(1+\kappa\rho_{top})^{3/2} H(\rho_{top}),

a single equation in :math:`\rho_{top}` whose right-hand side is increasing
(see :mod:`muI_core._kernels` for :math:`H`). Hence
:math:`\Lambda_{critical} = G(\alpha\varepsilon)/\varepsilon`: the critical height
depends on :math:`\alpha` and :math:`\varepsilon` only through their product
and a prefactor. As :math:`\alpha\varepsilon \to 0`, :math:`H \approx \rho^2/2`
gives :math:`\Lambda_{critical} \to \sqrt{2\kappa/I_0}\,\sqrt{\alpha/\varepsilon}`;
for the full law :math:`\Lambda_{critical} < \kappa/\varepsilon` always (the
top friction cannot exceed :math:`\mu_2`).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.interpolate import CubicHermiteSpline

from . import _kernels as K
from . import _validation as v
from .errors import ParameterError
from .rheology import GLASS_BEADS, Rheology

__all__ = ["lambda_critical", "lambda_critical_approx", "APPROXIMATIONS"]

# alpha*epsilon/(I0 kappa) below this: the asymptote rho = sqrt(2 X/(I0 kappa)) is exact to
# rounding (the first correction is O(rho) relative), and H(rho) would underflow.
_TINY_Q = 1e-40


def _tiny_x(rheology):
    """alpha*epsilon below which the small-X asymptote is exact to rounding."""
    return _TINY_Q * rheology.I0 * rheology.kappa


#: The paper's fitted prefactor A of Lambda_critical ~ A sqrt(alpha/epsilon) (Eq. 22);
#: the exact small-alpha*epsilon limit is sqrt(2 kappa / I0) (2.216 for glass beads).
LAMBDA_CRITICAL_FIT_A = 2.2
_THETA_MAX = 700.0  # exp(-700) ~ 1e-304: beyond, 1 - rho_top is not representable
_THETA_MIN = -340.0
# Linear law: rho = exp(theta) is unbounded; beyond kappa*alpha*eps/I0 = _HUGE_Q
# (rho ~ 1e60/kappa, below e**150 for every kappa >= 1e-3)
# the large-rho form of the top condition is exact to rounding (see _linear_huge).
_HUGE_Q = 1e90


def _huge_x(rheology):
    """alpha*epsilon beyond which the linear law uses its large-rho form."""
    return _HUGE_Q * rheology.I0 / rheology.kappa
_THETA_MAX_LINEAR = 150.0


_TABLE_STEP = 0.01  # node spacing in ln(alpha*epsilon) of the table of the root


def _theta_max(law):
    return _THETA_MAX if law == "full" else _THETA_MAX_LINEAR


def _linear_huge(x, kappa, I0, xp):
    """rho_top for the linear law when alpha*eps is huge.

    For the linear law I0 kappa w^3 H = (2 I0 / (3 kappa)) (w - 1)^2 (2w + 1), a
    cubic in w = sqrt(1 + kappa rho); 2w^3 - 3w^2 + 1 = 2(w - 1/2)^3 + O(w), so
    w = (3 kappa x / (4 I0))^(1/3) + 1/2 up to a relative O(w^-2) < 1e-40 here.
    """
    w = (0.75 * kappa * x / I0) ** (1.0 / 3.0) + 0.5
    return (w * w - 1.0) / kappa


def _unpack(theta, law, xp):
    """Reduced top friction rho, its complement 1 - rho and d rho / d theta."""
    if law == "full":
        if xp is K.ScalarMath:
            rho = 1.0 / (1.0 + math.exp(-theta))
            rho_c = 1.0 / (1.0 + math.exp(theta))
        else:  # expit(theta), expit(-theta) from one exponential, finite on the bracket
            rho_c = np.exp(-theta)  # [_THETA_MIN, _THETA_MAX]: e**340 ~ 1e147 at most
            rho = rho_c + 1.0
            np.divide(1.0, rho, out=rho)
            rho_c *= rho
        return rho, rho_c, rho * rho_c
    rho = xp.exp(theta)
    return rho, 1.0 + 0.0 * rho, rho


def _residual(theta, log_x, kappa, I0, law, xp):
    """g = ln(I0 kappa (1+kappa rho)^{3/2} H(rho)) - ln(alpha eps) and dg/dtheta."""
    rho, rho_c, jac = _unpack(theta, law, xp)
    w2 = 1.0 + kappa * rho
    if xp is K.ScalarMath:
        H, h = K.antiderivative_and_integrand(rho, rho_c, kappa, law)
    else:
        H = K.antiderivative(rho, rho_c, kappa, law, xp)
        h = K.integrand(rho, rho_c, kappa, law, xp)
    g = math.log(I0 * kappa) + 1.5 * xp.log(w2) + xp.log(H) - log_x
    dg = jac * (1.5 * kappa / w2 + h / H)
    return g, dg, rho, rho_c


def _initial_theta(x, kappa, I0, law, xp):
    rho_small = xp.sqrt(2.0 * x / (I0 * kappa))
    if law == "linear":
        return xp.log(rho_small)
    # full law: small-X asymptote, or ln(1/(1-rho)) ~ X (1+kappa) / (I0 kappa) for large X
    large = x * (1.0 + kappa) / (I0 * kappa)
    if xp is K.ScalarMath:
        r = min(rho_small, 0.5)
        return max(math.log(r / (1.0 - r)), large - 1.0)
    r = np.minimum(rho_small, 0.5)
    return np.maximum(np.log(r / (1.0 - r)), large - 1.0)


def top_reduced_friction_scalar(x: float, rheology: Rheology):
    """(rho_top, 1 - rho_top) of the critical layer for alpha*epsilon = x > 0."""
    kappa, I0, law = rheology.kappa, rheology.I0, rheology.law
    if x < _TINY_Q * I0 * kappa:  # _tiny_x
        rho = math.sqrt(2.0 * x / (I0 * kappa))
        return rho, 1.0 - rho
    if law == "linear" and x > _huge_x(rheology):
        return _linear_huge(x, kappa, I0, K.ScalarMath), 1.0
    log_x = math.log(x)
    lo, hi = _THETA_MIN, (_THETA_MAX if law == "full" else _THETA_MAX_LINEAR)  # _theta_max
    theta = _table_start(log_x, rheology)
    if theta is None:
        theta = min(max(_initial_theta(x, kappa, I0, law, K.ScalarMath), lo), hi)
    for _ in range(200):
        g, dg, rho, rho_c = _residual(theta, log_x, kappa, I0, law, K.ScalarMath)
        if g < 0.0:
            lo = theta
        else:
            hi = theta
        step = g / dg
        new = theta - step
        inside = lo <= new <= hi
        if not inside:
            new = 0.5 * (lo + hi)
        converged = inside and abs(step) <= 1e-9 * max(1.0, abs(theta))
        theta = new
        if converged and abs(step) <= 1e-8:
            # rho(new) to first order in the step, as in _newton_array: the next term is below
            # rounding, as |rho''| <= |rho'| for both maps (expit and exp)
            d_rho = step * rho
            if law == "full":
                d_rho *= rho_c
                return rho - d_rho, rho_c + d_rho
            return rho - d_rho, rho_c
        if converged or hi - lo <= 4e-16 * max(1.0, abs(hi)):
            break
    rho, rho_c, _ = _unpack(theta, law, K.ScalarMath)
    return rho, rho_c


def _product_overflow(alpha, epsilon):
    return ParameterError("alpha, epsilon", (alpha, epsilon),
                          "alpha*epsilon below the largest double (1.8e308) for the linear law",
                          "Lambda_critical depends on their product")


def critical_layer(alpha: float, epsilon: float, rheology: Rheology):
    """(Lambda_critical, rho_top, 1 - rho_top) for scalars alpha > 0, epsilon > 0.

    For alpha*epsilon below _tiny_x the asymptote is used in the form
    sqrt(2 kappa / I0) sqrt(alpha) / sqrt(epsilon), which stays finite (and exact
    to rounding) even where the product alpha*epsilon underflows.
    """
    kappa = rheology.kappa
    x = alpha * epsilon
    if x == math.inf:  # full law: the top friction is mu_2 to rounding
        if rheology.law == "full":
            return kappa / epsilon, 1.0, 0.0
        raise _product_overflow(alpha, epsilon)
    if x < _TINY_Q * rheology.I0 * kappa:  # _tiny_x
        Lambda_critical = math.sqrt(2.0 * kappa / rheology.I0) * (
            math.sqrt(alpha) / math.sqrt(epsilon))
        rho = epsilon * Lambda_critical / kappa
        return Lambda_critical, rho, 1.0 - rho
    rho, rho_c = top_reduced_friction_scalar(x, rheology)
    return kappa * rho / epsilon, rho, rho_c


def _newton_array(theta, log_x, kappa, I0, law):
    """Safeguarded Newton on every entry of 1-D theta; bisection fallback -> theta, rho, 1-rho.

    The residual is increasing in theta, so each iterate that is not inside
    the running bracket [lo, hi] is replaced by the bisection point. An entry
    stops once its Newton step is below 1e-9 (after taking it): with
    quadratic convergence the remaining error is then far below rounding.
    """
    # First pass on the whole array, without the bracket bookkeeping: from the table's start
    # nearly every entry is done here. Since g is increasing, a step inside the initial
    # bracket also lies inside the running one.
    g, dg, rho, rho_c = _residual(theta, log_x, kappa, I0, law, K.ArrayMath)
    step = g / dg
    new = theta - step
    size = np.abs(step)
    done = (size <= 1e-9 * np.maximum(1.0, np.abs(theta))) & (new >= _THETA_MIN) & (
        new <= _theta_max(law))
    if done.all():
        if size.max() <= 1e-8:  # rho(new) to first order in the step: the next term is below
            # rounding, as |rho''| <= |rho'| for both maps (expit and exp)
            d_rho = step * rho
            if law == "full":
                d_rho *= rho_c
                return new, rho - d_rho, rho_c + d_rho
            return new, rho - d_rho, rho_c
        return (new, *_unpack(new, law, K.ArrayMath)[:2])
    theta = np.where(done, new, theta)
    lo = np.full(theta.shape, _THETA_MIN)
    hi = np.full(theta.shape, _theta_max(law))
    active = np.flatnonzero(~done)
    for _ in range(300):
        th = theta[active]
        g, dg, _, _ = _residual(th, log_x[active], kappa, I0, law, K.ArrayMath)
        neg = g < 0.0
        lo_i = np.where(neg, th, lo[active])
        hi_i = np.where(neg, hi[active], th)
        step = g / dg
        new = th - step
        outside = ~((lo_i <= new) & (new <= hi_i))
        new = np.where(outside, 0.5 * (lo_i + hi_i), new)
        done = (~outside & (np.abs(step) <= 1e-9 * np.maximum(1.0, np.abs(th)))) | (
            hi_i - lo_i <= 4e-16 * np.maximum(1.0, np.abs(hi_i)))
        theta[active], lo[active], hi[active] = new, lo_i, hi_i
        active = active[~done]
        if active.size == 0:
            break
    return (theta, *_unpack(theta, law, K.ArrayMath)[:2])


@functools.lru_cache(maxsize=32)
def _theta_spline(rheology: Rheology):
    """Cubic Hermite table of the root theta*(ln(alpha*eps)), for initial guesses.

    Nodes every 0.01 in ln X; the slopes are exact (d theta / d ln X = 1 / g').
    Built once per rheology in ~10 ms; accurate to ~1e-10, so the first Newton
    step (error ~1e-20 after it) is also the last.
    """
    kappa, I0, law = rheology.kappa, rheology.I0, rheology.law
    top = 700.0 * I0 * kappa / (1.0 + kappa) if law == "full" else _huge_x(rheology)
    log_x = np.arange(math.log(max(_tiny_x(rheology), 1e-300)), math.log(min(top, 1e300)),
                      _TABLE_STEP)
    if log_x.size < 2:  # tiny I0: every alpha*eps is past the table; Newton starts unaided
        return None, math.inf, -math.inf, (), ()
    theta = np.clip(_initial_theta(np.exp(log_x), kappa, I0, law, K.ArrayMath),
                    _THETA_MIN, _theta_max(law))
    theta = _newton_array(theta, log_x, kappa, I0, law)[0]
    _, dg, _, _ = _residual(theta, log_x, kappa, I0, law, K.ArrayMath)
    slope = 1.0 / dg
    spline = CubicHermiteSpline(log_x, theta, slope, extrapolate=False)
    return spline, float(log_x[0]), float(log_x[-1]), theta.tolist(), (_TABLE_STEP * slope).tolist()


#: The table last looked up, by identity: hashing a Rheology (six fields) for the
#: lru_cache costs about as much as the Hermite evaluation itself.
_LAST_TABLE: tuple = (None, None)


def _table(rheology: Rheology):
    global _LAST_TABLE
    last_rheology, table = _LAST_TABLE
    if last_rheology is not rheology:
        table = _theta_spline(rheology)
        _LAST_TABLE = (rheology, table)
    return table


def _table_start(log_x: float, rheology: Rheology):
    """theta* from the table at one point (pure Python cubic Hermite), or None outside it."""
    _, first, last, theta, slope = _table(rheology)
    if not first <= log_x < last:
        return None
    t = (log_x - first) / _TABLE_STEP
    i = min(int(t), len(theta) - 2)
    u = t - i
    v = 1.0 - u
    return (v * v * ((1.0 + 2.0 * u) * theta[i] + u * slope[i])
            + u * u * ((3.0 - 2.0 * u) * theta[i + 1] - v * slope[i + 1]))


def _top_reduced_friction_array(x: np.ndarray, rheology: Rheology):
    kappa, I0, law = rheology.kappa, rheology.I0, rheology.law
    xs = np.maximum(x, max(_tiny_x(rheology), 1e-300))  # (subnormal products: log-safe)
    if law == "linear":
        xs = np.minimum(xs, _huge_x(rheology))
    log_x = np.log(xs)
    spline, first, last, _, _ = _theta_spline(rheology)
    inside = (log_x >= first) & (log_x <= last)
    if inside.all():
        theta = spline(log_x)
    else:
        theta = np.empty(log_x.shape)
        out = ~inside
        with np.errstate(divide="ignore", over="ignore"):  # tiny I0: +-inf, clipped below
            theta[out] = np.clip(_initial_theta(xs[out], kappa, I0, law, K.ArrayMath),
                                 _THETA_MIN, _theta_max(law))
        if np.any(inside):
            theta[inside] = spline(log_x[inside])
    # The bracketed pass indexes entries by flat position: solve on the flat arrays.
    theta, rho, rho_c = (a.reshape(x.shape) for a in
                         _newton_array(theta.ravel(), log_x.ravel(), kappa, I0, law))
    tiny = x < _tiny_x(rheology)
    if np.any(tiny):  # asymptote; the caller forms Lambda_critical itself where x underflows
        rho[tiny] = np.sqrt(2.0 * (x[tiny] / (I0 * kappa)))
    if law == "linear":
        huge = x > _huge_x(rheology)
        if np.any(huge):
            rho = np.where(huge, _linear_huge(np.where(huge, x, 1.0), kappa, I0, K.ArrayMath), rho)
    return rho, rho_c


def _validated_pair(alpha, epsilon):
    scalar = np.ndim(alpha) == 0 and np.ndim(epsilon) == 0
    if scalar:
        return True, v.positive("alpha", alpha), v.positive("epsilon", epsilon, allow_zero=True)
    a = v.positive_array("alpha", alpha)
    e = v.positive_array("epsilon", epsilon, allow_zero=True)
    try:
        a, e = np.broadcast_arrays(a, e)
    except ValueError:
        raise ParameterError(
            "alpha, epsilon", (np.shape(alpha), np.shape(epsilon)), "shapes that broadcast together"
        ) from None
    return False, a, e


def lambda_critical(alpha, epsilon, rheology: Rheology = GLASS_BEADS):
    r"""Thickness of the sheared layer over a deep static bed, in grain diameters.

    Parameters
    ----------
    alpha : float or array_like
        Dimensionless plate velocity :math:`\alpha = U_0/\sqrt{P_0/\rho_s}` [-], > 0.
    epsilon : float or array_like
        Dimensionless weight :math:`\varepsilon = \rho g d / P_0` [-], >= 0.
    rheology : Rheology, optional
        Material and friction law (default: glass beads, full law).

    Returns
    -------
    float or ndarray
        :math:`\Lambda_{critical} = H_{critical}/d` [-]. A plane-shear cell
        deeper than this flows only in its top :math:`\Lambda_{critical}` grain
        diameters. ``inf`` where ``epsilon == 0`` (without gravity the stress
        ratio is uniform and the whole gap always flows). Scalars in give a
        float; arrays broadcast (numpy rules) and give an ndarray.

    Raises
    ------
    ParameterError
        Non-finite or negative input (``alpha`` must be > 0); ``"mu_s, mu_2"``
        when :math:`\mu_2/\mu_s` is outside [1.001, 1001] (the verified range);
        ``"alpha, epsilon"`` when their product overflows with the linear law
        (with the full law the top friction is then :math:`\mu_2` to rounding
        and :math:`\Lambda_{critical} = \kappa/\varepsilon`).

    Notes
    -----
    Solves the top-plate condition of the localised solution (Sect. 4.2,
    Eq. 13 with :math:`\tau/P = \mu_s` at the bottom of the layer) for the top
    friction by safeguarded Newton iteration on the logit of the reduced
    friction, bracketed so that it always converges; the paper instead
    bisects on :math:`\Lambda`. See the module docstring for the equation and
    the exact scaling :math:`\Lambda_{critical} = G(\alpha\varepsilon)/\varepsilon`.

    Examples
    --------
    >>> round(lambda_critical(0.01, 0.01), 4)   # the paper's A = 2.2 (Eq. 22)
    2.1963
    >>> lambda_critical(0.01, 0.0)
    inf
    >>> lambda_critical([1e-3, 1e-2, 1e-1], 0.01).shape
    (3,)
    """
    scalar, a, e = _validated_pair(alpha, epsilon)
    kappa = v.plane_shear_kappa(rheology)
    if scalar:
        if e == 0.0:
            return math.inf
        return critical_layer(a, e, rheology)[0]
    grav = e > 0.0
    every = bool(grav.all())
    if every or np.any(grav):
        a_g, e_g = (a, e) if every else (a[grav], e[grav])
        with np.errstate(over="ignore"):
            x = a_g * e_g
        if rheology.law == "linear" and np.any(x == math.inf):
            i = int(np.flatnonzero(x == math.inf)[0])
            raise _product_overflow(float(a_g[i]), float(e_g[i]))
        rho, _ = _top_reduced_friction_array(x, rheology)
        lc = kappa * rho / e_g
        tiny = x < _tiny_x(rheology)
        if np.any(tiny):  # the asymptote, also where the product alpha*epsilon underflows
            lc[tiny] = math.sqrt(2.0 * kappa / rheology.I0) * (
                np.sqrt(a_g[tiny]) / np.sqrt(e_g[tiny]))
        if every:
            return lc
        out = np.full(a.shape, np.inf)
        out[grav] = lc
        return out
    return np.full(a.shape, np.inf)


def _sqrt_ratio(a, e):
    return np.sqrt(a) / np.sqrt(e)  # sqrt(a/e) without overflow of the ratio


def _approx_fit(a, e, r, A):
    return A * _sqrt_ratio(a, e)


def _approx_simplified(a, e, r, A):
    return math.sqrt((r.mu_2 - r.mu_s) / (r.mu_s * r.I0)) * _sqrt_ratio(a, e)


def _approx_second_order(a, e, r, A):
    sqrt_zeta = np.sqrt(a) * np.sqrt(e) * math.sqrt(r.mu_s / (4.0 * r.I0 * (r.mu_2 - r.mu_s)))
    # sqrt(1+z) - sqrt(z) = 1 / (sqrt(1+z) + sqrt(z)): no cancellation for large z
    return _approx_simplified(a, e, r, A) / (np.hypot(1.0, sqrt_zeta) + sqrt_zeta)


def _approx_asymptotic(a, e, r, A):
    return math.sqrt(2.0 * (r.mu_2 - r.mu_s) / (r.mu_s * r.I0)) * _sqrt_ratio(a, e)


#: Approximations of Lambda_critical: name -> (function, description).
APPROXIMATIONS = {
    "fit": (_approx_fit,
            "A sqrt(alpha/epsilon), A = 2.2 fitted at alpha = epsilon = 1e-2 (Eq. 22)"),
    "simplified": (_approx_simplified,
                   "sqrt((mu_2-mu_s)/(mu_s I0)) sqrt(alpha/epsilon), linear shear (Eq. 24)"),
    "second_order": (_approx_second_order, "positive root of Eq. 21, i.e. Eq. 23"),
    "asymptotic": (_approx_asymptotic,
                   "sqrt(2 (mu_2-mu_s)/(mu_s I0)) sqrt(alpha/epsilon): exact as alpha*eps -> 0"),
}


def lambda_critical_approx(alpha, epsilon, rheology: Rheology = GLASS_BEADS,
                           method: str = "fit", A: float = LAMBDA_CRITICAL_FIT_A):
    r"""Approximate critical heights of Sect. 4.4, for comparison with the exact one.

    Parameters
    ----------
    alpha, epsilon : float or array_like
        As in :func:`lambda_critical` (here ``epsilon > 0``).
    rheology : Rheology, optional
    method : {"fit", "simplified", "second_order", "asymptotic"}
        ``"fit"``: :math:`A\sqrt{\alpha/\varepsilon}` (Eq. 22);
        ``"simplified"``: :math:`\sqrt{(\mu_2-\mu_s)/(\mu_s I_0)}\sqrt{\alpha/\varepsilon}`
        (Eq. 24, 1.57 for glass beads); ``"second_order"``: Eq. 23;
        ``"asymptotic"``: :math:`\sqrt{2(\mu_2-\mu_s)/(\mu_s I_0)}\sqrt{\alpha/\varepsilon}`,
        the exact limit of :func:`lambda_critical` for :math:`\alpha\varepsilon\to 0`
        (2.216 for glass beads; not in the paper).
    A : float, optional
        Prefactor of ``"fit"`` [-] (paper: 2.2).

    Returns
    -------
    float or ndarray
        Approximate :math:`\Lambda_{critical}` [-].

    Examples
    --------
    >>> round(lambda_critical_approx(1.0, 1.0, method="simplified"), 3)   # paper: 1.57
    1.567
    >>> round(lambda_critical_approx(1.0, 1.0, method="asymptotic"), 3)
    2.216
    """
    if method not in APPROXIMATIONS:
        raise ParameterError("method", method, "one of " + ", ".join(map(repr, APPROXIMATIONS)))
    A = v.positive("A", A)
    scalar, a, e = _validated_pair(alpha, epsilon)
    if (scalar and e == 0.0) or (not scalar and np.any(e == 0.0)):
        raise ParameterError("epsilon", 0.0, "epsilon > 0 (the approximations diverge at 0)")
    with np.errstate(over="ignore"):
        out = APPROXIMATIONS[method][0](np.asarray(a), np.asarray(e), rheology, A)
    if not np.all(np.isfinite(out)):
        raise ParameterError("alpha, epsilon, I0", (alpha, epsilon, rheology.I0),
                             "values whose approximate Lambda_critical is below 1.8e308")
    return float(out) if scalar else out
