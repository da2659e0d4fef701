#!/usr/bin/env bash
# Installs the real clients that tests/clients.rs feeds our exports to:
#   SymPy + NumPy (parse_expr, lambdify), Mathics3 (the Wolfram Language), and KaTeX
#   (project-local, pinned, in .ci/node/node_modules; .ci/node/ is git-ignored).
# Idempotent: a client already present is not reinstalled. Python is $PYTHON or python3.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
py="${PYTHON:-python3}"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "clients.sh: installing nodejs and npm from Debian" >&2
    apt-get update -qq && apt-get install -y -qq nodejs npm >/dev/null
fi

if ! "$py" -c 'import sympy, numpy, packaging, mathics.session' >/dev/null 2>&1; then
    echo "clients.sh: installing sympy, numpy, Mathics3 with pip" >&2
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
