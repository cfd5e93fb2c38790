"""The local mu(I) rheology (Eqs. 3-5, labels eqn:muIcomplet, eqn:muIsimple, eqn:compa):
``mu_of_I``, ``I_of_mu``, ``packing_fraction`` and ``Rheology`` against the formulas typed in
from the paper, over random rheologies (hypothesis), plus the published glass-bead constants.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import reference as ref
from hypothesis import given
from hypothesis import strategies as st

from muI_core import (
    GLASS_BEADS,
    I_of_mu,
    Rheology,
    friction_angle,
    friction_coefficient,
    mu_of_I,
    packing_fraction,
)

LAWS = st.sampled_from(["full", "linear"])
INERTIAL = st.one_of(st.just(0.0), ref.log_uniform(1e-12, 1e6))


def _rheo(rh, law):
    return Rheology(*rh, law=law)


def test_glass_beads_constants():
    """Sect. 2 of the paper (after Jop et al. 2005): mu_s = tan 20.9 deg, mu_2 = tan 32.76 deg,
    I0 = 0.279; Phi_max = 0.6 and zeta = 0.2 (Eq. 5 "typically equal to 0.2")."""
    gb = GLASS_BEADS
    assert gb.mu_s == pytest.approx(math.tan(math.radians(20.9)), rel=1e-15)
    assert gb.mu_2 == pytest.approx(math.tan(math.radians(32.76)), rel=1e-15)
    assert (gb.I0, gb.phi_max, gb.zeta, gb.law) == (0.279, 0.6, 0.2, "full")
    assert gb.theta_s == pytest.approx(20.9, rel=1e-13)
    assert gb.theta_2 == pytest.approx(32.76, rel=1e-13)
    assert gb.kappa == pytest.approx((gb.mu_2 - gb.mu_s) / gb.mu_s, rel=1e-15)
    assert round(gb.kappa, 4) == 0.6851
    # Sect. 5: sqrt(2 mu_s) = 0.8739 and sqrt(2 mu_2) = 1.1344 as printed
    assert round(math.sqrt(2 * gb.mu_s), 4) == 0.8739
    assert round(math.sqrt(2 * gb.mu_2), 4) == 1.1344


def test_from_angles_and_with_law():
    r = Rheology.from_angles(20.9, 32.76, I0=0.279)
    assert r == GLASS_BEADS
    lin = r.with_law("linear")
    assert lin.law == "linear" and dataclasses.replace(lin, law="full") == GLASS_BEADS
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.mu_s = 0.5  # frozen dataclass
    assert friction_coefficient(45.0) == pytest.approx(1.0, rel=1e-15)
    assert friction_angle(1.0) == pytest.approx(45.0, rel=1e-15)


@ref.ci_settings(max_examples=200)
@given(rh=ref.random_rheologies(), I=INERTIAL)
def test_full_law_eq3(rh, I):
    r = _rheo(rh, "full")
    ms, m2, I0 = rh
    expected = ms + (m2 - ms) / (I0 / I + 1) if I > 0 else ms  # Eq. 3
    got = mu_of_I(I, r)
    assert isinstance(got, float)
    assert got == pytest.approx(expected, rel=1e-14)
    assert ms <= got < m2 or (I > 1e15 * I0 and got <= m2)  # bounded by mu_2
    if ms < got < m2:  # invertible: I = I0 (mu - mu_s)/(mu_2 - mu)
        back = I_of_mu(got, r)
        # conditioning of the inverse: dI/dmu * ulp(mu) / I
        cond = (I0 * (m2 - ms) / (m2 - got) ** 2) * 4 * np.spacing(got)
        assert abs(back - I) <= 1e-13 * I + cond


@ref.ci_settings(max_examples=200)
@given(rh=ref.random_rheologies(), I=INERTIAL)
def test_linear_law_eq4(rh, I):
    r = _rheo(rh, "linear")
    ms, m2, I0 = rh
    got = mu_of_I(I, r)
    assert got == pytest.approx(ms + (m2 - ms) * I / I0, rel=1e-14)  # Eq. 4, unbounded
    if got > ms:
        assert I_of_mu(got, r) == pytest.approx(I, rel=1e-12, abs=4 * np.spacing(got) * I0 / (m2
                                                                                           - ms))


@ref.ci_settings(max_examples=100)
@given(rh=ref.random_rheologies(), law=LAWS, I=INERTIAL,
       phi_max=st.floats(0.3, 1.0), zeta=st.floats(0.0, 1.0))
def test_packing_fraction_eq5(rh, law, I, phi_max, zeta):
    r = Rheology(*rh, phi_max=phi_max, zeta=zeta, law=law)
    assert packing_fraction(I, r) == pytest.approx(phi_max - zeta * I, rel=1e-14, abs=1e-15)


def test_limits_and_small_I():
    gb = GLASS_BEADS
    assert mu_of_I(0.0) == gb.mu_s  # yield threshold (I -> 0)
    assert mu_of_I(1e12) == pytest.approx(gb.mu_2, rel=1e-12)  # I -> infinity
    assert mu_of_I(gb.I0) == pytest.approx((gb.mu_s + gb.mu_2) / 2, rel=1e-15)
    # I << I0: Eq. 3 -> Eq. 4, relative difference of the excess friction = I/I0 to first order
    lin = gb.with_law("linear")
    for I in (1e-3, 1e-5, 1e-7):
        ex_full, ex_lin = mu_of_I(I) - gb.mu_s, mu_of_I(I, lin) - gb.mu_s
        # (mu - mu_s) carries ~ulp(mu_s) absolute: that is all the accuracy the ratio can have
        tol = 8 * np.spacing(gb.mu_s) / ex_lin
        assert 1 - ex_full / ex_lin == pytest.approx(I / (gb.I0 + I), rel=1e-12, abs=tol)
    # linear law: no upper bound
    assert mu_of_I(10.0, lin) > gb.mu_2
    assert I_of_mu(2.0, lin) == pytest.approx(gb.I0 * (2.0 - gb.mu_s) / (gb.mu_2 - gb.mu_s))
    assert I_of_mu(gb.mu_s) == 0.0


def test_vectorised():
    I = np.array([[0.0, 1e-3], [0.279, 10.0]])
    mu = mu_of_I(I)
    assert isinstance(mu, np.ndarray) and mu.shape == (2, 2)
    np.testing.assert_allclose(mu, [[mu_of_I(float(v)) for v in row] for row in I], rtol=1e-15)
    np.testing.assert_allclose(I_of_mu(mu[mu > GLASS_BEADS.mu_s]), I[I > 0], rtol=1e-12)
    phi = packing_fraction(I)
    assert phi.shape == (2, 2) and phi[0, 0] == 0.6
    assert isinstance(mu_of_I([0.1, 0.2]), np.ndarray)
