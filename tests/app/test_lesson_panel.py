"""The lesson panel without a browser: it drives the explorer's state and escapes texts."""

from __future__ import annotations

import dataclasses

import pytest

import muI_core as core
from app import markup
from app.lessons import load_lessons


@pytest.fixture
def explorer(page_explorer):
    page_explorer.lessons.lesson = None  # each test starts without a lesson
    return page_explorer


def test_picking_a_lesson_applies_step_one_and_next_prev_follow(explorer):
    panel = explorer.lessons
    assert panel.keys.active is False and panel.url_query() == {}
    panel.picker.value = "why_plug"
    assert panel.keys.active is True and panel.step == 1
    assert explorer.state.configuration == "poiseuille" and explorer.state.numbers.beta == 0.8
    assert "Static channel" in explorer.status.object
    panel.go("next")
    assert explorer.state.numbers.beta == 0.95 and panel.url_query() == {"lesson": "why_plug",
                                                                     "step": "2"}
    assert [b.visible for b in panel.highlight.bands] == [True] * 4
    assert panel.highlight.bands[0].top == pytest.approx(1 - core.poiseuille(20.0, 0.95).y_c)
    panel.go("last")
    assert explorer.state.rheology.law == "linear" and panel.next_button.disabled
    panel.go("first")
    assert panel.prev_button.disabled and explorer.state.rheology.law == "full"
    panel.picker.value = None
    assert panel.runner is None and panel.keys.active is False
    assert not any(b.visible for b in panel.highlight.bands)


def test_answer_is_hidden_until_asked(explorer):
    panel = explorer.lessons
    panel.lesson = "shear_band"
    assert not panel.answer.visible
    panel.answer_button.clicks += 1
    assert panel.answer.visible
    panel.go("next")
    assert not panel.answer.visible


def test_deep_link_messages(explorer):
    panel = explorer.lessons
    assert panel.read_url({"lesson": ["fit_fails"], "step": ["3"]}) == []
    assert panel.step == 3 and explorer.state.numbers.alpha == 1
    (message,) = panel.read_url({"lesson": ["<b>x</b>"]})
    assert "names no lesson" in message and panel.lesson == "fit_fails"  # kept
    # Plain text, escaped where it becomes HTML (app.markup, as every URL message).
    assert "&lt;b&gt;x" in markup.paragraphs([message]) and "<b>" not in markup.paragraphs(
        [message])
    assert "from 1 to 5" in panel.read_url({"lesson": ["why_plug"], "step": ["9"]})[0]
    assert panel.step == 1 and explorer.state.configuration == "poiseuille"
    # A URL without a lesson (Back to before the lesson) closes it.
    assert panel.read_url({}) == [] and panel.lesson is None and panel.runner is None
    assert not any(b.visible for b in panel.highlight.bands)


def test_lesson_text_reaches_the_page_escaped(explorer):
    lesson = load_lessons()["shear_band"]
    evil = dataclasses.replace(lesson.steps[0], notice="<img src=x onerror=alert(1)>",
                               answer="<script>alert(2)</script>")
    lessons = {"evil": dataclasses.replace(lesson, name="evil", steps=(evil,))}
    from app.lesson_panel import LessonPanel

    panel = LessonPanel(explorer, lessons=lessons)
    panel.lesson = "evil"
    assert "<img" not in panel.text.object and "&lt;img src=x" in panel.text.object
    assert "<script>" not in panel.answer.object
