"""The lesson files and the lesson engine (no browser).

Every number a lesson's text quotes is recomputed here from muI_core at the step's state
(the computations below call muI_core directly, not the app's status texts), and every
number of the text must be either such a declared value or one of the lesson's own input
values: a lesson cannot state a number nobody checked.
"""

from __future__ import annotations

import inspect
import math
import re

import numpy as np
import pytest

import muI_core as core
from app.lessons import (
    LESSON_DIR,
    QUANTITIES,
    LessonError,
    LessonRunner,
    load_lesson,
    load_lessons,
    transition_frames,
)
from app.state import ExplorerState

LESSONS = load_lessons()
STEPS = [(lesson, k, step) for lesson in LESSONS.values()
         for k, step in enumerate(lesson.steps, start=1)]
STEP_IDS = [f"{lesson.name}-{k}" for lesson, k, _ in STEPS]


def _state(step) -> ExplorerState:
    state = ExplorerState()
    assert state.apply_query(step.state) == []
    return state


def _rheology(state: ExplorerState) -> core.Rheology:
    p = state.parameters()
    return core.Rheology(p["mu_s"], p["mu_2"], p["I0"], phi_max=p["phi_max"], zeta=p["zeta"],
                         law=p["law"])


def _plane_shear(s):
    n = s.numbers
    return core.plane_shear(n.Lambda, n.alpha, n.epsilon, _rheology(s))


def _channel(s, law=None):
    r = _rheology(s)
    return core.poiseuille(s.numbers.Lambda, s.numbers.beta, r.with_law(law) if law else r)


def _fit(s):
    return float(core.lambda_critical_approx(s.numbers.alpha, s.numbers.epsilon, _rheology(s),
                                             method="fit"))


def _exact(s):
    return float(core.lambda_critical(s.numbers.alpha, s.numbers.epsilon, _rheology(s)))


def _nonlocal_shear(s):
    n = s.numbers
    return core.nonlocal_plane_shear(n.Lambda, n.alpha, n.epsilon, _rheology(s), A=n.A,
                                     form=s.form)


def _creep_decades(s):
    """Decades u* falls from the yield line y_c to the first node above the fixed plate."""
    r = _nonlocal_shear(s)
    return math.log10(float(np.interp(r.y_c, r.y, r.u)) / r.u[1])


def _pouliquen_h_stop(s):
    """Pouliquen (1999), Eq. 2: h_stop = L (tan θ2 − tan θ)/(tan θ − tan θ1), in grains d
    (glass beads: L = 0.825 mm, θ1 = 20.9°, θ2 = 32.76°, d = 0.53 mm, Jop et al. 2005)."""
    rule, t = core.POULIQUEN_GLASS_BEADS, math.tan(math.radians(s.numbers.theta))
    t1, t2 = math.tan(math.radians(rule.theta_1)), math.tan(math.radians(rule.theta_2))
    return rule.L * (t2 - t) / (t - t1) / rule.d


def _ngf_h_stop(s):
    """Kamrin & Henann (2015): the lowest mode sin(π z/2h) of A²d² g'' = (μs − tan θ) g with
    g(0) = 0, g'(h) = 0 grows iff h > (π/2) A d/√(tan θ − μs) (written here, not the core's)."""
    return 0.5 * math.pi * s.numbers.A / math.sqrt(math.tan(math.radians(s.numbers.theta))
                                                   - _rheology(s).mu_s)


def _incline(s, solver=core.inclined_plane, **kw):
    return solver(s.numbers.theta, s.numbers.Lambda, _rheology(s), **kw)
def _transient(s, kind):
    """The start-up or stop of the step's configuration, with the solvers' own defaults
    (n = 201, as the app's panel; the stop's extra inputs at the registry's defaults)."""
    entry = core.CONFIGURATIONS[s.configuration]
    numbers = {q.name: getattr(s.numbers, q.name) for q in entry.numbers}
    return entry.run(kind=kind, rheology=_rheology(s), **numbers)


#: Each quantity a lesson may quote, computed with muI_core at the step's state.
COMPUTE = {
    "Lambda": lambda s: s.numbers.Lambda,
    "beta": lambda s: s.numbers.beta,
    "Lambda_critical": _exact,
    "y_c": lambda s: _plane_shear(s).y_c,
    "shear_stress": lambda s: _plane_shear(s).shear_stress,
    "flowing_thickness": lambda s: _plane_shear(s).flowing_thickness,
    # The fitted constant of Eq. 22 has one home: muI_core's default for the fit.
    "fit_constant": lambda s: inspect.signature(core.lambda_critical_approx).parameters["A"]
    .default,
    # The exact small-alpha*epsilon limit, written here from the paper's symbols.
    "asymptotic_constant": lambda s: math.sqrt(2 * (_rheology(s).mu_2 - _rheology(s).mu_s)
                                               / (_rheology(s).mu_s * _rheology(s).I0)),
    "fit_Lambda_critical": _fit,
    "fit_error_percent": lambda s: 100 * abs(_fit(s) - _exact(s)) / _exact(s),
    "u_max": lambda s: _channel(s).u_max,
    "u_max_linear": lambda s: _channel(s, "linear").u_max,
    "u_max_excess_percent": lambda s: 100 * (_channel(s).u_max / _channel(s, "linear").u_max
                                             - 1),
    "plug_half_width": lambda s: _channel(s).plug_half_width,
    "beta_min": lambda s: math.sqrt(2 * _rheology(s).mu_s),
    "beta_max": lambda s: math.sqrt(2 * _rheology(s).mu_2),
    # Flow threshold of the gradient: beta^2 = -K H / P0 = 2 mu_s.
    "K_min": lambda s: 2 * _rheology(s).mu_s * s.si.P0 / s.si.H,
    # the nonlocal model (NGF) and the incline
    "creep_length": lambda s: _nonlocal_shear(s).creep_length,
    "creep_decades": _creep_decades,
    "nonlocal_shear_stress": lambda s: _nonlocal_shear(s).shear_stress,
    "froude": lambda s: _incline(s).froude,
    "nonlocal_froude": lambda s: _incline(s, core.nonlocal_inclined_plane, A=s.numbers.A,
                                          form=s.form).froude,
    "h_stop": _ngf_h_stop,
    "h_stop_pouliquen": _pouliquen_h_stop,
    # Pouliquen's flow rule Fr = beta h/h_stop (beta = 0.136 for glass beads)
    "pouliquen_froude": lambda s: core.POULIQUEN_GLASS_BEADS.beta * s.numbers.Lambda
    / _pouliquen_h_stop(s),
    "time_to_steady": lambda s: _transient(s, "start_up").time_to_steady,
    # In the unit of one grain, rho U0 d / P0 = T / Lambda (T = rho U0 H / P0, H = Lambda d).
    "Lambda_time_to_steady": lambda s: s.numbers.Lambda * _transient(s, "start_up")
    .time_to_steady,
    "t_stop": lambda s: _transient(s, "stop").t_stop,
}

#: A number in running text: not part of a symbol (U0, I0, 2μs, √(2...), β²/2).
NUMBER = re.compile(r"(?<![\w.^/²])(\d+(?:\.\d+)?)(?![\w(/²])")
#: References to the paper's sections, equations, figures and claims are not quantities.
REFERENCE = re.compile(r"\b(?:Sect|Eqs?|Fig)\.\s*\d+(?:\.\d+)?(?:-\d+(?:\.\d+)?)?")


def test_the_lessons_the_issue_names_exist_each_with_steps():
    # issue 12: a shear band appears, why a plug, when the fit fails, the channel that does
    # not flow, creep the local model misses, how long until steady, h_stop on a slope
    assert {"shear_band", "why_plug", "fit_fails", "channel_does_not_flow", "creep",
            "start_up", "h_stop"} <= set(LESSONS)
    assert len({lesson.order for lesson in LESSONS.values()}) == len(LESSONS)  # one order each
    assert {p.stem for p in LESSON_DIR.glob("*.toml")} == set(LESSONS)
    assert all(len(lesson.steps) >= 3 for lesson in LESSONS.values())
    assert set(COMPUTE) == QUANTITIES


@pytest.mark.parametrize(("lesson", "k", "step"), STEPS, ids=STEP_IDS)
def test_every_quoted_value_is_what_muI_core_computes(lesson, k, step):
    state = _state(step)
    for name, printed in step.values.items():
        value = COMPUTE[name](state)
        decimals = len(printed.split(".")[1]) if "." in printed else 0
        assert abs(value - float(printed)) <= 0.5 * 10.0 ** -decimals * (1 + 1e-9), (
            f"{lesson.name} step {k}: {name} is {value!r}, the text says {printed}")


def _unchecked_numbers(texts, values, inputs) -> list[str]:
    return [number for text in texts for number in NUMBER.findall(REFERENCE.sub("", text))
            if number not in values and float(number) not in inputs]


def _inputs(lesson) -> set[float]:
    return {abs(float(v)) for s in lesson.steps for v in s.state.values()
            if re.fullmatch(r"-?[\d.]+(e-?\d+)?", v)}


@pytest.mark.parametrize(("lesson", "k", "step"), STEPS, ids=STEP_IDS)
def test_every_number_in_a_step_is_checked(lesson, k, step):
    """A number of a step's text is one of the lesson's inputs or a value checked above."""
    texts = (step.title, step.notice, step.question, step.answer)
    assert _unchecked_numbers(texts, set(step.values.values()), _inputs(lesson)) == [], (
        f"{lesson.name} step {k}: numbers neither an input of the lesson nor in [steps.values]")


@pytest.mark.parametrize("lesson", LESSONS.values(), ids=list(LESSONS))
def test_every_number_in_a_title_or_summary_is_checked(lesson):
    values = {v for step in lesson.steps for v in step.values.values()}
    assert _unchecked_numbers((lesson.title, lesson.summary), values, _inputs(lesson)) == []


@pytest.mark.parametrize(("lesson", "k", "step"), STEPS, ids=STEP_IDS)
def test_declared_regime_holds(lesson, k, step):
    assert step.regime is not None, f"{lesson.name} step {k}: say which regime it shows"
    assert _state(step).solve().regime == step.regime


def test_the_section_5_3_lesson_is_the_papers_example():
    # Sect. 5.3 of the paper: H = 0.1 m, d = 0.5 mm, P0 = 100 Pa, K = -100 Pa/m
    # (docs/paper-check.md, Q08-Q10): Lambda = 200, beta = sqrt(0.1) = 0.316, static.
    first = LESSONS["channel_does_not_flow"].steps[0]
    state = _state(first)
    assert state.numbers.Lambda == pytest.approx(200.0)
    assert state.numbers.beta == pytest.approx(math.sqrt(0.1))
    assert state.solve().regime == "static"


# ------------------------------------------------------------------ loader errors
GOOD_STEP = """
[[steps]]
title = "One"
state = { configuration = "plane_shear", Lambda = 20 }
highlight = "static_bed"
notice = "n"
question = "q"
answer = "a"
"""
HEADER = 'title = "T"\nsummary = "S"\n'


def _edited(old: str, new: str) -> str:
    """The minimal valid lesson file with ``old`` replaced by ``new`` in its step."""
    assert old in GOOD_STEP
    return HEADER + GOOD_STEP.replace(old, new)


def _with_field(line: str) -> str:
    """The minimal valid lesson file with one more line in its step."""
    return _edited('answer = "a"', 'answer = "a"\n' + line)


@pytest.mark.parametrize(("text", "expected"), [
    (_with_field('colour = "red"'), r"step 1 \('One'\): unknown field `colour`"),
    (_edited('question = "q"\n', ""), r"step 1 \('One'\): missing field `question`"),
    ('summary = "S"\n' + GOOD_STEP, r"bad\.toml: missing field `title`"),
    (_edited("Lambda = 20", "Lambda = -3"),
     r"step 1 \('One'\): field `state`: URL parameter \"Lambda=-3\" was ignored"),
    (_edited("Lambda = 20", "Lambda = 20, colour = 3"),
     r'field `state`: URL parameter "colour" is unknown'),
    (_edited('"static_bed"', '"bedrock"'), r"field `highlight` = 'bedrock' is not a region"),
    (_edited('"static_bed"', "[0.5, 0.2]"), r"must be \[bottom, top\]"),
    (_edited("Lambda = 20", "Lambda = 5"),
     r"field `highlight` = 'static_bed' does not exist in this state \(regime 'full'\)"),
    (_with_field('regime = "full"'), r"field `regime` = 'full', but this state gives 'localized'"),
    (_with_field("values = { y_c = 0.5 }"), r"field `values.y_c` must be the number as printed"),
    (_with_field('values = { speed = "1" }'), r"field `values.speed` is not a known quantity"),
    (_edited('notice = "n"', 'notice = "  "'), r"field `notice` is empty"),
    (_edited('notice = "n"', "notice = 3"), r"`notice` must be a str"),
    (HEADER + "steps = []\n", r"bad\.toml: field `steps` is empty"),
    (_with_field('action = "explode"'), r"field `action` = 'explode' is not one of start_up, stop"),
    (_edited('title = "One"', 'title = "One'), r"bad\.toml: not valid TOML"),
])
def test_an_invalid_lesson_file_is_an_error_naming_file_step_and_field(tmp_path, text,
                                                                        expected):
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(LessonError, match=expected) as info:
        load_lesson(path)
    assert info.value.args[0].startswith("bad.toml")


def test_a_valid_minimal_file_loads(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(_edited('"static_bed"', "[0.1, 0.3]"), encoding="utf-8")
    lesson = load_lesson(path)
    assert lesson.name == "mine" and lesson.steps[0].state == {"configuration": "plane_shear",
                                                               "Lambda": "20"}
    assert lesson.steps[0].highlight == (0.1, 0.3)
    with pytest.raises(TypeError):  # read-only mappings
        lesson.steps[0].state["Lambda"] = "3"


# -------------------------------------------------------------------- the runner
def test_a_step_shows_the_same_state_whatever_the_user_did_before():
    lesson = LESSONS["why_plug"]
    fresh, touched = ExplorerState(), ExplorerState()
    touched.apply_query({"units": "si", "law": "linear", "mu_s": "0.3", "Lambda": "7"})
    for state in (fresh, touched):
        LessonRunner(state, lesson).goto(1)
    assert fresh.query() == touched.query()
    assert fresh.numbers.beta == 0.95 and fresh.rheology.law == "full"


def test_next_prev_goto_and_their_bounds():
    runner = LessonRunner(ExplorerState(), LESSONS["shear_band"])
    runner.prev()
    assert runner.index == 0 and runner.state.numbers.Lambda == 5
    for _ in range(10):
        runner.next()
    assert runner.index == len(runner) - 1
    assert runner.state.numbers.alpha == 0.632
    runner.goto(2)
    assert runner.state.solve().regime == "localized"
    highlight = runner.highlight()
    assert highlight.kind == "y_band" and highlight.top == pytest.approx(
        core.plane_shear(20.0, 0.158, 0.00736).y_c)
    for bad in (-1, 5, 1.5, True):
        with pytest.raises(IndexError, match="shear_band"):
            runner.goto(bad)


def test_transition_frames_interpolate_in_log_space_for_log_numbers():
    frames = transition_frames({"Lambda": "5", "beta": "0.8", "configuration": "plane_shear"},
                               {"Lambda": "500", "beta": "1.0", "configuration": "poiseuille"},
                               4)
    assert len(frames) == 4
    lam = [float(f["Lambda"]) for f in frames]
    assert lam[:3] == pytest.approx([5 * 10 ** 0.5, 50.0, 5 * 10 ** 1.5], rel=1e-12)
    assert [float(f["beta"]) for f in frames] == pytest.approx([0.85, 0.9, 0.95, 1.0])
    assert all(f["configuration"] == "poiseuille" for f in frames)
    assert frames[-1] == {"Lambda": "500", "beta": "1.0", "configuration": "poiseuille"}
    # negative or non-log numbers move linearly
    assert transition_frames({"K": "-100"}, {"K": "-1000"}, 2)[0]["K"] == "-550.0"
    with pytest.raises(ValueError, match="frames"):
        transition_frames({}, {}, 0)


@pytest.mark.parametrize("name", list(LESSONS))
def test_every_transition_frame_is_a_valid_state(name):
    lesson = LESSONS[name]
    runner = LessonRunner(ExplorerState(), lesson)
    order = [*range(len(runner)), *reversed(range(len(runner) - 1))]
    for index in order:
        for frame in runner.frames(index, 6):
            assert runner.state.apply_query(frame) == []
        runner.index = index
        assert runner.state.query() == runner.target()


def test_the_readme_example_is_a_valid_lesson_file(tmp_path):
    readme = (LESSON_DIR.parents[1] / "README.md").read_text(encoding="utf-8")
    example = re.search(r"## Lessons\n.*?```toml\n(.*?)```", readme, re.S).group(1)
    path = tmp_path / "readme_example.toml"
    path.write_text(example, encoding="utf-8")
    lesson = load_lesson(path)
    assert lesson.steps[0].highlight == "static_bed" and lesson.order == 1
