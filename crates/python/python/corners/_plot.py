"""``Formula.plot``: the picture of ``corners plot`` on a matplotlib axis."""

from __future__ import annotations

# The CLI's colours (src/plot.rs), as matplotlib RGB.
_UNSAFE = (176 / 255, 176 / 255, 188 / 255)
_SAFE = (206 / 255, 236 / 255, 198 / 255)
_TRAJECTORY = (128 / 255, 0, 128 / 255)
_NOTCH = (214 / 255, 0, 0)
_TRANSITION = (0, 0, 0)


def plot(formula, ax=None, window=None):
    """Draw `formula`'s region (grey unsafe, green safe, one cell per pixel as the CLI), the
    notches (hatched red), the trajectory (dashed purple) and the transition points (black)."""
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Polygon as MplPolygon

    data = formula.figure_data(window)
    if ax is None:
        _, ax = plt.subplots()
    x0, x1, y0, y1 = data["window"]
    raster = np.asarray(data["raster"], dtype=float)
    ax.imshow(
        raster,
        extent=(x0, x1, y0, y1),
        origin="upper",
        cmap=ListedColormap([_SAFE, _UNSAFE]),
        vmin=0,
        vmax=1,
        interpolation="nearest",
        aspect="equal",
    )
    for k, outline in enumerate(data["notches"]):
        if len(outline) >= 3:
            ax.add_patch(
                MplPolygon(
                    outline, closed=True, fill=False, edgecolor=_NOTCH, hatch="///",
                    linewidth=1.5, label="notch" if k == 0 else None,
                )
            )
    for k, line in enumerate(data["trajectory"]):
        if line:
            xs, ys = zip(*line)
            ax.plot(xs, ys, linestyle="--", color=_TRAJECTORY, label="trajectory" if k == 0 else None)
    if data["transition_points"]:
        xs, ys = zip(*data["transition_points"])
        ax.plot(xs, ys, "o", color=_TRANSITION, markersize=4, label="transition points")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("xo")
    ax.set_ylabel("yo")
    ax.set_title(data["title"])
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
    return ax
