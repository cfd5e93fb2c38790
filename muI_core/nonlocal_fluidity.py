r"""Nonlocal granular fluidity (NGF): creep, size-dependent thresholds and :math:`h_{stop}`.

The local :math:`\mu(I)` law draws a sharp static bed, a rigid plug and lets layers of any
thickness flow down a slope. The NGF model of Kamrin & Koval (2012) and Henann & Kamrin (2013)
adds a diffusion of the *granular fluidity* :math:`g = \dot\gamma/\mu` [1/s] over a
cooperativity length, in one of two steady forms (``form``):

``"hk2013"`` (Henann & Kamrin 2013, Eqs. 3-5 of [1]_)

.. math::

    \xi^2 \nabla^2 g = g - g_{loc}, \qquad \xi = \frac{A d}{\sqrt{|\mu - \mu_s|}}, \qquad
    g_{loc} = \sqrt{\frac{P}{\rho_s d^2}}\,\frac{\mu - \mu_s}{b\,\mu}\ (\mu > \mu_s),
    \ 0\ \text{otherwise};

``"kh2015"`` (default; the steady state of the dynamic form of Kamrin & Henann 2015, [2]_)

.. math::

    A^2 d^2 \nabla^2 g = (\mu_s - \mu)\, g + b \sqrt{\frac{\rho_s d^2}{P}}\, \mu\, g^2 .

Both have the local solution :math:`g = g_{loc}` where :math:`\mu > \mu_s` and the field is
uniform, i.e. the linearised (Bingham-like) law :math:`\mu = \mu_s + b I`. The kh2015 form also
has :math:`g = 0` as a solution everywhere: a flowing state exists only where :math:`g = 0` is
linearly unstable, which gives size-dependent flow thresholds (:func:`nonlocal_flow_threshold`)
and the stopping height of inclined layers (:func:`h_stop`).

Parameters of the model: :math:`\mu_s` and :math:`b = (\mu_2 - \mu_s)/I_0` of a
:class:`~muI_core.rheology.Rheology` (the slope of its linearised law, whatever its ``law``)
and the nonlocal amplitude ``A`` [-]. For glass beads ([1]_, Table 1) :math:`\mu_s = 0.3819`,
:math:`b = 0.9377`, :math:`A = 0.48`: the defaults here (``GLASS_BEADS`` gives
:math:`\mu_s = \tan 20.9° = 0.38186` and :math:`b = 0.93773`).

Boundary conditions on :math:`g`: :math:`\partial g/\partial n = 0` at solid walls (the choice of
the Henann-Kamrin finite-element implementation, [1]_), :math:`\partial g/\partial n = 0` at a free
surface and :math:`g = 0` at the rough base of an incline (the conditions that give the finite
stopping height of [2]_; with a Neumann base any layer would flow). Walls and base are a
parameter (``wall``/``base``: ``"neumann"`` | ``"dirichlet"``).

The numerics (:mod:`muI_core._nonlocal_bvp`): second-order finite volumes on ``n`` uniform
nodes, Newton's method with tridiagonal solves to a relative step of 1e-13, the flowing branch
selected by a discrete linear-stability test and a monotone start (never the trivial branch).
The discretisation error is O(h²), h = 1/(n - 1) (measured in the tests).

References
----------
.. [1] D. L. Henann, K. Kamrin, "A predictive, size-dependent continuum model for dense
   granular flows", PNAS 110, 6730-6735 (2013). doi:10.1073/pnas.1219153110
.. [2] K. Kamrin, D. L. Henann, "Nonlocal modeling of granular flows down inclines",
   Soft Matter 11, 179-185 (2015). doi:10.1039/c4sm01838a
.. [3] K. Kamrin, G. Koval, "Nonlocal constitutive relation for steady granular flow",
   Phys. Rev. Lett. 108, 178301 (2012). doi:10.1103/PhysRevLett.108.178301
.. [4] O. Pouliquen, "Scaling laws in granular flows down rough inclined planes",
   Phys. Fluids 11, 542-548 (1999). doi:10.1063/1.869928
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq
from scipy.special import airy, airye

from . import _nonlocal_bvp as bvp
from . import _validation as v
from ._results import FlowResult
from .errors import ParameterError
from .plane_shear import plane_shear
from .rheology import GLASS_BEADS, Rheology

__all__ = [
    "NGF_FORMS",
    "NonlocalPlaneShearResult",
    "NonlocalPoiseuilleResult",
    "NonlocalInclineResult",
    "nonlocal_plane_shear",
    "nonlocal_poiseuille",
    "nonlocal_flow_threshold",
    "nonlocal_inclined_plane",
    "h_stop",
]

#: Nonlocal amplitude A of glass beads, Henann & Kamrin (2013), Table 1.
A_GLASS_BEADS = 0.48
_BOUNDARY_CONDITIONS = ("neumann", "dirichlet")
_MAX_LAMBDA = 1e6
_K_RTOL = 1e-13


# --- the two steady forms: a registry of their finite-volume coefficients -------------------

@dataclasses.dataclass(frozen=True)
class NGFForm:
    r"""One steady form of the fluidity equation, as coefficients of
    :math:`\epsilon_A g'' = a g + c g^2 - s` (made dimensionless by the configuration).

    ``terms(mu, mu_s, b, vol, inv_w, w_int)`` returns the control-volume integrals
    :math:`(\bar a, \bar c, \bar s)` and their derivatives with respect to :math:`\mu`, where the
    configuration's local fluidity is :math:`g_{loc} = W (\mu - \mu_s)/(b\mu)`, ``vol`` the
    control-volume lengths, ``inv_w`` and ``w_int`` the integrals of :math:`1/W` and :math:`W`.
    ``has_threshold``: whether :math:`g = 0` solves the equation (flow needs an instability).
    """

    name: str
    source: str
    has_threshold: bool
    terms: Callable


def _kh2015_terms(mu, mu_s, b, vol, inv_w, w_int):
    a = vol * (mu_s - mu)
    c = b * mu * inv_w
    zero = np.zeros_like(mu)
    return (a, c, zero), (-vol, b * inv_w, zero)


def _hk2013_terms(mu, mu_s, b, vol, inv_w, w_int):
    excess = mu - mu_s
    plus = np.maximum(excess, 0.0)
    a = vol * np.abs(excess)
    zero = np.zeros_like(mu)
    flowing = plus > 0.0  # the source vanishes elsewhere (also where mu = 0: no 0/0)
    s = np.divide(w_int * plus * plus, b * mu, out=zero.copy(), where=flowing)
    ds = np.divide(w_int * plus * (mu + mu_s), b * mu * mu, out=zero.copy(), where=flowing)
    return (a, zero, s), (vol * np.sign(excess), zero, ds)


#: The steady forms by name (``form=`` of every function here).
NGF_FORMS: dict[str, NGFForm] = {
    "kh2015": NGFForm("kh2015", "Kamrin & Henann 2015, doi:10.1039/c4sm01838a", True,
                      _kh2015_terms),
    "hk2013": NGFForm("hk2013", "Henann & Kamrin 2013, doi:10.1073/pnas.1219153110", False,
                      _hk2013_terms),
}


def _form(form) -> NGFForm:
    if not isinstance(form, str) or form not in NGF_FORMS:
        raise ParameterError("form", form, " or ".join(repr(k) for k in NGF_FORMS))
    return NGF_FORMS[form]


def _condition(name, value) -> str:
    if not isinstance(value, str) or value not in _BOUNDARY_CONDITIONS:
        raise ParameterError(name, value, "'neumann' (dg/dn = 0) or 'dirichlet' (g = 0)")
    return value


def _nodes(n) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3:
        raise ParameterError("n", n, "an integer >= 3")
    return int(n)


def _flowing_branch(spec: NGFForm, disc, eps_A, a, c, s, guess=None):
    """Newton solution on the flowing branch, or None where only g = 0 exists.

    kh2015: a flowing state exists iff g = 0 is linearly unstable (discrete test);
    hk2013: iff the local source is positive somewhere.
    """
    if spec.has_threshold:
        if not bvp.unstable(disc, eps_A, a):
            return None
    elif not np.any(s > 0.0):
        return None
    return bvp.solve(disc, eps_A, a, c, s, guess)


def _slope(rheology: Rheology) -> float:
    """b = (mu_2 - mu_s)/I0: slope of the linearised law mu = mu_s + b I [-]."""
    return (rheology.mu_2 - rheology.mu_s) / rheology.I0


class _Grid(NamedTuple):
    """What every solver here starts from: its checked inputs, nodes and model constants."""

    A: float
    spec: NGFForm
    n: int
    disc: bvp.Discretisation
    y: np.ndarray
    vol: np.ndarray
    mu_s: float
    b: float
    eps_A: float  # (A / Lambda)^2, the coefficient of g''


def _grid(Lambda, A, form, n, rheology: Rheology, condition: str, lower, upper=None) -> _Grid:
    """Checks ``A``, ``form``, the condition ``lower`` (named ``condition``) and ``n``, in that
    order, and builds the grid of ``n`` nodes (``upper`` defaults to ``lower``)."""
    A = v.positive("A", A)
    spec = _form(form)
    lower = _condition(condition, lower)
    n = _nodes(n)
    disc = bvp.Discretisation(n, lower, lower if upper is None else upper)
    return _Grid(A=A, spec=spec, n=n, disc=disc, y=disc.nodes(), vol=disc.volumes(),
                 mu_s=rheology.mu_s, b=_slope(rheology), eps_A=(A / Lambda) ** 2)


# --- results -------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class _NonlocalProfiles(FlowResult):
    r"""Fields shared by the NGF results (documented in each subclass); built by keyword.

    From :class:`~muI_core._results.FlowResult`: :meth:`profiles`, ``ill_posed`` (where the
    *local* mu(I) equations would be ill-posed at this state's I, Barker et al. 2015; the
    well-posedness of NGF itself is not analysed here) and :meth:`regions`, which adds
    ``"creep"``: material that moves although :math:`\mu \le \mu_s` (at rest in local mu(I)).
    """

    rheology: Rheology
    A: float
    form: str
    y: np.ndarray
    u: np.ndarray
    gamma_dot: np.ndarray
    g: np.ndarray
    I: np.ndarray
    mu: np.ndarray
    phi: np.ndarray
    pressure: np.ndarray

    def regions(self) -> dict[str, np.ndarray]:
        """``"static"``, ``"creep"`` (moving with mu <= mu_s) and ``"ill_posed"`` masks."""
        return {**super().regions(),
                "creep": self.flowing & (np.asarray(self.mu) <= self.rheology.mu_s)}


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class NonlocalPlaneShearResult(_NonlocalProfiles):
    r"""Steady NGF plane-shear profile (returned by :func:`nonlocal_plane_shear`).

    Same geometry and units as :class:`~muI_core.plane_shear.PlaneShearResult`: arrays run from
    the fixed plate (``y[0] = 0``) to the moving plate (``y[-1] = 1``), uniform grid, read-only.

    Attributes
    ----------
    Lambda, alpha, epsilon : float
        Inputs :math:`\Lambda = H/d`, :math:`\alpha = U_0/\sqrt{P_0/\rho_s}`,
        :math:`\varepsilon = \rho g d/P_0` [-].
    rheology : Rheology
    A : float
        Nonlocal amplitude [-].
    form : {"kh2015", "hk2013"}
    wall : {"neumann", "dirichlet"}
        Condition on :math:`g` at both plates.
    y : ndarray
        :math:`y^* = y/H` [-].
    u : ndarray
        :math:`u^* = u/U_0` [-], :math:`u^*(0) = 0`, :math:`u^*(1) = 1`; positive in the creeping
        bed (integrated from the fixed plate, so tiny values keep their relative precision).
    gamma_dot : ndarray
        :math:`\dot\gamma^* = \dot\gamma H/U_0 = \mu g^*` [-].
    g : ndarray
        Fluidity :math:`g^* = g H/U_0` [-].
    I : ndarray
        Inertial number :math:`\alpha\dot\gamma^*/(\Lambda\sqrt{P^*})` [-].
    mu : ndarray
        Stress ratio :math:`k/P^*` [-] (below :math:`\mu_s` in the creeping bed).
    phi : ndarray
        Packing fraction :math:`\Phi_{max} - \zeta I` [-] (a posteriori, as in the local solution).
    pressure : ndarray
        :math:`P^* = 1 + \varepsilon\Lambda(1 - y^*)` [-].
    depth : ndarray
        :math:`\Lambda(1 - y^*)`, grain diameters below the moving plate [-].
    shear_stress : float
        :math:`k = \tau/P_0` [-], uniform.
    y_c : float
        Local yield point, where :math:`\mu = \mu_s` [-]; 0.0 if :math:`\mu > \mu_s` everywhere.
    regime : {"full", "localized"}
        ``"localized"``: a creeping bed (:math:`\mu < \mu_s`) lies below :math:`y_c`.
    creep_length : float
        e-folding depth of :math:`u` in the creeping bed, in grain diameters [-]: minus the inverse
        least-squares slope of :math:`\ln u^*` against depth over the nodes between :math:`y_c`
        and :math:`y_c/2` (the upper half of the bed; the lower half feels the fixed plate, where
        :math:`u^* \to 0`) with :math:`u^* \ge 10^{-12} u^*(y_c)`. 0.0 when the bed holds fewer
        than two such nodes (``regime == "full"`` included).
    newton_iterations : int
        Newton steps of the inner solves, summed (for benchmarks).
    """

    Lambda: float
    alpha: float
    epsilon: float
    wall: str
    depth: np.ndarray
    shear_stress: float
    y_c: float
    regime: str
    creep_length: float
    newton_iterations: int

    PROFILE_FIELDS = ("y", "u", "gamma_dot", "g", "I", "mu", "phi", "pressure", "depth")
    REPR_FIELDS = ("Lambda", "alpha", "epsilon", "A", "form", "regime", "shear_stress",
                   "creep_length")



@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class NonlocalPoiseuilleResult(_NonlocalProfiles):
    r"""Steady NGF channel flow (returned by :func:`nonlocal_poiseuille`).

    Units as :class:`~muI_core.poiseuille.PoiseuilleResult`: :math:`u^* = u/\sqrt{-KH/\rho_s}`,
    :math:`\tau^* = \beta^2(1/2 - y^*)`, :math:`P^* = 1`.

    Attributes
    ----------
    Lambda, beta : float
        Inputs :math:`\Lambda = H/d`, :math:`\beta = \sqrt{-KH/P_0}` [-].
    rheology : Rheology
    A : float
    form : {"kh2015", "hk2013"}
    wall : {"neumann", "dirichlet"}
    y : ndarray
        :math:`y^*` in [0, 1] [-], uniform.
    u : ndarray
        :math:`u^*` [-], zero at both walls; the "plug" creeps (no rigid plug in NGF).
    gamma_dot : ndarray
        Signed shear rate :math:`du^*/dy^*` [-].
    g : ndarray
        Fluidity :math:`|\dot\gamma^*|/\mu` [-].
    I : ndarray
        Inertial number :math:`\beta|\dot\gamma^*|/\Lambda` [-].
    mu : ndarray
        :math:`|\tau^*|` [-].
    phi : ndarray
        Packing fraction :math:`\Phi_{max} - \zeta I` [-].
    pressure : ndarray
        :math:`P^* = 1` [-].
    tau : ndarray
        Signed shear stress :math:`\beta^2(1/2 - y^*)` [-].
    u_max : float
        Centre-line velocity :math:`u^*(1/2)` [-] (0.0 when static).
    y_c : float
        Local yield point :math:`1/2 - \mu_s/\beta^2` [-] (0.0 if :math:`\beta^2 \le 2\mu_s`).
    flow_threshold : float
        :math:`\beta_c(\Lambda)` of :func:`nonlocal_flow_threshold` [-].
    regime : {"sheared", "static"}
        From the discrete problem: within O(h²) of ``flow_threshold`` it may differ from
        ``beta > flow_threshold``.
    """

    Lambda: float
    beta: float
    wall: str
    tau: np.ndarray
    u_max: float
    y_c: float
    flow_threshold: float
    regime: str

    PROFILE_FIELDS = ("y", "u", "gamma_dot", "g", "I", "mu", "phi", "pressure", "tau")
    REPR_FIELDS = ("Lambda", "beta", "A", "form", "regime", "u_max", "flow_threshold")



@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class NonlocalInclineResult(_NonlocalProfiles):
    r"""Steady NGF flow down a rough incline (returned by :func:`nonlocal_inclined_plane`).

    Attributes
    ----------
    theta : float
        Inclination [degrees].
    Lambda : float
        Layer thickness :math:`h/d` [-].
    rheology : Rheology
    A : float
    form : {"kh2015", "hk2013"}
    base : {"dirichlet", "neumann"}
        Condition on :math:`g` at the base (the free surface has :math:`\partial g/\partial z = 0`).
    y : ndarray
        :math:`z/h` [-], 0 at the base, 1 at the free surface.
    u : ndarray
        :math:`u/\sqrt{g h}` [-] (:math:`g` gravity), 0 at the base; the units of
        :class:`~muI_core.inclined_plane.InclinedPlaneResult`.
    gamma_dot : ndarray
        :math:`\dot\gamma\sqrt{h/g}` [-].
    g : ndarray
        Fluidity :math:`g\sqrt{h/g}` [-].
    I : ndarray
        Inertial number :math:`\dot\gamma d/\sqrt{P/\rho_s}` [-] at the nodes below the surface.
        The nonlocal shear rate stays finite where :math:`P \to 0`, so the pointwise :math:`I`
        diverges like :math:`(1 - z/h)^{-1/2}` at the free surface; the surface entry
        ``I[-1]`` is the mean of :math:`I` over the surface control volume
        :math:`[1 - \Delta y/2, 1]` (the exact integral of :math:`P^{-1/2}` the finite volumes
        use), finite but growing like :math:`n^{1/2}`.
    mu : ndarray
        :math:`\tan\theta` [-], uniform.
    phi : ndarray
        :math:`\Phi_{max} - \zeta I` [-] (a posteriori; at the surface from the mean ``I[-1]``).
    pressure : ndarray
        :math:`P/(\rho g h\cos\theta) = 1 - z/h` [-], with :math:`\rho = \Phi_{max}\rho_s`.
    depth : ndarray
        :math:`\Lambda(1 - z/h)`, grain diameters below the surface [-].
    u_surface : float
        :math:`u(h)/\sqrt{gh}` [-].
    u_mean : float
        Depth-averaged velocity :math:`\bar u/\sqrt{gh}` [-].
    froude : float
        :math:`Fr = \bar u/\sqrt{g h \cos\theta}` [-] (the convention of
        :func:`~muI_core.flow_rules.pouliquen_froude`).
    flux : float
        Volume flux per unit width in units of :math:`\sqrt{g h^3}` [-] (= ``u_mean``).
    h_stop : float
        :func:`h_stop` at this angle, in grain diameters [-].
    regime : {"flowing", "static"}
        From the discrete problem (within O(h²) of ``h_stop`` it may differ from
        ``Lambda > h_stop``).
    """

    theta: float
    Lambda: float
    base: str
    depth: np.ndarray
    u_surface: float
    u_mean: float
    froude: float
    flux: float
    h_stop: float
    regime: str

    PROFILE_FIELDS = ("y", "u", "gamma_dot", "g", "I", "mu", "phi", "pressure", "depth")
    REPR_FIELDS = ("theta", "Lambda", "A", "form", "regime", "froude", "h_stop")



# --- plane shear -----------------------------------------------------------------------------

def _creep_length(y, u, depth, y_c):
    if y_c <= 0.0:
        return 0.0
    i_c = int(np.searchsorted(y, y_c, side="right")) - 1  # last node at or below y_c
    if i_c < 1:
        return 0.0
    u_c = u[i_c]
    keep = (y <= y_c) & (y >= 0.5 * y_c) & (u >= 1e-12 * u_c) & (u > 0.0)
    if np.count_nonzero(keep) < 2:
        return 0.0
    slope = np.polyfit(depth[keep], np.log(u[keep]), 1)[0]
    return float(-1.0 / slope) if slope < 0.0 else 0.0


def nonlocal_plane_shear(Lambda, alpha, epsilon, rheology: Rheology = GLASS_BEADS,
                         A=A_GLASS_BEADS, form: str = "kh2015", n: int = 401,
                         wall: str = "neumann"):
    r"""Steady plane shear with gravity in the nonlocal granular fluidity model.

    The geometry and numbers of :func:`~muI_core.plane_shear.plane_shear`: the top plate moves
    at :math:`U_0` under :math:`P_0`, the bottom plate is fixed, :math:`\tau = k P_0` is uniform,
    :math:`P^* = 1 + \varepsilon\Lambda(1 - y^*)`, so :math:`\mu = k/P^*`. In these units the
    fluidity :math:`g^* = gH/U_0` obeys

    .. math::

        \frac{A^2}{\Lambda^2}\, g^{*\prime\prime} = (\mu_s - \mu)\, g^*
            + \frac{b\,\mu\,\alpha}{\Lambda\sqrt{P^*}}\, g^{*2}
        \quad\text{(kh2015)}, \qquad
        \frac{A^2}{\Lambda^2}\, g^{*\prime\prime} = |\mu - \mu_s|\,
            \Bigl(g^* - \frac{\Lambda\sqrt{P^*}}{\alpha}\frac{\mu - \mu_s}{b\mu}\Bigr)
        \quad\text{(hk2013, times } |\mu-\mu_s|),

    the latter's source taken only where :math:`\mu > \mu_s`, with :math:`g^{*\prime} = 0` at
    both plates (``wall="neumann"``) or :math:`g^* = 0` (``"dirichlet"``), and
    :math:`u^*(1) - u^*(0) = \int_0^1 \mu g^* dy^* = 1` fixes :math:`k`.

    Parameters
    ----------
    Lambda : float
        Gap in grain diameters :math:`H/d` [-], ``0 < Lambda <= 1e6``.
    alpha : float
        Plate velocity :math:`U_0/\sqrt{P_0/\rho_s}` [-], > 0.
    epsilon : float
        :math:`\rho g d/P_0` [-], >= 0.
    rheology : Rheology, optional
        :math:`\mu_s` and :math:`b = (\mu_2-\mu_s)/I_0` are used (the linearised law).
    A : float, optional
        Nonlocal amplitude [-], > 0 (0.48 for glass beads).
    form : {"kh2015", "hk2013"}, optional
    n : int, optional
        Number of uniformly spaced nodes (>= 3). Error O(1/n²).
    wall : {"neumann", "dirichlet"}, optional
        Condition on :math:`g` at both plates.

    Returns
    -------
    NonlocalPlaneShearResult

    Raises
    ------
    ParameterError
        For an invalid argument (``A <= 0``, unknown ``form`` or ``wall``, ...).

    Notes
    -----
    With :math:`G = \alpha g^*` both equations lose :math:`\alpha`, and the top condition becomes
    :math:`Q(k) = \int_0^1 \mu G\,dy^* = \alpha`. For each trial :math:`k` the fluidity problem is
    solved by Newton's method (its flowing branch, see :mod:`muI_core._nonlocal_bvp`); :math:`k`
    is then updated by Newton's method on :math:`\ln Q(k) = \ln\alpha` with the exact slope from
    one more tridiagonal solve, safeguarded by bisection, to a relative change of 1e-13. It
    starts from the local linear-law stress.

    Examples
    --------
    >>> r = nonlocal_plane_shear(Lambda=20.0, alpha=0.01, epsilon=0.01)
    >>> r.regime, round(float(r.u[-1]), 12), bool(r.u[0] == 0.0)
    ('localized', 1.0, True)
    >>> bool(r.u[(r.y > 0.0) & (r.y < r.y_c)].min() > 0.0)      # the bed creeps
    True
    >>> uniform = nonlocal_plane_shear(Lambda=10.0, alpha=0.1, epsilon=0.0)
    >>> round(uniform.shear_stress, 6)         # = mu_s + b alpha/Lambda: the local answer
    0.391239
    """
    Lambda = v.positive("Lambda", Lambda, upper=_MAX_LAMBDA)
    alpha = v.positive("alpha", alpha)
    epsilon = v.positive("epsilon", epsilon, allow_zero=True)
    A, spec, n, disc, y, vol, mu_s, b, eps_A = _grid(Lambda, A, form, n, rheology, "wall", wall)
    r = rheology
    pressure = 1.0 + epsilon * Lambda * (1.0 - y)
    weight = Lambda * np.sqrt(pressure)  # W: G_loc = W (mu - mu_s)/(b mu)
    inv_w, w_int = vol / weight, vol * weight
    iterations = 0

    def evaluate(k, guess):
        """(G, dG/dk, Q, dQ/dk) at stress k, or None where only g = 0 exists."""
        nonlocal iterations
        mu = k / pressure
        (a, c, s), (da, dc, ds) = spec.terms(mu, mu_s, b, vol, inv_w, w_int)
        sol = _flowing_branch(spec, disc, eps_A, a, c, s, guess)
        if sol is None:
            return None
        iterations += sol.iterations
        G = sol.g
        dmu = mu / k
        dG = bvp.sensitivity(sol, disc, dmu * (da * G + dc * G * G - ds))
        Q = float(np.dot(vol, mu * G))
        if not Q > 0.0:
            return None
        dQ = float(np.dot(vol, dmu * G + mu * dG))
        return G, dG, Q, dQ

    k = plane_shear(Lambda, alpha, epsilon, r.with_law("linear"), n=2).shear_stress
    lo, hi = mu_s, math.inf
    guess = None
    state = None
    for _ in range(200):
        res = evaluate(k, guess)
        if res is None:
            lo, guess = k, None
            k = 0.5 * (lo + hi) if math.isfinite(hi) else mu_s + 2.0 * (k - mu_s)
            continue
        G, dG, Q, dQ = res
        state = (k, G, Q)
        f = math.log(Q / alpha)
        if f < 0.0:
            lo = k
        else:
            hi = k
        step = f * Q / dQ if dQ > 0.0 else math.inf
        if abs(step) <= _K_RTOL * k:
            break
        new = k - step
        if not lo < new < hi:
            new = 0.5 * (lo + hi) if math.isfinite(hi) else mu_s + 2.0 * (k - mu_s)
        if math.isfinite(hi) and hi - lo <= 4e-16 * hi:
            break
        # tangent predictor for the next inner solve, log-linear so that it stays positive
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            guess = G * np.exp(np.clip(np.where(G > 0.0, dG / G, 0.0) * (new - k), -50.0, 50.0))
        k = new
    else:  # pragma: no cover - the safeguarded iteration converges
        raise bvp.ConvergenceError("the shear stress did not converge")

    k, G, Q = state
    g = G / Q  # = G/alpha to 1e-13; makes u*(1) = 1 exactly
    mu = k / pressure
    gamma_dot = mu * g
    u = bvp.cumulative_trapezoid(gamma_dot, disc.h)
    u[-1] = 1.0
    I_arr = alpha * gamma_dot / (Lambda * np.sqrt(pressure))
    depth = Lambda * (1.0 - y)
    y_c = 1.0 - (k / mu_s - 1.0) / (epsilon * Lambda) if epsilon > 0.0 else 0.0
    y_c = max(y_c, 0.0)
    return NonlocalPlaneShearResult(
        Lambda=Lambda, alpha=alpha, epsilon=epsilon, rheology=r, A=A, form=spec.name, wall=wall,
        y=y, u=u, gamma_dot=gamma_dot, g=g, I=I_arr, mu=mu, phi=r.phi_max - r.zeta * I_arr,
        pressure=pressure, depth=depth, shear_stress=k, y_c=y_c,
        regime="localized" if y_c > 0.0 else "full",
        creep_length=_creep_length(y, u, depth, y_c), newton_iterations=iterations)


# --- Poiseuille -------------------------------------------------------------------------------

def _airy_characteristic(beta, Lambda, mu_s, A, wall):
    """Sign-normalised determinant of the linearised kh2015 problem on the lower half-channel.

    (A/Lambda)^2 g'' = (mu_s - beta^2/2 + beta^2 y) g, g'(1/2) = 0 and g'(0) = 0 (neumann) or
    g(0) = 0 (dirichlet): g = c1 Ai(t) + c2 Bi(t), t = sigma (y - y0),
    sigma = (Lambda beta / A)^(2/3), y0 = (beta^2/2 - mu_s)/beta^2. Negative: stable.
    """
    sigma = (Lambda * beta / A) ** (2.0 / 3.0)
    y0 = (0.5 * beta * beta - mu_s) / (beta * beta)
    t0, t1 = -sigma * y0, sigma * (0.5 - y0)  # t0 <= 0 (wall), t1 > 0 (centre line)
    ai0, aip0, bi0, bip0 = airy(t0)
    # Ai'(t1)/Bi'(t1) <= 0; below 1e-60 in size for t1 > 13, where it cannot change the sign
    t1 = np.atleast_1d(t1)
    near = t1 < 13.0
    ratio = np.zeros(t1.shape)
    if near.any():
        _, eaip1, _, ebip1 = airye(t1[near])
        ratio[near] = eaip1 / ebip1 * np.exp(-(4.0 / 3.0) * t1[near] ** 1.5)
    if np.ndim(t0) == 0:
        ratio = ratio[0]
    if wall == "neumann":
        return aip0 - ratio * bip0
    return -(ai0 - ratio * bi0)


#: Scans of (beta^2/2 - mu_s)/mu_s for the first sign change of the Airy determinant, ratio 1.5
#: between points (successive modes are a factor > 3 apart). With Neumann walls the threshold
#: lies below beta^2 = 4 mu_s (the constant test function destabilises there); above 1e-8 for
#: Lambda <= 1e6 (the large-Lambda asymptote gives 3e-4 at 1e6).
_EXCESS_SCAN = {"neumann": np.geomspace(1e-8, 1.0 + 1e-9, 47),
                "dirichlet": np.geomspace(1e-8, 1e8, 92)}


def nonlocal_flow_threshold(Lambda, rheology: Rheology = GLASS_BEADS, A=A_GLASS_BEADS,
                            form: str = "kh2015", wall: str = "neumann"):
    r"""Flow threshold :math:`\beta_c(\Lambda)` of NGF pressure-driven channel flow.

    Parameters
    ----------
    Lambda : float
        Channel width :math:`H/d` [-], ``0 < Lambda <= 1e6``.
    rheology : Rheology, optional
        Only :math:`\mu_s` enters.
    A : float, optional
        Nonlocal amplitude [-], > 0.
    form : {"kh2015", "hk2013"}, optional
    wall : {"neumann", "dirichlet"}, optional

    Returns
    -------
    float
        :math:`\beta_c` [-]: the channel flows iff :math:`\beta > \beta_c`. For hk2013 it is the
        local :math:`\sqrt{2\mu_s}`. For kh2015 it is the :math:`\beta` at which :math:`g = 0`
        loses stability: the lowest eigenvalue of
        :math:`-(A/\Lambda)^2 g'' + (\mu_s - \beta^2|1/2 - y^*|)\,g` vanishes. On each half-channel
        this is Airy's equation, so the threshold is the first root above :math:`\sqrt{2\mu_s}` of
        :math:`\mathrm{Ai}'(t_0)\mathrm{Bi}'(t_1) - \mathrm{Ai}'(t_1)\mathrm{Bi}'(t_0) = 0`
        (Neumann wall; :math:`\mathrm{Ai}, \mathrm{Bi}` at :math:`t_0` for Dirichlet) with
        :math:`t_0 = -\sigma y_0`, :math:`t_1 = \sigma(1/2 - y_0)`,
        :math:`\sigma = (\Lambda\beta/A)^{2/3}`, :math:`y_0 = 1/2 - \mu_s/\beta^2`, solved by
        Brent's method to 1e-14.

    Notes
    -----
    As :math:`\Lambda \to \infty` (Neumann walls) :math:`t_1 \to \infty` and the condition
    becomes :math:`\mathrm{Ai}'(t_0) = 0`, :math:`t_0 = a'_1 = -1.01879`:
    :math:`\beta_c^2/2 - \mu_s \simeq 1.01879\,(2\mu_s)^{2/3} (A/\Lambda)^{2/3}`, so the
    threshold falls to :math:`\sqrt{2\mu_s}` like :math:`\Lambda^{-2/3}`.

    Examples
    --------
    >>> round(nonlocal_flow_threshold(1e6) / 2 ** 0.5 / GLASS_BEADS.mu_s ** 0.5, 4)
    1.0001
    >>> beta_min = (2 * GLASS_BEADS.mu_s) ** 0.5      # the local threshold
    >>> nonlocal_flow_threshold(20.0) > nonlocal_flow_threshold(40.0) > beta_min
    True
    """
    Lambda = v.positive("Lambda", Lambda, upper=_MAX_LAMBDA)
    A = v.positive("A", A)
    spec = _form(form)
    wall = _condition("wall", wall)
    mu_s = rheology.mu_s
    beta_min = math.sqrt(2.0 * mu_s)
    if not spec.has_threshold:
        return beta_min

    def f(excess):  # excess = beta^2/2 - mu_s > 0
        return _airy_characteristic(np.sqrt(2.0 * (mu_s + excess)), Lambda, mu_s, A, wall)

    scan = mu_s * _EXCESS_SCAN[wall]
    values = f(scan)
    first = int(np.argmax(values >= 0.0))  # values[0] < 0: g = 0 is stable at beta_min
    if values[first] < 0.0 or first == 0:  # pragma: no cover - an instability always exists
        raise bvp.ConvergenceError("no flow threshold found")
    x_prev, x = scan[first - 1], scan[first]
    excess = brentq(lambda e: float(f(e)), x_prev, x, xtol=1e-300, rtol=1e-14)
    return math.sqrt(2.0 * (mu_s + excess))


def nonlocal_poiseuille(Lambda, beta, rheology: Rheology = GLASS_BEADS, A=A_GLASS_BEADS,
                        form: str = "kh2015", n: int = 401, wall: str = "neumann"):
    r"""Steady NGF pressure-driven flow between two fixed plates.

    Numbers and units of :func:`~muI_core.poiseuille.poiseuille`: :math:`P^* = 1`,
    :math:`\mu = \beta^2|1/2 - y^*|`, velocity scale :math:`\sqrt{-KH/\rho_s}`. The fluidity
    :math:`g^* = |\dot\gamma^*|/\mu` obeys

    .. math::

        \frac{A^2}{\Lambda^2} g^{*\prime\prime} = (\mu_s - \mu) g^* + \frac{b\mu\beta}{\Lambda}
        g^{*2} \quad\text{(kh2015)}, \qquad
        \frac{A^2}{\Lambda^2} g^{*\prime\prime} = |\mu - \mu_s|\Bigl(g^* -
        \frac{\Lambda}{\beta}\frac{\mu - \mu_s}{b\mu}\Bigr) \quad\text{(hk2013)},

    and :math:`u^*` is the integral of :math:`\mathrm{sign}(1/2 - y^*)\,\mu g^*` from the wall.

    Parameters
    ----------
    Lambda : float
        Channel width :math:`H/d` [-], ``0 < Lambda <= 1e6``.
    beta : float
        :math:`\sqrt{-KH/P_0}` [-], > 0. The linearised law has no upper limit on it.
    rheology : Rheology, optional
    A : float, optional
        Nonlocal amplitude [-], > 0.
    form : {"kh2015", "hk2013"}, optional
    n : int, optional
        Uniform nodes across the channel (>= 3). Error O(1/n²).
    wall : {"neumann", "dirichlet"}, optional

    Returns
    -------
    NonlocalPoiseuilleResult

    Examples
    --------
    >>> r = nonlocal_poiseuille(Lambda=20.0, beta=1.0)
    >>> r.regime, bool(r.u_max > 0.0), bool(r.u.min() >= 0.0)
    ('sheared', True, True)
    >>> beta_c = nonlocal_flow_threshold(20.0)
    >>> nonlocal_poiseuille(20.0, 0.98 * beta_c).regime   # above sqrt(2 mu_s) = 0.874, yet static
    'static'
    """
    Lambda = v.positive("Lambda", Lambda, upper=_MAX_LAMBDA)
    beta = v.positive("beta", beta)
    A, spec, n, disc, y, vol, mu_s, b, eps_A = _grid(Lambda, A, form, n, rheology, "wall", wall)
    r = rheology
    tau = beta * beta * (0.5 - y)
    mu = np.abs(tau)
    weight = Lambda / beta
    (a, c, s), _ = spec.terms(mu, mu_s, b, vol, vol / weight, vol * weight)
    sol = _flowing_branch(spec, disc, eps_A, a, c, s)
    g = np.zeros(n) if sol is None else sol.g
    flowing = bool(np.any(g > 0.0))
    gamma_dot = np.sign(0.5 - y) * mu * g
    u = bvp.cumulative_trapezoid(gamma_dot, disc.h)
    # centre line: trapezoid from the last node below 1/2, where gamma_dot -> 0 by symmetry
    i = int(np.searchsorted(y, 0.5, side="right")) - 1
    u_max = float(u[i] + 0.5 * (0.5 - y[i]) * gamma_dot[i])
    u = np.where(y <= 0.5, u, u[::-1])  # the upper half mirrors the lower (the discrete
    # solution is symmetric to rounding; this makes u*(1) = 0 exactly)
    I_arr = beta * np.abs(gamma_dot) / Lambda
    excess = 0.5 * beta * beta - mu_s
    return NonlocalPoiseuilleResult(
        Lambda=Lambda, beta=beta, rheology=r, A=A, form=spec.name, wall=wall, y=y, u=u,
        gamma_dot=gamma_dot, g=g, I=I_arr, mu=mu, phi=r.phi_max - r.zeta * I_arr,
        pressure=np.ones(n), tau=tau, u_max=u_max,
        y_c=excess / (beta * beta) if excess > 0.0 else 0.0,
        flow_threshold=nonlocal_flow_threshold(Lambda, r, A, spec.name, wall),
        regime="sheared" if flowing else "static")


# --- inclined plane --------------------------------------------------------------------------

def h_stop(theta, rheology: Rheology = GLASS_BEADS, A=A_GLASS_BEADS, base: str = "dirichlet"):
    r"""Stopping height of the kh2015 NGF model on a rough incline, in grain diameters.

    .. math::

        \frac{h_{stop}}{d} = \frac{\pi}{2}\,\frac{A}{\sqrt{\tan\theta - \mu_s}}

    Parameters
    ----------
    theta : float or array_like
        Inclination [degrees], ``0 < theta < 90``.
    rheology : Rheology, optional
        Only :math:`\mu_s` enters.
    A : float, optional
        Nonlocal amplitude [-], > 0.
    base : {"dirichlet", "neumann"}, optional
        Condition on :math:`g` at the base. ``"neumann"`` gives 0 (any layer flows).

    Returns
    -------
    float or ndarray
        :math:`h_{stop}/d` [-]; ``inf`` where :math:`\tan\theta \le \mu_s` (no layer flows).

    Notes
    -----
    On the incline :math:`\mu = \tan\theta` is uniform, so the linearisation of the kh2015 form
    about :math:`g = 0`, :math:`A^2 d^2 g'' = (\mu_s - \tan\theta) g` with :math:`g(0) = 0` at the
    base and :math:`g'(h) = 0` at the free surface, has constant coefficients. Its modes are
    :math:`\sin((2m+1)\pi z/2h)`; the lowest grows iff
    :math:`\tan\theta - \mu_s > A^2 d^2 \pi^2/(4h^2)`, which is the formula above (Kamrin &
    Henann 2015, [2]_ of the module). A layer thinner than :math:`h_{stop}` has only the static
    solution :math:`g = 0`. The hk2013 form has no :math:`h_{stop}` (every layer flows once
    :math:`\tan\theta > \mu_s`).

    See Also
    --------
    muI_core.flow_rules.pouliquen_h_stop : the measured :math:`h_{stop}(\theta)` of glass beads
        (Pouliquen 1999, [4]_ of the module), in metres; divide by the rule's ``d`` to compare.

    Examples
    --------
    >>> round(h_stop(25.0), 4)
    2.5946
    >>> h_stop(20.0)
    inf
    >>> from muI_core.flow_rules import POULIQUEN_GLASS_BEADS, pouliquen_h_stop
    >>> round(pouliquen_h_stop(25.0) / POULIQUEN_GLASS_BEADS.d, 4)    # measured, h/d
    3.2657
    """
    A = v.positive("A", A)
    base = _condition("base", base)
    scalar = np.ndim(theta) == 0
    th = np.asarray(theta, dtype=float)
    if not np.all(np.isfinite(th)) or np.any((th <= 0.0) | (th >= 90.0)):
        bad = th[~(np.isfinite(th) & (th > 0.0) & (th < 90.0))].flat[0]
        raise ParameterError("theta", float(bad), "0 < theta < 90 (degrees)")
    excess = np.tan(np.radians(th)) - rheology.mu_s
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(excess > 0.0, 0.5 * math.pi * A / np.sqrt(np.maximum(excess, 0.0)),
                       math.inf)
    if base == "neumann":
        out = np.where(excess > 0.0, 0.0, math.inf)
    return float(out) if scalar else out


def nonlocal_inclined_plane(theta, Lambda, rheology: Rheology = GLASS_BEADS, A=A_GLASS_BEADS,
                            form: str = "kh2015", n: int = 401, base: str = "dirichlet"):
    r"""Steady NGF flow of a layer of :math:`\Lambda` grain diameters down a rough incline.

    With :math:`\mu = \tan\theta` uniform, :math:`P = \rho g\cos\theta\,(h - z)`,
    :math:`\rho = \Phi_{max}\rho_s`, lengths in :math:`d` and times in :math:`\sqrt{d/g}`, the
    fluidity :math:`G = g\sqrt{d/g}` obeys, with :math:`y = z/h`,

    .. math::

        \frac{A^2}{\Lambda^2} G'' = (\mu_s - \mu)\,G + \frac{b\,\mu}{\sqrt{\Phi_{max}\cos\theta\,
        \Lambda (1 - y)}}\, G^2 \quad\text{(kh2015)},

    (hk2013: :math:`|\mu-\mu_s|(G - G_{loc})`, :math:`G_{loc} = \sqrt{\Phi_{max}\cos\theta\Lambda
    (1-y)}\,(\mu - \mu_s)/(b\mu)`), :math:`G' = 0` at the free surface and :math:`G = 0` at the
    base (``base="dirichlet"``, Kamrin & Henann 2015) or :math:`G' = 0` (``"neumann"``).
    The :math:`G^2` coefficient is integrably singular at the surface; the finite volumes use its
    exact integral over each control volume. The result is then expressed in the units of
    :func:`~muI_core.inclined_plane.inclined_plane` (velocity :math:`\sqrt{gh}`, time
    :math:`\sqrt{h/g}`), so that the two profiles can be drawn on the same axes.

    Parameters
    ----------
    theta : float
        Inclination [degrees], ``0 < theta < 90``.
    Lambda : float
        Layer thickness :math:`h/d` [-], ``0 < Lambda <= 1e6``.
    rheology : Rheology, optional
        :math:`\mu_s`, :math:`b = (\mu_2-\mu_s)/I_0`, :math:`\Phi_{max}` (bulk density) are used.
    A : float, optional
        Nonlocal amplitude [-], > 0.
    form : {"kh2015", "hk2013"}, optional
    n : int, optional
        Uniform nodes from base to surface (>= 3).
    base : {"dirichlet", "neumann"}, optional

    Returns
    -------
    NonlocalInclineResult

    Notes
    -----
    The local (Bagnold) solution of the same linearised law is
    :math:`u/\sqrt{gh} = \tfrac{2}{3} I_\theta\sqrt{\Phi_{max}\cos\theta}\,\Lambda
    (1 - (1 - y)^{3/2})` with :math:`I_\theta = (\tan\theta - \mu_s)/b`
    (``inclined_plane(theta, Lambda, rheology.with_law("linear"))``); NGF tends to it as
    :math:`A \to 0` (Neumann base) and, for thick layers, away from a boundary layer at the base.
    Near the free surface the nonlocal shear rate does not vanish with :math:`P`, so :math:`I`
    grows without bound there (see :class:`NonlocalInclineResult`).

    Examples
    --------
    >>> r = nonlocal_inclined_plane(theta=25.0, Lambda=20.0)
    >>> r.regime, bool(r.froude > 0.0)
    ('flowing', True)
    >>> nonlocal_inclined_plane(theta=25.0, Lambda=0.9 * h_stop(25.0)).regime
    'static'
    """
    theta = v.in_open_interval("theta", theta, 0.0, 90.0)
    Lambda = v.positive("Lambda", Lambda, upper=_MAX_LAMBDA)
    A, spec, n, disc, y, vol, mu_s, b, eps_A = _grid(Lambda, A, form, n, rheology, "base", base,
                                                     "neumann")
    r = rheology
    mu_value = math.tan(math.radians(theta))
    cos_t = math.cos(math.radians(theta))
    # exact control-volume integrals of W = sqrt(phi cos Lambda (1-y)) and of 1/W
    scale = math.sqrt(r.phi_max * cos_t * Lambda)
    edges = np.concatenate([[0.0], 0.5 * (y[1:] + y[:-1]), [1.0]])
    root = np.sqrt(1.0 - edges)
    inv_w = 2.0 * (root[:-1] - root[1:]) / scale
    w_int = scale * (2.0 / 3.0) * (root[:-1] ** 3 - root[1:] ** 3)
    mu = np.full(n, mu_value)
    (a, c, s), _ = spec.terms(mu, mu_s, b, vol, inv_w, w_int)
    sol = _flowing_branch(spec, disc, eps_A, a, c, s)
    G = np.zeros(n) if sol is None else sol.g
    flowing = bool(np.any(G > 0.0))
    # from lengths in d and times in sqrt(d/g) to the units of inclined_plane: sqrt(g h), h
    root_Lambda = math.sqrt(Lambda)
    g_h = root_Lambda * G
    gamma_dot = mu * g_h
    u = bvp.cumulative_trapezoid(gamma_dot, disc.h)
    pressure = 1.0 - y
    # I = gamma_dot d / sqrt(P/rho_s) = gamma_dot* / (Lambda sqrt(Phi cos(theta) (1 - y)));
    # at the surface node the control-volume mean, gamma_dot* inv_w / vol (see the result)
    I_arr = np.empty(n)
    I_arr[:-1] = gamma_dot[:-1] / (Lambda * math.sqrt(r.phi_max * cos_t) * np.sqrt(pressure[:-1]))
    I_arr[-1] = gamma_dot[-1] * inv_w[-1] / (root_Lambda * vol[-1])
    u_mean = float(np.dot(vol, u))
    hs = h_stop(theta, r, A, base) if spec.has_threshold else (
        0.0 if mu_value > mu_s else math.inf)
    return NonlocalInclineResult(
        theta=theta, Lambda=Lambda, rheology=r, A=A, form=spec.name, base=base, y=y, u=u,
        gamma_dot=gamma_dot, g=g_h, I=I_arr, mu=mu, phi=r.phi_max - r.zeta * I_arr,
        pressure=pressure, depth=Lambda * (1.0 - y), u_surface=float(u[-1]), u_mean=u_mean,
        froude=u_mean / math.sqrt(cos_t), flux=u_mean,
        h_stop=hs, regime="flowing" if flowing else "static")
