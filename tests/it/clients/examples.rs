//! The examples (`examples/*.corners`), each read and generated once per test binary through
//! the CLI's own loader (`corners::load::load`), shared by the export snapshots and the client
//! suites; and the admissible parameter points at which the clients evaluate the symbolic ones.

use corners::expr::Expr;
use corners::lang::Spec;
use corners::load::Loaded;
use corners::region::witness::Pool;
use std::path::PathBuf;
use std::sync::OnceLock;

/// One example: its spec, and what `corners region` makes of it (the loaded region, or the
/// CLI's error message).
pub struct Example {
    /// The file stem, `figure1` for `examples/figure1.corners`.
    pub name: String,
    /// The path as the CLI is given it from the repository root, `examples/figure1.corners`.
    pub path: PathBuf,
    /// The parsed spec (uninstantiated).
    pub spec: Spec,
    /// `corners::load::load(path, &[])`: the spec with its generated region, or the error text.
    pub loaded: Result<Loaded, String>,
}

/// Every example, sorted by name, generated once (in parallel: the symbolic hexagon alone takes
/// half a minute in the dev profile).
pub fn all() -> &'static [Example] {
    static ALL: OnceLock<Vec<Example>> = OnceLock::new();
    ALL.get_or_init(|| {
        // Integration tests run in the package root, so relative paths are the CLI's.
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        assert_eq!(
            std::env::current_dir().ok().as_deref(),
            Some(root.as_path()),
            "the tests run in the package root"
        );
        let mut names: Vec<String> = std::fs::read_dir(root.join("examples"))
            .expect("examples/ exists")
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "corners"))
            .filter_map(|p| Some(p.file_stem()?.to_string_lossy().into_owned()))
            .collect();
        names.sort();
        std::thread::scope(|s| {
            let workers: Vec<_> = names
                .iter()
                .map(|name| s.spawn(move || load(name)))
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().expect("an example loads without panicking"))
                .collect()
        })
    })
}

fn load(name: &str) -> Example {
    let path = PathBuf::from(format!("examples/{name}.corners"));
    let spec = corners::load::read_spec(&path, &[])
        .unwrap_or_else(|e| panic!("example {name} does not parse: {e}"));
    let started = std::time::Instant::now();
    let loaded = corners::load::load(&path, &[]);
    eprintln!(
        "clients: example {name} generated in {:.1}s{}",
        started.elapsed().as_secs_f64(),
        if loaded.is_err() { " (an error)" } else { "" }
    );
    Example {
        name: name.to_string(),
        path,
        spec,
        loaded,
    }
}

/// Parameter values by name, in declaration order.
pub type Values = Vec<(String, f64)>;

/// Whether a parameter point is wanted.
pub type Accept<'a> = dyn FnMut(&[(String, f64)]) -> bool + 'a;

/// Up to `count` admissible parameter points of `spec` (every declared assumption holds),
/// drawn by the generator's own sampler (`region::witness::Pool`, a fixed seed) and taken
/// spread over its pool, that `accept` likes; values in declaration order.
pub fn parameter_points(spec: &Spec, count: usize, accept: &mut Accept<'_>) -> Vec<Values> {
    let pool = Pool::sample(&spec.params);
    assert!(
        !pool.points.is_empty(),
        "no admissible parameter point of {:?}",
        spec.origin.file
    );
    let n = pool.points.len();
    let mut out = Vec::new();
    // Every 97th point, from several starts: spread over the pool, deterministic.
    for k in (0..n).map(|i| (i * 97) % n) {
        if out.len() >= count {
            break;
        }
        let values: Values = pool
            .names
            .iter()
            .cloned()
            .zip(pool.points[k].iter().copied())
            .collect();
        let env: Vec<(&str, f64)> = values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        for p in &spec.params {
            for a in &p.assumptions {
                assert!(
                    a.eval(env.as_slice()).unwrap_or(false),
                    "the sampled point {values:?} breaks the assumption {a}"
                );
            }
        }
        if accept(&values) {
            out.push(values);
        }
    }
    out
}

/// `spec` instantiated at `values`, each given as an exact decimal of 6 significant digits
/// (returned with the spec: the values actually set).
pub fn instantiate(spec: &Spec, values: &[(String, f64)]) -> Option<(Spec, Vec<(String, f64)>)> {
    let mut sets = Vec::new();
    let mut used = Vec::new();
    for (n, v) in values {
        let text = format!("{v:.5e}");
        let (m, e) = text.split_once('e')?;
        let value: f64 = text.parse().ok()?;
        let expr = corners::lang::parse_expr(&format!("{m}*10^({e})")).ok()?;
        sets.push((n.clone(), expr));
        used.push((n.clone(), value));
    }
    let spec = spec.instantiate(&sets).ok()?;
    Some((spec, used))
}

/// The `f64` of an expression of the parameters `env`, if finite.
pub fn value(e: &Expr, env: &[(&str, f64)]) -> Option<f64> {
    e.eval(env).ok().filter(|v| v.is_finite())
}
