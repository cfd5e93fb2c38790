r"""The app's side of each flow configuration: one :class:`ConfigurationView` per registry key.

:data:`muI_core.CONFIGURATIONS` says what a configuration *is* (numbers, solver, SI
conversion, marks). :data:`VIEWS` adds, under the same key, what only the page needs:
the button label, the sentences of its status (:mod:`app.status`), an optional
reference curve beside the velocity profile, the slider whose flow window is painted
on its track, and the extra views (Bokeh panels of :mod:`app.extra_views`) shown
below the profiles. The explorer loops over both registries; it never branches on a
configuration's name.

Adding a configuration to the app = one entry here (plus, optionally, an extra view
class and its status functions); see the README's "Adding a flow configuration".

Examples
--------
>>> import muI_core as core
>>> set(VIEWS) == set(core.CONFIGURATIONS)
True
>>> VIEWS["inclined_plane"].window.number
'theta'
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping

import numpy as np

import muI_core as core
from app import nonlocal_status, status
from app.extra_views import RegimeMap
from app.nonlocal_views import NonlocalBetaView, NonlocalFlowRuleView

__all__ = ["FlowWindow", "ConfigurationView", "VIEWS"]


@dataclasses.dataclass(frozen=True)
class FlowWindow:
    """The range of one number in which a steady flow exists, painted on its slider.

    ``bounds(rheology) -> (lo, hi)`` (``hi`` may be ``inf``); ``title`` is the slider
    title with ``{lo}`` and ``{hi}`` placeholders (formatted strings).
    """

    number: str
    bounds: Callable[[core.Rheology], tuple[float, float]]
    title: str


def _no_reference(result, numbers, rheology) -> None:
    return None


def _bingham_velocity(result, numbers, rheology) -> np.ndarray:
    """The linearised-law (Bingham) channel profile on the result's grid."""
    linear = core.poiseuille(numbers["Lambda"], numbers["beta"], rheology.with_law("linear"),
                             n=result.y.size)
    return np.interp(result.y, linear.y, linear.u)


def _default_no_steady_state(err, numbers, rheology) -> str:
    return f"No steady state: {err}. (The plots show the last steady state.)"


@dataclasses.dataclass(frozen=True)
class ConfigurationView:
    """What the page needs of one configuration beyond its core entry (frozen).

    Attributes
    ----------
    label : str
        Text of its button (``"plane shear"``...).
    status : callable
        ``status(result, numbers, rheology) -> app.status.Status``.
    si_status : callable
        ``si_status(result, si_outputs, si_inputs) -> str``: the SI line (``<br>SI: ...``).
    no_steady_state : callable
        ``no_steady_state(error, numbers, rheology) -> str``: the message when the
        solver raises :class:`~muI_core.NoSteadyStateError`.
    region_labels : mapping
        Words written on a shaded region (``result.regions()`` name -> text), and under
        the key of a regime (``result.regime``) the words shown when nothing rests.
    reference : callable
        ``reference(result, numbers, rheology) -> ndarray or None``: a second velocity
        profile drawn dashed (the Bingham profile of the channel).
    reference_label : str
        Its legend and CSV column name.
    window : FlowWindow or None
        The number whose flow window is painted on its slider.
    extra_views : tuple of classes
        Panels shown below the profiles (:mod:`app.extra_views`), built once each.
    legend_locations : mapping
        Legend position in the velocity (``"u"``) and packing-fraction (``"phi"``) plots,
        where its profiles leave room.
    nonlocal_status : callable
        ``nonlocal_status(nonlocal_result, local_result, numbers, rheology) -> Status``:
        the sentences of the nonlocal model (:mod:`app.nonlocal_status`).
    nonlocal_si_status : callable
        ``nonlocal_si_status(nonlocal_result, si_outputs, si_inputs) -> str``: its SI line
        (``<br>SI (NGF): ...``, lengths in mm); :func:`app.nonlocal_status.no_si` by default.
    transient_sweep : str or None
        The number (a name of the entry's ``numbers``) that the plot of the start-up's
        ``time_to_steady`` sweeps (:mod:`app.transient_panel`); ``None``: no such plot.
    """

    label: str
    status: Callable[..., status.Status]
    si_status: Callable[..., str]
    no_steady_state: Callable[..., str] = _default_no_steady_state
    region_labels: Mapping[str, str] = dataclasses.field(default_factory=dict)
    reference: Callable[..., np.ndarray | None] = _no_reference
    reference_label: str = ""
    window: FlowWindow | None = None
    extra_views: tuple[type, ...] = ()
    legend_locations: Mapping[str, str] = dataclasses.field(
        default_factory=lambda: {"u": "bottom_right", "phi": "bottom_left"})
    # (before nonlocal_status: that field's name shadows the module in the class body)
    nonlocal_si_status: Callable[..., str] = nonlocal_status.no_si
    nonlocal_status: Callable[..., status.Status] = nonlocal_status.generic
    transient_sweep: str | None = None


#: The app registry: the same keys as :data:`muI_core.CONFIGURATIONS`.
VIEWS: Mapping[str, ConfigurationView] = {
    "plane_shear": ConfigurationView(
        label="plane shear",
        status=status.plane_shear,
        si_status=status.plane_shear_si,
        region_labels={"static": "static bed", "full": "whole gap sheared",
                       "creep": "creeping bed"},
        extra_views=(RegimeMap,),
        nonlocal_status=nonlocal_status.plane_shear,
        nonlocal_si_status=nonlocal_status.plane_shear_si,
        transient_sweep="Lambda",
    ),
    "poiseuille": ConfigurationView(
        label="Poiseuille",
        status=status.poiseuille,
        si_status=status.poiseuille_si,
        no_steady_state=status.poiseuille_no_steady_state,
        region_labels={"plug": "plug", "static": "static channel",
                       "creep": "creeping plug"},
        reference=_bingham_velocity,
        reference_label="linearised (Bingham)",
        window=FlowWindow("beta", core.poiseuille_beta_range,
                          "β = √(−KH/P0): flows in [√(2μs), √(2μ₂)) = [{lo}, {hi})"),
        extra_views=(NonlocalBetaView,),
        legend_locations={"u": "center_left", "phi": "center_left"},
        nonlocal_status=nonlocal_status.poiseuille,
        nonlocal_si_status=nonlocal_status.poiseuille_si,
        transient_sweep="beta",
    ),
    "inclined_plane": ConfigurationView(
        label="inclined plane",
        status=status.inclined_plane,
        si_status=status.inclined_plane_si,
        no_steady_state=status.inclined_plane_no_steady_state,
        region_labels={"static": "layer at rest", "flowing": "flowing layer",
                       "creep": "creeping"},
        window=FlowWindow("theta", core.inclined_plane_theta_range,
                          "θ [°]: flows in (θs, θ₂) = ({lo}°, {hi}°)"),
        extra_views=(NonlocalFlowRuleView,),
        legend_locations={"u": "bottom_right", "phi": "top_left"},
        nonlocal_status=nonlocal_status.inclined_plane,
        nonlocal_si_status=nonlocal_status.inclined_plane_si,
        transient_sweep="theta",
    ),
}
