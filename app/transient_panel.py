r"""Start-up and stop of the current flow, computed off the server loop and animated.

:class:`TransientPanel` is a ``pn.viewable.Viewer`` over an explorer (anything with a
``state``, an :class:`app.state.ExplorerState`, and ``profiles``, the
:class:`app.plots.ProfileFigures` it draws on). Its "Start-up" and "Stop" buttons run the
current configuration's ``start_up`` / ``stop`` solver of :data:`muI_core.CONFIGURATIONS`
(no configuration is named here); a :class:`~panel.widgets.Player` then scrubs and plays
the frames u(y, t), drawn over the steady profile in the velocity figure (its
``"transient"`` source), and the status says the current time and ``time_to_steady`` or
``t_stop``. A second plot shows the start-up's ``time_to_steady`` against the number the
configuration's :class:`~app.views.ConfigurationView` names in ``transient_sweep``
(computed on its button, or after a start-up), the current value marked.

Off the loop: every computation runs in :data:`EXECUTOR`, one bounded thread pool shared by
all sessions of the process; the panel awaits it (Panel runs the coroutine on the server's
event loop, which serves other events meanwhile) and applies the outcome to its document
in a next-tick callback (under the document lock). Results are kept in small process-wide
LRU caches (:func:`transient`, :func:`time_to_steady_sweep`), so a replay is instant.

Cancelling: a change of the explorer's inputs (any slider, the configuration, a stop
input) forgets the running job (its outcome is discarded when it arrives), stops the
animation and removes the transient line: no frame of old parameters is ever drawn. A
refused change (the inputs are unchanged) keeps the animation. While a job runs, the
buttons do nothing (one job per session). Errors of the core (``NoSteadyStateError``,
``ParameterError``) are shown escaped in the panel's message; nothing else changes.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import dataclasses
import functools
import logging
import math
import warnings
from collections.abc import Callable

import numpy as np
import panel as pn
import param
from bokeh.models import ColumnDataSource, Range1d, Span
from bokeh.plotting import figure
from panel.io.state import set_curdoc

import muI_core as core
from app import markup
from app.page_layout import figure_grid
from app.plots import COLORS, MOVING_MARK, TOOLS
from app.solution import error_text
from app.updates import set_changed
from app.views import VIEWS

__all__ = ["EXECUTOR", "TRANSIENT_POINTS", "SWEEP_POINTS", "SWEEP_GRID", "KINDS", "Job",
           "transient", "sweep_values", "time_to_steady_sweep", "TransientPanel"]

log = logging.getLogger("muI_explorer")

#: One pool for every session of the process: at most two transients are computed at once
#: (the machine's cores; the solver holds the GIL part of the time).
EXECUTOR = concurrent.futures.ThreadPoolExecutor(max_workers=2,
                                                 thread_name_prefix="muI-transient")
#: Grid of an animated transient (the solvers' default).
TRANSIENT_POINTS = 201
#: Values of the swept number and grid of each start-up in the sweep (~0.7 s in all).
SWEEP_POINTS = 16
SWEEP_GRID = 101
#: The transients, by registry kind, with their button labels.
KINDS = {"start_up": "Start-up", "stop": "Stop"}
#: Milliseconds between two frames of the animation (101 frames: about 6 s).
FRAME_INTERVAL = 60


@dataclasses.dataclass(frozen=True)
class Job:
    """One computation: everything its result depends on (hashable, the caches' key).

    ``numbers`` are the solver's inputs (``Configuration.inputs(kind)``) as sorted
    ``(name, value)`` pairs.
    """

    configuration: str
    kind: str
    numbers: tuple[tuple[str, float], ...]
    rheology: core.Rheology
    n: int = TRANSIENT_POINTS


def _solve(job: Job):
    solve = core.CONFIGURATIONS[job.configuration].solver(job.kind)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        return solve(**dict(job.numbers), rheology=job.rheology, n=job.n)


@functools.lru_cache(maxsize=32)
def transient(job: Job):
    """The ``StartUpResult`` / ``StopResult`` of ``job`` (cached; raises the core's errors)."""
    return _solve(job)


def sweep_values(configuration: str, rheology: core.Rheology,
                 points: int = SWEEP_POINTS) -> tuple[str, np.ndarray]:
    """The swept number of ``configuration`` and its values: its slider's range, log or linear.

    Clipped to its flow window when the configuration paints one on that number
    (``ConfigurationView.window``), 3 % of the window inside each end (time_to_steady
    diverges at the upper end: the flow accelerates without bound past it).

    >>> name, x = sweep_values("plane_shear", core.GLASS_BEADS)
    >>> name, x.size, float(x[0]), float(x[-1])
    ('Lambda', 16, 0.5, 500.0)
    """
    view = VIEWS[configuration]
    name = view.transient_sweep
    q = core.CONFIGURATIONS[configuration].number(name)
    lo, hi = q.softbounds
    if view.window is not None and view.window.number == name:
        w_lo, w_hi = view.window.bounds(rheology)
        if math.isfinite(w_hi):
            inset = 0.03 * (w_hi - w_lo)
            lo, hi = max(lo, w_lo + inset), min(hi, w_hi - inset)
    space = np.geomspace if q.scale == "log" else np.linspace
    return name, space(lo, hi, points)


@functools.lru_cache(maxsize=8)
def time_to_steady_sweep(job: Job) -> tuple[str, np.ndarray, np.ndarray]:
    """``(name, x, time_to_steady)`` of start-ups across :func:`sweep_values` (cached).

    ``job`` holds every input but the swept one (its ``kind`` is ``"start_up"``, its ``n``
    the grid of each start-up). Values where the core refuses or finds no steady state,
    or the flow is at rest (time 0), are left out.
    """
    name, xs = sweep_values(job.configuration, job.rheology)
    numbers = dict(job.numbers)
    x_out, t_out = [], []
    for x in xs:
        point = dataclasses.replace(job, numbers=tuple(sorted({**numbers, name: float(x)}
                                                              .items())))
        try:
            t = _solve(point).time_to_steady
        except ValueError:  # ParameterError, NoSteadyStateError: no point there
            continue
        if 0.0 < t < math.inf:
            x_out.append(float(x))
            t_out.append(float(t))
    return name, np.array(x_out), np.array(t_out)


def _fmt(x: float) -> str:
    return f"{x:.3g}"


class _SweepPlot:
    """The figure of time_to_steady against one number: curve, current point, marker line.

    Bokeh names: ``transient_sweep_<name>`` (the curve's source), ``..._point`` and
    ``..._current`` (the marker).
    """

    def __init__(self, q: core.Quantity) -> None:
        tag = f"transient_sweep_{q.name}"
        # Fixed ranges, set from the data (an automatic range over no data re-lays out the
        # page at every paint: Bokeh's "could not set initial ranges").
        self.x_type = "log" if q.scale == "log" else "linear"
        self.source = ColumnDataSource(data={"x": [], "t": []}, name=tag)
        self.point = ColumnDataSource(data={"x": [], "t": []}, name=f"{tag}_point")
        # The marks that follow a move are overlays (app.plots.MOVING_MARK): moving them
        # repaints only the plot's overlay canvas, not the curve, axes and labels.
        self.marker = Span(location=q.default, dimension="height", line_color=COLORS["ref"],
                           line_dash="dashed", name=f"{tag}_current", level=MOVING_MARK)
        fig = figure(height=230, sizing_mode="stretch_width", tools=TOOLS,
                     x_axis_type=self.x_type, y_axis_type="log",
                     x_range=Range1d(*q.softbounds), y_range=Range1d(0.1, 10.0),
                     x_axis_label=q.label, y_axis_label="time to steady state t*",
                     title=f"Start-up: time to steady state against {q.symbol}")
        fig.line("x", "t", source=self.source, color=COLORS["main"], line_width=2)
        fig.scatter("x", "t", source=self.source, color=COLORS["main"], size=5)
        fig.scatter("x", "t", source=self.point, color=COLORS["flag"], size=10,
                    legend_label="current", level=MOVING_MARK)
        fig.add_layout(self.marker)
        fig.legend.location = "top_left"
        fig.legend.background_fill_alpha = 0.7
        self.figure = fig
        # In the page's figure grid (app.page_layout), as the views' figures; shown or hidden
        # as a Column.
        self.pane = pn.Column(figure_grid([fig]), sizing_mode="stretch_width", visible=False,
                              css_classes=[f"{tag}-plot"])

    def show(self, x: np.ndarray, t: np.ndarray) -> None:
        """Plot ``t`` against ``x`` (a sweep), ranges fitted with a margin."""
        self.source.data = {"x": x, "t": t}
        if not x.size:
            return
        if self.x_type == "log":
            lo, hi = float(x.min()) / 1.15, float(x.max()) * 1.15
        else:
            pad = 0.04 * (float(x.max() - x.min()) or 1.0)
            lo, hi = float(x.min()) - pad, float(x.max()) + pad
        self.figure.x_range.update(start=lo, end=hi)
        self.figure.y_range.update(start=float(t.min()) / 1.5, end=float(t.max()) * 1.5)


class TransientPanel(pn.viewable.Viewer):
    """Start-up / Stop buttons, the frame player, status, message and the sweep plot.

    Parameters
    ----------
    explorer : object
        Has ``state`` (:class:`app.state.ExplorerState`) and ``profiles``
        (:class:`app.plots.ProfileFigures`).
    """

    kind = param.Selector(default=None, objects=[None, *KINDS], allow_None=True,
                          doc="The transient shown (None: none).")
    computing = param.Boolean(default=False, doc="A job of this session is running.")

    def __init__(self, explorer, **params) -> None:
        self.explorer = explorer
        super().__init__(**params)
        self.result = None
        self._seconds: float | None = None
        self._inputs_key: tuple | None = None  # the explorer's inputs of the shown transient
        self._generation = 0  # moves on every cancel: an older job's outcome is discarded
        self._future: concurrent.futures.Future | None = None
        self._sweep_key: Job | None = None
        self._configuration: str | None = None  # whose controls are shown
        self._build()
        explorer.state.param.watch(self._on_state, ["revision"])
        self._on_state()

    # ------------------------------------------------------------------ layout
    def _build(self) -> None:
        self.buttons = {}
        for kind, label in KINDS.items():
            button = pn.widgets.Button(label=label, width=110, css_classes=[f"transient-{kind}"],
                                       color="primary" if kind == "start_up" else "default")
            button.on_click(functools.partial(self._clicked, kind))
            self.buttons[kind] = button
        # The stop's extra inputs of every configuration (θstop...), one box per name.
        self.stop_inputs = {}
        for entry in core.CONFIGURATIONS.values():
            for q in entry.stop_numbers:
                if q.name not in self.stop_inputs:
                    box = pn.widgets.FloatInput(label=q.label, value=q.default, step=q.step,
                                                start=q.bounds[0], end=q.bounds[1], width=110,
                                                css_classes=[f"transient-{q.name}"])
                    box.param.watch(self._on_state, "value")
                    self.stop_inputs[q.name] = box
        self.player = pn.widgets.Player(start=0, end=1, value=0, interval=FRAME_INTERVAL,
                                        loop_policy="once", show_loop_controls=False,
                                        visible=False, sizing_mode="stretch_width",
                                        max_width=420, min_width=200, scale_buttons=0.8,
                                        css_classes=["transient-player"])
        self.player.param.watch(self._on_frame, "value")
        self.status = pn.pane.HTML("", disable_math=True, css_classes=["transient-status"],
                                   sizing_mode="stretch_width", margin=(5, 10),
                                   styles={"font-size": "14px"})
        self.message = pn.pane.HTML("", disable_math=True, visible=False,
                                    css_classes=["transient-message"],
                                    sizing_mode="stretch_width",
                                    styles=markup.banner_styles("danger"))
        self.sweep_button = pn.widgets.Button(label="Compute sweep", width=140,
                                              css_classes=["transient-sweep-button"])
        self.sweep_button.on_click(self._sweep_clicked)
        # One sweep plot per swept number (its own sources), only the current one visible.
        self.sweeps: dict[str, _SweepPlot] = {}
        for key in core.CONFIGURATIONS:
            name = VIEWS[key].transient_sweep
            if name is not None and name not in self.sweeps:
                self.sweeps[name] = _SweepPlot(core.CONFIGURATIONS[key].number(name))
        self.sweep_note = pn.pane.HTML("", disable_math=True, css_classes=["transient-sweep"],
                                       margin=(0, 10), styles={"font-size": "13px"},
                                       sizing_mode="stretch_width")
        controls = pn.FlexBox(*self.buttons.values(), *self.stop_inputs.values(), self.player,
                              self.sweep_button, align_items="center",
                              sizing_mode="stretch_width")
        self.card = pn.Card(
            controls, self.message, self.status,
            self.sweep_note,
            *(plot.pane for plot in self.sweeps.values()),
            title="Start-up and stopping (u(y, t))", collapsed=False,
            sizing_mode="stretch_width", css_classes=["transient-card"], margin=(5, 5))

    def __panel__(self):
        return self.card

    @property
    def figures(self) -> list:
        """The panel's Bokeh figures (the sweep plots), e.g. for presentation mode."""
        return [plot.figure for plot in self.sweeps.values()]

    # ---------------------------------------------------------------- the job
    def job(self, kind: str) -> Job:
        """The computation ``kind`` of the explorer's current inputs (raises if it has none)."""
        s = self.explorer.state
        entry = core.CONFIGURATIONS[s.configuration]
        if entry.solver(kind) is None:
            raise core.ParameterError("kind", kind, f"a transient {s.configuration} has")
        values = {q.name: float(getattr(s.numbers, q.name)) for q in entry.numbers}
        values.update({q.name: float(self.stop_inputs[q.name].value)
                       for q in entry.inputs(kind) if q.name in self.stop_inputs})
        return Job(s.configuration, kind, tuple(sorted(values.items())),
                   s.rheology.rheology())

    def inputs_key(self) -> tuple:
        """What the shown transient depends on: the state's inputs and the stop inputs."""
        return (tuple(self.explorer.state.parameters().items()),
                tuple((n, box.value) for n, box in self.stop_inputs.items()))

    async def _clicked(self, kind: str, event=None) -> None:
        await self.run(kind)

    async def run(self, kind: str) -> bool:
        """Compute transient ``kind`` off the loop, then show it; False if a job was running.

        The outcome is applied only if the inputs are still those of the click.
        """
        if self.computing:
            return False
        try:
            job = self.job(kind)
        except ValueError as err:  # invalid rheology
            self._show_error(err)
            return True
        doc = pn.state.curdoc
        generation, key = self._generation, self.inputs_key()
        self.computing = True
        self._show_message("")
        self.status.object = markup.paragraphs([f"Computing the {KINDS[kind].lower()}…"])
        outcome = await self._off_loop(transient, job)
        if generation != self._generation:
            return True  # cancelled meanwhile: its flags were reset by cancel()
        self.computing = False
        self._on_document(doc, functools.partial(self._apply, kind, key, outcome))
        if kind == "start_up" and not isinstance(outcome, BaseException):
            await self.sweep()
        return True

    async def _off_loop(self, function: Callable, job: Job):
        """``function(job)`` in :data:`EXECUTOR`, awaited; its exception is returned."""
        future = self._future = EXECUTOR.submit(function, job)
        try:
            return await asyncio.wrap_future(future)
        except Exception as err:  # the core's refusal, shown; anything else, in words
            return err
        except asyncio.CancelledError as err:  # cancelled before it started (see cancel)
            return err
        finally:
            if self._future is future:
                self._future = None

    @staticmethod
    def _on_document(doc, callback: Callable[[], None]) -> None:
        """Run ``callback`` under ``doc``'s lock on its next tick (at once without a server)."""
        if doc is None or doc.session_context is None:
            callback()
            return

        def locked():
            with set_curdoc(doc):
                callback()

        doc.add_next_tick_callback(locked)

    def _apply(self, kind: str, key: tuple, outcome) -> None:
        if key != self.inputs_key():
            return
        if isinstance(outcome, BaseException):
            self._show_error(outcome)
            return
        self.result, self.kind, self._inputs_key = outcome, kind, key
        self._seconds = self._si_seconds(outcome)
        self.player.param.update(end=outcome.t.size - 1, value=0, visible=True, direction=1)
        self._on_frame()
        self._mark_sweep()

    def _show_error(self, err: BaseException) -> None:
        self.status.object = ""
        self._show_message(error_text(err) if not isinstance(err, asyncio.CancelledError)
                           else "")

    def _show_message(self, text: str) -> None:
        set_changed(self.message, object=markup.paragraphs([text]) if text else "",
                    visible=bool(text))

    # -------------------------------------------------------------- animation
    def _on_frame(self, event=None) -> None:
        r = self.result
        if r is None:
            return
        k = min(max(int(self.player.value), 0), r.t.size - 1)
        self.explorer.profiles.show_transient(r.y, r.u[k])
        self.status.object = markup.paragraphs([self.describe(k)])

    def describe(self, k: int) -> str:
        """The status of frame ``k``: the time and the transient's headline time, in words."""
        r = self.result
        unit = f"in units of {r.time_unit}"
        si = self._seconds
        if self.kind == "start_up":
            end = f"time to steady state {_fmt(r.time_to_steady)}"
            what = "Start-up from rest"
        else:
            end = f"t_stop = {_fmt(r.t_stop)} (at rest everywhere)"
            what = f"Stop: {r.drive_removed}"
        text = f"{what}. t = {_fmt(r.t[k])} of {_fmt(r.t[-1])}, {end}, {unit}"
        if si is not None:
            headline = _fmt(getattr(r, r.HEADLINE) * si)
            text += f"; t = {_fmt(r.t[k] * si)} s, {r.HEADLINE} = {headline} s"
        return text + "."

    def _si_seconds(self, result) -> float | None:
        """Seconds per time unit in SI mode (the entry's ``to_si``), else None."""
        s = self.explorer.state
        if s.units != "si":
            return None
        try:
            si = core.CONFIGURATIONS[s.configuration].to_si(result, **s.si_inputs())
        except ValueError:
            return None
        headline = getattr(result, result.HEADLINE)
        return si["t_end"] / headline if headline > 0 else None

    # ------------------------------------------------------------------ sweep
    def sweep_job(self) -> Job | None:
        """The sweep's key: the start-up job without its swept number (None: no sweep)."""
        s = self.explorer.state
        name = VIEWS[s.configuration].transient_sweep
        if name is None or core.CONFIGURATIONS[s.configuration].start_up is None:
            return None
        try:
            job = self.job("start_up")
        except ValueError:
            return None
        numbers = tuple((k, v) for k, v in job.numbers if k != name)
        return dataclasses.replace(job, numbers=numbers, n=SWEEP_GRID)

    async def _sweep_clicked(self, event=None) -> None:
        await self.sweep()

    async def sweep(self) -> bool:
        """Compute the time_to_steady sweep of the current inputs off the loop; show it."""
        job = self.sweep_job()
        if job is None or self.computing:
            return False
        doc = pn.state.curdoc
        generation = self._generation
        self.computing = True
        self.sweep_note.object = markup.paragraphs(["Computing the sweep…"])
        outcome = await self._off_loop(time_to_steady_sweep, job)
        if generation != self._generation:
            return True
        self.computing = False
        self._on_document(doc, functools.partial(self._apply_sweep, job, outcome))
        return True

    def _apply_sweep(self, job: Job, outcome) -> None:
        if job != self.sweep_job():
            return
        if isinstance(outcome, BaseException):
            self.sweep_note.object = markup.paragraphs([f"Sweep failed: {error_text(outcome)}."])
            return
        name, x, t = outcome
        self._sweep_key = job
        self.sweeps[name].show(x, t)
        self.sweep_note.object = markup.paragraphs([
            f"{x.size} start-ups at n = {job.n} grid points (the animation uses "
            f"{TRANSIENT_POINTS}); time in the start-up's unit."])
        self._mark_sweep()

    def _mark_sweep(self) -> None:
        """Mark the current value of the swept number, and its time_to_steady if known."""
        s = self.explorer.state
        name = VIEWS[s.configuration].transient_sweep
        if name is None:
            return
        x = float(getattr(s.numbers, name))
        plot = self.sweeps[name]
        set_changed(plot.marker, location=x)
        r = self.result
        if self.kind == "start_up" and r is not None and 0 < r.time_to_steady < math.inf:
            plot.point.data = {"x": [x], "t": [float(r.time_to_steady)]}
        elif len(plot.point.data["x"]):
            plot.point.data = {"x": [], "t": []}

    # ------------------------------------------------------------ cancelling
    def _on_state(self, *events) -> None:
        """Inputs changed: cancel a job and the animation (unless they did not change).

        Called on every slider move: it assigns only what changed (:mod:`app.updates`); a
        move of Λ with nothing computed moves the sweep's marker and nothing else.
        """
        s = self.explorer.state
        if s.in_transaction:
            return
        if s.configuration != self._configuration:
            self._configuration = s.configuration
            self._show_controls(core.CONFIGURATIONS[s.configuration])
        if self._inputs_key is not None and self._inputs_key == self.inputs_key():
            self._mark_sweep()
            return  # a refused change: the animation stays
        self.cancel()
        name = VIEWS[s.configuration].transient_sweep
        if self._sweep_key is not None and self._sweep_key != self.sweep_job():
            self._sweep_key = None
            for plot in self.sweeps.values():
                if len(plot.source.data["x"]):
                    plot.source.data = {"x": [], "t": []}
        if self._sweep_key is None:  # no sweep shown (none computed, or its inputs changed)
            entry = core.CONFIGURATIONS[s.configuration]
            set_changed(self.sweep_note, object=markup.paragraphs([
                "Press “Compute sweep” (or Start-up) for the time to steady state against "
                f"{entry.number(name).symbol}."] if name else []))
        self._mark_sweep()

    def _show_controls(self, entry: core.Configuration) -> None:
        """The buttons, stop inputs and sweep plot of configuration ``entry``."""
        for kind, button in self.buttons.items():
            set_changed(button, visible=entry.solver(kind) is not None)
        stop_names = {q.name for q in entry.stop_numbers} if entry.stop else set()
        for name, box in self.stop_inputs.items():
            set_changed(box, visible=name in stop_names)
        name = VIEWS[entry.key].transient_sweep
        set_changed(self.sweep_button, visible=name is not None)
        for number, plot in self.sweeps.items():
            set_changed(plot.pane, visible=number == name)

    def cancel(self) -> None:
        """Forget the running job and the shown transient; remove the transient line."""
        self._generation += 1
        if self._future is not None:
            self._future.cancel()  # only if not started; a started one is discarded
        # Only what changed (called on every slider move): app.updates.
        set_changed(self, computing=False, kind=None)
        self.result, self._inputs_key = None, None
        set_changed(self.player, direction=0, visible=False)
        self.explorer.profiles.show_transient()
        set_changed(self.status, object="")
        self._show_message("")
