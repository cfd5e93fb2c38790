"""SI helpers: dimensionless numbers from SI data (definitions of Sects. 4.1 and 5.1), the
velocity scale of the Poiseuille problem, and the conversion of results back to SI, checked
against the dimensional mu(I) law (Eq. 2: |tau|/P = mu(I), I = |gamma_dot| d / sqrt(P/rho_s))
and the hydrostatic pressure P = P0 + rho g (H - y) (Sect. 3), both evaluated here in SI.

The worked examples of the paper are reproduced from the definitions; where the printed numbers
differ, the printed value is quoted in a comment and the definition wins.
"""

from __future__ import annotations

import inspect
import math
import re

import numpy as np
import pytest

from muI_core import (
    GLASS_BEADS,
    channel_numbers,
    channel_velocity_scale,
    plane_shear,
    plane_shear_si,
    poiseuille,
    poiseuille_si,
    shear_numbers,
    units,
)

GB = GLASS_BEADS


def _mu_of_I(I, rh):
    if rh.law == "linear":
        return rh.mu_s + (rh.mu_2 - rh.mu_s) * I / rh.I0
    return rh.mu_s + (rh.mu_2 - rh.mu_s) * I / (rh.I0 + I)


def test_shear_numbers_definitions():
    """Lambda = H/d, alpha = U0/sqrt(P0/rho_s), eps = Phi rho_s g d / P0 (Sect. 4.1, with the
    bulk density rho = Phi rho_s)."""
    n = shear_numbers(U0=0.3, P0=2000.0, H=0.02, d=1e-3, rho_s=2600.0, phi=0.55, g=9.81)
    assert n.Lambda == pytest.approx(20.0, rel=1e-15)
    assert n.alpha == pytest.approx(0.3 / math.sqrt(2000.0 / 2600.0), rel=1e-15)
    assert n.epsilon == pytest.approx(0.55 * 2600.0 * 9.81 * 1e-3 / 2000.0, rel=1e-15)
    Lam, alpha, eps = n  # a NamedTuple
    assert (Lam, alpha, eps) == (n.Lambda, n.alpha, n.epsilon)


def test_paper_plane_shear_example():
    """Sect. 4.3: rho = 1500 kg/m^3 (bulk), g = 9.81, d = 0.5 mm, P0 = 1000 Pa, U0 = 0.1 m/s.
    The definitions give eps = rho g d/P0 = 0.0073575 and alpha = 0.158 (rho_s = rho/0.6 = 2500)
    [or 0.122 if rho_s were 1500]; the paper PRINTS eps = 0.15 and alpha = 0.007 -- values that
    look swapped/mislabelled (see test_plane_shear.py::test_paper_figure_parameters_are_swapped).
    """
    n = shear_numbers(U0=0.1, P0=1000.0, H=0.01, d=0.5e-3, rho_s=2500.0, phi=0.6, g=9.81)
    assert n.epsilon == pytest.approx(0.0073575, rel=1e-12)
    assert n.alpha == pytest.approx(0.1 / math.sqrt(0.4), rel=1e-14)  # 0.158114
    assert round(n.alpha, 3) == 0.158
    assert n.Lambda == pytest.approx(20.0, rel=1e-15)


def test_paper_poiseuille_example():
    """Sect. 5.3: H = 0.1 m, d = 0.5 mm, P0 = 100 Pa, K = -100 Pa/m.  Definitions:
    Lambda = H/d = 200 (the paper PRINTS 20), beta = sqrt(-K H/P0) = 0.316 (printed 0.31, fine).
    beta < sqrt(2 mu_s) = 0.874: that example does not flow at all."""
    n = channel_numbers(K=-100.0, P0=100.0, H=0.1, d=0.5e-3, rho_s=2500.0)
    assert n.Lambda == pytest.approx(200.0, rel=1e-15)
    assert n.beta == pytest.approx(math.sqrt(0.1), rel=1e-15)
    res = poiseuille(n.Lambda, n.beta)
    assert res.regime == "static" and res.u_max == 0.0
    assert channel_velocity_scale(-100.0, 0.1, 2500.0) == pytest.approx(math.sqrt(100 * 0.1 / 2500),
                                                                         rel=1e-15)


@pytest.mark.parametrize("law", ["full", "linear"])
@pytest.mark.parametrize("H", [0.005, 0.05, 1.0])
def test_plane_shear_si_obeys_the_dimensional_law(law, H):
    rh = GB.with_law(law)
    U0, P0, d, rho_s, phi, g = 0.2, 500.0, 1e-3, 2500.0, 0.6, 9.81
    Lam, alpha, eps = shear_numbers(U0, P0, H, d, rho_s, phi=phi, g=g)
    res = plane_shear(Lam, alpha, eps, rh)
    si = plane_shear_si(res, U0=U0, H=H, P0=P0)
    y, u, gd, P = si["y"], si["u"], si["gamma_dot"], si["pressure"]
    np.testing.assert_allclose(y, res.y * H, rtol=1e-15)
    np.testing.assert_allclose(u, res.u * U0, rtol=1e-15)
    np.testing.assert_allclose(gd, res.gamma_dot * U0 / H, rtol=1e-15)
    assert u[-1] == pytest.approx(U0, rel=1e-12)  # no slip at the moving plate
    np.testing.assert_allclose(P, P0 + phi * rho_s * g * (H - y), rtol=1e-13)  # hydrostatic
    tau = si["shear_stress"]
    assert tau == pytest.approx(res.shear_stress * P0, rel=1e-15)
    I = gd * d / np.sqrt(P / rho_s)  # Eq. 2 in SI
    flowing = gd > 0
    np.testing.assert_allclose(tau / P[flowing], _mu_of_I(I[flowing], rh), rtol=1e-11)
    np.testing.assert_allclose(I, res.I, rtol=1e-12, atol=1e-300)
    assert si["y_c"] == pytest.approx(res.y_c * H, rel=1e-15)
    assert si["flowing_thickness"] == pytest.approx(res.flowing_thickness * d, rel=1e-12)
    assert si["flowing_thickness"] == pytest.approx(H - si["y_c"], rel=1e-9)


@pytest.mark.parametrize(("law", "beta"), [("full", 0.95), ("full", 1.13), ("linear", 2.0)])
def test_poiseuille_si_obeys_the_dimensional_law(law, beta):
    rh = GB.with_law(law)
    P0, H, d, rho_s = 200.0, 0.02, 1e-3, 2500.0
    K = -(beta**2) * P0 / H  # beta = sqrt(-K H / P0)
    Lam, b = channel_numbers(K, P0, H, d, rho_s)
    assert b == pytest.approx(beta, rel=1e-15)
    res = poiseuille(Lam, b, rh)
    si = poiseuille_si(res, K=K, H=H, P0=P0, rho_s=rho_s)
    V = math.sqrt(-K * H / rho_s)
    assert channel_velocity_scale(K, H, rho_s) == pytest.approx(V, rel=1e-15)
    y, u, gd, tau = si["y"], si["u"], si["gamma_dot"], si["tau"]
    np.testing.assert_allclose(y, res.y * H, rtol=1e-15)
    np.testing.assert_allclose(u, res.u * V, rtol=1e-15)
    np.testing.assert_allclose(gd, res.gamma_dot * V / H, rtol=1e-15)
    # momentum balance d tau/dy = K with tau(H/2) = 0 (Eq. 8), in Pa
    np.testing.assert_allclose(tau, K * (y - H / 2), rtol=1e-12, atol=1e-12 * abs(K) * H)
    I = np.abs(gd) * d / math.sqrt(P0 / rho_s)  # Eq. 2 in SI, P = P0 (no gravity)
    sheared = I > 0
    np.testing.assert_allclose(np.abs(tau[sheared]) / P0, _mu_of_I(I[sheared], rh), rtol=1e-11)
    assert si["u_max"] == pytest.approx(res.u_max * V, rel=1e-15)
    assert si["u_max"] == pytest.approx(u.max(), rel=1e-12)
    assert si["y_c"] == pytest.approx(res.y_c * H, rel=1e-15)
    assert si["plug_width"] == pytest.approx(2 * res.plug_half_width * H, rel=1e-15)
    assert si["plug_width"] == pytest.approx(H - 2 * si["y_c"], rel=1e-12)


@pytest.mark.parametrize("name", units.__all__)
def test_every_converter_documents_each_argument_once_with_a_unit(name):
    """The shared parameter fragments (``_PARAMETER_DOCS``) are filled in: the Parameters section
    names each argument of the signature once, each non-result one with a bracketed unit."""
    function = getattr(units, name)
    if not inspect.isfunction(function):
        return
    doc = inspect.getdoc(function)
    section = doc.split("Parameters\n----------\n", 1)[1].split("\n\n", 1)[0]
    assert not re.search(r"^\s*\{\w+\}\s*$", section, flags=re.MULTILINE)
    entries = re.findall(r"^(\w+) : .*\n((?:    .*\n?)*)", section, flags=re.MULTILINE)
    assert [arg for arg, _ in entries] == list(inspect.signature(function).parameters)
    for arg, text in entries:
        assert arg == "result" or re.search(r"\[[^\]]+\]", text), (name, arg)
