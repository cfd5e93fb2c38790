r"""One solved state of the explorer: profiles, marks, words and its CSV file.

:func:`solve` runs any configuration of :data:`muI_core.CONFIGURATIONS` through its
registry entry (``solve``, ``to_si``) and its app entry in :data:`app.views.VIEWS`
(status sentences, reference curve), and returns a :class:`Solution`. It never
raises for input the widgets can produce: a refused or failed solve gives
``valid=False`` and a readable message.

Examples
--------
>>> sol = solve("inclined_plane", {"theta": 25.0, "Lambda": 20.0}, core.GLASS_BEADS)
>>> sol.regime, sol.status.startswith("**Flowing layer")
('flowing', True)
>>> solve("inclined_plane", {"theta": 35.0, "Lambda": 20.0}, core.GLASS_BEADS).message[:16]
'No steady state:'

In the nonlocal model (``model="nonlocal"``) the entry's ``nonlocal_solve`` is run beside
the local solver: the local result stays the reference (``result``), the nonlocal one is
``nonlocal_result``, its profiles are ``nonlocal_profile`` and its marks (``"creep"``...)
are the ones shown:

>>> sol = solve("plane_shear", {"Lambda": 20.0, "alpha": 0.158, "epsilon": 0.00736,
...                            "A": 0.48}, core.GLASS_BEADS, model="nonlocal")
>>> sol.regime, sorted(sol.regions())
('localized', ['creep', 'static'])
"""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import warnings

import numpy as np

import muI_core as core
from app import markup, status
from app.views import VIEWS

__all__ = ["PROFILE_POINTS", "PROFILE_COLUMNS", "NONLOCAL_COLUMNS", "Solution", "solve",
           "error_text"]

#: Number of grid points of every profile.
PROFILE_POINTS = 401

#: Columns of :attr:`Solution.profile` (what the profile figures plot).
PROFILE_COLUMNS = ("y", "u", "phi", "mu", "I", "u_linear", "phi_flagged")

#: Columns of :attr:`Solution.nonlocal_profile` (the nonlocal overlay and its log views),
#: on the nonlocal solver's own uniform grid; ``gamma_dot`` is ``|γ̇*|``.
NONLOCAL_COLUMNS = ("y", "u", "phi", "mu", "I", "gamma_dot")


def error_text(err: BaseException) -> str:
    """An exception in words for the page: the core's own message, else its type and text."""
    if isinstance(err, core.MuIError | ValueError):
        return str(err).rstrip(".")
    return f"the solver failed on these values ({type(err).__name__}: {err})"


@dataclasses.dataclass(frozen=True)
class Solution:
    """What the page shows for one state: arrays, marks, words.

    Attributes
    ----------
    configuration : str
        A key of :data:`muI_core.CONFIGURATIONS`.
    result : FlowResult or None
        None when no steady state exists or the input is invalid; the view then
        keeps the previous plots.
    profile : dict of ndarray or None
        Columns :data:`PROFILE_COLUMNS` (``u_linear``: the entry's reference velocity,
        e.g. the Bingham profile of the channel, NaN when it has none;
        ``phi_flagged``: Φ where it departs from Φmax by more than
        :data:`app.status.PHI_TOLERANCE`, else NaN).
    regime : str
        The shown model's ``regime`` (``nonlocal_result.regime`` in the nonlocal model),
        or ``"none"``.
    status : str
        The regime in words (plain text; ``**bold**`` and ``<br>`` kept by :attr:`status_html`).
    message : str
        A warning or error for the page ('' when all is well).
    severity : {"info", "warning", "danger"}
    si : dict or None
        SI outputs (the entry's ``to_si``) in SI mode.
    parameters : dict
        The inputs solved (:meth:`app.state.ExplorerState.parameters`).
    valid : bool
        False when the solver refuses the input (invalid rheology, a value the
        core rejects or fails on): a change leading there is refused as a whole.
        A state without a steady state is valid (the physics has no answer).
    model : {"local", "nonlocal"}
        The model shown (a ``kind`` of :meth:`muI_core.Configuration.solver`).
    nonlocal_result : FlowResult or None
        The nonlocal (NGF) result in the nonlocal model (``result`` is then the local
        reference), else None; :attr:`regime` and :meth:`regions` are then its own.
    nonlocal_profile : dict of ndarray or None
        Columns :data:`NONLOCAL_COLUMNS` of the nonlocal result (its own grid: the local
        one may hold extra nodes at yield points).
    nonlocal_si : dict or None
        Its SI outputs (the entry's ``to_si``) in SI mode.
    """

    configuration: str
    result: object | None
    profile: dict[str, np.ndarray] | None
    regime: str
    status: str
    message: str = ""
    severity: str = "info"
    si: dict | None = None
    parameters: dict[str, object] = dataclasses.field(default_factory=dict)
    valid: bool = True
    model: str = "local"
    nonlocal_result: object | None = None
    nonlocal_profile: dict[str, np.ndarray] | None = None
    nonlocal_si: dict | None = None

    @property
    def status_html(self) -> str:
        """:attr:`status` as HTML: text escaped, ``**bold**`` and ``<br>`` kept."""
        return markup.status_html(self.status)

    def regions(self) -> dict[str, np.ndarray]:
        """The shown model's named masks along :attr:`region_y` (``{}`` without a result).

        In the nonlocal model: the nonlocal result's, without ``"ill_posed"`` (that mask says
        where the *local* equations would be ill-posed at the NGF state; the status's note
        on the local profile stays).
        """
        if self.nonlocal_result is not None:
            return {name: mask for name, mask in self.nonlocal_result.regions().items()
                    if name != "ill_posed"}
        return {} if self.result is None else self.result.regions()

    @property
    def region_y(self) -> np.ndarray:
        """The grid of :meth:`regions` (the nonlocal solver's own in the nonlocal model)."""
        shown = self.nonlocal_profile if self.nonlocal_profile is not None else self.profile
        return shown["y"]

    def to_csv(self) -> str:
        """The plotted profile as CSV text, with the parameters as ``#`` comment lines.

        Columns: ``y*``, ``u*`` (scaled as the configuration's axes say, written in a
        comment line), ``Phi``, ``mu``, ``I``, the reference velocity if the
        configuration has one, then one 0/1 column per mark (``static``, ``plug``,
        ``ill_posed``...), and in SI mode ``y [m]`` and ``u [m/s]``. In the nonlocal
        model the NGF columns follow (``u*_nonlocal``, ``Phi_nonlocal``, ``mu_nonlocal``,
        ``I_nonlocal``, ``gamma_dot*_nonlocal``, its marks as ``nonlocal_creep``...,
        and in SI mode ``u_nonlocal [m/s]``) on their own grid ``y*_nonlocal``: the
        shorter of the two tables ends in empty cells.
        """
        buf = io.StringIO()
        for key, value in self.parameters.items():
            buf.write(f"# {key} = {value}\n")
        if self.profile is None:
            buf.write("# no profile: " + self.message.replace("\n", " ") + "\n")
            return buf.getvalue()
        entry = core.CONFIGURATIONS[self.configuration]
        buf.write(f"# y* = {entry.y_label}, u* = {entry.u_label}\n")
        columns = {
            "y*": self.profile["y"],
            "u*": self.profile["u"],
            "Phi": self.profile["phi"],
            "mu": self.profile["mu"],
            "I": self.profile["I"],
        }
        label = VIEWS[self.configuration].reference_label
        if label and np.isfinite(self.profile["u_linear"]).any():
            columns["u*_linearised"] = self.profile["u_linear"]
        columns.update({name: mask.astype(float)
                        for name, mask in self.result.regions().items()})
        if self.si is not None:
            columns["y [m]"] = self.si["y"]
            columns["u [m/s]"] = self.si["u"]
        if self.nonlocal_result is not None:
            columns.update(_nonlocal_columns(self.nonlocal_result, self.nonlocal_profile,
                                             self.nonlocal_si))
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(columns)
        for row in itertools.zip_longest(*columns.values(), fillvalue=None):
            writer.writerow(["" if v is None else repr(float(v)) for v in row])
        return buf.getvalue()


def _nonlocal_columns(result, profile, si) -> dict[str, np.ndarray]:
    """The CSV columns of the nonlocal result (after the local ones)."""
    columns = {"y*_nonlocal": profile["y"], "u*_nonlocal": profile["u"],
               "Phi_nonlocal": profile["phi"], "mu_nonlocal": profile["mu"],
               "I_nonlocal": profile["I"],
               "gamma_dot*_nonlocal": profile["gamma_dot"]}
    columns.update({f"nonlocal_{name}": mask.astype(float)
                    for name, mask in result.regions().items()})
    if si is not None:
        columns["u_nonlocal [m/s]"] = si["u"]
    return columns


def _failed(configuration: str, message: str, parameters: dict, valid: bool) -> Solution:
    return Solution(configuration, None, None, "none", "", severity="danger", message=message,
                    parameters=parameters, valid=valid)


def solve(configuration: str, numbers: dict[str, float], rheology: core.Rheology | Exception,
          si_inputs: dict[str, float] | None = None, parameters: dict | None = None, *,
          model: str = "local", form: str = next(iter(core.NGF_FORMS))) -> Solution:
    """Solve ``configuration`` at ``numbers``; never raises.

    Parameters
    ----------
    configuration : str
        A key of :data:`muI_core.CONFIGURATIONS` (and of :data:`app.views.VIEWS`).
    numbers : dict
        Its dimensionless numbers by name, and those of the model (``A``); extra names
        are ignored.
    rheology : Rheology or Exception
        The rheology, or the error that building it raised (reported as invalid).
    si_inputs : dict, optional
        Its SI inputs by name: the SI outputs and the SI line are added.
    parameters : dict, optional
        Every input of the state, kept for the CSV header.
    model : {"local", "nonlocal"}, optional
        ``"nonlocal"`` also runs the entry's nonlocal solver (``Configuration.solver``), with
        the NGF ``form``; a failure of either solver refuses the state (``valid=False``).
    """
    parameters = parameters or {}
    if isinstance(rheology, Exception):
        return _failed(configuration, f"Invalid rheology: {rheology}.", parameters, False)
    entry, view = core.CONFIGURATIONS[configuration], VIEWS[configuration]
    own = {q.name: float(numbers[q.name]) for q in entry.numbers}
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        try:
            sol = _solve(configuration, entry, view, own, rheology, si_inputs, parameters)
            if model != "local":
                sol = _with_model(sol, entry, view, model, form, numbers, rheology, si_inputs)
        except core.NoSteadyStateError as err:
            return _failed(configuration, view.no_steady_state(err, own, rheology), parameters,
                           True)
        except Exception as err:  # shown on the page; the change is refused
            return _failed(configuration, f"Invalid input: {error_text(err)}.", parameters,
                           False)
    profiles = [(sol.profile, ("y", "u", "phi", "mu", "I"))]
    if sol.nonlocal_profile is not None:
        profiles.append((sol.nonlocal_profile, NONLOCAL_COLUMNS))
    if not all(np.all(np.isfinite(p[k])) for p, names in profiles for k in names):
        return _failed(configuration, "the solver returned non-finite values for these inputs",
                       parameters, False)
    return sol


def _solve(key, entry, view, numbers, rheology, si_inputs, parameters) -> Solution:
    r = entry.solve(**numbers, rheology=rheology, n=PROFILE_POINTS)
    reference = view.reference(r, numbers, rheology)
    profile = {"y": r.y, "u": r.u, "phi": r.phi, "mu": r.mu, "I": r.I,
               "u_linear": np.full_like(r.y, np.nan) if reference is None else reference,
               "phi_flagged": status.flag_phi(r.phi, rheology.phi_max)}
    words = view.status(r, numbers, rheology)
    text, si = words.text, None
    if si_inputs is not None:
        si = entry.to_si(r, **si_inputs)
        text += view.si_status(r, si, si_inputs)
    text += status.phi_note(r.y, r.phi, rheology.phi_max)
    text += status.ill_posed_note(r)
    return Solution(key, r, profile, r.regime, text, message=words.message,
                    severity=words.severity, parameters=parameters, si=si)


def _with_model(sol: Solution, entry, view, model, form, numbers, rheology, si_inputs
                ) -> Solution:
    """``sol`` (the local solution) with the ``model``'s result beside it, and its words."""
    solver = entry.solver(model)
    if solver is None:
        return dataclasses.replace(sol, message=f"{entry.title} has no {model} model here: "
                                   "the local μ(I) profile is shown.", severity="warning")
    inputs = {q.name: float(numbers[q.name]) for q in entry.inputs(model)}
    r, nr = sol.result, solver(**inputs, rheology=rheology, form=form, n=PROFILE_POINTS)
    profile = {"y": nr.y, "u": nr.u, "phi": nr.phi, "mu": nr.mu, "I": nr.I,
               "gamma_dot": np.abs(nr.gamma_dot)}
    words = view.nonlocal_status(nr, r, inputs, rheology)
    si = None if si_inputs is None else entry.to_si(nr, **si_inputs)
    si_words = "" if si is None else view.nonlocal_si_status(nr, si, si_inputs)
    return dataclasses.replace(
        sol, model=model, nonlocal_result=nr, nonlocal_profile=profile, nonlocal_si=si,
        regime=nr.regime,
        status=sol.status.replace(status.ill_posed_note(r),
                                  status.ill_posed_note(r, reference=True))
        + words.text + si_words,
        message=words.message or sol.message,
        severity=words.severity if words.message else sol.severity)
