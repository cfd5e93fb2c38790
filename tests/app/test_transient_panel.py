"""The start-up / stop panel without a browser: off the loop, cancelling, cache, errors.

The reference numbers are muI_core's own transients called directly (the panel must show
what the core computes, for the inputs on the page); the transients themselves are checked
against independent solutions in tests/test_transient.py.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import threading

import numpy as np
import pytest

import muI_core as core
from app import transient_panel as tp
from app.explorer import Explorer
from app.views import VIEWS


def _run(coroutine):
    """``asyncio.run`` in a thread of its own: earlier tests (Playwright's sync API) may leave
    an event loop running in the main thread, where ``asyncio.run`` refuses to start."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(asyncio.run, coroutine).result()


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


@pytest.fixture
def panel(explorer):
    explorer.state.reset()
    explorer.state.commit((explorer.state, "configuration", "plane_shear"))
    explorer.transient.cancel()
    return explorer.transient


class Gate:
    """Stands for :func:`app.transient_panel.transient`: blocks until released, says where."""

    def __init__(self):
        self.solve = tp.transient
        self.started, self.release, self.threads = threading.Event(), threading.Event(), []

    def __call__(self, job):
        self.threads.append(threading.current_thread().name)
        self.started.set()
        assert self.release.wait(10)
        return self.solve(job)


async def _start(panel, kind, gate):
    """Start ``panel.run(kind)`` as a task and wait (ticking the loop) until the job runs."""
    task = asyncio.create_task(panel.run(kind))
    ticks = 0
    while not gate.started.is_set():
        await asyncio.sleep(0.001)  # the loop runs while the job is in the pool
        ticks += 1
    return task, ticks


def test_the_job_runs_in_the_pool_while_the_loop_keeps_running(panel, monkeypatch):
    gate = Gate()
    monkeypatch.setattr(tp, "transient", gate)
    explorer = panel.explorer

    async def scenario():
        task, _ = await _start(panel, "start_up", gate)
        assert panel.computing and "Computing" in panel.status.object
        ticks = 0
        for _ in range(20):  # the loop serves other callbacks while the job is held
            await asyncio.sleep(0.001)
            ticks += 1
        assert not task.done() and ticks == 20
        assert await panel.run("start_up") is False  # a second click starts nothing
        gate.release.set()
        assert await task is True

    _run(scenario())
    assert len(gate.threads) == 1 and gate.threads[0].startswith("muI-transient")
    reference = core.start_up_plane_shear(20.0, 0.158, 0.00736)  # the page's defaults
    r = panel.result
    assert panel.kind == "start_up" and not panel.computing
    assert r.time_to_steady == pytest.approx(reference.time_to_steady, rel=1e-12)
    assert f"time to steady state {reference.time_to_steady:.3g}" in panel.status.object
    # Frame 0 is drawn at once, at rest; scrubbing draws frame k over the steady profile.
    source = explorer.profiles.transient
    assert explorer.profiles.transient_line.visible and np.all(np.asarray(source.data["u"]) == 0)
    panel.player.value = 60
    np.testing.assert_allclose(source.data["u"], reference.u[60], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(source.data["y"], reference.y)
    assert f"t = {reference.t[60]:.3g} of {reference.t[-1]:.3g}" in panel.status.object


def test_an_input_change_cancels_the_job_and_removes_the_line(panel, monkeypatch):
    explorer, state = panel.explorer, panel.explorer.state
    _run(panel.run("start_up"))  # an animation of the defaults is shown
    assert explorer.profiles.transient_line.visible
    gate = Gate()
    monkeypatch.setattr(tp, "transient", gate)

    async def scenario():
        state.commit((state.numbers, "Lambda", 30.0))
        assert not explorer.profiles.transient_line.visible and panel.result is None
        task, _ = await _start(panel, "start_up", gate)
        state.commit((state.numbers, "Lambda", 40.0))  # moved while computing
        assert not panel.computing  # a new click may start at once
        gate.release.set()
        await task

    _run(scenario())
    # The job of Lambda = 30 finished, its outcome was dropped: nothing of it is drawn.
    assert panel.result is None and panel.kind is None
    assert list(explorer.profiles.transient.data["u"]) == []
    assert not explorer.profiles.transient_line.visible and panel.status.object == ""
    assert not panel.player.visible


def test_a_refused_change_keeps_the_animation(panel):
    _run(panel.run("start_up"))
    state = panel.explorer.state
    shown = panel.result
    assert state.commit((state.numbers, "Lambda", -1.0)) != ""  # refused: nothing changed
    assert panel.result is shown and panel.explorer.profiles.transient_line.visible


def test_results_are_cached_per_parameter_set(panel):
    tp.transient.cache_clear()
    _run(panel.run("stop"))
    first = panel.result
    state = panel.explorer.state
    state.commit((state.numbers, "Lambda", 30.0))
    state.commit((state.numbers, "Lambda", 20.0))
    _run(panel.run("stop"))
    assert panel.result is first and tp.transient.cache_info().hits == 1
    reference = core.stop_plane_shear(20.0, 0.158, 0.00736)
    assert first.t_stop == pytest.approx(reference.t_stop, rel=1e-12)
    assert f"t_stop = {reference.t_stop:.3g}" in panel.status.object


def test_an_error_of_the_core_is_a_message_and_nothing_else_changes(panel):
    state, profiles = panel.explorer.state, panel.explorer.profiles
    assert state.commit((state, "configuration", "inclined_plane"),
                        (state.numbers, "theta", 40.0)) == ""  # no steady state: shown
    before = (state.query(), dict(profiles.source.data), panel.explorer.status.object)
    _run(panel.run("start_up"))
    text = panel.message.object
    assert panel.message.visible and "theta" in text and "&lt; 32.76" in text  # escaped
    assert "<" not in text.replace("<p>", "").replace("</p>", "")
    assert panel.result is None and not profiles.transient_line.visible
    assert (state.query(), dict(profiles.source.data), panel.explorer.status.object) == before


def test_the_stop_input_is_the_registry_s_and_moving_it_cancels(panel):
    state = panel.explorer.state
    state.commit((state, "configuration", "inclined_plane"))
    box = panel.stop_inputs["theta_stop"]
    assert box.visible and box.value == 15.0
    _run(panel.run("stop"))
    assert panel.result.t_stop == pytest.approx(
        core.stop_inclined_plane(25.0, 20.0, theta_stop=15.0).t_stop, rel=1e-12)
    box.value = 10.0
    assert panel.result is None
    _run(panel.run("stop"))
    assert panel.result.t_stop == pytest.approx(
        core.stop_inclined_plane(25.0, 20.0, theta_stop=10.0).t_stop, rel=1e-12)
    state.commit((state, "configuration", "plane_shear"))
    assert not box.visible
    box.value = 15.0


@pytest.mark.parametrize("key", list(core.CONFIGURATIONS))
def test_every_configuration_gets_its_buttons_and_sweep_from_the_registries(panel, key):
    state = panel.explorer.state
    state.commit((state, "configuration", key))
    entry = core.CONFIGURATIONS[key]
    for kind, button in panel.buttons.items():
        assert button.visible == (entry.solver(kind) is not None)
    name = VIEWS[key].transient_sweep
    assert panel.sweep_button.visible == (name is not None)
    assert name in {q.name for q in entry.numbers}
    shown = [number for number, plot in panel.sweeps.items() if plot.pane.visible]
    assert shown == [name]
    assert panel.sweeps[name].figure.xaxis.axis_label == entry.number(name).label


def test_the_sweep_is_the_core_s_time_to_steady_across_the_number(panel):
    state = panel.explorer.state
    state.commit((state, "configuration", "poiseuille"), (state.numbers, "beta", 1.0))
    assert _run(panel.sweep()) is True
    x, t = (np.asarray(panel.sweeps["beta"].source.data[k]) for k in ("x", "t"))
    r = core.GLASS_BEADS
    lo, hi = np.sqrt(2 * r.mu_s), np.sqrt(2 * r.mu_2)  # the channel's flow window
    assert 12 <= x.size <= tp.SWEEP_POINTS and lo < x.min() and x.max() < hi
    assert np.all(np.diff(t) > 0)  # a steeper gradient, a longer start-up
    k = x.size // 2
    assert t[k] == pytest.approx(core.start_up_poiseuille(20.0, x[k], n=tp.SWEEP_GRID)
                                 .time_to_steady, rel=1e-12)
    assert panel.sweeps["beta"].marker.location == 1.0
    # Another beta: same sweep (beta is swept), the marker moves; another Lambda: cleared.
    state.commit((state.numbers, "beta", 1.05))
    assert len(panel.sweeps["beta"].source.data["x"]) == x.size
    assert panel.sweeps["beta"].marker.location == 1.05
    state.commit((state.numbers, "Lambda", 30.0))
    assert len(panel.sweeps["beta"].source.data["x"]) == 0


def test_a_lesson_step_with_an_action_starts_it(explorer):
    explorer.transient.cancel()
    # (in a thread of its own: outside a server pn.state.execute schedules the job on the
    # thread's running loop, and Playwright's sync API may have left one in the main thread)
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        opened = pool.submit(explorer.lessons.read_url, {"lesson": "start_up", "step": "4"})
        assert opened.result() == []
    reference = core.stop_plane_shear(20.0, 0.158, 0.00736)
    assert explorer.transient.kind == "stop"
    assert explorer.transient.result.t_stop == pytest.approx(reference.t_stop, rel=1e-12)
    explorer.lessons.read_url({})


def test_si_mode_gives_the_times_in_seconds(panel):
    state = panel.explorer.state
    assert state.commit((state, "units", "si")) == ""
    _run(panel.run("start_up"))
    si = state.si
    # T = rho U0 H / P0 with the bulk density rho = phi_max rho_s (muI_core.transient's unit).
    T = state.rheology.phi_max * si.rho_s * si.U0 * si.H / si.P0
    r = panel.result
    assert f"time_to_steady = {r.time_to_steady * T:.3g} s" in panel.status.object
    assert f"t = {r.t[0] * T:.3g} s" in panel.status.object
    # The frame is drawn in the steady profile's axes (mm, m/s): at t = 2 time_to_steady it
    # lies within 1 % of the plotted steady profile.
    panel.player.value = r.t.size - 1
    profiles = panel.explorer.profiles
    y, u = (np.asarray(profiles.transient.data[k]) for k in ("y", "u"))
    steady_y, steady_u = (np.asarray(profiles.source.data[k]) for k in ("y", "u"))
    assert y[-1] == pytest.approx(steady_y[-1]) and y[-1] == pytest.approx(si.H * 1e3)
    assert np.max(np.abs(u - np.interp(y, steady_y, steady_u))) <= 0.011 * np.max(steady_u)
