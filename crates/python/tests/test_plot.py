"""`Formula.plot` draws what `corners plot` draws, on a matplotlib axis."""

import numpy as np
import pytest

import corners
from conftest import EXAMPLES

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def test_plot_draws_raster_trajectory_notches_and_transition_points(tmp_path):
    f = corners.load(EXAMPLES / "uav.corners").region()
    fig, ax = plt.subplots()
    assert f.plot(ax=ax) is ax
    data = f.figure_data()
    raster = np.asarray(data["raster"])
    # The raster is is_unsafe at the cell centres (as corners plot).
    x0, x1, y0, y1 = data["window"]
    h, w = raster.shape
    cx = x0 + (np.arange(w) + 0.5) / w * (x1 - x0)
    cy = y1 - (np.arange(h) + 0.5) / h * (y1 - y0)
    gx, gy = np.meshgrid(cx, cy)
    assert (f.is_unsafe(gx, gy) == raster).all()
    assert len(ax.images) == 1
    assert len(ax.patches) == len([n for n in data["notches"] if len(n) >= 3]) > 0
    assert len(data["trajectory"]) >= 2 and len(data["transition_points"]) == 1
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["trajectory", "transition points", "notch"] or set(labels) == {"trajectory", "transition points", "notch"}
    fig.savefig(tmp_path / "uav.png")
    assert (tmp_path / "uav.png").stat().st_size > 1000
    plt.close(fig)


def test_plot_new_axis_window_and_errors(tmp_path):
    f = corners.load(EXAMPLES / "acasx.corners").region()
    ax = f.plot(window=(-5, 10, -5, 10))
    assert ax.get_xlim() == (-5, 10)
    plt.close(ax.figure)
    with pytest.raises(corners.RegionError, match="unset parameters"):
        corners.load(EXAMPLES / "acasx_symbolic.corners").region().plot()
    p = tmp_path / "f.json"
    p.write_text(f.json())
    with pytest.raises(ValueError, match="needs a formula generated from a spec"):
        corners.load(p).plot()
