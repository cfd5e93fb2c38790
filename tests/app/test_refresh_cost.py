"""What one slider move costs the server: one solve, and no assignment of what did not change.

The CPU time itself is measured by ``benchmarks/server_cpu.py`` beside a bare Panel page;
these tests check the mechanisms it rests on, counted (each fails without its mechanism).
A ``param`` watcher with ``onlychanged=False`` sees every assignment, equal or not: each
costs Panel's validation and model bookkeeping although nothing is sent.
"""

from __future__ import annotations

import math

import pytest

from app import solution
from app.explorer import Explorer


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


@pytest.fixture(scope="module")
def document(explorer):
    """The explorer's page in a Bokeh document (its models, as a served page has them)."""
    from bokeh.document import Document

    doc = Document()
    doc.add_root(explorer.page().get_root(doc))
    return doc


@pytest.fixture
def moved(explorer):
    """A function moving the Λ slider as the browser does (its ``_process_events``)."""
    explorer.state.reset()
    explorer.state.commit((explorer.state, "configuration", "plane_shear"))
    slider = explorer.sliders["Lambda"].slider

    def move(Lambda: float) -> None:
        slider._process_events({"value": math.log10(Lambda)})
        assert explorer.state.numbers.Lambda == pytest.approx(Lambda, rel=1e-3)

    move(12.0)  # warm: the first move of a page builds its caches
    return move


def _assignments(objects_params) -> list:
    """Every assignment to these ``(object, [names])``, equal values included."""
    seen = []
    for obj, names in objects_params:
        obj.param.watch(lambda *events: seen.extend((e.obj, e.name) for e in events), names,
                        onlychanged=False)
    return seen


def test_a_move_of_lambda_assigns_nothing_in_the_transient_panel(explorer, moved):
    t = explorer.transient
    seen = _assignments([
        (t, ["computing", "kind"]),
        *((b, ["visible"]) for b in (*t.buttons.values(), *t.stop_inputs.values(),
                                     t.sweep_button, *(p.pane for p in t.sweeps.values()))),
        (t.sweep_note, ["object"]), (t.status, ["object"]),
        (t.message, ["object", "visible"]), (t.player, ["visible", "direction"])])
    marker = t.sweeps["Lambda"].marker
    for Lambda in (15.0, 25.0):
        moved(Lambda)
        assert marker.location == pytest.approx(Lambda, rel=1e-3)  # what it shows: Λ
    assert seen == []


def test_a_move_is_solved_once(explorer, moved, monkeypatch):
    calls = []
    real = solution.solve

    def counted(*args, **kwargs):
        calls.append(args[0])
        return real(*args, **kwargs)

    monkeypatch.setattr("app.state.solve", counted)
    for Lambda in (15.0, 25.0, 40.0):
        moved(Lambda)
    assert calls == ["plane_shear"] * 3
    # A refused change is solved to check it, and nothing more is drawn.
    state = explorer.state
    before = state.numbers.Lambda
    assert state.commit((state.numbers, "Lambda", -1.0))
    assert state.numbers.Lambda == before and len(calls) == 3  # refused by its bounds


def test_a_move_reads_the_state_s_inputs_once(explorer, moved, monkeypatch):
    """~40 parameter reads: once per change (then kept), not for each reader of a move."""
    state = explorer.state
    reads = []
    real = type(state).synced_objects

    def counted(self):
        reads.append(1)
        return real(self)

    moved(15.0)
    monkeypatch.setattr(type(state), "synced_objects", counted)
    for Lambda in (25.0, 40.0):
        moved(Lambda)
    # Each move: its check solve reads the new inputs; the snapshot before it (to restore a
    # refused change), the redraw and the transient panel use what was read.
    assert len(reads) == 2 * 2  # per move: the one read, and the snapshot's loop over names
    # The inputs are read again after any change, a direct assignment included.
    state.numbers.alpha = 0.2
    assert state.parameters()["alpha"] == 0.2 and state.solve().parameters["alpha"] == 0.2


def test_set_changed_reads_bokeh_s_store_and_sees_what_the_getter_sees(monkeypatch):
    from bokeh.core.property.descriptors import PropertyDescriptor
    from bokeh.models import Label, Range1d

    from app import updates
    from app.updates import set_changed

    monkeypatch.setattr(updates, "_STABLE_DEFAULTS", {})  # no default read before
    label, span = Label(text="a", x=1.0), Range1d(start=0.5, end=1.5)
    reads = []
    real = PropertyDescriptor.__get__
    monkeypatch.setattr(PropertyDescriptor, "__get__",
                        lambda self, obj, owner=None: (obj is not None  # instance reads
                                                       and reads.append(self.name))
                        or real(self, obj, owner))
    set_changed(label, text="a", x=1.0)  # set before: compared without the getter
    set_changed(span, start=0.5, end=1.5)
    assert reads == []
    set_changed(span, start=0.5, end=2.0)
    assert span.end == 2.0
    reads.clear()
    set_changed(label, text_color="red")  # a default: read through the getter
    assert reads[0] == "text_color" and label.text_color == "red"
    reads.clear()
    set_changed(label, text="a", text_color="red")  # both set now
    assert reads == []
    # A default that is the same for every instance of the class is read once per class:
    # Range1d's start (0) is never stored by an equal assignment.
    fresh = [Range1d(end=2.0) for _ in range(3)]
    reads.clear()
    for r in fresh:
        set_changed(r, start=0.0, end=2.0)
    assert reads == ["start"]
    set_changed(fresh[0], start=0.25)
    assert fresh[0].start == 0.25 and fresh[1].start == 0.0


@pytest.mark.filterwarnings("ignore::bokeh.util.warnings.BokehDeprecationWarning")
def test_the_defaults_set_changed_keeps_are_what_bokeh_s_getter_returns(document):
    """Every property never set in the explorer's document (each model class, themed or
    not), read twice (the second from the kept defaults), against Bokeh's getter."""
    from bokeh.document import Document
    from bokeh.models import Label
    from bokeh.themes import Theme

    from app.updates import _bokeh_value

    doc = document
    unset = [(m, name, getattr(m, name)) for m in doc.models for name in m.properties()
             if name not in m._property_values and _readable(m, name)]
    assert len(unset) > 1000
    for _ in range(2):
        assert [(m, n) for m, n, v in unset if not _same(_bokeh_value(m, n), v)] == []
    doc = Document()
    themed = Label(x=0.0, y=0.0)
    doc.add_root(themed)
    # A theme's value wins over the class default kept before.
    assert _bokeh_value(themed, "text_color") == "#444444"
    doc.theme = Theme(json={"attrs": {"Label": {"text_color": "red"}}})
    assert _bokeh_value(themed, "text_color") == "red" == themed.text_color
    assert _bokeh_value(Label(x=0.0, y=0.0), "text_color") == "#444444"


def _readable(model, name) -> bool:
    """Whether the property has a value (a read-only one set by the browser may not)."""
    from bokeh.core.property.descriptors import UnsetValueError

    try:
        getattr(model, name)
    except UnsetValueError:
        return False
    return True


def _same(a, b) -> bool:
    try:
        return bool(a == b) or a is b
    except (TypeError, ValueError):  # arrays
        return a is b or str(a) == str(b)


def _invalid_values(doc) -> list:
    """Every value stored in a model of ``doc`` that Bokeh's validation would refuse."""
    return [(type(model).__name__, name, value)
            for model in doc.models for name, value in model._property_values.items()
            if not model.lookup(name).property.is_valid(value)]


def test_a_redraw_skips_bokeh_s_validation_and_stores_only_valid_values(explorer, document,
                                                                        moved, monkeypatch):
    from bokeh.core.property.bases import validation_on
    from bokeh.models import Label

    seen = []
    real = explorer.profiles.update
    monkeypatch.setattr(explorer.profiles, "update",
                        lambda *a, **k: seen.append(validation_on()) or real(*a, **k))
    doc = document
    assert len(doc.models) > 500
    state = explorer.state
    moved(15.0)
    assert seen == [False] and validation_on()  # off in the redraw only
    # What it stored without validation is what validation accepts (no value that Bokeh
    # would have refused or converted), through every configuration, both units and
    # moves that change the regime.
    for configuration in ("poiseuille", "inclined_plane", "plane_shear"):
        for units in ("si", "dimensionless"):
            state.commit((state, "configuration", configuration))
            state.commit((state, "units", units))
            assert _invalid_values(doc) == []
    for Lambda in (1.5, 3.0, 40.0):
        moved(Lambda)
        assert _invalid_values(doc) == []
    # Control: the check sees a value stored without validation that Bokeh refuses.
    label = Label(x=0.0, y=0.0, text="a")
    doc.add_root(label)
    from bokeh.core.property.validation import validate
    with validate(False):
        label.text = 3
    assert _invalid_values(doc) == [("Label", "text", 3)]
