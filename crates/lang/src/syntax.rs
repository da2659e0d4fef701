//! The nom parser of expressions and formulas (grammar: `grammars/corners.ebnf`).
//!
//! Every function takes the nesting depth `d` so that hostile input (`((((...`) gets a typed
//! error instead of overflowing the stack, and builds its result with the canonicalising
//! constructors of `corners_expr`, guarded against numbers too large to hold.

use corners_expr::{Expr, Formula, Func, Rational, Rel};
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::error::{ErrorKind, ParseError};
use nom::{IResult, Input, Parser};
use nom_locate::LocatedSpan;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// Parser input: the whole source with byte offsets.
pub(crate) type In<'a> = LocatedSpan<&'a str>;

/// Result of a parser of this module.
pub(crate) type PResult<'a, T> = IResult<In<'a>, T, PErr>;

/// The function names of the spec language, in the order its documentation lists them.
pub const FUNCTION_NAMES: [&str; 10] = [
    "sqrt", "abs", "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log",
];

/// Words that cannot be parameter names.
pub const RESERVED: [&str; 22] = [
    "param",
    "vehicle",
    "obstacle",
    "trajectory",
    "for",
    "and",
    "or",
    "not",
    "true",
    "false",
    "pi",
    "piecewise",
    "x",
    "y",
    "xo",
    "yo",
    "rectangle",
    "regular",
    "polygon",
    "point",
    "inf",
    "nan",
];

/// The deepest nesting of parentheses, calls, unary operators and `not` accepted.
pub const MAX_DEPTH: u32 = 48;

/// The most sides of a `regular(N, R)` polygon (and vertices of a `polygon(...)`).
pub const MAX_REGULAR_SIDES: u32 = 1000;

/// The most digits of a number literal and the largest decimal exponent.
const MAX_DIGITS: usize = 400;

/// Why a number literal is rejected.
const TOO_LARGE: &str = "a number with more than 400 significant digits or a decimal exponent \
beyond 800: numbers are exact, but regions are evaluated in f64 (magnitudes 1e-308 to 1e308)";

/// The largest number (in bits of numerator plus denominator) a power may produce.
const MAX_POW_BITS: u64 = 20_000;

/// What went wrong, before it is located in a file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum PKind {
    /// Something else was expected.
    Expected {
        /// E.g. "an expression".
        what: String,
        /// E.g. " after `=`".
        context: String,
    },
    /// A call of an unknown function.
    UnknownFunction(String),
    /// Too deep.
    TooDeep,
    /// Division by zero, a number too large.
    Undefined(String),
}

/// A parse error at the byte range `start..end` of the source.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PErr {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
    /// What.
    pub kind: PKind,
}

impl PErr {
    /// "expected `what`" at the first non-blank character of `i`.
    pub fn expected(i: In<'_>, what: &str) -> PErr {
        let start = first_nonblank(i);
        PErr {
            start,
            end: start + next_char_len(i),
            kind: PKind::Expected {
                what: what.to_string(),
                context: String::new(),
            },
        }
    }
}

impl<'a> ParseError<In<'a>> for PErr {
    fn from_error_kind(input: In<'a>, _kind: ErrorKind) -> Self {
        PErr::expected(input, "valid syntax")
    }

    fn append(_input: In<'a>, _kind: ErrorKind, other: Self) -> Self {
        other
    }
}

/// The byte offset of the first non-blank character of `i`.
pub(crate) fn first_nonblank(i: In<'_>) -> usize {
    let skip = i.fragment().len() - i.fragment().trim_start_matches([' ', '\t']).len();
    i.location_offset() + skip
}

/// The byte length of the first non-blank character of `i` (0 at the end).
fn next_char_len(i: In<'_>) -> usize {
    i.fragment()
        .trim_start_matches([' ', '\t'])
        .chars()
        .next()
        .map_or(0, char::len_utf8)
}

/// A recoverable error.
fn fail<T>(e: PErr) -> Result<T, nom::Err<PErr>> {
    Err(nom::Err::Error(e))
}

/// An unrecoverable "expected `what`" from the byte `start` to `at` (a number cut short).
fn abort_expected<T>(start: usize, at: In<'_>, what: &str) -> Result<T, nom::Err<PErr>> {
    let kind = PKind::Expected {
        what: what.into(),
        context: String::new(),
    };
    abort(start, at.location_offset(), kind)
}

/// An unrecoverable error.
fn abort<T>(start: usize, end: usize, kind: PKind) -> Result<T, nom::Err<PErr>> {
    Err(nom::Err::Failure(PErr { start, end, kind }))
}

/// Skip blanks (spaces and tabs; line breaks never reach these parsers).
pub(crate) fn blank(i: In<'_>) -> PResult<'_, ()> {
    let (i, _) = take_while(|c: char| c == ' ' || c == '\t').parse(i)?;
    Ok((i, ()))
}

/// The punctuation `s` after blanks.
pub(crate) fn punct<'a>(s: &'static str) -> impl Parser<In<'a>, Output = In<'a>, Error = PErr> {
    move |i: In<'a>| {
        let (j, ()) = blank(i)?;
        match tag::<_, _, PErr>(s).parse(j) {
            Ok(r) => Ok(r),
            Err(_) => fail(PErr::expected(i, &format!("`{s}`"))),
        }
    }
}

/// Whether `c` may continue an identifier.
fn ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// An identifier after blanks, with its span.
pub(crate) fn ident(i: In<'_>) -> PResult<'_, (String, usize, usize)> {
    let (j, ()) = blank(i)?;
    let first = j.fragment().chars().next();
    if !first.is_some_and(|c| c.is_ascii_alphabetic() || c == '_') {
        return fail(PErr::expected(i, "a name"));
    }
    let (k, name) = take_while1(ident_char).parse(j)?;
    Ok((
        k,
        (
            name.fragment().to_string(),
            name.location_offset(),
            k.location_offset(),
        ),
    ))
}

/// The keyword `kw` (not followed by an identifier character).
pub(crate) fn keyword<'a>(
    kw: &'static str,
) -> impl Parser<In<'a>, Output = (usize, usize), Error = PErr> {
    move |i: In<'a>| match ident(i) {
        Ok((j, (name, s, e))) if name == kw => Ok((j, (s, e))),
        _ => fail(PErr::expected(i, &format!("`{kw}`"))),
    }
}

/// Descend one nesting level, or fail with [`PKind::TooDeep`].
fn deeper(i: In<'_>, d: u32) -> Result<u32, nom::Err<PErr>> {
    if d >= MAX_DEPTH {
        let s = first_nonblank(i);
        return abort(s, s + next_char_len(i), PKind::TooDeep);
    }
    Ok(d + 1)
}

/// The largest bit size of a number in `e`.
fn max_bits(e: &Expr) -> u64 {
    match e {
        Expr::Num(q) => q.numer().bits() + q.denom().bits(),
        Expr::Pi | Expr::Sym(_) => 0,
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().map(max_bits).max().unwrap_or(0),
        Expr::Pow(b, x) => max_bits(b).max(max_bits(x)),
        Expr::Func(_, a) => max_bits(a),
        Expr::Piecewise(bs) => bs.iter().map(|(v, _)| max_bits(v)).max().unwrap_or(0),
        Expr::Root { coeffs, .. } => coeffs.iter().map(max_bits).max().unwrap_or(0),
    }
}

/// `base ^ exp`, rejecting division by zero and powers whose exact value would be too large.
pub(crate) fn checked_pow(base: Expr, exp: Expr) -> Result<Expr, String> {
    if let Some(q) = exp.as_rational() {
        if base.is_zero() && q.is_negative() {
            return Err("division by zero".to_string());
        }
        let n = q.to_integer().abs();
        let small_base = matches!(base.as_rational(), Some(b) if b.is_zero() || b.abs() == Rational::from_integer(BigInt::from(1)));
        if !small_base && max_bits(&base) > 0 {
            let cost = BigInt::from(max_bits(&base)) * n;
            if cost > BigInt::from(MAX_POW_BITS) {
                return Err("a power too large to compute exactly".to_string());
            }
        }
    }
    Ok(Expr::pow(base, exp))
}

/// `a / b`, rejecting division by zero.
pub(crate) fn checked_div(a: Expr, b: Expr) -> Result<Expr, String> {
    if b.is_zero() {
        return Err("division by zero".to_string());
    }
    Ok(Expr::mul_all([a, checked_pow(b, Expr::int(-1))?]))
}

/// Map a construction error at `start..end` to a failure.
fn built<T>(r: Result<T, String>, start: usize, end: usize) -> Result<T, nom::Err<PErr>> {
    r.or_else(|msg| abort(start, end, PKind::Undefined(msg)))
}

/// expr = term { ("+" | "-") term }
pub(crate) fn expr(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    let (mut i, first) = term(i, d)?;
    // The terms are summed once at the end: canonicalising after every `+` made a sum of n
    // terms cost n^2 (x + x^2 + ... + x^10000 took minutes).
    let mut terms = vec![first];
    loop {
        let op = match punct("+").parse(i) {
            Ok((j, _)) => Some((j, true)),
            Err(_) => punct("-").parse(i).ok().map(|(j, _)| (j, false)),
        };
        let Some((j, plus)) = op else {
            let sum = if terms.len() == 1 {
                terms.pop().unwrap_or_else(Expr::zero)
            } else {
                Expr::add_all(terms)
            };
            return Ok((i, sum));
        };
        let (k, rhs) = term(j, d).map_err(|e| {
            in_context(
                e,
                j,
                "an expression",
                if plus { " after `+`" } else { " after `-`" },
            )
        })?;
        terms.push(if plus { rhs } else { -rhs });
        i = k;
    }
}

/// term = unary { ("*" | "/") unary }
fn term(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    let (mut i, mut acc) = unary(i, d)?;
    loop {
        let op = match punct("*").parse(i) {
            Ok((j, _)) => Some((j, true)),
            Err(_) => punct("/").parse(i).ok().map(|(j, _)| (j, false)),
        };
        let Some((j, times)) = op else {
            return Ok((i, acc));
        };
        let start = first_nonblank(j);
        let (k, rhs) = unary(j, d).map_err(|e| {
            in_context(
                e,
                j,
                "an expression",
                if times { " after `*`" } else { " after `/`" },
            )
        })?;
        acc = if times {
            acc * rhs
        } else {
            built(checked_div(acc, rhs), start, k.location_offset())?
        };
        i = k;
    }
}

/// unary = "-" unary | power
fn unary(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    if let Ok((j, _)) = punct("-").parse(i) {
        let d = deeper(i, d)?;
        let (k, e) = unary(j, d).map_err(|e| in_context(e, j, "an expression", " after `-`"))?;
        return Ok((k, -e));
    }
    power(i, d)
}

/// power = atom [ "^" exponent ]
fn power(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    let start = first_nonblank(i);
    let (i, base) = atom(i, d)?;
    match punct("^").parse(i) {
        Ok((j, _)) => {
            let (k, e) =
                exponent(j, d).map_err(|e| in_context(e, j, "an exponent", " after `^`"))?;
            let v = built(checked_pow(base, e), start, k.location_offset())?;
            Ok((k, v))
        }
        Err(_) => Ok((i, base)),
    }
}

/// exponent = "-" exponent | power   (so `^` is right-associative and `2^-1` is `2^(-1)`)
fn exponent(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    let d = deeper(i, d)?;
    if let Ok((j, _)) = punct("-").parse(i) {
        let (k, e) = exponent(j, d).map_err(|e| in_context(e, j, "an exponent", " after `-`"))?;
        return Ok((k, -e));
    }
    power(i, d)
}

/// Replace an "expected" error at the start of `at` by `what` + `context` (it stays recoverable).
pub(crate) fn in_context(
    e: nom::Err<PErr>,
    at: In<'_>,
    what: &str,
    context: &str,
) -> nom::Err<PErr> {
    match e {
        nom::Err::Error(p)
            if p.start == first_nonblank(at) && matches!(p.kind, PKind::Expected { .. }) =>
        {
            nom::Err::Error(PErr {
                kind: PKind::Expected {
                    what: what.to_string(),
                    context: context.to_string(),
                },
                ..p
            })
        }
        other => other,
    }
}

/// A decimal number: digits [ "." digits ] [ ("e" | "E") [ "+" | "-" ] digits ], exact.
fn number(i: In<'_>) -> PResult<'_, Expr> {
    let (i, ()) = blank(i)?;
    let start = i.location_offset();
    let (j, int_part) = take_while1(|c: char| c.is_ascii_digit()).parse(i)?;
    let mut digits = int_part.fragment().to_string();
    let mut scale: i64 = 0;
    let mut j = j;
    if let Ok((k, _)) = tag::<_, _, PErr>(".").parse(j) {
        match take_while1::<_, _, PErr>(|c: char| c.is_ascii_digit()).parse(k) {
            Ok((k, frac)) => {
                digits.push_str(frac.fragment());
                scale = -i64::try_from(frac.fragment().len()).unwrap_or(i64::MAX);
                j = k;
            }
            Err(_) => return abort_expected(start, k, "digits after the decimal point"),
        }
    }
    if let Some(c) = j
        .fragment()
        .chars()
        .next()
        .filter(|c| *c == 'e' || *c == 'E')
    {
        let k = j.take_from(c.len_utf8());
        let (k, negative) = match k.fragment().chars().next() {
            Some('-') => (k.take_from(1), true),
            Some('+') => (k.take_from(1), false),
            _ => (k, false),
        };
        match take_while1::<_, _, PErr>(|c: char| c.is_ascii_digit()).parse(k) {
            Ok((k, exp)) => {
                let text = exp.fragment().trim_start_matches('0');
                if text.len() > 6 {
                    return abort(
                        start,
                        k.location_offset(),
                        PKind::Undefined(TOO_LARGE.into()),
                    );
                }
                let n: i64 = if text.is_empty() {
                    0
                } else {
                    text.parse().unwrap_or(i64::MAX)
                };
                scale += if negative { -n } else { n };
                j = k;
            }
            Err(_) => return abort_expected(start, k, "the digits of an exponent"),
        }
    }
    let end = j.location_offset();
    let significant = digits.trim_start_matches('0');
    if significant.len() > MAX_DIGITS || scale.unsigned_abs() > MAX_DIGITS as u64 * 2 {
        return abort(start, end, PKind::Undefined(TOO_LARGE.into()));
    }
    let mantissa: BigInt = if significant.is_empty() {
        BigInt::zero()
    } else {
        significant.parse().unwrap_or_default()
    };
    let ten = BigInt::from(10);
    let power = num_traits::pow(ten, scale.unsigned_abs() as usize);
    let q = if scale >= 0 {
        Rational::from_integer(mantissa * power)
    } else {
        Rational::new(mantissa, power)
    };
    Ok((j, Expr::num(q)))
}

/// atom = number | "pi" | NAME | FUNC "(" expr ")" | "piecewise" "(" branch { "," branch } ")" | "(" expr ")"
fn atom(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    match number(i) {
        Ok(r) => return Ok(r),
        // A number that is too large is an error of its own, not "expected an expression".
        Err(nom::Err::Failure(e)) => return Err(nom::Err::Failure(e)),
        Err(_) => {}
    }
    if let Ok((j, _)) = punct("(").parse(i) {
        let d = deeper(i, d)?;
        let (k, e) = expr(j, d).map_err(|e| in_context(e, j, "an expression", " after `(`"))?;
        let (k, _) = punct(")").parse(k)?;
        return Ok((k, e));
    }
    let Ok((j, (name, s, e))) = ident(i) else {
        return fail(PErr::expected(i, "an expression"));
    };
    let call = punct("(").parse(j).ok();
    match (name.as_str(), call) {
        ("pi", None) => Ok((j, Expr::Pi)),
        ("piecewise", Some((k, _))) => piecewise(k, deeper(i, d)?),
        (f, Some((k, _))) if FUNCTION_NAMES.contains(&f) => {
            let d = deeper(i, d)?;
            let (k, arg) = expr(k, d)
                .map_err(|e| in_context(e, k, "an expression", &format!(" after `{f}(`")))?;
            let (k, _) = punct(")").parse(k)?;
            let v = match Func::from_name(f) {
                Some(func) => arg.apply(func),
                None => arg.sqrt(),
            };
            Ok((k, v))
        }
        (f, None) if FUNCTION_NAMES.contains(&f) || f == "piecewise" => fail(PErr {
            kind: PKind::Expected {
                what: "`(`".into(),
                context: format!(" after `{f}`"),
            },
            ..PErr::expected(j, "")
        }),
        (_, Some(_)) if !RESERVED.contains(&name.as_str()) => {
            abort(s, e, PKind::UnknownFunction(name))
        }
        (
            "for" | "and" | "or" | "not" | "true" | "false" | "param" | "vehicle" | "obstacle"
            | "trajectory" | "pi" | "piecewise",
            _,
        ) => fail(PErr::expected(i, "an expression")),
        _ => Ok((j, Expr::Sym(name))),
    }
}

/// The branches of `piecewise(`, after the opening parenthesis.
fn piecewise(i: In<'_>, d: u32) -> PResult<'_, Expr> {
    let mut branches = Vec::new();
    let mut i = i;
    loop {
        let (j, _) = punct("(")
            .parse(i)
            .map_err(|e| in_context(e, i, "a branch `(value, condition)`", ""))?;
        let (j, v) = expr(j, d).map_err(|e| in_context(e, j, "an expression", " after `(`"))?;
        let (j, _) = punct(",")
            .parse(j)
            .map_err(|e| in_context(e, j, "`,`", " after the value of a branch"))?;
        let (j, c) = formula(j, d).map_err(|e| in_context(e, j, "a condition", " after `,`"))?;
        let (j, _) = punct(")").parse(j)?;
        branches.push((v, c));
        match punct(",").parse(j) {
            Ok((k, _)) => i = k,
            Err(_) => {
                let (k, _) = punct(")")
                    .parse(j)
                    .map_err(|e| in_context(e, j, "`,` or `)`", ""))?;
                return Ok((k, Expr::Piecewise(branches)));
            }
        }
    }
}

/// formula = conj { "or" conj }
pub(crate) fn formula(i: In<'_>, d: u32) -> PResult<'_, Formula> {
    let (i, parts) = separated(i, d, "or", conj)?;
    Ok((i, Formula::or(parts)))
}

/// conj = neg { "and" neg }
fn conj(i: In<'_>, d: u32) -> PResult<'_, Formula> {
    let (i, parts) = separated(i, d, "and", neg)?;
    Ok((i, Formula::and(parts)))
}

/// `operand { word operand }`: the operands of a run of the connective `word`, in order.
fn separated<'a>(
    i: In<'a>,
    d: u32,
    word: &'static str,
    operand: fn(In<'a>, u32) -> PResult<'a, Formula>,
) -> PResult<'a, Vec<Formula>> {
    let (mut i, first) = operand(i, d)?;
    let mut parts = vec![first];
    while let Ok((j, _)) = keyword(word).parse(i) {
        let (k, p) = operand(j, d)
            .map_err(|e| in_context(e, j, "a condition", &format!(" after `{word}`")))?;
        parts.push(p);
        i = k;
    }
    Ok((i, parts))
}

/// neg = "not" neg | fatom
fn neg(i: In<'_>, d: u32) -> PResult<'_, Formula> {
    if let Ok((j, _)) = keyword("not").parse(i) {
        let d = deeper(i, d)?;
        let (k, p) = neg(j, d).map_err(|e| in_context(e, j, "a condition", " after `not`"))?;
        return Ok((k, p.not()));
    }
    fatom(i, d)
}

/// fatom = "true" | "false" | expr rel expr { rel expr } | "(" formula ")"
fn fatom(i: In<'_>, d: u32) -> PResult<'_, Formula> {
    if let Ok((j, _)) = keyword("true").parse(i) {
        return Ok((j, Formula::True));
    }
    if let Ok((j, _)) = keyword("false").parse(i) {
        return Ok((j, Formula::False));
    }
    let e1 = match relation_chain(i, d) {
        Ok(r) => return Ok(r),
        Err(nom::Err::Error(e)) => e,
        Err(e) => return Err(e),
    };
    let Ok((j, _)) = punct("(").parse(i) else {
        return fail(e1);
    };
    let d2 = deeper(i, d)?;
    let e2 = match formula(j, d2) {
        Ok((k, p)) => match punct(")").parse(k) {
            Ok((k, _)) => return Ok((k, p)),
            Err(nom::Err::Error(e)) => e,
            Err(e) => return Err(e),
        },
        Err(nom::Err::Error(e)) => e,
        Err(e) => return Err(e),
    };
    fail(if e2.start >= e1.start { e2 } else { e1 })
}

/// A relation operator after blanks.
pub(crate) fn rel_op(i: In<'_>) -> PResult<'_, Rel> {
    // The two-character spellings first: `<=` is not `<` then `=`.
    for r in [Rel::Le, Rel::Ge, Rel::Ne, Rel::Lt, Rel::Gt, Rel::Eq] {
        if let Ok((j, _)) = punct(r.symbol()).parse(i) {
            return Ok((j, r));
        }
    }
    fail(PErr::expected(
        i,
        "a comparison (`<`, `<=`, `=`, `!=`, `>=` or `>`)",
    ))
}

/// expr rel expr { rel expr }: a chain `a < b <= c` is `a < b and b <= c`.
fn relation_chain(i: In<'_>, d: u32) -> PResult<'_, Formula> {
    let (i, first) = expr(i, d)?;
    let (mut i, r) = rel_op(i)?;
    let (j, second) = expr(i, d)
        .map_err(|e| in_context(e, i, "an expression", &format!(" after `{}`", r.symbol())))?;
    let mut parts = vec![Formula::rel(first, r, second.clone())];
    let mut last = second;
    i = j;
    while let Ok((j, r)) = rel_op(i) {
        let (k, next) = expr(j, d)
            .map_err(|e| in_context(e, j, "an expression", &format!(" after `{}`", r.symbol())))?;
        parts.push(Formula::rel(last, r, next.clone()));
        last = next;
        i = k;
    }
    Ok((i, Formula::and(parts)))
}
