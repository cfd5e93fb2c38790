r"""Guided lessons: data files in ``app/lessons/*.toml``, their loader and the lesson engine.

A lesson is a list of steps. Each step moves the explorer to a target state, given as
URL-query-like values (``Lambda = 20``, ``configuration = "poiseuille"``...) checked at
load by :meth:`app.state.ExplorerState.apply_query` and applied by
:meth:`~app.state.ExplorerState.commit` (all or nothing), names what to look at (a named
region or line of the profiles, or a y* interval), says what to notice, asks a question
and holds the answer. The file format is in the README ("Lessons"); an invalid file is an error
when it is loaded (:class:`LessonError` names the file, the step and the field), never
when a class is running it.

:class:`LessonRunner` drives an :class:`~app.state.ExplorerState` through a lesson: it
applies a step, or the frames of a smooth transition to it (numbers on a log scale
interpolated in log space), and keeps the position for next / previous / goto. Nothing
here imports Panel: :mod:`app.lesson_panel` is the view.

Examples
--------
>>> lessons = load_lessons()
>>> lesson = lessons["shear_band"]
>>> lesson.steps[0].state["Lambda"]
'5'
>>> runner = LessonRunner(ExplorerState(), lesson)
>>> runner.goto(2)
>>> runner.state.solve().regime
'localized'
>>> runner.highlight().kind
'y_band'
"""

from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from types import MappingProxyType

import muI_core as core
from app.state import ExplorerState, Solution

__all__ = [
    "LESSON_DIR",
    "REGIONS",
    "QUANTITIES",
    "ACTIONS",
    "LessonError",
    "Highlight",
    "Step",
    "Lesson",
    "load_lesson",
    "load_lessons",
    "transition_frames",
    "LessonRunner",
]

#: Where the lesson files live (one ``NAME.toml`` per lesson; NAME is its deep-link name).
LESSON_DIR = Path(__file__).resolve().parent / "lessons"

#: Parameters whose sliders move on a logarithmic scale: transitions interpolate their log.
LOG_SCALE = frozenset(q.name for entry in core.CONFIGURATIONS.values()
                      for q in (*entry.numbers, *entry.si_quantities, *entry.nonlocal_numbers)
                      if q.scale == "log")

#: Names a step may give to numbers its text quotes (``[steps.values]``); the tests
#: recompute each with muI_core at the step's state.
QUANTITIES = frozenset({
    "Lambda_critical", "y_c", "shear_stress", "flowing_thickness", "fit_constant",
    "asymptotic_constant", "fit_Lambda_critical", "fit_error_percent", "u_max", "u_max_linear",
    "u_max_excess_percent", "plug_half_width", "beta_min", "beta_max", "K_min", "Lambda", "beta",
    # the nonlocal (NGF) model and the incline
    "creep_length", "creep_decades", "nonlocal_shear_stress", "froude", "nonlocal_froude",
    "h_stop", "h_stop_pouliquen", "pouliquen_froude",
    "time_to_steady", "Lambda_time_to_steady", "t_stop",
})

_LESSON_FIELDS = {"title": str, "summary": str, "steps": list}
_LESSON_OPTIONAL = {"source": str, "order": int}
_STEP_FIELDS = {"title": str, "state": dict, "highlight": (str, list), "notice": str,
                "question": str, "answer": str}
_STEP_OPTIONAL = {"regime": str, "values": dict, "action": str}
#: What a step may start once its state is shown (``action = "start_up"``): a transient of
#: the registry (``Configuration.solver(kind)``), animated by :mod:`app.transient_panel`.
ACTIONS = ("start_up", "stop")


class LessonError(ValueError):
    """A lesson file that cannot be used; the message names the file, step and field."""


@dataclasses.dataclass(frozen=True)
class Highlight:
    """What a step points at, resolved for one solution.

    Attributes
    ----------
    kind : {"y_band", "y_line", "x_line", "none"}
        A band of y* (``bottom``..``top``), a line y* = ``bottom``, a vertical line
        x = ``bottom`` on the ``panel`` profile, or nothing to draw (look at ``text``).
    bottom, top : float
    panel : {"u", "phi", "mu", "I"}
        The profile panel of an ``x_line``.
    text : str
        Where to look, in words.
    view : str
        The extra view it is in (a name of :mod:`app.extra_views`, '' for the profiles):
        its pane is scrolled into sight on a wide screen (the views sit below the fold).
    """

    kind: str
    text: str
    bottom: float = 0.0
    top: float = 0.0
    panel: str = "u"
    view: str = ""


def _static_bed(sol: Solution) -> Highlight | None:
    r = sol.result
    if sol.configuration != "plane_shear" or r.regime != "localized":
        return None
    return Highlight(kind="y_band", bottom=0.0, top=float(r.y_c),
                     text=f"the static bed, 0 ≤ y* ≤ y_c = {r.y_c:.3f} (grey)")


def _flowing_layer(sol: Solution) -> Highlight | None:
    r = sol.result
    if sol.configuration != "plane_shear":
        return None
    return Highlight(kind="y_band", bottom=float(r.y_c), top=1.0,
                     text=f"the sheared layer, y* ≥ {r.y_c:.3f}, under the moving plate")


def _lambda_critical(sol: Solution) -> Highlight | None:
    r = sol.result
    if sol.configuration != "plane_shear" or r.regime != "localized":
        return None
    return Highlight(kind="y_line", bottom=float(r.y_c),
                     text=f"the yield line y_c = 1 − Λ_critical/Λ = {r.y_c:.3f}: "
                          f"Λ_critical = {r.Lambda_critical:.3g} grain diameters below the plate")


def _plug(sol: Solution) -> Highlight | None:
    r = sol.result
    if sol.configuration != "poiseuille":
        return None
    return Highlight(kind="y_band", bottom=float(r.y_c), top=float(1.0 - r.y_c),
                     text=f"the plug, {r.y_c:.3f} ≤ y* ≤ {1 - r.y_c:.3f}, moving as a solid")


def _u_max(sol: Solution) -> Highlight | None:
    r = sol.result
    if sol.configuration != "poiseuille":
        return None
    return Highlight(kind="x_line", bottom=float(r.u_max), panel="u",
                     text=f"the plug velocity u*_max = {r.u_max:.4g} (velocity panel)")


def _mu_s(sol: Solution) -> Highlight | None:
    mu_s = float(sol.parameters["mu_s"])
    return Highlight(kind="x_line", bottom=mu_s, panel="mu",
                     text=f"the yield friction μs = {mu_s:.4g} (friction panel, green line)")


def _error_map(sol: Solution) -> Highlight | None:
    if sol.configuration != "plane_shear":
        return None
    return Highlight(kind="none", view="regime_map",
                     text="the right-hand map: relative error of "
                          "Λ ≈ 2.2 √(α/ε) (paper Eq. 22) at the marked (α, ε)")


def _creep(sol: Solution) -> Highlight | None:
    r = sol.nonlocal_result
    if r is None or not r.regions()["creep"].any():
        return None
    y = r.y[r.regions()["creep"]]
    return Highlight(kind="y_band", bottom=float(y[0]), top=float(y[-1]),
                     text=f"the creeping zone, {y[0]:.3f} ≤ y* ≤ {y[-1]:.3f} (purple, hatched), "
                          "and the log view below the profiles")


def _h_stop(sol: Solution) -> Highlight | None:
    if sol.configuration != "inclined_plane":
        return None
    return Highlight(kind="none", text="the flow-rule view: h_stop(θ)/d measured by Pouliquen "
                                       "(orange) and, in the nonlocal model, of NGF (purple)")


#: Named regions and lines a step can highlight: name -> resolver (None: absent here).
REGIONS: Mapping[str, Callable[[Solution], Highlight | None]] = MappingProxyType({
    "static_bed": _static_bed,
    "flowing_layer": _flowing_layer,
    "lambda_critical": _lambda_critical,
    "plug": _plug,
    "u_max": _u_max,
    "mu_s": _mu_s,
    "error_map": _error_map,
    "creep": _creep,
    "h_stop": _h_stop,
})


@dataclasses.dataclass(frozen=True)
class Step:
    """One step of a lesson (see the README for the file format).

    ``state`` maps URL parameter names to their values as strings (as a query string
    holds them); ``highlight`` is a name of :data:`REGIONS` or a ``(bottom, top)``
    interval of y*; ``values`` names the numbers the text quotes (name -> printed text);
    ``action`` a transient (one of :data:`ACTIONS`) the step starts once its state is shown.
    """

    title: str
    state: Mapping[str, str]
    highlight: str | tuple[float, float]
    notice: str
    question: str
    answer: str
    regime: str | None = None
    values: Mapping[str, str] = dataclasses.field(default_factory=lambda: MappingProxyType({}))
    action: str | None = None

    def resolve_highlight(self, solution: Solution) -> Highlight | None:
        """The highlight of this step for ``solution`` (None if the region is absent)."""
        if isinstance(self.highlight, tuple):
            lo, hi = self.highlight
            return Highlight(kind="y_band", bottom=lo, top=hi,
                             text=f"the layer {lo:g} ≤ y* ≤ {hi:g}")
        if solution.result is None:
            return None
        return REGIONS[self.highlight](solution)


@dataclasses.dataclass(frozen=True)
class Lesson:
    """A lesson: ``name`` (its file's stem, used in ``?lesson=NAME``), texts and steps.

    ``order`` sorts the lesson picker (smaller first, then by name).
    """

    name: str
    title: str
    summary: str
    steps: tuple[Step, ...]
    source: str = ""
    order: int = 100


def _check_fields(table: dict, required: dict, optional: dict, where: str) -> None:
    for key in table:
        if key not in required and key not in optional:
            known = ", ".join(f"`{k}`" for k in (*required, *optional))
            raise LessonError(f"{where}: unknown field `{key}` (known fields: {known})")
    for key in required:
        if key not in table:
            raise LessonError(f"{where}: missing field `{key}`")
    for key, kind in {**required, **optional}.items():
        if key in table and not isinstance(table[key], kind):
            names = kind.__name__ if isinstance(kind, type) else " or ".join(
                k.__name__ for k in kind)
            raise LessonError(f"{where}: field `{key}` must be a {names}, "
                              f"not {type(table[key]).__name__}")
        if isinstance(table.get(key), str) and not table[key].strip():
            raise LessonError(f"{where}: field `{key}` is empty")


def _query_value(value: object) -> str:
    """A TOML value written as a URL query holds it (``5`` -> ``'5'``, ``0.316`` -> ``'0.316'``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, int | float):
        return repr(value)
    raise TypeError(type(value).__name__)


def _parse_highlight(raw: object, where: str) -> str | tuple[float, float]:
    if isinstance(raw, str):
        if raw not in REGIONS:
            raise LessonError(f"{where}: field `highlight` = {raw!r} is not a region "
                              f"(one of {', '.join(REGIONS)}, or [bottom, top] in y*)")
        return raw
    if (len(raw) != 2 or not all(isinstance(v, int | float) and not isinstance(v, bool)
                                 for v in raw) or not 0 <= raw[0] < raw[1] <= 1):
        raise LessonError(f"{where}: field `highlight` = {raw!r} must be [bottom, top] "
                          "with 0 ≤ bottom < top ≤ 1 (y*)")
    return (float(raw[0]), float(raw[1]))


def _parse_step(raw: object, where: str) -> Step:
    if not isinstance(raw, dict):
        raise LessonError(f"{where}: a step must be a table ([[steps]])")
    _check_fields(raw, _STEP_FIELDS, _STEP_OPTIONAL, where)
    state = {}
    for key, value in raw["state"].items():
        try:
            state[key] = _query_value(value)
        except TypeError as err:
            raise LessonError(f"{where}: field `state.{key}` must be a number, a string or "
                              f"a boolean, not {err}") from None
    values = {}
    for key, value in raw.get("values", {}).items():
        if key not in QUANTITIES:
            raise LessonError(f"{where}: field `values.{key}` is not a known quantity "
                              f"(one of {', '.join(sorted(QUANTITIES))})")
        if not isinstance(value, str):
            raise LessonError(f"{where}: field `values.{key}` must be the number as printed "
                              "in the text, in quotes (e.g. \"9.96\")")
        values[key] = value
    if raw.get("action", ACTIONS[0]) not in ACTIONS:
        raise LessonError(f"{where}: field `action` = {raw['action']!r} is not one of "
                          f"{', '.join(ACTIONS)}")
    return Step(title=raw["title"], state=MappingProxyType(state),
                highlight=_parse_highlight(raw["highlight"], where), notice=raw["notice"],
                question=raw["question"], answer=raw["answer"], regime=raw.get("regime"),
                values=MappingProxyType(values), action=raw.get("action"))


def _check_step_state(step: Step, where: str) -> None:
    """Apply the step to a fresh state: every value accepted, regime and highlight as said."""
    state = ExplorerState()
    messages = state.apply_query(step.state)
    if messages:
        raise LessonError(f"{where}: field `state`: " + " ".join(messages))
    solution = state.solve()
    if step.regime is not None and solution.regime != step.regime:
        raise LessonError(f"{where}: field `regime` = {step.regime!r}, but this state gives "
                          f"{solution.regime!r} ({solution.message or solution.status})")
    if step.action is not None and core.CONFIGURATIONS[state.configuration].solver(
            step.action) is None:
        raise LessonError(f"{where}: field `action` = {step.action!r}: {state.configuration} "
                          "has no such transient")
    if solution.result is not None and step.resolve_highlight(solution) is None:
        raise LessonError(f"{where}: field `highlight` = {step.highlight!r} does not exist "
                          f"in this state (regime {solution.regime!r})")


def load_lesson(path: str | Path) -> Lesson:
    """Read and check one lesson file; raise :class:`LessonError` naming what is wrong."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as err:
        raise LessonError(f"{path.name}: not valid TOML: {err}") from None
    _check_fields(data, _LESSON_FIELDS, _LESSON_OPTIONAL, path.name)
    if not data["steps"]:
        raise LessonError(f"{path.name}: field `steps` is empty")
    steps = []
    for k, raw in enumerate(data["steps"], start=1):
        title = raw.get("title", "?") if isinstance(raw, dict) else "?"
        where = f"{path.name}: step {k} ({title!r})"
        step = _parse_step(raw, where)
        _check_step_state(step, where)
        steps.append(step)
    return Lesson(name=path.stem, title=data["title"], summary=data["summary"],
                  steps=tuple(steps), source=data.get("source", ""),
                  order=data.get("order", 100))


@functools.cache
def _load_directory(directory: Path) -> Mapping[str, Lesson]:
    lessons = sorted((load_lesson(f) for f in directory.glob("*.toml")),
                     key=lambda lesson: (lesson.order, lesson.name))
    return MappingProxyType({lesson.name: lesson for lesson in lessons})


def load_lessons(directory: str | Path = LESSON_DIR) -> Mapping[str, Lesson]:
    """Every lesson of ``directory`` by name, by ``order`` then name (loaded and checked once)."""
    return _load_directory(Path(directory).resolve())


def _as_number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def transition_frames(start: Mapping[str, str], target: Mapping[str, str],
                      frames: int) -> list[dict[str, str]]:
    """Queries leading from ``start`` to ``target`` in ``frames`` steps (the last is ``target``).

    Numbers move linearly, or linearly in their logarithm for :data:`LOG_SCALE`
    parameters with both ends positive; anything else (configuration, law...) takes its
    target value from the first frame on. Only keys of ``target`` appear.

    >>> [round(float(f["Lambda"]), 9) for f in transition_frames({"Lambda": "1"},
    ...                                                           {"Lambda": "100"}, 4)]
    [3.16227766, 10.0, 31.622776602, 100.0]
    """
    if frames < 1:
        raise ValueError(f"`frames` = {frames} is invalid: expected an integer ≥ 1")
    out = []
    for k in range(1, frames + 1):
        t = k / frames
        frame = {}
        for key, goal in target.items():
            a, b = _as_number(start.get(key, "")), _as_number(goal)
            if k == frames or a is None or b is None or a == b:
                frame[key] = goal
            elif key in LOG_SCALE and a > 0 and b > 0:
                frame[key] = repr(math.exp(math.log(a) + t * (math.log(b) - math.log(a))))
            else:
                frame[key] = repr(a + t * (b - a))
        out.append(frame)
    return out


class LessonRunner:
    """Walk an :class:`~app.state.ExplorerState` through the steps of a :class:`Lesson`.

    Each step's target is the state's defaults with the step's values on top, so a
    step always shows the same thing whatever the user touched before. ``index`` is
    0-based; deep links (``?lesson=NAME&step=K``) count from 1.
    """

    def __init__(self, state: ExplorerState, lesson: Lesson) -> None:
        self.state = state
        self.lesson = lesson
        self.index = 0
        self._targets: dict[int, dict[str, str]] = {}

    def __len__(self) -> int:
        return len(self.lesson.steps)

    @property
    def step(self) -> Step:
        """The current step."""
        return self.lesson.steps[self.index]

    def target(self, index: int | None = None) -> dict[str, str]:
        """The full query of step ``index`` (default: the current one), as ``query()`` writes it.

        The step's values over the defaults, applied to a scratch state so that the
        strings are the canonical ones (``'20.0'`` for ``Lambda = 20``).
        """
        index = self.index if index is None else index
        if index not in self._targets:
            scratch = ExplorerState()
            scratch.apply_query(self.lesson.steps[index].state)
            self._targets[index] = scratch.query()
        return dict(self._targets[index])

    def _check_index(self, index: int) -> int:
        if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < len(self):
            raise IndexError(f"step {index!r} does not exist: lesson `{self.lesson.name}` has "
                             f"steps 0 to {len(self) - 1}")
        return index

    def frames(self, index: int, frames: int) -> list[dict[str, str]]:
        """The queries of a smooth transition from the current state to step ``index``."""
        return transition_frames(self.state.query(), self.target(self._check_index(index)),
                                 frames)

    def goto(self, index: int) -> None:
        """Make step ``index`` current and apply its state at once."""
        self.index = self._check_index(index)
        self.apply(self.target())

    def apply(self, query: Mapping[str, str]) -> None:
        """Apply one query (a frame or a target) as one all-or-nothing change.

        Through :meth:`~app.state.ExplorerState.commit`, as a user's edit: a refused
        frame leaves the state as it was (and says why in ``state.refusal``); lesson
        states were checked at load, so this only happens if the state's rules changed.
        """
        changes = [(obj, name, query[name]) for obj, names in self.state.synced_objects()
                   for name in names if name in query]
        problem = self.state.commit(*changes)
        if problem:
            raise LessonError(f"lesson `{self.lesson.name}`: {problem}")

    def next_index(self) -> int:
        """The index ``next`` would go to (the last step stays the last)."""
        return min(self.index + 1, len(self) - 1)

    def prev_index(self) -> int:
        """The index ``prev`` would go to (the first step stays the first)."""
        return max(self.index - 1, 0)

    def next(self) -> None:
        self.goto(self.next_index())

    def prev(self) -> None:
        self.goto(self.prev_index())

    def highlight(self) -> Highlight | None:
        """The current step's highlight for the state as it is now."""
        return self.step.resolve_highlight(self.state.solve())
