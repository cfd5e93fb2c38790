"""Input validation shared by every public function.

Each helper returns the cleaned value (a Python float or a float ndarray) or
raises :class:`~muI_core.errors.ParameterError` naming the argument.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .errors import ParameterError


def _describe(value):
    if isinstance(value, np.ndarray):
        bad = value[~np.isfinite(value)] if value.dtype.kind == "f" else value
        return bad.flat[0] if bad.size else value
    return value


def real_scalar(name: str, value) -> float:
    """Return ``value`` as a finite Python float or raise ParameterError."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        if isinstance(value, np.ndarray) and value.ndim == 0:
            return real_scalar(name, value.item())
        raise ParameterError(name, value, "a finite real number")
    out = float(value)
    if not math.isfinite(out):
        raise ParameterError(name, value, "a finite real number")
    return out


def positive(name: str, value, *, upper: float | None = None, allow_zero: bool = False) -> float:
    """Finite float with ``0 < value`` (or ``0 <= value``) and optional upper bound."""
    out = real_scalar(name, value)
    low_ok = out >= 0.0 if allow_zero else out > 0.0
    high_ok = upper is None or out <= upper
    if not (low_ok and high_ok):
        low = "0 <=" if allow_zero else "0 <"
        high = f" <= {upper:g}" if upper is not None else ""
        raise ParameterError(name, value, f"{low} {name}{high}")
    return out


def in_open_interval(name: str, value, low: float, high: float) -> float:
    out = real_scalar(name, value)
    if not (low < out < high):
        raise ParameterError(name, value, f"{low:g} < {name} < {high:g}")
    return out


def grid_size(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (numbers.Integral, np.integer)):
        raise ParameterError(name, value, "an integer >= 2")
    if value < 2:
        raise ParameterError(name, value, "an integer >= 2")
    return int(value)


def positive_array(name: str, value, *, allow_zero: bool = False) -> np.ndarray:
    """Float ndarray whose entries are all finite and positive (or >= 0)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(name, value, "finite real numbers") from None
    if not np.all(np.isfinite(arr)):
        raise ParameterError(name, _describe(arr), "finite real numbers")
    bad = arr < 0 if allow_zero else arr <= 0
    if np.any(bad):
        raise ParameterError(
            name, arr[bad].flat[0], f"{'0 <=' if allow_zero else '0 <'} {name} (every entry)"
        )
    return arr
