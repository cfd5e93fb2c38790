"""Critical height of the sheared layer (Sect. 4.3-4.4): ``lambda_critical`` against the
independent reference (root finding on Lambda of the full-gap velocity condition with
k1 = mu_s P*(0), tests/reference.py), its limits, its scaling collapse, and the approximate laws
``lambda_critical_approx`` (Eqs. 22-24) against the formulas printed in the paper.
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import reference as ref
from hypothesis import given
from hypothesis import strategies as st

from muI_core import GLASS_BEADS, Rheology, lambda_critical, lambda_critical_approx

LAWS = ("full", "linear")
POS = ref.log_uniform(1e-6, 10.0)
GB = GLASS_BEADS
KAPPA = (GB.mu_2 - GB.mu_s) / GB.mu_s  # (mu_2 - mu_s)/mu_s, 0.68505 for glass beads


def _rheology(law, rh=None):
    return GLASS_BEADS.with_law(law) if rh is None else Rheology(*rh, law=law)


# ---------------------------------------------------------------------------------------------
# exact values
# ---------------------------------------------------------------------------------------------
def test_value_at_alpha_eps_1e_2():
    """The paper computes A = 2.2 "at alpha = eps = 1e-2" (Eq. 22, eqn:Lambda_epsilon_alpha).
    Reference (tests/reference.py, 30 digits): Lambda_critical(0.01, 0.01) = 2.196289746102812336,
    i.e. A = Lambda_critical / sqrt(alpha/eps) = 2.1963, which rounds to the paper's 2.2."""
    with mp.workdps(30):
        exact = mp.mpf("2.196289746102812336094469")
        assert abs(ref.lambda_critical_mp(0.01, 0.01) - exact) < 1e-24
    got = lambda_critical(0.01, 0.01)
    assert isinstance(got, float)
    assert got == pytest.approx(float(exact), rel=1e-12)
    assert round(got, 1) == 2.2


@ref.ci_settings(max_examples=150)
@given(law=st.sampled_from(LAWS), alpha=POS, eps=POS)
def test_against_reference_glass_beads(law, alpha, eps):
    rheology = _rheology(law)
    expected = ref.lambda_critical(alpha, eps, ref.rheo_of(rheology))
    got = lambda_critical(alpha, eps, rheology)
    assert isinstance(got, float) and math.isfinite(got)
    assert got == pytest.approx(expected, rel=1e-9)


@ref.ci_settings(max_examples=100)
@given(law=st.sampled_from(LAWS), alpha=POS, eps=POS, rh=ref.random_rheologies())
def test_against_reference_random_rheology(law, alpha, eps, rh):
    rheology = _rheology(law, rh)
    expected = ref.lambda_critical(alpha, eps, ref.rheo_of(rheology))
    got = lambda_critical(alpha, eps, rheology)
    assert math.isfinite(got)
    assert got == pytest.approx(expected, rel=1e-9)


def test_epsilon_zero_is_infinite():
    """No gravity: the yield criterion holds at every depth, the flow never localizes."""
    assert lambda_critical(0.3, 0.0) == math.inf
    assert lambda_critical(0.3, 0.0, GB.with_law("linear")) == math.inf


# ---------------------------------------------------------------------------------------------
# vectorisation
# ---------------------------------------------------------------------------------------------
def test_broadcasting():
    alpha = np.array([1e-4, 1e-2, 1.0])[:, None]
    eps = np.array([0.0, 1e-3, 0.1, 5.0])[None, :]
    got = lambda_critical(alpha, eps)
    assert isinstance(got, np.ndarray) and got.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            scalar = lambda_critical(float(alpha[i, 0]), float(eps[0, j]))
            assert got[i, j] == pytest.approx(scalar, rel=1e-14)
    assert np.all(np.isinf(got[:, 0])) and np.all(np.isfinite(got[:, 1:]))
    listed = lambda_critical([0.01, 0.1], 0.01)
    assert isinstance(listed, np.ndarray) and listed.shape == (2,)
    assert listed[0] == pytest.approx(2.196289746102812, rel=1e-12)  # reference, see above
    zero_d = lambda_critical(np.float64(0.01), np.float64(0.01))
    assert isinstance(zero_d, float)


@pytest.mark.parametrize("I0", [1e-4, 1e-6, 3.0])
def test_two_dimensional_grid_with_entries_left_to_the_bracketed_pass(I0):
    """A 2-D (alpha, epsilon) grid like the app's map, with I0 far from glass beads' so that
    entries are left to the bracketed Newton pass (it indexed a 2-D array by flat position:
    IndexError at I0 = 1e-4 on a 256 x 256 grid). Sampled entries against the reference."""
    rheology = Rheology(mu_s=GB.mu_s, mu_2=GB.mu_2, I0=I0)
    alpha = np.logspace(-4, 3, 64)[:, None]
    eps = np.logspace(-4, 3, 48)[None, :]
    got = lambda_critical(alpha, eps, rheology)
    assert got.shape == (64, 48) and np.all(np.isfinite(got))
    # (at large alpha*epsilon with I0 <= 1e-4 the reference's bracket fails: not sampled)
    for i, j in [(0, 0), (10, 40), (33, 7), (20, 20)]:
        expected = ref.lambda_critical(float(alpha[i, 0]), float(eps[0, j]),
                                       ref.rheo_of(rheology))
        assert got[i, j] == pytest.approx(expected, rel=1e-9)


# ---------------------------------------------------------------------------------------------
# limits and scaling
# ---------------------------------------------------------------------------------------------
def test_small_alpha_eps_limit_is_the_asymptotic_law():
    """alpha*eps -> 0: Lambda_critical -> sqrt(2 (mu_2-mu_s)/(mu_s I0)) sqrt(alpha/eps) (the shear
    rate grows linearly from zero at the yield point; /tmp/physics.md), 2.21607 for glass beads,
    with a relative correction O(sqrt(alpha eps))."""
    coef = math.sqrt(2 * (GB.mu_2 - GB.mu_s) / (GB.mu_s * GB.I0))
    assert coef == pytest.approx(2.2161, abs=1e-4)
    errs = []
    for c in (1e-4, 1e-6, 1e-8, 1e-10, 1e-12):
        alpha = eps = math.sqrt(c)
        lc = lambda_critical(alpha, eps)
        approx = lambda_critical_approx(alpha, eps, method="asymptotic")
        assert approx == pytest.approx(coef * math.sqrt(alpha / eps), rel=1e-14)
        errs.append(abs(lc / approx - 1))
    # O(sqrt(alpha eps)): each factor 100 in alpha*eps divides the error by ~10
    for a, b in zip(errs, errs[1:], strict=False):
        assert 8 < a / b < 12
    assert errs[-1] < 1e-5


@ref.ci_settings(max_examples=100)
@given(alpha=POS, eps=POS)
def test_full_law_bounded_by_kappa_over_eps(alpha, eps):
    """Full law: the top friction mu_s (1 + eps Lambda_c) cannot exceed mu_2, so
    Lambda_critical < kappa/eps (strictly, up to rounding when mu_2 - k1 < 1e-16)."""
    lc = lambda_critical(alpha, eps)
    assert eps * lc <= KAPPA * (1 + 4 * np.spacing(1.0))
    # kappa - eps Lambda_c = (mu_2 - k1)/mu_s, positive by construction in the reference (its
    # unknown is mu_2 - k1 > 0); strict inequality required wherever it exceeds 1e-12
    with mp.workdps(ref.DPS):
        ms, m2 = mp.mpf(GB.mu_s), mp.mpf(GB.mu_2)
        exact_gap = (m2 - ms) / ms - eps * ref.lambda_critical_mp(alpha, eps)
    if exact_gap > 1e-12:
        assert eps * lc < KAPPA


def test_large_alpha_eps_limits():
    """alpha*eps -> infinity: G = eps Lambda_critical -> kappa (full law; mu_2 - k1 decays like
    exp(-alpha eps mu_2/(I0 (mu_2-mu_s)))), while the linear law has no bound."""
    assert 10.0 * lambda_critical(0.5, 10.0) == pytest.approx(KAPPA, rel=1e-15)  # alpha eps = 5
    assert KAPPA - 1e-2 * lambda_critical(1e-1, 1e-2) > 0.1  # alpha eps = 1e-3: far from it
    lin = GB.with_law("linear")
    G = [e * lambda_critical(a, e, lin) for a, e in ((0.1, 1.0), (1.0, 1.0), (10.0, 10.0))]
    assert G[0] < G[1] < G[2] and G[2] > 10 * KAPPA  # 37.8 at alpha eps = 100 (reference)
    assert G[2] == pytest.approx(10 * ref.lambda_critical(10.0, 10.0, ref.rheo_of(lin)), rel=1e-9)


@ref.ci_settings(max_examples=100)
@given(law=st.sampled_from(LAWS), c=ref.log_uniform(1e-6, 10.0), u1=st.floats(0, 1),
       u2=st.floats(0, 1))
def test_depends_on_alpha_eps_only_through_the_product(law, c, u1, u2):
    """Lambda_critical = G(alpha eps)/eps (scaling xi = eps * depth, /tmp/physics.md): two
    (alpha, eps) pairs with the same product give the same eps * Lambda_critical; hence the
    relative error of A sqrt(alpha/eps) depends on alpha eps only (the paper's straight
    isolines)."""
    rheology = _rheology(law)
    lo, hi = max(1e-6, c / 10), min(10.0, c / 1e-6)  # keeps alpha = c/eps in [1e-6, 10] too
    e1, e2 = lo * (hi / lo) ** u1, lo * (hi / lo) ** u2
    a1, a2 = c / e1, c / e2
    g1 = e1 * lambda_critical(a1, e1, rheology)
    g2 = e2 * lambda_critical(a2, e2, rheology)
    assert g1 == pytest.approx(g2, rel=1e-11)
    fit1 = lambda_critical_approx(a1, e1, rheology) / lambda_critical(a1, e1, rheology)
    fit2 = lambda_critical_approx(a2, e2, rheology) / lambda_critical(a2, e2, rheology)
    assert fit1 == pytest.approx(fit2, rel=1e-11)


def test_linear_law_needs_a_thicker_layer():
    """At a given stress ratio the full law shears faster (I0 (mu-mu_s)/(mu_2-mu) is larger than
    I0 (mu-mu_s)/(mu_2-mu_s)), so its critical layer is thinner (reference values: 2.19629 full,
    2.22014 linear at alpha = eps = 1e-2)."""
    lin = GB.with_law("linear")
    assert lambda_critical(0.01, 0.01, lin) == pytest.approx(2.2201431479300595, rel=1e-9)
    for a, e in ((1e-4, 1e-3), (0.01, 0.01), (1.0, 1.0)):
        assert lambda_critical(a, e) < lambda_critical(a, e, lin)


# ---------------------------------------------------------------------------------------------
# approximate laws (Eqs. 22-24) against the printed formulas
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("alpha", "eps"), [(0.01, 0.01), (1e-3, 0.3), (2.0, 1e-4), (10.0, 10.0)])
def test_approximate_laws_are_the_printed_formulas(alpha, eps):
    ms, m2, I0 = GB.mu_s, GB.mu_2, GB.I0
    r = math.sqrt(alpha / eps)
    # Eq. 22 (eqn:Lambda_epsilon_alpha): A sqrt(alpha/eps), A = 2.2 by default
    assert lambda_critical_approx(alpha, eps) == pytest.approx(2.2 * r, rel=1e-14)
    assert lambda_critical_approx(alpha, eps, method="fit", A=3.0) == pytest.approx(3 * r,
                                                                                 rel=1e-14)
    # Eq. 24 (eqn:Lambda_simplify): sqrt((mu_2-mu_s)/(mu_s I0)) sqrt(alpha/eps)
    simp = math.sqrt((m2 - ms) / (ms * I0)) * r
    assert lambda_critical_approx(alpha, eps, method="simplified") == pytest.approx(simp, rel=1e-14)
    # Eq. 23 (eqn:lambda_critique_2nd_ordre), with zeta' = alpha eps mu_s / (4 I0 (mu_2 - mu_s))
    z = alpha * eps * ms / (4 * I0 * (m2 - ms))
    second = math.sqrt(alpha / eps * (m2 - ms) / (ms * I0)) * (math.sqrt(1 + z) - math.sqrt(z))
    got = lambda_critical_approx(alpha, eps, method="second_order")
    assert got == pytest.approx(second, rel=1e-12)
    # ... which is the positive root of Eq. 21 (eqn:2ndordre)
    resid = got**2 + alpha / I0 * got - (m2 - ms) / (I0 * ms) * alpha / eps
    assert abs(resid) <= 1e-12 * (got**2 + alpha / I0 * got)
    # asymptotic law = sqrt(2) x Eq. 24
    asym = lambda_critical_approx(alpha, eps, method="asymptotic")
    assert asym == pytest.approx(math.sqrt(2) * simp, rel=1e-14)


def test_paper_coefficients():
    """Eq. 24 prints 1.57 for glass beads; the exact small-alpha*eps coefficient is sqrt(2) times
    it, 2.216, close to the paper's fitted A = 2.2 (Eq. 22)."""
    c24 = math.sqrt((GB.mu_2 - GB.mu_s) / (GB.mu_s * GB.I0))
    assert round(c24, 2) == 1.57
    assert round(math.sqrt(2) * c24, 3) == 2.216


def test_approx_vectorised():
    got = lambda_critical_approx(np.array([0.01, 0.04]), 0.01, method="simplified")
    assert isinstance(got, np.ndarray) and got.shape == (2,)
    assert got[1] == pytest.approx(2 * got[0], rel=1e-14)
    assert isinstance(lambda_critical_approx(0.01, 0.01), float)
