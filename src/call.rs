//! `corners call`: the JSON call protocol of DESIGN.md for the runtime detectors.
//!
//! One JSON object per input line, `{"fn": NAME, ARG: VALUE, ...}`, gives one compact JSON
//! line out: `{"result":...}` or `{"error":"..."}`. A bad line (invalid JSON, invalid UTF-8, a
//! failing call) never ends the stream; blank lines are skipped. Vectors are `[x, y]`,
//! polygons arrays of vectors, counterclockwise. `detect_3d`, `detect_diff_2d` and
//! `conflict_intervals` add `"warning"` beside `"result"` when a warping polygon may stop being
//! simple over the look-ahead (the result stays sound). [`FUNCTIONS`] lists every function
//! with its arguments (`corners call --list`).
//!
//! ```
//! let input = br#"{"fn":"definitely_outside","poly":[[0,0],[2,0],[2,2],[0,2]],"s":[1,1],"buff":0.001}"#;
//! let mut out = Vec::new();
//! corners::call::run(&input[..], &mut out).unwrap();
//! assert_eq!(String::from_utf8(out).unwrap(), "{\"result\":false}\n");
//! ```

use corners_detect::{self as d, Defect, DetectError, IntervalList, Polygon3d, Vect2};
use serde_json::{json, Map, Value};
use std::io::{BufRead, Write};

/// The most conflict intervals one call reports (more are merged, never dropped).
const MAX_INTERVALS: usize = 256;

/// Answers every line of `input` on `output`, one line each, until the input ends.
///
/// Only I/O failures are errors; a malformed or failing call (invalid UTF-8 included) is
/// answered with `{"error":"..."}` and the next line is read.
pub fn run<R: BufRead, W: Write>(mut input: R, mut output: W) -> std::io::Result<()> {
    let mut buf = Vec::new();
    let mut number = 0usize;
    loop {
        buf.clear();
        if input.read_until(b'\n', &mut buf)? == 0 {
            return Ok(());
        }
        number += 1;
        let answer = match std::str::from_utf8(&buf) {
            Err(e) => json!({
                "error": format!("line {number} is not valid UTF-8 (byte {})", e.valid_up_to() + 1)
            }),
            Ok(line) if line.trim().is_empty() => continue,
            Ok(line) => match answer(line) {
                Ok(Answer {
                    result,
                    warning: None,
                }) => json!({ "result": result }),
                Ok(Answer {
                    result,
                    warning: Some(w),
                }) => json!({ "result": result, "warning": w }),
                Err(e) => json!({ "error": e }),
            },
        };
        writeln!(output, "{answer}")?;
        output.flush()?;
    }
}

/// One argument of a call: its name, its JSON shape, and its meaning with units.
#[derive(Clone, Copy, Debug)]
pub struct Arg {
    /// The key in the call's object.
    pub name: &'static str,
    /// `number`, `[x, y]` or `[[x, y], ...]`.
    pub shape: &'static str,
    /// What it is, with its unit (any consistent unit system; SI shown).
    pub meaning: &'static str,
}

/// One function of the protocol: its name, what it answers, its arguments in order.
#[derive(Clone, Copy, Debug)]
pub struct Function {
    /// The value of `"fn"`.
    pub name: &'static str,
    /// What `"result"` answers.
    pub result: &'static str,
    /// Its arguments, all required.
    pub args: &'static [Arg],
}

const fn num(name: &'static str, meaning: &'static str) -> Arg {
    Arg {
        name,
        shape: "number",
        meaning,
    }
}

const fn vect(name: &'static str, meaning: &'static str) -> Arg {
    Arg {
        name,
        shape: "[x, y]",
        meaning,
    }
}

const fn vects(name: &'static str, meaning: &'static str) -> Arg {
    Arg {
        name,
        shape: "[[x, y], ...]",
        meaning,
    }
}

const T: Arg = num("t", "look-ahead time T >= 0 (s)");
const S: Arg = vect("s", "the point's position at time 0 (m)");
const V: Arg = vect("v", "the point's velocity (m/s)");
const POLY: Arg = vects(
    "poly",
    "the polygon's vertices at time 0, counterclockwise, at least 3 (m)",
);
const VELS: Arg = vects("vels", "each vertex's velocity, one per vertex (m/s)");
const BUFF: Arg = num("buff", "buffer distance BUFF > 0 (m)");
const F: Arg = num(
    "f",
    "edge fraction F > 0: edge_detect's rectangle extends each edge by F of its half length (1)",
);

const ARGS_3D: &[Arg] = &[
    T,
    S,
    V,
    num("sz", "the point's altitude at time 0 (m)"),
    num("vz", "the point's vertical speed (m/s)"),
    POLY,
    VELS,
    num("pmin", "the polygon's floor at time 0 (m)"),
    num("pmax", "the polygon's ceiling at time 0 (m)"),
    num("vsp", "the floor's and ceiling's vertical speed (m/s)"),
    BUFF,
    F,
];

/// Every function of the protocol, with its arguments: what `corners call --list` prints.
pub const FUNCTIONS: &[Function] = &[
    Function {
        name: "quad_min_le_d",
        result: "bool: is a*t^2 + b*t + c < bound for some t in [0, 1]? (exact)",
        args: &[
            num("a", "coefficient of t^2"),
            num("b", "coefficient of t"),
            num("c", "constant term"),
            num("bound", "the bound D"),
        ],
    },
    Function {
        name: "quad_min_box_le_d",
        result: "bool: is a*r^2 + b*t^2 + c*r*t + d*r + e*t + f < bound for some (r, t) in [0, 1]^2? (exact)",
        args: &[
            num("a", "coefficient of r^2"),
            num("b", "coefficient of t^2"),
            num("c", "coefficient of r*t"),
            num("d", "coefficient of r"),
            num("e", "coefficient of t"),
            num("f", "constant term"),
            num("bound", "the bound D"),
        ],
    },
    Function {
        name: "near_edge",
        result: "bool: is s closer than buff to the segment [pi, pj]? (conservative)",
        args: &[
            vect("pi", "the segment's first end (m)"),
            vect("pj", "the segment's second end (m)"),
            vect("s", "the point (m)"),
            BUFF,
        ],
    },
    Function {
        name: "segments_close",
        result: "bool: do the segments [c, d] and [e, f] come closer than buff? (conservative)",
        args: &[
            vect("c", "the first segment's first end (m)"),
            vect("d", "the first segment's second end (m)"),
            vect("e", "the second segment's first end (m)"),
            vect("f", "the second segment's second end (m)"),
            BUFF,
        ],
    },
    Function {
        name: "definitely_outside",
        result: "bool: is s certainly outside poly, farther than buff from its edges?",
        args: &[POLY, vect("s", "the point (m)"), BUFF],
    },
    Function {
        name: "definitely_inside",
        result: "bool: is s certainly inside poly, farther than buff from its edges?",
        args: &[POLY, vect("s", "the point (m)"), BUFF],
    },
    Function {
        name: "well_formed",
        result: "bool: is poly well formed (Sec. II.J: vertices 2*buff apart, edges buff apart, corners at least kappa, counterclockwise)?",
        args: &[
            POLY,
            BUFF,
            num("kappa", "the sharpest corner allowed, in [0, pi] (rad)"),
        ],
    },
    Function {
        name: "edge_detect",
        result: "bool: may the point s + t*v meet the moving edge [pi + t*vi, pj + t*vj] for some t in [0, T]? (conservative)",
        args: &[
            T,
            S,
            V,
            vect("pi", "the edge's first end at time 0 (m)"),
            vect("pj", "the edge's second end at time 0 (m)"),
            vect("vi", "the first end's velocity (m/s)"),
            vect("vj", "the second end's velocity (m/s)"),
            F,
        ],
    },
    Function {
        name: "detect_same_2d",
        result: "bool: may s + t*v be in poly + t*vel for some t in [0, T]? (conservative)",
        args: &[T, S, V, POLY, vect("vel", "the polygon's velocity (m/s)"), BUFF],
    },
    Function {
        name: "detect_diff_2d",
        result: "bool: may s + t*v be in the warping polygon poly + t*vels for some t in [0, T]? (conservative; \"warning\" if it may stop being simple)",
        args: &[T, S, V, POLY, VELS, F, BUFF],
    },
    Function {
        name: "detect_3d",
        result: "bool: may the point be in the 3D polygon (poly + t*vels, between pmin + t*vsp and pmax + t*vsp) for some t in [0, T]? (conservative; \"warning\" if it may stop being simple)",
        args: ARGS_3D,
    },
    Function {
        name: "detect_exit_3d",
        result: "bool: may the point be outside the keep-in 3D polygon for some t in [0, T]? (conservative)",
        args: ARGS_3D,
    },
    Function {
        name: "conflict_intervals",
        result: "[[t_in, t_out], ...]: the times in [0, T] when the point may be in the 3D polygon (s; conservative; \"warning\" if it may stop being simple)",
        args: ARGS_3D,
    },
];

/// The table of [`FUNCTIONS`] as text: each function, what it answers, and its arguments.
pub fn list() -> String {
    let mut out = String::from(
        "corners call: one JSON object per line, {\"fn\": NAME, ARG: VALUE, ...}; answers {\"result\": ...} or {\"error\": \"...\"}\n",
    );
    for f in FUNCTIONS {
        out.push_str(&format!("\n{}\n  -> {}\n", f.name, f.result));
        for a in f.args {
            out.push_str(&format!("  {:<6} {:<14} {}\n", a.name, a.shape, a.meaning));
        }
    }
    out
}

/// The answer to one call: the result, and a warning that does not change it.
struct Answer {
    result: Value,
    warning: Option<String>,
}

impl From<Value> for Answer {
    fn from(result: Value) -> Self {
        Answer {
            result,
            warning: None,
        }
    }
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

    /// Rejects arguments the function does not take (a misspelt name is a bad call) and
    /// reports every missing argument at once.
    fn check(&self, args: &[Arg]) -> Result<(), String> {
        let names: Vec<&str> = args.iter().map(|a| a.name).collect();
        for k in self.obj.keys() {
            if k != "fn" && !names.contains(&k.as_str()) {
                return Err(format!(
                    "`{}` takes no argument `{k}` (it takes: {})",
                    self.name,
                    names.join(" ")
                ));
            }
        }
        let missing: Vec<String> = args
            .iter()
            .filter(|a| !self.obj.contains_key(a.name))
            .map(|a| format!("`{}` ({})", a.name, a.meaning))
            .collect();
        match missing.len() {
            0 => Ok(()),
            1 => Err(format!("`{}` needs the argument {}", self.name, missing[0])),
            _ => Err(format!(
                "`{}` needs the arguments {}",
                self.name,
                missing.join(", ")
            )),
        }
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

/// The warning of a warping polygon's defect.
fn warning(d: Option<Defect>) -> Option<String> {
    d.map(|d| format!("the polygon may stop being simple over the look-ahead ({d}); the result is still sound"))
}

/// One call: the `result` value (and a warning), or the `error` message.
fn answer(line: &str) -> Result<Answer, String> {
    let value: Value = serde_json::from_str(line).map_err(|e| format!("invalid JSON: {e}"))?;
    let obj = value
        .as_object()
        .ok_or_else(|| "a call must be a JSON object".to_string())?;
    let name = obj
        .get("fn")
        .ok_or_else(|| "a call needs \"fn\"".to_string())?
        .as_str()
        .ok_or_else(|| "\"fn\" must be a string".to_string())?;
    let Some(function) = FUNCTIONS.iter().find(|f| f.name == name) else {
        let names: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        return Err(format!(
            "unknown fn `{name}` (the functions: {}; `corners call --list` shows their arguments)",
            names.join(" ")
        ));
    };
    let a = Args { name, obj };
    a.check(function.args)?;
    let b = |r: Result<bool, DetectError>| r.map(|x| Value::Bool(x).into()).map_err(de);
    match name {
        "quad_min_le_d" => b(d::quad_min_le_d(
            a.num("a")?,
            a.num("b")?,
            a.num("c")?,
            a.num("bound")?,
        )),
        "quad_min_box_le_d" => b(d::quad_min_box_le_d(
            a.num("a")?,
            a.num("b")?,
            a.num("c")?,
            a.num("d")?,
            a.num("e")?,
            a.num("f")?,
            a.num("bound")?,
        )),
        "near_edge" => b(d::near_edge(
            a.vect("pi")?,
            a.vect("pj")?,
            a.vect("s")?,
            a.num("buff")?,
        )),
        "definitely_outside" | "definitely_inside" => {
            let (poly, s, buff) = (a.vects("poly")?, a.vect("s")?, a.num("buff")?);
            b(if name == "definitely_outside" {
                d::definitely_outside(&poly, s, buff)
            } else {
                d::definitely_inside(&poly, s, buff)
            })
        }
        "segments_close" => b(d::segments_close(
            a.vect("c")?,
            a.vect("d")?,
            a.vect("e")?,
            a.vect("f")?,
            a.num("buff")?,
        )),
        "detect_same_2d" => b(d::detect_same_2d(
            a.num("t")?,
            a.vect("s")?,
            a.vect("v")?,
            &a.vects("poly")?,
            a.vect("vel")?,
            a.num("buff")?,
        )),
        "edge_detect" => b(d::edge_detect(
            a.num("t")?,
            a.vect("s")?,
            a.vect("v")?,
            a.vect("pi")?,
            a.vect("pj")?,
            a.vect("vi")?,
            a.vect("vj")?,
            a.num("f")?,
        )),
        "detect_diff_2d" => {
            let (t, poly, vels, f) = (a.num("t")?, a.vects("poly")?, a.vects("vels")?, a.num("f")?);
            let hit = d::detect_diff_2d(
                t,
                a.vect("s")?,
                a.vect("v")?,
                &poly,
                &vels,
                f,
                a.num("buff")?,
            )
            .map_err(de)?;
            let defect = d::warping_defect(&poly, &vels, t, f).map_err(de)?;
            Ok(Answer {
                result: Value::Bool(hit),
                warning: warning(defect),
            })
        }
        "well_formed" => b(d::well_formed(
            &a.vects("poly")?,
            a.num("buff")?,
            a.num("kappa")?,
        )),
        "detect_3d" | "detect_exit_3d" | "conflict_intervals" => {
            let x = args_3d(&a)?;
            let p = Polygon3d::new(&x.poly, &x.vels, x.pmin, x.pmax, x.vsp, x.buff, x.f, x.t)
                .map_err(de)?;
            let result = match name {
                "detect_3d" => Value::Bool(p.detect_3d(x.t, x.s, x.v, x.sz, x.vz).map_err(de)?),
                "detect_exit_3d" => {
                    Value::Bool(p.detect_exit_3d(x.t, x.s, x.v, x.sz, x.vz).map_err(de)?)
                }
                _ => {
                    let l: IntervalList<MAX_INTERVALS> = p
                        .conflict_intervals(x.t, x.s, x.v, x.sz, x.vz)
                        .map_err(de)?;
                    Value::Array(l.as_slice().iter().map(|i| json!([i.lo, i.hi])).collect())
                }
            };
            // The warning belongs to the entry detectors, whose "inside" it qualifies.
            let warning = if name == "detect_exit_3d" {
                None
            } else {
                warning(p.warning())
            };
            Ok(Answer { result, warning })
        }
        other => Err(format!(
            "`{other}` is listed but not answered (a bug: please report it)"
        )),
    }
}
