//! A small S-expression reader for solver models.

/// An s-expression.
#[derive(Debug)]
pub(super) enum Sx {
    Atom(String),
    List(Vec<Sx>),
}

pub(super) fn sx_parse(tokens: &mut std::iter::Peekable<std::vec::IntoIter<String>>) -> Option<Sx> {
    let tok = tokens.next()?;
    if tok == "(" {
        let mut items = Vec::new();
        while tokens.peek().is_some_and(|t| t != ")") {
            items.push(sx_parse(tokens)?);
        }
        tokens.next();
        Some(Sx::List(items))
    } else {
        Some(Sx::Atom(tok))
    }
}

pub(super) fn sx_value(s: &Sx) -> Option<f64> {
    match s {
        Sx::Atom(a) => a.trim_end_matches('?').parse().ok(),
        Sx::List(items) => match items.as_slice() {
            [Sx::Atom(op), x] if op == "-" => Some(-sx_value(x)?),
            [Sx::Atom(op), x, y] if op == "/" => Some(sx_value(x)? / sx_value(y)?),
            [Sx::Atom(op), x, y] if op == "-" => Some(sx_value(x)? - sx_value(y)?),
            _ => None,
        },
    }
}

/// The value of `name` in a `get-value` answer `((xo 1.5) (yo (- 2.0)))`.
pub(super) fn value_of(text: &str, name: &str) -> Option<f64> {
    let spaced = text.replace('(', " ( ").replace(')', " ) ");
    let tokens: Vec<String> = spaced.split_whitespace().map(String::from).collect();
    let mut it = tokens.into_iter().peekable();
    let mut all = Vec::new();
    while it.peek().is_some() {
        all.push(sx_parse(&mut it)?);
    }
    fn find(s: &Sx, name: &str) -> Option<f64> {
        match s {
            Sx::List(items) => match items.as_slice() {
                [Sx::Atom(n), v] if n == name => sx_value(v),
                _ => items.iter().find_map(|i| find(i, name)),
            },
            Sx::Atom(_) => None,
        }
    }
    all.iter().find_map(|s| find(s, name))
}
