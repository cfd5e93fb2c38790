r"""The local mu(I) rheology and the packing-fraction law.

Symbols follow Tankeo, Richard & Canot (the seed paper): the effective friction
:math:`\mu = |\tau|/P` is a function of the inertial number
:math:`I = |\dot\gamma| d / \sqrt{P/\rho_s}`.

References
----------
.. [1] M. Tankeo, P. Richard, E. Canot, "Analytical solution of the
   mu(I)-rheology for fully developed granular flows in simple
   configurations", Granular Matter 15, 881-891 (2013).
   doi:10.1007/s10035-013-0447-2
.. [2] P. Jop, Y. Forterre, O. Pouliquen, "Crucial role of sidewalls in
   granular surface flows: consequences for the rheology",
   J. Fluid Mech. 541, 167-192 (2005). doi:10.1017/S0022112005005987
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Literal

import numpy as np

from . import _validation as v
from .errors import ParameterError

__all__ = [
    "Rheology",
    "GLASS_BEADS",
    "friction_coefficient",
    "friction_angle",
    "mu_of_I",
    "I_of_mu",
    "packing_fraction",
]

Law = Literal["full", "linear"]


def friction_coefficient(angle_deg):
    r"""Friction coefficient of a friction angle, :math:`\mu = \tan\theta`.

    Parameters
    ----------
    angle_deg : float
        Friction angle :math:`\theta` [degrees], ``0 < angle_deg < 90``.

    Returns
    -------
    float
        :math:`\mu` [-].

    Examples
    --------
    >>> round(friction_coefficient(20.9), 5)
    0.38186
    """
    angle = v.in_open_interval("angle_deg", angle_deg, 0.0, 90.0)
    return math.tan(math.radians(angle))


def friction_angle(mu):
    r"""Friction angle of a friction coefficient, :math:`\theta = \arctan\mu`.

    Parameters
    ----------
    mu : float
        Friction coefficient [-], ``mu > 0``.

    Returns
    -------
    float
        :math:`\theta` [degrees].

    Examples
    --------
    >>> round(friction_angle(friction_coefficient(32.76)), 12)
    32.76
    """
    return math.degrees(math.atan(v.positive("mu", mu)))


@dataclasses.dataclass(frozen=True)
class Rheology:
    r"""Parameters of the mu(I) law and of the dilatancy law (frozen).

    Parameters
    ----------
    mu_s : float
        Static friction coefficient :math:`\mu_s` [-], the yield threshold
        (:math:`I \to 0`). ``mu_s > 0``.
    mu_2 : float
        Limiting friction coefficient :math:`\mu_2` [-] (:math:`I \to \infty`),
        ``mu_2 > mu_s``. For ``law="linear"`` it fixes the slope only.
    I0 : float
        Inertial-number scale :math:`I_0` [-], ``I0 > 0``.
    phi_max : float, optional
        Packing fraction at rest :math:`\Phi_{max}` [-], ``0 < phi_max <= 1``.
    zeta : float, optional
        Dilatancy slope :math:`\zeta` of :math:`\Phi = \Phi_{max} - \zeta I`
        (Eq. 5) [-], ``zeta >= 0``.
    law : {"full", "linear"}
        ``"full"``: :math:`\mu = \mu_s + (\mu_2-\mu_s)/(I_0/I + 1)` (Eq. 3),
        bounded by :math:`\mu_2`. ``"linear"``: the small-:math:`I` form
        :math:`\mu = \mu_s + (\mu_2-\mu_s) I/I_0` (Eq. 4), a Bingham-like law
        with no upper bound.

    Examples
    --------
    >>> r = Rheology.from_angles(20.9, 32.76, I0=0.279)
    >>> r == GLASS_BEADS
    True
    >>> r.with_law("linear").law
    'linear'
    """

    mu_s: float
    mu_2: float
    I0: float
    phi_max: float = 0.6
    zeta: float = 0.2
    law: Law = "full"

    def __post_init__(self) -> None:
        mu_s = v.positive("mu_s", self.mu_s)
        mu_2 = v.real_scalar("mu_2", self.mu_2)
        if not mu_2 > mu_s:
            raise ParameterError("mu_2", self.mu_2, f"mu_2 > mu_s = {mu_s:g}")
        I0 = v.positive("I0", self.I0)
        phi_max = v.positive("phi_max", self.phi_max, upper=1.0)
        zeta = v.positive("zeta", self.zeta, allow_zero=True)
        if self.law not in ("full", "linear"):
            raise ParameterError("law", self.law, "'full' or 'linear'")
        for name, value in (("mu_s", mu_s), ("mu_2", mu_2), ("I0", I0),
                            ("phi_max", phi_max), ("zeta", zeta)):
            object.__setattr__(self, name, value)

    @classmethod
    def from_angles(cls, theta_s: float, theta_2: float, I0: float, *,
                    phi_max: float = 0.6, zeta: float = 0.2, law: Law = "full") -> Rheology:
        r"""Build a rheology from friction angles :math:`\theta_s, \theta_2` [degrees]."""
        mu_s = math.tan(math.radians(v.in_open_interval("theta_s", theta_s, 0.0, 90.0)))
        mu_2 = math.tan(math.radians(v.in_open_interval("theta_2", theta_2, 0.0, 90.0)))
        return cls(mu_s, mu_2, I0, phi_max=phi_max, zeta=zeta, law=law)

    def with_law(self, law: Law) -> Rheology:
        """Copy of this rheology with another friction law."""
        return dataclasses.replace(self, law=law)

    @property
    def theta_s(self) -> float:
        """Static friction angle [degrees]."""
        return friction_angle(self.mu_s)

    @property
    def theta_2(self) -> float:
        """Limiting friction angle [degrees]."""
        return friction_angle(self.mu_2)

    @functools.cached_property  # read by every solve: once per rheology, not once per access
    def kappa(self) -> float:
        r"""Relative friction range :math:`\kappa = (\mu_2-\mu_s)/\mu_s` [-]."""
        return (self.mu_2 - self.mu_s) / self.mu_s

    def mu(self, I):
        """Effective friction at inertial number ``I``; see :func:`mu_of_I`."""
        return mu_of_I(I, self)

    def inertial_number(self, mu):
        """Inertial number at friction ``mu``; see :func:`I_of_mu`."""
        return I_of_mu(mu, self)

    def packing_fraction(self, I):
        """Packing fraction at inertial number ``I``; see :func:`packing_fraction`."""
        return packing_fraction(I, self)


#: Glass beads of Jop, Forterre & Pouliquen (2005), used in the seed paper:
#: mu_s = tan 20.9 deg, mu_2 = tan 32.76 deg, I0 = 0.279, Phi_max = 0.6, zeta = 0.2.
GLASS_BEADS = Rheology(
    mu_s=math.tan(math.radians(20.9)),
    mu_2=math.tan(math.radians(32.76)),
    I0=0.279,
    phi_max=0.6,
    zeta=0.2,
)


def _as_output(arr: np.ndarray, scalar: bool):
    return float(arr) if scalar else arr


def _representable(out, name: str, given: np.ndarray, what: str):
    """``out`` if finite, else ParameterError on the first input whose image overflows."""
    with np.errstate(over="ignore"):
        out = out()
    finite = np.isfinite(out)
    if not np.all(finite):
        bad = float(np.broadcast_to(given, finite.shape)[~finite].flat[0])
        raise ParameterError(name, bad, f"{name} whose {what} is below the largest double "
                             "(1.8e308) for this rheology")
    return out


def mu_of_I(I, rheology: Rheology = GLASS_BEADS):
    r"""Effective friction coefficient :math:`\mu(I)` (Eq. 3 or Eq. 4).

    Parameters
    ----------
    I : float or array_like
        Inertial number [-], ``I >= 0``.
    rheology : Rheology
        Material parameters and law.

    Returns
    -------
    float or ndarray
        :math:`\mu` [-]: :math:`\mu_s + (\mu_2-\mu_s) I/(I_0+I)` for the full
        law, :math:`\mu_s + (\mu_2-\mu_s) I/I_0` for the linear law.

    Examples
    --------
    >>> mu_of_I(0.0) == GLASS_BEADS.mu_s
    True
    >>> bool(abs(mu_of_I(GLASS_BEADS.I0) - (GLASS_BEADS.mu_s + GLASS_BEADS.mu_2) / 2) < 1e-15)
    True
    """
    scalar = np.ndim(I) == 0
    arr = v.positive_array("I", I, allow_zero=True)
    r = rheology
    if r.law == "linear":
        out = _representable(lambda: r.mu_s + (r.mu_2 - r.mu_s) * (arr / r.I0), "I", arr,
                             "friction mu(I)")
    else:
        out = r.mu_s + (r.mu_2 - r.mu_s) * arr / (r.I0 + arr)
    return _as_output(out, scalar)


def I_of_mu(mu, rheology: Rheology = GLASS_BEADS):
    r"""Inertial number :math:`I(\mu)`, inverse of :func:`mu_of_I`.

    Parameters
    ----------
    mu : float or array_like
        Friction coefficient [-], ``mu_s <= mu < mu_2`` for the full law,
        ``mu >= mu_s`` for the linear law.
    rheology : Rheology

    Returns
    -------
    float or ndarray
        :math:`I = I_0 (\mu-\mu_s)/(\mu_2-\mu)` (full) or
        :math:`I = I_0 (\mu-\mu_s)/(\mu_2-\mu_s)` (linear) [-].

    Examples
    --------
    >>> I = 0.05
    >>> bool(abs(I_of_mu(mu_of_I(I)) - I) < 1e-15)
    True
    """
    scalar = np.ndim(mu) == 0
    r = rheology
    arr = v.positive_array("mu", mu)
    high = r.mu_2 if r.law == "full" else math.inf
    bad = (arr < r.mu_s) | (arr >= high)
    if np.any(bad):
        rng = (f"{r.mu_s:g} <= mu < {r.mu_2:g} (full law)" if r.law == "full"
               else f"mu >= {r.mu_s:g} (linear law)")
        raise ParameterError("mu", float(arr[bad].flat[0]), rng)
    if r.law == "linear":
        out = _representable(lambda: r.I0 * ((arr - r.mu_s) / (r.mu_2 - r.mu_s)), "mu", arr,
                             "inertial number I(mu)")
    else:
        out = _representable(lambda: r.I0 * ((arr - r.mu_s) / (r.mu_2 - arr)), "mu", arr,
                             "inertial number I(mu)")
    return _as_output(out, scalar)


def packing_fraction(I, rheology: Rheology = GLASS_BEADS):
    r"""Packing fraction :math:`\Phi = \Phi_{max} - \zeta I` (Eq. 5).

    Parameters
    ----------
    I : float or array_like
        Inertial number [-], ``I >= 0``.
    rheology : Rheology

    Returns
    -------
    float or ndarray
        :math:`\Phi` [-]. The linear law is only meaningful for small I; it
        becomes negative for :math:`I > \Phi_{max}/\zeta` and is returned as
        is, so callers can see where the constant-density assumption fails.

    Examples
    --------
    >>> round(packing_fraction(0.1), 12)
    0.58
    """
    scalar = np.ndim(I) == 0
    arr = v.positive_array("I", I, allow_zero=True)
    return _as_output(rheology.phi_max - rheology.zeta * arr, scalar)
