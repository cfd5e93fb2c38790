"""app.patch_messages against Bokeh's own functions (private Bokeh API, pinned to 3.9.x).

Each test builds a small document, changes it as the explorer does on a slider move
(a property, data columns, a new model referring to existing ones) and checks that the
messages sent, and the patches applied, are those of Bokeh's own ``patch_doc.create``
and ``Document.apply_json_patch``; a control shows that the comparison can fail.
"""

from __future__ import annotations

import numpy as np
import pytest
from bokeh.core.serialization import Buffer, Serializer
from bokeh.document import Document
from bokeh.models import ColumnDataSource, Slider, Span
from bokeh.plotting import figure
from bokeh.protocol.messages.patch_doc import patch_doc

from app import patch_messages


def _document() -> tuple[Document, Slider, ColumnDataSource, figure]:
    doc = Document()
    source = ColumnDataSource({"x": np.arange(4.0), "y": np.zeros(4)})
    fig = figure()
    fig.line("x", "y", source=source)
    slider = Slider(start=0.0, end=1.0, value=0.5)
    doc.add_root(fig)
    doc.add_root(slider)
    doc.models.flush_synced()  # as if sent to a browser (the PULL-DOC reply)
    return doc, slider, source, fig


def _plain(value):
    """A message's content with its buffers as bytes (their ids are made per message)."""
    if isinstance(value, Buffer):
        return bytes(value.data)
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def _changes(doc, slider, source, fig) -> list:
    """The events of a slider move: a value, a data column, a new model (events)."""
    events = []
    doc.on_change(events.append)
    slider.value = 0.7
    source.data["y"] = np.ones(4)
    fig.add_layout(Span(location=0.3, dimension="height"))
    return events


def _both(doc, events):
    """(ours, Bokeh's) message of ``events``, from the same document state."""
    new = set(doc.models._new_models)
    ours = patch_doc.create(events)
    new_after = set(doc.models._new_models)
    doc.models._new_models = new
    bokeh = patch_messages._BOKEH_CREATE(patch_doc, events)
    return ours, bokeh, new_after, set(doc.models._new_models)


def test_messages_are_bokehs_own():
    doc, *models = _document()
    patch_messages.install(doc)
    events = _changes(doc, *models)
    ours, bokeh, new_ours, new_bokeh = _both(doc, events)
    assert _plain(ours.content) == _plain(bokeh.content)
    assert [bytes(b.data) for b in ours.buffers] == [bytes(b.data) for b in bokeh.buffers]
    assert new_ours == new_bokeh
    # The new Span went in full, the existing models as references.
    text = str(ours.content)
    assert "'name': 'Span'" in text and "'id': '" + models[0].id + "'" in text
    # Control: without the document's references every model referred to goes in full.
    assert _plain(Serializer().encode(events)) != _plain(ours.content["events"])


def test_a_document_not_installed_keeps_bokehs_code(monkeypatch):
    doc, *models = _document()
    patch_messages.install(Document())  # the class method is replaced...
    assert not patch_messages.installed(doc)
    events = _changes(doc, *models)
    used = []
    monkeypatch.setattr(patch_messages, "DocumentSerializer",
                        lambda *a, **k: used.append(a) or Serializer())
    patch_doc.create(events)
    assert used == []  # ...but only installed documents take the new path
    patch_messages.install(doc)
    patch_doc.create(events)
    assert len(used) == 1


def test_incoming_patches_are_applied_as_bokeh_applies_them():
    original, *models = _document()
    doc, twin = (Document.from_json(original.to_json()) for _ in range(2))  # same model ids
    slider, source = (doc.get_model_by_id(m.id) for m in models[:2])
    patch_messages.install(doc)
    patch = {"events": [
        {"kind": "ModelChanged", "model": {"id": slider.id}, "attr": "value", "new": 0.25},
        {"kind": "ModelChanged", "model": {"id": source.id}, "attr": "tags",
         "new": [{"type": "object", "name": "Span", "id": "browser-1",
                  "attributes": {"location": 0.5}}]},
    ]}
    doc.apply_json_patch(patch)
    Document.apply_json_patch(twin, patch)
    assert _plain(doc.to_json().content["roots"]) == _plain(twin.to_json().content["roots"])
    assert slider.value == 0.25 and source.tags[0].location == 0.5
    # The model the browser created is the document's now (not left in the patch's index).
    assert doc.get_model_by_id("browser-1") is source.tags[0]
    # A reference the document never held is refused, as Bokeh refuses it.
    bad = {"events": [{"kind": "ModelChanged", "model": {"id": "nowhere"}, "attr": "value",
                       "new": 1.0}]}
    with pytest.raises(Exception) as ours:
        doc.apply_json_patch(bad)
    with pytest.raises(Exception) as theirs:
        Document.apply_json_patch(twin, bad)
    assert type(ours.value) is type(theirs.value)


def test_each_explorer_session_installs_it_on_its_document():
    from panel.io.state import set_curdoc

    from app.explorer import create_app

    doc = Document()
    with set_curdoc(doc):
        create_app()
    assert patch_messages.installed(doc)
    assert not patch_messages.installed(Document())
