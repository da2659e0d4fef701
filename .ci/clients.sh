#!/usr/bin/env bash
# Installs the real clients that tests/clients.rs feeds our exports to:
#   SymPy + NumPy (parse_expr, lambdify), Mathics3 (the Wolfram Language), and KaTeX
#   (project-local, pinned, in .ci/node/node_modules; .ci/node/ is git-ignored).
# Idempotent: a client already present is not reinstalled. Python is $PYTHON or python3 (the
# pip packages go into that Python, which it says; point PYTHON at a virtualenv to keep them
# there). node/npm are apt-installed only in CI or with CORNERS_ALLOW_APT=1.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
py="${PYTHON:-python3}"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    # Only CI (or a user who asks for it) installs system packages; anyone else is told.
    if [ "${CI:-}" = "true" ] || [ "${CORNERS_ALLOW_APT:-}" = "1" ]; then
        echo "clients.sh: node/npm missing: installing Debian's nodejs and npm with apt-get" >&2
        apt-get update -qq && apt-get install -y -qq nodejs npm >/dev/null
    else
        echo "clients.sh: node and npm are needed for KaTeX: install them (or rerun with CORNERS_ALLOW_APT=1 to let this script apt-get them)" >&2
        exit 1
    fi
fi

if ! "$py" -c 'import sympy, numpy, packaging, mathics.session' >/dev/null 2>&1; then
    echo "clients.sh: installing sympy, numpy, packaging, Mathics3 with pip into $("$py" -c 'import sys; print(sys.prefix)') (set PYTHON to a virtualenv's python to keep them there)" >&2
    "$py" -m pip install --quiet --disable-pip-version-check --root-user-action=ignore \
        sympy numpy packaging Mathics3
fi

if [ ! -f "$here/node/node_modules/katex/package.json" ]; then
    echo "clients.sh: installing katex into .ci/node" >&2
    mkdir -p "$here/node"
    npm install --silent --no-audit --no-fund --no-save --prefix "$here/node" katex@0.16.22
fi

"$py" -c 'import sympy, numpy, mathics; print("sympy", sympy.__version__, "numpy", numpy.__version__, "mathics", mathics.__version__)'
node -e 'console.log("katex", require(process.argv[1] + "/node/node_modules/katex/package.json").version)' "$here"
