r"""Cancellation-free antiderivatives behind the closed-form velocity profiles.

Plane shear (Sect. 4 of the paper) is written here in terms of the *reduced
friction* of a material point,

.. math::

    \rho = \frac{\mu - \mu_s}{\mu_2 - \mu_s} \in [0, 1)
    \quad\text{(full law)}, \qquad
    \frac{I}{I_0} = \frac{\rho}{1 - \rho} \;\text{(full)},\quad
    \frac{I}{I_0} = \rho \;\text{(linear)},

with :math:`\kappa = (\mu_2-\mu_s)/\mu_s` and :math:`w = \sqrt{1+\kappa\rho}`.
Because the shear stress is uniform, :math:`\mu = k_1/P^*`, so moving along
:math:`y^*` is moving along :math:`\rho`; the change of variable turns the
integral of the shear rate (Eq. 12) into

.. math::

    \alpha\,\varepsilon\,u^*(y^*) = I_0\,\kappa\,(k_1/\mu_s)^{3/2}
    \bigl[H(\rho(y^*)) - H(\rho_b)\bigr],\qquad
    H(\rho) = \int_0^\rho h(r)\,dr,\quad h(r) = \frac{I(r)/I_0}{(1+\kappa r)^{5/2}}.

For the full law

.. math::

    H = \frac{2}{\kappa}\Bigl[(w-1)^2\frac{2w+1}{3b^2w^3} - \frac{w-1}{b^4 w}
        + \frac{\kappa}{2b^5}\ln\frac{(b+w)(b-1)}{(b-w)(b+1)}\Bigr],
    \qquad b = \sqrt{1+\kappa} = \sqrt{\mu_2/\mu_s},

which is Eq. (13) of the paper rewritten (its three terms are the
:math:`s^3`, :math:`s` and logarithmic terms of Eq. 13). Written this way the
two first-order terms cancel for small :math:`\rho`; the equivalent form

.. math::

    H = \frac{2}{\kappa}\Bigl[(w-1)^2\Bigl(\frac{2w+1}{3b^2w^3}
        + \frac{1}{b^3 w (b-w)}\Bigr) + \frac{\kappa}{2b^5}\,
        \mathrm{log1pmx}(z)\Bigr],\qquad z = \frac{2b(w-1)}{(b-w)(b+1)},

has only positive rational terms and a small negative :math:`\log(1+z)-z`, so
it is used for :math:`z<0.165` (where a 7-term series gives log1pmx to rounding) and the
first one above. For the linear law
:math:`H = 2\rho^2(2w+1)/(3w^3(w+1)^2)` exactly, with no cancellation at all.

:math:`1-\rho` is always carried separately (argument ``rho_c``) because near
:math:`\mu \to \mu_2` it is far smaller than the rounding error of
:math:`\rho` itself.

Differences :math:`H(b)-H(a)` are taken from the closed form when the interval
is wide enough that the subtraction loses at most a factor 1000 of precision
(:math:`(b-a)\,h(b) > 10^{-3} H(b)`); narrower intervals (for instance
:math:`\varepsilon\Lambda \to 0`) are integrated by 12-point Gauss-Legendre,
which is exact to rounding there because such an interval is much shorter than
its distance to the poles of :math:`h` (at :math:`r=1` and :math:`r=-1/\kappa`).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from numpy.polynomial.legendre import leggauss

_NODES, _WEIGHTS = leggauss(12)
GL_NODES = 0.5 * (_NODES + 1.0)  # on [0, 1]
GL_WEIGHTS = 0.5 * _WEIGHTS  # sum to 1: the rule gives the mean value
_GL_PAIRS = tuple(zip(GL_NODES.tolist(), GL_WEIGHTS.tolist(), strict=True))

# log(1+z) - z = -z**2/(2+z) + 2*(atanh(t) - t) with t = z/(2+z); the bracket is
# the odd series sum_k t**(2k+1)/(2k+1), k >= 1, of which 7 terms are kept: they reach 1e-18
# of the result for z <= 0.165 (t <= 0.076; see _SERIES_Z_MAX). Poiseuille uses it for
# 0 <= z <= LOG1PMX_MAX = 0.1, H for z < _Z_SWITCH = 0.165.
LOG1PMX_MAX = 0.1
_ATANH_TAIL = tuple(1.0 / (2 * k + 1) for k in range(1, 8))
_ATANH_TAIL_2 = tuple(2.0 * c for c in _ATANH_TAIL)  # with the factor 2 folded in
_C1, _C2, _C3, _C4, _C5, _C6, _C7 = _ATANH_TAIL_2  # unrolled in _log1pmx (a root solve's hot path)

#: Largest z for which the first k terms of S suffice (k = 2..7, index k - 2): the k + 1-th
#: term is then below 1e-18 of log1pmx(z) (a thousandth of its rounding error). That term is
#: t^(2k+3)/(2k+3) in atanh(t) - t, i.e. t t2^k/(2k+3) relative to log1pmx ~ -t z.
_SERIES_Z_MAX = tuple(2.0 * t / (1.0 - t) for t in
                      ((1e-18 * (2 * k + 3)) ** (1.0 / (2 * k + 1)) for k in range(2, 8)))
#: H switches from its log1pmx form to its log1p form where the 7-term series stops being exact
#: to rounding, z = 0.165: below it the log1pmx form is the more accurate one (<= ~6 ulps, against
#: up to ~45 ulps for the log1p form at z = 0.1, whose first-order terms cancel, ~33 at 0.165;
#: measured against mpmath quadrature for kappa = 1e-3 ... 1e3, tests/test_kernels.py).
_Z_SWITCH = _SERIES_Z_MAX[-1]


def _log1pmx(z):
    """log(1 + z) - z for 0 <= z <= 0.165, accurate to rounding: t (2 t^2 S(t^2) - z) with
    t = z/(2+z), S the tail series (z^2/(2+z) = t z). Floats; _log1pmx_array is the same
    arithmetic on arrays."""
    t = z / (z + 2.0)
    t2 = t * t
    acc = (((((t2 * _C7 + _C6) * t2 + _C5) * t2 + _C4) * t2 + _C3) * t2 + _C2) * t2 + _C1
    return (acc * t2 - z) * t


def _operand(value: float) -> np.ndarray:
    """A float as a 0-d array: numpy 2 handles a Python float operand as a 'weak' scalar,
    which costs ~0.15 us more per ufunc call than a 0-d float64 array (the same IEEE result);
    at profile sizes (~400 points) that is a third of the cost of an operation."""
    out = np.array(value, dtype=float)
    out.setflags(write=False)
    return out


_TWO = _operand(2.0)
_ONE = ONE = _operand(1.0)  # ONE: for the profiles of other modules
_Z_SWITCH_ARRAY = _operand(_Z_SWITCH)


@functools.lru_cache(maxsize=64)
def _log1pmx_coefficients(scale: float) -> tuple:
    """Horner coefficients of scale * 2 S(t^2), highest first, and ``scale``, as operands."""
    return tuple(_operand(scale * c) for c in reversed(_ATANH_TAIL_2)), _operand(scale)


def _series_terms(z_max: float) -> int:
    """Number of terms of S that _log1pmx_array needs for 0 <= z <= z_max (<= 0.165)."""
    for k, limit in enumerate(_SERIES_Z_MAX, start=2):
        if z_max <= limit:
            return k
    return len(_ATANH_TAIL_2)


_DEFAULT_TERMS = _series_terms(LOG1PMX_MAX)


def _log1pmx_array(z, scale=1.0, z_max=LOG1PMX_MAX):
    """scale * _log1pmx(z) for an ndarray, in place: t (2 t^2 S(t^2) - z), S the tail series.

    The same arithmetic as _log1pmx (z^2/(2+z) = t z) with the factor 2 and ``scale`` folded
    into the coefficients; with every entry at most ``z_max`` the series stops where its next
    term is below 1e-18 of the result (six terms at z = 0.1 instead of seven: each Horner
    term is two numpy calls, the dominant cost at profile sizes).
    """
    coefficients, scale_0d = _log1pmx_coefficients(scale)
    terms = _DEFAULT_TERMS if z_max == LOG1PMX_MAX else _series_terms(z_max)
    coefficients = coefficients[len(coefficients) - terms:]
    t = z / (z + _TWO)
    t2 = t * t
    acc = t2 * coefficients[0]
    acc += coefficients[1]
    for c in coefficients[2:]:
        acc *= t2
        acc += c
    acc *= t2
    acc -= z if scale == 1.0 else z * scale_0d
    acc *= t
    return acc


class ScalarMath:
    """Float namespace: same formulas, Python floats, no numpy overhead."""

    sqrt = staticmethod(math.sqrt)
    log = staticmethod(math.log)
    exp = staticmethod(math.exp)
    log1p = staticmethod(math.log1p)

    log1pmx = staticmethod(_log1pmx)

    @staticmethod
    def where(cond, a, b):
        return a if cond else b


class ArrayMath:
    """ndarray namespace."""

    sqrt = staticmethod(np.sqrt)
    log = staticmethod(np.log)
    exp = staticmethod(np.exp)
    log1p = staticmethod(np.log1p)
    log1pmx = staticmethod(_log1pmx_array)
    where = staticmethod(np.where)


def reduced_inertia(rho, rho_c, law):
    """I / I0 as a function of the reduced friction."""
    return rho / rho_c if law == "full" else rho


def integrand(rho, rho_c, kappa, law, xp):
    """h(rho) = (I/I0) / (1 + kappa*rho)**(5/2)."""
    w2 = 1.0 + kappa * rho
    w = xp.sqrt(w2)
    return reduced_inertia(rho, rho_c, law) / (w2 * w2 * w)


def integrand_log_slope(rho, rho_c, kappa, law):
    """d ln h / d rho (scalar): (I/I0)'/(I/I0) - 2.5 kappa / w^2, finite even as rho_c -> 0."""
    w2 = 1.0 + kappa * rho
    if law == "full":
        return 1.0 / (rho * rho_c) - 2.5 * kappa / w2
    return 1.0 / rho - 2.5 * kappa / w2


def antiderivative(rho, rho_c, kappa, law, xp, increasing=False):
    """H(rho) = integral of h from 0 to rho, evaluated without cancellation.

    ``increasing``: ``rho`` is an ndarray that increases along its length (a profile, to
    rounding), which lets the array form find where z crosses _Z_SWITCH by bisection.
    """
    if xp is ScalarMath:
        return antiderivative_and_integrand(rho, rho_c, kappa, law)[0]
    return _antiderivative_array(rho, rho_c, kappa, law, increasing)


def antiderivative_and_integrand(rho, rho_c, kappa, law):
    """(H(rho), h(rho)) for a float rho, sharing their common terms (root solves)."""
    w2 = 1.0 + kappa * rho
    w = math.sqrt(w2)
    w5 = w2 * w2 * w
    if law == "linear":
        q = rho / (w + 1.0)  # (w - 1) / kappa; no overflow for huge rho
        return 2.0 * q * q * (2.0 * w + 1.0) / (3.0 * w2 * w), rho / w5
    b2 = 1.0 + kappa
    b = math.sqrt(b2)
    wm1 = kappa * rho / (w + 1.0)  # w - 1
    bmw = kappa * rho_c / (b + w)  # b - w, from 1 - rho
    z = 2.0 * b * wm1 / (bmw * (b + 1.0))
    cubic = wm1 * wm1 * (2.0 * w + 1.0) / (3.0 * b2 * w2 * w)
    c_log = kappa / (2.0 * b2 * b2 * b)
    if z < _Z_SWITCH:
        inner = cubic + wm1 * wm1 / (b2 * b * w * bmw) + c_log * _log1pmx(z)
    else:
        inner = cubic - wm1 / (b2 * b2 * w) + c_log * math.log1p(z)
    return (2.0 / kappa) * inner, rho / rho_c / w5


@functools.lru_cache(maxsize=64)
def _full_law_constants(kappa: float):
    """The constants of _antiderivative_array for one kappa, as 0-d array operands."""
    b2 = 1.0 + kappa
    b = math.sqrt(b2)
    values = (kappa, b, 2.0 * b / (b + 1.0), 4.0 / (3.0 * kappa * b2), 2.0 / (3.0 * kappa * b2),
              2.0 / (kappa * b2 * b), 2.0 / (kappa * b2 * b2))
    return tuple(_operand(c) for c in values) + (1.0 / (b2 * b2 * b),)


_FOUR_THIRDS, _TWO_THIRDS = _operand(4.0 / 3.0), _operand(2.0 / 3.0)


def _antiderivative_array(rho, rho_c, kappa, law, increasing=False):
    """antiderivative() for ndarrays: the same two forms, in place, constants folded.

    With B = sqrt(1 + kappa) (``b`` of the module docstring) both forms are
    H = (w-1)^2/w * F + G with F = 2 (2w+1) / (3 kappa B^2 w^2) and
    G = (2/kappa) (w-1)^2 / (B^3 w (B-w)) + log1pmx(z) / B^5 (z < _Z_SWITCH) or
    G = -2 (w-1) / (kappa B^4 w) + log1p(z) / B^5. Where ``rho`` increases along the array
    (a profile), z does too and each form works in place on a slice; otherwise on masks.
    With ``increasing`` the slice is found by bisection (an entry out of order by rounding
    lies within rounding of the switch, where both forms are accurate).
    """
    if not isinstance(rho, np.ndarray) or rho.ndim == 0:  # (np.ndim costs a Python call)
        rho_c = 1.0 if rho_c is None else float(rho_c)
        return np.float64(antiderivative_and_integrand(float(rho), rho_c, kappa, law)[0])
    if law == "linear":
        t = rho * kappa
        w2 = t + _ONE
        w = np.sqrt(w2)
        q = rho / (w + _ONE)  # (w - 1) / kappa; no overflow for huge rho
        q *= q
        q *= w * _FOUR_THIRDS + _TWO_THIRDS
        q /= w2
        q /= w
        return q
    kappa_0d, b, z_factor, f1, f0, c_small, c_large, c_log = _full_law_constants(kappa)
    wm1 = rho * kappa_0d
    w2 = wm1 + _ONE
    w = np.sqrt(w2)
    wm1 /= w + _ONE  # w - 1 without cancellation
    bmw = rho_c * kappa_0d
    bmw /= w + b  # b - w, from 1 - rho
    z = wm1 * z_factor
    z /= bmw
    H = w * f1  # F
    H += f0
    H /= w2
    if increasing:
        n_small = int(z.searchsorted(_Z_SWITCH))
        small = None
    else:
        small = z < _Z_SWITCH_ARRAY
        n_small = int(np.count_nonzero(small))
    if n_small == 0 or n_small == z.size:
        parts = ((None, n_small > 0),)  # one form on the whole arrays
    elif small is None or small[:n_small].all():  # a prefix
        parts = ((slice(0, n_small), True), (slice(n_small, None), False))
    else:
        parts = ((small, True), (~small, False))
    for part, is_small in parts:
        if part is None:
            H_p, wm1_p, w_p, bmw_p, z_p = H, wm1, w, bmw, z
        else:
            H_p, wm1_p, w_p, bmw_p, z_p = H[part], wm1[part], w[part], bmw[part], z[part]
        if is_small:
            H_p += np.divide(c_small, bmw_p)
            q = wm1_p * wm1_p
            q /= w_p
            H_p *= q
            H_p += _log1pmx_array(z_p, c_log, z_p.item(-1) if increasing else _Z_SWITCH)
        else:
            r = wm1_p / w_p
            H_p *= r
            H_p *= wm1_p
            r *= c_large
            H_p -= r
            lg = np.log1p(z_p)
            lg *= _log1pmx_coefficients(c_log)[1]
            H_p += lg
        if part is not None and not isinstance(part, slice):  # a mask gave copies
            H[part] = H_p
    return H


#: Closed-form differences H(b) - H(a) are used when they lose at most a factor
#: 1/WIDE of precision, i.e. when H(b) - H(a) > WIDE H(b); narrower intervals are
#: integrated by Gauss-Legendre, whose 12 nodes are then exact to rounding because such
#: an interval is at most about as long as its distance to the poles of h (at r = 1 and
#: r = -1/kappa). The test is on H itself, not on (b - a) h(b): h decreases at large rho
#: under the linear law, where that estimate called wide intervals narrow.
WIDE = 1e-3


def mean_integrand(a, a_c, b, b_c, kappa, law, xp):
    """(H(b) - H(a)) / (b - a), the mean of h over [a, b] (b >= a).

    With ``xp = ArrayMath``, ``b`` and ``b_c`` are arrays and ``a``, ``a_c``
    scalars (one lower limit, many upper limits), as for a velocity profile
    that starts at the bottom of the flow. Equal limits give h(a).
    """
    if xp is ScalarMath:
        # near rho = 1 the limits may round to the same float while their complements,
        # carried separately, still differ: take the width from the complements there
        width = a_c - b_c if law == "full" and b_c < 0.5 else b - a
        Hb = antiderivative(b, b_c, kappa, law, xp)
        diff = Hb - antiderivative(a, a_c, kappa, law, xp)
        if diff > WIDE * Hb and width > 0.0:
            return diff / width
        if width == 0.0:
            return integrand(b, b_c, kappa, law, xp)
        return math.fsum(
            wt * integrand(a + width * x, a_c - width * x, kappa, law, xp)
            for x, wt in _GL_PAIRS
        )

    # arrays: one (scalar) lower limit a, many upper limits b
    b = np.asarray(b, dtype=float)
    b_c = np.asarray(b_c, dtype=float)
    width = b - a
    if law == "full":
        near_one = b_c < 0.5
        width[near_one] = a_c - b_c[near_one]
    Hb = antiderivative(b, b_c, kappa, law, xp)
    diff = Hb - antiderivative(float(a), float(a_c), kappa, law, ScalarMath)
    narrow_mask = (diff <= WIDE * Hb) | (width <= 0.0)
    out = np.empty_like(width)
    np.divide(diff, width, out=out, where=~narrow_mask)
    narrow = np.flatnonzero(narrow_mask)
    if narrow.size:
        w = width[narrow]
        point = narrow[w <= 0.0]
        if point.size:  # equal limits: h itself
            out[point] = integrand(b[point], b_c[point], kappa, law, xp)
        narrow, w = narrow[w > 0.0], w[w > 0.0]
        if narrow.size:
            r = a + w[:, None] * GL_NODES
            r_c = a_c - w[:, None] * GL_NODES
            out[narrow] = integrand(r, r_c, kappa, law, xp) @ GL_WEIGHTS
    return out
