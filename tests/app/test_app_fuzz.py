"""Fuzz the served page with random and adversarial URLs and typed inputs (issue 7).

Hypothesis draws query strings (known and crafted keys, values that are numbers,
near-numbers, markup, template syntax, unicode, huge strings) and typed values. After
every step the page must have opened no dialog, hold no element an input could have
injected, and show one state: the number boxes, the address bar, the status line
and the plotted data agree (:func:`check_agreement`). The server's log is checked
for tracebacks and errors after each test (and again by the session fixture).
"""

from __future__ import annotations

import math
import re
import time
from urllib.parse import parse_qs, urlencode, urlparse

import pytest
from browser_helpers import STATUS, injected, set_input, text_of
from conftest import LOG_PROBLEMS
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.browser

#: Number boxes of the default page (plane shear) and the URL key each one mirrors.
BOXES = {".lambda-input": "Lambda", ".alpha-input": "alpha", ".epsilon-input": "epsilon",
         ".mu_s-input": "mu_s", ".mu_2-input": "mu_2", ".I0-input": "I0",
         ".phi_max-input": "phi_max", ".zeta-input": "zeta"}
KNOWN_KEYS = [*BOXES.values(), "beta", "theta", "configuration", "units", "law", "U0", "P0",
              "H", "d", "rho_s", "phi", "g", "K", "h", "model", "A", "form"]
CRAFTED = ["<img src=x onerror=alert(1)>", "<b id=pwn>x</b>", "`<b id=pwn>`", "`",
           "](javascript:alert(1))", "[x](javascript:alert(2))", "{{7*7}}", "${7*7}",
           "$$\\alert$$", "<script>alert(3)</script>", "\u202e\u0000", "💥ü", "&lt;b&gt;",
           "true", "false", "NaN", "nan", "inf", "-Infinity", "1e999", "-0", "", " ", "[1,2]",
           '{"a":1}', "null", "0x1p3", "1_000", "plane_shear", "poiseuille", "inclined_plane",
           "si", "linear"]
values = st.one_of(
    st.sampled_from(CRAFTED),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(1e-6, 1e3).map(lambda x: f"{x:.4g}"),
    st.integers(-10**6, 10**6).map(str),
    st.text(max_size=30),
)
keys = st.one_of(st.sampled_from(KNOWN_KEYS), st.sampled_from(CRAFTED[:12]), st.text(max_size=20),
                 st.just("k" * 10_000))
queries = st.lists(st.tuples(keys, values), max_size=6).map(urlencode)
typed = st.one_of(st.floats(allow_nan=False, allow_infinity=False).map(repr),
                  st.floats(1e-4, 1e3).map(lambda x: f"{x:.3g}"),
                  st.sampled_from(["0", "-1", "1e-300", "1e300", "5", "10", "1.5", "101", "89.99",
                                   "abc", "<b id=pwn>", "1e999"]))

#: What the page shows, read in the browser: the configuration button, the status line,
#: the map point and whether the velocity profile has a static bed (u = 0 at the bottom).
PAGE_JS = """() => {
  const doc = Bokeh.documents[0];
  const src = doc.get_model_by_name('profile');
  const u = Array.from(src.data.u || []);
  const pt = doc.get_model_by_name('map_point');
  return {
    search: window.location.search,
    n: u.length,
    finite: u.every(Number.isFinite),
    static_bed: u.length > 2 && u[1] === 0,
    point: pt.data.alpha.length ? [Number(pt.data.alpha[0]), Number(pt.data.epsilon[0])] : null,
  };
}"""


def _close(shown: float, value: float) -> bool:
    # The boxes show at most 4 decimals ("0.[0000]").
    return math.isclose(shown, value, rel_tol=1e-3, abs_tol=6e-5)


def disagreements(p) -> list[str]:
    """Where boxes, address bar, status and plots disagree (empty when they show one state)."""
    page = p.evaluate(PAGE_JS)
    query = {k: v[-1] for k, v in parse_qs(page["search"].lstrip("?")).items()}
    problems = []
    if set(query) != set(KNOWN_KEYS):
        return [f"URL keys {sorted(query)}"]
    for css, key in BOXES.items():
        value = float(query[key])
        if not math.isfinite(value):
            problems.append(f"URL {key}={query[key]}")
            continue
        shown = p.locator(f"{css} input").first.input_value()
        if not shown or not _close(float(shown), value):
            problems.append(f"box {key}={shown!r} but URL {value!r}")
    status = text_of(p, STATUS)
    if query["configuration"] == "plane_shear":
        Lambda = float(query["Lambda"])
        if not re.search(f"Λ = {re.escape(f'{Lambda:.3g}')}(?![0-9.e])", status):
            problems.append(f"status does not say Λ = {Lambda:.3g}: {status[:120]!r}")
        localised = "Localised flow" in status
        if page["n"] and localised != page["static_bed"]:
            problems.append(f"status localised={localised}, static bed={page['static_bed']}")
        alpha, epsilon = float(query["alpha"]), float(query["epsilon"])
        if page["point"] and not (_close(page["point"][0], alpha)
                                  and _close(page["point"][1], epsilon)):
            problems.append(f"map point {page['point']} but URL α={alpha}, ε={epsilon}")
    if not page["finite"]:
        problems.append("non-finite velocity plotted")
    return problems


def settled(p, timeout: float = 8.0) -> list[str]:
    """Wait until the page shows one state; return the last disagreements (empty if it did)."""
    deadline = time.monotonic() + timeout
    problems = ["not checked"]
    while time.monotonic() < deadline:
        problems = disagreements(p)
        if not problems:
            break
        p.wait_for_timeout(150)
    return problems


def assert_clean(server, p, dialogs, step: str) -> None:
    problems = settled(p)
    assert not problems, f"{step}: {problems}"
    assert dialogs == [], f"{step}: dialog {dialogs}"
    assert injected(p) == [], f"{step}: injected {injected(p)}"
    log = [line for line in server.log().splitlines() if LOG_PROBLEMS.search(line)]
    assert not log, f"{step}: server log:\n" + "\n".join(log)


_SETTINGS = settings(max_examples=25, deadline=None, derandomize=True, database=None,
                     suppress_health_check=[HealthCheck.function_scoped_fixture,
                                            HealthCheck.too_slow])


@_SETTINGS
@given(query=queries)
def test_random_and_crafted_urls(server, page, dialogs, query):
    page.open(f"{server.url}?{query}")
    assert urlparse(page.page.url).path.endswith("/explorer")
    assert_clean(server, page.page, dialogs, f"URL ?{query[:200]}")


@_SETTINGS
@given(steps=st.lists(st.tuples(st.sampled_from(sorted(BOXES)), typed), min_size=1, max_size=3))
def test_random_and_crafted_typed_inputs(server, page, dialogs, steps):
    p = page.page
    if not p.url.startswith(server.url):
        page.open(server.url)
    for css, value in steps:
        set_input(p, css, value)
        p.wait_for_timeout(150)
        assert_clean(server, p, dialogs, f"typed {value!r} into {css}")
