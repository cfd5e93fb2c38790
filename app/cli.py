"""``muI-explorer``: serve the explorer with ``panel serve``, passing every argument through.

``muI-explorer --port 5007 --show`` runs
``panel serve <repo>/app/explorer.py --port 5007 --show``; any ``panel serve``
flag works (``--address``, ``--allow-websocket-origin``, ``--liveness``, ...).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

__all__ = ["EXPLORER", "command", "main"]

#: The Panel script served.
EXPLORER = Path(__file__).resolve().with_name("explorer.py")


def command(args: list[str]) -> list[str]:
    """The ``panel serve`` command line for the extra arguments ``args``.

    >>> command(["--port", "5007"])[-2:]
    ['--port', '5007']
    """
    return [sys.executable, "-m", "panel", "serve", str(EXPLORER), *args]


def main(argv: list[str] | None = None) -> None:
    """Replace this process with ``panel serve app/explorer.py ARGS...``."""
    cmd = command(list(sys.argv[1:] if argv is None else argv))
    os.execv(cmd[0], cmd)


if __name__ == "__main__":
    main()
