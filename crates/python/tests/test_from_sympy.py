"""`corners.from_sympy` on the SymPy implementation's inputs for the papers' instances (UAV
turn, ACAS X climb, Dubins path; numeric and symbolic): its formulas agree with `corners
check` on the matching examples/*.corners at 10,000 random points each."""

import numpy as np
import pytest
from sympy import (Abs, Interval, Piecewise, Point, Polygon, RegularPolygon, Symbol, cos, oo,
                   pi, sin, sqrt, symbols, tan)

import corners
from conftest import EXAMPLES, VALUES, cli_check, random_points

x, y = symbols("x y")
N = 10_000


def _near_boundary(f, px, py, params, rel=1e-9):
    h = rel * max(1.0, abs(px), abs(py))
    v = f.is_unsafe(px, py, **params)
    return any(f.is_unsafe(px + dx, py + dy, **params) != v for dx in (-h, 0, h) for dy in (-h, 0, h))


def _agree(cli, tmp_path, spec, example, values=None, params=None):
    """`spec`'s region (parameters set by `values`, or left symbolic and evaluated at `params`)
    against `corners check examples/EXAMPLE.corners --set ...` at N random points."""
    values = values or {}
    params = params or {}
    f = spec.region(**values)
    ref = corners.load(EXAMPLES / f"{example}.corners").region(**VALUES.get(example, {}))
    pts = random_points(ref.window, N, seed=len(example) * 7919 + len(values))
    want = cli_check(cli, EXAMPLES / f"{example}.corners", pts, VALUES.get(example, {}), tmp_path)
    got = f.is_unsafe(pts[:, 0].copy(), pts[:, 1].copy(), **params)
    bad = [i for i in np.flatnonzero(got != want) if not _near_boundary(f, *pts[i], params)]
    assert not bad, f"{example}: {len(bad)} disagreements, e.g. {[tuple(pts[i]) for i in bad[:3]]}\n{spec.source}"
    assert (got != want).sum() <= N // 1000
    assert want.sum() > N // 100 and (~want).sum() > N // 100
    return f


# --- UAV turn (Sec. VI-B): an arc of radius R from (R, 0) through theta, then its tangent.


def test_uav_numeric(cli, tmp_path):
    traj = Piecewise((sqrt(100 - x**2), x > 5), (-sqrt(3) * (x - 5) / 3 + 5 * sqrt(3), True))
    hexagon = RegularPolygon(Point(0, 0), 2, 6)
    spec = corners.from_sympy(traj, hexagon, domain=Interval(-oo, 10))
    assert "vehicle regular(6, 2)" in spec.source
    _agree(cli, tmp_path, spec, "uav")


def _uav_symbolic():
    R = Symbol("R", real=True, positive=True)
    theta = Symbol("theta", real=True, positive=True)
    r = Symbol("r", real=True, positive=True)
    bound = R / sqrt(tan(theta) ** 2 + 1)
    traj = Piecewise(
        (sqrt(R**2 - x**2), (x > bound) & (x <= R)),
        (-1 / tan(theta) * (x - R * cos(theta)) + R * sin(theta), x <= bound),
    )
    return corners.from_sympy(
        traj, RegularPolygon(Point(0, 0), r, 6), assumptions=[theta < pi / 2], params=[R, theta, r]
    )


def test_uav_symbolic(cli, tmp_path):
    spec = _uav_symbolic()
    assert spec.params == ["R", "theta", "r"]
    assert "param theta > 0, theta < pi/2" in spec.source
    f = _agree(cli, tmp_path, spec, "uav_symbolic", params={"R": 10.0, "theta": np.pi / 3, "r": 2.0})
    assert f.stats["cases"] >= 1 and f.params == ["R", "theta", "r"]


def test_uav_symbolic_instantiated(cli, tmp_path):
    _agree(cli, tmp_path, _uav_symbolic(), "uav_symbolic", values={"R": 10, "theta": "pi/3", "r": 2})


# --- ACAS X climb (Sec. VI-A): a parabola to x = b, then its tangent; a rectangle.


def _rectangle(w, h):
    return Polygon(Point(w, -h), Point(w, h), Point(-w, h), Point(-w, -h))


def test_acasx_numeric(cli, tmp_path):
    traj = Piecewise((0.25 * x**2, x < 2), (1 + (x - 2), True))
    spec = corners.from_sympy(traj, _rectangle(2, 1), domain=Interval(0, oo))
    assert "vehicle rectangle(4, 2)" in spec.source and "0.25" in spec.source
    _agree(cli, tmp_path, spec, "acasx")


def test_acasx_symbolic(cli, tmp_path):
    c, b, w, h = symbols("c b w h", real=True, positive=True)
    traj = Piecewise((c * x**2, x < b), (b**2 * c + 2 * b * c * (x - b), x >= b))
    spec = corners.from_sympy(traj, _rectangle(w, h), domain=Interval(0, oo), params=[c, b, w, h])
    _agree(cli, tmp_path, spec, "acasx_symbolic", params={"c": 0.25, "b": 2.0, "w": 2.0, "h": 1.0})
    _agree(cli, tmp_path, spec, "acasx_symbolic", values={"c": "1/4", "b": 2, "w": 2, "h": 1})


# --- Dubins path (Sec. VI-C): arc, tangent line, second arc, last piece (Eq. 16).


def test_dubins_numeric(cli, tmp_path):
    s3, s11 = sqrt(3), sqrt(11)
    traj = Piecewise(
        (sqrt(100 - x**2), x > 5),
        (5 * s3 - (x - 5) / s3, x > 3),
        (20 / s3 + 2 * s3 - sqrt(36 - (x - 6) ** 2), x > 1),
        (20 / s3 + 2 * s3 + (x - 1) * (x - 6) / s11 - s11, True),
    )
    spec = corners.from_sympy(traj, _rectangle(0.5, 0.25), domain=Interval(-oo, 10))
    assert "vehicle rectangle(1, 1/2)" in spec.source
    _agree(cli, tmp_path, spec, "dubins")


def test_dubins_symbolic(cli, tmp_path):
    # The SymPy implementation's own Dubins input (symbols, Piecewise, per-piece intervals).
    R = Symbol("R", real=True, positive=True, nonzero=True)
    theta = Symbol("theta", real=True, positive=True, nonzero=True)
    p = Symbol("p", real=True)
    b = Symbol("b", real=True)
    w = Symbol("w", real=True, positive=True, nonzero=True)
    h = Symbol("h", real=True, positive=True, nonzero=True)
    bound = R / sqrt(tan(theta) ** 2 + 1)
    traj = Piecewise(
        (sqrt(R**2 - x**2), x > bound),
        (-1 / tan(theta) * (x - R * cos(theta)) + R * sin(theta), x > p),
        (-sqrt(Abs(p / cos(theta)) ** 2 - (x - 2 * p) ** 2) + R / sin(theta) - p / tan(theta)
         + Abs(p * tan(theta)), x > b),
        (((-2 * p + x) * Abs(cos(theta)) / sqrt(p**2 - (b - 2 * p) ** 2 * cos(theta) ** 2)) * (x - b)
         + R / sin(theta) - p / tan(theta)
         - sqrt(-(b**2) * cos(theta) ** 2 + 4 * b * p * cos(theta) ** 2 - 4 * p**2 * cos(theta) ** 2 + p**2)
         / Abs(cos(theta)) + Abs(p * tan(theta)), x <= b),
    )
    intervals = [Interval(bound, R), Interval(p, bound), Interval(b, p), Interval(-oo, b)]
    spec = corners.from_sympy(
        traj, _rectangle(w / 2, h / 2), domain=intervals,
        assumptions=[theta < pi / 2, p > 0, p < R * cos(theta), b > 0, b < p],
        params=[R, theta, p, b, w, h],
    )
    assert spec.params == ["R", "theta", "p", "b", "w", "h"]
    vals = {"R": 10.0, "theta": np.pi / 3, "p": 3.0, "b": 1.0, "w": 1.0, "h": 0.5}
    _agree(cli, tmp_path, spec, "dubins_symbolic", params=vals)
    _agree(cli, tmp_path, spec, "dubins_symbolic", values=VALUES["dubins_symbolic"])


# --- What from_sympy reads and refuses.


def test_x_of_y_pieces_and_obstacles(cli, tmp_path):
    spec = corners.from_sympy(2 + (y - 2) ** 2 / 4, _rectangle(0.5, 0.5), domain=Interval.Lopen(2, 6))
    assert [l for l in spec.source.splitlines() if l.startswith("    ")][0].lstrip().startswith("x = ")
    assert spec.source.rstrip().endswith("for 2 < y <= 6")
    f = spec.region()
    hand = corners.parse("vehicle rectangle(1, 1)\ntrajectory\n    x = 2 + (y - 2)^2/4 for 2 < y <= 6\n").region()
    pts = random_points(hand.window, 5000, seed=1)
    got = f.is_unsafe(pts[:, 0].copy(), pts[:, 1].copy())
    assert (got == hand.is_unsafe(pts[:, 0].copy(), pts[:, 1].copy())).all() and got.any()
    wo, ho = symbols("wo ho", positive=True)
    g = corners.from_sympy(x**2, _rectangle(1, 1), Interval(0, 1), obstacle=_rectangle(wo, ho))
    assert "obstacle rectangle(2*wo, 2*ho)" in g.source
    assert g.region().params == ["ho", "wo"]


def test_first_match_domains():
    spec = corners.from_sympy(Piecewise((x, x > 2), (2 * x - 2, x > 0), (0, True)), _rectangle(1, 1))
    lines = [l.strip() for l in spec.source.splitlines() if l.startswith("    ")]
    assert lines[0].endswith("for 2 < x")
    assert lines[1].endswith("for 0 < x <= 2")
    assert lines[2].endswith("for x <= 0")


def test_refusals_are_value_errors():
    with pytest.raises(ValueError, match="both x and y"):
        corners.from_sympy(x + y, _rectangle(1, 1))
    with pytest.raises(ValueError, match="cannot read the piece condition"):
        corners.from_sympy(Piecewise((x, x**2 > 1), (0, True)), _rectangle(1, 1))
    with pytest.raises(ValueError, match="cannot say"):
        from sympy import sinh
        corners.from_sympy(sinh(x), _rectangle(1, 1))
    with pytest.raises(ValueError, match="sympy.Polygon"):
        corners.from_sympy(x, 3)
    a = Symbol("a")
    with pytest.raises(ValueError, match="alone on one side"):
        corners.from_sympy(a * x, _rectangle(1, 1), assumptions=[a + 1 > 0])
    with pytest.raises(corners.SpecError):
        corners.from_sympy(x, Polygon(Point(0, 0), Point(1, 0), Point(1, 1), Point(0.5, 0.2)))


def test_spec_text():
    assert corners.spec_text(sqrt(3) * x / 2 - 1) == "x*sqrt(3)/2 - 1"
    assert corners.spec_text(0.1) == "0.1"
    assert corners.spec_text(x ** Symbol("k")) == "x^k"
    assert corners.spec_text(1 / (x + 1)) == "1/(x + 1)"
    assert corners.parse(f"vehicle rectangle(1, 1)\ntrajectory\n    y = {corners.spec_text(-x**3 / 7 + cos(x)**2)} for 0 <= x <= 1\n")
