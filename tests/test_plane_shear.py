"""Plane shear with gravity (Sect. 4 of the paper): ``muI_core.plane_shear`` against the
independent multiple-precision reference of ``tests/reference.py`` (quadrature of the shear
rate of Eq. 12 + bracketing root finding), over the whole domain of the issue, both laws.

Tolerances.  Shear stress k1, y_c, Lambda_critical: 1e-9 relative.  u (in [0, 1]): 1e-9 absolute.
gamma_dot, I, mu, P*: 1e-9 relative (gamma_dot and I: plus 64 ulps of their largest value, see
ROUND below).  On top of that, each pointwise comparison allows the change
of the *exact* field when y moves by 4 ulps of 1 (``_ulp_spread``): a float y grid
cannot resolve a sheared layer thinner than ~1e-8 of the gap (e.g. Lambda = 1e5, alpha = 1e-6,
epsilon = 10 gives 1 - y_c = 7e-9, where one ulp of y moves u by 1.6e-8).  This allowance is
computed from the reference itself, never from the code under test.
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import reference as ref
from hypothesis import event, given
from hypothesis import strategies as st
from scipy.integrate import solve_bvp

from muI_core import GLASS_BEADS, ParameterError, Rheology, lambda_critical, plane_shear

LAWS = ("full", "linear")
LAMBDA, ALPHA, EPS = ref.domain()
GRID = st.sampled_from([3, 4, 17, 41])


def _rheology(law: str, mu_s=None, mu_2=None, I0=None) -> Rheology:
    if mu_s is None:
        return GLASS_BEADS.with_law(law)
    return Rheology(mu_s, mu_2, I0, law=law)


def _mu_of_I(I, rh: Rheology):
    """Eq. 3 (full) / Eq. 4 (linear), written out here rather than taken from muI_core."""
    I = np.asarray(I, dtype=float)
    if rh.law == "linear":
        return rh.mu_s + (rh.mu_2 - rh.mu_s) * I / rh.I0
    return rh.mu_s + (rh.mu_2 - rh.mu_s) / (rh.I0 / I + 1.0)


#: Absolute uncertainty allowed on a grid abscissa: 4 ulps of 1.0.  Grid points are naturally
#: computed as y = 1 - depth (or y_c + ...), which carries an absolute rounding of ~ulp(1).
DY = 4 * np.spacing(1.0)


def _ulp_spread(r: ref.PlaneShearRef, y):
    """Reference local fields at y and their largest change when y moves by +-DY."""
    here = r.local(y)
    lo, hi = r.local(np.clip(y - DY, 0.0, 1.0)), r.local(np.clip(y + DY, 0.0, 1.0))
    spread = {k: np.maximum(np.abs(lo[k] - here[k]), np.abs(hi[k] - here[k])) for k in here}
    gmax = np.maximum.reduce([here["gamma_dot"], lo["gamma_dot"], hi["gamma_dot"]])
    spread["u"] = 2 * DY * gmax
    return here, spread


def run_core(Lam, alpha, eps, rheology, n, r: ref.PlaneShearRef):
    """plane_shear, accepting only its documented refusal of float64-unrepresentable cases.

    The core refuses (ParameterError naming alpha with the parameters it combines with) when the
    friction at the moving plate would be
    within 1e-200 of mu_2, i.e. when the inertial number there exceeds ~1e200 (the exact gamma_dot
    then overflows float64 for alpha*epsilon of order 80 with glass beads).  This is accepted only
    where the reference confirms that the exact top inertial number is beyond 1e190.
    """
    try:
        return plane_shear(Lam, alpha, eps, rheology, n=n)
    except ParameterError as err:
        if err.name == "Lambda, alpha, epsilon":  # layer thinner than 1e-12 of the gap
            assert r.regime == "localized" and (1 - r.y_c) < mp.mpf("1.01e-12"), str(err)
            event("core refused: layer thinner than 1e-12 of the gap")
            return None
        I_top = r.top_inertial_number()
        assert "alpha" in err.name.split(", ") and I_top > mp.mpf("1e190"), (
            f"core refused a representable case: {err}; exact top I = {mp.nstr(I_top, 5)}")
        event("core refused: top inertial number beyond 1e190")
        return None


def check_against_reference(res, r: ref.PlaneShearRef, rheology: Rheology):
    """Every field of a PlaneShearResult against the reference solution ``r``."""
    Lam, alpha, eps = r.Lambda, r.alpha, r.epsilon
    n = res.y.size
    y = res.y
    fields = ("y", "u", "gamma_dot", "I", "mu", "phi", "pressure")
    for name in fields:
        arr = getattr(res, name)
        assert arr.shape == (n,), name
        assert np.all(np.isfinite(arr)), f"{name} not finite: {arr}"
    for name in ("shear_stress", "y_c", "flowing_thickness"):
        assert math.isfinite(getattr(res, name)), name

    # regime; within 1e-12 of Lambda_critical both regimes are the same flow
    lc = ref.lambda_critical_mp(alpha, eps, r.rheo)
    at_boundary = eps > 0 and abs(mp.mpf(Lam) / lc - 1) < 1e-12
    if not at_boundary:
        assert res.regime == r.regime
    # Lambda_critical field (math.inf when epsilon == 0)
    if eps == 0:
        assert res.Lambda_critical == math.inf
    else:
        assert res.Lambda_critical == pytest.approx(float(lc), rel=1e-9)
    # shear stress k1 = tau / P0, yield point, thickness of the flowing layer
    assert res.shear_stress == pytest.approx(float(r.k1), rel=1e-9)
    yc_ref = float(r.y_c)
    assert abs(res.y_c - yc_ref) <= 1e-9 * yc_ref + (1e-10 if at_boundary else 1e-14)
    assert res.flowing_thickness == pytest.approx(float(mp.mpf(Lam) * (1 - r.y_c)), rel=1e-9)
    if res.regime == "full":
        assert res.y_c == 0.0

    # grid: ascending from the fixed plate (0) to the moving plate (1)
    assert y[0] == 0.0 and y[-1] == 1.0
    assert np.all(np.diff(y) > 0)

    # pointwise fields against the reference
    loc, spread = _ulp_spread(r, y)
    u_ref = r.u(y)
    np.testing.assert_array_less(np.abs(res.u - u_ref), 1e-9 + spread["u"] + 1e-300)
    for name in ("gamma_dot", "I", "mu", "pressure"):
        err = np.abs(getattr(res, name) - loc[name])
        # ROUND: gamma_dot and I vanish linearly at the yield point, where their float value is a
        # difference of O(1) numbers (k1 - mu_s P*): only ~64 ulps of the field's scale there.
        floor = 64 * np.spacing(1.0) * np.max(np.abs(loc[name]))
        floor = floor if name in ("gamma_dot", "I") else 0.0
        bound = 1e-9 * np.abs(loc[name]) + spread[name] + floor + 1e-300
        assert np.all(err <= bound), (
            f"{name}: worst at y={y[np.argmax(err / bound)]!r}: "
            f"got {getattr(res, name)[np.argmax(err / bound)]!r}, "
            f"expected {loc[name][np.argmax(err / bound)]!r}")
    phi_ref = rheology.phi_max - rheology.zeta * loc["I"]
    assert np.all(np.abs(res.phi - phi_ref)
                  <= rheology.zeta * (1e-9 * loc["I"] + spread["I"]) + 1e-15)

    # internal consistency of the arrays (definitions of Sect. 4.1)
    np.testing.assert_allclose(res.gamma_dot, Lam * np.sqrt(res.pressure) * res.I / alpha,
                               rtol=1e-12, atol=0)
    np.testing.assert_allclose(res.mu * res.pressure, res.shear_stress, rtol=1e-12)
    flowing = res.I > 0
    np.testing.assert_allclose(res.mu[flowing], _mu_of_I(res.I[flowing], rheology), rtol=1e-12)
    np.testing.assert_allclose(res.phi, rheology.phi_max - rheology.zeta * res.I, rtol=1e-14,
                               atol=1e-15)
    assert np.all(np.diff(res.u) >= 0), "u must not decrease towards the moving plate"
    # boundary conditions: to 1e-11, i.e. 100x tighter than the profile tolerance (the velocity
    # condition is met through a root solve; 1e-11 still flags an unconverged solve)
    assert res.u[-1] == pytest.approx(1.0, abs=1e-11)

    # boundary conditions and static bed
    if res.regime == "full":
        assert res.u[0] == pytest.approx(0.0, abs=1e-11)
    else:
        i_c = int(np.flatnonzero(y == res.y_c)[0])  # y_c is a grid point
        assert np.count_nonzero(y >= res.y_c) >= n // 2
        assert res.u[i_c] == 0.0
        assert res.mu[i_c] == pytest.approx(rheology.mu_s, rel=1e-12)
        bed = slice(0, i_c)
        assert np.all(res.u[bed] == 0) and np.all(res.gamma_dot[bed] == 0)
        assert np.all(res.I[bed] == 0) and np.all(res.phi[bed] == rheology.phi_max)
        assert np.all(res.mu[bed] <= rheology.mu_s * (1 + 1e-15))


# ---------------------------------------------------------------------------------------------
# property tests over the whole domain
# ---------------------------------------------------------------------------------------------
@ref.ci_settings(max_examples=300)
@given(law=st.sampled_from(LAWS), Lam=LAMBDA, alpha=ALPHA, eps=EPS, n=GRID)
def test_glass_beads_against_reference(law, Lam, alpha, eps, n):
    rheology = _rheology(law)
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(rheology))
    event(f"{law} {r.regime}")
    res = run_core(Lam, alpha, eps, rheology, n, r)
    if res is not None:
        check_against_reference(res, r, rheology)


@ref.ci_settings(max_examples=200)
@given(law=st.sampled_from(LAWS), Lam=LAMBDA, alpha=ALPHA, eps=EPS, n=GRID,
       rh=ref.random_rheologies())
def test_random_rheology_against_reference(law, Lam, alpha, eps, n, rh):
    rheology = _rheology(law, *rh)
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(rheology))
    event(f"{law} {r.regime}")
    res = run_core(Lam, alpha, eps, rheology, n, r)
    if res is not None:
        check_against_reference(res, r, rheology)


# Hand-picked corners of the domain, at the default grid (n = 401).
CORNERS = [
    (0.1, 1e-6, 1e-6), (0.1, 10.0, 1e-6), (0.1, 1e-6, 10.0), (1e5, 1e-6, 10.0),
    (1e5, 10.0, 1e-6), (1e5, 1e-6, 1e-6), (1e5, 1e-6, 0.0), (0.1, 10.0, 0.0),
    (3.0, 1.0, 1.0), (20.0, 0.01, 0.01), (1.0, 0.01, 0.01), (1e3, 3.0, 1.0), (0.3, 3.0, 1.0),
    (1e5, 10.0, 2.0), (1.0, 5.0, 5.0),
]


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("Lam", "alpha", "eps"), CORNERS)
def test_corners_default_grid(law, Lam, alpha, eps):
    rheology = _rheology(law)
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(rheology))
    res = run_core(Lam, alpha, eps, rheology, 401, r)
    assert res is not None, "no corner of this list is beyond the documented overflow limit"
    check_against_reference(res, r, rheology)


#: Whole-gap flows where the integrand h of Eq. 13 decreases over the gap (linear law, I/I0 of
#: order 1e4-1e6): the mean of h over [rho_b, rho_t] was once taken from 12-point Gauss on
#: the whole interval there, k1 off by 3.7e-4 and 8e-4 (found by comparing against the
#: reference over random parameters). (Lambda, alpha, epsilon, mu_s, mu_2, I0).
DECREASING_H = [
    (0.17092223100683973, 209.50926913150653, 167.59459127626198,
     0.3809619783434008, 1.864899072923056, 0.014939049549810082),
    (0.07883900703746806, 811.3406319887616, 304.53269813879587,
     0.011242201788174658, 0.3922448292647541, 0.19866379931405703),
]


@pytest.mark.parametrize(("Lam", "alpha", "eps", "mu_s", "mu_2", "I0"), DECREASING_H)
def test_linear_law_decreasing_integrand(Lam, alpha, eps, mu_s, mu_2, I0):
    rheology = _rheology("linear", mu_s, mu_2, I0)
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(rheology))
    res = run_core(Lam, alpha, eps, rheology, 41, r)
    assert res is not None
    check_against_reference(res, r, rheology)


@pytest.mark.parametrize(("Lam", "alpha", "eps"), [
    (2.6639185048725768e-58, 11.914803163579808, 1.1234782838601367),
    (3.252590120301567e-77, 0.056018556037937074, 12.652641735749317),
])
def test_whole_gap_near_mu_2_in_a_tiny_gap(Lam, alpha, eps):
    """Lambda << 1 with the friction within ~1e-50 of mu_2: I/I0 spans ~50 decades across the
    gap, which the plates' reduced frictions (both 1.0 as floats) carry only through their
    complements; the profile must still follow the reference (these were refused once)."""
    rheology = _rheology("full")
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(rheology))
    res = run_core(Lam, alpha, eps, rheology, 17, r)
    assert res is not None
    check_against_reference(res, r, rheology)


# ---------------------------------------------------------------------------------------------
# limits and special cases
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("Lam", "alpha"), [(0.1, 10.0), (1.0, 0.01), (20.0, 0.3), (1e5, 1e-6)])
def test_epsilon_zero_is_exact_uniform_shear(law, Lam, alpha):
    """eps = 0 (no gravity): uniform shear, u* = y* exactly, gamma_dot* = 1, I = alpha/Lambda
    (Sect. 4.3: the shear rate "reduces to a constant" and "the velocity profile becomes linear"),
    hence k1 = mu(alpha/Lambda) (Eq. 3 / Eq. 4)."""
    rheology = _rheology(law)
    res = plane_shear(Lam, alpha, 0.0, rheology)
    assert res.regime == "full" and res.y_c == 0.0
    assert res.Lambda_critical == math.inf and res.flowing_thickness == Lam
    np.testing.assert_allclose(res.u, res.y, rtol=0, atol=2e-16)
    np.testing.assert_allclose(res.gamma_dot, 1.0, rtol=1e-13)
    np.testing.assert_allclose(res.I, alpha / Lam, rtol=1e-13)
    np.testing.assert_array_equal(res.pressure, 1.0)
    assert res.shear_stress == pytest.approx(float(_mu_of_I(alpha / Lam, rheology)), rel=1e-13)


@pytest.mark.parametrize("law", LAWS)
def test_epsilon_to_zero_limit(law):
    """eps -> 0: the profile tends to the linear one u* = y*, the deviation being O(eps) (first
    order perturbation of P* = 1 + eps Lambda (1 - y*))."""
    rheology = _rheology(law)
    Lam, alpha = 5.0, 0.1
    epss = (1e-4, 1e-6, 1e-8, 1e-10, 1e-12)
    devs = [np.max(np.abs(plane_shear(Lam, alpha, e, rheology).u - np.linspace(0, 1, 401)))
            for e in epss]
    assert all(b < a for a, b in zip(devs, devs[1:], strict=False))
    slopes = [d / e for d, e in zip(devs, epss, strict=True)]  # deviation / eps -> constant
    assert slopes[2] == pytest.approx(slopes[1], rel=1e-3)
    assert slopes[3] == pytest.approx(slopes[1], rel=1e-3)
    assert devs[-1] < 1e-10


def _check_side(res, rheology):
    r = ref.solve_plane_shear(res.Lambda, res.alpha, res.epsilon, ref.rheo_of(rheology))
    check_against_reference(res, r, rheology)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("alpha", "eps"), [(0.01, 0.01), (0.15, 0.007), (1.0, 1.0), (1e-4, 3.0)])
def test_regime_boundary_is_continuous(law, alpha, eps):
    """Lambda just below / above Lambda_critical: full / localized, the same flow (Sect. 4.3: at
    Lambda = Lambda_critical the shear rate vanishes at the bottom plate)."""
    rheology = _rheology(law)
    lc = lambda_critical(alpha, eps, rheology)
    below = plane_shear(lc * (1 - 1e-7), alpha, eps, rheology)
    above = plane_shear(lc * (1 + 1e-7), alpha, eps, rheology)
    assert below.regime == "full" and above.regime == "localized"
    assert above.y_c == pytest.approx(1 - 1 / (1 + 1e-7), rel=1e-6)
    # k1 -> mu_s P*(0) = mu_s (1 + eps Lambda_critical) from both sides (Eq. 20, eqn:mu_vs_P_fin_y1)
    k_c = rheology.mu_s * (1 + eps * lc)
    assert below.shear_stress == pytest.approx(k_c, rel=1e-6)
    assert above.shear_stress == pytest.approx(k_c, rel=1e-6)
    assert below.gamma_dot[0] <= 1e-5 * below.gamma_dot.max()
    assert below.gamma_dot[-1] == pytest.approx(above.gamma_dot[-1], rel=1e-5)
    _check_side(below, rheology)
    _check_side(above, rheology)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("alpha", "eps"), [(0.01, 0.01), (0.15, 0.007), (1.0, 1.0), (1e-4, 3.0)])
def test_exactly_at_lambda_critical(law, alpha, eps):
    """Lambda = lambda_critical(alpha, eps) (a float): either regime, y_c ~ 0, gamma_dot(0) ~ 0,
    and the reference agrees."""
    rheology = _rheology(law)
    lc = lambda_critical(alpha, eps, rheology)
    res = plane_shear(lc, alpha, eps, rheology)
    assert res.y_c <= 1e-12
    assert res.gamma_dot[0] <= 1e-6 * res.gamma_dot.max()
    _check_side(res, rheology)


@pytest.mark.parametrize("Lam", [0.2, 10.0, 1e3])
def test_top_friction_within_1e_12_of_mu2(Lam):
    """alpha*eps ~ 3 (glass beads, full law): the friction at the moving plate is within ~1e-12
    of mu_2 (mu_2 - k1 ~ exp(-alpha eps mu_2 / (I0 (mu_2 - mu_s))), see reference.py), the shear
    rate at the plate is ~1e12: everything must stay finite and accurate."""
    alpha, eps = 3.0, 1.0
    r = ref.solve_plane_shear(Lam, alpha, eps, ref.rheo_of(GLASS_BEADS))
    assert 0 < r.delta < 1e-12  # reference: mu_2 - k1 = 3.4e-13 (Lambda=0.2), 6.2e-13 (localized)
    res = plane_shear(Lam, alpha, eps, GLASS_BEADS)
    assert 0 < GLASS_BEADS.mu_2 - res.shear_stress < 1e-11
    check_against_reference(res, r, GLASS_BEADS)
    assert res.gamma_dot[-1] == pytest.approx(float(r.local([1.0])["gamma_dot"][0]), rel=1e-9)


def test_refusal_beyond_float64_is_documented():
    """alpha = eps = 10 (glass beads, full law): the exact mu_2 - k1 is 2.5e-384 and the exact
    inertial number at the plate 2.9e382, beyond float64.  The core refuses with a
    ParameterError naming the combination that sets the top inertial number, over a static bed
    alpha*epsilon/I0 (not a NaN/inf result, and not alpha alone: issue 7).  Reference values:
    tests/reference.py at DPS = 30."""
    r = ref.solve_plane_shear(1.0, 10.0, 10.0, ref.rheo_of(GLASS_BEADS))
    assert r.delta < mp.mpf("1e-300")
    with pytest.raises(ParameterError) as info:
        plane_shear(1.0, 10.0, 10.0)
    err = info.value
    assert err.name == "alpha, epsilon, I0" and err.value == (10.0, 10.0, GLASS_BEADS.I0)
    assert "alpha*epsilon/I0 = 358" in str(err)  # 100 / 0.279
    # the linear law has no such limit (mu is unbounded): it must just work there
    lin = GLASS_BEADS.with_law("linear")
    check_against_reference(plane_shear(1.0, 10.0, 10.0, lin),
                            ref.solve_plane_shear(1.0, 10.0, 10.0, ref.rheo_of(lin)), lin)


@pytest.mark.parametrize(("alpha", "eps"), [(0.01, 0.01), (1.0, 0.3), (1e-5, 5.0)])
def test_lambda_critical_field_does_not_depend_on_Lambda(alpha, eps):
    """Sect. 4.3: "as long as Lambda_critical is defined ... it does not depend on Lambda"."""
    lc = lambda_critical(alpha, eps)
    for Lam in (0.1, 0.5 * lc, 2 * lc, 50 * lc, 1e5):
        res = plane_shear(Lam, alpha, eps)
        assert res.Lambda_critical == pytest.approx(lc, rel=1e-13)
        if res.regime == "localized":
            assert res.flowing_thickness == pytest.approx(lc, rel=1e-9)
        else:
            assert Lam <= lc and res.flowing_thickness == Lam


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("n", [3, 4, 5, 401, 1000])
@pytest.mark.parametrize("Lam", [1.0, 100.0])
def test_grid_layout(law, n, Lam):
    """Contract: n points, y ascending 0..1; localized: y_c is a grid point and at least n//2
    points lie in [y_c, 1]."""
    res = plane_shear(Lam, 0.01, 0.01, _rheology(law), n=n)
    assert res.regime == ("full" if Lam < 2 else "localized")  # Lambda_critical = 2.196
    assert res.y.size == n and res.y[0] == 0.0 and res.y[-1] == 1.0
    assert np.all(np.diff(res.y) > 0)
    if res.regime == "localized":
        assert res.y_c in res.y
        assert np.count_nonzero(res.y >= res.y_c) >= n // 2


@pytest.mark.parametrize(("Lam", "alpha", "eps"), [(1.0, 1e-6, 1e-3), (0.5, 1e-5, 0.0),
                                                   (100.0, 1e-4, 1e-2)])
def test_full_and_linear_laws_agree_at_small_I(Lam, alpha, eps):
    """For I << I0 the full law reduces to the linear one (Eq. 4, I(mu) differs by the factor
    (mu_2 - mu)/(mu_2 - mu_s) = 1 - O(I/I0)): layer thickness and profiles agree to O(I/I0), and
    the full law, which shears faster at a given stress ratio, needs the thinner layer."""
    lin_rh = GLASS_BEADS.with_law("linear")
    full, lin = plane_shear(Lam, alpha, eps), plane_shear(Lam, alpha, eps, lin_rh)
    small = full.I.max() / GLASS_BEADS.I0
    assert small < 1e-2
    assert full.regime == lin.regime
    if eps > 0:
        ratio = lambda_critical(alpha, eps) / lambda_critical(alpha, eps, lin_rh)
        assert 0 < 1 - ratio <= small
    assert abs(full.shear_stress / lin.shear_stress - 1) <= small
    np.testing.assert_allclose(full.u, lin.u, atol=small)


def test_paper_figure_parameters_are_swapped():
    """Sect. 4.3 prints eps = 0.15 and alpha = 0.007 for the profiles of its velocity figure and
    says Lambda <= 2 is nearly linear, Lambda = 5 and 10 "more curved", localization only for
    larger gaps.  With the printed pair Lambda_critical = 0.465 (reference) < 1: every profile of
    the figure would be localized in a layer thinner than one grain.  The definitions applied to
    the printed SI data give alpha ~ 0.158, eps ~ 0.00736 (test_units.py); with alpha = 0.15,
    eps = 0.007, Lambda_critical = 9.96 (reference) and the description holds (Lambda = 10 is
    localized by only 0.4 % of the gap).  Reference values: tests/reference.py."""
    assert ref.lambda_critical(0.007, 0.15) == pytest.approx(0.46492, abs=1e-5)
    assert lambda_critical(0.007, 0.15) == pytest.approx(0.46492, abs=1e-5)
    lc = ref.lambda_critical(0.15, 0.007)  # = 9.96256...
    assert lc == pytest.approx(9.9626, abs=1e-4)
    assert lambda_critical(0.15, 0.007) == pytest.approx(lc, rel=1e-9)
    devs = [np.max(np.abs(plane_shear(Lam, 0.15, 0.007).u - np.linspace(0, 1, 401)))
            for Lam in (1.0, 2.0, 5.0)]
    assert all(b > a for a, b in zip(devs, devs[1:], strict=False))  # curvature grows
    assert devs[0] < 0.01  # Lambda = 1: nearly linear
    assert all(plane_shear(Lam, 0.15, 0.007).regime == "full" for Lam in (1.0, 2.0, 5.0))
    ten = plane_shear(10.0, 0.15, 0.007)
    assert ten.regime == "localized" and ten.y_c < 0.005


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("alpha", "eps"), [(1.0, 1.0), (0.15, 0.007), (3.0, 3.0), (1e-3, 1.0)])
@pytest.mark.parametrize("gap", [1e-4, 1e-5, 1e-7, 1e-9, 1e-12, 1e-14])
def test_just_below_lambda_critical(law, alpha, eps, gap):
    """Full-gap flows a relative distance ``gap`` below the critical height: a thin band of the
    domain that random sampling rarely hits, checked explicitly."""
    rheology = _rheology(law)
    Lam = ref.lambda_critical(alpha, eps, ref.rheo_of(rheology)) * (1 - gap)
    res = plane_shear(Lam, alpha, eps, rheology)
    _check_side(res, rheology)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("Lam", "alpha", "eps"),
                         [(1.0, 0.01, 0.01), (5.0, 0.15, 0.007), (0.3, 1.0, 1.0),
                          (20.0, 0.01, 0.01), (3.0, 0.5, 0.2)])
@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")  # trial Newton steps
def test_solve_bvp_of_the_momentum_balance(law, Lam, alpha, eps):
    """Structurally different check (scipy collocation, not quadrature): d tau*/dy* = 0 (Eq. 8
    with K = 0), du*/dy* = Lambda sqrt(P*) I(tau*/P*)/alpha where tau*/P* > mu_s (0 in a static
    bed), u*(0) = 0, u*(1) = 1; the uniform stress tau* = k1 is an unknown of the collocation.
    Loose tolerance (the right-hand side has a kink at a yield point)."""
    rh = _rheology(law)
    ms, m2, I0 = rh.mu_s, rh.mu_2, rh.I0

    def rhs(y, z):
        P = 1 + eps * Lam * (1 - y)
        mu = z[1] / P
        ex = np.maximum(mu - ms, 0.0)
        I = I0 * ex / (m2 - ms) if law == "linear" else I0 * ex / np.maximum(m2 - mu, 1e-300)
        return np.vstack([Lam * np.sqrt(P) * I / alpha, np.zeros_like(y)])

    def bc(za, zb):
        return np.array([za[0], zb[0] - 1.0])

    y = np.linspace(0, 1, 2001)
    k_guess = ms * (1 + eps * Lam) + 0.1 * (m2 - ms)  # any flowing stress, not the solution
    guess = np.vstack([y, np.full_like(y, min(k_guess, 0.5 * (ms + m2) if law == "full" else 9))])
    sol = solve_bvp(rhs, bc, y, guess, tol=1e-7, max_nodes=1_000_000)
    assert sol.success, sol.message
    res = plane_shear(Lam, alpha, eps, rh)
    assert sol.sol(0.5)[1] == pytest.approx(res.shear_stress, rel=1e-5)
    np.testing.assert_allclose(sol.sol(res.y)[0], res.u, atol=1e-5)


# ---------------------------------------------------------------------------------------------
# the reference itself
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("Lam", "alpha", "eps"),
                         [(1e5, 1e-6, 10.0), (0.1, 10.0, 10.0), (3.0, 1.0, 1.0), (0.1, 1e-6, 1e-6)])
def test_reference_self_consistency(law, Lam, alpha, eps, monkeypatch):
    """The reference does not depend on its numerical knobs: 45 digits and tanh-sinh quadrature
    reproduce k1 and y_c to 1e-24; Lambda (1 - y_c) of a localized solution equals the
    Lambda_critical found by root finding on Lambda."""
    rh = ref.rheo_of(_rheology(law))
    base = ref.solve_plane_shear(Lam, alpha, eps, rh)
    lc = ref.lambda_critical_mp(alpha, eps, rh)
    monkeypatch.setattr(ref, "DPS", 45)
    monkeypatch.setattr(ref, "QUAD_METHOD", "tanh-sinh")
    fine = ref.solve_plane_shear.__wrapped__(Lam, alpha, eps, rh)
    with mp.workdps(45):
        assert abs(fine.k1 - base.k1) <= 1e-24 * fine.k1
        assert abs(fine.delta - base.delta) <= 1e-20 * abs(fine.delta)
        assert abs(fine.y_c - base.y_c) <= 1e-24
        lc_fine = ref.lambda_critical_mp.__wrapped__(alpha, eps, rh)
        assert abs(lc_fine - lc) <= 1e-24 * lc
        if base.regime == "localized":
            assert abs(base.Lambda_critical - lc) <= 1e-24 * lc


# ---------------------------------------------------------------------------------------------
# Extremes the app's widgets accept (issue 7): limits with closed forms written here
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("eps", [1e-300, 1e-100, 1e-30, 1e-25])
@pytest.mark.parametrize(("Lam", "alpha"), [(20.0, 0.158), (1e-3, 1e-3), (1e6, 1e3),
                                             (1e-30, 1e-30), (1e-200, 1e-300)])
def test_vanishing_weight_is_uniform_shear(law, eps, Lam, alpha):
    """epsilon*Lambda <= 1e-19: P* = 1 + eps Lambda (1 - y*) is 1 to within 1e-19, so the exact
    solution is uniform shear, I = alpha/Lambda, u* = y*, k1 = mu(alpha/Lambda) (Eq. 3/4 typed
    in here), up to a relative O(eps Lambda / (kappa rho)) with rho = (mu - mu_s)/(mu_2 - mu_s)
    (the change of mu across the gap over the excess friction that sets I).  The mpmath
    reference itself loses accuracy below eps ~ 1e-20 (its unknown is mu_2 - k1 over a yield
    depth ~ 1/eps), so this limit is the check there; above, domain() covers it."""
    rh = _rheology(law)
    res = plane_shear(Lam, alpha, eps, rh, n=41)
    I_uniform = alpha / Lam
    kappa = (rh.mu_2 - rh.mu_s) / rh.mu_s
    q = I_uniform / rh.I0
    rho = q / (1 + q) if law == "full" else q
    tol = 1e-12 + 10 * eps * Lam / (kappa * rho)
    assert res.regime == "full" and res.y_c == 0.0
    assert res.shear_stress == pytest.approx(float(_mu_of_I(I_uniform, rh)), rel=tol)
    np.testing.assert_allclose(res.u, res.y, rtol=0, atol=tol)
    np.testing.assert_allclose(res.I, I_uniform, rtol=tol)
    np.testing.assert_allclose(res.gamma_dot, 1.0, rtol=tol)
    # Lambda_critical -> sqrt(2 kappa/I0) sqrt(alpha/eps) (small alpha*eps asymptote)
    if alpha * eps < 1e-40:
        expected = math.sqrt(2 * kappa / rh.I0) * math.sqrt(alpha) / math.sqrt(eps)
        assert res.Lambda_critical == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize(("alpha", "eps"), [(1e-200, 1e-200), (1e-300, 1e-300), (1e-30, 1e-30),
                                            (1e3, 1e-300)])
def test_vanishing_product_alpha_epsilon(law, alpha, eps):
    """alpha*epsilon -> 0 (it even underflows for 1e-200 * 1e-200): the top friction tends to
    mu_s, H(rho) -> rho^2/2, so Lambda_critical = sqrt(2 kappa/I0) sqrt(alpha/eps) (the
    asymptote of Sect. 4.4, relative correction O(sqrt(alpha eps))) and in the layer
    u* = s^2 with s the height above y_c in units of the layer thickness."""
    rh = _rheology(law)
    kappa = (rh.mu_2 - rh.mu_s) / rh.mu_s
    lc = math.sqrt(2 * kappa / rh.I0) * math.sqrt(alpha) / math.sqrt(eps)
    tol = 1e-12 + 10 * math.sqrt(alpha * eps)
    assert lambda_critical(alpha, eps, rh) == pytest.approx(lc, rel=tol)
    assert lambda_critical(np.array([alpha]), eps, rh)[0] == pytest.approx(lc, rel=tol)
    Lam = 10 * lc
    if Lam <= 1e12:
        res = plane_shear(Lam, alpha, eps, rh, n=41)
        assert res.regime == "localized" and res.flowing_thickness == pytest.approx(lc, rel=tol)
        layer = res.y >= res.y_c
        s = 1.0 - res.depth[layer] / lc
        np.testing.assert_allclose(res.u[layer], s**2, rtol=0, atol=tol)


@pytest.mark.parametrize(("Lam", "alpha", "eps", "names"), [
    (1e-300, 0.158, 0.00736, "alpha, Lambda, epsilon, I0"),  # issue 7: Lambda = 1e-300
    (20.0, 0.158, 1e3, "alpha, epsilon, I0"),
    (1e6, 1e-30, 1e3, "Lambda, alpha, epsilon"),  # a layer 7e-17 grains thick in 1e6
])
def test_extremes_refused_with_the_combination(Lam, alpha, eps, names):
    with pytest.raises(ParameterError) as info:
        plane_shear(Lam, alpha, eps)
    err = info.value
    assert err.name == names
    for name in names.split(", "):
        assert name in str(err)


def test_tiny_I0_and_large_epsilon_name_the_combination():
    """Issue 7: epsilon = 1000 with I0 = 1e-20 blamed alpha alone; the message now names
    alpha, epsilon and I0 and the number alpha*epsilon/I0 that is out of range."""
    rh = Rheology(GLASS_BEADS.mu_s, GLASS_BEADS.mu_2, 1e-20)
    with pytest.raises(ParameterError) as info:
        plane_shear(20.0, 0.158, 1000.0, rh)
    assert info.value.name == "alpha, epsilon, I0"
    assert info.value.value == (0.158, 1000.0, 1e-20)
    assert "alpha*epsilon/I0 = 1.58e+22" in str(info.value)


@pytest.mark.parametrize(("mu_s", "mu_2"), [(1e-300, 0.6), (0.5, 0.5 * (1 + 1e-6)), (1e-3, 5.0)])
def test_friction_window_outside_the_verified_range(mu_s, mu_2):
    with pytest.raises(ParameterError) as info:
        plane_shear(20.0, 0.158, 0.00736, Rheology(mu_s, mu_2, 0.279))
    assert info.value.name == "mu_s, mu_2" and "mu_2/mu_s" in str(info.value)
