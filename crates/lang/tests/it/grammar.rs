//! Source consistency (rust-analyzer's habit): the grammar file `grammars/corners.ebnf` is the
//! single source of truth for the syntax, so the parser's word lists and limits must say what
//! it says. A keyword added to one and not the other fails here.

use corners_lang::syntax::{FUNCTION_NAMES, MAX_DEPTH, MAX_REGULAR_SIDES, RESERVED};
use std::collections::BTreeSet;

fn grammar() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../grammars/corners.ebnf");
    std::fs::read_to_string(path).expect("grammars/corners.ebnf exists")
}

/// The grammar's lines without their `//` comments, and the comments alone.
fn split_comments(text: &str) -> (String, String) {
    let (mut code, mut comments) = (String::new(), String::new());
    for line in text.lines() {
        match line.find("//") {
            Some(i) => {
                code.push_str(&line[..i]);
                comments.push_str(&line[i + 2..]);
            }
            None => code.push_str(line),
        }
        code.push('\n');
        comments.push('\n');
    }
    (code, comments)
}

/// Every quoted literal of the productions that is a word: `'param'`, `'sqrt'`, ...
fn quoted_words(code: &str) -> BTreeSet<String> {
    code.split('\'')
        .skip(1)
        .step_by(2)
        .filter(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphabetic()))
        .map(str::to_string)
        .collect()
}

/// The words of the production `NAME = ... ;`.
fn production(code: &str, name: &str) -> BTreeSet<String> {
    let start = code
        .lines()
        .position(|l| l.trim_start().starts_with(name) && l.contains('='))
        .unwrap_or_else(|| panic!("no production {name}"));
    let body: String = code.lines().skip(start).collect::<Vec<_>>().join("\n");
    let body = &body[body.find('=').expect("=") + 1..body.find(';').expect(";")];
    quoted_words(body)
}

fn set(words: &[&str]) -> BTreeSet<String> {
    words.iter().map(|w| w.to_string()).collect()
}

#[test]
fn the_function_production_lists_the_parsers_functions() {
    let (code, _) = split_comments(&grammar());
    assert_eq!(production(&code, "FUNC"), set(&FUNCTION_NAMES));
}

#[test]
fn every_keyword_of_the_grammar_is_reserved() {
    // The syntactic productions: the lexical tokens (letters, the exponent's `e`) are not words.
    let text = grammar();
    let syntactic = &text[..text.find("// Lexical tokens").expect("a lexical section")];
    let (code, _) = split_comments(syntactic);
    let reserved: BTreeSet<String> = set(&RESERVED)
        .union(&set(&FUNCTION_NAMES))
        .cloned()
        .collect();
    let keywords = quoted_words(&code);
    let missing: Vec<&String> = keywords.difference(&reserved).collect();
    assert!(
        missing.is_empty(),
        "grammar keywords the parser does not reserve: {missing:?}"
    );
}

#[test]
fn the_reserved_list_of_the_grammar_is_the_parsers() {
    let (_, comments) = split_comments(&grammar());
    let at = comments
        .find("Reserved (never parameter names):")
        .expect("the grammar lists its reserved words");
    let list = &comments[at..];
    let list =
        &list[list.find(':').expect(":") + 1..list.find(", and the FUNC names").expect("list end")];
    let words: BTreeSet<String> = list.split_whitespace().map(str::to_string).collect();
    assert_eq!(words, set(&RESERVED));
}

#[test]
fn the_grammars_limits_are_the_parsers() {
    let (_, comments) = split_comments(&grammar());
    assert!(
        comments.contains(&format!("limited to {MAX_DEPTH} levels")),
        "the grammar must state the nesting limit {MAX_DEPTH}"
    );
    assert!(
        comments.contains(&format!("3 <= N <= {MAX_REGULAR_SIDES}")),
        "the grammar must state regular(N, R)'s bound {MAX_REGULAR_SIDES}"
    );
}
