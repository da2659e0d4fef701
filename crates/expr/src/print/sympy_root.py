# corners_root(k, c0, c1, ..., cn): corners' root_k (Expr::Root), the k-th smallest real root of
# odd multiplicity (a sign change) of c0 + c1 t + ... + cn t^n as evaluated; -inf when there are
# fewer; nan when a coefficient is not finite. The algorithm of corners-detect's roots.rs:
# recursive isolation on the monotone pieces between the sign changes of p', bisection to
# adjacent floats. Vectorised over NumPy arrays; lambdify(..., modules=[{"corners_root":
# corners_root}, "numpy"]) evaluates SymPy exports that hold roots.
import functools as _functools
import math as _math
import numpy as _np


def _corners_horner(c, x):
    acc = 0.0
    for k in reversed(c):
        acc = acc * x + k
    return acc


def _corners_bisect(c, a, b, sa):
    for _ in range(2200):
        m = 0.5 * (a + b)
        if not (a < m < b):
            break
        v = _corners_horner(c, m)
        if v == 0.0:
            return m
        if (v > 0.0) == (sa > 0.0):
            a = m
        else:
            b = m
    return b if abs(_corners_horner(c, b)) < abs(_corners_horner(c, a)) else a


def _corners_roots(c):
    c = list(c)
    while c and c[-1] == 0.0:
        c.pop()
    n = len(c) - 1
    if n < 1:
        return []
    lead = c[-1]
    if n == 1:
        return [-c[0] / lead]
    bound = 2.0 * (1.0 + max(abs(k / lead) for k in c[:-1]))
    crit = [x for x in _corners_roots([(i + 1) * c[i + 1] for i in range(n)]) if -bound < x < bound]
    hi = 1.0 if lead > 0.0 else -1.0
    last = hi if n % 2 == 0 else -hi
    last_x, zero, out = -bound, None, []
    for x, v in [(x, _corners_horner(c, x)) for x in crit] + [(bound, hi)]:
        if v == 0.0:
            if zero is None:
                zero = x
            continue
        s = 1.0 if v > 0.0 else -1.0
        if s != last:
            out.append(zero if zero is not None else _corners_bisect(c, last_x, x, last))
        zero, last, last_x = None, s, x
    return out


@_functools.lru_cache(maxsize=4096)
def _corners_root1(k, *c):
    c = [float(x) for x in c]
    if not all(_math.isfinite(x) for x in c):
        return _math.nan
    r = _corners_roots(c)
    k = int(k)
    return r[k - 1] if 1 <= k <= len(r) else -_math.inf


def corners_root(k, *c):
    """corners' root_k(c0 + c1 t + ...): see the comment above."""
    return _np.vectorize(_corners_root1, otypes=[float])(k, *c)
