//! `corners call`: the JSON call protocol of DESIGN.md for the runtime detectors.
//!
//! One JSON object per input line, `{"fn": NAME, ARG: VALUE, ...}`, gives one compact JSON
//! line out: `{"result":...}` or `{"error":"..."}`. A bad line never ends the stream; blank
//! lines are skipped. Vectors are `[x, y]`, polygons arrays of vectors, counterclockwise.
//!
//! ```
//! let input = br#"{"fn":"definitely_outside","poly":[[0,0],[2,0],[2,2],[0,2]],"s":[1,1],"buff":0.001}"#;
//! let mut out = Vec::new();
//! corners::call::run(&input[..], &mut out).unwrap();
//! assert_eq!(String::from_utf8(out).unwrap(), "{\"result\":false}\n");
//! ```

use corners_detect::{self as d, DetectError, IntervalList, Vect2};
use serde_json::{json, Map, Value};
use std::io::{BufRead, Write};

/// The most conflict intervals one call reports (more are merged, never dropped).
const MAX_INTERVALS: usize = 256;

/// Answers every line of `input` on `output`, one line each, until the input ends.
///
/// Only I/O failures are errors; a malformed or failing call is answered with
/// `{"error":"..."}` and the next line is read.
pub fn run<R: BufRead, W: Write>(input: R, mut output: W) -> std::io::Result<()> {
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let answer = match answer(&line) {
            Ok(result) => json!({ "result": result }),
            Err(e) => json!({ "error": e }),
        };
        writeln!(output, "{answer}")?;
        output.flush()?;
    }
    Ok(())
}

/// The arguments of one call, with the names each function accepts.
struct Args<'a> {
    name: &'a str,
    obj: &'a Map<String, Value>,
}

impl Args<'_> {
    fn get(&self, key: &str) -> Result<&Value, String> {
        self.obj
            .get(key)
            .ok_or_else(|| format!("`{}` needs the argument `{key}`", self.name))
    }

    fn num(&self, key: &str) -> Result<f64, String> {
        self.get(key)?
            .as_f64()
            .ok_or_else(|| format!("argument `{key}` must be a number"))
    }

    fn vect(&self, key: &str) -> Result<Vect2, String> {
        to_vect(self.get(key)?).ok_or_else(|| format!("argument `{key}` must be a vector [x, y]"))
    }

    fn vects(&self, key: &str) -> Result<Vec<Vect2>, String> {
        let err = || format!("argument `{key}` must be an array of vectors [[x, y], ...]");
        self.get(key)?
            .as_array()
            .ok_or_else(err)?
            .iter()
            .map(|v| to_vect(v).ok_or_else(err))
            .collect()
    }

    /// Rejects arguments the function does not take (a misspelt name is a bad call).
    fn only(&self, keys: &[&str]) -> Result<(), String> {
        for k in self.obj.keys() {
            if k != "fn" && !keys.contains(&k.as_str()) {
                return Err(format!(
                    "`{}` takes no argument `{k}` (it takes: {})",
                    self.name,
                    keys.join(" ")
                ));
            }
        }
        Ok(())
    }
}

fn to_vect(v: &Value) -> Option<Vect2> {
    match v.as_array()?.as_slice() {
        [x, y] => Some(Vect2::new(x.as_f64()?, y.as_f64()?)),
        _ => None,
    }
}

fn de(e: DetectError) -> String {
    e.to_string()
}

const ARGS_3D: &[&str] = &[
    "t", "s", "v", "sz", "vz", "poly", "vels", "pmin", "pmax", "vsp", "buff", "f",
];

/// The arguments of `detect_3d` and its relatives, in the paper's order.
struct Args3d {
    t: f64,
    s: Vect2,
    v: Vect2,
    sz: f64,
    vz: f64,
    poly: Vec<Vect2>,
    vels: Vec<Vect2>,
    pmin: f64,
    pmax: f64,
    vsp: f64,
    buff: f64,
    f: f64,
}

fn args_3d(a: &Args<'_>) -> Result<Args3d, String> {
    a.only(ARGS_3D)?;
    Ok(Args3d {
        t: a.num("t")?,
        s: a.vect("s")?,
        v: a.vect("v")?,
        sz: a.num("sz")?,
        vz: a.num("vz")?,
        poly: a.vects("poly")?,
        vels: a.vects("vels")?,
        pmin: a.num("pmin")?,
        pmax: a.num("pmax")?,
        vsp: a.num("vsp")?,
        buff: a.num("buff")?,
        f: a.num("f")?,
    })
}

/// One call: the `result` value, or the `error` message.
fn answer(line: &str) -> Result<Value, String> {
    let value: Value = serde_json::from_str(line).map_err(|e| format!("invalid JSON: {e}"))?;
    let obj = value
        .as_object()
        .ok_or_else(|| "a call must be a JSON object".to_string())?;
    let name = obj
        .get("fn")
        .ok_or_else(|| "a call needs \"fn\"".to_string())?
        .as_str()
        .ok_or_else(|| "\"fn\" must be a string".to_string())?;
    let a = Args { name, obj };
    let b = |r: Result<bool, DetectError>| r.map(Value::Bool).map_err(de);
    match name {
        "quad_min_le_d" => {
            a.only(&["a", "b", "c", "bound"])?;
            b(d::quad_min_le_d(
                a.num("a")?,
                a.num("b")?,
                a.num("c")?,
                a.num("bound")?,
            ))
        }
        "quad_min_box_le_d" => {
            a.only(&["a", "b", "c", "d", "e", "f", "bound"])?;
            b(d::quad_min_box_le_d(
                a.num("a")?,
                a.num("b")?,
                a.num("c")?,
                a.num("d")?,
                a.num("e")?,
                a.num("f")?,
                a.num("bound")?,
            ))
        }
        "near_edge" => {
            a.only(&["pi", "pj", "s", "buff"])?;
            b(d::near_edge(
                a.vect("pi")?,
                a.vect("pj")?,
                a.vect("s")?,
                a.num("buff")?,
            ))
        }
        "definitely_outside" | "definitely_inside" => {
            a.only(&["poly", "s", "buff"])?;
            let (poly, s, buff) = (a.vects("poly")?, a.vect("s")?, a.num("buff")?);
            b(if name == "definitely_outside" {
                d::definitely_outside(&poly, s, buff)
            } else {
                d::definitely_inside(&poly, s, buff)
            })
        }
        "segments_close" => {
            a.only(&["c", "d", "e", "f", "buff"])?;
            b(d::segments_close(
                a.vect("c")?,
                a.vect("d")?,
                a.vect("e")?,
                a.vect("f")?,
                a.num("buff")?,
            ))
        }
        "detect_same_2d" => {
            a.only(&["t", "s", "v", "poly", "vel", "buff"])?;
            b(d::detect_same_2d(
                a.num("t")?,
                a.vect("s")?,
                a.vect("v")?,
                &a.vects("poly")?,
                a.vect("vel")?,
                a.num("buff")?,
            ))
        }
        "edge_detect" => {
            a.only(&["t", "s", "v", "pi", "pj", "vi", "vj", "f"])?;
            b(d::edge_detect(
                a.num("t")?,
                a.vect("s")?,
                a.vect("v")?,
                a.vect("pi")?,
                a.vect("pj")?,
                a.vect("vi")?,
                a.vect("vj")?,
                a.num("f")?,
            ))
        }
        "detect_diff_2d" => {
            a.only(&["t", "s", "v", "poly", "vels", "f", "buff"])?;
            b(d::detect_diff_2d(
                a.num("t")?,
                a.vect("s")?,
                a.vect("v")?,
                &a.vects("poly")?,
                &a.vects("vels")?,
                a.num("f")?,
                a.num("buff")?,
            ))
        }
        "well_formed" => {
            a.only(&["poly", "buff", "kappa"])?;
            b(d::well_formed(
                &a.vects("poly")?,
                a.num("buff")?,
                a.num("kappa")?,
            ))
        }
        "detect_3d" | "detect_exit_3d" => {
            let x = args_3d(&a)?;
            let f = if name == "detect_3d" {
                d::detect_3d
            } else {
                d::detect_exit_3d
            };
            b(f(
                x.t, x.s, x.v, x.sz, x.vz, &x.poly, &x.vels, x.pmin, x.pmax, x.vsp, x.buff, x.f,
            ))
        }
        "conflict_intervals" => {
            let x = args_3d(&a)?;
            let l: IntervalList<MAX_INTERVALS> = d::conflict_intervals(
                x.t, x.s, x.v, x.sz, x.vz, &x.poly, &x.vels, x.pmin, x.pmax, x.vsp, x.buff, x.f,
            )
            .map_err(de)?;
            Ok(Value::Array(
                l.as_slice().iter().map(|i| json!([i.lo, i.hi])).collect(),
            ))
        }
        other => Err(format!("unknown fn `{other}`")),
    }
}
