r"""Plane shear with gravity (Sect. 4 of the seed paper).

Granular material fills the gap between a fixed bottom plate (:math:`y^*=0`)
and a top plate (:math:`y^*=1`) that moves at :math:`U_0` under a normal
stress :math:`P_0`. With no pressure gradient the shear stress
:math:`\tau = k_1 P_0` is uniform while the pressure grows with depth,
:math:`P^* = 1 + \varepsilon\Lambda(1-y^*)`, so the stress ratio
:math:`\mu = k_1/P^*` is largest at the top. Either the whole gap flows, or the
bottom reaches the yield criterion :math:`\mu = \mu_s` at :math:`y_c` and only
the top :math:`\Lambda_{critical}` grain diameters flow over a static bed.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _kernels as K
from . import _validation as v
from ._results import FlowResult
from .critical_height import critical_layer
from .errors import ParameterError
from .rheology import GLASS_BEADS, Rheology

__all__ = ["plane_shear", "PlaneShearResult"]

#: Smallest representable 1 - rho at the moving plate, full law (I_top/I0 ~ 1 / this).
#: Beyond it the top plate would need I > 1e200 I0: far outside the dense regime
#: the mu(I) law describes, and beyond what double precision carries here.
_MIN_TOP_RHO_C = 1e-200
#: Largest reduced friction I/I0 at the moving plate, linear law (rho = e**150 ~ 1.4e65):
#: beyond it (1 + kappa rho)**(5/2) would overflow inside the root solve.
_MAX_LOG_RHO_LINEAR = 150.0
#: Largest gap: y_c = 1 - Lambda_critical/Lambda must stay distinguishable from 1.
_MAX_LAMBDA = 1e12
#: Thinnest flowing layer, as a fraction Lambda_critical/Lambda of the gap, that the grid in
#: y* = y/H resolves (the same limit as _MAX_LAMBDA for a layer one grain thick).
_MIN_LAYER_FRACTION = 1e-12
#: Below this reduced friction at the moving plate, H(rho)/H(rho_top) = (rho/rho_top)**2 to
#: rounding (relative correction ~ kappa rho_top <= 1e-17) and H itself may underflow.
_SMALL_RHO = 1e-20


def _too_fast(alpha, epsilon, Lambda, rheology, localized):
    """The moving plate would need an inertial number beyond double precision.

    The inertial number there is set by a combination of parameters, so all of them are
    named: over a static bed by alpha epsilon / I0 alone, otherwise also by Lambda.
    """
    I0 = rheology.I0
    limit = "1e200" if rheology.law == "full" else "1e65"
    if localized:
        names, values = "alpha, epsilon, I0", (alpha, epsilon, I0)
        combo = f"alpha*epsilon/I0 = {alpha * epsilon / I0:.3g}"
        fix = "lower alpha or epsilon, or raise I0"
    else:
        names, values = "alpha, Lambda, epsilon, I0", (alpha, Lambda, epsilon, I0)
        combo = (f"alpha/(Lambda I0) = {alpha / Lambda / I0:.3g}, "
                 f"epsilon*Lambda = {epsilon * Lambda:.3g}")
        fix = "lower alpha, or raise Lambda or I0"
    return ParameterError(
        names, values,
        f"a combination for which the inertial number at the moving plate stays below {limit} I0",
        f"here {combo}: the plate would shear the grains at I/I0 > {limit}, far outside the "
        f"dense regime and beyond double precision; {fix}")


def _too_thin(alpha, epsilon, Lambda, Lambda_critical):
    return ParameterError(
        "Lambda, alpha, epsilon", (Lambda, alpha, epsilon),
        f"a flowing layer Lambda_critical(alpha, epsilon) at least {_MIN_LAYER_FRACTION:g} "
        "of the gap Lambda",
        f"here Lambda_critical = {Lambda_critical:.3g} grain diameters in a gap of "
        f"{Lambda:.3g}: y* = y/H cannot resolve the layer; lower Lambda (the layer is the same "
        "for every Lambda > Lambda_critical) or raise alpha/epsilon")


def _too_slow(alpha, epsilon, Lambda, rheology):
    return ParameterError(
        "alpha, Lambda, epsilon", (alpha, Lambda, epsilon),
        "a combination for which the inertial number stays above 1e-290 I0 somewhere in the gap",
        f"here alpha/(Lambda I0) = {alpha / Lambda / rheology.I0:.3g} and epsilon*Lambda = "
        f"{epsilon * Lambda:.3g}: the shear rate underflows double precision; raise alpha")


@dataclasses.dataclass(frozen=True, eq=False)
class PlaneShearResult(FlowResult):
    r"""Steady plane-shear profile (returned by :func:`plane_shear`).

    Arrays run from the fixed plate (``y[0] = 0``) to the moving plate
    (``y[-1] = 1``) and are read-only.

    Attributes
    ----------
    Lambda, alpha, epsilon : float
        The dimensionless inputs :math:`\Lambda, \alpha, \varepsilon` [-].
    rheology : Rheology
    y : ndarray
        Height :math:`y^* = y/H` [-]. Uniform when the whole gap flows; in the
        localised regime (and ``n >= 3``) :math:`y_c` is a grid point and at
        least half the points lie in the flowing layer (``n = 2`` gives the
        two plates only).
    u : ndarray
        Velocity :math:`u^* = u/U_0` [-] (Eq. 13); 0 in the static bed.
    gamma_dot : ndarray
        Shear rate :math:`\dot\gamma^* = \dot\gamma H/U_0` [-] (Eq. 12).
    I : ndarray
        Inertial number [-].
    mu : ndarray
        Stress ratio :math:`\tau/P = k_1/P^*` [-]: equal to :math:`\mu(I)`
        where the material flows, below :math:`\mu_s` in the static bed.
    phi : ndarray
        Packing fraction :math:`\Phi_{max} - \zeta I` [-] (Eq. 5), computed a
        posteriori (the solution itself assumes uniform :math:`\Phi`).
    pressure : ndarray
        :math:`P^* = P/P_0 = 1 + \varepsilon\Lambda(1-y^*)` [-].
    depth : ndarray
        Depth below the moving plate in grain diameters, :math:`\Lambda(1-y^*)`
        [-]. Inside a localised layer it is computed from the layer's own
        coordinate, so it resolves layers far thinner than the rounding of
        :math:`y^*` (e.g. :math:`\Lambda = 10^5`): plot ``u`` against it there.
    shear_stress : float
        :math:`k_1 = \tau/P_0` [-], uniform.
    y_c : float
        Bottom of the flowing layer [-]; 0.0 when the whole gap flows.
    regime : {"full", "localized"}
    Lambda_critical : float
        :math:`\Lambda_{critical}(\alpha, \varepsilon)` [-] (``inf`` if
        :math:`\varepsilon = 0`); the flow is localised iff
        :math:`\Lambda > \Lambda_{critical}`.
    flowing_thickness : float
        Thickness of the flowing layer in grain diameters,
        :math:`\Lambda(1-y_c)` [-] (:math:`= \Lambda_{critical}` when localised).
    """

    Lambda: float
    alpha: float
    epsilon: float
    rheology: Rheology
    y: np.ndarray
    u: np.ndarray
    gamma_dot: np.ndarray
    I: np.ndarray
    mu: np.ndarray
    phi: np.ndarray
    pressure: np.ndarray
    depth: np.ndarray
    shear_stress: float
    y_c: float
    regime: str
    Lambda_critical: float
    flowing_thickness: float

    PROFILE_FIELDS = ("y", "u", "gamma_dot", "I", "mu", "phi", "pressure", "depth")

    def __repr__(self) -> str:
        return (f"PlaneShearResult(Lambda={self.Lambda:g}, alpha={self.alpha:g}, "
                f"epsilon={self.epsilon:g}, regime={self.regime!r}, "
                f"shear_stress={self.shear_stress:.6g}, y_c={self.y_c:.6g}, "
                f"Lambda_critical={self.Lambda_critical:.6g}, n={self.y.size})")


#: 3-point Gauss-Legendre on [0, 1]: nodes and weights (times 18).
_GAUSS = ((0.5 - 0.5 * math.sqrt(0.6), 5.0), (0.5, 8.0), (0.5 + 0.5 * math.sqrt(0.6), 5.0))


def _gauss_start(Lambda, alpha, el, kappa, I0, law):
    """Starting rho_b for _full_gap_state (see :func:`_gauss_estimate`), or 0.5 where the
    estimate is not a positive finite number (Lambda I0 or alpha/Lambda outside double
    precision: the bracketed solve then starts mid-bracket)."""
    try:
        rho_b = _gauss_estimate(Lambda, alpha, el, kappa, I0, law)
    except ZeroDivisionError:
        return 0.5
    return rho_b if 0.0 < rho_b < math.inf else 0.5


def _gauss_estimate(Lambda, alpha, el, kappa, I0, law):
    """Estimate of rho_b: u*(1) = 1 with Gauss quadrature in y* (no H).

    u*(1) = (Lambda/alpha) int_0^1 I sqrt(P*) dy*, with the reduced friction along
    rho P* = rho_b (1 + el) + (el/kappa) y*. With 3-point Gauss in y* this is linear in rho_b
    for the linear law (solved directly) and increasing and convex for the full law, where
    Newton from the uniform-shear estimate (I = alpha/Lambda at mid-depth) converges
    monotonically after its first step. Typically within 1e-11 of the root, so that one exact
    Newton step ends the solve (near the critical height, rho_b -> 0, within ~1e-5).
    """
    x_b = 1.0 + el
    c = el / kappa
    (y1, w1), (y2, w2), (y3, w3) = _GAUSS
    x1, x2, x3 = 1.0 + el * (1.0 - y1), 1.0 + el * (1.0 - y2), 1.0 + el * (1.0 - y3)
    s1, s2, s3 = w1 * math.sqrt(x1), w2 * math.sqrt(x2), w3 * math.sqrt(x3)
    a1, a2, a3 = x_b / x1, x_b / x2, x_b / x3  # rho_i = rho_b a_i + d_i at the nodes
    d1, d2, d3 = c * y1 / x1, c * y2 / x2, c * y3 / x3
    target = 18.0 * alpha / (Lambda * I0)  # the weights sum to 18
    x_mid = 1.0 + 0.5 * el
    I_guess = alpha / (Lambda * math.sqrt(x_mid))
    if law == "linear":
        rho_b = (target - (s1 * d1 + s2 * d2 + s3 * d3)) / (s1 * a1 + s2 * a2 + s3 * a3)
        return rho_b if rho_b > 0.0 else I_guess / I0
    rho_mid = I_guess / (I0 + I_guess)
    rho_b = max((rho_mid * x_mid - 0.5 * el / kappa) / x_b, 1e-3 * rho_mid)
    pole = (1.0 - d3) / a3  # rho_b at which the top node reaches rho = 1
    if not 0.0 < rho_b < pole:
        return rho_mid
    for _ in range(8):
        q1, q2, q3 = 1.0 - (rho_b * a1 + d1), 1.0 - (rho_b * a2 + d2), 1.0 - (rho_b * a3 + d3)
        g = s1 * (1.0 - q1) / q1 + s2 * (1.0 - q2) / q2 + s3 * (1.0 - q3) / q3
        dg = s1 * a1 / (q1 * q1) + s2 * a2 / (q2 * q2) + s3 * a3 / (q3 * q3)
        new = rho_b - (g - target) / dg
        if not math.isfinite(new):
            return rho_b
        if new <= 0.0:
            new = 0.1 * rho_b
        elif new >= pole:  # the top node would reach rho = 1
            new = 0.5 * (rho_b + pole)
        # the error after a step is ~C step**2 with C ~ 0.1-2 here: after a step below 1e-5 it
        # is below what the exact solve needs to stop after one evaluation (~1e-8)
        if abs(new - rho_b) <= 1e-5 * rho_b:
            return new
        rho_b = new
    return rho_b


def _full_gap_state(Lambda, alpha, epsilon, rheology):
    """Solve u*(1) = 1 with u*(0) = 0 for the reduced friction at both plates.

    Returns (rho_b, rho_t, rho_t_c): reduced friction at the bottom plate, at
    the top plate, and 1 - rho_t (carried separately, see _kernels).

    The unknown k1 in (mu_s (1 + eps Lambda), mu_2) is mapped monotonically to
    theta in R: rho_b = p (kappa - eps Lambda)/(kappa x_b) and
    1 - rho_t = (1 - p)(kappa - eps Lambda)/kappa with p = expit(theta), so both
    ends keep full relative precision; for the linear law rho_b = exp(theta).
    The residual ln(alpha_needed(theta)/alpha) is increasing in theta; Newton's
    method with its exact slope is safeguarded by bisection inside a running
    bracket, so it always converges; from the start of _gauss_start typically in one or two
    evaluations.
    """
    kappa, I0, law = rheology.kappa, rheology.I0, rheology.law
    el = epsilon * Lambda
    x_b = 1.0 + el
    span = kappa - el  # > 0 whenever the whole gap can flow (full law)
    log_L_I0_el = math.log(Lambda) + math.log(I0) - math.log1p(el) - math.log(alpha)
    xp = K.ScalarMath

    def state(theta):
        if law == "full":
            p = 1.0 / (1.0 + math.exp(-theta))
            q = 1.0 / (1.0 + math.exp(theta))
            rho_b = p * span / (kappa * x_b)
            rho_t_c = q * span / kappa
            d_rho_b = rho_b * q  # d rho_b / d theta
        else:
            rho_b = math.exp(theta)
            rho_t_c = 1.0
            d_rho_b = rho_b
        rho_t = (el + x_b * kappa * rho_b) / kappa
        return rho_b, rho_t, rho_t_c, d_rho_b

    def residual(theta, slope=True):
        """f(theta), df/dtheta (None when ``slope`` is false), whether df is exact, the state."""
        st = rho_b, rho_t, rho_t_c, d_rho_b = state(theta)
        rho_b_c = (rho_t_c * kappa + (1.0 + kappa) * el) / (kappa * x_b) if law == "full" else 1.0
        width = el * (1.0 + kappa * rho_b) / kappa  # rho_t - rho_b
        H_t, h_t = K.antiderivative_and_integrand(rho_t, rho_t_c, kappa, law)
        H_b, h_b = K.antiderivative_and_integrand(rho_b, rho_b_c, kappa, law)
        if H_t - H_b > K.WIDE * H_t and width > 0.0:  # the difference loses < 1/WIDE
            mean_h = (H_t - H_b) / width
        else:
            mean_h = K.mean_integrand(rho_b, rho_b_c, rho_t, rho_t_c, kappa, law, xp)
        w_t2 = 1.0 + kappa * rho_t
        f = log_L_I0_el + 2.5 * math.log(w_t2) + math.log(mean_h)
        if not slope:
            return f, None, False, st
        # d mean_h/d theta = (h_t rho_t' - h_b rho_b' - mean_h (rho_t' - rho_b')) / width,
        # with rho_t' = x_b rho_b'; for narrow intervals this is a difference of nearly equal
        # numbers, so use mean_h' = h'(midpoint) (rho_t' + rho_b') / 2 there instead.
        numerator = x_b * h_t - h_b - mean_h * el
        exact = numerator > 1e-8 * (x_b * h_t + h_b)
        if exact:
            d_log_mean = (numerator / width) * (d_rho_b / mean_h)
        else:
            mid, mid_c = 0.5 * (rho_b + rho_t), 0.5 * (rho_b_c + rho_t_c)
            d_log_mean = K.integrand_log_slope(mid, mid_c, kappa, law) * 0.5 * (1.0 + x_b) * d_rho_b
        df = 2.5 * kappa * x_b * d_rho_b / w_t2 + d_log_mean
        return f, df, exact, st

    rho_guess = _gauss_start(Lambda, alpha, el, kappa, I0, law)
    if law == "full":
        p0 = min(max(rho_guess * kappa * x_b / span, 1e-12), 1.0 - 1e-12)
        theta = math.log(p0 / (1.0 - p0))
        t_min, t_max = -700.0, -math.log(_MIN_TOP_RHO_C)
    else:
        if el >= kappa * math.exp(_MAX_LOG_RHO_LINEAR):  # rho_t >= el/kappa for any k1
            raise _too_fast(alpha, epsilon, Lambda, rheology, localized=False)
        theta = math.log(max(rho_guess, 1e-300))
        # rho_t ~ x_b rho_b up to e**150: beyond, w**5 would overflow
        t_min, t_max = -700.0, _MAX_LOG_RHO_LINEAR - math.log(x_b)
    theta = min(max(theta, t_min), t_max)
    lo, hi = t_min, t_max
    checked_ends = False
    for _ in range(400):
        f, df, exact, st = residual(theta)
        if f == 0.0:
            break
        if f < 0.0:
            lo = theta
        else:
            hi = theta
        step = f / df if df > 0.0 else math.inf
        # converged (even onto lo or hi): with the exact slope Newton is quadratic, so after a
        # step below 1e-8 the error is ~1e-16; with the approximate slope wait for 1e-12
        if abs(step) <= (1e-8 if exact else 1e-12) * max(1.0, abs(theta)):
            if abs(step) <= 1e-8:  # the state after the step to first order (the next term is
                # below rounding: |rho''| <= |rho'| for expit and exp); see _step_state
                return _step_state(step, *st, el, x_b, kappa, law)
            theta -= step
            break
        new = theta - step
        if not lo < new < hi:
            if not checked_ends:  # is the root inside [t_min, t_max] at all?
                checked_ends = True
                if residual(t_max, slope=False)[0] < 0.0:
                    raise _too_fast(alpha, epsilon, Lambda, rheology, localized=False)
                if residual(t_min, slope=False)[0] >= 0.0:
                    rho_b, rho_t, rho_t_c, _ = state(t_min)
                    if rho_b > 1e-9 * rho_t:  # rho_b = 0 to rounding only if rho_b << rho_t
                        raise _too_slow(alpha, epsilon, Lambda, rheology)
                    return rho_b, rho_t, rho_t_c  # critical height to rounding: rho_b = 0
            new = 0.5 * (lo + hi)
        theta = new
        if hi - lo <= 4e-16 * max(1.0, abs(hi)):
            break
    return state(theta)[:3]


def _step_state(step, rho_b, rho_t, rho_t_c, d_rho_b, el, x_b, kappa, law):
    """(rho_b, rho_t, rho_t_c) at theta - step from those at theta, to first order in the step.

    d rho_b / d theta = rho_b (1 - p) and d (1 - rho_t) / d theta = -p (1 - rho_t) with
    p = expit(theta) (full law); rho_b = exp(theta) for the linear law.
    """
    rho_b_new = rho_b - step * d_rho_b
    if law == "full":
        p = 1.0 - d_rho_b / rho_b if rho_b > 0.0 else 0.0
        rho_t_c += step * p * rho_t_c
    return rho_b_new, (el + x_b * kappa * rho_b_new) / kappa, rho_t_c


def _full_gap_velocity(y, x, rho, rho_c, rho_b, rho_t_c, w_t2, Lambda, alpha, el, rheology):
    """u*(y*) when the whole gap flows: Eq. 13, alpha eps u* = I0 kappa w_t^3 (H(rho) - H(rho_b)).

    ``x`` is P*(y*), ``rho`` and ``rho_c`` the reduced friction and its complement (``rho_c``
    None for the linear law). The difference H(rho) - H(rho_b) is used where it loses less
    than a factor 1/WIDE of precision; H increases with y*, so the other entries are the first
    ones, whose mean of h over [rho_b, rho] is integrated by :func:`_kernels.mean_integrand`.
    """
    kappa, I0, law = rheology.kappa, rheology.I0, rheology.law
    x_b = 1.0 + el
    H = K.antiderivative(rho, rho_c, kappa, law, K.ArrayMath, increasing=True)
    H_b = H.item(0)  # rho[0] = rho_b (rho_c[0] = rho_b_c to rounding)
    scale = I0 * kappa * w_t2 * math.sqrt(w_t2) * Lambda / el / alpha if el > 0.0 else math.inf
    n = y.size
    if not (math.isfinite(scale) and scale > 0.0):
        first_wide = n
    elif H.item(1) * (1.0 - K.WIDE) > H_b:  # then so are all the later entries
        first_wide = 1
    else:
        wide = H > H_b / (1.0 - K.WIDE)
        first_wide = int(wide.argmax()) if wide[-1] else n
    u = H
    if first_wide < n:
        u -= H_b
        u *= scale
    if first_wide > 1:  # more than y* = 0 alone
        rho_b_c = (rho_t_c * kappa + (1.0 + kappa) * el) / (kappa * x_b) if law == "full" else 1.0
        narrow = slice(0, first_wide)
        b_c = rho_c[narrow] if law == "full" else np.ones(first_wide)
        mean_h = K.mean_integrand(rho_b, rho_b_c, rho[narrow], b_c, kappa, law, K.ArrayMath)
        mean_h *= y[narrow]
        mean_h *= I0 * w_t2 * w_t2 * math.sqrt(w_t2) * Lambda
        mean_h /= x[narrow]  # then / alpha (which may be tiny) last, as Eq. 13 is written
        mean_h /= alpha * x_b
        u[narrow] = mean_h
    u[0] = 0.0
    return u


def _localized_grid(n, y_c):
    """Points in the static bed below y_c, and the layer coordinate s (0 at y_c, 1 at the top
    plate) and 1 - s: at least n//2 points in [y_c, 1] (n = 2 keeps only the plates)."""
    n_layer = min(max(n // 2 + 1, int(round(n * (1.0 - y_c)))), n - 1)
    if n_layer > 1:
        return n - n_layer, v.unit_grid(n_layer), v.unit_grid_complement(n_layer)
    return n - n_layer, np.ones(1), np.zeros(1)


def plane_shear(Lambda, alpha, epsilon, rheology: Rheology = GLASS_BEADS, n: int = 401):
    r"""Steady velocity, inertial-number and packing profiles of plane shear with gravity.

    Parameters
    ----------
    Lambda : float
        Gap in grain diameters :math:`\Lambda = H/d` [-], > 0.
    alpha : float
        Plate velocity :math:`\alpha = U_0/\sqrt{P_0/\rho_s}` [-], > 0.
    epsilon : float
        Weight of a grain layer relative to the confining stress,
        :math:`\varepsilon = \rho g d/P_0` [-], >= 0 (0: no gravity).
    rheology : Rheology, optional
        Material and friction law (default: glass beads, full law).
    n : int, optional
        Number of heights (>= 2).

    Returns
    -------
    PlaneShearResult
        Profiles ``y, u, gamma_dot, I, mu, phi, pressure, depth`` and the scalars
        ``shear_stress`` (:math:`k_1`), ``y_c``, ``regime``,
        ``Lambda_critical``, ``flowing_thickness``.

    Raises
    ------
    ParameterError
        For a non-finite, non-positive or otherwise invalid argument, and for
        the limits of double precision, naming every parameter of the
        combination (``err.name`` lists them, ``err.value`` is the tuple):
        ``Lambda > 1e12``; a flowing layer thinner than 1e-12 of the gap
        (``"Lambda, alpha, epsilon"``); a moving plate that would need
        :math:`I > 10^{200} I_0` (full law: friction within 1e-200 of
        :math:`\mu_2`; for glass beads :math:`\alpha\varepsilon \gtrsim 50`)
        or :math:`I > 10^{65} I_0` (linear law) (``"alpha, epsilon, I0"`` over
        a static bed, ``"alpha, Lambda, epsilon, I0"`` when the whole gap
        flows); :math:`\mu_2/\mu_s` outside [1.001, 1001] (``"mu_s, mu_2"``),
        the range verified against the reference. Tiny values (down to
        1e-300) are solved; see docs/physics.md, "Extreme inputs".

    Notes
    -----
    The velocity is the closed form Eq. (13), evaluated without cancellation
    (:mod:`muI_core._kernels`). The uniform stress :math:`k_1` comes from the
    boundary conditions (Sect. 4.2): :math:`u^*(0)=0, u^*(1)=1` when
    :math:`\Lambda \le \Lambda_{critical}`, solved by safeguarded Newton on a
    monotone re-parametrisation of :math:`k_1 \in (\mu_s P^*(0), \mu_2)` (the
    paper uses Newton's method started at :math:`\mu_2 - 10^{-4}`, which needs
    a good start); otherwise :math:`\tau/P = \mu_s` and :math:`u^*=0` at
    :math:`y_c = 1 - \Lambda_{critical}/\Lambda` and :math:`u^*(1)=1`, which
    is the equation of :func:`~muI_core.lambda_critical`. For
    :math:`\varepsilon = 0` the shear is uniform: :math:`u^* = y^*` and
    :math:`I = \alpha/\Lambda` exactly.

    Examples
    --------
    >>> r = plane_shear(Lambda=4.0, alpha=0.1, epsilon=0.01)
    >>> r.regime, float(r.u[0]), round(float(r.u[-1]), 12)
    ('full', 0.0, 1.0)
    >>> deep = plane_shear(Lambda=100.0, alpha=0.01, epsilon=0.01)
    >>> deep.regime, round(deep.flowing_thickness, 4)
    ('localized', 2.1963)
    >>> bool(plane_shear(Lambda=5.0, alpha=0.2, epsilon=0.0).I[0] == 0.2 / 5.0)
    True
    """
    Lambda = v.positive("Lambda", Lambda, upper=_MAX_LAMBDA)
    alpha = v.positive("alpha", alpha)
    epsilon = v.positive("epsilon", epsilon, allow_zero=True)
    n = v.grid_size("n", n)
    r = rheology
    mu_s, I0, law = r.mu_s, r.I0, r.law

    if epsilon == 0.0:
        I_uniform = alpha / Lambda
        y = v.unit_grid(n)
        ones = np.ones(n)
        k1 = float(r.mu(I_uniform))
        I_arr = I_uniform * ones
        return PlaneShearResult(
            Lambda=Lambda, alpha=alpha, epsilon=epsilon, rheology=r, y=y, u=y.copy(),
            gamma_dot=ones.copy(), I=I_arr, mu=k1 * ones, phi=r.phi_max - r.zeta * I_arr,
            pressure=ones.copy(), depth=Lambda * (1.0 - y), shear_stress=k1, y_c=0.0,
            regime="full", Lambda_critical=math.inf, flowing_thickness=Lambda)

    kappa = v.plane_shear_kappa(r)
    el = epsilon * Lambda
    Lambda_critical, rho_crit, rho_crit_c = critical_layer(alpha, epsilon, r)

    if Lambda > Lambda_critical:
        rho_t, rho_t_c = rho_crit, rho_crit_c
        if rho_t_c < _MIN_TOP_RHO_C or rho_t > math.exp(_MAX_LOG_RHO_LINEAR):
            raise _too_fast(alpha, epsilon, Lambda, r, localized=True)
        if Lambda_critical < _MIN_LAYER_FRACTION * Lambda:
            raise _too_thin(alpha, epsilon, Lambda, Lambda_critical)
        y_c = 1.0 - Lambda_critical / Lambda
        n_static, s, oms = _localized_grid(n, y_c)  # oms = 1 - s
        a_t = kappa * rho_t  # = eps * Lambda_critical
        # fill the static bed [:n_static] and the layer [n_static:] in place
        y = np.empty(n)
        pressure = np.empty(n)
        depth = np.empty(n)
        u = np.zeros(n)
        I_arr = np.zeros(n)
        bed, layer = slice(0, n_static), slice(n_static, n)
        np.multiply(v.unit_grid_open(n_static), y_c, out=y[bed])
        np.multiply(s, 1.0 - y_c, out=y[layer])
        y[layer] += y_c
        below = 1.0 - y[bed]
        np.multiply(below, el, out=pressure[bed])
        np.multiply(oms, a_t, out=pressure[layer])
        pressure += 1.0
        x = pressure[layer]
        np.multiply(below, Lambda, out=depth[bed])
        np.multiply(oms, Lambda_critical, out=depth[layer])
        rho = s * rho_t
        rho /= x
        if law == "full":
            rho_c = oms * ((1.0 + kappa) * rho_t)
            rho_c += rho_t_c
            rho_c /= x
        else:  # 1 - rho plays no part in the linear law
            rho_c = None
        x_c = 1.0 + a_t
        if rho_t < _SMALL_RHO:
            np.divide(s, x, out=u[layer])
            u[layer] **= 2
        else:  # the top condition is I0 kappa x_c**1.5 H(rho_t) = alpha epsilon, so u* = H/H_top
            H = K.antiderivative(rho, rho_c, kappa, law, K.ArrayMath, increasing=True)
            np.divide(H, H[-1], out=u[layer])
        if law == "full":
            np.divide(rho, rho_c, out=I_arr[layer])
        else:
            I_arr[layer] = rho
        I_arr[layer] *= I0
        k1 = mu_s * x_c
        regime = "localized"
    else:
        rho_b, rho_t, rho_t_c = _full_gap_state(Lambda, alpha, epsilon, r)
        y_c = 0.0
        y = v.unit_grid(n)
        oms = v.unit_grid_complement(n)  # 1 - y
        x = oms * el
        x += K.ONE
        w_t2 = 1.0 + kappa * rho_t
        rho = y * ((w_t2 / kappa) * el / (1.0 + el))
        rho /= x
        rho += rho_b
        if law == "full":
            rho_c = oms * ((1.0 + kappa) * el / kappa)
            rho_c += rho_t_c
            rho_c /= x
            I_arr = rho / rho_c
            I_arr *= I0
        else:  # 1 - rho plays no part in the linear law
            rho_c = None
            I_arr = rho * I0
        u = _full_gap_velocity(y, x, rho, rho_c, rho_b, rho_t_c, w_t2, Lambda, alpha, el, r)
        pressure = x
        depth = oms * Lambda
        k1 = mu_s * w_t2
        regime = "full"

    gamma_dot = np.sqrt(pressure)
    gamma_dot *= I_arr
    rate = Lambda / alpha
    if 1e-300 < rate < 1e300:
        gamma_dot *= rate
    else:  # Lambda / alpha alone would overflow or lose digits: as the equation is written
        gamma_dot *= Lambda
        gamma_dot /= alpha
    mu = k1 / pressure
    phi = I_arr * -r.zeta
    phi += r.phi_max
    return PlaneShearResult(
        Lambda=Lambda, alpha=alpha, epsilon=epsilon, rheology=r, y=y, u=u, gamma_dot=gamma_dot,
        I=I_arr, mu=mu, phi=phi, pressure=pressure, depth=depth, shear_stress=k1, y_c=y_c,
        regime=regime, Lambda_critical=Lambda_critical,
        flowing_thickness=Lambda_critical if regime == "localized" else Lambda)
