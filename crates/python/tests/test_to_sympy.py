"""`Formula.to_sympy()`: the SymPy Boolean, evaluated by SymPy, agrees with `is_unsafe`."""

import numpy as np
import pytest
import sympy

import corners
from conftest import ALL_EXAMPLES, EXAMPLES, VALUES, random_points


def _near_boundary(f, x, y, rel=1e-9):
    """Whether `is_unsafe` changes within a relative `rel` of (x, y)."""
    h = rel * max(1.0, abs(x), abs(y))
    v = f.is_unsafe(x, y)
    return any(f.is_unsafe(x + dx, y + dy) != v for dx in (-h, 0, h) for dy in (-h, 0, h))


@pytest.mark.parametrize("name", ALL_EXAMPLES)
def test_round_trip_at_1000_points(name):
    f = corners.load(EXAMPLES / f"{name}.corners").region(**VALUES.get(name, {}))
    e = f.to_sympy()
    assert isinstance(e, sympy.logic.boolalg.Boolean)
    xo, yo = sympy.symbols("xo yo")
    assert e.free_symbols <= {xo, yo}
    fn = sympy.lambdify((xo, yo), e, modules=corners.lambdify_modules())
    pts = random_points(f.window, 1000, seed=11)
    x, y = pts[:, 0].copy(), pts[:, 1].copy()
    with np.errstate(all="ignore"):
        got = np.broadcast_to(np.asarray(fn(x, y), dtype=bool), x.shape)
    want = f.is_unsafe(x, y)
    bad = [i for i in np.flatnonzero(got != want) if not _near_boundary(f, x[i], y[i])]
    assert not bad, f"{name}: SymPy disagrees at {[tuple(pts[i]) for i in bad[:5]]}"
    assert want.any() and not want.all()


@pytest.mark.parametrize("name", ["acasx", "uav", "xofy"])
def test_exact_subs_agrees(name):
    """SymPy's own exact evaluation (subs, no floats) at a few points."""
    f = corners.load(EXAMPLES / f"{name}.corners").region()
    e = f.to_sympy()
    xo, yo = sympy.symbols("xo yo")
    pts = random_points(f.window, 40, seed=2)
    for x, y in pts:
        v = e.subs({xo: sympy.Rational(x), yo: sympy.Rational(y)})
        assert v in (sympy.true, sympy.false), v
        if not _near_boundary(f, x, y):
            assert bool(v) == f.is_unsafe(x, y), (name, x, y)


def test_parameters_carry_their_assumptions():
    f = corners.load(EXAMPLES / "acasx_symbolic.corners").region()
    e = f.to_sympy()
    names = {s.name: s for s in e.free_symbols}
    assert set(names) == {"xo", "yo", "c", "b", "w", "h"}
    assert names["c"].is_positive and names["w"].is_positive
    assert names["xo"].is_positive is None
    c = sympy.Symbol("c")
    assert c in f.to_sympy(symbols={"c": c}).free_symbols
