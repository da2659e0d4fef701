//! The statement level of the spec language: one statement per line, trajectory pieces
//! indented under `trajectory` (grammar: `grammars/corners.ebnf`).

use crate::error::{Loc, SpecError};
use crate::spec::{Axis, Bound, Origin, Param, Piece, Shape, Span, Spec};
use crate::syntax::{
    blank, expr, first_nonblank, formula, ident, in_context, keyword, punct, rel_op, In, PErr,
    PKind, MAX_REGULAR_SIDES, RESERVED,
};
use corners_expr::{Expr, Formula, Rel};
use nom::{Input, Parser};

/// Turn a parser error into a located [`SpecError`].
pub(crate) fn located(e: PErr, file: &str, src: &str) -> SpecError {
    let loc = Loc::of(file, src, e.start, e.end);
    match e.kind {
        PKind::Expected { what, context } => {
            let context = context + &fix_hint(src, e.start, &what);
            SpecError::Syntax { loc, what, context }
        }
        PKind::UnknownFunction(name) => SpecError::UnknownFunction { loc, name },
        PKind::TooDeep => SpecError::TooDeep { loc },
        PKind::Undefined(detail) => SpecError::Undefined { loc, detail },
    }
}

/// Advice for a syntax error at byte `at` of `src` that has a likely fix: a typographic
/// operator (`≤`) or a trajectory piece that is not indented.
fn fix_hint(src: &str, at: usize, what: &str) -> String {
    let rest = src.get(at..).unwrap_or("");
    let ascii = [
        ('≤', "<="),
        ('≥', ">="),
        ('≠', "!="),
        ('−', "-"),
        ('×', "*"),
        ('·', "*"),
        ('÷', "/"),
    ];
    if let Some(c) = rest.chars().next() {
        if let Some((_, fix)) = ascii.iter().find(|(u, _)| *u == c) {
            return format!("; write `{fix}` for `{c}` (the language is ASCII)");
        }
    }
    let line = rest.lines().next().unwrap_or("");
    let starts_line = at == 0 || src[..at].ends_with('\n');
    let mut words = line.split('=');
    let lhs = words.next().unwrap_or("").trim();
    if what.starts_with("a statement")
        && starts_line
        && (lhs == "x" || lhs == "y")
        && words.next().is_some()
    {
        return "; a trajectory piece must be indented under `trajectory`".into();
    }
    String::new()
}

/// Unwrap a nom error.
fn unwrap_err(e: nom::Err<PErr>, at: In<'_>) -> PErr {
    match e {
        nom::Err::Error(p) | nom::Err::Failure(p) => p,
        nom::Err::Incomplete(_) => PErr::expected(at, "more input"),
    }
}

/// Parse a whole expression (`--set` values, printed expressions read back).
pub(crate) fn parse_expr_in(src: &str, file: &str) -> Result<Expr, SpecError> {
    whole(src, file, |i| expr(i, 0), "an expression")
}

/// Parse a whole formula.
pub(crate) fn parse_formula_in(src: &str, file: &str) -> Result<Formula, SpecError> {
    whole(src, file, |i| formula(i, 0), "a condition")
}

/// Run `p` on all of `src` (a single line; a line break is an error), requiring the end after.
fn whole<T>(
    src: &str,
    file: &str,
    p: impl Fn(In<'_>) -> crate::syntax::PResult<'_, T>,
    what: &str,
) -> Result<T, SpecError> {
    let i = In::new(src);
    let (rest, v) = p(i).map_err(|e| located(in_context_err(e, i, what), file, src))?;
    let (rest, ()) = blank(rest).map_err(|e| located(unwrap_err(e, rest), file, src))?;
    if !rest.fragment().is_empty() {
        return Err(located(
            PErr::expected(rest, "the end of the input"),
            file,
            src,
        ));
    }
    Ok(v)
}

/// `in_context` with no context text, unwrapped.
fn in_context_err(e: nom::Err<PErr>, at: In<'_>, what: &str) -> PErr {
    unwrap_err(in_context(e, at, what, ""), at)
}

/// What the statement loop has read so far.
struct State {
    params: Vec<Param>,
    vehicle: Option<(Shape, Span)>,
    obstacle: Option<(Shape, Span)>,
    trajectory: Option<Span>,
    pieces: Vec<Piece>,
    domains: Vec<Span>,
}

/// The span of the byte range `s..e` (line and column filled from `src`).
pub(crate) fn span_of(src: &str, s: usize, e: usize) -> Span {
    let loc = Loc::of("", src, s, e);
    Span {
        start: s,
        end: e,
        line: loc.line,
        col: loc.col,
    }
}

/// Parse `src` into a spec without the semantic checks of [`crate::check`].
pub(crate) fn parse_unchecked(src: &str, file: &str) -> Result<Spec, SpecError> {
    let err = |e: PErr| located(e, file, src);
    let mut st = State {
        params: Vec::new(),
        vehicle: None,
        obstacle: None,
        trajectory: None,
        pieces: Vec::new(),
        domains: Vec::new(),
    };
    let mut in_trajectory = false;
    let mut rest = In::new(src);
    loop {
        let (line, next) = match rest.fragment().find('\n') {
            Some(k) => (rest.take(k), Some(rest.take_from(k + 1))),
            None => (rest, None),
        };
        let code_len = line.fragment().find('#').unwrap_or(line.fragment().len());
        let code = line.take(code_len);
        let trimmed = code.fragment().trim_end_matches([' ', '\t', '\r']).len();
        let code = code.take(trimmed);
        if !code.fragment().trim_start_matches([' ', '\t']).is_empty() {
            let indented = code.fragment().starts_with([' ', '\t']);
            if indented && in_trajectory {
                piece(code, src, &mut st).map_err(err)?;
            } else if indented {
                return Err(err(PErr {
                    kind: PKind::Expected {
                        what: "a statement at the start of the line".into(),
                        context: " (only trajectory pieces are indented, under `trajectory`)"
                            .into(),
                    },
                    ..PErr::expected(code, "")
                }));
            } else {
                in_trajectory = statement(code, src, file, &mut st)?;
            }
        }
        match next {
            Some(n) => rest = n,
            None => break,
        }
    }
    let end = src.len();
    let missing = |what: &str, hint: &str| SpecError::Missing {
        loc: Loc::of(file, src, end, end),
        what: what.into(),
        hint: hint.into(),
    };
    let Some((vehicle, vehicle_span)) = st.vehicle else {
        return Err(missing(
            "vehicle",
            "add a line such as `vehicle rectangle(2, 1)`",
        ));
    };
    let Some(trajectory) = st.trajectory else {
        return Err(missing(
            "trajectory",
            "add `trajectory` followed by indented pieces such as `y = x for 0 <= x <= 1`",
        ));
    };
    if st.pieces.is_empty() {
        return Err(SpecError::Missing {
            loc: Loc::of_span(file, src, trajectory),
            what: "trajectory pieces".into(),
            hint: "write one piece per line after `trajectory`, indented, such as `y = x for 0 <= x <= 1`".into(),
        });
    }
    let (obstacle, obstacle_span) = st.obstacle.unwrap_or((Shape::Point, Span::default()));
    Ok(Spec {
        params: st.params,
        vehicle,
        obstacle,
        pieces: st.pieces,
        origin: Origin {
            file: file.to_string(),
            source: src.to_string(),
            vehicle: vehicle_span,
            obstacle: obstacle_span,
            trajectory,
            domains: st.domains,
        },
    })
}

/// Require the end of the line after a statement.
fn end_of_line(i: In<'_>, context: &str) -> Result<(), PErr> {
    let (i, ()) = blank(i).map_err(|e| unwrap_err(e, i))?;
    if i.fragment().is_empty() {
        return Ok(());
    }
    Err(PErr {
        kind: PKind::Expected {
            what: "the end of the line".into(),
            context: context.into(),
        },
        ..PErr::expected(i, "")
    })
}

/// A statement line; returns whether a trajectory block starts.
fn statement(code: In<'_>, src: &str, file: &str, st: &mut State) -> Result<bool, SpecError> {
    let err = |e: PErr| located(e, file, src);
    let stmt_span = span_of(
        src,
        code.location_offset(),
        code.location_offset() + code.fragment().len(),
    );
    let (i, (kw, _, _)) = ident(code).map_err(|_| {
        err(PErr::expected(
            code,
            "a statement (`param`, `vehicle`, `obstacle` or `trajectory`)",
        ))
    })?;
    let duplicate = |what: &str, first: Span| SpecError::DuplicateStatement {
        loc: Loc::of_span(file, src, stmt_span),
        what: what.into(),
        first_line: first.line,
    };
    match kw.as_str() {
        "param" => {
            param(i, src, file, st)?;
            Ok(false)
        }
        "vehicle" | "obstacle" => {
            let obstacle = kw == "obstacle";
            let slot = if obstacle {
                &mut st.obstacle
            } else {
                &mut st.vehicle
            };
            if let Some((_, first)) = slot {
                return Err(duplicate(&kw, *first));
            }
            let (i, s) = shape(i, obstacle, src).map_err(err)?;
            end_of_line(i, &format!(" after the {kw}'s shape")).map_err(err)?;
            *slot = Some((s, stmt_span));
            Ok(false)
        }
        "trajectory" => {
            if let Some(first) = st.trajectory {
                return Err(duplicate("trajectory", first));
            }
            end_of_line(
                i,
                " after `trajectory` (write the pieces on the following lines, indented)",
            )
            .map_err(err)?;
            st.trajectory = Some(stmt_span);
            Ok(true)
        }
        _ => Err(err(PErr::expected(
            code,
            "a statement (`param`, `vehicle`, `obstacle` or `trajectory`)",
        ))),
    }
}

/// `param ITEM { "," ITEM }` after the keyword.
fn param(mut i: In<'_>, src: &str, file: &str, st: &mut State) -> Result<(), SpecError> {
    let err = |e: PErr| located(e, file, src);
    let first_of_statement = st.params.len();
    loop {
        let item_start = i;
        let name_tok = ident(i).ok();
        let after_name = name_tok.as_ref().map(|(j, _)| *j);
        let is_bare = after_name.is_some_and(|j| {
            let t = j.fragment().trim_start_matches([' ', '\t']);
            t.is_empty() || t.starts_with(',')
        });
        let is_named_rel = after_name.is_some_and(|j| {
            let t = j.fragment().trim_start_matches([' ', '\t']);
            ["<", ">", "=", "!="].iter().any(|p| t.starts_with(p))
        });
        if let (Some((j, (name, s, e))), true) = (name_tok.clone(), is_bare || is_named_rel) {
            if RESERVED.contains(&name.as_str())
                || crate::syntax::FUNCTION_NAMES.contains(&name.as_str())
            {
                return Err(SpecError::ReservedName {
                    loc: Loc::of(file, src, s, e),
                    name,
                });
            }
            let existing = st.params.iter().position(|p| p.name == name);
            let target = match existing {
                Some(k) if k >= first_of_statement && !is_bare => k,
                Some(k) => {
                    return Err(SpecError::DuplicateParam {
                        loc: Loc::of(file, src, s, e),
                        name,
                        first_line: st.params[k].span.line,
                    })
                }
                None => {
                    st.params.push(Param {
                        name: name.clone(),
                        assumptions: Vec::new(),
                        span: span_of(src, s, e),
                    });
                    st.params.len() - 1
                }
            };
            i = j;
            if is_named_rel {
                let (j, r) = rel(i).map_err(err)?;
                let (j, v) = expr(j, 0).map_err(|e| {
                    err(unwrap_err(
                        in_context(e, j, "an expression", &format!(" after `{}`", r.symbol())),
                        j,
                    ))
                })?;
                st.params[target]
                    .assumptions
                    .push(Formula::rel(Expr::Sym(name), r, v));
                i = j;
            }
        } else {
            // A relation whose left side is not a bare name: a constraint on the latest name.
            if st.params.len() == first_of_statement {
                return Err(err(PErr::expected(item_start, "a parameter name")));
            }
            let (j, lhs) = expr(i, 0).map_err(|e| {
                err(unwrap_err(
                    in_context(e, i, "a parameter name or a relation", ""),
                    i,
                ))
            })?;
            let (j, r) = rel(j).map_err(err)?;
            let (j, rhs) = expr(j, 0).map_err(|e| {
                err(unwrap_err(
                    in_context(e, j, "an expression", &format!(" after `{}`", r.symbol())),
                    j,
                ))
            })?;
            let last = st.params.len() - 1;
            st.params[last].assumptions.push(Formula::rel(lhs, r, rhs));
            i = j;
        }
        match punct(",").parse(i) {
            Ok((j, _)) => i = j,
            Err(_) => {
                return end_of_line(i, " after the parameter (separate items with `,`)")
                    .map_err(err)
            }
        }
    }
}

/// A relation operator, with a statement-level error message.
fn rel(i: In<'_>) -> Result<(In<'_>, Rel), PErr> {
    rel_op(i).map_err(|e| unwrap_err(e, i))
}

/// An expression argument of a shape, with `context` in its error.
fn arg<'a>(i: In<'a>, context: &str) -> Result<(In<'a>, Expr), PErr> {
    expr(i, 0).map_err(|e| unwrap_err(in_context(e, i, "an expression", context), i))
}

/// A punctuation mark with `context` in its error.
fn mark<'a>(i: In<'a>, s: &'static str, context: &str) -> Result<In<'a>, PErr> {
    punct(s)
        .parse(i)
        .map(|(j, _)| j)
        .map_err(|e| unwrap_err(in_context(e, i, &format!("`{s}`"), context), i))
}

/// A shape: `rectangle(W, H)`, `regular(N, R)`, `polygon((x, y), ...)` or (obstacles) `point`.
fn shape<'a>(i: In<'a>, allow_point: bool, src: &str) -> Result<(In<'a>, Shape), PErr> {
    let what = if allow_point {
        "a shape (`point`, `rectangle(W, H)`, `regular(N, R)` or `polygon((x1, y1), ...)`)"
    } else {
        "a shape (`rectangle(W, H)`, `regular(N, R)` or `polygon((x1, y1), ...)`)"
    };
    let Ok((j, (name, _, _))) = ident(i) else {
        return Err(PErr::expected(i, what));
    };
    match name.as_str() {
        "point" if allow_point => Ok((j, Shape::Point)),
        "rectangle" => {
            let j = mark(j, "(", " after `rectangle`")?;
            let (j, w) = arg(j, " (the width)")?;
            let j = mark(j, ",", " after the width")?;
            let (j, h) = arg(j, " (the height)")?;
            let j = mark(j, ")", " after the height")?;
            Ok((j, Shape::Rectangle { w, h }))
        }
        "regular" => {
            let j = mark(j, "(", " after `regular`")?;
            let n_start = first_nonblank(j);
            let (j, n) = arg(j, " (the number of vertices)")?;
            let n_end = j.location_offset();
            let count = n
                .as_rational()
                .filter(|q| q.is_integer())
                .and_then(|q| u32::try_from(q.to_integer()).ok())
                .filter(|n| (3..=MAX_REGULAR_SIDES).contains(n));
            let Some(count) = count else {
                return Err(PErr {
                    start: n_start,
                    end: n_end,
                    kind: PKind::Expected {
                        what: format!(
                            "a whole number of vertices between 3 and {MAX_REGULAR_SIDES}"
                        ),
                        context: format!(", not `{}`", &src[n_start..n_end]),
                    },
                });
            };
            let j = mark(j, ",", " after the number of vertices")?;
            let (j, r) = arg(j, " (the circumradius)")?;
            let j = mark(j, ")", " after the circumradius")?;
            Ok((j, Shape::Regular { n: count, r }))
        }
        "polygon" => {
            let mut j = mark(j, "(", " after `polygon`")?;
            let mut vs = Vec::new();
            loop {
                let k = mark(j, "(", " (a vertex `(x, y)`)")?;
                let (k, x) = arg(k, " (the vertex's x)")?;
                let k = mark(k, ",", " after the vertex's x")?;
                let (k, y) = arg(k, " (the vertex's y)")?;
                let k = mark(k, ")", " after the vertex's y")?;
                vs.push((x, y));
                if vs.len() > MAX_REGULAR_SIDES as usize {
                    return Err(PErr {
                        kind: PKind::Undefined(format!(
                            "a polygon of more than {MAX_REGULAR_SIDES} vertices"
                        )),
                        ..PErr::expected(j, "")
                    });
                }
                match punct(",").parse(k) {
                    Ok((k, _)) => j = k,
                    Err(_) => {
                        let k = mark(k, ")", " after the last vertex (or `,` and another vertex)")?;
                        return Ok((k, Shape::Polygon(vs)));
                    }
                }
            }
        }
        _ => Err(PErr::expected(i, what)),
    }
}

/// A trajectory piece `y = EXPR for COND` or `x = EXPR for COND`.
fn piece(code: In<'_>, src: &str, st: &mut State) -> Result<(), PErr> {
    let start = first_nonblank(code);
    let end = code.location_offset() + code.fragment().len();
    let var = match ident(code) {
        Ok((j, (n, _, _))) if n == "y" => Some((j, Axis::X)),
        Ok((j, (n, _, _))) if n == "x" => Some((j, Axis::Y)),
        _ => None,
    };
    let Some((i, var)) = var else {
        return Err(PErr::expected(
            code,
            "a piece `y = f(x) for ...` or `x = f(y) for ...`",
        ));
    };
    let i = mark(i, "=", &format!(" after `{}`", var.other().name()))?;
    let (i, f) = arg(i, " after `=`")?;
    let i = keyword("for").parse(i).map(|(j, _)| j).map_err(|e| {
        unwrap_err(
            in_context(
                e,
                i,
                "`for`",
                &format!(
                    " and the domain of `{}` after the piece's expression",
                    var.name()
                ),
            ),
            i,
        )
    })?;
    let cond_start = first_nonblank(i);
    let (i, cond) =
        formula(i, 0).map_err(|e| unwrap_err(in_context(e, i, "a domain", " after `for`"), i))?;
    let cond_end = i.location_offset();
    end_of_line(i, " after the piece's domain")?;
    let domain_span = span_of(src, cond_start, cond_end);
    let (lo, hi) = bounds(&cond, var).map_err(|detail| PErr {
        start: cond_start,
        end: cond_end,
        kind: PKind::Expected {
            what: format!("bounds on `{}`", var.name()),
            context: format!(": {detail}"),
        },
    })?;
    st.pieces.push(Piece {
        var,
        f,
        lo,
        hi,
        span: span_of(src, start, end),
    });
    st.domains.push(domain_span);
    Ok(())
}

/// The lower and upper bounds a domain condition puts on `var`.
pub(crate) fn bounds(cond: &Formula, var: Axis) -> Result<(Option<Bound>, Option<Bound>), String> {
    let v = Expr::sym(var.name());
    let parts: Vec<&Formula> = match cond {
        Formula::And(ps) => ps.iter().collect(),
        // The whole line: a piece unbounded both ways (the normal form prints it so).
        Formula::True => return Ok((None, None)),
        Formula::False => return Err("`false` is empty".into()),
        p => vec![p],
    };
    let (mut lo, mut hi) = (None, None);
    for p in parts {
        let Formula::Rel(a, r, b) = p else {
            return Err(format!(
                "`{p}` is not a bound; a domain is bounds joined by `and`"
            ));
        };
        let (r, other) = if *a == v {
            (*r, b)
        } else if *b == v {
            (r.flip(), a)
        } else {
            return Err(format!(
                "`{p}` is not of the form `{0} < EXPR` or `EXPR < {0}`",
                var.name()
            ));
        };
        if other.contains_symbol(var.name()) {
            return Err(format!("`{p}` has `{}` on both sides", var.name()));
        }
        let bound = Some(Bound {
            value: other.clone(),
            inclusive: matches!(r, Rel::Le | Rel::Ge),
        });
        let slot = match r {
            Rel::Lt | Rel::Le => &mut hi,
            Rel::Gt | Rel::Ge => &mut lo,
            Rel::Eq | Rel::Ne => {
                return Err(format!(
                    "`{p}` uses `{}`; bounds use `<`, `<=`, `>` or `>=`",
                    r.symbol()
                ))
            }
        };
        if slot.is_some() {
            return Err(format!(
                "two {} bounds",
                if matches!(r, Rel::Lt | Rel::Le) {
                    "upper"
                } else {
                    "lower"
                }
            ));
        }
        *slot = bound;
    }
    Ok((lo, hi))
}
