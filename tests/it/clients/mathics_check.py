"""Reads [{"module", "points", "batch"}] as JSON on stdin, where each point is the argument list
of unsafe[...] (parameters, xo, yo) as Wolfram machine reals. For each case, in a fresh Mathics3
session (kept for the next case if it has the same module): evaluates the module's definitions,
checks that its last line (the RegionPlot call) parses, and evaluates unsafe at every point in
one batch (or, with "batch": false, one evaluation per point). Prints, per case, 1/0 per point
(-1 where the result is neither True nor False) as JSON, or {"error": ...}."""
import json
import sys
import time

from mathics.core.load_builtin import import_and_load_builtins

import_and_load_builtins()
from mathics.session import MathicsSession  # noqa: E402

session = MathicsSession()


def verdict(r):
    s = str(r)
    return 1 if s == "System`True" else 0 if s == "System`False" else -1


def one_by_one(pts):
    vs = []
    for p in pts:
        try:
            vs.append(verdict(session.evaluate("unsafe[" + ", ".join(p) + "]")))
        except Exception:  # noqa: BLE001
            vs.append(-1)
    return vs


out = []
loaded = None
for case in json.load(sys.stdin):
    t0 = time.time()
    try:
        # Consecutive cases of one module (a symbolic region at several parameter points) share
        # one reading of it.
        if case["module"] != loaded:
            loaded = None
            session.reset()
            lines = [l for l in case["module"].splitlines() if l.strip() and not l.startswith("(*")]
            defs, plot = lines[:-1], lines[-1]
            for d in defs:
                session.evaluate(d)
            held = str(session.evaluate("Hold[" + plot + "]"))
            if "RegionPlot" not in held or "Failed" in held:
                raise ValueError(f"the plot line does not parse: {held[:200]}")
            loaded = case["module"]
        pts = case["points"]
        if not case.get("batch", True):
            out.append({"verdicts": one_by_one(pts), "seconds": time.time() - t0})
            continue
        batch = "{" + ", ".join("{" + ", ".join(p) + "}" for p in pts) + "}"
        expr = ("Map[Function[p, With[{r = unsafe @@ p}, Which[r === True, 1, r === False, 0, True, -1]]], "
                + batch + "]")
        try:
            res = session.evaluate(expr)
            vs = [int(str(v)) for v in res.elements]
        except Exception:  # noqa: BLE001 - Mathics raises on some undefined comparisons
            vs = one_by_one(pts)
        out.append({"verdicts": vs, "seconds": time.time() - t0})
    except Exception as e:  # noqa: BLE001
        out.append({"error": f"{type(e).__name__}: {e}"})
json.dump(out, sys.stdout)
