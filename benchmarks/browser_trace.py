"""Where the browser's time goes between a slider change and the painted frame.

The diagnostic behind :mod:`app.paint_fixes`: opens one case of
``benchmarks/browser_latency.py`` (the same server, page and slider changes) in headless
Chromium, records a Chrome trace and a V8 CPU profile over ``--changes`` changes (CDP
``Tracing`` through Playwright, ``Profiler``), and prints per change:

* the renderer main thread's trace events by total time (``FireAnimationFrame`` is
  BokehJS painting plots, ``UpdateLayoutTree`` style recalculation, ``Layout``, ``Commit``
  handing the frame to the compositor, ``RunMicrotasks`` the tail of a websocket message);
* JS self time by function (BokehJS is minified: the names are its methods'), and time
  inclusive of callees (which paint, e.g. an axis's tick labels, holds the time);
* the plots repainted per change, by title (a plot painted twice per change is a wasted
  paint: e.g. a ``DataRange1d`` refitted during the paint that follows new data).

Tracing slows the page: compare runs of this script with each other, and latencies with
``benchmarks/browser_latency.py``. ``--json f`` keeps the raw trace (open it in Chrome's
DevTools Performance panel or https://ui.perfetto.dev).

Run: ``.venv/bin/python benchmarks/browser_trace.py [--case 1] [--changes 20] [--url URL]``
(case 0 is the bare Panel page, 1-4 the explorer's Λ, α, ε, β).
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import browser_latency, serving  # noqa: E402
from paper import _render  # noqa: E402

__all__ = ["record", "summarise", "main"]

CATEGORIES = ["devtools.timeline", "disabled-by-default-devtools.timeline", "v8.execute",
              "blink"]

#: Count the paints of every plot view by title (installed before the changes).
COUNT_PAINTS_JS = """() => {
  const views = [];
  const walk = (v) => { views.push(v); for (const c of v.children_views()) walk(c); };
  for (const root of Bokeh.index) walk(root);
  window.muIPaints = {};
  for (const pv of views.filter(v => typeof v._actual_paint === "function")) {
    const paint = pv._actual_paint.bind(pv);
    const title = (pv.model.title && pv.model.title.text) || pv.model.id;
    pv._actual_paint = () => { window.muIPaints[title] = (window.muIPaints[title] || 0) + 1;
                               paint(); };
  }
}"""


def record(url: str, case: int = 1, changes: int = 20) -> dict:
    """Trace ``changes`` slider changes of :data:`browser_latency.CASES` ``[case]`` at ``url``."""
    from playwright.sync_api import sync_playwright

    label, path, slider, source, values = browser_latency.CASES[case]
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=_render.CHROMIUM,
                                     args=list(_render.CHROMIUM_ARGS))
        try:
            page = browser.new_page(viewport={"width": 1600, "height": 1200})
            browser_latency._open(page, url + path, slider, source)
            page.evaluate(browser_latency.CHANGES_JS, {"n": 3, "values": values, "pause": 40})
            page.evaluate(COUNT_PAINTS_JS)
            cdp = page.context.new_cdp_session(page)
            cdp.send("Profiler.enable")
            cdp.send("Profiler.setSamplingInterval", {"interval": 100})
            cdp.send("Profiler.start")
            browser.start_tracing(page=page, categories=CATEGORIES)
            ms = page.evaluate(browser_latency.CHANGES_JS,
                               {"n": changes, "values": values, "pause": 40})
            trace = json.loads(browser.stop_tracing())
            profile = cdp.send("Profiler.stop")["profile"]
            paints = page.evaluate("() => window.muIPaints")
        finally:
            browser.close()
    return {"label": label, "changes": changes, "latency_ms": ms, "trace": trace,
            "profile": profile, "paints": paints}


def _main_thread_events(trace: dict) -> list[dict]:
    events = trace["traceEvents"]
    threads = {(e["pid"], e["tid"]): e["args"]["name"] for e in events
               if e.get("name") == "thread_name"}
    main = {k for k, v in threads.items() if v == "CrRendererMain"}
    return [e for e in events if (e["pid"], e["tid"]) in main and e.get("ph") == "X"]


def _inclusive_ms(prof: dict) -> collections.Counter:
    """Per function (name:line:column, minified BokehJS has few names), the profile's time
    in it or its callees [ms], each sample counted once per function on its stack."""
    nodes = {nd["id"]: nd for nd in prof["nodes"]}
    parent = {c: nd["id"] for nd in prof["nodes"] for c in nd.get("children", [])}
    out = collections.Counter()
    for sample, dt in zip(prof["samples"], prof["timeDeltas"], strict=True):
        seen, node = set(), sample
        while node is not None:
            frame = nodes[node]["callFrame"]
            key = f"{frame['functionName'] or '(anonymous)'}:{frame['lineNumber']}:" \
                  f"{frame['columnNumber']}"
            if key not in seen and frame["functionName"] not in ("(root)", "(program)",
                                                                  "(idle)"):
                seen.add(key)
                out[key] += dt / 1e3
            node = parent.get(node)
    return out


def summarise(rec: dict, top: int = 25) -> str:
    """The per-change tables of a :func:`record` result, as text."""
    n = rec["changes"]
    paint = sorted(p for _, p in rec["latency_ms"])
    data = sorted(d for d, _ in rec["latency_ms"])
    lines = [f"{rec['label']}: {n} changes, median data {data[n // 2]:.1f} ms, "
             f"painted {paint[n // 2]:.1f} ms (traced: slower than untraced)"]
    by_name = collections.Counter()
    for e in _main_thread_events(rec["trace"]):
        by_name[e["name"]] += e.get("dur", 0) / 1e3
    lines.append("renderer main thread, trace events [ms per change, nested events overlap]:")
    lines += [f"  {v / n:8.2f}  {k}" for k, v in by_name.most_common(top)]
    prof = rec["profile"]
    nodes = {nd["id"]: nd["callFrame"] for nd in prof["nodes"]}
    self_ms = collections.Counter()
    for sample, dt in zip(prof["samples"], prof["timeDeltas"], strict=True):
        frame = nodes[sample]
        where = frame["url"].rsplit("/", 1)[-1].split("?")[0]
        self_ms[f"{frame['functionName'] or '(anonymous)'} {where}".strip()] += dt / 1e3
    for idle in ("(idle)", "(program)", "(root)"):
        self_ms.pop(idle, None)
    lines.append("JS self time [ms per change]:")
    lines += [f"  {v / n:8.2f}  {k}" for k, v in self_ms.most_common(top)]
    lines.append("JS time inclusive of callees [ms per change] (function:line:column):")
    lines += [f"  {v / n:8.2f}  {k}" for k, v in _inclusive_ms(prof).most_common(top)]
    lines.append("paints per change, by plot:")
    lines += [f"  {c / n:5.2f}  {t}" for t, c in sorted(rec["paints"].items(),
                                                         key=lambda kv: -kv[1])]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", type=int, default=1,
                    help="index into browser_latency.CASES (0 = bare Panel page)")
    ap.add_argument("--changes", type=int, default=20, help="slider changes traced")
    ap.add_argument("--url", help="a running server with /explorer and /floor_app")
    ap.add_argument("--json", type=Path, help="write the raw trace (Chrome trace format) here")
    args = ap.parse_args(argv)
    server = (contextlib.nullcontext(serving.Server(url=args.url.rstrip("/"), pids=[]))
              if args.url else serving.serve(scripts=["benchmarks/floor_app.py"]))
    with server as srv:
        rec = record(srv.url, args.case, args.changes)
    print(summarise(rec))
    if args.json:
        args.json.write_text(json.dumps(rec["trace"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
