"""Behaviour shared by the result objects of every flow configuration.

Every configuration's result is a frozen dataclass deriving from
:class:`FlowResult`, built by keyword. It has at least the fields listed in
:data:`COMMON_FIELDS` (profiles along ``y``, the ``regime`` in words and the
``rheology``) and inherits:

* :meth:`FlowResult.profiles`: the float profile arrays by name (``y`` first),
  the columns of a table or CSV file;
* :attr:`FlowResult.ill_posed`: where the flowing material lies outside the
  well-posed window of Barker et al. (2015), see :mod:`muI_core.well_posedness`;
* :meth:`FlowResult.regions`: named boolean masks along ``y`` (``"static"``,
  ``"plug"``, ``"ill_posed"``...) that a view can shade without knowing the
  configuration; the names a configuration produces are listed in its
  :data:`muI_core.configurations.CONFIGURATIONS` entry (``marks``).
"""

from __future__ import annotations

import functools
import operator
from typing import ClassVar

import numpy as np

from .well_posedness import ill_posed_mask, well_posed_range

__all__ = ["COMMON_FIELDS", "FlowResult"]

#: Fields every configuration's result has (checked by the tests).
COMMON_FIELDS = ("y", "u", "gamma_dot", "I", "mu", "phi", "regime", "rheology")


def _share_in(I_a: np.ndarray, I_b: np.ndarray, low: float, high: float) -> np.ndarray:
    """Share of each segment [a, b] where a linear I(t) lies in the open interval (low, high)."""
    dI = I_b - I_a
    flat = dI == 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(flat, 0.0, (low - I_a) / np.where(flat, 1.0, dI))
        t2 = np.where(flat, 0.0, (high - I_a) / np.where(flat, 1.0, dI))
    t_lo, t_hi = np.minimum(t1, t2), np.maximum(t1, t2)
    share = np.clip(np.minimum(t_hi, 1.0) - np.maximum(t_lo, 0.0), 0.0, 1.0)
    inside = (I_a > low) & (I_a < high)
    return np.where(flat, inside.astype(float), share)


class FlowResult:
    """Base of the frozen result dataclasses: read-only profiles, marks, well-posedness.

    Subclasses are ``@dataclasses.dataclass(frozen=True, eq=False)`` classes that
    declare (at least) the fields of :data:`COMMON_FIELDS` and list their float
    array fields in ``PROFILE_FIELDS`` (``"y"`` first); the arrays are made
    read-only on construction. The shared fields are declared by each subclass
    (a dataclass base with fields would impose their order on every result).

    Attributes
    ----------
    y : ndarray
        Position across the flow [-], increasing, in the configuration's units.
    u, gamma_dot, I, mu, phi : ndarray
        Velocity, shear rate, inertial number, stress ratio and packing fraction
        at ``y`` [-] (``I == 0`` where the material is at rest).
    regime : str
        The flow regime in one word (configuration-specific).
    rheology : Rheology
    """

    PROFILE_FIELDS: ClassVar[tuple[str, ...]] = ()
    #: Inputs and headline scalars shown by the shared ``repr`` (a subclass declared with
    #: ``repr=False`` uses it; the grid size ``n`` is appended).
    REPR_FIELDS: ClassVar[tuple[str, ...]] = ()

    def __init_subclass__(cls, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        # the profile arrays in one call (a result is built for every slider move)
        names = cls.PROFILE_FIELDS
        if len(names) > 1:  # then attrgetter returns a tuple
            cls._profile_arrays = staticmethod(operator.attrgetter(*names))
        else:
            cls._profile_arrays = staticmethod(lambda result: [getattr(result, n) for n in names])

    def __post_init__(self) -> None:
        for array in self._profile_arrays(self):
            array.setflags(write=False)

    def __repr__(self) -> str:
        def show(value):
            return repr(value) if isinstance(value, str) else f"{value:.6g}"
        items = [f"{name}={show(getattr(self, name))}" for name in self.REPR_FIELDS]
        return f"{type(self).__name__}({', '.join([*items, f'n={np.size(self.y)}'])})"

    def profiles(self) -> dict[str, np.ndarray]:
        """The float profile arrays by name (``y`` first), e.g. for a table or a CSV file.

        Boolean marks (:attr:`ill_posed`, :meth:`regions`) are not among them.
        """
        return {name: getattr(self, name) for name in self.PROFILE_FIELDS}

    @property
    def flowing(self) -> np.ndarray:
        """Boolean mask of the points where the material flows (``I > 0``)."""
        return np.asarray(self.I) > 0.0

    @functools.cached_property
    def ill_posed(self) -> np.ndarray:
        """Boolean mask: flowing points whose I lies outside :func:`~muI_core.well_posed_range`.

        Computed once per result (the window is cached per rheology); read-only.
        """
        mask = ill_posed_mask(self.I, self.rheology)
        mask.setflags(write=False)
        return mask

    @property
    def ill_posed_fraction(self) -> float:
        """Share of the flowing thickness (measured along ``y``) that is ill-posed [-].

        I is interpolated linearly between grid points, so the share resolves
        the window's edges between them. 0.0 when nothing flows.
        """
        window = well_posed_range(self.rheology)
        y = np.asarray(self.y)
        I = np.asarray(self.I)
        dy = np.diff(y)
        I_a, I_b = I[:-1], I[1:]
        flowing = float(np.sum(dy * _share_in(I_a, I_b, 0.0, np.inf)))
        if flowing == 0.0:
            return 0.0
        if window.empty:
            return 1.0
        ill = (_share_in(I_a, I_b, 0.0, window.I_min)
               + _share_in(I_a, I_b, window.I_max, np.inf))
        return float(min(np.sum(dy * ill) / flowing, 1.0))

    def regions(self) -> dict[str, np.ndarray]:
        """Named boolean masks along ``y`` for a view to shade.

        The base gives ``"static"`` (material at rest, ``I == 0``) and
        ``"ill_posed"``; configurations with other resting zones (a plug)
        override it. Every mask has the shape of ``y``.
        """
        return {"static": ~self.flowing, "ill_posed": self.ill_posed}
