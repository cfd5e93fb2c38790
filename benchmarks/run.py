"""Speed of muI_core, each figure printed beside a baseline measured in the same run.

Run:  make bench        (or: .venv/bin/python benchmarks/run.py [--quick])

Baselines are straightforward per-point scipy implementations of the same
balance (``quad`` for the velocity, ``brentq`` for the unknown stress or the
critical height), the way one would write it without the closed forms. The
machines are noisy, so compare ratios, not absolute times. Times are CPU time of
this process (``time.process_time``), which on a machine shared by several jobs
excludes the time spent waiting for a core.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.nonlocal_app_bench import nonlocal_app_benchmarks  # noqa: E402
from benchmarks.nonlocal_bench import nonlocal_rows  # noqa: E402
from benchmarks.transient_bench import transient_benchmarks  # noqa: E402
from benchmarks.transient_panel_bench import transient_panel_benchmark  # noqa: E402
from muI_core import (  # noqa: E402
    GLASS_BEADS,
    lambda_critical,
    plane_shear,
    poiseuille,
    poiseuille_u_max,
)

MU_S, MU_2, I0 = GLASS_BEADS.mu_s, GLASS_BEADS.mu_2, GLASS_BEADS.I0


def median_seconds(fn, repeat: int, number: int) -> float:
    fn()  # warm up
    samples = []
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        samples.append((time.process_time() - t0) / number)
    return statistics.median(samples)


# --- baselines: the balance solved point by point with quad + brentq -------------------------

def _shear_rate(y, k1, Lambda, alpha, epsilon):
    """Eq. 12: shear rate of plane shear for a given uniform stress k1."""
    P = 1.0 + epsilon * Lambda * (1.0 - y)
    mu = k1 / P
    if mu <= MU_S:
        return 0.0
    return Lambda * I0 * math.sqrt(P) * (mu - MU_S) / (alpha * (MU_2 - mu))


def naive_lambda_critical(alpha, epsilon):
    kappa = (MU_2 - MU_S) / MU_S

    def top_velocity(Lc):  # localized layer of thickness Lc, yield at its bottom
        k1 = MU_S * (1.0 + epsilon * Lc)

        def rate(z):  # depth z (grain diameters) below the moving plate
            P = 1.0 + epsilon * z
            mu = k1 / P
            return math.sqrt(P) * I0 * (mu - MU_S) / (alpha * (MU_2 - mu))

        return quad(rate, 0.0, Lc, epsabs=0.0, epsrel=1e-12, limit=200)[0] - 1.0

    return brentq(top_velocity, 1e-12, kappa / epsilon * (1 - 1e-15), xtol=1e-15, rtol=1e-14)


def naive_plane_shear(Lambda, alpha, epsilon, n):
    Lc = naive_lambda_critical(alpha, epsilon)
    y = np.linspace(0.0, 1.0, n)
    if Lambda > Lc:
        y_c = 1.0 - Lc / Lambda
        k1 = MU_S * (1.0 + epsilon * Lc)
    else:
        y_c = 0.0

        def top(k1):
            return quad(_shear_rate, 0.0, 1.0, args=(k1, Lambda, alpha, epsilon),
                        epsabs=0.0, epsrel=1e-12, limit=200)[0] - 1.0

        k1 = brentq(top, MU_S * (1 + epsilon * Lambda) * (1 + 1e-15), MU_2 * (1 - 1e-15),
                    xtol=1e-15, rtol=1e-14)
    u = [quad(_shear_rate, y_c, yi, args=(k1, Lambda, alpha, epsilon), epsabs=0.0,
              epsrel=1e-12)[0] if yi > y_c else 0.0 for yi in y]
    return np.array(u)


def naive_poiseuille(Lambda, beta, n):
    y_c = 0.5 - MU_S / beta**2

    def rate(y):
        tau = beta**2 * (0.5 - y)
        return Lambda * I0 * (tau - MU_S) / (beta * (MU_2 - tau)) if tau > MU_S else 0.0

    y = np.linspace(0.0, 1.0, n)
    return np.array([quad(rate, 0.0, min(min(yi, 1 - yi), y_c), epsabs=0.0,
                          epsrel=1e-12)[0] for yi in y])


def u_max_curve_row(rep: int):
    """u_max over 200 values of beta: vectorised, beside the per-beta poiseuille() loop."""
    betas = np.linspace(0.6, 1.13, 200)
    fast = median_seconds(lambda: poiseuille_u_max(20.0, betas), rep, 50)
    slow = median_seconds(lambda: [poiseuille(20.0, float(b), n=5).u_max for b in betas], 3, 2)
    return ("poiseuille_u_max, 200 betas (vs a poiseuille() loop)", fast * 1e6, "us", math.nan,
            slow * 1e6, slow / fast)


def main(argv=None) -> int:
    warnings.simplefilter("ignore", IntegrationWarning)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = parser.parse_args(argv)
    rep = 5 if args.quick else 15
    n = 401
    rows = []

    cases = {
        "plane_shear n=401, whole gap flows (L=4, a=0.1, e=0.01)": (4.0, 0.1, 0.01),
        "plane_shear n=401, localised (L=100, a=0.01, e=0.01)": (100.0, 0.01, 0.01),
    }
    for label, (L, a, e) in cases.items():
        fast = median_seconds(lambda L=L, a=a, e=e: plane_shear(L, a, e, n=n), rep, 200)
        slow = median_seconds(lambda L=L, a=a, e=e: naive_plane_shear(L, a, e, n), 3, 1)
        rows.append((label, fast * 1e6, "us", 50.0, slow * 1e6, slow / fast))

    fast = median_seconds(lambda: poiseuille(20.0, 1.0, n=n), rep, 200)
    slow = median_seconds(lambda: naive_poiseuille(20.0, 1.0, n), 3, 1)
    rows.append(("poiseuille n=401 (L=20, b=1.0)", fast * 1e6, "us", 50.0, slow * 1e6,
                 slow / fast))

    alpha = np.logspace(-3, 0, 256)[:, None]
    epsilon = np.logspace(-4, 0, 256)[None, :]
    grid = median_seconds(lambda: lambda_critical(alpha, epsilon), max(3, rep // 3), 1)
    sample = [(a, e) for a in np.logspace(-3, 0, 4) for e in np.logspace(-4, 0, 4)]
    t0 = time.process_time()
    for a, e in sample:
        naive_lambda_critical(a, e)
    per_point_naive = (time.process_time() - t0) / len(sample)
    per_point_fast = grid / alpha.size / epsilon.size
    rows.append(("lambda_critical 256x256 map", grid * 1e3, "ms", 10.0,
                 per_point_naive * alpha.size * epsilon.size * 1e3,
                 per_point_naive / per_point_fast))

    rows.extend(nonlocal_rows(median_seconds, rep))
    rows.append(u_max_curve_row(rep))

    print(f"{'benchmark':58s} {'median':>12s} {'floor':>8s} {'scipy per-point':>17s} "
          f"{'speed-up':>9s}")
    for label, value, unit, floor, base, ratio in rows:
        base_txt = f"{base / 1e3:,.0f} ms" if unit == "us" else f"{base / 1e3:,.0f} s"
        floor_txt = f"{floor:6.0f}{unit:2s}" if math.isfinite(floor) else f"{'-':>8s}"
        print(f"{label:58s} {value:9.1f} {unit:2s} {floor_txt} {base_txt:>17s} {ratio:8.0f}x")
    print("\n'floor' is the ceiling of issue 9 (item 7) for the median; 'scipy per-point' is "
          "the baseline (quad + brentq per point,\nmeasured now; for the map extrapolated from "
          "16 points; for u_max the per-beta poiseuille() loop); speed-up = baseline / muI_core.")
    # What the cost depends on: a fixed part (root solves, Python overhead) plus a
    # per-point part (vectorised closed forms); the map is per point only.
    print("\ncost breakdown (median):")
    for n_pts in (11, 401, 3201):
        t = median_seconds(lambda n_pts=n_pts: plane_shear(100.0, 0.01, 0.01, n=n_pts), rep, 200)
        t_full = median_seconds(lambda n_pts=n_pts: plane_shear(4.0, 0.1, 0.01, n=n_pts), rep, 200)
        print(f"  plane_shear n={n_pts:5d}: localised {t * 1e6:7.1f} us, whole gap "
              f"{t_full * 1e6:7.1f} us")
    for side in (64, 256, 1024):
        a = np.logspace(-3, 0, side)[:, None]
        e = np.logspace(-4, 0, side)[None, :]
        t = median_seconds(lambda a=a, e=e: lambda_critical(a, e), 3, 1)
        print(f"  lambda_critical {side}x{side}: {t * 1e3:8.1f} ms = "
              f"{t / side**2 * 1e9:6.0f} ns per point")
    transient_benchmarks(median_seconds, max(3, rep // 3))
    nonlocal_app_benchmarks(rep)
    transient_panel_benchmark()
    failed = [r[0] for r in rows if r[1] > r[3]]
    if failed:
        print("ABOVE CEILING:", ", ".join(failed))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
