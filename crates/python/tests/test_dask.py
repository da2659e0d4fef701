"""The Dask example (examples/python/dask_monte_carlo.py) on a small set: 100,000 points,
2 workers of a LocalCluster on loopback; its counts equal a local evaluation of the same
encounters."""

import importlib.util

import numpy as np
import pytest

import corners
from conftest import EXAMPLES, ROOT

pytest.importorskip("dask.distributed")


def _example():
    spec = importlib.util.spec_from_file_location("dask_monte_carlo", ROOT / "examples/python/dask_monte_carlo.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_dask_example_on_100000_points_with_2_workers():
    mod = _example()
    r = mod.run(EXAMPLES / "uav.corners", points=100_000, partitions=4, workers=2, seed=5)
    assert r["points"] == 100_000 and r["partitions"] == 4
    f = corners.load(EXAMPLES / "uav.corners").region()
    want = 0
    for i, n in enumerate(r["sizes"]):
        part = mod.encounters(5 + i, n, r["window"])
        want += int(f.is_unsafe(part["xo"].to_numpy(), part["yo"].to_numpy()).sum())
    assert r["unsafe"] == want
    assert 0 < r["unsafe"] < r["points"]
