"""The app's start-up panel: does a computation stall the server loop? Cold and cached costs.

A 5 ms ticker coroutine runs on an asyncio loop (as Panel's server loop) while the panel
computes a time_to_steady sweep (16 start-ups at n = 101) the way a click does
(``TransientPanel.sweep``: in the shared thread pool, awaited); its worst and 95th-percentile
delay beyond 5 ms is the longest a user's event would wait. Baseline, same run: the same
sweep called on the loop itself (what a plain callback would do). Loop delays are wall
time (what a user waits); the costs are CPU time of this process.

Run: ``.venv/bin/python benchmarks/transient_panel_bench.py`` (also part of ``make bench``).
"""

from __future__ import annotations

import asyncio
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

__all__ = ["transient_panel_benchmark"]

TICK = 0.005


async def _ticker(delays: list[float], stop: asyncio.Event) -> None:
    while not stop.is_set():
        t0 = time.perf_counter()
        await asyncio.sleep(TICK)
        delays.append(time.perf_counter() - t0 - TICK)


async def _stalls(work) -> tuple[list[float], float]:
    """Loop delays of the ticker while ``await work()`` runs, and its wall time."""
    delays: list[float] = []
    stop = asyncio.Event()
    ticker = asyncio.create_task(_ticker(delays, stop))
    await asyncio.sleep(0.05)
    delays.clear()
    t0 = time.perf_counter()
    await work()
    wall = time.perf_counter() - t0
    stop.set()
    await ticker
    return delays, wall


def _row(label: str, delays: list[float], wall: float) -> str:
    p95 = statistics.quantiles(delays, n=20)[-1] if len(delays) >= 20 else max(delays)
    return (f"  {label:46s} worst {max(delays) * 1e3:7.1f} ms, p95 {p95 * 1e3:6.1f} ms "
            f"over {wall:5.2f} s ({len(delays)} ticks)")


def transient_panel_benchmark(lambdas=(23.0, 29.0, 37.0)) -> None:
    """Print the loop stalls of a sweep off the loop beside on the loop, and the caches' gain."""
    from app import transient_panel as tp
    from app.explorer import Explorer

    explorer = Explorer()
    panel, state = explorer.transient, explorer.state
    state.commit((state, "configuration", "poiseuille"))
    print("\napp transient panel (issue 11): server loop while a sweep computes "
          f"({tp.SWEEP_POINTS} start-ups, n = {tp.SWEEP_GRID}):")
    for Lambda in lambdas:  # a cold cache each time: a new Lambda
        state.commit((state.numbers, "Lambda", Lambda))
        job = panel.sweep_job()
        off, wall_off = asyncio.run(_stalls(panel.sweep))

        async def on_loop(job=job):
            tp.time_to_steady_sweep.__wrapped__(job)

        on, wall_on = asyncio.run(_stalls(on_loop))
        print(_row(f"Lambda={Lambda:g}: off the loop (the panel)", off, wall_off))
        print(_row("          baseline: on the loop", on, wall_on))
    state.commit((state.numbers, "Lambda", 41.0))
    t0 = time.process_time()
    asyncio.run(panel.run("start_up"))
    cold = time.process_time() - t0
    state.commit((state.numbers, "Lambda", 40.0))
    state.commit((state.numbers, "Lambda", 41.0))  # back: the cached result is replayed
    t0 = time.process_time()
    asyncio.run(panel.run("start_up"))
    replay = time.process_time() - t0
    print(f"  start-up click, n = {tp.TRANSIENT_POINTS}: cold {cold * 1e3:6.0f} ms CPU "
          f"(with its sweep), replay from the cache {replay * 1e3:5.1f} ms")


if __name__ == "__main__":
    transient_panel_benchmark()
