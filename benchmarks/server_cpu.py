"""Server CPU time per slider move: the explorer beside the bare Panel page, same run.

One protocol session (``benchmarks/load.py``'s :class:`~benchmarks.load.ProtocolSession`,
what a browser tab is to the server) per page moves its slider ``--moves`` times, each
move sent when the previous one is answered and its messages have settled (a pause of
``--gap`` s). The server's process CPU time (user + system, ``/proc``) over the moves,
minus its idle CPU over as long (measured before and after, no move; the lower kept),
divided by the moves, is the CPU a move costs: robust on a loaded machine, where the
wall clock is not.

With ``--profile OUT`` the server runs under :mod:`cProfile` on its CPU clock
(``time.process_time``) and writes the statistics to ``OUT`` when it stops (read them
with ``python -m pstats OUT``).

Run::

    .venv/bin/python benchmarks/server_cpu.py                 # 200 moves of each page
    .venv/bin/python benchmarks/server_cpu.py --moves 100 --profile /tmp/explorer.prof

Loopback only; bounded (``--moves`` <= 1000).
"""

from __future__ import annotations

import argparse
import asyncio
import cProfile
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import serving  # noqa: E402
from benchmarks.load import EXPLORER, FLOOR, ProtocolSession, Target  # noqa: E402

__all__ = ["measure", "main"]

MAX_MOVES = 1000


async def _idle_per_s(server: serving.Server, seconds: float = 2.0) -> float:
    """The server's CPU seconds per second while nothing is asked of it."""
    idle0 = server.sample()
    await asyncio.sleep(seconds)
    idle1 = server.sample()
    return (idle1.cpu - idle0.cpu) / (idle1.time - idle0.time)


async def _cpu_per_move(server: serving.Server, target: Target, moves: int,
                        gap: float) -> tuple[float, float]:
    """(CPU ms per move net of idle, idle CPU ms per s) of ``server`` for ``target``."""
    session = ProtocolSession(server.url, target.path, target.source)
    await session.open()
    try:
        slider = session.find(css_class=target.slider)
        for value in target.values[:3]:  # warm up (first solves, first messages)
            await session.move(slider, value)
            await asyncio.sleep(gap)
        await asyncio.sleep(2.0)  # the previous run's session is destroyed meanwhile
        idle_before = await _idle_per_s(server)
        before = server.sample()
        for i in range(moves):
            await session.move(slider, target.values[i % len(target.values)])
            await asyncio.sleep(gap)
        after = server.sample()
        # Idle CPU read before and after the moves, the lower one kept: a stray burst in
        # one window (a garbage collection, the previous session's teardown) would be
        # subtracted from every move.
        idle_per_s = min(idle_before, await _idle_per_s(server))
        busy = (after.cpu - before.cpu) - idle_per_s * (after.time - before.time)
        return 1e3 * busy / moves, 1e3 * idle_per_s
    finally:
        await session.close()


#: A closed session is destroyed within ~1.5 s (before the next run's idle reading), so that
#: its teardown does not land in another run's figures.
QUICK_CLEANUP = ("--check-unused-sessions", "500", "--unused-session-lifetime", "1000")


def measure(moves: int = 200, gap: float = 0.03, rounds: int = 2,
            extra: tuple[str, ...] = QUICK_CLEANUP) -> dict:
    """CPU ms per move of the explorer and of the bare page, one server, interleaved."""
    with serving.serve(extra=extra, scripts=["benchmarks/floor_app.py"]) as server:
        out = {}
        for target in [FLOOR, *[EXPLORER, FLOOR] * rounds]:
            ms, idle = asyncio.run(_cpu_per_move(server, target, moves, gap))
            out.setdefault(target.label, []).append((ms, idle))
        return out


def _serve_profiled(out: str, args: list[str]) -> None:
    """``panel serve ARGS`` under cProfile on the CPU clock; stats to ``out`` on exit."""
    from app.cli import command

    cmd = command(args)
    sys.argv = ["panel", *cmd[cmd.index("serve"):]]
    prof = cProfile.Profile(time.process_time)
    import signal

    from panel.command import main as panel_main

    signal.signal(signal.SIGTERM, lambda *a: (_ for _ in ()).throw(KeyboardInterrupt()))
    prof.enable()
    try:
        panel_main()
    except (KeyboardInterrupt, SystemExit):
        pass
    finally:
        prof.disable()
        prof.dump_stats(out)


def main() -> None:
    if len(sys.argv) > 2 and sys.argv[1] == "--serve-profiled":
        _serve_profiled(sys.argv[2], sys.argv[3:])
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=200)
    ap.add_argument("--gap", type=float, default=0.03, help="pause after each reply [s]")
    ap.add_argument("--rounds", type=int, default=2, help="explorer runs, between bare ones")
    ap.add_argument("--profile", metavar="OUT", help="profile the server (explorer only)")
    args = ap.parse_args()
    if not 0 < args.moves <= MAX_MOVES:
        raise SystemExit(f"--moves must be in 1..{MAX_MOVES}")
    if args.profile:
        _profile(args)
        return
    res = measure(args.moves, args.gap, args.rounds)
    print(f"server CPU per slider move [ms] (net of idle), {args.moves} moves each")
    for label, runs in res.items():
        print(f"  {label:28s} median {statistics.median(ms for ms, _ in runs):6.2f}: "
              + "  ".join(f"{ms:.2f}" for ms, _ in runs)
              + f"  (idle {max(idle for _, idle in runs):.1f} ms/s)")
    floor, ours = (statistics.median(ms for ms, _ in res[t.label]) for t in (FLOOR, EXPLORER))
    print(f"  explorer / bare page: {ours / floor:.2f}")


def _profile(args) -> None:
    """Explorer moves against a server run under cProfile (``--serve-profiled``)."""
    import subprocess
    import tempfile

    port = serving.free_port()
    cmd = [sys.executable, __file__, "--serve-profiled", args.profile, "--port", str(port),
           "--address", "127.0.0.1", "--allow-websocket-origin", f"127.0.0.1:{port}",
           "--liveness", "--num-procs", "1"]
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as log:
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    try:
        base = f"http://127.0.0.1:{port}"
        serving.wait_live(base + "/liveness", proc)
        server = serving.Server(url=base, pids=[proc.pid])
        ms, _ = asyncio.run(_cpu_per_move(server, EXPLORER, args.moves, args.gap))
        print(f"explorer (profiled, slower): {ms:.2f} ms CPU per move")
    finally:
        serving.stop(proc, timeout=60)
    print(f"profile in {args.profile} (log {log.name})")


if __name__ == "__main__":
    main()
