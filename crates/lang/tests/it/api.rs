//! Instantiation, shape vertices and the statement-level API.

use corners_expr::Expr;
use corners_lang::shape::vertices;
use corners_lang::{parse, parse_expr, Shape, SpecError};

/// The example `name` of `examples/`.
fn example(name: &str) -> corners_lang::Spec {
    let path = format!(
        "{}/../../examples/{name}.corners",
        env!("CARGO_MANIFEST_DIR")
    );
    let src = std::fs::read_to_string(&path).expect("example");
    parse(&src, &format!("examples/{name}.corners")).unwrap_or_else(|e| panic!("{e}"))
}

/// `(name, value)` pairs from `NAME=VALUE` texts.
fn sets(items: &[&str]) -> Vec<(String, Expr)> {
    items
        .iter()
        .map(|s| {
            let (n, v) = s.split_once('=').expect("NAME=VALUE");
            (n.to_string(), parse_expr(v).expect("value"))
        })
        .collect()
}

#[test]
fn symbolic_acasx_instantiates_to_the_numeric_one() {
    let sym = example("acasx_symbolic");
    let inst = sym
        .instantiate(&sets(&["c=1/4", "b=2", "w=2", "h=1"]))
        .expect("instantiate");
    assert!(inst.params.is_empty());
    assert_eq!(
        inst.without_provenance(),
        example("acasx").without_provenance()
    );
}

#[test]
fn violated_assumption_is_named() {
    let sym = example("acasx_symbolic");
    let err = sym.instantiate(&sets(&["c=-1"])).unwrap_err();
    assert!(matches!(err, SpecError::Violates { .. }));
    let text = err.to_string();
    assert!(
        text.starts_with("error: c = -1 violates the assumption c > 0 (line 3)"),
        "{text}"
    );
    assert!(
        text.contains("--> examples/acasx_symbolic.corners:3:7"),
        "{text}"
    );
}

#[test]
fn bad_sets_are_rejected() {
    let sym = example("acasx_symbolic");
    assert!(matches!(
        sym.instantiate(&sets(&["q=1"])),
        Err(SpecError::UnknownSet { .. })
    ));
    assert!(matches!(
        sym.instantiate(&sets(&["c=1", "c=2"])),
        Err(SpecError::SetTwice { .. })
    ));
    assert!(matches!(
        sym.instantiate(&sets(&["c=b", "b=1"])),
        Err(SpecError::BadSetValue { .. })
    ));
    // A value that makes a size zero is caught by the re-check.
    assert!(matches!(
        sym.instantiate(&sets(&["w=0"])),
        Err(SpecError::Violates { .. })
    ));
}

#[test]
fn residual_assumptions_move_to_remaining_parameters() {
    let sym = example("dubins_symbolic");
    let inst = sym.instantiate(&sets(&["p=3"])).expect("instantiate");
    let names: Vec<&str> = inst.params.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["R", "theta", "b", "w", "h"]);
    let printed = inst.to_string();
    let back = parse(&printed, "inst").unwrap_or_else(|e| panic!("{printed}\n{e}"));
    assert_eq!(back.without_provenance(), inst.without_provenance());
    // `p < R*cos(theta)` with p = 3 now constrains theta, the last parameter it mentions.
    assert!(
        printed.contains("param theta > 0, theta < pi/2, "),
        "{printed}"
    );
    let bad = inst.instantiate(&sets(&["b=4"])).unwrap_err();
    assert!(
        bad.to_string()
            .contains("b = 4 violates the assumption b < 3"),
        "{bad}"
    );
}

#[test]
fn hexagon_vertices_are_exact_and_counterclockwise() {
    let r = Expr::sym("r");
    let v = vertices(&Shape::Regular { n: 6, r: r.clone() });
    assert_eq!(v.len(), 6);
    assert_eq!(v[0], (r.clone(), Expr::zero()));
    assert_eq!(
        v[1],
        (
            r.clone() * Expr::rat(1, 2),
            r.clone() * Expr::int(3).sqrt() * Expr::rat(1, 2)
        )
    );
    assert_eq!(v[3], (-r.clone(), Expr::zero()));
    let sq = vertices(&Shape::Regular {
        n: 4,
        r: Expr::one(),
    });
    assert_eq!(sq[1], (Expr::zero(), Expr::one()));
    let rect = vertices(&Shape::Rectangle {
        w: Expr::int(4),
        h: Expr::int(2),
    });
    assert_eq!(
        rect,
        vec![
            (Expr::int(2), Expr::int(-1)),
            (Expr::int(2), Expr::int(1)),
            (Expr::int(-2), Expr::int(1)),
            (Expr::int(-2), Expr::int(-1))
        ]
    );
    // A heptagon has no radical form: its vertices are numerically on the circle, CCW.
    let hept = vertices(&Shape::Regular {
        n: 7,
        r: Expr::int(2),
    });
    let empty: [(&str, f64); 0] = [];
    for (k, (x, y)) in hept.iter().enumerate() {
        let a = 2.0 * std::f64::consts::PI * k as f64 / 7.0;
        assert!((x.eval(&empty).unwrap() - 2.0 * a.cos()).abs() < 1e-12);
        assert!((y.eval(&empty).unwrap() - 2.0 * a.sin()).abs() < 1e-12);
    }
}

#[test]
fn clockwise_polygons_are_reversed() {
    let spec = example("asymmetric");
    let v = vertices(&spec.vehicle);
    let Shape::Polygon(written) = &spec.vehicle else {
        panic!("polygon")
    };
    let mut rev = written.clone();
    rev.reverse();
    assert_eq!(v, rev);
    let empty: [(&str, f64); 0] = [];
    let area: f64 = (0..v.len())
        .map(|i| {
            let (a, b) = (&v[i], &v[(i + 1) % v.len()]);
            a.0.eval(&empty).unwrap() * b.1.eval(&empty).unwrap()
                - b.0.eval(&empty).unwrap() * a.1.eval(&empty).unwrap()
        })
        .sum();
    assert!(area > 0.0);
}

#[test]
fn fuzz_regressions_finish_quickly() {
    // Inputs the fuzzer found slow (sign determination under assumptions): each must give an
    // answer, either way, in well under the fuzzer's 10 s (debug build included).
    let dir = format!("{}/tests/fuzz_regressions", env!("CARGO_MANIFEST_DIR"));
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("fuzz_regressions") {
        let path = entry.expect("entry").path();
        let Ok(src) = std::fs::read_to_string(&path) else {
            continue;
        };
        let start = std::time::Instant::now();
        let result = parse(&src, "fuzz.corners");
        if let Ok(spec) = &result {
            let again = parse(&spec.to_string(), "again")
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert_eq!(again.without_provenance(), spec.without_provenance());
        }
        assert!(
            start.elapsed().as_secs() < 5,
            "{}: {:?}",
            path.display(),
            start.elapsed()
        );
        n += 1;
    }
    assert!(n >= 1);
}

#[test]
fn a_piece_over_the_whole_line_prints_and_parses_back() {
    let src = "vehicle rectangle(2, 1)\ntrajectory\n    y = x^2/4 for true\n";
    let spec = parse(src, "line.corners").expect("`for true` is the whole line");
    let piece = &spec.pieces[0];
    assert!(piece.lo.is_none() && piece.hi.is_none());
    let printed = spec.to_string();
    assert!(printed.contains("for true"), "{printed}");
    let again = parse(&printed, "printed.corners").expect("the normal form parses back");
    assert_eq!(again.without_provenance(), spec.without_provenance());
    // A piece may overlap one that covers everything: the region is the union.
    let two = "vehicle rectangle(2, 1)\ntrajectory\n    y = x for true\n    y = 1 for x >= 0\n";
    assert_eq!(
        parse(two, "two.corners")
            .expect("overlap is a union")
            .pieces
            .len(),
        2
    );
}

#[test]
fn pieces_that_share_an_endpoint_or_overlap_are_accepted() {
    // The paper's Figure 1 (Eq. 2) with closed intervals sharing x = 5, numeric and through a
    // parameter set to a number (issue 15, item 2).
    let figure1 = "vehicle rectangle(2, 1)\ntrajectory\n    y = -2*x for 0 <= x <= 5\n    y = x - 15 for 5 <= x\n";
    assert_eq!(
        parse(figure1, "f.corners")
            .expect("shared endpoint")
            .pieces
            .len(),
        2
    );
    let symbolic = "param a > 0\nvehicle rectangle(2, 1)\ntrajectory\n    y = x for 0 <= x <= a\n    y = 2 for 1 < x <= 3\n";
    let spec = parse(symbolic, "s.corners").expect("symbolic overlap");
    let set = spec
        .instantiate(&[("a".into(), corners_lang::parse_expr("2").unwrap())])
        .expect("the same overlap with a = 2");
    assert_eq!(set.pieces.len(), 2);
}

#[test]
fn a_byte_order_mark_is_not_text() {
    let src = "\u{feff}vehicle rectangle(2, 1)\ntrajectory\n    y = x for 0 <= x <= 1\n";
    let spec = parse(src, "bom.corners").expect("a BOM at the start is skipped");
    assert_eq!(spec.pieces[0].span.line, 3);
}

#[test]
fn setting_a_parameter_of_a_spec_without_any_says_so() {
    let spec = parse(
        "vehicle rectangle(2, 1)\ntrajectory\n    y = x for 0 <= x <= 1\n",
        "t.corners",
    )
    .unwrap();
    let err = spec
        .instantiate(&[("a".into(), corners_lang::parse_expr("1").unwrap())])
        .unwrap_err()
        .to_string();
    assert!(err.contains("the spec declares no parameters"), "{err}");
    assert!(!err.contains("(declared: )"), "{err}");
}

#[test]
fn numbers_beyond_f64_get_errors_about_their_size() {
    let piece = |f: &str| {
        let src = format!("vehicle rectangle(2, 1)\ntrajectory\n    y = {f} for 0 <= x <= 1\n");
        parse(&src, "big.corners").unwrap_err().to_string()
    };
    let digits = format!("{}*x", "7".repeat(500));
    for f in [digits.as_str(), "1e99999*x"] {
        let err = piece(f);
        assert!(
            err.contains("more than 400 significant digits"),
            "{f}: {err}"
        );
        assert!(!err.contains("expected an expression"), "{f}: {err}");
    }
    let err = piece("1e309*x");
    assert!(
        err.contains("the value 1e309 is beyond the range of f64"),
        "{err}"
    );
    assert!(err.contains("--> big.corners:3:5"), "{err}");
}

/// One table of exact trigonometric values: `cos(2*pi/5)` typed in a spec is the exact value
/// that `regular(5, R)` gives its vertex, not an unevaluated `cos`.
#[test]
fn typed_trigonometry_and_regular_vertices_share_one_table() {
    let spec = parse(
        "vehicle polygon((cos(2*pi/5), sin(2*pi/5)), (cos(4*pi/5), sin(4*pi/5)), (1, 0))\n\
         trajectory\n    y = 0 for 0 <= x <= 1\n",
        "<test>",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let Shape::Polygon(typed) = &spec.vehicle else {
        panic!("a polygon: {:?}", spec.vehicle);
    };
    let regular = vertices(&Shape::Regular {
        n: 5,
        r: Expr::int(1),
    });
    assert_eq!(typed[0], regular[1]);
    assert_eq!(typed[1], regular[2]);
    assert_eq!(typed[0].0.to_string(), "sqrt(5)/4 - 1/4");
    assert_eq!(typed[1].1.to_string(), "sqrt(2)*sqrt(5 - sqrt(5))/4");
    // Through `parse_expr` too, and with a radius.
    let r5 = vertices(&Shape::Regular {
        n: 10,
        r: Expr::int(3),
    });
    assert_eq!(parse_expr("3*cos(2*pi/10)").expect("expr"), r5[1].0);
    assert_eq!(parse_expr("3*sin(-2*pi/10)").expect("expr"), r5[9].1);
}

/// Mirror-image vertices of a regular polygon share their coordinates syntactically (the
/// angle is reduced to the first quadrant), so exact ties between them need no algebra.
#[test]
fn regular_vertices_reflect_exactly() {
    for n in [7u32, 9, 20, 100, 1000] {
        let v = vertices(&Shape::Regular { n, r: Expr::int(1) });
        for k in 1..n as usize {
            let (x, y) = (&v[k].0, &v[k].1);
            assert_eq!(v[n as usize - k], (x.clone(), -y.clone()), "n {n} k {k}");
            let angle = 2.0 * std::f64::consts::PI * k as f64 / f64::from(n);
            let value = |e: &Expr| e.eval(&[("", 0.0)]).expect("value");
            assert!((value(x) - angle.cos()).abs() < 1e-14, "n {n} k {k}: {x}");
            assert!((value(y) - angle.sin()).abs() < 1e-14, "n {n} k {k}: {y}");
        }
    }
}

/// The errors of the statement and condition parsers name the word they follow.
#[test]
fn errors_after_connectives_and_shapes_name_them() {
    let err = |src: &str| parse(src, "e.corners").unwrap_err().to_string();
    let traj = "trajectory\n    y = x for 0 <= x <= 1\n";
    for word in ["or", "and"] {
        let src = format!(
            "vehicle rectangle(1, 1)\ntrajectory\n    y = piecewise((x, x > 0 {word} *), (0, true)) for 0 <= x <= 1\n"
        );
        let e = err(&src);
        assert!(e.contains(&format!("after `{word}`")), "{word}: {e}");
    }
    for what in ["vehicle", "obstacle"] {
        let e = err(&format!("{what} rectangle(1, 1) x\n{traj}"));
        assert!(
            e.contains(&format!("after the {what}'s shape")),
            "{what}: {e}"
        );
    }
    for (number, what) in [
        ("1.", "expected digits after the decimal point"),
        ("1e+", "expected the digits of an exponent"),
    ] {
        let e = err(&format!(
            "vehicle rectangle(1, 1)\ntrajectory\n    y = {number} for 0 <= x <= 1\n"
        ));
        assert!(e.contains(what) && e.contains(":3:9"), "{number}: {e}");
    }
    let e = err(&format!(
        "vehicle rectangle(1, 1)\nobstacle point\nobstacle point\n{traj}"
    ));
    assert!(e.contains("obstacle") && e.contains("line 2"), "{e}");
}
