"""Every invalid input raises a ValueError subclass (ParameterError / NoSteadyStateError) whose
``name`` is the parameter as spelled in the signature and whose message names the parameter,
its value and the valid range.  Valid but extreme input never yields NaN (property tests in the
other modules check that every returned array is finite)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import muI_core as m
from muI_core import GLASS_BEADS, MuIError, NoSteadyStateError, ParameterError, Rheology

GB = GLASS_BEADS
NAN, INF = math.nan, math.inf
NON_FINITE = [NAN, INF, -INF]


def _case(fn, name, value, *args, **kwargs):
    return pytest.param(fn, args, kwargs, name, value, id=f"{fn.__name__}-{name}={value!r}")


def _rh(**kw):
    base = {"mu_s": 0.4, "mu_2": 0.6, "I0": 0.3}
    base.update(kw)
    return Rheology(**base)


def _rh_angles(**kw):
    base = {"theta_s": 20.0, "theta_2": 30.0, "I0": 0.3}
    base.update(kw)
    return Rheology.from_angles(**base)


_rh.__name__ = "Rheology"
_rh_angles.__name__ = "Rheology.from_angles"


def _plane(**kw):
    base = {"Lambda": 10.0, "alpha": 0.1, "epsilon": 0.01}
    base.update(kw)
    return m.plane_shear(**base)


def _pois(**kw):
    base = {"Lambda": 20.0, "beta": 1.0}
    base.update(kw)
    return m.poiseuille(**base)


_plane.__name__ = "plane_shear"
_pois.__name__ = "poiseuille"

CASES = []
for v in [0.0, -0.1, *NON_FINITE]:
    CASES.append(_case(_rh, "mu_s", v, mu_s=v))
for v in [0.4, 0.3, *NON_FINITE[:2]]:  # mu_2 <= mu_s, non-finite
    CASES.append(_case(_rh, "mu_2", v, mu_2=v))
for v in [0.0, -1.0, *NON_FINITE]:
    CASES.append(_case(_rh, "I0", v, I0=v))
for v in [0.0, -0.1, 1.5, *NON_FINITE]:
    CASES.append(_case(_rh, "phi_max", v, phi_max=v))
for v in [-0.1, *NON_FINITE]:
    CASES.append(_case(_rh, "zeta", v, zeta=v))
CASES.append(_case(_rh, "law", "quadratic", law="quadratic"))
for v in [0.0, 90.0, -5.0, NAN]:
    CASES.append(_case(_rh_angles, "theta_s", v, theta_s=v))
CASES.append(_case(_rh_angles, "mu_2", None, theta_2=10.0))  # theta_2 < theta_s -> mu_2 <= mu_s

for v in [-1e-3, *NON_FINITE]:
    CASES.append(_case(m.mu_of_I, "I", v, v))
    CASES.append(_case(m.packing_fraction, "I", v, v))
CASES.append(_case(m.mu_of_I, "I", NAN, np.array([0.1, NAN])))
for v in [0.1, GB.mu_2, 1.0, NAN]:  # below mu_s, at/above mu_2 (full law), non-finite
    CASES.append(_case(m.I_of_mu, "mu", v, v))
CASES.append(_case(m.friction_coefficient, "angle_deg", 90.0, 90.0))
CASES.append(_case(m.friction_angle, "mu", -1.0, -1.0))

for v in [0.0, -1.0, *NON_FINITE]:
    CASES.append(_case(_plane, "Lambda", v, Lambda=v))
    CASES.append(_case(_plane, "alpha", v, alpha=v))
for v in [-1e-3, *NON_FINITE]:
    CASES.append(_case(_plane, "epsilon", v, epsilon=v))
for v in [1, 0, -5, 2.5, "10"]:
    CASES.append(_case(_plane, "n", v, n=v))
    CASES.append(_case(_pois, "n", v, n=v))
for v in [0.0, -1.0, *NON_FINITE]:
    CASES.append(_case(_pois, "Lambda", v, Lambda=v))
for v in [-1.0, *NON_FINITE]:
    CASES.append(_case(_pois, "beta", v, beta=v))

for v in [0.0, -1.0, NAN, INF]:
    CASES.append(_case(m.lambda_critical, "alpha", v, v, 0.01))
for v in [-1.0, NAN, INF]:
    CASES.append(_case(m.lambda_critical, "epsilon", v, 0.01, v))
CASES.append(_case(m.lambda_critical, "alpha", NAN, np.array([0.01, NAN]), 0.01))
CASES.append(_case(m.lambda_critical, "epsilon", -1.0, 0.01, np.array([0.01, -1.0])))
for v in [0.0, NAN]:
    CASES.append(_case(m.lambda_critical_approx, "alpha", v, v, 0.01))
CASES.append(_case(m.lambda_critical_approx, "method", "bogus", 0.01, 0.01, method="bogus"))

_SI = {"U0": 0.1, "P0": 1000.0, "H": 0.01, "d": 5e-4, "rho_s": 2500.0}
for key in _SI:
    for v in [0.0, -1.0, NAN, INF]:
        CASES.append(_case(m.shear_numbers, key, v, **{**_SI, key: v}))
for v in [0.0, 1.5, NAN]:
    CASES.append(_case(m.shear_numbers, "phi", v, **_SI, phi=v))
for v in [-9.81, NAN]:
    CASES.append(_case(m.shear_numbers, "g", v, **_SI, g=v))
_CH = {"K": -100.0, "P0": 100.0, "H": 0.1, "d": 5e-4, "rho_s": 2500.0}
for key in _CH:
    for v in ([0.0, 100.0, NAN] if key == "K" else [0.0, -1.0, NAN]):
        CASES.append(_case(m.channel_numbers, key, v, **{**_CH, key: v}))
for v in [0.0, 5.0, NAN]:
    CASES.append(_case(m.channel_velocity_scale, "K", v, v, 0.1, 2500.0))
for v in [0.0, -0.1, NAN]:
    CASES.append(_case(m.channel_velocity_scale, "H", v, -100.0, v, 2500.0))
    CASES.append(_case(m.channel_velocity_scale, "rho_s", v, -100.0, 0.1, v))

_PS = m.plane_shear(10.0, 0.1, 0.01)
_PO = m.poiseuille(20.0, 1.0)
for key in ("U0", "H", "P0"):
    for v in [0.0, -1.0, NAN]:
        CASES.append(_case(m.plane_shear_si, key, v, _PS, **{"U0": 0.1, "H": 0.01, "P0": 1e3,
                                                             key: v}))
for key in ("K", "H", "P0", "rho_s"):
    for v in ([0.0, 1.0, NAN] if key == "K" else [0.0, -1.0, NAN]):
        base = {"K": -100.0, "H": 0.1, "P0": 100.0, "rho_s": 2500.0, key: v}
        CASES.append(_case(m.poiseuille_si, key, v, _PO, **base))


@pytest.mark.parametrize(("fn", "args", "kwargs", "name", "value"), CASES)
def test_bad_input_raises_parameter_error(fn, args, kwargs, name, value):
    with pytest.raises(ParameterError) as info:
        fn(*args, **kwargs)
    err = info.value
    assert isinstance(err, MuIError) and isinstance(err, ValueError)
    assert err.name == name
    msg = str(err)
    assert name in msg
    if value is not None:
        if isinstance(value, float) and math.isnan(value):
            assert isinstance(err.value, float | np.floating) and math.isnan(err.value)
            assert "nan" in msg
        else:
            assert err.value == value or str(value) in msg
            assert repr(value) in msg or str(value) in msg
    assert err.valid and err.valid in msg  # the valid range is spelled out


@pytest.mark.parametrize("beta", [math.sqrt(2 * GB.mu_2), 1.2, 5.0])
def test_no_steady_state_error(beta):
    with pytest.raises(NoSteadyStateError) as info:
        m.poiseuille(20.0, beta)
    err = info.value
    assert isinstance(err, MuIError) and isinstance(err, ValueError)
    assert err.name == "beta" and err.value == beta
    assert err.valid in str(err) and err.reason in str(err)
    assert repr(beta) in str(err)


def test_linear_law_has_no_upper_beta_bound():
    res = m.poiseuille(20.0, 50.0, GB.with_law("linear"))
    assert np.all(np.isfinite(res.u)) and res.u_max > 0
