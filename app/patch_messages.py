"""Bokeh's document patches without indexing every model of the document per message.

Each ``PATCH-DOC`` message Bokeh sends (``bokeh.protocol.messages.patch_doc.create``,
Bokeh 3.9) builds a ``Serializer`` whose references are *all* the document's synced
models, ``{id(model): model.ref}``, and each one it receives
(``Document.apply_json_patch``) a ``Deserializer`` indexing them all again by ID, although
a slider move names a dozen of them. The explorer's document holds ~700 models: that
indexing was ~1.5 ms of the server's CPU per move, a sixth of it.

:func:`install` makes one document look its models up when they are met instead: the
same references (a model of the document that is not new this message is sent as a
reference, any other one in full), the same incoming patches applied, without building
the index. The one difference: a model is looked up when it is met rather than in a copy
taken when the message starts (nothing adds models to a document while a message is encoded
or decoded, so the answers are the same). Other documents of the process (another app, the
bare Panel page of the benchmarks) keep Bokeh's own code. Private Bokeh API, pinned in
``pyproject.toml`` (``bokeh>=3.9,<3.10``) and checked against Bokeh's own functions by
``tests/app/test_patch_messages.py``.
"""

from __future__ import annotations

import collections
import types
import weakref

from bokeh.core.serialization import Deserializer, Serializer
from bokeh.document import Document
from bokeh.model import Model
from bokeh.protocol.messages.patch_doc import patch_doc

__all__ = ["install", "installed", "DocumentSerializer", "DocumentDeserializer"]

_DOCUMENTS: weakref.WeakSet[Document] = weakref.WeakSet()
_BOKEH_CREATE = patch_doc.create.__func__


class DocumentSerializer(Serializer):
    """A ``Serializer`` whose references are ``doc``'s synced models, found when met.

    ``Serializer(references=doc.models.synced_references)`` with the lookup done per
    encoded object: a model is a reference if the document holds it and it is not new
    (not yet sent), exactly the set Bokeh builds in full.
    """

    def __init__(self, doc: Document, **kwargs) -> None:
        super().__init__(**kwargs)
        manager = doc.models
        self._doc_models = manager._models  # ID -> Model (DocumentModelManager, Bokeh 3.9)
        self._new_models = manager._new_models

    def _synced(self, obj) -> bool:
        return (isinstance(obj, Model) and self._doc_models.get(obj.id) is obj
                and obj not in self._new_models)

    def has_ref(self, obj) -> bool:
        return id(obj) in self._references or self._synced(obj)

    def get_ref(self, obj):
        ref = self._references.get(id(obj))
        if ref is None and self._synced(obj):
            ref = self._references[id(obj)] = obj.ref
        return ref


class DocumentDeserializer(Deserializer):
    """A ``Deserializer`` whose references are ``doc``'s models, read from its own index.

    Models created by the patch go to a dict of their own in front of the document's
    (a ``ChainMap``): the document's index is never written to here.
    """

    def __init__(self, doc: Document, **kwargs) -> None:
        super().__init__(**kwargs)
        self._references = collections.ChainMap({}, doc.models._models)


def _create(cls, events, **metadata):
    """``patch_doc.create``: Bokeh's own, with :class:`DocumentSerializer` for our documents."""
    docs = {event.document for event in events}
    if len(docs) != 1 or next(iter(docs)) not in _DOCUMENTS:
        return _BOKEH_CREATE(cls, events, **metadata)
    [doc] = docs
    # What patch_doc.create does (Bokeh 3.9), the references excepted.
    header = cls.create_header()
    serializer = DocumentSerializer(doc)
    content = {"events": serializer.encode(events)}
    doc.models.flush_synced(lambda model: not serializer.has_ref(model))
    msg = cls(header, metadata, content)
    msg.add_buffers(*serializer.buffers)
    return msg


def _apply_json_patch(doc: Document, patch_json, *, setter=None) -> None:
    """``Document.apply_json_patch`` with :class:`DocumentDeserializer` (same steps)."""
    from bokeh.core.serialization import UnknownReferenceError
    from bokeh.document.events import DocumentPatchedEvent

    deserializer = DocumentDeserializer(doc, setter=setter)
    try:
        patch = deserializer.deserialize(patch_json)
    except UnknownReferenceError as error:
        if doc.models.seen(error.id):
            return  # a model removed here while the browser still changed it (Bokeh's case)
        raise
    for event in patch["events"]:
        DocumentPatchedEvent.handle_event(doc, event, setter)
    doc.models.flush_synced(lambda model: not deserializer.has_ref(model))


def install(doc: Document) -> None:
    """Send and receive ``doc``'s patches without per-message model indexing (idempotent)."""
    if patch_doc.create.__func__ is _BOKEH_CREATE:
        patch_doc.create = classmethod(_create)
    _DOCUMENTS.add(doc)
    doc.apply_json_patch = types.MethodType(_apply_json_patch, doc)


def installed(doc: Document) -> bool:
    """Whether :func:`install` was applied to ``doc``."""
    return doc in _DOCUMENTS
