//! Fuzz target: `corners_lang::parse` on arbitrary UTF-8; on success, instantiate every
//! parameter with a value its assumptions suggest, print the normal form and parse it back.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(src) = std::str::from_utf8(data) {
        corners_lang_fuzz_check(src);
    }
});

/// The property checked on one input: no panic, errors render, printing round-trips.
fn corners_lang_fuzz_check(src: &str) {
    match corners_lang::parse(src, "fuzz.corners") {
        Err(e) => {
            // Rendering must not panic, and a located error points inside the file.
            let text = e.to_string();
            assert!(text.starts_with("error: "));
            if let Some(loc) = e.loc() {
                assert!(loc.line >= 1 && loc.col >= 1);
                assert!(loc.line as usize <= src.split('\n').count());
            }
        }
        Ok(spec) => {
            let printed = spec.to_string();
            let again = corners_lang::parse(&printed, "printed.corners")
                .unwrap_or_else(|e| panic!("normal form does not parse:\n{printed}\n{e}"));
            assert_eq!(again.without_provenance(), spec.without_provenance(), "normal form differs:\n{printed}");
            // Instantiate each parameter with a few values; errors are fine, panics are not.
            for value in ["1", "1/2", "-1", "0", "pi/3"] {
                let sets: Vec<(String, corners_expr::Expr)> = spec
                    .params
                    .iter()
                    .map(|p| (p.name.clone(), corners_lang::parse_expr(value).expect("literal")))
                    .collect();
                if let Ok(inst) = spec.instantiate(&sets) {
                    let p2 = inst.to_string();
                    let back = corners_lang::parse(&p2, "inst.corners")
                        .unwrap_or_else(|e| panic!("instantiated normal form does not parse:\n{p2}\n{e}"));
                    assert_eq!(back.without_provenance(), inst.without_provenance());
                }
            }
        }
    }
}
