"""SymPy in and out: ``from_sympy`` writes a spec from SymPy objects, ``to_sympy`` reads the
SymPy export back, ``spec_text`` prints a SymPy expression in the spec language."""

from __future__ import annotations

import decimal
from typing import Any, Iterable, List, Mapping, Optional, Sequence, Tuple

import sympy
from sympy.parsing.sympy_parser import parse_expr

from . import _corners

__all__ = ["from_sympy", "lambdify_modules", "spec_text", "to_sympy"]

# The spec language's functions (grammars/corners.ebnf), by SymPy class.
_FUNCTIONS = {
    sympy.Abs: "abs",
    sympy.sin: "sin",
    sympy.cos: "cos",
    sympy.tan: "tan",
    sympy.asin: "asin",
    sympy.acos: "acos",
    sympy.atan: "atan",
    sympy.exp: "exp",
    sympy.log: "log",
}
# Functions the language lacks, rewritten in the ones it has.
_REWRITES = {
    sympy.sec: lambda a: 1 / sympy.cos(a, evaluate=False),
    sympy.csc: lambda a: 1 / sympy.sin(a, evaluate=False),
    sympy.cot: lambda a: 1 / sympy.tan(a, evaluate=False),
}
_RELATIONS = {
    sympy.StrictLessThan: "<",
    sympy.LessThan: "<=",
    sympy.StrictGreaterThan: ">",
    sympy.GreaterThan: ">=",
    sympy.Equality: "=",
    sympy.Unequality: "!=",
}
_FUNCTION_LIST = "sqrt abs sin cos tan asin acos atan exp log"

# Precedences of the spec language's expressions, loosest first.
_ADD, _MUL, _UNARY, _POW, _ATOM = 1, 2, 3, 4, 5


def spec_text(expr: Any) -> str:
    """A SymPy expression (or a Python number) in the spec language's syntax, exactly:
    rationals stay rationals, floats are written as their shortest decimal, ``E`` is
    ``exp(1)``. Raises ``ValueError`` for what the language cannot say (an unknown function,
    a complex number, infinity)."""
    return _expr(sympy.sympify(expr), _ADD)


def _wrap(text: str, prec: int, need: int) -> str:
    return f"({text})" if prec < need else text


def _expr(e: sympy.Basic, need: int) -> str:
    text, prec = _print(e)
    return _wrap(text, prec, need)


def _number(e: sympy.Basic) -> Tuple[str, int]:
    if e.is_Integer:
        return (str(e), _UNARY if e < 0 else _ATOM)
    if e.is_Rational:
        p, q = int(e.p), int(e.q)
        return (f"{p}/{q}", _MUL)
    if e.is_Float:
        x = float(e)
        if x != x or x in (float("inf"), float("-inf")):
            raise ValueError(f"the spec language has no number {e}")
        text = repr(x)
        return (text, _UNARY if x < 0 else _ATOM)
    raise ValueError(f"the spec language has no number {e} (only real numbers)")


def _print(e: sympy.Basic) -> Tuple[str, int]:
    if e.is_Number:
        return _number(e)
    if e is sympy.pi:
        return ("pi", _ATOM)
    if e is sympy.E:
        return ("exp(1)", _ATOM)
    if e.is_Symbol:
        return (e.name, _ATOM)
    if e in (sympy.oo, -sympy.oo, sympy.zoo, sympy.nan) or e is sympy.I:
        raise ValueError(f"the spec language has no value {e}")
    if e.is_Add:
        terms = e.as_ordered_terms()
        text = _expr(terms[0], _MUL) if not terms[0].could_extract_minus_sign() else _print(terms[0])[0]
        for t in terms[1:]:
            if t.could_extract_minus_sign():
                text += " - " + _expr(-t, _MUL + 1) if (-t).is_Add else " - " + _expr(-t, _MUL)
            else:
                text += " + " + _expr(t, _MUL)
        return (text, _ADD)
    if e.is_Mul:
        return _mul(e)
    if e.is_Pow:
        return _pow(e)
    if isinstance(e, sympy.Piecewise):
        branches = ", ".join(f"({_expr(v, _ADD)}, {_formula(c)})" for v, c in e.args)
        return (f"piecewise({branches})", _ATOM)
    if isinstance(e, sympy.log) and len(e.args) == 2:
        return _print(sympy.log(e.args[0]) / sympy.log(e.args[1]))
    for cls, rewrite in _REWRITES.items():
        if isinstance(e, cls):
            return _print(rewrite(e.args[0]))
    for cls, name in _FUNCTIONS.items():
        if isinstance(e, cls):
            if len(e.args) != 1:
                raise ValueError(f"{name} takes one argument here, got {e}")
            return (f"{name}({_expr(e.args[0], _ADD)})", _ATOM)
    raise ValueError(
        f"the spec language cannot say {e} ({type(e).__name__}); it has + - * / ^, "
        f"pi, piecewise and the functions {_FUNCTION_LIST}"
    )


def _mul(e: sympy.Mul) -> Tuple[str, int]:
    coeff, factors = e.as_coeff_mul()
    negative = coeff < 0
    coeff = -coeff if negative else coeff
    num: List[str] = []
    den: List[str] = []
    if coeff != 1:
        if coeff.is_Rational and not coeff.is_Integer:
            if coeff.p != 1:
                num.append(str(coeff.p))
            den.append(str(coeff.q))
        else:
            num.append(_expr(coeff, _UNARY))
    for f in factors:
        if f.is_Pow and f.exp.is_Number and f.exp < 0:
            den.append(_expr(f.base ** (-f.exp), _UNARY))
        else:
            num.append(_expr(f, _UNARY))
    text = "*".join(num) if num else "1"
    for d in den:
        text += "/" + d
    if negative:
        return ("-" + text, _MUL)
    return (text, _MUL)


def _pow(e: sympy.Pow) -> Tuple[str, int]:
    base, exp = e.base, e.exp
    if exp == sympy.S.Half:
        return (f"sqrt({_expr(base, _ADD)})", _ATOM)
    if exp.is_Number and exp < 0:
        return ("1/" + _expr(base ** (-exp), _UNARY), _MUL)
    if base is sympy.E:
        return (f"exp({_expr(exp, _ADD)})", _ATOM)
    return (f"{_expr(base, _ATOM)}^{_expr(exp, _ATOM)}", _POW)


def _formula(c: Any) -> str:
    if c is sympy.true or c is True:
        return "true"
    if c is sympy.false or c is False:
        return "false"
    if isinstance(c, sympy.And):
        return " and ".join(f"({_formula(a)})" for a in c.args)
    if isinstance(c, sympy.Or):
        return " or ".join(f"({_formula(a)})" for a in c.args)
    if isinstance(c, sympy.Not):
        return f"not ({_formula(c.args[0])})"
    for cls, op in _RELATIONS.items():
        if isinstance(c, cls):
            return f"{_expr(c.lhs, _ADD)} {op} {_expr(c.rhs, _ADD)}"
    raise ValueError(f"the spec language cannot say the condition {c}")


# ---------------------------------------------------------------------------------------------
# to_sympy


def _symbol_for(name: str, assumptions: Sequence[str]) -> sympy.Symbol:
    """The SymPy symbol of a parameter whose declared assumptions are `assumptions` (SymPy
    source): `name > 0` gives positive=True, `name >= 0` nonnegative=True, and so on."""
    plain = sympy.Symbol(name)
    kw = {}
    for a in assumptions:
        try:
            rel = parse_expr(a, evaluate=False)
        except Exception:  # noqa: BLE001 - an assumption SymPy cannot read adds nothing
            continue
        if not isinstance(rel, sympy.core.relational.Relational):
            continue
        lhs, rhs = rel.lhs, rel.rhs
        if rhs == plain and lhs.is_number:
            rel = rel.reversed
            lhs, rhs = rel.lhs, rel.rhs
        if lhs != plain or not rhs.is_number or rhs != 0:
            continue
        kw.update(
            {
                sympy.StrictGreaterThan: {"positive": True},
                sympy.GreaterThan: {"nonnegative": True},
                sympy.StrictLessThan: {"negative": True},
                sympy.LessThan: {"nonpositive": True},
            }.get(type(rel), {})
        )
    if kw.get("positive") or kw.get("negative"):
        kw.pop("nonnegative", None)
        kw.pop("nonpositive", None)
    return sympy.Symbol(name, real=True, **kw) if kw else plain


def to_sympy(formula: "_corners.Formula", symbols: Optional[Mapping[str, sympy.Symbol]] = None):
    """`formula` as a SymPy Boolean (see ``Formula.to_sympy``)."""
    expr = parse_expr(formula.sympy())
    assumed = dict(formula.assumptions)
    subs = {}
    for name in formula.params:
        subs[sympy.Symbol(name)] = _symbol_for(name, assumed.get(name, []))
    for name, sym in dict(symbols or {}).items():
        if not isinstance(sym, sympy.Symbol):
            raise TypeError(f"symbols[{name!r}] must be a SymPy Symbol, not {type(sym).__name__}")
        subs[sympy.Symbol(name)] = sym
    subs = {k: v for k, v in subs.items() if k != v}
    return expr.xreplace(subs) if subs else expr


def lambdify_modules() -> list:
    """The ``modules`` argument of ``sympy.lambdify`` that evaluates ``to_sympy()`` results
    with NumPy, ``corners_root`` (the real roots of Expr::Root) included."""
    ns: dict = {}
    exec(_corners.SYMPY_ROOT_HELPER, ns)  # noqa: S102 - our own helper source
    return [{"corners_root": ns["corners_root"]}, "numpy"]


# ---------------------------------------------------------------------------------------------
# from_sympy


class _Bound:
    """One end of a domain: `value`, inclusive or not (`None` value: unbounded)."""

    __slots__ = ("value", "inclusive")

    def __init__(self, value, inclusive):
        self.value, self.inclusive = value, inclusive


def _decide(a, b) -> Optional[int]:
    """The sign of a - b (-1, 0, 1) when SymPy can tell from the symbols' assumptions."""
    d = sympy.simplify(sympy.sympify(a) - sympy.sympify(b))
    if d.is_zero:
        return 0
    if d.is_positive:
        return 1
    if d.is_negative:
        return -1
    return None


def _condition_interval(c, var) -> Tuple[Optional[_Bound], Optional[_Bound]]:
    """`c` (a relation, a conjunction of relations, True, or Contains(var, Interval)) as
    bounds on `var`."""
    if c is sympy.true or c is True:
        return (None, None)
    if isinstance(c, sympy.And):
        lo = hi = None
        for a in c.args:
            l2, h2 = _condition_interval(a, var)
            lo = _tighter(lo, l2, lower=True, what=c)
            hi = _tighter(hi, h2, lower=False, what=c)
        return (lo, hi)
    if isinstance(c, sympy.Contains) and c.args[0] == var:
        return _interval_bounds(c.args[1])
    if isinstance(c, sympy.core.relational.Relational) and type(c) in _RELATIONS:
        lhs, rhs = c.lhs, c.rhs
        if rhs == var and var not in lhs.free_symbols:
            c = c.reversed
            lhs, rhs = c.lhs, c.rhs
        if lhs == var and var not in rhs.free_symbols:
            if isinstance(c, sympy.StrictGreaterThan):
                return (_Bound(rhs, False), None)
            if isinstance(c, sympy.GreaterThan):
                return (_Bound(rhs, True), None)
            if isinstance(c, sympy.StrictLessThan):
                return (None, _Bound(rhs, False))
            if isinstance(c, sympy.LessThan):
                return (None, _Bound(rhs, True))
    raise ValueError(
        f"cannot read the piece condition {c} as bounds on {var} "
        "(expected relations such as x > a, x <= b, their conjunction, or True)"
    )


def _interval_bounds(i) -> Tuple[Optional[_Bound], Optional[_Bound]]:
    if i == sympy.S.Reals:
        return (None, None)
    if not isinstance(i, sympy.Interval):
        raise ValueError(f"a domain must be a sympy.Interval (or Reals), not {i}")
    lo = None if i.start == -sympy.oo else _Bound(i.start, not i.left_open)
    hi = None if i.end == sympy.oo else _Bound(i.end, not i.right_open)
    return (lo, hi)


def _tighter(a: Optional[_Bound], b: Optional[_Bound], lower: bool, what) -> Optional[_Bound]:
    """The tighter of two lower (or upper) bounds; ValueError when SymPy cannot order them."""
    if a is None:
        return b
    if b is None:
        return a
    s = _decide(a.value, b.value)
    if s is None:
        raise ValueError(
            f"cannot tell which bound of {what} is tighter: {a.value} or {b.value}; give each "
            "piece's interval explicitly (domain=[Interval(...), ...], one per piece)"
        )
    if s == 0:
        return _Bound(a.value, a.inclusive and b.inclusive)
    return a if (s > 0) == lower else b


def _minus(lo, hi, earlier, piece) -> Optional[Tuple[Optional[_Bound], Optional[_Bound]]]:
    """[lo, hi] minus the interval `earlier` (first match: an earlier piece's condition wins),
    or None when nothing is left."""
    l2, h2 = earlier
    what = f"piece {piece + 1}'s domain after the earlier pieces' conditions"
    if l2 is None and h2 is None:
        return None
    if _before(hi, l2) or _before(h2, lo):
        return (lo, hi)  # disjoint
    below = None if l2 is None else _Bound(l2.value, not l2.inclusive)  # upper end of x < l2
    above = None if h2 is None else _Bound(h2.value, not h2.inclusive)  # lower end of x > h2
    if h2 is None:  # [lo, hi] and x < l2
        return _nonempty(lo, _tighter(hi, below, lower=False, what=what))
    if l2 is None:  # [lo, hi] and x > h2
        return _nonempty(_tighter(lo, above, lower=True, what=what), hi)
    # A bounded earlier interval leaves the part below it and the part above it; one of them
    # must be empty for the rest to be one interval.
    low_part = _nonempty(lo, _tighter(hi, below, lower=False, what=what))
    high_part = _nonempty(_tighter(lo, above, lower=True, what=what), hi)
    if low_part is None:
        return high_part
    if high_part is None:
        return low_part
    raise ValueError(
        f"piece {piece + 1}: an earlier condition may cut its domain in two; give each piece's "
        "interval explicitly (domain=[Interval(...), ...], one per piece)"
    )


def _before(hi: Optional[_Bound], lo: Optional[_Bound]) -> bool:
    """Whether every point up to `hi` lies below every point from `lo` (decidedly)."""
    if hi is None or lo is None:
        return False
    s = _decide(hi.value, lo.value)
    return s == -1 or (s == 0 and not (hi.inclusive and lo.inclusive))


def _nonempty(lo, hi):
    """(lo, hi), or None when SymPy can tell the interval is empty."""
    if lo is None or hi is None:
        return (lo, hi)
    s = _decide(lo.value, hi.value)
    if s == 1 or (s == 0 and not (lo.inclusive and hi.inclusive)):
        return None
    return (lo, hi)


def _domain_text(lo: Optional[_Bound], hi: Optional[_Bound], var: str) -> str:
    parts = []
    if lo is not None:
        parts.append(f"{spec_text(lo.value)} {'<=' if lo.inclusive else '<'} {var}")
    if hi is not None:
        if parts:
            parts = [parts[0] + f" {'<=' if hi.inclusive else '<'} {spec_text(hi.value)}"]
        else:
            parts.append(f"{var} {'<=' if hi.inclusive else '<'} {spec_text(hi.value)}")
    return parts[0] if parts else "true"


def _shape_text(shape, what: str) -> str:
    """A SymPy Polygon / RegularPolygon / Point (or a list of vertices) as a spec shape."""
    if isinstance(shape, str):
        return shape
    if isinstance(shape, sympy.Point) and what == "obstacle":
        if all(c == 0 for c in shape.args):
            return "point"
        raise ValueError("a point obstacle is its reference point: use Point(0, 0) or None")
    if isinstance(shape, sympy.RegularPolygon):
        n, rot = shape.args[2], shape.args[3]
        centre = shape.center
        if all(c == 0 for c in centre.args) and rot == 0 and sympy.sympify(n).is_Integer:
            return f"regular({int(n)}, {spec_text(shape.radius)})"
        vertices = shape.vertices
    elif isinstance(shape, sympy.Polygon):
        vertices = shape.vertices
    elif isinstance(shape, (list, tuple)):
        vertices = [sympy.Point(*v) for v in shape]
    else:
        raise ValueError(
            f"the {what} must be a sympy.Polygon, a sympy.RegularPolygon or a list of vertices, "
            f"not {type(shape).__name__}"
        )
    vs = [(sympy.sympify(v[0]), sympy.sympify(v[1])) for v in vertices]
    rect = _centred_rectangle(vs)
    if rect is not None:
        a, b = rect
        return f"rectangle({spec_text(2 * a)}, {spec_text(2 * b)})"
    return "polygon(" + ", ".join(f"({spec_text(x)}, {spec_text(y)})" for x, y in vs) + ")"


def _centred_rectangle(vs):
    """(a, b) when the vertices are exactly (+-a, +-b) in some order, a and b positive-looking."""
    if len(vs) != 4:
        return None
    a, b = vs[0]
    a = -a if a.could_extract_minus_sign() else a
    b = -b if b.could_extract_minus_sign() else b
    want = {(a, b), (-a, b), (-a, -b), (a, -b)}
    got = {(sympy.simplify(x), sympy.simplify(y)) for x, y in vs}
    want = {(sympy.simplify(x), sympy.simplify(y)) for x, y in want}
    return (a, b) if got == want and len(got) == 4 else None


def _param_lines(symbols, extra, order) -> List[str]:
    """`param` statements: each symbol with the relations its SymPy assumptions state and the
    extra assumptions naming it alone on one side, in an order where each assumption uses only
    parameters declared before it."""
    by_name = {s.name: s for s in symbols}
    relations = {name: [] for name in by_name}
    for a in extra:
        a = sympy.sympify(a)
        if not isinstance(a, sympy.core.relational.Relational) or type(a) not in _RELATIONS:
            raise ValueError(f"an assumption must be a relation such as theta < pi/2, not {a}")
        if a.rhs.is_Symbol and a.rhs.name in by_name and not a.lhs.is_Symbol:
            a = a.reversed
        if not (a.lhs.is_Symbol and a.lhs.name in by_name):
            raise ValueError(
                f"the assumption {a} must have a parameter alone on one side "
                f"(parameters: {', '.join(sorted(by_name)) or 'none'})"
            )
        relations[a.lhs.name].append(a)
    for name, s in by_name.items():
        own = []
        if s.is_positive:
            own.append(f"{name} > 0")
        elif s.is_nonnegative:
            own.append(f"{name} >= 0")
        elif s.is_negative:
            own.append(f"{name} < 0")
        elif s.is_nonpositive:
            own.append(f"{name} <= 0")
        relations[name] = own + [
            f"{name} {_RELATIONS[type(r)]} {spec_text(r.rhs)}" for r in relations[name]
        ]
    names = list(order) if order is not None else sorted(by_name)
    missing = set(by_name) - set(names)
    if missing:
        raise ValueError(f"params= leaves out {', '.join(sorted(missing))}")
    # Dependencies first, otherwise the given (or alphabetical) order.
    deps = {
        n: {
            str(s)
            for r in relations[n]
            for s in sympy.sympify(r.split(" ", 2)[2] if isinstance(r, str) else r).free_symbols
        }
        & set(by_name) - {n}
        for n in by_name
    }
    done: List[str] = []
    while len(done) < len(names):
        ready = [n for n in names if n not in done and deps.get(n, set()) <= set(done)]
        if not ready:
            raise ValueError("the assumptions refer to each other in a cycle")
        done.append(ready[0])
    return [
        "param " + ", ".join(relations[n]) if relations[n] else f"param {n}" for n in done
    ]


def _spec_from_sympy(trajectory, vehicle, domain, obstacle, var, assumptions, params):
    """The `.corners` text of `from_sympy`'s arguments."""
    trajectory = sympy.sympify(trajectory)
    pieces = (
        list(trajectory.args)
        if isinstance(trajectory, sympy.Piecewise)
        else [(trajectory, sympy.true)]
    )
    names = {s.name: s for s in trajectory.free_symbols if s.is_Symbol}
    if var is None:
        has_x, has_y = "x" in names, "y" in names
        if has_x and has_y:
            raise ValueError("the trajectory uses both x and y: a piece is y = f(x) or x = f(y)")
        var = "y" if has_y else "x"
    var = var.name if isinstance(var, sympy.Symbol) else str(var)
    if var not in ("x", "y"):
        raise ValueError(f"var must be 'x' (y = f(x)) or 'y' (x = f(y)), not {var!r}")
    dep = "y" if var == "x" else "x"
    v = names.get(var, sympy.Symbol(var))
    # Rename the user's x/y (whatever its assumptions) to the plain symbol the language knows.
    rename = {s: sympy.Symbol(s.name) for s in trajectory.free_symbols if s.is_Symbol and s.name in ("x", "y")}
    per_piece = isinstance(domain, (list, tuple))
    if per_piece and len(domain) != len(pieces):
        raise ValueError(f"domain lists {len(domain)} intervals for {len(pieces)} pieces")
    whole = (None, None) if domain is None or per_piece else _interval_bounds(domain)
    lines = []
    earlier: List[Tuple[Optional[_Bound], Optional[_Bound]]] = []
    for k, (f, cond) in enumerate(pieces):
        if f is sympy.nan:
            continue
        if per_piece:
            # Explicit intervals may share endpoints; the first piece keeps a shared point
            # (SymPy's first match), since the language rejects domains sharing one.
            lo, hi = _interval_bounds(domain[k])
            for l2, h2 in earlier:
                if lo is not None and h2 is not None and lo.inclusive and h2.inclusive and _decide(lo.value, h2.value) == 0:
                    lo = _Bound(lo.value, False)
                if hi is not None and l2 is not None and hi.inclusive and l2.inclusive and _decide(hi.value, l2.value) == 0:
                    hi = _Bound(hi.value, False)
            earlier.append(_interval_bounds(domain[k]))
            bounds = (lo, hi)
        else:
            own = _condition_interval(cond, v)
            lo = _tighter(own[0], whole[0], lower=True, what=f"piece {k + 1}'s domain")
            hi = _tighter(own[1], whole[1], lower=False, what=f"piece {k + 1}'s domain")
            bounds = (lo, hi)
            for e in earlier:
                if bounds is None:
                    break
                bounds = _minus(bounds[0], bounds[1], e, k)
            earlier.append(own)
        if bounds is None:
            continue
        text = spec_text(sympy.sympify(f).xreplace(rename))
        lines.append(f"    {dep} = {text}   for {_domain_text(bounds[0], bounds[1], var)}")
    symbols = set()
    for obj in [trajectory, vehicle, obstacle, domain]:
        symbols |= _free_symbols(obj)
    for a in assumptions:
        symbols |= sympy.sympify(a).free_symbols
    symbols = {s for s in symbols if s.name not in ("x", "y")}
    out = ["# written by corners.from_sympy"]
    out += _param_lines(symbols, assumptions, params)
    out.append(f"vehicle {_shape_text(vehicle, 'vehicle')}")
    if obstacle is not None:
        out.append(f"obstacle {_shape_text(obstacle, 'obstacle')}")
    out.append("trajectory")
    out += lines
    return "\n".join(out) + "\n"


def _free_symbols(obj) -> set:
    if obj is None or isinstance(obj, str):
        return set()
    if isinstance(obj, (list, tuple)):
        out = set()
        for o in obj:
            out |= _free_symbols(o)
        return out
    return set(getattr(sympy.sympify(obj), "free_symbols", set()))


def from_sympy(
    trajectory,
    vehicle,
    domain=None,
    obstacle=None,
    *,
    var=None,
    assumptions: Iterable = (),
    params: Optional[Sequence] = None,
) -> "_corners.Spec":
    """A :class:`corners.Spec` from the SymPy objects the SymPy implementation takes.

    - ``trajectory``: an expression in ``x`` (the trajectory ``y = f(x)``) or in ``y``
      (``x = f(y)``), or a ``Piecewise`` of such; its conditions bound the variable
      (``x > a``, ``x <= b``, conjunctions, ``True``) and, as in SymPy, the first branch whose
      condition holds applies. ``var="x"``/``"y"`` says which when the expression has neither.
    - ``vehicle``: a ``sympy.Polygon`` (vertex offsets from the reference point, convex,
      symbolic vertices allowed), a ``sympy.RegularPolygon``, or a list of vertices.
    - ``domain``: a ``sympy.Interval`` (or ``Reals``) the whole trajectory is restricted to, or
      a list of intervals, one per piece (the SymPy implementation's ``intervals``).
    - ``obstacle``: None (a point) or a polygon as the vehicle (Appendix B).
    - Symbols other than ``x``/``y`` become parameters; their assumptions
      (``Symbol("c", positive=True)``) become declared assumptions (``param c > 0``), and
      ``assumptions`` adds relations such as ``theta < pi/2`` (a parameter alone on one side).
      ``params`` orders the parameters (default: alphabetical, dependencies first).

    The spec text is ``spec.source``. Raises ``ValueError`` for what the spec language cannot
    say and ``SpecError`` when the written spec is rejected.
    """
    text = _spec_from_sympy(
        trajectory, vehicle, domain, obstacle, var, list(assumptions),
        None if params is None else [getattr(p, "name", p) for p in params],
    )
    return _corners.parse(text, "<sympy>")
