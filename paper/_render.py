"""Standalone HTML output (inline BokehJS) and PNG screenshots in headless Chromium.

PNG files are rendered by opening each standalone HTML file in Debian's Chromium
through Playwright (Bokeh's own ``export_png`` needs Selenium and a webdriver,
which this project does not ship). Playwright cannot download its browsers on
the project's machines, so the executable is given explicitly.
"""

from __future__ import annotations

import concurrent.futures
import os
from collections.abc import Iterable
from pathlib import Path

from bokeh.embed import file_html
from bokeh.resources import INLINE

__all__ = ["CHROMIUM", "CHROMIUM_ARGS", "render_pngs", "write_html"]

#: Chromium executable (override with the environment variable ``MUI_CHROMIUM``).
CHROMIUM = os.environ.get("MUI_CHROMIUM", "/usr/bin/chromium")

#: Flags for a quiet, offline, sandbox-free headless Chromium.
CHROMIUM_ARGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)

# Same readiness test as bokeh.io.export: the document has rendered everything.
_WAIT_SCRIPT = """() => {
    const B = window.Bokeh;
    if (B == null || B.documents == null || B.documents.length == 0) return false;
    return B.documents[0].is_idle === true;
}"""


def write_html(obj, path: Path, title: str) -> Path:
    """Write a Bokeh model as a standalone HTML file with inline BokehJS.

    Parameters
    ----------
    obj : bokeh.model.Model
        Figure or layout.
    path : pathlib.Path
        Output file.
    title : str
        HTML page title.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    html = file_html(obj, resources=INLINE, title=title)
    path.write_text(html, encoding="utf-8")
    return path


def render_pngs(html_files: Iterable[Path], *, timeout_ms: float = 60_000.0) -> list[Path]:
    """Screenshot standalone Bokeh HTML files to PNG files next to them.

    Parameters
    ----------
    html_files : iterable of pathlib.Path
        Files written by :func:`write_html`; ``x.html`` gives ``x.png``.
    timeout_ms : float, optional
        Per-page time limit for BokehJS to finish rendering [ms].

    Returns
    -------
    list of pathlib.Path
        The PNG files written.

    Raises
    ------
    RuntimeError
        If Chromium cannot be started (missing executable).
    """
    if not Path(CHROMIUM).exists():
        raise RuntimeError(
            f"Chromium not found at {CHROMIUM}: install it (`make chromium`) or set MUI_CHROMIUM"
        )
    files = [Path(f) for f in html_files]
    # Playwright's sync API refuses to run in a thread that has a running asyncio
    # loop (a Panel/Tornado server, Jupyter, an earlier test): use a fresh thread.
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(_render_pngs, files, timeout_ms).result()


def _render_pngs(html_files: list[Path], timeout_ms: float) -> list[Path]:
    from playwright.sync_api import sync_playwright

    out: list[Path] = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=list(CHROMIUM_ARGS))
        try:
            page = browser.new_page(viewport={"width": 1600, "height": 1000},
                                    device_scale_factor=1)
            for html in html_files:
                html = Path(html).resolve()
                page.goto(html.as_uri())
                page.wait_for_function(_WAIT_SCRIPT, timeout=timeout_ms)
                page.wait_for_timeout(150)  # let the last canvas paint land
                png = html.with_suffix(".png")
                root = page.locator("[data-root-id] > *").first
                root.screenshot(path=str(png))
                out.append(png)
        finally:
            browser.close()
    return out
