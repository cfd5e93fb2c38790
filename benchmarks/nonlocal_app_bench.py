"""Server-side cost of one slider move in the explorer, local μ(I) beside the nonlocal model.

One "move" is what a slider tick does on the server: ``ExplorerState.commit`` of a new value
(the solve, once, then the refresh of every widget and Bokeh source of the page, no browser).
Each configuration is measured in the local model and in the nonlocal model (both solvers,
the nonlocal overlay, the log view, the configuration's extra view) in the same run, CPU time
(``time.process_time``). The incline's θ is measured too: in the nonlocal model a new θ
recomputes the NGF Froude curve of the flow-rule view (60 solves at n = 101).

Run:  .venv/bin/python -m benchmarks.nonlocal_app_bench   (also part of ``make bench``)
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

#: (configuration, number moved, the two values it alternates between).
MOVES = (("plane_shear", "Lambda", (20.0, 21.0)), ("poiseuille", "Lambda", (20.0, 21.0)),
         ("inclined_plane", "Lambda", (20.0, 21.0)), ("inclined_plane", "theta", (25.0, 25.5)))


def _median(fn, repeat: int) -> float:
    fn()
    samples = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        samples.append(time.process_time() - t0)
    return statistics.median(samples)


def app_move_seconds(configuration: str, name: str, values, model: str, repeat: int) -> float:
    """Median CPU seconds of one committed change of ``name`` in a headless explorer."""
    from bokeh.document import Document

    from app.explorer import Explorer

    explorer = Explorer()
    explorer.__panel__().get_root(Document())  # the Bokeh models exist, as when served
    state = explorer.state
    assert not state.commit((state, "configuration", configuration), (state, "model", model))
    ticks = iter(range(10**9))

    def move():
        value = values[next(ticks) % 2]
        problem = state.commit((state.numbers, name, value))
        assert not problem, problem

    return _median(move, repeat)


def nonlocal_app_benchmarks(repeat: int = 15) -> list[tuple[str, float, float]]:
    """Print and return ``(label, local ms, nonlocal ms)`` per move of :data:`MOVES`."""
    rows = []
    print("\nexplorer, one slider move on the server (commit + refresh, CPU, median):")
    for configuration, name, values in MOVES:
        local = app_move_seconds(configuration, name, values, "local", repeat)
        ngf = app_move_seconds(configuration, name, values, "nonlocal", repeat)
        label = f"{configuration}, {name}"
        rows.append((label, local * 1e3, ngf * 1e3))
        print(f"  {label:28s} local {local * 1e3:7.1f} ms   nonlocal {ngf * 1e3:7.1f} ms")
    return rows


if __name__ == "__main__":
    nonlocal_app_benchmarks()
