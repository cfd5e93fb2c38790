"""Assign only what changed: every assignment to a Bokeh or Panel object costs server time.

Bokeh sends no message for a property set to an equal value, and ``param`` calls no
watcher, but both still validate the value (and Panel recomputes its model's
properties), which costs about as much as sending. A slider move of the explorer sets
~40 properties of which a handful change: :func:`set_changed` skips the rest,
:func:`set_columns` sends only the data columns that changed.
"""

from __future__ import annotations

import numpy as np
from bokeh.core.has_props import HasProps

__all__ = ["set_changed", "set_columns"]


def set_changed(obj, **values) -> None:
    """Set the ``values`` of ``obj`` (a Bokeh model or a ``param.Parameterized``) that differ.

    The changed ones are set together (one ``update``), so their watchers run once.

    >>> from bokeh.models import Label
    >>> label = Label(text="a", x=1.0)
    >>> set_changed(label, text="b", x=0.0)
    >>> label.text, label.x
    ('b', 0.0)
    """
    if isinstance(obj, HasProps):
        # A value set before is read from Bokeh's own store (what the property's getter
        # returns, without its descriptor machinery); a default from _bokeh_value.
        set_before = obj._property_values
        changed = {k: v for k, v in values.items()
                   if (set_before[k] if k in set_before else _bokeh_value(obj, k)) != v}
        if changed:
            obj.update(**changed)
        return
    changed = {k: v for k, v in values.items() if getattr(obj, k) != v}
    if changed:
        obj.param.update(**changed)


#: The default of a Bokeh property that is the same for every instance of a class (not
#: themed, not a container or a callable), by (class, name): Bokeh computes such a
#: default anew on each read (~20 us: overridden defaults, theme), and a value equal to
#: its default is never stored, so a range starting at 0 would pay it on every move.
_STABLE_DEFAULTS: dict[tuple[type, str], object] = {}


def _bokeh_value(obj: HasProps, name: str):
    """``getattr(obj, name)`` for a property of ``obj`` that was never set."""
    themed = obj.themed_values()
    if themed and name in themed:
        return getattr(obj, name)
    key = (type(obj), name)
    if key in _STABLE_DEFAULTS:
        return _STABLE_DEFAULTS[key]
    value = getattr(obj, name)
    if not obj.lookup(name).has_unstable_default(obj):
        _STABLE_DEFAULTS[key] = value
    return value


def set_columns(source, data: dict[str, np.ndarray]) -> None:
    """Give a ``ColumnDataSource`` the columns ``data``, sending only those that changed.

    One ``ColumnDataChanged`` event carries the changed columns (BokehJS keeps the
    others); the whole data is replaced when the column names or a length change.

    >>> from bokeh.models import ColumnDataSource
    >>> src = ColumnDataSource({"y": np.zeros(3), "u": np.zeros(3)})
    >>> set_columns(src, {"y": np.zeros(3), "u": np.ones(3)})
    >>> src.data["u"].tolist()
    [1.0, 1.0, 1.0]
    """
    old = source.data
    if set(old) != set(data) or any(len(old[k]) != len(v) for k, v in data.items()):
        source.data = data
        return
    changed = {k: v for k, v in data.items()
               if not (isinstance(old[k], np.ndarray) and old[k].shape == v.shape
                       and np.array_equal(old[k], v, equal_nan=True))}
    if changed:
        source.data.update(changed)
