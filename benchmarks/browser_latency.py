"""Slider-to-data latency of the explorer in a real browser, next to Panel's own floor.

Starts one ``panel serve`` process serving ``app/explorer.py`` and
``benchmarks/floor_app.py`` (a bare page with one slider and one line), opens
both in headless Chromium and, for each slider, sets the slider's Bokeh model
value in the browser (exactly what a drag does) and times the round trip until
the plotted ColumnDataSource holds the server's new data. Prints median and
95th percentile of each slider next to the floor measured in the same run, as a
ratio, and the explorer's first page load.

Run: ``.venv/bin/python benchmarks/browser_latency.py [--samples 60] [--json out.json]``
"""

from __future__ import annotations

import argparse
import contextlib
import json
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from paper import _render  # noqa: E402  (the project's one Chromium configuration)

CHROMIUM = _render.CHROMIUM
CHROMIUM_ARGS = list(_render.CHROMIUM_ARGS)

#: Set slider ``slider`` (found by CSS class) to successive values; resolve with
#: the time [ms] from each change to the next change of ``source``'s data.
LATENCY_JS = """async ({slider, source, n, values, pause}) => {
  const doc = Bokeh.documents[0];
  const sl = [...doc.all_models].find(m => m.css_classes && m.css_classes.includes(slider));
  const src = doc.get_model_by_name(source);
  const out = [];
  for (let i = 0; i < n; i++) {
    const v = values[i % values.length] * (1 + 1e-3 * (i % 7));
    const done = new Promise(resolve => {
      const cb = () => { src.properties.data.change.disconnect(cb); resolve(); };
      src.properties.data.change.connect(cb);
    });
    const t0 = performance.now();
    sl.value = Math.min(Math.max(v, sl.start), sl.end);
    await done;
    out.push(performance.now() - t0);
    await new Promise(r => setTimeout(r, pause));
  }
  return out;
}"""

READY_JS = """(name) => {
  if (!(window.Bokeh && Bokeh.documents && Bokeh.documents.length)) return false;
  const src = Bokeh.documents[0].get_model_by_name(name);
  return src != null && src.data.y != null && src.data.y.length > 0;
}"""


def _free_port() -> int:
    with contextlib.closing(socket.socket()) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_live(port: int, proc: subprocess.Popen, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError("panel serve exited")
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/liveness", timeout=2):
                return
        except OSError:
            time.sleep(0.2)
    raise RuntimeError("server did not come up")


def _stats(ms: list[float]) -> dict[str, float]:
    s = sorted(ms)
    p95 = s[min(len(s) - 1, int(round(0.95 * (len(s) - 1))))]
    return {"median": statistics.median(s), "p95": p95, "n": len(s)}


def measure(samples: int, pause_ms: int, rounds: int = 3) -> dict:
    """Run the whole measurement; return the figures as a dict."""
    from playwright.sync_api import sync_playwright

    port = _free_port()
    log = tempfile.NamedTemporaryFile("w+", prefix="latency-server-", suffix=".log", delete=False)
    proc = subprocess.Popen(
        [sys.executable, "-m", "panel", "serve", "app/explorer.py", "benchmarks/floor_app.py",
         "--port", str(port), "--address", "127.0.0.1", "--allow-websocket-origin",
         f"127.0.0.1:{port}", "--liveness"], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    results: dict = {"samples": samples}
    try:
        _wait_live(port, proc)
        base = f"http://127.0.0.1:{port}"
        with sync_playwright() as pw, tempfile.TemporaryDirectory() as udd:
            ctx = pw.chromium.launch_persistent_context(
                udd, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
                viewport={"width": 1600, "height": 1200})
            page = ctx.new_page()
            loads = []
            for _ in range(3):
                t0 = time.perf_counter()
                page.goto(f"{base}/explorer")
                page.wait_for_function(READY_JS, arg="profile", timeout=30_000)
                loads.append(time.perf_counter() - t0)
            results["first_load_s"] = loads[0]
            results["load_s_median"] = statistics.median(loads)
            cases = [
                ("Λ (plane shear)", "/explorer", "lambda-slider", "profile",
                 [0.7, 1.0, 1.3, 1.6, 0.9, 1.2]),
                ("α (plane shear)", "/explorer", "alpha-slider", "profile",
                 [-2.5, -1.5, -0.8, -2.0, -1.0]),
                ("β (Poiseuille)", "/explorer?configuration=poiseuille", "beta-slider", "profile",
                 [0.9, 1.0, 1.1, 0.95, 1.05]),
                ("floor: bare Panel page", "/floor_app", "floor-slider", "floor",
                 [0.5, 1.0, 1.5, 2.0, 2.5]),
            ]
            measured = {}
            # Interleaved rounds (floor, Λ, α, β, floor, Λ, ...): load drifts of the
            # shared machine hit the floor and the explorer alike.
            per_round = max(5, samples // rounds)
            for _ in range(rounds):
                for label, path, slider, source, values in [cases[3], *cases[:3]]:
                    page.goto(base + path)
                    page.wait_for_function(READY_JS, arg=source, timeout=30_000)
                    page.wait_for_timeout(300)
                    ms = page.evaluate(LATENCY_JS, {"slider": slider, "source": source,
                                                    "n": per_round + 3, "values": values,
                                                    "pause": pause_ms})
                    measured.setdefault(label, []).extend(ms[3:])  # drop warm-up
            ctx.close()
        floor = _stats(measured.pop("floor: bare Panel page"))
        results["floor"] = floor
        results["sliders"] = {k: {**_stats(v), "ratio_median": _stats(v)["median"] /
                                  floor["median"]} for k, v in measured.items()}
    finally:
        proc.terminate()
        proc.wait(timeout=15)
        log.seek(0)
        text = log.read()
        results["server_log_clean"] = "Traceback" not in text and "ERROR" not in text
    return results


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=60, help="round trips per slider")
    ap.add_argument("--pause", type=int, default=40, help="ms between changes")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    ap.add_argument("--json", type=Path, help="also write the figures to this file")
    args = ap.parse_args(argv)
    r = measure(args.samples, args.pause, args.rounds)
    f = r["floor"]
    print(f"browser round trip, slider change -> new data in the plot's source "
          f"({r['sliders'][next(iter(r['sliders']))]['n']} changes per slider)")
    print(f"{'slider':26s} {'median ms':>10s} {'p95 ms':>8s} {'floor med':>10s} "
          f"{'ratio':>6s}")
    for k, v in r["sliders"].items():
        print(f"{k:26s} {v['median']:10.1f} {v['p95']:8.1f} {f['median']:10.1f} "
              f"{v['ratio_median']:6.2f}")
    print(f"{'floor: bare Panel page':26s} {f['median']:10.1f} {f['p95']:8.1f} "
          f"{f['median']:10.1f} {1.0:6.2f}")
    print(f"first page load {r['first_load_s']:.2f} s (median of 3 loads "
          f"{r['load_s_median']:.2f} s); server log clean: {r['server_log_clean']}")
    if args.json:
        args.json.write_text(json.dumps(r, indent=2))
    ok = (all(v["median"] <= min(100.0, 1.5 * f["median"]) and v["p95"] <= 200.0
              for v in r["sliders"].values()) and r["first_load_s"] <= 3.0)
    print("targets (median <= min(100 ms, 1.5 x floor), p95 <= 200 ms, first load <= 3 s):",
          "met" if ok else "NOT met")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
