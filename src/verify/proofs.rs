//! Proof output for the SMT-decided (numeric polynomial and radical) cases: `corners verify
//! SPEC --proofs DIR` writes every query of [`super::smt_queries`] as `DIR/NAME.smt2`, runs z3
//! on it with `(set-option :produce-proofs true)` and, when the answer is `unsat`, writes z3's
//! proof term (`(get-proof)`) to `DIR/NAME.proof`; `DIR/index.tsv` lists query file, direction,
//! case, solver, verdict and proof file, one query a line.
//!
//! What a checker needs (nothing here checks a proof): the proof is z3's native proof term,
//! whose leaves are `(asserted F)` for the formulas of the `.smt2` file and whose inner steps
//! are z3's rules (`mp`, `unit-resolution`, `monotonicity`, `rewrite`, `th-lemma arith farkas
//! c1 c2 ...`, ...). An independent checker must re-derive each `rewrite` step and each
//! theory lemma (a Farkas combination with the listed coefficients for linear arithmetic;
//! nonlinear lemmas of z3's `nlsat` have no certificate in this format), as the z3
//! reconstructions of Isabelle/HOL (`smt` method) or Lean's `lean-smt` do for the rules they
//! support. The query runs with z3's default `(check-sat)` (the tactics `corners verify`
//! uses, `nlsat`/`nlqsat`, produce no proofs), so a query that z3 proves only with those
//! tactics is listed `unknown` with no proof. A completeness query is written as its
//! quantifier-free witness query where it has one (`witness.rs`: its `unsat`, with the
//! intermediate value argument of that module, implies the quantified query's).

use super::solver::{on_path, run_limited, z3_command};
use super::*;

/// The Python driver of the `z3` module with proofs on (argv: file, timeout ms): prints the
/// answer, then the proof of an `unsat` one.
const Z3_PROOF_PY: &str = r#"
import sys, z3
z3.set_param(proof=True)
s = z3.Solver()
s.set(timeout=int(sys.argv[2]))
s.from_file(sys.argv[1])
r = s.check()
print(r)
if r == z3.unsat:
    print(s.proof().sexpr())
"#;

/// One line of the index: a query and what became of it.
#[derive(Clone, Debug, PartialEq)]
pub struct ProofEntry {
    /// The query's file name in the directory (`soundness-01.smt2`).
    pub query: String,
    /// Which half it checks.
    pub kind: QueryKind,
    /// The case (cell) it covers.
    pub case: String,
    /// The solver that ran it.
    pub solver: &'static str,
    /// `unsat` (proved, with a proof), `sat`, `unknown`, `timeout` or the solver's error.
    pub verdict: String,
    /// The proof's file name, when the query is `unsat`.
    pub proof: Option<String>,
}

/// The query text with proofs on: `produce-proofs` for `produce-models`, `(get-proof)` after
/// `(check-sat)` and no `(get-value ...)`.
fn with_proofs(smt2: &str) -> String {
    let mut out = String::with_capacity(smt2.len() + 32);
    for line in smt2.lines() {
        if line.starts_with("(get-value ") {
            continue;
        }
        if line.trim() == "(set-option :produce-models true)" {
            out.push_str("(set-option :produce-proofs true)\n");
            continue;
        }
        out.push_str(line);
        out.push('\n');
        if line.trim() == "(check-sat)" {
            out.push_str("(get-proof)\n");
        }
    }
    out
}

/// Writes the queries, z3's proofs and the index to `dir` (see the module documentation).
pub fn write_proofs(
    queries: &[SmtQuery],
    dir: &Path,
    timeout: Duration,
) -> Result<Vec<ProofEntry>, VerifyError> {
    let argv = z3_command().ok_or_else(|| {
        VerifyError::Solver("z3 not found: install it (python3 -m pip install z3-solver)".into())
    })?;
    // A completeness query with explicit witnesses is proved by its quantifier-free witness
    // query (its `unsat` implies the quantified one's, `witness.rs`), which z3's default
    // solver can prove with a proof term; the quantified one needs `nlqsat`, which gives none.
    let with: Vec<SmtQuery> = queries
        .iter()
        .map(|q| SmtQuery {
            smt2: with_proofs(&q.witness.as_deref().unwrap_or(q).smt2),
            witness: None,
            case: match q.witness {
                Some(_) => format!("{}, by witnesses", q.case),
                None => q.case.clone(),
            },
            ..q.clone()
        })
        .collect();
    let paths = emit(&with, dir)?;
    let io = |e: std::io::Error, p: &Path| VerifyError::Io(format!("{}: {e}", p.display()));
    let ms = timeout.as_millis().clamp(1, u32::MAX as u128).to_string();
    let secs = timeout
        .as_secs()
        .clamp(1, u32::MAX as u64 / 1000)
        .to_string();
    let mut entries = Vec::with_capacity(queries.len());
    for (q, path) in with.iter().zip(&paths) {
        let cmd = if argv.len() == 1 {
            let mut c = Command::new(&argv[0]);
            c.arg("-smt2").arg(format!("-T:{secs}")).arg(path);
            c
        } else {
            let python = on_path("python3").unwrap_or_else(|| "python3".into());
            let mut c = Command::new(python);
            c.args(["-c", Z3_PROOF_PY]).arg(path).arg(&ms);
            c
        };
        let out = run_limited(cmd, timeout + Duration::from_secs(1))?;
        let (verdict, proof) = match out {
            None => ("timeout".to_string(), None),
            Some(text) => {
                let (first, rest) = text.trim_start().split_once('\n').unwrap_or((&text, ""));
                let first = first.trim();
                if first == "unsat" && rest.contains("(asserted ") {
                    ("unsat".to_string(), Some(rest.trim().to_string()))
                } else if ["sat", "unknown", "unsat", "timeout"].contains(&first) {
                    (first.to_string(), None)
                } else {
                    (
                        format!("error: {}", text.trim().replace(['\n', '\t'], " ")),
                        None,
                    )
                }
            }
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let proof = match proof {
            Some(text) => {
                let file = name.replace(".smt2", ".proof");
                let p = dir.join(&file);
                std::fs::write(&p, text + "\n").map_err(|e| io(e, &p))?;
                Some(file)
            }
            None => None,
        };
        entries.push(ProofEntry {
            query: name,
            kind: q.kind,
            case: q.case.clone(),
            solver: "z3",
            verdict,
            proof,
        });
    }
    let mut index = String::from("query\tdirection\tcase\tsolver\tverdict\tproof\n");
    for e in &entries {
        index += &format!(
            "{}\t{}\t{}\t{}\t{}\t{}\n",
            e.query,
            e.kind.name(),
            e.case.replace(['\t', '\n'], " "),
            e.solver,
            e.verdict,
            e.proof.as_deref().unwrap_or("-")
        );
    }
    let p = dir.join("index.tsv");
    std::fs::write(&p, index).map_err(|e| io(e, &p))?;
    Ok(entries)
}
