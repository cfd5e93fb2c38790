r"""All state of the explorer, as ``param.Parameterized`` classes (no Panel).

The classes only hold and validate numbers; :mod:`app.solution` solves them through the
registries (:data:`muI_core.CONFIGURATIONS`, :data:`app.views.VIEWS`) and the page in
:mod:`app.explorer` is a view over them. The parameters are built from the registry:
every dimensionless number and SI quantity of every configuration is one parameter
(a name shared by several configurations, such as ``Lambda`` or ``d``, is one slot).
Every parameter carries

* ``bounds``: the physically valid domain (param refuses values outside it), and
* ``softbounds``: the range the slider covers (the paper's figures).

:meth:`ExplorerState.solve` turns the current state into a :class:`~app.solution.Solution`:
the arrays to plot, the regime in words and, for impossible combinations, a readable
message. It never raises for input the widgets can produce. :meth:`ExplorerState.commit`
applies every change a user makes as one transaction, all or nothing.

Examples
--------
>>> state = ExplorerState()
>>> state.numbers.Lambda = 5.0
>>> state.solve().regime
'full'
>>> state.numbers.Lambda = 40.0
>>> state.solve().regime
'localized'
>>> state.apply_query({"alpha": "banana"})[0].startswith('URL parameter "alpha=banana"')
True
>>> state.commit((state, "configuration", "inclined_plane"), (state.numbers, "theta", 18.0))
''
>>> state.solve().regime
'static'
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Mapping
from urllib.parse import parse_qs

import param

import muI_core as core
from app import markup
from app.solution import PROFILE_POINTS, Solution, error_text, solve
from app.status import LAMBDA_CONTINUUM_MIN, PHI_CONTINUUM_MIN, PHI_TOLERANCE
from app.views import VIEWS

__all__ = [
    "PHI_TOLERANCE",
    "PHI_CONTINUUM_MIN",
    "LAMBDA_CONTINUUM_MIN",
    "PROFILE_POINTS",
    "CONFIGURATION_CHOICES",
    "parse_query_string",
    "checked_value",
    "PRESETS",
    "RheologyParameters",
    "FlowNumbers",
    "PhysicalUnits",
    "ExplorerState",
    "Solution",
]

#: Tangent of the largest friction angle the app accepts (mu_s, mu_2 <= 5).
MU_MAX = 5.0
THETA_MAX = core.friction_angle(MU_MAX)

#: Query strings with more fields than this are not read at all.
MAX_QUERY_FIELDS = 200

GLASS_BEADS_NAME = "Glass beads (Jop et al. 2005)"

#: Material presets: friction coefficients, I0 and dilatancy law.
PRESETS: dict[str, dict[str, float]] = {
    GLASS_BEADS_NAME: {
        "mu_s": core.GLASS_BEADS.mu_s,
        "mu_2": core.GLASS_BEADS.mu_2,
        "I0": core.GLASS_BEADS.I0,
        "phi_max": core.GLASS_BEADS.phi_max,
        "zeta": core.GLASS_BEADS.zeta,
    },
}
CUSTOM = "custom"

#: Button label -> configuration key, in the registry's order.
CONFIGURATION_CHOICES = {VIEWS[key].label: key for key in core.CONFIGURATIONS}
LAWS = {"full (Eq. 3)": "full", "linearised (Eq. 4)": "linear"}
UNIT_MODES = {"dimensionless": "dimensionless", "SI": "si"}
#: Button label -> steady model (a ``kind`` of ``Configuration.solver``).
MODELS = {"local μ(I)": "local", "nonlocal (NGF)": "nonlocal"}
#: Button label -> steady form of the NGF fluidity equation (``muI_core.NGF_FORMS``).
NGF_FORM_CHOICES = list(core.NGF_FORMS)


def _fmt(x: float, digits: int = 3) -> str:
    """Number with ``digits`` significant figures, ``∞`` for infinity."""
    if math.isinf(x):
        return "∞"
    return f"{x:.{digits}g}"


def _shown(value: object) -> str:
    """A value as messages show it: numbers with 4 significant figures, text as is."""
    if isinstance(value, float) and math.isfinite(value):
        return _fmt(value, 4)
    return str(value)


def checked_value(p: param.Parameter, raw: object) -> object:
    """``raw`` (typed, clicked or from the URL) as a value of parameter ``p``, or ``ValueError``.

    A number must be a finite ``int``/``float`` or a string that ``float()``
    reads as one: booleans, NaN, infinities, ``1e999``, empty strings, lists
    and objects are refused (JSON-like decoding of the URL is never used). A
    selector takes one of its values, as a string. Bounds are checked by ``p``
    itself when the value is set.

    >>> checked_value(FlowNumbers.param.Lambda, " 30 ")
    30.0
    >>> checked_value(FlowNumbers.param.Lambda, "true")
    Traceback (most recent call last):
    ...
    ValueError: 'true' is not a finite number
    """
    if isinstance(p, param.Number):
        if isinstance(raw, bool) or not isinstance(raw, str | int | float):
            raise ValueError(f"{markup.shorten(repr(raw))} is not a finite number")
        try:
            value = float(raw)
        except (ValueError, OverflowError):
            value = math.nan
        if not math.isfinite(value) or (isinstance(raw, str) and raw.strip().lower()
                                        in ("nan", "inf", "+inf", "-inf", "infinity")):
            raise ValueError(f"{markup.shorten(repr(raw))} is not a finite number")
        return value
    if isinstance(p, param.Selector):
        if not isinstance(raw, str) or raw not in p.get_range().values():
            raise ValueError(f"{markup.shorten(repr(raw))} is not one of the choices")
        return raw
    return raw


def parse_query_string(search: str) -> dict[str, list[str]]:
    """A URL query string (``"?a=1&b=x"``) as ``{name: [values...]}``, every value a string.

    Blank values are kept (and refused later as not a number); a query with more
    than :data:`MAX_QUERY_FIELDS` fields gives ``ValueError``.

    >>> parse_query_string("?Lambda=30&x=&Lambda=31")
    {'Lambda': ['30', '31'], 'x': ['']}
    """
    return parse_qs(search.lstrip("?"), keep_blank_values=True,
                    max_num_fields=MAX_QUERY_FIELDS)


class RheologyParameters(param.Parameterized):
    r"""The :math:`\mu(I)` law and the dilatancy law :math:`\Phi = \Phi_{max} - \zeta I`.

    Friction can be set either as coefficients (``mu_s``, ``mu_2``) or as angles
    (``theta_s``, ``theta_2``, degrees); the two stay in sync. ``preset`` loads a
    material and turns to ``"custom"`` as soon as a value is edited.
    """

    preset = param.Selector(default=GLASS_BEADS_NAME, objects=[*PRESETS, CUSTOM],
                            doc="Material preset.")
    law = param.Selector(default="full", objects=LAWS,
                         doc="Friction law: full (bounded by mu_2) or linearised (Bingham-like).")
    mu_s = param.Number(default=PRESETS[GLASS_BEADS_NAME]["mu_s"], bounds=(0, MU_MAX),
                        inclusive_bounds=(False, True), softbounds=(0.05, 1.5), step=0.001,
                        doc="Static friction coefficient mu_s = tan(theta_s), the yield threshold.")
    mu_2 = param.Number(default=PRESETS[GLASS_BEADS_NAME]["mu_2"], bounds=(0, MU_MAX),
                        inclusive_bounds=(False, True), softbounds=(0.05, 1.5), step=0.001,
                        doc="Limiting friction coefficient mu_2 (I -> infinity), mu_2 > mu_s.")
    theta_s = param.Number(default=core.GLASS_BEADS.theta_s, bounds=(0, THETA_MAX),
                           inclusive_bounds=(False, True), softbounds=(5, 60), step=0.01,
                           doc="Static friction angle θs = atan(μs) [deg], up to atan(5).")
    theta_2 = param.Number(default=core.GLASS_BEADS.theta_2, bounds=(0, THETA_MAX),
                           inclusive_bounds=(False, True), softbounds=(5, 60), step=0.01,
                           doc="Limiting friction angle θ₂ = atan(μ₂) [deg], up to atan(5).")
    I0 = param.Number(default=PRESETS[GLASS_BEADS_NAME]["I0"], bounds=(0, 100),
                      inclusive_bounds=(False, True), softbounds=(0.01, 1.0), step=0.001,
                      doc="Inertial-number scale I0 of the mu(I) law.")
    phi_max = param.Number(default=PRESETS[GLASS_BEADS_NAME]["phi_max"], bounds=(0, 1),
                           inclusive_bounds=(False, True), softbounds=(0.4, 0.74), step=0.001,
                           doc="Packing fraction at rest Phi_max.")
    zeta = param.Number(default=PRESETS[GLASS_BEADS_NAME]["zeta"], bounds=(0, 10),
                        softbounds=(0.0, 1.0), step=0.01,
                        doc="Dilatancy slope zeta of Phi = Phi_max - zeta I (Eq. 5).")

    #: Parameters written to the URL (the angles and the preset are derived).
    url_parameters = ("law", "mu_s", "mu_2", "I0", "phi_max", "zeta")

    def __init__(self, **params):
        self._syncing = False
        super().__init__(**params)
        self._sync_angles_from_mu()
        self._update_preset_name()

    def rheology(self) -> core.Rheology:
        """The validated :class:`muI_core.Rheology`; raises ``ParameterError`` (mu_2 <= mu_s...)."""
        return core.Rheology(self.mu_s, self.mu_2, self.I0, phi_max=self.phi_max,
                             zeta=self.zeta, law=self.law)

    @param.depends("preset", watch=True)
    def _load_preset(self) -> None:
        if self._syncing or self.preset not in PRESETS:
            return
        self.param.update(**PRESETS[self.preset])

    @param.depends("mu_s", "mu_2", watch=True)
    def _sync_angles_from_mu(self) -> None:
        if self._syncing:
            return
        self._syncing = True
        try:
            self.param.update(theta_s=core.friction_angle(self.mu_s),
                              theta_2=core.friction_angle(self.mu_2))
        finally:
            self._syncing = False

    @param.depends("theta_s", "theta_2", watch=True)
    def _sync_mu_from_angles(self) -> None:
        if self._syncing:
            return
        mu_s = core.friction_coefficient(self.theta_s)
        mu_2 = core.friction_coefficient(self.theta_2)
        self._syncing = True
        try:
            # The angles are bounded by atan(MU_MAX): min() only absorbs the rounding of tan.
            self.param.update(mu_s=min(mu_s, MU_MAX), mu_2=min(mu_2, MU_MAX))
        finally:
            self._syncing = False
        self._update_preset_name()

    @param.depends("mu_s", "mu_2", "I0", "phi_max", "zeta", watch=True)
    def _update_preset_name(self) -> None:
        values = {k: getattr(self, k) for k in ("mu_s", "mu_2", "I0", "phi_max", "zeta")}
        name = next((n for n, p in PRESETS.items()
                     if all(math.isclose(values[k], v, rel_tol=1e-9) for k, v in p.items())),
                    CUSTOM)
        if name != self.preset:
            self._syncing = True
            try:
                self.preset = name
            finally:
                self._syncing = False



def _parameter(q: core.Quantity) -> param.Number:
    """The ``param.Number`` of a registry :class:`~muI_core.Quantity` (same bounds, default)."""
    doc = q.description if q.unit == "-" else f"{q.description} [{q.unit}]."
    return param.Number(default=q.default, bounds=q.bounds, inclusive_bounds=q.inclusive_bounds,
                        softbounds=q.softbounds, step=q.step, doc=doc)


def _slots(groups: str, skip: set[str] = frozenset()) -> dict[str, core.Quantity]:
    """Each quantity of ``Configuration.<groups>`` over the registry, once per name."""
    out: dict[str, core.Quantity] = {}
    for entry in core.CONFIGURATIONS.values():
        for q in getattr(entry, groups):
            if q.name not in skip:
                out.setdefault(q.name, q)
    return out


_NUMBERS = _slots("numbers")
#: The nonlocal model's extra inputs (the amplitude A), numbers of every configuration.
_NONLOCAL = _slots("nonlocal_numbers", skip=set(_NUMBERS))
#: An SI quantity that is also a number (the slope in degrees) is the number's slot.
_SI = _slots("si_quantities", skip=set(_NUMBERS))


class FlowNumbers(param.Parameterized):
    r"""The dimensionless numbers of every configuration, one parameter per registry name.

    Built from :data:`muI_core.CONFIGURATIONS` (``Configuration.numbers``): ``Lambda``
    (= H/d or h/d) is shared; ``alpha`` and ``epsilon`` set plane shear, ``beta`` the
    Poiseuille channel, ``theta`` the inclined plane. Defaults: the paper's Sect. 4.3
    example (glass beads, d = 0.5 mm, P0 = 1 kPa, U0 = 0.1 m/s, H = 1 cm).
    """

    url_parameters = (*_NUMBERS, *_NONLOCAL)


class PhysicalUnits(param.Parameterized):
    """Dimensional (SI) inputs of every configuration; in SI mode they set the numbers.

    Built from :data:`muI_core.CONFIGURATIONS` (``Configuration.si_quantities``; the
    slope θ is the number's own slot). Defaults reproduce :class:`FlowNumbers`'
    defaults (Λ = 20, α ≈ 0.158, ε ≈ 0.00736, β = 1).
    """

    url_parameters = tuple(_SI)

    def shear_numbers(self) -> core.ShearNumbers:
        """Λ, α, ε of these SI inputs (``muI_core.shear_numbers``)."""
        return core.shear_numbers(self.U0, self.P0, self.H, self.d, self.rho_s,
                                  phi=self.phi, g=self.g)

    def channel_numbers(self) -> core.ChannelNumbers:
        """Λ, β of these SI inputs (``muI_core.channel_numbers``)."""
        return core.channel_numbers(self.K, self.P0, self.H, self.d, self.rho_s)


for _cls, _quantities in ((FlowNumbers, {**_NUMBERS, **_NONLOCAL}), (PhysicalUnits, _SI)):
    for _name, _q in _quantities.items():
        _cls.param.add_parameter(_name, _parameter(_q))


class ExplorerState(param.Parameterized):
    """The whole state of the explorer: configuration, numbers, rheology, units.

    Sub-objects are created once and edited in place (``reset`` restores their
    defaults), so widgets bound to them stay bound.

    Every change a user makes goes through :meth:`commit` (typed values, map
    clicks, presets, switches), :meth:`apply_query` (the URL) or :meth:`reset`:
    each applies all or nothing. The new values are set, the SI inputs converted,
    the rheology built and the state solved; if any of that fails, every value is
    put back and :attr:`refusal` says why. Views redraw once per change, when
    :attr:`revision` moves (they skip the intermediate states, see
    :attr:`in_transaction`).
    """

    configuration = param.Selector(default=next(iter(core.CONFIGURATIONS)),
                                   objects=CONFIGURATION_CHOICES,
                                   doc="The flow configuration (a key of muI_core.CONFIGURATIONS).")
    units = param.Selector(default="dimensionless", objects=UNIT_MODES,
                           doc="Enter dimensionless numbers, or SI quantities that set them.")
    rheology = param.ClassSelector(class_=RheologyParameters, doc="mu(I) and dilatancy laws.")
    numbers = param.ClassSelector(class_=FlowNumbers, doc="Dimensionless numbers.")
    si = param.ClassSelector(class_=PhysicalUnits, doc="SI inputs.")
    revision = param.Integer(default=0, doc="Counts the changes applied or refused as a whole.")
    refusal = param.String(default="", doc="Why the last change was refused ('' if it applied).")
    model = param.Selector(default="local", objects=MODELS,
                           doc="Steady model: local mu(I), or nonlocal granular fluidity (NGF).")
    form = param.Selector(default=next(iter(core.NGF_FORMS)), objects=NGF_FORM_CHOICES,
                          doc="Steady form of the NGF fluidity equation (muI_core.NGF_FORMS).")

    url_parameters = ("configuration", "units", "model", "form")

    def __init__(self, **params):
        params.setdefault("rheology", RheologyParameters())
        params.setdefault("numbers", FlowNumbers())
        params.setdefault("si", PhysicalUnits())
        self._depth = 0
        # The inputs and their solution, read once per change (forgotten by _forget).
        self._inputs: dict[str, object] | None = None
        self._solved: Solution | None = None
        super().__init__(**params)
        for obj, names in self.synced_objects():
            obj.param.watch(self._forget, list(names))
        self.si.param.watch(self._apply_si, list(PhysicalUnits.url_parameters))
        self.param.watch(self._apply_si, ["units", "configuration"])
        self._apply_si()

    @property
    def in_transaction(self) -> bool:
        """True while a change is being applied (its intermediate states are not shown)."""
        return self._depth > 0

    # ------------------------------------------------------------------ SI mode
    def si_inputs(self, configuration: str | None = None) -> dict[str, float]:
        """The SI inputs of ``configuration`` (default: the current one) by name.

        A quantity that is also a number (the slope θ) is read from :attr:`numbers`.
        """
        entry = core.CONFIGURATIONS[configuration or self.configuration]
        return {q.name: getattr(self.si if q.name in _SI else self.numbers, q.name)
                for q in entry.si_quantities}

    def _si_numbers(self) -> dict[str, float]:
        """The numbers the SI inputs give, checked against the numbers' bounds (raises).

        Every configuration converts its own SI inputs; the current one goes last, so
        that its numbers win where configurations share one (Λ = H/d or h/d), and only
        its failures raise (another configuration's numbers then keep their values).
        """
        keys = [k for k in core.CONFIGURATIONS if k != self.configuration]
        values: dict[str, float] = {}
        for key in [*keys, self.configuration]:
            try:
                converted = core.CONFIGURATIONS[key].to_numbers(**self.si_inputs(key))._asdict()
                for name, value in converted.items():
                    if not _NUMBERS[name].contains(value):
                        p = FlowNumbers.param[name]
                        raise core.ParameterError(
                            name, value, f"these SI inputs give {name} = {_fmt(value, 4)}, "
                            f"outside ({p.bounds[0]:g}, {p.bounds[1]:g}) where the sliders' "
                            "numbers live")
            except ValueError:
                if key == self.configuration:
                    raise
                continue
            values.update(converted)
        return values

    def _apply_si(self, *events) -> None:
        """In SI mode, set the dimensionless numbers from the SI inputs.

        Inside a change (:meth:`commit`) the conversion waits for the change's end.
        A direct assignment whose SI inputs cannot be converted is undone and
        raises ``ValueError``: the SI inputs and the numbers never disagree.
        """
        if self.units != "si" or self._depth:
            return
        try:
            values = self._si_numbers()
        except ValueError:
            with self._quiet():
                for event in events:
                    setattr(event.obj, event.name, event.old)
            raise
        self.numbers.param.update(**values)

    def set_map_point(self, alpha: float, epsilon: float) -> str:
        """Pick (α, ε), e.g. from a click on the regime map; return a refusal or ''.

        In SI mode the SI inputs are changed instead: P0 from ε (ρs, Φ, g, d
        kept), then U0 from α (one change: both or neither).
        """
        if not (alpha > 0 and epsilon > 0 and math.isfinite(alpha) and math.isfinite(epsilon)):
            return ""
        if self.units == "si":
            s = self.si
            P0 = s.phi * s.rho_s * s.g * s.d / epsilon if s.g > 0 else s.P0
            return self.commit((s, "P0", P0), (s, "U0", alpha * math.sqrt(P0 / s.rho_s)))
        return self.commit((self.numbers, "alpha", alpha), (self.numbers, "epsilon", epsilon))

    # --------------------------------------------------------------- changes
    @contextlib.contextmanager
    def _quiet(self):
        self._depth += 1
        try:
            yield
        finally:
            self._depth -= 1

    def _problem(self) -> str:
        """Why the current values cannot be shown ('' if they can): conversion, rheology, solve."""
        try:
            if self.units == "si":
                self.numbers.param.update(**self._si_numbers())
            sol = self.solve()
        except Exception as err:  # any failure refuses the change
            return error_text(err)
        return "" if sol.valid else sol.message

    def _transact(self, apply: Callable[[], None]) -> str:
        """Run ``apply`` then check the state; on any failure restore it. Return the reason."""
        before = self.snapshot()
        with self._quiet():
            try:
                apply()
                problem = self._problem()
            except Exception as err:  # a bad value refuses the change
                problem = error_text(err)
            if problem:
                self.restore(before)
        return problem

    def commit(self, *changes: tuple[param.Parameterized, str, object]) -> str:
        """Apply ``changes`` — ``(owner, name, value)`` triples — as one change, all or nothing.

        Values are checked as URL values are (:func:`checked_value`: no booleans,
        no NaN or infinity, within bounds), then the whole state must convert and
        solve (a state without a steady state is shown, not refused).

        Returns
        -------
        str
            '' when applied; otherwise the reason, naming the changed parameters
            and the values kept (also in :attr:`refusal`). The state is then
            exactly as before.
        """
        def apply():
            for obj, name, value in changes:
                setattr(obj, name, checked_value(obj.param[name], value))

        problem = self._transact(apply)
        if problem:
            tried = ", ".join(f"{n} = {markup.shorten(_shown(v))}" for _, n, v in changes)
            kept = ", ".join(f"{n} = {_shown(getattr(o, n))}" for o, n, _ in changes)
            problem = f"{tried} refused: {problem.rstrip('.')}. Kept {kept}."
        self.param.update(refusal=problem, revision=self.revision + 1)
        return problem

    # ------------------------------------------------------------- URL & reset
    def synced_objects(self) -> list[tuple[param.Parameterized, tuple[str, ...]]]:
        """Each object with the parameters the URL query string holds (all distinct names)."""
        return [(self, self.url_parameters),
                (self.rheology, RheologyParameters.url_parameters),
                (self.numbers, FlowNumbers.url_parameters),
                (self.si, PhysicalUnits.url_parameters)]

    def apply_query(self, query: Mapping[str, object], *, from_defaults: bool = False
                    ) -> list[str]:
        """Apply URL query parameters as one change; return a readable message for each rejected.

        ``query`` maps names to values (strings, or lists of strings as
        :func:`parse_query_string` gives). Values that do not parse, lie outside
        their bounds, or are given twice with different values are skipped (the
        current value stays). Then the state as a whole must convert and solve:
        if not, the URL's rheology falls back to the default material, then its
        SI inputs to their defaults, then the whole state to what it was.
        ``from_defaults`` starts from the defaults (browser Back/Forward). Never
        raises.
        """
        messages: list[str] = []
        owners = {name: obj for obj, names in self.synced_objects() for name in names}
        unknown = [key for key in query if key not in owners]
        for key in unknown[:markup.MAX_REPORTED]:
            messages.append(f'URL parameter "{markup.shorten(key)}" is unknown and was ignored.')
        if len(unknown) > markup.MAX_REPORTED:
            messages.append(f"{len(unknown) - markup.MAX_REPORTED} more unknown URL parameters "
                            "were ignored.")
        before = self.snapshot()
        with self._quiet():
            if from_defaults:
                self._set_defaults(keep_configuration=False)
            # SI inputs last: in SI mode they override the dimensionless numbers.
            for obj, names in self.synced_objects():
                for name in names:
                    if name in query:
                        problem = self._apply_url_value(obj, name, query[name])
                        if problem:
                            messages.append(problem)
            fallbacks = [
                (RheologyParameters.url_parameters, self.rheology,
                 "URL rheology rejected ({}); the default material is used."),
                (PhysicalUnits.url_parameters, self.si,
                 "URL SI inputs rejected ({}); their defaults are used."),
            ]
            problem = self._problem()
            for names, obj, text in fallbacks:
                if not problem:
                    break
                messages.append(text.format(problem))
                obj.param.update(**{n: obj.param[n].default for n in names})
                problem = self._problem()
            if problem:
                messages.append(f"The URL's values rejected together ({problem}); "
                                "the previous state is kept.")
                self.restore(before)
        self.param.update(refusal="", revision=self.revision + 1)
        return messages

    def _apply_url_value(self, obj: param.Parameterized, name: str, raw: object) -> str:
        """Set one URL value; '' or the message saying why it was ignored."""
        if isinstance(raw, list | tuple):
            if len(set(map(str, raw))) > 1:
                return (f'URL parameter "{name}" was ignored: given {len(raw)} times with '
                        f"different values; kept {name} = {_shown(getattr(obj, name))}.")
            raw = raw[-1] if raw else ""
        try:
            setattr(obj, name, checked_value(obj.param[name], raw))
        except ValueError:
            return self._rejected(name, raw, obj)
        return ""

    @staticmethod
    def _rejected(name: str, raw: object, obj: param.Parameterized) -> str:
        p = obj.param[name]
        if isinstance(p, param.Selector):
            valid = "one of " + ", ".join(f'"{v}"' for v in p.get_range().values())
        else:
            lo, hi = p.bounds
            inc = getattr(p, "inclusive_bounds", (True, True))
            valid = (f"a number {'≥' if inc[0] else '>'} {lo:g}" if lo is not None else "a number")
            if hi is not None:
                valid += f" and {'≤' if inc[1] else '<'} {hi:g}"
        return (f'URL parameter "{name}={markup.shorten(raw)}" was ignored: expected {valid}; '
                f"kept {name} = {_shown(getattr(obj, name))}.")

    def query(self) -> dict[str, str]:
        """The URL query of the current state (strings, as ``pn.state.location`` writes them)."""
        out = {}
        for obj, names in self.synced_objects():
            for n in names:
                v = getattr(obj, n)
                out[n] = v if isinstance(v, str) else repr(float(v))
        return out

    def snapshot(self) -> list[tuple[param.Parameterized, dict[str, object]]]:
        """The values of every URL parameter, for :meth:`restore`."""
        inputs = self._read_inputs()
        return [(obj, {n: inputs[n] for n in names}) for obj, names in self.synced_objects()]

    def restore(self, snapshot: list[tuple[param.Parameterized, dict[str, object]]]) -> None:
        """Set back the values of a :meth:`snapshot` (only those that differ), as one change."""
        with self._quiet():
            for obj, values in snapshot:
                changed = {k: v for k, v in values.items() if getattr(obj, k) != v}
                if changed:
                    obj.param.update(**changed)
        if not self._depth:
            self.revision += 1

    def _set_defaults(self, *, keep_configuration: bool) -> None:
        for obj, names in self.synced_objects():
            keep = {"configuration"} if (obj is self and keep_configuration) else set()
            obj.param.update(**{n: obj.param[n].default for n in names if n not in keep})

    def reset(self) -> None:
        """Restore every default (the configuration is kept) and forget the last refusal."""
        problem = self._transact(lambda: self._set_defaults(keep_configuration=True))
        self.param.update(refusal=problem, revision=self.revision + 1)

    # ----------------------------------------------------------------- solving
    def _forget(self, *events) -> None:
        """An input changed: the inputs and the solution read before are stale."""
        self._inputs = self._solved = None

    def _read_inputs(self) -> dict[str, object]:
        """Every input by name, read once after each change (the URL parameters' names)."""
        if self._inputs is None:
            self._inputs = {n: getattr(obj, n) for obj, names in self.synced_objects()
                            for n in names}
        return self._inputs

    def parameters(self) -> dict[str, object]:
        """Every input as a flat ``name -> value`` mapping (CSV header, tests)."""
        return dict(self._read_inputs())

    def solve(self) -> Solution:
        """Solve the current configuration (:func:`app.solution.solve`); never raises.

        Input the solver refuses or fails on gives a Solution with ``valid=False``
        and a readable message (never a traceback, never NaN in the profile). The
        solution is kept until an input changes: a change is solved once, to check it,
        and shown from that same solution.
        """
        if self._solved is not None:
            return self._solved
        params = self.parameters()
        try:
            rheology = self.rheology.rheology()
        except core.MuIError as err:
            rheology = err
        numbers = {name: params[name] for name in FlowNumbers.url_parameters}
        si = self.si_inputs() if self.units == "si" else None
        sol = solve(self.configuration, numbers, rheology, si, params, model=self.model,
                    form=self.form)
        self._solved = sol
        return sol
