"""Every detector through Python agrees with `corners call` on random inputs, errors
included (a bad input is a ValueError with the call's message)."""

import math

import numpy as np
import pytest

from corners import detect
from conftest import cli_call

R = np.random.default_rng(2024)


def _num(scale=10.0):
    return float(R.uniform(-scale, scale))


def _vec(scale=10.0):
    return [_num(scale), _num(scale)]


def _poly(ccw=True):
    n = int(R.integers(3, 9))
    cx, cy, r = _num(5), _num(5), float(R.uniform(0.5, 4))
    angles = np.sort(R.uniform(0, 2 * math.pi, n))
    pts = [[cx + r * math.cos(a), cy + r * math.sin(a)] for a in angles]
    if R.random() < 0.03:
        pts = pts[:2]  # too few vertices
    return pts if ccw else pts[::-1]


def _args(fn):
    poly = _poly(ccw=R.random() > 0.05)
    vels = [_vec(2) for _ in poly] if R.random() > 0.03 else [_vec(2)]
    t = float(R.uniform(-1, 0)) if R.random() < 0.03 else float(R.uniform(0, 20))
    buff = float(R.uniform(-0.01, 0)) if R.random() < 0.03 else float(R.uniform(1e-4, 0.5))
    f = float(R.uniform(1e-3, 1))
    table = {
        "quad_min_le_d": lambda: dict(a=_num(), b=_num(), c=_num(), bound=_num()),
        "quad_min_box_le_d": lambda: dict(a=_num(), b=_num(), c=_num(), d=_num(), e=_num(),
                                          f=_num(), bound=_num()),
        "near_edge": lambda: dict(pi=_vec(), pj=_vec(), s=_vec(), buff=buff),
        "definitely_outside": lambda: dict(poly=poly, s=_vec(), buff=buff),
        "definitely_inside": lambda: dict(poly=poly, s=_vec(), buff=buff),
        "segments_close": lambda: dict(c=_vec(), d=_vec(), e=_vec(), f=_vec(), buff=buff),
        "detect_same_2d": lambda: dict(t=t, s=_vec(), v=_vec(2), poly=poly, vel=_vec(2), buff=buff),
        "edge_detect": lambda: dict(t=t, s=_vec(), v=_vec(2), pi=_vec(), pj=_vec(), vi=_vec(2),
                                    vj=_vec(2), f=f),
        "detect_diff_2d": lambda: dict(t=t, s=_vec(), v=_vec(2), poly=poly, vels=vels, f=f, buff=buff),
        "well_formed": lambda: dict(poly=poly, buff=buff, kappa=float(R.uniform(-0.5, 3.5))),
    }
    if fn in table:
        return table[fn]()
    # A cell that stays well formed while it drifts and warps: evenly spread vertices, one
    # drift velocity with small per-vertex differences, a short lookahead, a small buffer.
    n = int(R.integers(3, 9))
    cx, cy, r = _num(5), _num(5), float(R.uniform(2, 5))
    angles = 2 * math.pi * (np.arange(n) + R.uniform(-0.2, 0.2, n)) / n
    poly = [[cx + r * math.cos(a), cy + r * math.sin(a)] for a in angles]
    if R.random() < 0.03:
        poly = poly[::-1]
    drift = _vec(1)
    vels = [[drift[0] + _num(0.05), drift[1] + _num(0.05)] for _ in poly]
    if R.random() < 0.03:
        vels = vels[:1]
    t = float(R.uniform(-1, 0)) if R.random() < 0.03 else float(R.uniform(0, 5))
    buff = float(R.uniform(1e-4, 0.05))
    pmin = _num(5)
    pmax = pmin + (float(R.uniform(-1, 0)) if R.random() < 0.03 else float(R.uniform(0, 6)))
    return dict(t=t, s=_vec(), v=_vec(2), sz=_num(5), vz=_num(1), poly=poly, vels=vels,
                pmin=pmin, pmax=pmax, vsp=_num(1), buff=buff, f=f)


@pytest.mark.parametrize("fn", detect.__all__)
def test_agrees_with_corners_call(cli, fn):
    calls = [dict(fn=fn, **_args(fn)) for _ in range(300)]
    answers = cli_call(cli, calls)
    results = errors = 0
    seen = set()
    for call, answer in zip(calls, answers):
        args = {k: v for k, v in call.items() if k != "fn"}
        if "error" in answer:
            with pytest.raises(ValueError) as e:
                getattr(detect, fn)(**args)
            assert str(e.value) == answer["error"], call
            errors += 1
        else:
            got = getattr(detect, fn)(**args)
            if fn == "conflict_intervals":
                assert [list(i) for i in got] == answer["result"], call
                seen.add(bool(got))
            else:
                assert got is answer["result"], call
                seen.add(got)
            results += 1
    assert results > 100, (fn, results, errors)
    # Both answers occur (some conflict, some none), so agreement says something.
    assert seen == {True, False}, (fn, seen)


def test_numpy_inputs_and_bad_shapes():
    poly = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    assert detect.definitely_outside(poly, np.array([5.0, 5.0]), 0.001) is True
    assert detect.definitely_inside(poly, (1, 1), 0.001) is True
    with pytest.raises(ValueError, match="argument `s` must be a vector"):
        detect.definitely_outside(poly, [1.0, 2.0, 3.0], 0.001)
    with pytest.raises(ValueError, match="argument `poly` must be an array of vectors"):
        detect.definitely_outside([1.0, 2.0], [1.0, 2.0], 0.001)
    with pytest.raises(ValueError, match="argument `buff` must be a number"):
        detect.definitely_outside(poly, [1.0, 2.0], "0.1")
    with pytest.raises(ValueError, match="NaN|finite"):
        detect.definitely_outside(poly, [float("nan"), 2.0], 0.001)
