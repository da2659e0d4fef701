"""Shared fixtures: the repository root, the real `corners` CLI (the reference every test
compares with), and the parameter values the symbolic examples are checked at."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = ROOT / "examples"

# Values for the symbolic examples (within their declared assumptions), as --set NAME=VALUE.
VALUES = {
    "acasx_symbolic": {"c": "1/4", "b": "2", "w": "2", "h": "1"},
    "dubins_symbolic": {"R": "10", "theta": "pi/3", "p": "3", "b": "1", "w": "1", "h": "1/2"},
    "dubins_symbolic_hexagon": {"R": "10", "theta": "pi/3", "p": "3", "b": "1", "r": "1/2"},
    "exp_symbolic": {"k": "1", "c": "1"},
    "obstacle_area": {"w": "1", "h": "1/2", "wo": "1/2", "ho": "1/4"},
    "quartic_symbolic": {"a": "1", "b": "1/2"},
    "sine_squared": {"a": "1"},
    "transcendental": {"a": "1"},
    "trig_symbolic": {"a": "1", "c": "1/2"},
    "uav_symbolic": {"R": "10", "theta": "pi/3", "r": "2"},
}

ALL_EXAMPLES = sorted(p.stem for p in EXAMPLES.glob("*.corners"))


def _find_cli() -> Path:
    env = os.environ.get("CORNERS_BIN")
    if env:
        return Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "corners"
        if p.exists():
            return p
    subprocess.run(["cargo", "build", "--bin", "corners"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "corners"


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `corners` binary (CORNERS_BIN, else target/release, else target/debug, built if absent)."""
    return _find_cli()


def sets_args(values: dict) -> list:
    out = []
    for k, v in values.items():
        out += ["--set", f"{k}={v}"]
    return out


def cli_check(cli: Path, spec: Path, points: np.ndarray, values: dict, tmp_path: Path) -> np.ndarray:
    """`corners check SPEC --set ... --points FILE` as a bool array."""
    f = tmp_path / f"points-{spec.stem}.txt"
    f.write_text("".join(f"{float(x)!r} {float(y)!r}\n" for x, y in points))
    out = subprocess.run(
        [str(cli), "check", str(spec), *sets_args(values), "--points", str(f)],
        capture_output=True, text=True, check=True,
    ).stdout.split()
    assert len(out) == len(points)
    assert set(out) <= {"safe", "unsafe"}
    return np.array([w == "unsafe" for w in out])


def cli_call(cli: Path, calls: list) -> list:
    """Answers of `corners call` to `calls` (dicts), one per call."""
    text = "".join(json.dumps(c) + "\n" for c in calls)
    out = subprocess.run([str(cli), "call"], input=text, capture_output=True, text=True, check=True)
    answers = [json.loads(line) for line in out.stdout.splitlines()]
    assert len(answers) == len(calls)
    return answers


def random_points(window, n: int, seed: int) -> np.ndarray:
    """`n` points uniform in `window` widened by a quarter on each side."""
    x0, x1, y0, y1 = window
    dx, dy = (x1 - x0) / 4, (y1 - y0) / 4
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [rng.uniform(x0 - dx, x1 + dx, n), rng.uniform(y0 - dy, y1 + dy, n)]
    )
