"""The NASA point-versus-moving-polygon detectors (Narkawicz & Hagen; PolyCARP's algorithms),
rounding-sound in f64, exactly as ``corners call`` answers them.

Vectors are sequences of two numbers ``(x, y)``, polygons sequences of vectors in
counterclockwise order (NumPy arrays of shape ``(n, 2)`` work too). Argument names are those of
the JSON call protocol, so ``detect.detect_3d(**call_args)`` takes a call's arguments as they
are. Bad input (a non-finite number, a clockwise polygon, a negative time, a vector of three
numbers) raises ``ValueError`` with ``corners call``'s message.
"""

from ._corners import (
    conflict_intervals,
    definitely_inside,
    definitely_outside,
    detect_3d,
    detect_diff_2d,
    detect_exit_3d,
    detect_same_2d,
    edge_detect,
    near_edge,
    quad_min_box_le_d,
    quad_min_le_d,
    segments_close,
    well_formed,
)

__all__ = [
    "conflict_intervals",
    "definitely_inside",
    "definitely_outside",
    "detect_3d",
    "detect_diff_2d",
    "detect_exit_3d",
    "detect_same_2d",
    "edge_detect",
    "near_edge",
    "quad_min_box_le_d",
    "quad_min_le_d",
    "segments_close",
    "well_formed",
]
