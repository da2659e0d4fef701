#!/usr/bin/env bash
# The Python package: installs crates/python (maturin, abi3) and its test dependencies into a
# virtualenv under target/ (never the user's Python), builds the `corners` CLI the tests compare
# with, and runs pytest on crates/python/tests. Exit status: pytest's, except that "no tests
# collected" (5) is a failure too.
#   PYTHON=python3.11 bash .ci/python.sh        # another interpreter (3.9+)
#   bash .ci/python.sh -k detect                # extra arguments go to pytest
set -euo pipefail
cd "$(dirname "$0")/.."
py="${PYTHON:-python3}"
venv="${CORNERS_VENV:-target/python-venv}"

if [ ! -x "$venv/bin/python" ]; then
    echo "python.sh: creating $venv" >&2
    "$py" -m venv "$venv"
fi
pip=("$venv/bin/python" -m pip --disable-pip-version-check --quiet)
"${pip[@]}" install --upgrade pip >/dev/null
"${pip[@]}" install "maturin>=1.9.4,<2" pytest sympy numpy matplotlib pandas pyarrow "dask[dataframe,distributed]"

# The extension in the dev profile (MATURIN_PEP517_ARGS: maturin's arguments under pip), not
# pip's default release build: the release build compiled the whole dependency tree a second
# time with full optimisation (minutes on CI's 2 cores); the dev profile reuses the registry
# crates `cargo test` built and recompiles only ours and pyo3/numpy. Same semantics (no
# fast-math in Rust), with debug assertions and overflow checks on: the tests see at least as
# much. Users' `pip install` (no MATURIN_PEP517_ARGS) stays release.
start=$(date +%s)
MATURIN_PEP517_ARGS="${MATURIN_PEP517_ARGS:---profile dev}" \
    "${pip[@]}" install --force-reinstall --no-deps ./crates/python
echo "python.sh: pip install ./crates/python took $(( $(date +%s) - start )) s" >&2

# The reference the tests compare with, bit for bit: the CLI in the test profile, which
# `cargo test` has already built in CI (same semantics as release, no second build).
cargo build --bin corners
export CORNERS_BIN="$PWD/target/debug/corners"
export MPLBACKEND=Agg

status=0
"$venv/bin/python" -m pytest crates/python/tests -q -p no:cacheprovider "$@" || status=$?
if [ "$status" -eq 5 ]; then
    echo "python.sh: pytest collected no tests" >&2
    exit 1
fi
exit "$status"
