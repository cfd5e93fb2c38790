r"""Conversions between SI quantities and the paper's dimensionless numbers.

Plane shear (Sect. 4.1): :math:`\Lambda = H/d`,
:math:`\alpha = U_0/\sqrt{P_0/\rho_s}`, :math:`\varepsilon = \rho g d/P_0` with the
bulk density :math:`\rho = \Phi\rho_s`. Channel (Sect. 5.1): :math:`\Lambda = H/d`,
:math:`\beta = \sqrt{-KH/P_0}`, velocity scale :math:`\sqrt{-KH/\rho_s}`. Inclined plane:
slope :math:`\theta` and :math:`\Lambda = h/d`, velocity scale :math:`\sqrt{gh}`.
"""

from __future__ import annotations

import math
import re
import textwrap
from typing import NamedTuple

import numpy as np

from . import _validation as v
from .errors import ParameterError

__all__ = [
    "ShearNumbers",
    "ChannelNumbers",
    "shear_numbers",
    "channel_numbers",
    "channel_velocity_scale",
    "plane_shear_si",
    "poiseuille_si",
    "InclineNumbers",
    "incline_numbers",
    "incline_velocity_scale",
    "inclined_plane_si",
    "nonlocal_plane_shear_si",
    "nonlocal_poiseuille_si",
    "transient_si",
]


#: Parameter descriptions shared by the SI converters' docstrings (numpydoc, dedented), filled
#: in by :func:`_shared_parameters` where a docstring has a line ``{name}``.
_PARAMETER_DOCS = {
    "shear_si_inputs": """\
U0 : float
    Top-plate velocity [m/s].
H : float
    Gap [m] (the grain size is ``H / result.Lambda``).
P0 : float
    Normal stress on the top plate [Pa].""",
    "channel_si_inputs": """\
K : float
    Pressure gradient [Pa/m], < 0.
H : float
    Channel width [m].
P0 : float
    Pressure [Pa].
rho_s : float
    Grain density [kg/m^3].""",
}


def _shared_parameters(function):
    """Replaces each line ``{name}`` of ``function``'s docstring by ``_PARAMETER_DOCS[name]``,
    indented as that line (docstrings are None under ``python -OO``)."""
    if function.__doc__:
        function.__doc__ = re.sub(
            r"^( *)\{(\w+)\}$",
            lambda m: textwrap.indent(_PARAMETER_DOCS[m.group(2)], m.group(1)),
            function.__doc__, flags=re.MULTILINE)
    return function


class ShearNumbers(NamedTuple):
    """Dimensionless numbers of plane shear: Lambda, alpha, epsilon [-]."""

    Lambda: float
    alpha: float
    epsilon: float


class ChannelNumbers(NamedTuple):
    """Dimensionless numbers of channel flow: Lambda, beta [-]."""

    Lambda: float
    beta: float


class InclineNumbers(NamedTuple):
    """Dimensionless numbers of an inclined-plane flow: theta [degrees], Lambda [-]."""

    theta: float
    Lambda: float


def shear_numbers(U0, P0, H, d, rho_s, phi=0.6, g=9.81) -> ShearNumbers:
    r"""Dimensionless numbers of a plane-shear cell from SI quantities.

    Parameters
    ----------
    U0 : float
        Velocity of the top plate [m/s], > 0.
    P0 : float
        Normal stress applied by the top plate [Pa], > 0.
    H : float
        Gap between the plates [m], > 0.
    d : float
        Grain diameter [m], > 0.
    rho_s : float
        Density of the grains [kg/m^3], > 0.
    phi : float, optional
        Packing fraction [-], 0 < phi <= 1; the bulk density is ``phi * rho_s``.
    g : float, optional
        Gravitational acceleration [m/s^2], >= 0 (0 switches gravity off).

    Returns
    -------
    ShearNumbers
        ``Lambda = H/d``, ``alpha = U0/sqrt(P0/rho_s)``, ``epsilon = phi rho_s g d/P0``.

    Examples
    --------
    Sect. 4.3 of the paper (rho = 1500 kg/m^3 is the bulk density, so
    rho_s = 1500/0.6): the definitions give epsilon = 0.0074 and
    alpha = 0.16, where the paper prints epsilon = 0.15 and alpha = 0.007.

    >>> n = shear_numbers(U0=0.1, P0=1000.0, H=0.01, d=0.5e-3, rho_s=2500.0)
    >>> round(n.epsilon, 5), round(n.alpha, 4)
    (0.00736, 0.1581)
    """
    U0 = v.positive("U0", U0)
    P0 = v.positive("P0", P0)
    H = v.positive("H", H)
    d = v.positive("d", d)
    rho_s = v.positive("rho_s", rho_s)
    phi = v.positive("phi", phi, upper=1.0)
    g = v.positive("g", g, allow_zero=True)
    return ShearNumbers(H / d, U0 / math.sqrt(P0 / rho_s), phi * rho_s * g * d / P0)


def _gradient(K) -> float:
    K = v.real_scalar("K", K)
    if not K < 0.0:
        raise ParameterError("K", K, "K < 0 Pa/m",
                             "K = dP/dx must be negative for a flow towards +x")
    return K


def channel_numbers(K, P0, H, d, rho_s) -> ChannelNumbers:
    r"""Dimensionless numbers of a channel (Poiseuille) flow from SI quantities.

    Parameters
    ----------
    K : float
        Pressure gradient along the flow :math:`\partial P/\partial x` [Pa/m], < 0.
    P0 : float
        Pressure in the channel [Pa], > 0.
    H : float
        Channel width [m], > 0.
    d : float
        Grain diameter [m], > 0.
    rho_s : float
        Grain density [kg/m^3], > 0 (kept for symmetry with the velocity
        scale; beta does not depend on it).

    Returns
    -------
    ChannelNumbers
        ``Lambda = H/d``, ``beta = sqrt(-K H / P0)``.

    Examples
    --------
    Sect. 5.3 of the paper: H = 0.1 m and d = 0.5 mm give Lambda = 200 (the
    paper prints 20), and beta = 0.316 is below sqrt(2 mu_s) = 0.874: that
    channel does not flow.

    >>> n = channel_numbers(K=-100.0, P0=100.0, H=0.1, d=0.5e-3, rho_s=2500.0)
    >>> round(n.Lambda, 9), round(n.beta, 4)
    (200.0, 0.3162)
    """
    K = _gradient(K)
    P0 = v.positive("P0", P0)
    H = v.positive("H", H)
    d = v.positive("d", d)
    v.positive("rho_s", rho_s)
    return ChannelNumbers(H / d, math.sqrt(-K * H / P0))


def channel_velocity_scale(K, H, rho_s) -> float:
    r"""Velocity scale of channel flow :math:`\sqrt{-KH/\rho_s}` [m/s].

    Parameters
    ----------
    K : float
        Pressure gradient [Pa/m], < 0.
    H : float
        Channel width [m], > 0.
    rho_s : float
        Grain density [kg/m^3], > 0.

    Examples
    --------
    >>> round(channel_velocity_scale(-100.0, 0.1, 2500.0), 6)
    0.063246
    """
    K = _gradient(K)
    return math.sqrt(-K * v.positive("H", H) / v.positive("rho_s", rho_s))


@_shared_parameters
def plane_shear_si(result, U0, H, P0) -> dict:
    """Profiles of a :class:`~muI_core.PlaneShearResult` in SI units.

    Parameters
    ----------
    result : PlaneShearResult
    {shear_si_inputs}

    Returns
    -------
    dict
        ``y`` [m], ``u`` [m/s], ``gamma_dot`` [1/s], ``pressure`` [Pa],
        ``shear_stress`` [Pa], ``y_c`` [m] (bottom of the flowing layer),
        ``flowing_thickness`` [m] and ``depth`` below the moving plate [m].
    """
    U0, H, P0 = v.positive("U0", U0), v.positive("H", H), v.positive("P0", P0)
    return {
        **_shear_profiles(result, U0, H, P0),
        # from the thickness in grain diameters (d = H / Lambda), not from the rounded y_c
        "flowing_thickness": result.flowing_thickness * H / result.Lambda,
    }


def _shear_profiles(result, U0, H, P0) -> dict:
    """The SI fields common to the local and nonlocal plane-shear results (inputs checked)."""
    return {
        "y": np.asarray(result.y) * H,
        "u": np.asarray(result.u) * U0,
        "gamma_dot": np.asarray(result.gamma_dot) * U0 / H,
        "pressure": np.asarray(result.pressure) * P0,
        "shear_stress": result.shear_stress * P0,
        "y_c": result.y_c * H,
        "depth": np.asarray(result.depth) * H / result.Lambda,
    }


@_shared_parameters
def poiseuille_si(result, K, H, P0, rho_s) -> dict:
    """Profiles of a :class:`~muI_core.PoiseuilleResult` in SI units.

    Parameters
    ----------
    result : PoiseuilleResult
    {channel_si_inputs}

    Returns
    -------
    dict
        ``y`` [m], ``u`` [m/s], ``gamma_dot`` [1/s], ``tau`` [Pa],
        ``u_max`` [m/s], ``y_c`` [m] and ``plug_width`` [m] (full width).
    """
    return {**_channel_profiles(result, K, H, P0, rho_s),
            "plug_width": 2.0 * result.plug_half_width * H}


def _channel_profiles(result, K, H, P0, rho_s) -> dict:
    """The SI fields common to the local and nonlocal channel results (checks the inputs)."""
    scale = channel_velocity_scale(K, H, rho_s)
    H, P0 = v.positive("H", H), v.positive("P0", P0)
    return {
        "y": np.asarray(result.y) * H,
        "u": np.asarray(result.u) * scale,
        "gamma_dot": np.asarray(result.gamma_dot) * scale / H,
        "tau": np.asarray(result.tau) * P0,
        "u_max": result.u_max * scale,
        "y_c": result.y_c * H,
    }


@_shared_parameters
def nonlocal_plane_shear_si(result, U0, H, P0) -> dict:
    """Profiles of a :class:`~muI_core.NonlocalPlaneShearResult` in SI units.

    The nonlocal bed creeps: no material is at rest, so there is no flowing thickness; what
    replaces it is the local yield point ``y_c`` (where mu = mu_s, the top of the creeping bed)
    and the e-folding depth of the creep velocity below it, ``creep_length``.

    Parameters
    ----------
    result : NonlocalPlaneShearResult
    {shear_si_inputs}

    Returns
    -------
    dict
        ``y`` [m], ``u`` [m/s], ``gamma_dot`` [1/s], ``g`` fluidity gamma_dot/mu [1/s],
        ``pressure`` [Pa], ``shear_stress`` [Pa], ``y_c`` [m] (local yield point; 0 when
        mu > mu_s across the gap), ``depth`` below the moving plate [m] and ``creep_length``
        [m] (0 when there is no creeping bed).

    Examples
    --------
    >>> from muI_core import nonlocal_plane_shear, nonlocal_plane_shear_si
    >>> si = nonlocal_plane_shear_si(nonlocal_plane_shear(20.0, 0.01, 0.01), 0.1, 0.01, 1e3)
    >>> round(si["creep_length"] * 1e3, 3)        # mm: 2.89 grain diameters of 0.5 mm
    1.445
    """
    U0, H, P0 = v.positive("U0", U0), v.positive("H", H), v.positive("P0", P0)
    return {
        **_shear_profiles(result, U0, H, P0),
        "g": np.asarray(result.g) * U0 / H,
        "creep_length": result.creep_length * H / result.Lambda,
    }


@_shared_parameters
def nonlocal_poiseuille_si(result, K, H, P0, rho_s) -> dict:
    r"""Profiles of a :class:`~muI_core.NonlocalPoiseuilleResult` in SI units.

    The nonlocal centre creeps instead of moving as a rigid plug, so there is no plug width;
    ``y_c`` is the local yield point (where :math:`|\tau| = \mu_s P`) and the size-dependent
    onset of flow is given as the critical pressure gradient.

    Parameters
    ----------
    result : NonlocalPoiseuilleResult
    {channel_si_inputs}

    Returns
    -------
    dict
        ``y`` [m], ``u`` [m/s], ``gamma_dot`` [1/s], ``g`` fluidity
        :math:`|\dot\gamma|/\mu` [1/s], ``tau`` [Pa], ``u_max`` [m/s], ``y_c`` [m] (local
        yield point from the lower wall) and ``K_threshold`` [Pa/m], the pressure gradient
        :math:`-\beta_c^2 P_0/H` below which (in magnitude) the channel is static.

    Examples
    --------
    >>> from muI_core import nonlocal_poiseuille, nonlocal_poiseuille_si
    >>> si = nonlocal_poiseuille_si(nonlocal_poiseuille(20.0, 1.0), -1e5, 0.01, 1e3, 2500.0)
    >>> round(si["K_threshold"])                  # Pa/m (local mu(I): -2 mu_s P0/H = -76373)
    -92463
    """
    out = _channel_profiles(result, K, H, P0, rho_s)  # checks K, H, P0, rho_s
    return {**out, "g": np.asarray(result.g) * channel_velocity_scale(K, H, rho_s) / H,
            "K_threshold": -result.flow_threshold**2 * P0 / H}


def transient_si(result, length, velocity, time, pressure=None) -> dict:
    """A :class:`~muI_core.StartUpResult` or :class:`~muI_core.StopResult` in SI units.

    Parameters
    ----------
    result : StartUpResult or StopResult
    length : float
        Length unit of ``y`` [m] (the gap, channel width or layer depth).
    velocity : float
        Velocity unit [m/s] (``result.velocity_unit``).
    time : float
        Time unit [s] (``result.time_unit``).
    pressure : float, optional
        Pressure unit [Pa]; ``pressure`` is returned only when given.

    Returns
    -------
    dict
        ``t`` [s], ``y`` [m], ``u`` [m/s] (shape ``(len(t), len(y))``), ``y_mid`` [m],
        ``gamma_dot`` [1/s] (per cell), ``flowing_thickness`` [m] (per frame), ``t_end`` [s]
        (``time_to_steady`` of a start-up, ``t_stop`` of a stop) and, with ``pressure``,
        ``pressure`` [Pa] (per cell).
    """
    length, velocity = v.positive("length", length), v.positive("velocity", velocity)
    time = v.positive("time", time)
    steady_state = getattr(result, "steady", None) or result.initial  # start-up | stop
    d = length / steady_state.Lambda  # grain size
    out = {
        "t": np.asarray(result.t) * time,
        "y": np.asarray(result.y) * length,
        "u": np.asarray(result.u) * velocity,
        "y_mid": np.asarray(result.y_mid) * length,
        "gamma_dot": np.asarray(result.gamma_dot) * velocity / length,
        "flowing_thickness": np.asarray(result.flowing_thickness) * d,
        "t_end": getattr(result, result.HEADLINE) * time,
    }
    if pressure is not None:
        out["pressure"] = np.asarray(result.pressure) * v.positive("pressure", pressure)
    return out


def incline_numbers(theta, h, d) -> InclineNumbers:
    r"""Dimensionless numbers of a flow down an inclined plane from SI quantities.

    Parameters
    ----------
    theta : float
        Slope of the plane [degrees], ``0 < theta < 90``.
    h : float
        Depth of the flowing layer, normal to the plane [m], > 0.
    d : float
        Grain diameter [m], > 0.

    Returns
    -------
    InclineNumbers
        ``theta`` (unchanged) and ``Lambda = h/d``.

    Examples
    --------
    A 1 cm layer of 0.53 mm glass beads (Pouliquen 1999) on a 25 degree slope:

    >>> n = incline_numbers(theta=25.0, h=0.01, d=0.53e-3)
    >>> n.theta, round(n.Lambda, 3)
    (25.0, 18.868)
    """
    theta = v.in_open_interval("theta", theta, 0.0, 90.0)
    return InclineNumbers(theta, v.positive("h", h) / v.positive("d", d))


def incline_velocity_scale(h, g=9.81) -> float:
    r"""Velocity scale of the inclined plane :math:`\sqrt{gh}` [m/s].

    Parameters
    ----------
    h : float
        Flowing depth [m], > 0.
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Examples
    --------
    >>> round(incline_velocity_scale(0.01), 6)
    0.313209
    """
    return math.sqrt(v.positive("g", g) * v.positive("h", h))


def inclined_plane_si(result, h, g=9.81, rho_s=None) -> dict:
    r"""Profiles of an :class:`~muI_core.InclinedPlaneResult` in SI units.

    Parameters
    ----------
    result : InclinedPlaneResult or NonlocalInclineResult
        Both have the same fields and units.
    h : float
        Flowing depth [m] (the grain size is ``h / result.Lambda``).
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.
    rho_s : float, optional
        Grain density [kg/m^3]; when given, the pressure is returned too
        (bulk density :math:`\Phi_{max}\rho_s`).

    Returns
    -------
    dict
        ``y`` height above the base [m], ``depth`` below the surface [m],
        ``u`` [m/s], ``gamma_dot`` [1/s], ``u_surface`` and ``u_mean`` [m/s],
        ``flux`` (volume flux per unit width) [m^2/s], and with ``rho_s``
        ``pressure`` [Pa].

    Examples
    --------
    >>> from muI_core import inclined_plane, inclined_plane_si
    >>> si = inclined_plane_si(inclined_plane(25.0, 20.0), h=0.01)
    >>> round(si["u_surface"], 4), round(si["flux"] * 1e3, 4)   # m/s, 10^-3 m^2/s
    (0.4095, 2.4572)
    """
    scale = incline_velocity_scale(h, g)
    h, g = v.positive("h", h), v.positive("g", g)
    out = {
        "y": np.asarray(result.y) * h,
        "depth": np.asarray(result.depth) * h / result.Lambda,
        "u": np.asarray(result.u) * scale,
        "gamma_dot": np.asarray(result.gamma_dot) * scale / h,
        "u_surface": result.u_surface * scale,
        "u_mean": result.u_mean * scale,
        "flux": result.flux * scale * h,
    }
    if rho_s is not None:
        rho = result.rheology.phi_max * v.positive("rho_s", rho_s)
        out["pressure"] = (np.asarray(result.pressure) * rho * g * h
                           * math.cos(math.radians(result.theta)))
    return out
