//! Source consistency of the README (rust-analyzer's habit): its opening commands are the ones
//! CI runs, and its CLI synopsis names exactly the options and formats that clap's help of the
//! real binary lists, so neither can drift from the other.

use std::collections::BTreeSet;
use std::process::Command;

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).expect("README.md")
}

/// The code blocks of `text`, in order.
fn code_blocks(text: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut cur: Option<String> = None;
    for line in text.lines() {
        if line.starts_with("```") {
            match cur.take() {
                Some(b) => blocks.push(b),
                None => cur = Some(String::new()),
            }
        } else if let Some(b) = cur.as_mut() {
            b.push_str(line);
            b.push('\n');
        }
    }
    blocks
}

/// The options (`--name`, `-o`) named in `text`.
fn options(text: &str) -> BTreeSet<String> {
    text.split(|c: char| c.is_whitespace() || "[]|=.,()`".contains(c))
        .filter(|w| w.starts_with('-') && w.len() > 1 && w.chars().nth(1) != Some(' '))
        .filter(|w| {
            w.chars()
                .skip_while(|c| *c == '-')
                .all(|c| c.is_ascii_lowercase() || c == '-')
        })
        .filter(|w| !w.trim_start_matches('-').is_empty())
        .map(str::to_string)
        .collect()
}

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_corners"))
        .args(args)
        .output()
        .expect("the corners binary runs");
    assert!(out.status.success(), "corners {args:?} failed");
    String::from_utf8(out.stdout).expect("UTF-8 help")
}

#[test]
fn the_first_two_commands_are_the_main_job_and_the_ci_test_command() {
    let blocks = code_blocks(&readme());
    let commands: Vec<&str> = blocks[0]
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(
        commands.len(),
        2,
        "the README opens with two commands: {commands:?}"
    );
    assert!(commands[0].starts_with("cargo run --release -- "));
    let ci =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/.ci/run")).expect(".ci/run");
    assert!(
        ci.lines().any(|l| l.trim() == commands[1]),
        ".ci/run must run the README's test command `{}` exactly",
        commands[1]
    );
}

#[test]
fn the_cli_synopsis_matches_the_binarys_help() {
    let text = readme();
    let cli = &text[text.find("## The CLI").expect("a CLI section")..];
    let synopsis = &code_blocks(cli)[0];
    let top = help(&["--help"]);
    let commands: BTreeSet<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect();
    let listed: BTreeSet<String> = synopsis
        .lines()
        .filter_map(|l| l.strip_prefix("corners "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    assert_eq!(
        listed, commands,
        "README synopsis commands vs `corners --help`"
    );
    for line in synopsis.lines().filter_map(|l| l.strip_prefix("corners ")) {
        let sub = line.split_whitespace().next().expect("a subcommand");
        let line = line.split('#').next().unwrap_or("");
        let h = help(&[sub, "--help"]);
        // Each option line of clap's help, as its aliases (`-o, --output <FILE>`: -o, --output).
        let groups: Vec<BTreeSet<String>> = h
            .lines()
            .filter(|l| l.trim_start().starts_with('-'))
            .map(|l| options(l.split('<').next().unwrap_or("")))
            .filter(|g| !g.is_empty() && !g.contains("--help"))
            .collect();
        let got = options(line);
        for g in &groups {
            assert!(
                !got.is_disjoint(g),
                "the README synopsis of `corners {sub}` lacks {g:?} (`corners {sub} --help`)"
            );
        }
        for o in &got {
            assert!(
                groups.iter().any(|g| g.contains(o)),
                "the README synopsis of `corners {sub}` names {o}, which `corners {sub} --help` does not"
            );
        }
        if sub == "region" {
            let formats: BTreeSet<String> = h
                .lines()
                .filter_map(|l| l.trim().strip_prefix("- "))
                .filter_map(|l| l.split(':').next().map(str::to_string))
                .collect();
            let written = line
                .split("--format ")
                .nth(1)
                .and_then(|r| r.split(']').next())
                .expect("the --format values");
            let written: BTreeSet<String> = written.split('|').map(str::to_string).collect();
            assert_eq!(written, formats, "README --format values vs clap's");
        }
    }
}

#[test]
fn the_build_script_snippet_is_the_codegen_crates_compiled_doctest() {
    let text = readme();
    let at = text
        .find("// fn main() of build.rs:")
        .expect("the README's build.rs snippet");
    let snippet = &text[at..text[at..].find("```").map(|e| at + e).expect("its end")];
    let docs = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/crates/codegen/src/lib.rs"
    ))
    .expect("crates/codegen/src/lib.rs");
    let doctest: String = docs
        .lines()
        .filter_map(|l| l.strip_prefix("//! "))
        .collect::<Vec<_>>()
        .join("\n");
    for line in snippet.lines().filter(|l| !l.trim().is_empty()) {
        assert!(
            doctest.contains(line),
            "the README's build.rs line `{line}` is not in corners-codegen's doctest"
        );
    }
}

#[test]
fn the_codegen_crate_needs_no_cli_plotting_or_font_crates() {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree",
            "-p",
            "corners-codegen",
            "-e",
            "normal",
            "--prefix",
            "none",
            "--offline",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    for heavy in ["clap", "plotters", "ttf-noto-sans", "png", "ab_glyph"] {
        assert!(
            !tree
                .lines()
                .any(|l| l.split_whitespace().next() == Some(heavy)),
            "corners-codegen pulls in {heavy}"
        );
    }
    assert!(tree.contains("corners-region"), "the tree was read: {tree}");
}
