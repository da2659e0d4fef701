"""Benchmark: `Formula.is_unsafe` over 10 million obstacle points of the UAV region
(examples/uav.corners) against the SymPy export lambdified with NumPy over the same arrays,
in the same run.

    python crates/python/bench/bench_is_unsafe.py [--points N] [--repeat K] [--threads T]

Points are uniform over the region's window widened by half on each side (as the Dask
example's encounter set). Each timing is the best of K runs (wall clock); CPU seconds are
reported too, since on a shared machine the wall clock also measures the other load. The
verdicts of both are compared (they may differ only within 1e-9 of the boundary). Targets
(issue 14): >= 20 million points/s on this machine's 2 cores, and >= 5x the lambdified
export. The exit status is 0 whether or not the targets are met; the last lines say.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
import sympy

import corners

ROOT = Path(__file__).resolve().parents[3]


def best(fn, repeat):
    """(best wall seconds, CPU seconds of that run, result) of `repeat` runs of fn()."""
    out = None
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        r = fn()
        w, c = time.perf_counter() - w, time.process_time() - c
        if out is None or w < out[0]:
            out = (w, c, r)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=10_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=None, help="default: all cores")
    ap.add_argument("--spec", default=str(ROOT / "examples" / "uav.corners"))
    a = ap.parse_args()

    f = corners.load(a.spec).region()
    x0, x1, y0, y1 = f.window
    dx, dy = (x1 - x0) / 2, (y1 - y0) / 2
    rng = np.random.default_rng(2024)
    xs = rng.uniform(x0 - dx, x1 + dx, a.points)
    ys = rng.uniform(y0 - dy, y1 + dy, a.points)
    n = a.points
    print(f"spec {a.spec}: {f.stats}; {n:,} points over {tuple(round(v, 3) for v in (x0 - dx, x1 + dx, y0 - dy, y1 + dy))}")
    print(f"cores: {os.cpu_count()}, load average at start: {os.getloadavg()}")

    f.is_unsafe(xs[:100_000], ys[:100_000], threads=a.threads)  # warm up
    w, c, ours = best(lambda: f.is_unsafe(xs, ys, threads=a.threads), a.repeat)
    print(f"corners is_unsafe:  best {w:.3f} s wall ({n / w / 1e6:.1f} M points/s), "
          f"{c:.3f} s CPU ({n / c / 1e6:.1f} M points per CPU second)")

    xo, yo = sympy.symbols("xo yo")
    fn = sympy.lambdify((xo, yo), f.to_sympy(), modules=corners.lambdify_modules())

    def lambdified():
        with np.errstate(all="ignore"):
            return np.broadcast_to(np.asarray(fn(xs, ys), dtype=bool), xs.shape)

    lw, lc, theirs = best(lambdified, max(1, min(a.repeat, 3)))
    print(f"SymPy lambdify:     best {lw:.3f} s wall ({n / lw / 1e6:.1f} M points/s), "
          f"{lc:.3f} s CPU ({n / lc / 1e6:.1f} M points per CPU second)")

    differ = np.flatnonzero(ours != theirs)
    print(f"verdicts: {int(ours.sum()):,} unsafe; {differ.size} points differ")
    for i in differ[:5]:
        print(f"  differ at ({xs[i]!r}, {ys[i]!r}): corners {bool(ours[i])}")
    print(f"load average at end: {os.getloadavg()}")
    rate, ratio = n / w, lw / w
    print(f"rate {rate / 1e6:.1f} M points/s (target >= 20): {'met' if rate >= 20e6 else 'NOT met'}")
    print(f"speed-up over lambdify {ratio:.1f}x (target >= 5x): {'met' if ratio >= 5 else 'NOT met'}")


if __name__ == "__main__":
    main()
