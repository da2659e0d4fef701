"""The core API: load/parse, Spec.region with numbers and expression strings, the exports
(identical to `corners region --format ...`), stats, errors, pickling."""

import pickle
import subprocess

import pytest
import sympy

import corners
from conftest import ALL_EXAMPLES, EXAMPLES, VALUES, sets_args

FORMATS = ["text", "latex", "mathematica", "rust", "sympy", "json", "program"]


def _cli(cli, *args):
    return subprocess.run([str(cli), *args], capture_output=True, text=True)


def _export(f, fmt):
    return {
        "text": lambda: f.text() + "\n",
        "latex": lambda: f.latex() + "\n",
        "mathematica": f.mathematica,
        "rust": f.rust,
        "sympy": lambda: f.sympy() + "\n",
        "json": f.json,
        "program": f.program,
    }[fmt]()


@pytest.mark.parametrize("name", ALL_EXAMPLES)
def test_exports_are_the_cli_s(cli, name):
    values = VALUES.get(name, {})
    f = corners.load(EXAMPLES / f"{name}.corners").region(**values)
    for fmt in FORMATS:
        r = _cli(cli, "region", str(EXAMPLES / f"{name}.corners"), *sets_args(values), "--format", fmt)
        assert r.returncode == 0, r.stderr
        assert _export(f, fmt) == r.stdout, (name, fmt)


@pytest.mark.parametrize("name", ["uav", "uav_symbolic", "acasx_symbolic"])
def test_stats_are_the_cli_s(cli, name):
    f = corners.load(EXAMPLES / f"{name}.corners").region()
    r = _cli(cli, "region", str(EXAMPLES / f"{name}.corners"), "--stats")
    want = {}
    for line in r.stderr.splitlines():
        k, v = line.split(":")
        want[k.strip().replace(" ", "_")] = int(v)
    assert f.stats == want
    assert f.params == corners.load(EXAMPLES / f"{name}.corners").params


def test_values_as_numbers_strings_and_sympy_give_one_formula():
    spec = corners.load(EXAMPLES / "uav_symbolic.corners")
    a = spec.region(R=10, theta="pi/3", r=2)
    b = spec.region(R="10", theta=sympy.pi / 3, r=2.0)
    c = spec.region(R=sympy.Integer(10), theta="pi/3", r="2")
    assert a.json() == b.json() == c.json()
    assert a.params == []
    partial = spec.region(r=0.5)
    assert partial.params == ["R", "theta"]


def test_float_values_read_as_typed():
    spec = corners.load(EXAMPLES / "acasx_symbolic.corners")
    assert spec.region(c=0.25, b=2, w=2, h=1).json() == spec.region(c="1/4", b=2, w=2, h=1).json()


def test_json_round_trip(tmp_path):
    f = corners.load(EXAMPLES / "dubins.corners").region()
    p = tmp_path / "dubins.json"
    p.write_text(f.json())
    g = corners.load(p)
    assert isinstance(g, corners.Formula)
    assert g.json() == f.json() and g.text() == f.text()
    assert g.stats == {"atoms": f.stats["atoms"]}
    assert g.is_unsafe(5.0, 8.66) == f.is_unsafe(5.0, 8.66)


def test_pickle_keeps_everything():
    f = corners.load(EXAMPLES / "uav_symbolic.corners").region(r=2)
    g = pickle.loads(pickle.dumps(f))
    assert g.json() == f.json() and g.stats == f.stats and g.params == f.params
    assert g.window == f.window and g.mathematica() == f.mathematica()
    assert g.is_unsafe(0.0, 10.0, R=10.0, theta=1.0) == f.is_unsafe(0.0, 10.0, R=10.0, theta=1.0)


def test_spec_error_carries_the_cli_message_and_location(cli, tmp_path):
    bad = "vehicle rectangle(2, 2)\ntrajectory\n    y = x^2 + * 3 for 0 <= x <= 1\n"
    p = tmp_path / "bad.corners"
    p.write_text(bad)
    with pytest.raises(corners.SpecError) as e:
        corners.load(p)
    r = _cli(cli, "region", str(p))
    assert r.returncode == 1
    assert str(e.value) == r.stderr.strip()
    assert (e.value.line, e.value.column) == (3, 15)
    assert e.value.source_line == "    y = x^2 + * 3 for 0 <= x <= 1"
    assert e.value.caret.strip().startswith("^") and e.value.caret.index("^") == 14
    assert e.value.file == str(p)
    with pytest.raises(corners.SpecError) as e2:
        corners.parse(bad, "bad.corners")
    assert e2.value.line == 3 and "bad.corners:3:15" in str(e2.value)


def test_bad_values_are_spec_errors(cli):
    spec = corners.load(EXAMPLES / "uav_symbolic.corners")
    with pytest.raises(corners.SpecError) as e:
        spec.region(r=-1)
    r = _cli(cli, "region", str(EXAMPLES / "uav_symbolic.corners"), "--set", "r=-1")
    assert str(e.value) == r.stderr.strip()
    assert e.value.line is not None
    with pytest.raises(corners.SpecError, match="no parameter `q`"):
        spec.region(q=1)
    with pytest.raises(corners.SpecError, match="--set R"):
        spec.region(R="1 +")
    with pytest.raises(TypeError, match="not a bool"):
        spec.region(R=True)
    with pytest.raises(TypeError, match="not list"):
        spec.region(R=[1])


def test_region_error_is_the_cli_s(cli, tmp_path):
    # The piece is undefined on part of its domain: generation fails at that piece.
    text = "vehicle rectangle(1, 1)\ntrajectory\n    y = sqrt(x) for -1 <= x <= 1\n"
    p = tmp_path / "undefined.corners"
    p.write_text(text)
    r = _cli(cli, "region", str(p))
    spec = corners.load(p)
    assert r.returncode == 1, r.stdout
    with pytest.raises(corners.RegionError) as e:
        spec.region()
    assert str(e.value) == r.stderr.strip()


def test_missing_file_and_bad_json(tmp_path):
    with pytest.raises(FileNotFoundError, match="cannot read"):
        corners.load(tmp_path / "nope.corners")
    p = tmp_path / "x.json"
    p.write_text("{}")
    with pytest.raises(corners.SpecError, match="not a corners formula"):
        corners.load(p)


def test_help_and_docstrings():
    import corners.detect

    for obj in [corners, corners.load, corners.parse, corners.from_sympy, corners.Spec,
                corners.Formula, corners.Formula.is_unsafe, corners.Spec.region,
                corners.SpecError, corners.RegionError, corners.detect,
                corners.lambdify_modules, corners.spec_text]:
        assert obj.__doc__ and len(obj.__doc__) > 20, obj
    for name in corners.detect.__all__:
        assert getattr(corners.detect, name).__doc__, name
    for name in ["is_unsafe", "to_sympy", "latex", "mathematica", "rust", "json", "sympy",
                 "text", "program", "plot", "stats", "params", "window", "figure_data"]:
        assert getattr(corners.Formula, name).__doc__, name
