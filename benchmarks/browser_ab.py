"""Two servers of the explorer side by side in one browser: slider → painted frame, A vs B.

For a change to the painting, measured the way ``benchmarks/browser_latency.py`` measures
one server (same cases, page instrumentation and Chromium counters), but with the cases of
two servers (e.g. ``main`` and a branch) interleaved in each round, so that the shared
machine's load drifts hit both alike. Reports per slider and server: painted median and
p95 [ms] and the renderer main thread's work per change (task time [ms], style
recalculations).

Run (each server serving ``/explorer`` and ``/floor_app``, e.g. ``python -m app.cli
benchmarks/floor_app.py --port 5101`` in each worktree)::

    .venv/bin/python benchmarks/browser_ab.py --a http://127.0.0.1:5101 \\
        --b http://127.0.0.1:5102 [--samples 36] [--rounds 3]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import browser_latency as bl  # noqa: E402

__all__ = ["compare", "main"]


def compare(urls: dict[str, str], samples: int = 36, rounds: int = 3,
            pause_ms: int = 40) -> dict:
    """Interleaved rounds over :data:`browser_latency.CASES` × ``urls``; figures by case."""
    from playwright.sync_api import sync_playwright

    out: dict = {}
    per_round = max(5, samples // rounds)
    with sync_playwright() as pw, tempfile.TemporaryDirectory() as udd:
        ctx, page, cdp = bl.open_browser(pw, udd)
        for _ in range(rounds):
            for label, path, slider, source, values in bl.CASES:
                for name, url in urls.items():
                    bl._open(page, url + path, slider, source)
                    page.evaluate(bl.CHANGES_JS, {"n": 3, "values": values, "pause": pause_ms})
                    before = bl._metrics(cdp)
                    ms = page.evaluate(bl.CHANGES_JS, {"n": per_round, "values": values,
                                                       "pause": pause_ms})
                    after = bl._metrics(cdp)
                    rec = out.setdefault(label, {}).setdefault(
                        name, {"paint": [], "task_s": 0.0, "recalcs": 0.0})
                    rec["paint"].extend(p for _, p in ms)
                    rec["task_s"] += after["TaskDuration"] - before["TaskDuration"]
                    rec["recalcs"] += after["RecalcStyleCount"] - before["RecalcStyleCount"]
        ctx.close()
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, help="server A (e.g. main)")
    ap.add_argument("--b", required=True, help="server B (e.g. a branch)")
    ap.add_argument("--samples", type=int, default=36, help="changes per slider and server")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    args = ap.parse_args(argv)
    res = compare({"A": args.a.rstrip("/"), "B": args.b.rstrip("/")}, args.samples,
                  args.rounds)
    print("| slider moved | painted median A → B [ms] | p95 A → B [ms] "
          "| main-thread ms/change A → B | style recalcs/change A → B |")
    print("| --- | --- | --- | --- | --- |")
    for label, by in res.items():
        cells = []
        for key in ("median", "p95", "task", "recalcs"):
            vals = []
            for name in ("A", "B"):
                rec = by[name]
                n = len(rec["paint"])
                vals.append({"median": bl._stats(rec["paint"])["median"],
                             "p95": bl._stats(rec["paint"])["p95"],
                             "task": rec["task_s"] * 1e3 / n,
                             "recalcs": rec["recalcs"] / n}[key])
            cells.append(f"{vals[0]:.1f} → {vals[1]:.1f}")
        print(f"| {label} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
