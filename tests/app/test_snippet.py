"""Copy as Python: the script reproduces the state exactly and prints what solve() gives."""

from __future__ import annotations

import contextlib
import io
import re
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.snippet import python_snippet
from app.state import ExplorerState

LINE = re.compile(r"^([\w /-]+?) = ([-+.\deE]+)", re.M)


def _run(code: str) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "<snippet>", "exec"), {})  # noqa: S102 - code we generated
    return out.getvalue()


def _state(query) -> ExplorerState:
    state = ExplorerState()
    assert state.apply_query(query) == []
    return state


def _expected(state: ExplorerState) -> dict[str, str]:
    """What the page's Solution holds, printed as the snippet prints (10 digits).

    The scalars every configuration reports are named here by hand (not taken from the
    snippet module), so a snippet that dropped one, or printed another result's, fails.
    """
    if state.model == "nonlocal":
        r = state.solve().nonlocal_result
        names = {"plane_shear": ("shear_stress", "y_c", "creep_length"),
                 "poiseuille": ("u_max", "y_c", "flow_threshold"),
                 "inclined_plane": ("u_surface", "u_mean", "froude", "flux", "h_stop")}
    else:
        r = state.solve().result
        names = {"plane_shear": ("Lambda_critical", "y_c", "shear_stress", "flowing_thickness"),
                 "poiseuille": ("u_max", "plug_half_width", "y_c"),
                 "inclined_plane": ("I_theta", "u_surface", "u_mean", "froude", "flux")}
    return {k: f"{getattr(r, k):.10g}" for k in names[state.configuration]}


CASES = [
    {},
    {"Lambda": "5"},
    {"configuration": "poiseuille", "beta": "1.05", "law": "linear"},
    {"configuration": "poiseuille", "beta": "0.8"},
    {"units": "si", "U0": "0.3", "P0": "2000"},
    {"configuration": "poiseuille", "units": "si", "K": "-50000"},
    {"configuration": "inclined_plane", "theta": "25", "Lambda": "12"},
    {"configuration": "inclined_plane", "theta": "20", "law": "linear"},
    {"configuration": "inclined_plane", "units": "si", "h": "0.004"},
    {"mu_s": "0.45", "mu_2": "0.9", "I0": "0.5", "zeta": "0.4", "phi_max": "0.62",
     "Lambda": "0.7", "alpha": "0.9", "epsilon": "0.3"},
    # the nonlocal model: its solver, A and form
    {"model": "nonlocal", "Lambda": "40", "A": "0.3"},
    {"model": "nonlocal", "form": "hk2013", "law": "linear"},
    {"configuration": "poiseuille", "model": "nonlocal", "beta": "0.93"},
    {"configuration": "inclined_plane", "model": "nonlocal", "theta": "27", "A": "1.2"},
    {"configuration": "inclined_plane", "model": "nonlocal", "units": "si", "h": "0.002"},
]


@pytest.mark.parametrize("query", CASES)
def test_snippet_prints_the_numbers_of_the_page(query):
    state = _state(query)
    out = _run(python_snippet(state))
    printed = dict(LINE.findall(out))
    for name, value in _expected(state).items():
        assert printed[name] == value, name
    assert f"regime: {state.solve().regime}" in out


def test_snippet_reproduces_the_profile_exactly():
    """Same inputs, same floats: the script's arrays equal the page's bit for bit."""
    for query in CASES:
        state = _state(query)
        namespace: dict = {}
        with contextlib.redirect_stdout(io.StringIO()):
            exec(python_snippet(state), namespace)  # noqa: S102
        sol = state.solve()
        page = sol.nonlocal_result if state.model == "nonlocal" else sol.result
        assert type(namespace["r"]) is type(page)
        assert (namespace["r"].u == page.u).all() and (namespace["r"].y == page.y).all()
        if state.model == "nonlocal":  # the local reference the page draws beside it
            assert (namespace["local"].u == sol.result.u).all()
        assert namespace["rheology"] == state.rheology.rheology()


def test_without_a_steady_state_the_snippet_prints_the_librarys_error():
    state = _state({"configuration": "poiseuille", "beta": "1.2"})
    out = _run(python_snippet(state))
    assert out.startswith("no result: no steady state for `beta` = 1.2")


def test_snippet_runs_in_a_fresh_interpreter():
    state = _state({"configuration": "poiseuille", "Lambda": "37.5", "beta": "0.99"})
    proc = subprocess.run([sys.executable, "-c", python_snippet(state)], capture_output=True,
                          text=True, timeout=60, check=True)
    assert dict(LINE.findall(proc.stdout))["u_max"] == _expected(state)["u_max"]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(log_lambda=st.floats(-0.3, 3), log_alpha=st.floats(-3, 0), log_epsilon=st.floats(-4, 0),
       beta=st.floats(0.6, 1.6), shear=st.booleans(), law=st.sampled_from(["full", "linear"]),
       model=st.sampled_from(["local", "nonlocal"]), log_A=st.floats(-2, 0.3),
       form=st.sampled_from(["kh2015", "hk2013"]))
def test_any_state_round_trips_through_the_snippet(log_lambda, log_alpha, log_epsilon, beta,
                                                   shear, law, model, log_A, form):
    state = ExplorerState()
    state.configuration = "plane_shear" if shear else "poiseuille"
    state.rheology.law = law
    state.param.update(model=model, form=form)
    state.numbers.param.update(Lambda=10 ** log_lambda, alpha=10 ** log_alpha,
                               epsilon=10 ** log_epsilon, beta=beta, A=10 ** log_A)
    out = _run(python_snippet(state))
    if state.solve().result is None:
        assert out.startswith("no result:")
        return
    printed = dict(LINE.findall(out))
    assert all(printed[k] == v for k, v in _expected(state).items())
