"""Screenshots of every lesson step on a phone and on a projector, to look at.

    .venv/bin/python scripts/lesson_screenshots.py [OUT_DIR]   # default artifacts/lessons

Serves the app as the tests do (``tests/app/conftest.py``: ``served``), walks every
lesson (every file of ``app/lessons/``, so lessons added later are included) with Next in
headless Chromium at 390x844 and at 1920x1080 in presentation mode (``?present=1``), waits
at each step
until the URL holds the step's whole state (the transition has ended), and writes
``NAME-K-WxH.png`` plus ``scroll-width-WxH.json`` (``document.documentElement.scrollWidth``
per step: wider than the viewport means the page scrolls sideways). Not a test: ~30
animated steps per size take minutes on a loaded machine; the browser tests check the
lesson mechanics on a few steps (``tests/app/test_classroom_browser.py``).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from urllib.parse import urlencode

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests" / "app")]

from browser_helpers import wait_text  # noqa: E402
from conftest import CHROMIUM, CHROMIUM_ARGS, served  # noqa: E402

from app.lessons import LessonRunner, load_lessons  # noqa: E402
from app.state import ExplorerState  # noqa: E402

#: (width, height, extra query): a phone, and a projector in presentation mode.
VIEWPORTS = ((390, 844, ""), (1920, 1080, "&present=1"))


def walk(page, url: str, out: Path, width: int, height: int, extra: str = ""
         ) -> dict[str, int]:
    """Screenshot every step of every lesson; return the scroll width of each."""
    page.set_viewport_size({"width": width, "height": height})
    widths = {}
    for name, lesson in load_lessons().items():
        page.goto(url + f"?lesson={name}&step=1{extra}")
        n = len(lesson.steps)
        for k, step in enumerate(lesson.steps, start=1):
            if k > 1:
                page.locator(".lesson-next button").click()
            wait_text(page, ".lesson-position", rf"Step {k} of {n}", timeout=30_000)
            wait_text(page, ".lesson-text", re.escape(step.title), timeout=30_000)
            target = urlencode(LessonRunner(ExplorerState(), lesson).target(k - 1))
            page.wait_for_function("(t) => t.split('&').every("
                                   "kv => window.location.search.includes(kv))", arg=target,
                                   timeout=30_000)
            wait_text(page, ".lesson-text", "Look at", timeout=30_000)
            page.wait_for_timeout(800)  # a smooth scroll to the step's view has ended
            # A phone scrolls: the whole page; a projector shows what is on the screen.
            page.screenshot(path=str(out / f"{name}-{k}-{width}x{height}.png"),
                            full_page=width < 1000)
            widths[f"{name}-{k}"] = page.evaluate("() => document.documentElement.scrollWidth")
    return widths


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, nargs="?", default=ROOT / "artifacts" / "lessons",
                        help="directory of the PNG files (created if missing)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    from playwright.sync_api import sync_playwright

    try:
        with served("lesson-screenshots") as server, sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
            try:
                page = browser.new_page()
                for width, height, extra in VIEWPORTS:
                    widths = walk(page, server.url, args.out, width, height, extra)
                    (args.out / f"scroll-width-{width}x{height}.json").write_text(
                        json.dumps(widths, indent=1))
                    wide = {k: w for k, w in widths.items() if w > width}
                    print(f"{width}x{height}: {len(widths)} steps, wider than the viewport: "
                          f"{wide or 'none'}")
            finally:
                browser.close()
    except AssertionError as err:  # served() checks the server log after the screenshots
        print(f"screenshots written; {err}", file=sys.stderr)
        raise SystemExit(1) from None


if __name__ == "__main__":
    main()
