"""Monte Carlo encounter analysis on Dask: classify millions of obstacle positions against an
unsafe region generated once.

A safety analyst's encounter set is a table of obstacle positions relative to the vehicle's
manoeuvre (here: uniform over a window around the UAV turn of examples/uav.corners). The region
is generated once on the client; the `corners.Formula` is pickled to the workers (it travels as
its JSON form), and each partition of the Dask DataFrame is classified by `Formula.is_unsafe`
over its NumPy columns, at Rust speed, with `map_partitions`.

    python examples/python/dask_monte_carlo.py                    # 10 million points, local cluster
    python examples/python/dask_monte_carlo.py --points 100000 --workers 2
    python examples/python/dask_monte_carlo.py --scheduler tcp://HOST:8786   # a real cluster

Without --scheduler a `dask.distributed.LocalCluster` is started on the loopback interface
(127.0.0.1, no dashboard); with it, the same code runs on that cluster unchanged (its workers
need `corners` installed).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import pandas as pd

import corners

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_SPEC = ROOT / "examples" / "uav.corners"


def encounters(seed: int, n: int, window) -> pd.DataFrame:
    """One partition of the encounter set: `n` obstacle positions uniform over `window`,
    from the random stream `seed` (so a partition is the same wherever it is made)."""
    x0, x1, y0, y1 = window
    rng = np.random.default_rng(seed)
    return pd.DataFrame({"xo": rng.uniform(x0, x1, n), "yo": rng.uniform(y0, y1, n)})


def classify(part: pd.DataFrame, formula: corners.Formula) -> pd.DataFrame:
    """The partition with an `unsafe` column: one verdict per obstacle (touching is unsafe)."""
    out = part.copy()
    # One thread per call: Dask already runs one partition per worker thread.
    out["unsafe"] = formula.is_unsafe(
        part["xo"].to_numpy(dtype=np.float64), part["yo"].to_numpy(dtype=np.float64), threads=1
    )
    return out


def run(spec=DEFAULT_SPEC, points=10_000_000, partitions=None, workers=2, scheduler=None,
        seed=0, values=None):
    """Classify `points` random encounters against the region of `spec` on Dask; returns
    the counts, the unsafe fraction and the wall time."""
    import dask.dataframe as dd
    from dask.distributed import Client, LocalCluster

    formula = corners.load(spec).region(**(values or {}))
    x0, x1, y0, y1 = formula.window
    # The encounter window: the region's window widened by half on each side.
    dx, dy = (x1 - x0) / 2, (y1 - y0) / 2
    window = (x0 - dx, x1 + dx, y0 - dy, y1 + dy)
    partitions = partitions or max(2 * workers, points // 1_000_000)
    sizes = [points // partitions + (1 if i < points % partitions else 0) for i in range(partitions)]

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        meta = pd.DataFrame({"xo": pd.Series(dtype="f8"), "yo": pd.Series(dtype="f8")})
        df = dd.from_map(lambda i: encounters(seed + i, sizes[i], window), list(range(partitions)),
                         meta=meta)
        start = time.perf_counter()
        classified = df.map_partitions(classify, formula,
                                       meta={"xo": "f8", "yo": "f8", "unsafe": "bool"})
        unsafe, total = client.compute([classified["unsafe"].sum(), classified["unsafe"].count()],
                                       sync=True)
        seconds = time.perf_counter() - start
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return {"points": int(total), "unsafe": int(unsafe), "fraction": unsafe / total,
            "partitions": partitions, "seconds": seconds, "window": window, "seed": seed,
            "sizes": sizes}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(DEFAULT_SPEC))
    ap.add_argument("--points", type=int, default=10_000_000)
    ap.add_argument("--partitions", type=int, default=None)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    r = run(a.spec, a.points, a.partitions, a.workers, a.scheduler, a.seed)
    print(f"{r['points']:,} encounters, {r['unsafe']:,} unsafe ({100 * r['fraction']:.3f} %), "
          f"{r['partitions']} partitions, {r['seconds']:.2f} s "
          f"({r['points'] / r['seconds'] / 1e6:.1f} million points/s)")


if __name__ == "__main__":
    main()
