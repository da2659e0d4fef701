"""Reads [{"expr", "names", "values", "points"}] as JSON on stdin: parses each SymPy export with
parse_expr, lambdifies it over (names..., xo, yo) with NumPy (and "helper", Python source
defining corners_root, when given), once per distinct expression, and prints, per case, the
verdict (1/0) at every point, as JSON. A parse failure is reported as {"error": ...} for that
case."""
import json
import sys

import numpy as np
from sympy import Symbol, lambdify
from sympy.parsing.sympy_parser import parse_expr

out = []
cache = {}  # (expr, names) -> function: a symbolic region at several parameter points
for case in json.load(sys.stdin):
    try:
        key = (case["expr"], tuple(case["names"]), case.get("helper", ""))
        if key not in cache:
            f = parse_expr(case["expr"])
            extra = {str(s) for s in f.free_symbols} - set(case["names"])
            if extra:
                raise ValueError(f"unexpected free symbols {sorted(extra)}")
            # Exports holding roots call corners_root (print::sympy::ROOT_HELPER defines it).
            ns = {}
            exec(case.get("helper", ""), ns)
            modules = [{"corners_root": ns["corners_root"]}, "numpy"] if "corners_root" in ns else "numpy"
            cache[key] = lambdify([Symbol(n) for n in case["names"]], f, modules=modules)
        fn = cache[key]
        pts = np.array(case["points"], dtype=float).reshape(-1, 2)
        args = [np.full(len(pts), v) for v in case["values"]] + [pts[:, 0], pts[:, 1]]
        with np.errstate(all="ignore"):
            r = np.broadcast_to(np.asarray(fn(*args), dtype=bool), (len(pts),))
        out.append({"verdicts": [int(v) for v in r]})
    except Exception as e:  # noqa: BLE001 - report every failure to the Rust side
        out.append({"error": f"{type(e).__name__}: {e}"})
json.dump(out, sys.stdout)
