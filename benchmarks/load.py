"""Many users at once: N explorer sessions driven over Bokeh's websocket protocol.

Each session is what a browser tab is to the server, without the browser: the
page is fetched over HTTP (which builds the session's document on the server),
the websocket is opened with the session token from the page, the document is
pulled (``PULL-DOC-REQ``), and a slider is moved by sending the ``PATCH-DOC``
message BokehJS sends when a user drags it (``ModelChanged`` of the slider
model's ``value``). The latency of a move is the time from sending that
message to receiving the server's ``PATCH-DOC`` that carries the new data of
the velocity profile's ColumnDataSource (named ``profile``), i.e. the data a
browser then draws. Browsers are not used, so that the clients cost little of
the two cores the server runs on; the client side here only parses JSON.

Each of N sessions moves Λ 4 times per second (a user dragging slowly) for D
seconds; a session waits for the answer to a move before the next one (as a
user waits to see the plot), and a tick that comes while a move is unanswered
is dropped and counted as ``late``: the moves per second actually served are
reported beside the 4 N offered. Per N: median and p95 of change → reply,
errors (timeouts, closed sockets), server CPU [s per s of wall time and ms per
move], and RSS. Then the memory check: sessions opened and closed one after the
other; RSS after the first 10 and after all of them (after the server's unused
session check has run).

Run::

    .venv/bin/python benchmarks/load.py                       # starts its own server
    .venv/bin/python benchmarks/load.py --sessions 1 5 --duration 5 --churn 0
    .venv/bin/python benchmarks/load.py --url http://127.0.0.1:8080   # e.g. deploy/serve.sh

Loopback only, bounded in sessions (<= 100) and time (--duration <= 120 s).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import math
import random
import re
import signal
import statistics
import sys
import time
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

from tornado.httpclient import AsyncHTTPClient, HTTPRequest
from tornado.websocket import WebSocketClosedError, websocket_connect

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks import serving  # noqa: E402

__all__ = ["EXPLORER", "FLOOR", "LevelResult", "ProtocolSession", "Target", "churn", "plot",
           "run", "run_level", "run_sync"]

_TOKEN = re.compile(r'"token"\s*:\s*"([^"]+)"')
#: Values of the Λ slider (its model moves over log10 Λ) cycled by every session.
LAMBDA_LOG10 = [math.log10(v) for v in (0.7, 1.0, 1.3, 1.6, 0.9, 1.2, 2.0, 5.0)]
#: Slider values of the bare Panel page (benchmarks/floor_app.py, exponent p in [0.1, 3]).
FLOOR_VALUES = [0.5, 1.0, 1.5, 2.0, 2.5, 0.8, 1.2, 2.2]


@dataclass(frozen=True)
class Target:
    """What the sessions of a run open and move: page, slider, answering source, values."""

    label: str
    path: str = "/explorer"
    slider: str = "lambda-slider"
    source: str = "profile"
    values: tuple[float, ...] = tuple(LAMBDA_LOG10)


EXPLORER = Target("explorer")
FLOOR = Target("floor: bare Panel page", "/floor_app", "floor-slider", "floor",
               tuple(FLOOR_VALUES))
MAX_SESSIONS = 100
MAX_DURATION = 120.0


def _loopback(url: str) -> None:
    host = urlsplit(url).hostname
    if host not in ("127.0.0.1", "localhost", "::1"):
        raise SystemExit(f"load is generated on loopback only, not on {host!r}")


def _models(obj, out: dict) -> None:
    """Index every serialized Bokeh model (``{"id":..., "attributes":...}``) by id."""
    if isinstance(obj, dict):
        if "id" in obj and "attributes" in obj:
            out[obj["id"]] = obj
        for v in obj.values():
            _models(v, out)
    elif isinstance(obj, list):
        for v in obj:
            _models(v, out)


class ProtocolSession:
    """One explorer session over Bokeh's websocket protocol (what a browser tab does).

    Parameters
    ----------
    base : str
        Server URL, e.g. ``http://127.0.0.1:5006``.
    path : str
        Page path and query, e.g. ``/explorer`` or ``/explorer?configuration=poiseuille``.
    source : str
        ``name`` of the ColumnDataSource whose new data is the answer to a move.
    """

    def __init__(self, base: str, path: str = "/explorer", source: str = "profile") -> None:
        self.base, self.path, self.source_name = base.rstrip("/"), path, source
        self.ws = None
        self.models: dict = {}
        self.source_id: str | None = None
        self._answer: asyncio.Future | None = None
        self._reader: asyncio.Task | None = None
        self.messages = 0
        self.bytes = 0

    async def open(self, timeout: float = 120.0) -> None:
        """Fetch the page, connect the websocket, pull the document."""
        page = await AsyncHTTPClient().fetch(self.base + self.path, request_timeout=timeout,
                                             connect_timeout=timeout)
        token = _TOKEN.search(page.body.decode()).group(1)
        cookies = "; ".join(c.split(";", 1)[0] for c in page.headers.get_list("Set-Cookie"))
        u = urlsplit(self.base)
        ws_url = f"{'wss' if u.scheme == 'https' else 'ws'}://{u.netloc}" \
                 f"{urlsplit(self.path).path}/ws"
        headers = {"Origin": f"{u.scheme}://{u.netloc}"}
        if cookies:
            headers["Cookie"] = cookies
        self.ws = await websocket_connect(
            HTTPRequest(ws_url, headers=headers, request_timeout=timeout,
                        connect_timeout=timeout),
            subprotocols=["bokeh", token], max_message_size=512 * 2**20)
        # As browsers do: no Nagle delay on the three frames of a message (without it
        # the later frames wait for the server's delayed ACK, ~40 ms on Linux).
        self.ws.protocol.set_nodelay(True)
        ack = await self._read_message()
        if ack[0]["msgtype"] != "ACK":
            raise RuntimeError(f"expected ACK, got {ack[0]['msgtype']}")
        await self._send("PULL-DOC-REQ", {})
        while True:
            header, content, _ = await self._read_message()
            if header["msgtype"] == "PULL-DOC-REPLY":
                break
        _models(content["doc"], self.models)
        self.source_id = self.find(name=self.source_name)
        # BokehJS signals a rendered page with this event; Panel holds back data
        # changes (e.g. of the profile source) until it has arrived.
        await self._send("PATCH-DOC", {"events": [
            {"kind": "MessageSent", "msg_type": "bokeh_event",
             "msg_data": {"type": "event", "name": "document_ready", "values": {}}}]})
        self._reader = asyncio.ensure_future(self._read_loop())

    def find(self, *, name: str | None = None, css_class: str | None = None) -> str:
        """Id of the model with this ``name`` or CSS class (the slider's ``<key>-slider``)."""
        for mid, m in self.models.items():
            a = m["attributes"]
            if (name is not None and a.get("name") == name) or (
                    css_class is not None and css_class in (a.get("css_classes") or [])):
                return mid
        raise LookupError(f"no model with name={name!r} css_class={css_class!r}")

    async def _send(self, msgtype: str, content: dict) -> None:
        header = {"msgid": uuid.uuid4().hex, "msgtype": msgtype}
        for part in (header, {}, content):
            await self.ws.write_message(json.dumps(part))

    async def _read_message(self) -> tuple[dict, dict, int]:
        """One whole message: header, content, its size on the wire [bytes]."""
        parts = []
        for _ in range(3):
            frag = await self.ws.read_message()
            if frag is None:
                raise WebSocketClosedError("closed by the server")
            parts.append(frag)
        header = json.loads(parts[0])
        size = sum(len(p) for p in parts)
        for _ in range(2 * header.get("num_buffers", 0)):
            frag = await self.ws.read_message()
            if frag is None:
                raise WebSocketClosedError("closed by the server")
            size += len(frag)
        self.messages += 1
        self.bytes += size
        return header, json.loads(parts[2]), size

    def _carries_source(self, content: dict) -> bool:
        for ev in content.get("events", []):
            model = ev.get("model") or {}
            if model.get("id") == self.source_id and (
                    ev.get("kind") == "ColumnDataChanged" or ev.get("attr") == "data"):
                return True
        return False

    async def _read_loop(self) -> None:
        try:
            while True:
                header, content, _ = await self._read_message()
                if header["msgtype"] == "PATCH-DOC" and self._carries_source(content):
                    if self._answer is not None and not self._answer.done():
                        self._answer.set_result(time.perf_counter())
                elif header["msgtype"] == "ERROR":
                    if self._answer is not None and not self._answer.done():
                        self._answer.set_exception(RuntimeError(content.get("text", "ERROR")))
        except Exception as err:  # closed: fail the pending move, stop reading
            if self._answer is not None and not self._answer.done():
                self._answer.set_exception(err)

    async def move(self, model_id: str, value: float, timeout: float = 10.0) -> float:
        """Set ``model_id``'s ``value`` as BokehJS does; seconds until the source's new data."""
        loop = asyncio.get_running_loop()
        self._answer = loop.create_future()
        t0 = time.perf_counter()
        await self._send("PATCH-DOC", {"events": [
            {"kind": "ModelChanged", "model": {"id": model_id}, "attr": "value", "new": value}]})
        t1 = await asyncio.wait_for(self._answer, timeout)
        return t1 - t0

    async def close(self) -> None:
        if self._reader is not None:
            self._reader.cancel()
        if self.ws is not None:
            self.ws.close()


def run_sync(coro):
    """``asyncio.run(coro)`` in a worker thread: usable where an event loop already runs
    (e.g. beside Playwright's sync API in the browser tests)."""
    import concurrent.futures

    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, coro).result()


def _stats(values: list[float]) -> tuple[float, float]:
    """Median and 95th percentile (nearest rank) of ``values``; NaN when empty."""
    if not values:
        return math.nan, math.nan
    s = sorted(values)
    return statistics.median(s), s[min(len(s) - 1, math.ceil(0.95 * len(s)) - 1)]


@dataclass
class LevelResult:
    """The figures of one load level (N sessions moving a slider for a duration).

    Latencies in ms, CPU in s per s of wall time (1.0 = one core busy) and ms
    per answered move, RSS in MB.
    """

    sessions: int
    duration: float
    rate: float
    moves: int = 0
    late: int = 0
    errors: int = 0
    median_ms: float = math.nan
    p95_ms: float = math.nan
    max_ms: float = math.nan
    cpu_per_s: float = math.nan
    cpu_ms_per_move: float = math.nan
    rss_mb: float = math.nan
    messages_per_move: float = math.nan
    kb_per_move: float = math.nan
    open_s: float = math.nan
    error_text: list[str] = field(default_factory=list)

    @property
    def moves_per_s(self) -> float:
        return self.moves / self.duration


async def _drive(session: ProtocolSession, target: Target, rate: float, stop: float,
                 phase: float, latencies: list, res: LevelResult) -> None:
    period = 1.0 / rate
    model = session.find(css_class=target.slider)
    values = target.values
    i = random.randrange(len(values))
    tick = time.perf_counter() + phase
    while tick < stop:
        await asyncio.sleep(max(0.0, tick - time.perf_counter()))
        i += 1
        try:
            latencies.append(await session.move(model, values[i % len(values)]
                                                * (1 + 1e-4 * (i % 13))))
        except Exception as err:
            res.errors += 1
            res.error_text.append(f"{type(err).__name__}: {err}"[:200])
            if session.ws is None or session.ws.protocol is None:
                return
        nxt = tick + period
        now = time.perf_counter()
        if now > nxt:  # the answer took longer than a period: the missed ticks are late
            missed = math.floor((now - nxt) / period) + 1
            res.late += missed
            nxt += missed * period
        tick = nxt


async def run_level(base: str, sessions: int, duration: float, rate: float = 4.0,
                    server: serving.Server | None = None,
                    target: Target = EXPLORER) -> LevelResult:
    """Open ``sessions`` sessions, move a slider ``rate`` times/s in each for ``duration`` s.

    Parameters
    ----------
    base : str
        Server URL (loopback).
    sessions : int
        N, concurrent sessions (<= 100).
    duration : float
        Seconds of moving (<= 120).
    rate : float
        Moves per second per session [1/s].
    server : serving.Server, optional
        The server's processes, for CPU and RSS (omitted: not measured).
    target : Target
        Page, slider and answering source (:data:`EXPLORER` or :data:`FLOOR`).

    The sessions are opened two at a time (users arriving), then all move together.
    """
    _loopback(base)
    if not 1 <= sessions <= MAX_SESSIONS or not 0 < duration <= MAX_DURATION:
        raise ValueError(f"sessions must be in [1, {MAX_SESSIONS}] and duration in "
                         f"(0, {MAX_DURATION}] s, got {sessions}, {duration}")
    res = LevelResult(sessions=sessions, duration=duration, rate=rate)
    clients = [ProtocolSession(base, target.path, target.source) for _ in range(sessions)]
    arriving = asyncio.Semaphore(2)

    async def arrive(c: ProtocolSession) -> None:
        async with arriving:
            await c.open()

    t0 = time.perf_counter()
    opened = await asyncio.gather(*(arrive(c) for c in clients), return_exceptions=True)
    res.open_s = time.perf_counter() - t0
    for err in (e for e in opened if isinstance(e, BaseException)):
        res.errors += 1
        res.error_text.append(f"open: {type(err).__name__}: {err}"[:200])
    live = [c for c, e in zip(clients, opened, strict=True) if not isinstance(e, BaseException)]
    await asyncio.sleep(1.0)  # let the sessions' first messages settle
    msgs0 = sum(c.messages for c in live)
    bytes0 = sum(c.bytes for c in live)
    latencies: list[float] = []
    before = server.sample() if server else None
    start = time.perf_counter()
    stop = start + duration
    await asyncio.gather(*(_drive(c, target, rate, stop, random.uniform(0, 1 / rate),
                                  latencies, res) for c in live))
    after = server.sample() if server else None
    res.duration = time.perf_counter() - start
    res.moves = len(latencies)
    res.median_ms, res.p95_ms = (1e3 * x for x in _stats(latencies))
    res.max_ms = 1e3 * max(latencies, default=math.nan)
    if res.moves:
        res.messages_per_move = (sum(c.messages for c in live) - msgs0) / res.moves
        res.kb_per_move = (sum(c.bytes for c in live) - bytes0) / res.moves / 1e3
    if before and after:
        cpu = after.cpu - before.cpu
        res.cpu_per_s = cpu / (after.time - before.time)
        res.cpu_ms_per_move = 1e3 * cpu / res.moves if res.moves else math.nan
        res.rss_mb = after.rss
    await asyncio.gather(*(c.close() for c in clients))
    res.error_text = sorted(set(res.error_text))[:5]
    return res


async def churn(base: str, count: int, server: serving.Server, *, first: int = 10,
                settle: float = 25.0, moves: int = 2) -> dict:
    """Open, use and close ``count`` sessions one after the other; RSS after ``first`` and all.

    Each session is opened, moves Λ ``moves`` times and is closed. RSS is read
    ``settle`` s after the ``first`` sessions and again after all of them, so
    that the server's unused-session check has destroyed the closed sessions
    (``settle`` must exceed the check interval plus the unused-session lifetime).
    """
    _loopback(base)
    rss, trace = {}, []
    for i in range(count):
        s = ProtocolSession(base)
        await s.open()
        model = s.find(css_class="lambda-slider")
        for k in range(moves):
            await s.move(model, LAMBDA_LOG10[(i + k) % len(LAMBDA_LOG10)])
        await s.close()
        if (i + 1) % 10 == 0:
            trace.append((i + 1, server.sample().rss))
        if i + 1 == first or i + 1 == count:
            await asyncio.sleep(settle)
            rss[i + 1] = server.sample().rss
    return {"sessions": count, "rss_mb": rss, "trace": trace,
            "growth": rss[count] / rss[min(first, count)] - 1.0}


def plot(results: dict[str, list[LevelResult]], path: Path,
         title: str = "explorer under load (protocol-level sessions, loopback, 2 shared cores)"
         ) -> Path:
    """Latency, moves served and server CPU against N for every run, as a PNG.

    Drawn with Bokeh and exported by the project's headless Chromium
    (:func:`paper._render.render_pngs`).
    """
    from bokeh.layouts import column, row
    from bokeh.models import ColumnDataSource, Div, Span
    from bokeh.plotting import figure

    from paper import _render

    x = "N concurrent sessions (each moving Λ 4x/s)"
    lat = figure(width=430, height=340, title="slider change → server reply (— median, "
                 "- - p95)", x_axis_label=x, y_axis_label="ms", y_axis_type="log")
    served = figure(width=430, height=340, title="moves answered per second",
                    x_axis_label=x, y_axis_label="moves / s")
    cpu = figure(width=430, height=340, title="server CPU (all its processes)",
                 x_axis_label=x, y_axis_label="cores busy")
    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    for (label, levels), color in zip(results.items(), colors, strict=False):
        src = ColumnDataSource({
            "n": [r.sessions for r in levels], "median": [r.median_ms for r in levels],
            "p95": [r.p95_ms for r in levels], "served": [r.moves_per_s for r in levels],
            "cpu": [r.cpu_per_s for r in levels]})
        lat.line("n", "median", source=src, color=color, line_width=2, legend_label=label)
        lat.scatter("n", "median", source=src, color=color, size=7)
        lat.line("n", "p95", source=src, color=color, line_dash="dashed", line_width=2)
        lat.scatter("n", "p95", source=src, color=color, marker="triangle", size=8)
        served.line("n", "served", source=src, color=color, line_width=2, legend_label=label)
        served.scatter("n", "served", source=src, color=color, size=7)
        cpu.line("n", "cpu", source=src, color=color, line_width=2, legend_label=label)
        cpu.scatter("n", "cpu", source=src, color=color, size=7)
    ns = sorted({r.sessions for levels in results.values() for r in levels})
    rate = next(iter(results.values()))[0].rate
    served.line(ns, [rate * n for n in ns], color="gray", line_dash="dotted",
                legend_label="offered")
    lat.add_layout(Span(location=250, dimension="width", line_color="gray", line_dash="dotted"))
    for f in (lat, served, cpu):
        f.toolbar_location = None
        f.legend.location = "top_left"
        f.legend.label_text_font_size = "9pt"
        f.legend.background_fill_alpha = 0.6
    layout = column(Div(text=f"<b>{title}</b>"), row(lat, served, cpu))
    html = path.with_suffix(".html")
    _render.write_html(layout, html, title)
    (png,) = _render.render_pngs([html])
    html.unlink()
    return png


def print_levels(levels: list[LevelResult], label: str) -> None:
    print(f"\n{label}: each session moves Λ {levels[0].rate:g}x/s; change -> server reply "
          "carrying the new profile data")
    print(f"{'N':>3s} {'moves/s':>8s} {'offered':>8s} {'late':>5s} {'err':>4s} "
          f"{'median ms':>10s} {'p95 ms':>8s} {'max ms':>8s} {'CPU core':>9s} "
          f"{'CPU ms/move':>12s} {'RSS MB':>7s} {'msg/move':>9s} {'kB/move':>8s}")
    for r in levels:
        print(f"{r.sessions:3d} {r.moves_per_s:8.1f} {r.rate * r.sessions:8.1f} {r.late:5d} "
              f"{r.errors:4d} {r.median_ms:10.1f} {r.p95_ms:8.1f} {r.max_ms:8.1f} "
              f"{r.cpu_per_s:9.2f} {r.cpu_ms_per_move:12.1f} {r.rss_mb:7.0f} "
              f"{r.messages_per_move:9.1f} {r.kb_per_move:8.1f}")
        for text in r.error_text:
            print("    error:", text)


async def run(runs: list[tuple[str, serving.Server, Target]], levels: list[int],
              duration: float, rate: float) -> dict[str, list[LevelResult]]:
    """Every load level N in turn; at each N every run (label, server, target) in turn.

    Interleaving the runs at each N puts them under the same load of the shared
    machine, so their ratios mean something even when the absolute figures drift.
    """
    out: dict[str, list[LevelResult]] = {label: [] for label, _, _ in runs}
    for n in levels:
        for label, server, target in runs:
            res = await run_level(server.url, n, duration, rate, server, target)
            out[label].append(res)
            print_levels([res], f"{label}, N = {n}")
            await asyncio.sleep(2.0)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sessions", type=int, nargs="+", default=[1, 5, 10, 20, 30],
                    help="the load levels N")
    ap.add_argument("--duration", type=float, default=30.0, help="seconds of moving per level")
    ap.add_argument("--rate", type=float, default=4.0, help="moves per second per session")
    ap.add_argument("--floor", action="store_true",
                    help="also drive the bare Panel page (benchmarks/floor_app.py) at each N")
    ap.add_argument("--behind-nginx", type=int, metavar="K", default=0,
                    help="also drive deploy/serve.sh with K app processes behind nginx")
    ap.add_argument("--url", help="drive this server (loopback) instead of starting one")
    ap.add_argument("--pids", type=int, nargs="*", default=[],
                    help="with --url: server process ids to read CPU and RSS from")
    ap.add_argument("--churn", type=int, default=200,
                    help="sessions opened and closed one by one for the memory check (0: skip)")
    ap.add_argument("--json", type=Path, help="write the figures to this file")
    ap.add_argument("--plot", type=Path, help="write the plot here (PNG, e.g. docs/load.png)")
    args = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # stop the servers on kill
    with contextlib.ExitStack() as stack:
        if args.url:
            _loopback(args.url)
            one = serving.Server(url=args.url.rstrip("/"), pids=list(args.pids))
            runs = [(args.url, one, EXPLORER)]
        else:
            scripts = ["benchmarks/floor_app.py"] if args.floor else []
            one = stack.enter_context(serving.serve(scripts=scripts))
            runs = [("explorer, one process", one, EXPLORER)]
            if args.floor:
                runs.append(("floor: bare Panel page, one process", one, FLOOR))
        if args.behind_nginx:
            dep = stack.enter_context(serving.serve_behind_nginx(args.behind_nginx))
            runs.append((f"explorer, {args.behind_nginx} processes + nginx", dep, EXPLORER))
        results = asyncio.run(run(runs, args.sessions, args.duration, args.rate))
        for label, levels in results.items():
            print_levels(levels, label)
        first = results[runs[0][0]]
        last = first[-1]
        print(f"\ntarget at N = {last.sessions} ({runs[0][0]}): p95 <= 250 ms with no errors: "
              f"{'met' if last.p95_ms <= 250 and last.errors == 0 else 'NOT met'} "
              f"(p95 {last.p95_ms:.0f} ms, {last.errors} errors); server CPU per move "
              f"{min(r.cpu_ms_per_move for r in first):.1f} ms at best (target <= 5 ms)")
        memory = None
        if args.churn and one.pids:
            memory = asyncio.run(churn(one.url, args.churn, one))
            r = memory["rss_mb"]
            print(f"memory: RSS {r[min(10, args.churn)]:.0f} MB after the first 10 sessions, "
                  f"{r[args.churn]:.0f} MB after {args.churn} opened and closed one by one "
                  f"({100 * memory['growth']:+.1f} %; target within 15 %)")
    if args.json:
        args.json.write_text(json.dumps({
            "rate": args.rate, "duration": args.duration, "memory": memory,
            "runs": {k: [asdict(r) for r in v] for k, v in results.items()}}, indent=1))
    if args.plot:
        print("plot:", plot(results, args.plot))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
