"""What a user sees: slider change → painted frame, in headless Chromium, beside Panel's floor.

One server (``python -m app.cli``, the flags of ``make app``) serves the
explorer and ``benchmarks/floor_app.py`` (a bare Panel page: one slider, one
line). Both are opened in Debian's headless Chromium and measured the same way
in the same run, in interleaved rounds (floor, Λ, α, ε, β, floor, ...) so that
load drifts of the shared machine hit both alike.

**One change.** The slider's Bokeh model value is set in the page (exactly
what a drag does, through BokehJS's own websocket) and two times are taken:

* *data*: the plotted ColumnDataSource (``profile`` / ``floor``) holds the
  server's new data (its ``data`` change signal);
* *painted*: every plot drawing that source has repainted its canvas with it
  (BokehJS paints a plot in an animation-frame callback, ``PlotView.paint``;
  each plot view of the page is instrumented to record its paints) **and** the
  next animation frame has begun. A frame's animation callbacks run before the
  browser renders and presents it, so the callback after the repaint runs once
  the frame holding the new curves has been produced: this is the moment the
  user can see the new profile, up to the display's own scan-out.

**A drag.** 60 changes/s for 3 s sweep the slider back and forth (as a mouse
drag does), then stop ("release"). Reported: repaints of the profile per second
during the drag (the screen's refresh is the ceiling, 60/s), new data per
second, and the delay from the release to the last repaint, found by waiting
until nothing changes for 1.5 s: a server that queues moves (a backlog) keeps
repainting long after the release. The value finally shown must be the one
released (checked through the slider's number box).

**Main-thread work.** Around each run of changes, Chromium's own counters of the page's
renderer main thread (CDP ``Performance.getMetrics``: time in tasks, scripts, style
recalculation and layout, and how many recalculations and layouts) are read, and reported
per change. They count work, not waiting, so they vary far less with the shared machine's
load than the latencies do (the pauses between changes add a little idle-timer work to both
pages alike). ``benchmarks/browser_trace.py`` breaks that time down by JS function and by
trace event.

Prints one table (median, p95, ratio of medians to the floor's) and writes the
figures to ``--json``. The machine is shared: compare the ratios.

Run: ``.venv/bin/python benchmarks/browser_latency.py [--samples 60] [--rounds 3] [--json f]``
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import serving  # noqa: E402
from paper import _render  # noqa: E402  (the project's one Chromium configuration)

__all__ = ["CASES", "measure", "open_browser", "main"]

#: (label, page path, slider CSS class, source name, slider model values to cycle;
#: the log sliders move over log10 of the value).
CASES = [
    ("floor: bare Panel page", "/floor_app", "floor-slider", "floor", [0.5, 1.0, 1.5, 2.0, 2.5]),
    ("Λ (plane shear)", "/explorer", "lambda-slider", "profile", [0.7, 1.0, 1.3, 1.6, 0.9, 1.2]),
    ("α (plane shear)", "/explorer", "alpha-slider", "profile", [-2.5, -1.5, -0.8, -2.0, -1.0]),
    ("ε (plane shear)", "/explorer", "epsilon-slider", "profile", [-3.0, -2.2, -1.5, -2.6]),
    ("β (Poiseuille)", "/explorer?configuration=poiseuille", "beta-slider", "profile",
     [0.9, 1.0, 1.1, 0.95, 1.05]),
]
FLOOR = CASES[0][0]

#: Installed once per page: instrument every plot view that draws ``source``,
#: and define window.__muI = {slider, src, painted(after)}.
SETUP_JS = """({slider, source}) => {
  const doc = Bokeh.documents[0];
  const sl = [...doc.all_models].find(m => m.css_classes && m.css_classes.includes(slider));
  const src = doc.get_model_by_name(source);
  const views = [];
  const walk = (v) => { views.push(v); for (const c of v.children_views()) walk(c); };
  for (const root of Bokeh.index) walk(root);
  const plots = views.filter(v => typeof v._actual_paint === "function" &&
      v.model.renderers.some(r => r.data_source === src) && v.is_displayed);
  const st = {sl, src, plots, paints: 0, waiters: []};
  for (const pv of plots) {
    const orig = pv._actual_paint.bind(pv);
    pv._actual_paint = () => {
      orig();
      pv.__muI_last = performance.now();
      if (pv === plots[0]) st.paints += 1;
      st.waiters = st.waiters.filter(w => !w());
    };
  }
  // Resolve with the start of the first animation frame after every plot has
  // repainted since time `after`.
  st.painted = (after) => new Promise(resolve => {
    const done = () => plots.every(p => (p.__muI_last || 0) >= after);
    const fire = () => { requestAnimationFrame(() => resolve(performance.now())); return true; };
    if (done()) fire(); else st.waiters.push(() => done() && fire());
  });
  st.data = () => new Promise(resolve => {
    const cb = () => { src.properties.data.change.disconnect(cb); resolve(performance.now()); };
    src.properties.data.change.connect(cb);
  });
  window.__muI = st;
  return plots.length;
}"""

#: One change at a time: resolve with [data ms, painted ms] per change.
CHANGES_JS = """async ({n, values, pause}) => {
  const st = window.__muI;
  const out = [];
  for (let i = 0; i < n; i++) {
    const v = values[i % values.length] * (1 + 1e-3 * (i % 7));
    const data = st.data();
    const t0 = performance.now();
    st.sl.value = Math.min(Math.max(v, st.sl.start), st.sl.end);
    const t1 = await data;
    const t2 = await st.painted(t1);
    out.push([t1 - t0, t2 - t0]);
    await new Promise(r => setTimeout(r, pause));
  }
  return out;
}"""

#: A drag: `rate` changes/s for `seconds`, then quiet until nothing changed for `quiet` ms.
DRAG_JS = """async ({rate, seconds, quiet}) => {
  const st = window.__muI;
  const sl = st.sl, span = sl.end - sl.start;
  const lo = sl.start + 0.2 * span, hi = sl.start + 0.6 * span;
  let datas = 0, last_data = 0;
  const cb = () => { datas += 1; last_data = performance.now(); };
  st.src.properties.data.change.connect(cb);
  const paints0 = st.paints;
  const t0 = performance.now();
  let sent = 0, v = lo;
  await new Promise(resolve => {
    const id = setInterval(() => {
      const t = (performance.now() - t0) / 1000;
      if (t >= seconds) { clearInterval(id); resolve(); return; }
      const phase = (t * 2 / seconds) % 2;       // one sweep up and one down
      v = lo + (hi - lo) * (phase < 1 ? phase : 2 - phase);
      sl.value = v; sent += 1;
    }, 1000 / rate);
  });
  const release = performance.now();
  const paints_drag = st.paints - paints0, datas_drag = datas;
  // Wait for quiet: no new data for `quiet` ms (bounded at 30 s).
  while (performance.now() - Math.max(last_data, release) < quiet &&
         performance.now() - release < 30000) {
    await new Promise(r => setTimeout(r, 50));
  }
  st.src.properties.data.change.disconnect(cb);
  const last_paint = Math.max(...st.plots.map(p => p.__muI_last || 0));
  return {sent, seconds: (release - t0) / 1000, paints: paints_drag, datas: datas_drag,
          final_value: v, release_to_last_data: Math.max(0, last_data - release),
          release_to_last_paint: Math.max(0, last_paint - release)};
}"""

READY_JS = """(name) => {
  if (!(window.Bokeh && Bokeh.documents && Bokeh.documents.length)) return false;
  const src = Bokeh.documents[0].get_model_by_name(name);
  return src != null && src.data.y != null && src.data.y.length > 0;
}"""

#: The value the explorer's number box (``<key>-input``) shows for a slider.
INPUT_JS = """(cls) => [...Bokeh.documents[0].all_models]
  .find(m => m.css_classes && m.css_classes.includes(cls)).value"""


#: Chromium's main-thread counters (CDP ``Performance.getMetrics``) reported per change:
#: time in tasks, in scripts, in style recalculation and layout [s, reported in ms], and the
#: number of style recalculations and layouts.
METRICS = ("TaskDuration", "ScriptDuration", "RecalcStyleDuration", "LayoutDuration",
           "RecalcStyleCount", "LayoutCount")


def _metrics(cdp) -> dict[str, float]:
    return {m["name"]: m["value"] for m in cdp.send("Performance.getMetrics")["metrics"]}


def _stats(ms: list[float]) -> dict[str, float]:
    s = sorted(ms)
    p95 = s[min(len(s) - 1, int(round(0.95 * (len(s) - 1))))]
    return {"median": statistics.median(s), "p95": p95, "n": len(s)}


def open_browser(pw, user_data_dir: str):
    """Headless Chromium (the project's configuration) with one page and its CDP session,
    Chromium's performance counters enabled: ``(context, page, cdp)``."""
    ctx = pw.chromium.launch_persistent_context(
        user_data_dir, executable_path=_render.CHROMIUM, headless=True,
        args=list(_render.CHROMIUM_ARGS), viewport={"width": 1600, "height": 1200})
    page = ctx.new_page()
    cdp = ctx.new_cdp_session(page)
    cdp.send("Performance.enable")
    return ctx, page, cdp


def _open(page, url: str, slider: str, source: str) -> int:
    page.goto(url)
    page.wait_for_function(READY_JS, arg=source, timeout=60_000)
    page.wait_for_timeout(300)
    plots = page.evaluate(SETUP_JS, {"slider": slider, "source": source})
    if not plots:
        raise RuntimeError(f"{url}: no displayed plot draws {source!r}")
    return plots


def measure(samples: int = 60, pause_ms: int = 40, rounds: int = 3, drag: bool = True,
            drag_rate: float = 60.0, drag_seconds: float = 3.0, url: str | None = None) -> dict:
    """Run the whole measurement (server started here unless ``url``); return the figures.

    Parameters
    ----------
    samples : int
        Changes per slider, over all rounds (3 warm-up changes per round are dropped).
    pause_ms : int
        Pause between one change's paint and the next change [ms].
    rounds : int
        Interleaved rounds over the cases.
    drag : bool
        Also measure a continuous drag of Λ and of the floor's slider.
    drag_rate, drag_seconds : float
        Changes per second and duration of the drag.
    url : str, optional
        A running server serving both ``/explorer`` and ``/floor_app``.
    """
    from playwright.sync_api import sync_playwright

    results: dict = {"samples": samples, "rounds": rounds}
    server_cm = (serving.serve(scripts=["benchmarks/floor_app.py"]) if url is None else
                 _nullserver(url))
    with server_cm as server, sync_playwright() as pw, \
            tempfile.TemporaryDirectory() as udd:
        ctx, page, cdp = open_browser(pw, udd)
        loads = []
        for _ in range(3):
            t0 = time.perf_counter()
            page.goto(server.url + "/explorer")
            page.wait_for_function(READY_JS, arg="profile", timeout=60_000)
            loads.append(time.perf_counter() - t0)
        results["first_load_s"] = loads[0]
        results["load_s_median"] = statistics.median(loads)
        data: dict[str, list[float]] = {}
        paint: dict[str, list[float]] = {}
        main_thread: dict[str, dict[str, float]] = {}
        per_round = max(5, samples // rounds)
        for _ in range(rounds):
            for label, path, slider, source, values in CASES:
                _open(page, server.url + path, slider, source)
                page.evaluate(CHANGES_JS, {"n": 3, "values": values, "pause": pause_ms})
                before = _metrics(cdp)
                ms = page.evaluate(CHANGES_JS, {"n": per_round, "values": values,
                                                "pause": pause_ms})
                after = _metrics(cdp)
                data.setdefault(label, []).extend(d for d, _ in ms)
                paint.setdefault(label, []).extend(p for _, p in ms)
                sums = main_thread.setdefault(label, dict.fromkeys(METRICS, 0.0) | {"n": 0})
                for k in METRICS:
                    sums[k] += after[k] - before[k]
                sums["n"] += len(ms)
        floor_paint = _stats(paint[FLOOR])["median"]
        floor_data = _stats(data[FLOOR])["median"]
        results["sliders"] = {}
        for label, *_ in CASES:
            p, d = _stats(paint[label]), _stats(data[label])
            sums = main_thread[label]
            results["sliders"][label] = {
                "paint": p, "data": d, "paint_ratio": p["median"] / floor_paint,
                "data_ratio": d["median"] / floor_data,
                "main_thread": {k: sums[k] / sums["n"] * (1e3 if k.endswith("Duration") else 1)
                                for k in METRICS}}
        if drag:
            results["drag"] = {}
            for label, path, slider, source, _values in (CASES[0], CASES[1]):
                _open(page, server.url + path, slider, source)
                r = page.evaluate(DRAG_JS, {"rate": drag_rate, "seconds": drag_seconds,
                                            "quiet": 1500})
                if slider == "lambda-slider":
                    shown = page.evaluate(INPUT_JS, "lambda-input")
                    r["final_shown_ok"] = abs(shown / 10 ** r["final_value"] - 1) < 1e-3
                results["drag"][label] = r
        ctx.close()
        log = server.log()
        results["server_log_clean"] = "Traceback" not in log and "ERROR" not in log
    return results


class _nullserver:
    def __init__(self, url: str) -> None:
        self.server = serving.Server(url=url.rstrip("/"), pids=[])

    def __enter__(self):
        return self.server

    def __exit__(self, *exc):
        return False


def print_results(r: dict) -> None:
    """The table of :func:`measure`'s figures."""
    n = r["sliders"][FLOOR]["paint"]["n"]
    print(f"slider change -> painted frame / -> new data in the plot's source "
          f"({n} changes per slider, {r['rounds']} interleaved rounds)")
    print(f"{'slider':24s} {'paint med':>9s} {'p95':>7s} {'x floor':>7s}   "
          f"{'data med':>8s} {'p95':>7s} {'x floor':>7s}")
    for label, v in r["sliders"].items():
        p, d = v["paint"], v["data"]
        print(f"{label:24s} {p['median']:9.1f} {p['p95']:7.1f} {v['paint_ratio']:7.2f}   "
              f"{d['median']:8.1f} {d['p95']:7.1f} {v['data_ratio']:7.2f}")
    print("(ms; 'x floor' = median / the bare Panel page's median in this run)")
    print(f"renderer main thread per change: {'slider':24s} {'tasks':>6s} {'script':>6s} "
          f"{'style':>6s} {'layout':>6s} {'recalcs':>7s} {'layouts':>7s}")
    for label, v in r["sliders"].items():
        m = v["main_thread"]
        print(f"{'':33s}{label:24s} {m['TaskDuration']:6.1f} {m['ScriptDuration']:6.1f} "
              f"{m['RecalcStyleDuration']:6.1f} {m['LayoutDuration']:6.1f} "
              f"{m['RecalcStyleCount']:7.1f} {m['LayoutCount']:7.1f}")
    print("(ms of Chromium's renderer main thread per change, pauses included; CDP "
          "Performance.getMetrics)")
    for label, d in r.get("drag", {}).items():
        rate = d["sent"] / d["seconds"]
        ok = "" if "final_shown_ok" not in d else \
            f", final value shown: {'yes' if d['final_shown_ok'] else 'NO'}"
        print(f"drag {label}: {rate:.0f} changes/s for {d['seconds']:.1f} s -> "
              f"{d['paints'] / d['seconds']:.1f} repaints/s, {d['datas'] / d['seconds']:.1f} "
              f"new data/s; release -> last repaint {d['release_to_last_paint']:.0f} ms{ok}")
    print(f"first page load {r['first_load_s']:.2f} s (median of 3 loads "
          f"{r['load_s_median']:.2f} s); server log clean: {r['server_log_clean']}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=60, help="changes per slider")
    ap.add_argument("--pause", type=int, default=40, help="ms between changes")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    ap.add_argument("--no-drag", action="store_true", help="skip the continuous drag")
    ap.add_argument("--drag-rate", type=float, default=60.0, help="changes/s of the drag")
    ap.add_argument("--drag-seconds", type=float, default=3.0, help="duration of the drag")
    ap.add_argument("--url", help="a running server with /explorer and /floor_app")
    ap.add_argument("--json", type=Path, help="also write the figures to this file")
    args = ap.parse_args(argv)
    r = measure(args.samples, args.pause, args.rounds, not args.no_drag, args.drag_rate,
                args.drag_seconds, args.url)
    print_results(r)
    if args.json:
        args.json.write_text(json.dumps(r, indent=2))
    explorer = [v for k, v in r["sliders"].items() if k != FLOOR]
    ok = all(v["paint_ratio"] <= 1.0 and v["paint"]["p95"] <= 120.0 for v in explorer)
    print("issue 9 targets (paint median <= floor's, p95 <= 120 ms, on an idle machine):",
          "met" if ok else "NOT met")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
