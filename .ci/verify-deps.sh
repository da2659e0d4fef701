#!/usr/bin/env bash
# Installs the SMT solver that tests/verify.rs and `corners verify --solver z3` run:
# z3 from PyPI (`z3-solver` ships the `z3` executable next to python3, and the `z3` module
# that corners falls back to when no executable is on PATH). Idempotent. Python is $PYTHON or python3.
set -euo pipefail
py="${PYTHON:-python3}"
if ! "$py" -c 'import z3' >/dev/null 2>&1; then
    echo "verify-deps.sh: installing z3-solver with pip" >&2
    "$py" -m pip install --quiet --disable-pip-version-check --root-user-action=ignore z3-solver
fi
command -v pyenv >/dev/null 2>&1 && pyenv rehash || true
"$py" -c 'import z3; print("z3", z3.get_version_string())'
command -v z3 >/dev/null 2>&1 && z3 -version || echo "verify-deps.sh: no z3 on PATH; corners drives the python module" >&2
