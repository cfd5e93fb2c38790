r"""The registry of flow configurations: the one seam between the solvers and any view.

:data:`CONFIGURATIONS` maps a key (``"plane_shear"``, ``"poiseuille"``,
``"inclined_plane"``) to a frozen :class:`Configuration` that says everything a
front end needs, so that a view (the Panel app, a notebook, a CLI) loops over
entries instead of branching on names:

* ``title``, ``section``, ``description``: words for headings and tooltips;
* ``numbers``: the dimensionless inputs, one :class:`Quantity` each (name = the
  solver's keyword, unicode symbol, tooltip, valid bounds open or closed, slider
  softbounds, log or linear scale, default);
* ``solve(**numbers, rheology=..., n=...)``: the solver, returning a
  :class:`~muI_core._results.FlowResult` (profiles, ``regime``, ``regions()``);
* ``si_quantities``, ``to_numbers(**si)`` (a NamedTuple whose fields are the
  numbers' names) and ``to_si(result, **si)``: the SI side, a dict of SI outputs of
  any result the entry produces (local, nonlocal, start-up, stop; dispatched on the
  result's type, the keys and units in ``to_si.dispatch(type(result)).__doc__``);
* ``marks``: the names of the boolean regions its results carry
  (``result.regions()`` keys), which the view shades;
* ``regimes``: the words ``result.regime`` can take; ``y_label``/``u_label``:
  the axes of its profiles;
* the other models of the same flow, ``None`` where none exists (a view
  shows a control only when it is there):

  - ``nonlocal_solve(**numbers, A=..., rheology=..., n=...)``: the nonlocal
    granular fluidity solver (:mod:`muI_core.nonlocal_fluidity`), its extra
    inputs in ``nonlocal_numbers`` and its marks in ``nonlocal_marks``;
  - ``start_up(**numbers, rheology=..., t=..., n=...)`` and
    ``stop(**numbers, **stop_numbers, rheology=..., t=..., n=...)``: the
    transients from rest and to rest (:mod:`muI_core.transient`), returning a
    ``StartUpResult`` / ``StopResult`` whose ``steady`` / ``initial`` is the
    local result; ``stop_numbers`` are the stop's extra inputs.

  :meth:`Configuration.solver` looks any of them up by kind (``"local"``,
  ``"nonlocal"``, ``"start_up"``, ``"stop"``) and :meth:`Configuration.run`
  runs it with the entry's defaults.

Defaults, bounds and softbounds are those of the explorer app (``app/state.py``,
``FlowNumbers`` and ``PhysicalUnits``), so the app can be rebuilt from this
registry without a change of behaviour. A number or SI quantity with the same
name in several configurations (``Lambda``, ``P0``, ``H``, ``d``...) is the
same slot of the app's state: its bounds, scale and default agree (tested);
only its description may differ.

Adding a configuration
----------------------
1. One core module ``muI_core/<name>.py`` with the solver
   ``<name>(<numbers...>, rheology=GLASS_BEADS, n=401)`` returning a frozen
   dataclass deriving from :class:`~muI_core._results.FlowResult` built by
   keyword (``regions()`` overridden if it has resting zones other than
   ``"static"``), and its SI helpers (in :mod:`muI_core.units` or the module);
2. one :class:`Configuration` entry below;
3. tests: ``tests/test_<name>.py`` against an independent reference, and the
   registry tests (``tests/test_configurations.py``) pick the entry up by
   themselves. The module's ``__all__`` lists its exports; ``muI_core/__init__.py``
   re-exports it (three lines: the two imports and one ``__all__`` entry).

Its nonlocal model and transients are optional and added the same way: a
``nonlocal_<name>`` in :mod:`muI_core.nonlocal_fluidity` (result deriving from
its ``_NonlocalProfiles``) and ``start_up_<name>``/``stop_<name>`` in
:mod:`muI_core.transient`, each with its tests (``tests/test_nonlocal_fluidity.py``,
``tests/test_transient.py``), named in the entry's ``nonlocal_solve``,
``start_up`` and ``stop`` fields. A view needs no change for any of them.

Examples
--------
>>> sorted(CONFIGURATIONS)
['inclined_plane', 'plane_shear', 'poiseuille']
>>> incline = CONFIGURATIONS["inclined_plane"]
>>> [q.name for q in incline.numbers]
['theta', 'Lambda']
>>> incline.run().regime                      # the defaults
'flowing'
>>> round(incline.run(theta=30.0).froude, 3)
5.112
>>> round(incline.run(kind="nonlocal", theta=30.0).froude, 3)  # NGF: slower (linear law, base)
1.078
>>> incline.solver("stop").__name__, [q.name for q in incline.stop_numbers]
('stop_inclined_plane', ['theta_stop'])
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Mapping
from typing import Literal

from . import transient, units
from ._results import FlowResult
from .inclined_plane import inclined_plane
from .nonlocal_fluidity import (
    A_GLASS_BEADS,
    NonlocalPlaneShearResult,
    NonlocalPoiseuilleResult,
    nonlocal_inclined_plane,
    nonlocal_plane_shear,
    nonlocal_poiseuille,
)
from .plane_shear import plane_shear
from .poiseuille import poiseuille
from .rheology import GLASS_BEADS, Rheology

__all__ = ["Quantity", "Configuration", "CONFIGURATIONS"]


@dataclasses.dataclass(frozen=True)
class Quantity:
    r"""One input of a configuration: a dimensionless number or an SI quantity (frozen).

    Attributes
    ----------
    name : str
        Keyword of the solver (numbers) or of the SI converter (SI quantities).
    symbol : str
        Unicode symbol for labels, e.g. ``"Λ"``, ``"θ"``, ``"ρs"``.
    description : str
        One-line meaning, for tooltips (says the definition).
    unit : str
        ``"-"`` for a dimensionless number, else the SI unit (``"m/s"``, ``"deg"``...).
    bounds : (float or None, float or None)
        Physically valid range (``None``: unbounded on that side).
    inclusive_bounds : (bool, bool)
        Whether each bound itself is valid.
    softbounds : (float, float)
        Range a slider covers by default (inside ``bounds``).
    scale : {"linear", "log"}
        Response of the slider.
    default : float
    step : float or None
        Slider / input step (``None``: let the view choose).
    """

    name: str
    symbol: str
    description: str
    unit: str
    bounds: tuple[float | None, float | None]
    inclusive_bounds: tuple[bool, bool]
    softbounds: tuple[float, float]
    scale: Literal["linear", "log"]
    default: float
    step: float | None = None

    @property
    def label(self) -> str:
        """``symbol`` with its unit, e.g. ``"θ [deg]"`` (bare symbol when dimensionless)."""
        return self.symbol if self.unit == "-" else f"{self.symbol} [{self.unit}]"

    def contains(self, value: float) -> bool:
        """True when ``value`` is a finite number inside :attr:`bounds`."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        if not math.isfinite(value):
            return False
        (lo, hi), (lo_in, hi_in) = self.bounds, self.inclusive_bounds
        ok_lo = lo is None or (value >= lo if lo_in else value > lo)
        ok_hi = hi is None or (value <= hi if hi_in else value < hi)
        return ok_lo and ok_hi

    def valid_range(self) -> str:
        """The bounds in words, e.g. ``"0 < Λ ≤ 1e+06"``."""
        (lo, hi), (lo_in, hi_in) = self.bounds, self.inclusive_bounds
        text = self.symbol
        if lo is not None:
            text = f"{lo:g} {'≤' if lo_in else '<'} " + text
        if hi is not None:
            text += f" {'≤' if hi_in else '<'} {hi:g}"
        return text


@dataclasses.dataclass(frozen=True)
class Configuration:
    """One flow configuration: its numbers, solver, SI conversion and marks (frozen).

    See the module docstring for the contract of each attribute.
    """

    key: str
    title: str
    section: str
    description: str
    numbers: tuple[Quantity, ...]
    solve: Callable[..., FlowResult]
    si_quantities: tuple[Quantity, ...]
    to_numbers: Callable[..., tuple]
    to_si: Callable[..., dict]
    marks: tuple[str, ...]
    regimes: tuple[str, ...]
    y_label: str
    u_label: str
    nonlocal_solve: Callable[..., FlowResult] | None = None
    nonlocal_numbers: tuple[Quantity, ...] = ()
    nonlocal_marks: tuple[str, ...] = ()
    start_up: Callable | None = None
    stop: Callable | None = None
    stop_numbers: tuple[Quantity, ...] = ()

    def solver(self, kind: str = "local") -> Callable | None:
        """The solver of one model or transient: ``"local"``, ``"nonlocal"``, ``"start_up"``
        or ``"stop"``; ``None`` when this configuration has none."""
        try:
            return {"local": self.solve, "nonlocal": self.nonlocal_solve,
                    "start_up": self.start_up, "stop": self.stop}[kind]
        except KeyError:
            raise ValueError(f"kind must be 'local', 'nonlocal', 'start_up' or 'stop', "
                             f"not {kind!r}") from None

    def inputs(self, kind: str = "local") -> tuple[Quantity, ...]:
        """The numbers :meth:`solver` (``kind``) takes: the entry's numbers plus its extras."""
        self.solver(kind)
        extra = {"nonlocal": self.nonlocal_numbers, "stop": self.stop_numbers}
        return (*self.numbers, *extra.get(kind, ()))

    def number(self, name: str) -> Quantity:
        """The dimensionless number called ``name``."""
        return _by_name(self.numbers, name, self.key)

    def si_quantity(self, name: str) -> Quantity:
        """The SI quantity called ``name``."""
        return _by_name(self.si_quantities, name, self.key)

    def defaults(self) -> dict[str, float]:
        """The numbers at their defaults, by name."""
        return {q.name: q.default for q in self.numbers}

    def si_defaults(self) -> dict[str, float]:
        """The SI quantities at their defaults, by name."""
        return {q.name: q.default for q in self.si_quantities}

    def run(self, rheology: Rheology = GLASS_BEADS, n: int | None = None, kind: str = "local",
            **numbers):
        """Run :meth:`solver` (``kind``) with the given numbers, the defaults for the others.

        ``n=None`` keeps the solver's own default grid (401 steady, 201 transient).
        """
        solve = self.solver(kind)
        if solve is None:
            raise ValueError(f"{self.key} has no {kind!r} solver")
        inputs = self.inputs(kind)
        unknown = set(numbers) - {q.name for q in inputs}
        if unknown:
            raise TypeError(f"{self.key} has no number(s) {sorted(unknown)}")
        grid = {} if n is None else {"n": n}
        values = {**{q.name: q.default for q in inputs}, **numbers}
        return solve(**values, rheology=rheology, **grid)


def _by_name(quantities, name, key):
    for q in quantities:
        if q.name == name:
            return q
    raise KeyError(f"{key} has no quantity {name!r}")


# -------------------------------------------------------------- shared inputs (app defaults)
_OPEN_CLOSED = (False, True)


def _Lambda(description: str) -> Quantity:
    return Quantity("Lambda", "Λ", description, "-", (0.0, 1e6), _OPEN_CLOSED,
                    (0.5, 500.0), "log", 20.0, 0.01)


_P0 = Quantity("P0", "P0", "Pressure on the top plate / in the channel", "Pa", (0.0, 1e9),
               _OPEN_CLOSED, (1.0, 1e5), "log", 1000.0)
_H = Quantity("H", "H", "Gap between the plates / channel width", "m", (0.0, 1e3), _OPEN_CLOSED,
              (1e-4, 1.0), "log", 0.01)
_D = Quantity("d", "d", "Grain diameter", "m", (0.0, 1.0), _OPEN_CLOSED, (1e-5, 1e-2), "log",
              0.5e-3)
_RHO_S = Quantity("rho_s", "ρs", "Grain density", "kg/m³", (0.0, 1e5), _OPEN_CLOSED,
                  (100.0, 10000.0), "log", 2500.0)
_G = Quantity("g", "g", "Gravitational acceleration", "m/s²", (0.0, 1e3), (True, True),
              (0.0, 30.0), "linear", 9.81)
#: Nonlocal amplitude of the NGF model (the same slot in every configuration).
_A = Quantity("A", "A", "Nonlocal amplitude: the fluidity spreads over about A grain diameters "
              "(0.48 for glass beads, Henann & Kamrin 2013).", "-", (0.0, None), (False, True),
              (0.01, 2.0), "log", A_GLASS_BEADS, 0.01)
#: The slope is the same quantity in both modes (degrees are SI-compatible).
_THETA = Quantity("theta", "θ", "Slope of the plane (steady flow for θs < θ < θ₂)", "deg",
                  (0.0, 90.0), (False, False), (15.0, 40.0), "linear", 25.0, 0.01)


#: Regions of every nonlocal result (``"creep"``: moving where local mu(I) is at rest).
_NONLOCAL_MARKS = ("static", "creep", "ill_posed")


# ------------------------------------------------------------------ SI adapters (by keyword)
# Each entry's ``to_si`` dispatches on the result's type (functools.singledispatch: a model adds
# its converter by registering it, no branch); each adapter carries its converter's docstring,
# which lists the returned keys with their units.
def _doc_of(converter):
    def mark(adapter):
        adapter.__doc__ = converter.__doc__
        return adapter
    return mark


@functools.singledispatch
@_doc_of(units.plane_shear_si)
def _plane_shear_si(result, *, U0, P0, H, d, rho_s, phi, g):
    return units.plane_shear_si(result, U0, H, P0)


@_plane_shear_si.register
@_doc_of(units.nonlocal_plane_shear_si)
def _(result: NonlocalPlaneShearResult, *, U0, P0, H, d, rho_s, phi, g):
    return units.nonlocal_plane_shear_si(result, U0, H, P0)


@_plane_shear_si.register(transient.StartUpResult)
@_plane_shear_si.register(transient.StopResult)
@_doc_of(units.transient_si)
def _(result, *, U0, P0, H, d, rho_s, phi, g):
    # time unit rho U0 H / P0 with the bulk density of the transients, phi_max rho_s
    time = result.rheology.phi_max * rho_s * U0 * H / P0
    return units.transient_si(result, H, U0, time, pressure=P0)


@functools.singledispatch
@_doc_of(units.poiseuille_si)
def _poiseuille_si(result, *, K, P0, H, d, rho_s):
    return units.poiseuille_si(result, K, H, P0, rho_s)


@_poiseuille_si.register
@_doc_of(units.nonlocal_poiseuille_si)
def _(result: NonlocalPoiseuilleResult, *, K, P0, H, d, rho_s):
    return units.nonlocal_poiseuille_si(result, K, H, P0, rho_s)


@_poiseuille_si.register(transient.StartUpResult)
@_poiseuille_si.register(transient.StopResult)
@_doc_of(units.transient_si)
def _(result, *, K, P0, H, d, rho_s):
    velocity = units.channel_velocity_scale(K, H, rho_s)
    # time unit rho V H / P0, rho = phi_max rho_s
    time = result.rheology.phi_max * rho_s * velocity * H / P0
    return units.transient_si(result, H, velocity, time, pressure=P0)


@functools.singledispatch
@_doc_of(units.inclined_plane_si)
def _inclined_plane_si(result, *, theta, h, d, g, rho_s):
    return units.inclined_plane_si(result, h, g=g, rho_s=rho_s)  # local and nonlocal: same fields


@_inclined_plane_si.register(transient.StartUpResult)
@_inclined_plane_si.register(transient.StopResult)
@_doc_of(units.transient_si)
def _(result, *, theta, h, d, g, rho_s):
    # no pressure: its unit rho g h cos(theta) takes the slope after t = 0, not an SI input here
    return units.transient_si(result, h, units.incline_velocity_scale(h, g), math.sqrt(h / g))


def _inclined_plane_numbers(*, theta, h, d, g, rho_s):
    return units.incline_numbers(theta, h, d)


def _channel_numbers(*, K, P0, H, d, rho_s):
    return units.channel_numbers(K, P0, H, d, rho_s)


#: The registry: key -> Configuration (add a configuration here, see the module docstring).
CONFIGURATIONS: Mapping[str, Configuration] = {
    "plane_shear": Configuration(
        key="plane_shear",
        title="Plane shear",
        section="Sect. 4 of Tankeo, Richard & Canot (2013)",
        description=("Top plate at U0 under a normal stress P0 over a fixed bottom plate, with "
                     "gravity: the whole gap shears or a layer over a static bed."),
        numbers=(
            _Lambda("Λ = H/d: gap in grain diameters."),
            Quantity("alpha", "α", "α = U0/√(P0/ρs): plate velocity over the pressure velocity.",
                     "-", (0.0, 1e3), _OPEN_CLOSED, (1e-3, 1.0), "log", 0.158, 0.01),
            Quantity("epsilon", "ε", "ε = ρgd/P0: weight of one grain layer over the top "
                     "pressure (0: no gravity).", "-", (0.0, 1e3), (True, True), (1e-4, 1.0),
                     "log", 0.00736, 0.01),
        ),
        solve=plane_shear,
        si_quantities=(
            Quantity("U0", "U0", "Top-plate velocity", "m/s", (0.0, 1e3), _OPEN_CLOSED,
                     (1e-3, 10.0), "log", 0.1),
            _P0, _H, _D, _RHO_S,
            Quantity("phi", "Φ", "Packing fraction (bulk density ρ = Φ ρs)", "-", (0.0, 1.0),
                     _OPEN_CLOSED, (0.4, 0.74), "linear", 0.6),
            _G,
        ),
        to_numbers=units.shear_numbers,
        to_si=_plane_shear_si,
        marks=("static", "ill_posed"),
        regimes=("full", "localized"),
        y_label="y* = y/H",
        u_label="u* = u/U0",
        nonlocal_solve=nonlocal_plane_shear,
        nonlocal_numbers=(_A,),
        nonlocal_marks=_NONLOCAL_MARKS,
        start_up=transient.start_up_plane_shear,
        stop=transient.stop_plane_shear,
    ),
    "poiseuille": Configuration(
        key="poiseuille",
        title="Poiseuille (channel) flow",
        section="Sect. 5 of Tankeo, Richard & Canot (2013)",
        description=("Pressure-driven flow between two fixed walls, no gravity: sheared layers "
                     "at the walls around a rigid plug, or a static channel."),
        numbers=(
            _Lambda("Λ = H/d: channel width in grain diameters."),
            Quantity("beta", "β", "β = √(−K H / P0): dimensionless pressure gradient "
                     "(flow for √(2μs) < β < √(2μ₂)).", "-", (0.0, 100.0), _OPEN_CLOSED,
                     (0.6, 1.6), "linear", 1.0, 0.001),
        ),
        solve=poiseuille,
        si_quantities=(
            Quantity("K", "K", "Pressure gradient along the flow, K = dP/dx < 0", "Pa/m",
                     (-1e12, 0.0), (True, False), (-1e7, -1.0), "linear", -1.0e5),
            _P0, _H, _D, _RHO_S,
        ),
        to_numbers=_channel_numbers,
        to_si=_poiseuille_si,
        marks=("plug", "static", "ill_posed"),
        regimes=("sheared", "static"),
        y_label="y* = y/H",
        u_label="u* = u/√(−K H/ρs)",
        nonlocal_solve=nonlocal_poiseuille,
        nonlocal_numbers=(_A,),
        nonlocal_marks=_NONLOCAL_MARKS,
        start_up=transient.start_up_poiseuille,
        stop=transient.stop_poiseuille,
    ),
    "inclined_plane": Configuration(
        key="inclined_plane",
        title="Inclined plane",
        section="Steady uniform free-surface flow (Bagnold profile; GDR MiDi 2004)",
        description=("A layer of depth h flows down a rough plane inclined at θ: Bagnold "
                     "profile for μs < tan θ < μ₂, at rest below, accelerating above."),
        numbers=(
            _THETA,
            _Lambda("Λ = h/d: flowing depth in grain diameters."),
        ),
        solve=inclined_plane,
        si_quantities=(
            _THETA,
            Quantity("h", "h", "Depth of the flowing layer, normal to the plane", "m",
                     (0.0, 1e3), _OPEN_CLOSED, (1e-4, 1.0), "log", 0.01),
            _D, _G, _RHO_S,
        ),
        to_numbers=_inclined_plane_numbers,
        to_si=_inclined_plane_si,
        marks=("static", "ill_posed"),
        regimes=("flowing", "static"),
        y_label="z/h",
        u_label="u/√(g h)",
        nonlocal_solve=nonlocal_inclined_plane,
        nonlocal_numbers=(_A,),
        nonlocal_marks=_NONLOCAL_MARKS,
        start_up=transient.start_up_inclined_plane,
        stop=transient.stop_inclined_plane,
        stop_numbers=(
            Quantity("theta_stop", "θstop", "Slope after the drive is removed (θstop < θs: "
                     "the layer stops)", "deg", (0.0, 90.0), (False, False), (1.0, 20.0),
                     "linear", 15.0, 0.01),
        ),
    ),
}
