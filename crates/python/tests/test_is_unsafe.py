"""`Formula.is_unsafe` against `corners check` (bit for bit), scalar against batch, and the
errors of bad arrays."""

import numpy as np
import pytest

import corners
from conftest import ALL_EXAMPLES, EXAMPLES, VALUES, cli_check, random_points


def _points(f, seed):
    """Random points over the region's window, a grid through it with its exact corners,
    and signed zeros and integers."""
    pts = random_points(f.window, 3000, seed)
    x0, x1, y0, y1 = f.window
    gx, gy = np.meshgrid(np.linspace(x0, x1, 33), np.linspace(y0, y1, 33))
    special = np.array([[0.0, 0.0], [-0.0, 0.0], [0.0, -0.0], [1.0, 1.0], [-1.0, 2.0], [5.0, 5.0]])
    return np.vstack([pts, np.column_stack([gx.ravel(), gy.ravel()]), special])


@pytest.mark.parametrize("name", ALL_EXAMPLES)
def test_arrays_agree_with_corners_check_bit_for_bit(cli, tmp_path, name):
    values = VALUES.get(name, {})
    f = corners.load(EXAMPLES / f"{name}.corners").region(**values)
    pts = _points(f, seed=hash(name) % 2**32)
    want = cli_check(cli, EXAMPLES / f"{name}.corners", pts, values, tmp_path)
    got = f.is_unsafe(pts[:, 0].copy(), pts[:, 1].copy())
    assert got.dtype == np.bool_ and got.shape == (len(pts),)
    bad = np.flatnonzero(got != want)
    assert bad.size == 0, f"{name}: {bad.size} disagreements, first at {pts[bad[0]]}"
    # Both verdicts occur, so the comparison says something.
    assert got.any() and not got.all(), name


@pytest.mark.parametrize("name", ["uav", "dubins", "acasx", "xofy", "transcendental"])
def test_scalar_and_batch_agree_in_every_thread_count(name):
    values = VALUES.get(name, {})
    f = corners.load(EXAMPLES / f"{name}.corners").region(**values)
    pts = random_points(f.window, 40_000, seed=7)
    x, y = pts[:, 0].copy(), pts[:, 1].copy()
    scalar = np.array([f.is_unsafe(float(a), float(b)) for a, b in pts[:2000]])
    for threads in (1, 2, 3):
        batch = f.is_unsafe(x, y, threads=threads)
        assert (batch[:2000] == scalar).all()
        assert (batch == f.is_unsafe(x, y)).all()


def test_symbolic_formula_takes_parameters_as_keywords():
    spec = corners.load(EXAMPLES / "uav_symbolic.corners")
    symbolic = spec.region()
    numeric = spec.region(R=10, theta="pi/3", r=2)
    pts = random_points(numeric.window, 5000, seed=3)
    x, y = pts[:, 0].copy(), pts[:, 1].copy()
    got = symbolic.is_unsafe(x, y, R=10.0, theta=np.pi / 3, r=2.0)
    want = numeric.is_unsafe(x, y)
    # Different formulas (symbolic, then evaluated) agree away from the boundary.
    assert (got != want).sum() <= 2
    assert got.any()
    assert symbolic.is_unsafe(0.0, 10.0, R=10.0, theta=np.pi / 3, r=2.0) is True
    with pytest.raises(ValueError, match="unset parameters: r"):
        symbolic.is_unsafe(x, y, R=10.0, theta=1.0)
    with pytest.raises(TypeError, match="unexpected keyword argument `q`"):
        symbolic.is_unsafe(x, y, R=10.0, theta=1.0, r=2.0, q=1.0)


def test_shapes_and_layouts():
    f = corners.load(EXAMPLES / "uav.corners").region()
    pts = random_points(f.window, 6000, seed=5)
    x, y = pts[:, 0].copy(), pts[:, 1].copy()
    flat = f.is_unsafe(x, y)
    grid = f.is_unsafe(x.reshape(60, 100), y.reshape(60, 100))
    assert grid.shape == (60, 100) and (grid.ravel() == flat).all()
    # Non-contiguous views (every other point, a transposed grid).
    assert (f.is_unsafe(x[::2], y[::2]) == flat[::2]).all()
    t = f.is_unsafe(x.reshape(60, 100).T, y.reshape(60, 100).T)
    assert t.shape == (100, 60) and (t == grid.T).all()
    empty = f.is_unsafe(np.empty(0), np.empty(0))
    assert empty.shape == (0,) and empty.dtype == np.bool_
    zero_d = f.is_unsafe(np.array(0.0), np.array(10.0))
    assert zero_d.shape == () and bool(zero_d) is True
    assert f.is_unsafe(0, 10) is True and f.is_unsafe(np.float64(100.0), 100.0) is False


def test_dtype_shape_and_value_errors_are_clear():
    f = corners.load(EXAMPLES / "uav.corners").region()
    x = np.zeros(10)
    with pytest.raises(TypeError, match=r"xo must be a NumPy array of float64, not of float32"):
        f.is_unsafe(x.astype(np.float32), x)
    with pytest.raises(TypeError, match=r"yo must be a NumPy array of float64, not of int64"):
        f.is_unsafe(x, np.zeros(10, dtype=np.int64))
    with pytest.raises(TypeError, match=r"yo must be a float or a NumPy array of float64, not list"):
        f.is_unsafe(x, [0.0] * 10)
    with pytest.raises(ValueError, match=r"same shape, got \[10\] and \[11\]"):
        f.is_unsafe(x, np.zeros(11))
    with pytest.raises(ValueError, match=r"point 3 is not finite"):
        y = np.zeros(10)
        y[3] = np.nan
        f.is_unsafe(x, y)
    with pytest.raises(ValueError, match=r"point \(1, 2\) is not finite"):
        y = np.zeros((2, 3))
        y[1, 2] = np.inf
        f.is_unsafe(np.zeros((2, 3)), y)
    with pytest.raises(ValueError, match="finite"):
        f.is_unsafe(float("nan"), 0.0)
    with pytest.raises(TypeError, match="xo must be a float"):
        f.is_unsafe("1", 0.0)



def test_conservative_is_never_safe_where_plain_is_unsafe_and_agrees_away_from_the_boundary():
    f = corners.load(EXAMPLES / "uav.corners").region()
    rng = np.random.default_rng(7)
    x, y = rng.uniform(-15, 15, 4000), rng.uniform(-5, 15, 4000)
    plain, cons = f.is_unsafe(x, y), f.is_unsafe(x, y, conservative=True)
    assert cons.shape == plain.shape and cons.dtype == np.bool_
    assert not np.any(plain & ~cons), "conservative said safe where plain says unsafe"
    assert 0 < plain.sum() < len(x) and np.mean(plain != cons) < 0.01
    assert f.is_unsafe(0.0, 10.0, conservative=True) is True
    assert f.is_unsafe(-15.0, -5.0, conservative=True) is False
    with pytest.raises(ValueError, match="finite"):
        f.is_unsafe(float("nan"), 0.0, conservative=True)


def test_undefined_points_raise_region_error_at_the_first(tmp_path, cli):
    # unsafe = piecewise((1, xo > 0)) <= yo: undefined (no branch) where xo <= 0.
    p = tmp_path / "partial.json"
    p.write_text(
        '{"params": [], "formula": {"rel": [{"piecewise": [[{"num": "1"}, '
        '{"rel": [{"sym": "xo"}, "gt", {"num": "0"}]}]]}, "le", {"sym": "yo"}]}}'
    )
    f = corners.load(p)
    assert f.is_unsafe(1.0, 2.0) is True and f.is_unsafe(1.0, 0.0) is False
    with pytest.raises(corners.RegionError, match="no branch of a piecewise expression applies"):
        f.is_unsafe(-1.0, 0.0)
    n = 300_000
    x, y = np.ones(n), np.zeros(n)
    x[[150_001, 299_999, 4 * 65_536 - 1]] = -1.0
    for threads in (1, 2, 4):
        with pytest.raises(corners.RegionError, match=r"^point 150001 \(xo, yo\) = \(-1, 0\): no branch"):
            f.is_unsafe(x, y, threads=threads)
    import subprocess
    r = subprocess.run([str(cli), "check", str(p)], input="1 0\n-1 0\n", capture_output=True, text=True)
    assert r.returncode == 1 and "no branch of a piecewise expression applies" in r.stderr
