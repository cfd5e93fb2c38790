"""Fixtures of the app tests: a ``panel serve`` subprocess and headless Chromium.

The server is started exactly as the README / ``make app`` / the Dockerfile do
(``panel serve app/explorer.py --port <free port> ...``); its log is captured
to ``artifacts/`` and checked for tracebacks and errors at teardown. The
browser is Debian's ``/usr/bin/chromium`` driven by Playwright; when it is
missing the browser tests FAIL (``pytest.fail``), they never skip.
"""

from __future__ import annotations

import contextlib
import os
import re
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest

from paper import _render

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
from benchmarks import serving  # noqa: E402  (process helpers shared with the benchmarks)

ARTIFACTS = ROOT / "artifacts"
# One definition of the browser for the whole project (the paper's PNG export uses it too).
CHROMIUM = Path(_render.CHROMIUM)
CHROMIUM_ARGS = list(_render.CHROMIUM_ARGS)
#: Lines of a server log that mean something went wrong.
LOG_PROBLEMS = re.compile(r"Traceback|Exception|\bERROR\b|\bCRITICAL\b|Error:")


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    with contextlib.closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def panel_serve_command(port: int) -> list[str]:
    """The command that serves the app (same flags as the Dockerfile's CMD)."""
    return [sys.executable, "-m", "panel", "serve", "app/explorer.py", "--port", str(port),
            "--address", "127.0.0.1", "--allow-websocket-origin", f"127.0.0.1:{port}",
            "--liveness", "--num-procs", "1"]


def wait_for_liveness(port: int, proc: subprocess.Popen, timeout: float = 60.0) -> None:
    """Poll Panel's ``/liveness`` endpoint until it answers 200."""
    deadline = time.monotonic() + timeout
    url = f"http://127.0.0.1:{port}/liveness"
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"panel serve exited with code {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                if r.status == 200:
                    return
        except OSError:
            pass
        time.sleep(0.2)
    raise RuntimeError(f"{url} did not answer within {timeout} s")


class Server:
    """A running ``panel serve`` subprocess and its log file."""

    def __init__(self, port: int, proc: subprocess.Popen, log_path: Path) -> None:
        self.port, self.proc, self.log_path = port, proc, log_path
        self.url = f"http://127.0.0.1:{port}/explorer"

    def log(self) -> str:
        return self.log_path.read_text(errors="replace")


@contextlib.contextmanager
def served(name: str, command=None, cwd: Path = ROOT, env_extra=None):
    """Start ``panel serve`` (or ``command``), yield a :class:`Server`, check its log.

    ``command`` is a list or a function of the port returning one; ``env_extra``
    a function of the port returning extra environment variables.
    """
    ARTIFACTS.mkdir(exist_ok=True)
    port = free_port()
    log_path = ARTIFACTS / f"{name}-server.log"
    cmd = command(port) if callable(command) else (command or panel_serve_command(port))
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "BOKEH_LOG_LEVEL": "info",
           **(env_extra(port) if env_extra else {})}
    with log_path.open("w") as log:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT, env=env)
    server = Server(port, proc, log_path)
    try:
        wait_for_liveness(port, proc)
        yield server
    finally:
        serving.stop(proc)
    problems = [line for line in server.log().splitlines() if LOG_PROBLEMS.search(line)]
    assert not problems, "server log has problems:\n" + "\n".join(problems)


@pytest.fixture
def serve():
    """The :func:`served` context manager, for tests that start their own server."""
    return served


@pytest.fixture(scope="session")
def server():
    """One explorer server for the browser tests (log checked at teardown)."""
    with served("browser-tests") as srv:
        yield srv


@pytest.fixture(scope="session")
def chromium():
    """A headless Chromium (Debian's), with a fresh user-data-dir. Fails if missing."""
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: install it (scripts/ensure-system-packages.sh); "
                    "the browser tests must not be skipped", pytrace=False)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw, tempfile.TemporaryDirectory(prefix="muI-chromium-") as udd:
        context = pw.chromium.launch_persistent_context(
            udd, executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1600, "height": 1300}, accept_downloads=True)
        try:
            yield context
        finally:
            context.close()


class BrowserPage:
    """A Playwright page with its console errors and page errors collected."""

    def __init__(self, page) -> None:
        self.page = page
        self.errors: list[str] = []
        page.on("console", self._console)
        page.on("pageerror", lambda exc: self.errors.append(f"page error: {exc}"))

    def _console(self, msg) -> None:
        if msg.type == "error":
            self.errors.append(f"console error: {msg.text}")

    def open(self, url: str, timeout: float = 30_000) -> float:
        """Load ``url`` and wait until the profile source holds data; return seconds."""
        t0 = time.perf_counter()
        self.page.goto(url)
        self.page.wait_for_function(READY_JS, timeout=timeout)
        return time.perf_counter() - t0

    def source(self, name: str) -> dict:
        """The data of the Bokeh ColumnDataSource ``name`` in the browser, as lists."""
        return self.page.evaluate(SOURCE_JS, name)


READY_JS = """() => {
  if (!(window.Bokeh && Bokeh.documents && Bokeh.documents.length)) return false;
  const src = Bokeh.documents[0].get_model_by_name('profile');
  return src != null && src.data.y != null && src.data.y.length > 0;
}"""

SOURCE_JS = """(name) => {
  const src = Bokeh.documents[0].get_model_by_name(name);
  const out = {};
  for (const [k, v] of Object.entries(src.data)) {
    out[k] = Array.from(v, x => (x == null || Number.isNaN(x)) ? null : x);
  }
  return out;
}"""


@pytest.fixture
def page(chromium):
    """A fresh page; fails the test if the browser logged any error."""
    p = chromium.new_page()
    bp = BrowserPage(p)
    yield bp
    p.close()
    assert not bp.errors, "\n".join(bp.errors)


@pytest.fixture
def dialogs(page):
    """Messages of every dialog (alert, confirm, prompt) the page opens, each dismissed."""
    seen: list[str] = []

    def on_dialog(dialog) -> None:
        seen.append(dialog.message)
        dialog.dismiss()

    page.page.on("dialog", on_dialog)
    return seen


@pytest.fixture(scope="module")
def page_explorer():
    """One :class:`~app.explorer.Explorer` per test module, its whole page (both tabs) attached
    to a Bokeh document as a served page's is; each module's ``explorer`` fixture resets it."""
    from bokeh.document import Document

    from app.explorer import Explorer

    e = Explorer()
    e.page().get_root(Document())
    return e
