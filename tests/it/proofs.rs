//! `corners verify SPEC --proofs DIR` (src/verify/proofs.rs): every SMT query written beside
//! z3's proof of it when it is unsat, and an index naming query, direction, case, solver,
//! verdict and proof.

use crate::verify::cli;
use corners::verify::{smt_queries, z3_available};
use std::path::Path;

fn z3() -> bool {
    crate::tools::available("z3", z3_available(), ".ci/verify-deps.sh")
}

fn files(dir: &Path, ext: &str) -> usize {
    std::fs::read_dir(dir)
        .expect("the proof directory")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == ext))
        })
        .count()
}

#[test]
fn figure1_queries_are_written_with_a_proof_of_each_unsat_one() {
    if !z3() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("corners-proofs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.display().to_string();
    let (code, out, err) = cli(&[
        "examples/figure1.corners",
        "--proofs",
        &d,
        "--timeout",
        "10",
    ]);
    assert!(!err.contains("panicked"), "{err}");

    let src = std::fs::read_to_string("examples/figure1.corners").expect("example");
    let spec = corners::lang::parse(&src, "figure1").expect("parses");
    let region = corners::region::generate(&spec).expect("generates");
    let queries = smt_queries(&spec, &region).expect("polynomial");

    let index = std::fs::read_to_string(dir.join("index.tsv")).expect("the index");
    let mut lines = index.lines();
    assert_eq!(
        lines.next(),
        Some("query\tdirection\tcase\tsolver\tverdict\tproof")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split('\t').collect()).collect();
    assert_eq!(rows.len(), queries.len(), "{index}");
    assert_eq!(files(&dir, "smt2"), queries.len(), "one .smt2 per query");
    let mut proofs = 0;
    for (row, q) in rows.iter().zip(&queries) {
        let [file, direction, case, solver, verdict, proof] = row[..] else {
            panic!("six columns: {row:?}");
        };
        assert_eq!(direction, q.kind.name(), "{row:?}");
        match q.witness {
            Some(_) => assert_eq!(case, format!("{}, by witnesses", q.case), "{row:?}"),
            None => assert_eq!(case, q.case, "{row:?}"),
        }
        assert_eq!(solver, "z3");
        let smt2 = std::fs::read_to_string(dir.join(file)).expect("the query file");
        assert!(
            smt2.contains("(set-option :produce-proofs true)") && smt2.contains("(get-proof)"),
            "{file}: {smt2}"
        );
        assert!(!smt2.contains("(get-value"), "{file}");
        // Figure 1's soundness queries are linear in t once xo, yo are fixed, and each
        // completeness cell has a quantifier-free witness query: z3 proves every one.
        assert_eq!(verdict, "unsat", "{row:?}\n{out}");
        if verdict != "unsat" {
            assert_eq!(proof, "-", "{row:?}");
            assert!(
                !dir.join(file.replace(".smt2", ".proof")).exists(),
                "{row:?}"
            );
            continue;
        }
        assert_eq!(proof, file.replace(".smt2", ".proof"), "{row:?}");
        let text = std::fs::read_to_string(dir.join(proof)).expect("the proof file");
        // A proof term of the query's logic whose leaves are its asserted formulas, in the
        // query's variables.
        let logic = smt2
            .lines()
            .find(|l| l.starts_with("(set-logic "))
            .expect("a logic");
        assert!(text.starts_with(&format!("({logic}")), "{proof}: {text}");
        assert!(text.contains("(proof"), "{proof}");
        assert!(text.contains("(asserted "), "{proof}");
        for var in ["xo", "yo"] {
            assert!(text.contains(var), "{proof} does not name {var}");
        }
        proofs += 1;
    }
    assert_eq!(files(&dir, "proof"), proofs, "one proof per unsat query");
    let all = proofs == queries.len();
    assert_eq!(code, if all { 0 } else { 1 }, "{out}{err}");
    if !all {
        assert!(err.contains("not proved: "), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn proofs_of_a_transcendental_spec_are_refused_clearly() {
    let dir = std::env::temp_dir().join(format!("corners-proofs-sin-{}", std::process::id()));
    let d = dir.display().to_string();
    let (code, _, err) = cli(&[
        "examples/transcendental.corners",
        "--set",
        "a=1",
        "--proofs",
        &d,
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.starts_with("error: unsupported for SMT"), "{err}");
    assert!(!dir.exists(), "nothing written");
    // --proofs with --certificate or --emit is a usage error.
    let (code, _, err) = cli(&["examples/figure1.corners", "--proofs", &d, "--certificate"]);
    assert_eq!(code, 2, "{err}");
}
