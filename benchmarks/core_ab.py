"""The local-profile rows of ``benchmarks/run.py`` for this tree and another one, interleaved.

Run:  .venv/bin/python benchmarks/core_ab.py /path/to/other/checkout [--rounds 3]

Each round times, in one fresh process per tree (that tree's own ``.venv`` and ``muI_core``),
``plane_shear`` (whole gap and localised) and ``poiseuille`` at n = 401 with ``run.py``'s own
``median_seconds`` (median of 15 repeats of 200 calls, process CPU time), plus the whole gap at
n = 11 and 3201 and the scipy per-point baseline of ``run.py``. Rounds alternate the trees, so
that the load of a shared machine falls on both alike; the summary gives the median over the
rounds and their range. Used for the README's "previous core (same runs)" column.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]

_ROWS = r"""
import sys
sys.path.insert(0, sys.argv[1])
from benchmarks.run import median_seconds, naive_plane_shear, naive_poiseuille
from muI_core import plane_shear, poiseuille
rows = {
    "whole gap": lambda: plane_shear(4.0, 0.1, 0.01, n=401),
    "localised": lambda: plane_shear(100.0, 0.01, 0.01, n=401),
    "poiseuille": lambda: poiseuille(20.0, 1.0, n=401),
    "whole gap n=11": lambda: plane_shear(4.0, 0.1, 0.01, n=11),
    "whole gap n=3201": lambda: plane_shear(4.0, 0.1, 0.01, n=3201),
}
for name, fn in rows.items():
    print(f"{name}\t{median_seconds(fn, 15, 200) * 1e6:.2f}")
baselines = {"scipy whole gap": lambda: naive_plane_shear(4.0, 0.1, 0.01, 401),
             "scipy poiseuille": lambda: naive_poiseuille(20.0, 1.0, 401)}
for name, fn in baselines.items():
    print(f"{name}\t{median_seconds(fn, 3, 1) * 1e6:.0f}")
"""


def run_tree(tree: Path) -> dict[str, float]:
    out = subprocess.run([str(tree / ".venv" / "bin" / "python"), "-c", _ROWS, str(tree)],
                         capture_output=True, text=True, check=True, cwd=tree).stdout
    return {name: float(value) for name, value in (line.split("\t") for line in out.splitlines())}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("other", type=Path, help="another checkout with its own .venv")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args(argv)
    trees = {"this tree": HERE, str(args.other): args.other.resolve()}
    samples: dict[str, dict[str, list[float]]] = {name: {} for name in trees}
    for round_ in range(args.rounds):
        for name, tree in trees.items():
            for row, value in run_tree(tree).items():
                samples[name].setdefault(row, []).append(value)
            print(f"round {round_ + 1}/{args.rounds} done: {name}", file=sys.stderr)
    rows = list(next(iter(samples.values())))
    print(f"{'us (median of rounds, range)':28s}" + "".join(f"{name[-24:]:>28s}" for name in trees))
    for row in rows:
        cells = []
        for name in trees:
            v = samples[name][row]
            cells.append(f"{statistics.median(v):.1f} ({min(v):.1f}-{max(v):.1f})")
        print(f"{row:28s}" + "".join(f"{c:>28s}" for c in cells))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
