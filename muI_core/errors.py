"""Exceptions raised by :mod:`muI_core`.

Every exception is a :class:`ValueError` subclass, so code that already guards
numerical input with ``except ValueError`` keeps working.
"""

from __future__ import annotations

__all__ = ["MuIError", "ParameterError", "NoSteadyStateError"]


class MuIError(ValueError):
    """Base class of every error raised by :mod:`muI_core`."""


class ParameterError(MuIError):
    """A parameter is not finite, has the wrong sign or lies outside its range.

    Attributes
    ----------
    name : str
        Name of the offending parameter, as spelled in the signature.
    value : object
        The value that was given.
    valid : str
        Human-readable description of the valid range, e.g. ``"0 < I0"``.
    """

    def __init__(self, name: str, value: object, valid: str, hint: str = "") -> None:
        self.name = name
        self.value = value
        self.valid = valid
        self.hint = hint
        message = f"`{name}` = {value!r} is invalid: expected {valid}"
        if hint:
            message += f" ({hint})"
        super().__init__(message)


class NoSteadyStateError(MuIError):
    """The balance of momentum has no steady solution for these parameters.

    Raised for pressure-driven (Poiseuille) flow with the full mu(I) law when
    the wall stress ratio beta**2 / 2 reaches mu_2: the friction cannot exceed
    mu_2, so the driving pressure gradient can no longer be balanced and the
    flow accelerates without bound (Sect. 5.2 of Tankeo et al.).

    Attributes
    ----------
    name, value, valid : as for :class:`ParameterError`.
    """

    def __init__(self, name: str, value: object, valid: str, reason: str) -> None:
        self.name = name
        self.value = value
        self.valid = valid
        self.reason = reason
        super().__init__(
            f"no steady state for `{name}` = {value!r}: {reason}; "
            f"a steady flow needs {valid}"
        )
