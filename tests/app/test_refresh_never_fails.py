"""No edit a user can make breaks the page's own redraw (headless; hypothesis).

A value the state accepts must be drawable by every view: configuration, model, units,
each number and each rheology field, drawn across their whole bounds (log-uniform where
the bounds span decades, the bounds themselves included). After each edit the explorer
must not have logged "refresh failed" nor shown "could not be updated" — the class of
defect where the core accepts a state and a view then fails on it (the regime map at
I0 = 1e-4 raised an IndexError on its 256 x 256 grid).
"""

from __future__ import annotations

import logging
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.explorer import Explorer
from app.state import ExplorerState


class _Records(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record):
        self.messages.append(record.getMessage())


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


@pytest.fixture(scope="module")
def records():
    handler = _Records()
    logger = logging.getLogger("muI_explorer")
    logger.addHandler(handler)
    yield handler
    logger.removeHandler(handler)


def _number_values(p):
    """Values of a ``param.Number``: over its softbounds widened 100x (log-uniform when they
    span decades, clipped to the bounds), and the bounds themselves."""
    lo, hi = p.bounds
    slo, shi = p.softbounds if p.softbounds is not None else (None, None)
    slo, shi = (lo if slo is None else slo), (hi if shi is None else shi)
    if slo is not None and slo > 0 and shi is not None and shi > 10 * slo:
        a, b = math.log10(slo) - 2, math.log10(shi) + 2
        inner = st.floats(a, b).map(lambda e: 10.0 ** e)
    else:
        slo, shi = -1e6 if slo is None else slo, 1e6 if shi is None else shi
        inner = st.floats(slo, shi)
    ends = [v for v in (lo, hi) if v is not None]

    def clip(v):
        return min(max(v, -math.inf if lo is None else lo), math.inf if hi is None else hi)

    return st.one_of(inner.map(clip), st.sampled_from(ends or [0.0]))


def _edits(s):
    choices = []
    for obj, names in s.synced_objects():
        for name in names:
            p = obj.param[name]
            if hasattr(p, "objects") and p.objects:
                values = st.sampled_from(list(dict(p.get_range()).values()))
            elif hasattr(p, "bounds") and p.bounds is not None:
                values = _number_values(p)
            else:
                continue
            choices.append(values.map(lambda v, obj=obj, name=name: (obj, name, v)))
    return st.lists(st.one_of(choices), min_size=1, max_size=4)


@settings(max_examples=150, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(edits=_edits(ExplorerState()))
def test_an_accepted_edit_is_always_drawn(explorer, records, edits):
    explorer.state.reset()
    records.messages.clear()
    owners = {type(o): o for o, _ in explorer.state.synced_objects()}
    for obj, name, value in edits:  # the strategy's owners map by type onto the page's
        explorer.state.commit((owners[type(obj)], name, value))
        failures = [m for m in records.messages if "refresh failed" in m]
        assert not failures, (name, value, failures)
        assert "could not be updated" not in (explorer.message.object or ""), (name, value)
