//! The JSON call protocol of `corners call`, driven through `corners::call::run` on
//! in-memory buffers.

use serde_json::Value;

fn call(input: &str) -> Vec<Value> {
    let mut out = Vec::new();
    corners::call::run(input.as_bytes(), &mut out).unwrap();
    String::from_utf8(out)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn raw(input: &str) -> String {
    let mut out = Vec::new();
    corners::call::run(input.as_bytes(), &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

const SQ: &str = "[[0,0],[2,0],[2,2],[0,2]]";

#[test]
fn the_done_when_example_prints_compact_false() {
    let line = format!(r#"{{"fn":"definitely_outside","poly":{SQ},"s":[1,1],"buff":0.001}}"#);
    assert_eq!(raw(&line), "{\"result\":false}\n");
}

#[test]
fn a_malformed_line_gets_an_error_and_the_next_line_is_answered() {
    let input = format!(
        "{{\"fn\":\"definitely_outside\",\"poly\":\n\n{{\"fn\":\"definitely_outside\",\"poly\":{SQ},\"s\":[3,1],\"buff\":0.001}}\n"
    );
    let out = call(&input);
    assert_eq!(out.len(), 2, "blank lines are skipped: {out:?}");
    assert!(out[0]["error"].as_str().unwrap().contains("invalid JSON"));
    assert_eq!(out[1], serde_json::json!({"result": true}));
}

#[test]
fn every_fn_of_the_table_answers() {
    let lines = [
        (r#"{"fn":"quad_min_le_d","a":1,"b":-1,"c":0.25,"bound":0.01}"#.to_string(), "true"),
        (r#"{"fn":"quad_min_box_le_d","a":1,"b":1,"c":0,"d":-1,"e":-1,"f":0.5,"bound":0}"#.to_string(), "false"),
        (r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1,0.05],"buff":0.1}"#.to_string(), "true"),
        (format!(r#"{{"fn":"definitely_inside","poly":{SQ},"s":[1,1],"buff":0.001}}"#), "true"),
        (r#"{"fn":"segments_close","c":[0,0],"d":[1,1],"e":[0,1],"f":[1,0],"buff":0.001}"#.to_string(), "true"),
        (format!(r#"{{"fn":"detect_same_2d","t":10,"s":[-5,1],"v":[1,0],"poly":{SQ},"vel":[0,0],"buff":0.01}}"#), "true"),
        (r#"{"fn":"edge_detect","t":5,"s":[1,3],"v":[0,0],"pi":[0,0],"pj":[2,0],"vi":[0,1],"vj":[0,1],"f":0.001}"#.to_string(), "true"),
        (format!(r#"{{"fn":"detect_diff_2d","t":2,"s":[5,1],"v":[0,0],"poly":{SQ},"vels":[[0,0],[1,0],[1,0],[0,0]],"f":0.001,"buff":0.01}}"#), "false"),
        (format!(r#"{{"fn":"well_formed","poly":{SQ},"buff":0.01,"kappa":0.05}}"#), "true"),
        (format!(r#"{{"fn":"detect_3d","t":10,"s":[-5,1],"v":[1,0],"sz":50,"vz":0,"poly":{SQ},"vels":[[0,0],[0,0],[0,0],[0,0]],"pmin":0,"pmax":100,"vsp":0,"buff":0.01,"f":0.001}}"#), "true"),
        (format!(r#"{{"fn":"detect_exit_3d","t":0.5,"s":[1,1],"v":[1,0],"sz":50,"vz":0,"poly":{SQ},"vels":[[0,0],[0,0],[0,0],[0,0]],"pmin":0,"pmax":100,"vsp":0,"buff":0.01,"f":0.001}}"#), "false"),
        (format!(r#"{{"fn":"conflict_intervals","t":0,"s":[1,1],"v":[1,0],"sz":50,"vz":0,"poly":{SQ},"vels":[[0,0],[0,0],[0,0],[0,0]],"pmin":0,"pmax":100,"vsp":0,"buff":0.01,"f":0.001}}"#), "[[0.0,0.0]]"),
    ];
    for (line, want) in lines {
        assert_eq!(raw(&line), format!("{{\"result\":{want}}}\n"), "{line}");
    }
}

#[test]
fn conflict_intervals_are_pairs_of_times() {
    let line = format!(
        r#"{{"fn":"conflict_intervals","t":10,"s":[-5,1],"v":[1,0],"sz":50,"vz":0,"poly":{SQ},"vels":[[0,0],[0,0],[0,0],[0,0]],"pmin":0,"pmax":100,"vsp":0,"buff":0.01,"f":0.001}}"#
    );
    let out = call(&line);
    let l = out[0]["result"].as_array().unwrap();
    assert_eq!(l.len(), 1);
    let (lo, hi) = (l[0][0].as_f64().unwrap(), l[0][1].as_f64().unwrap());
    assert!((lo - 5.0).abs() < 1e-9 && (hi - 7.0).abs() < 1e-9, "{l:?}");
}

#[test]
fn bad_calls_are_errors_never_silent() {
    let cases = [
        ("[1,2]", "must be a JSON object"),
        (r#"{"poly":[]}"#, "needs \"fn\""),
        (r#"{"fn":"nope"}"#, "unknown fn `nope`"),
        (
            r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1,0]}"#,
            "needs the argument `buff`",
        ),
        (
            r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1],"buff":1}"#,
            "must be a vector",
        ),
        (
            r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1,0],"buff":"x"}"#,
            "must be a number",
        ),
        (
            r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1,0],"buff":1,"bufff":2}"#,
            "takes no argument `bufff`",
        ),
        (
            r#"{"fn":"near_edge","pi":[0,0],"pj":[2,0],"s":[1,0],"buff":0}"#,
            "buff must be positive",
        ),
        (
            r#"{"fn":"definitely_outside","poly":[[0,0],[0,2],[2,2],[2,0]],"s":[1,1],"buff":0.1}"#,
            "clockwise",
        ),
        (
            r#"{"fn":"definitely_outside","poly":[[0,0],[0,2]],"s":[1,1],"buff":0.1}"#,
            "at least 3 vertices",
        ),
        (
            r#"{"fn":"detect_diff_2d","t":-1,"s":[5,1],"v":[0,0],"poly":[[0,0],[2,0],[2,2]],"vels":[[0,0],[0,0],[0,0]],"f":0.001,"buff":0.01}"#,
            "negative",
        ),
        (
            r#"{"fn":"detect_diff_2d","t":1,"s":[5,1],"v":[0,0],"poly":[[0,0],[2,0],[2,2]],"vels":[[0,0]],"f":0.001,"buff":0.01}"#,
            "1 velocities given for 3 vertices",
        ),
    ];
    let input: Vec<&str> = cases.iter().map(|c| c.0).collect();
    let out = call(&input.join("\n"));
    assert_eq!(out.len(), cases.len());
    for (o, (line, want)) in out.iter().zip(cases) {
        let e = o["error"].as_str().unwrap_or_else(|| panic!("{line}: {o}"));
        assert!(e.contains(want), "{line}: {e}");
    }
}

fn call_bytes(input: &[u8]) -> Vec<Value> {
    let mut out = Vec::new();
    corners::call::run(input, &mut out).unwrap();
    String::from_utf8(out)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn issue_11_long_relative_path_is_detected_through_the_protocol() {
    let line = r#"{"fn":"detect_3d","t":270.4088087019962,"s":[2281.790429573707,5516.715815120532],"v":[-83.13141806864144,-164.0586186864576],"sz":2016.5527691834209,"vz":0,"poly":[[1814.92115677574,420.4123244566812],[-1095.3536185096366,530.4848035178732],[814.4676361225646,-1722.0077742607823]],"vels":[[-4.169821929695921,58.89599584617861],[-4.169821929695921,58.89599584617861],[-4.169821929695921,58.89599584617861]],"pmin":833.7239111335589,"pmax":3296.4226711475762,"vsp":-1.107891925893989,"buff":0.0001,"f":0.001}"#;
    assert_eq!(raw(line), "{\"result\":true}\n");
}

#[test]
fn issue_11_nearly_parallel_far_segments_are_not_close_through_the_protocol() {
    let line = r#"{"fn":"segments_close","c":[5380.634174,0],"d":[0,5380.634173602886],"e":[-5380.634173602855,1e-12],"f":[0,-5380.6341736029],"buff":0.1}"#;
    assert_eq!(raw(line), "{\"result\":false}\n");
    let wf = r#"{"fn":"well_formed","poly":[[5380.634174,0],[0,5380.634173602886],[-5380.634173602855,1e-12],[0,-5380.6341736029]],"buff":0.1,"kappa":0.05}"#;
    assert_eq!(raw(wf), "{\"result\":true}\n");
}

#[test]
fn invalid_utf8_gets_its_own_error_and_the_stream_goes_on() {
    let mut input = Vec::new();
    input.extend_from_slice(
        b"{\"fn\":\"near_edge\",\"pi\":[0,0],\"pj\":[2,0],\"s\":[1,0.05],\"buff\":0.1}\n",
    );
    input.extend_from_slice(b"{\"fn\":\"near\xff\xfe_edge\"}\n");
    input.extend_from_slice(
        b"{\"fn\":\"near_edge\",\"pi\":[0,0],\"pj\":[2,0],\"s\":[1,0.5],\"buff\":0.1}",
    );
    let out = call_bytes(&input);
    assert_eq!(out.len(), 3, "{out:?}");
    assert_eq!(out[0], serde_json::json!({"result": true}));
    let e = out[1]["error"].as_str().unwrap();
    assert!(e.contains("line 2") && e.contains("UTF-8"), "{e}");
    assert_eq!(out[2], serde_json::json!({"result": false}));
}

#[test]
fn missing_arguments_are_reported_all_at_once_with_their_meaning() {
    let out = call(r#"{"fn":"detect_3d","t":1,"s":[0,0]}"#);
    let e = out[0]["error"].as_str().unwrap();
    for arg in [
        "v", "sz", "vz", "poly", "vels", "pmin", "pmax", "vsp", "buff", "f",
    ] {
        assert!(e.contains(&format!("`{arg}` (")), "{arg} missing from: {e}");
    }
    assert!(e.contains("(m/s)"), "{e}");
    assert!(!e.contains("`t` ("), "{e}");
}

#[test]
fn unknown_fn_lists_the_functions() {
    let out = call(r#"{"fn":"detect3d"}"#);
    let e = out[0]["error"].as_str().unwrap();
    for f in corners::call::FUNCTIONS {
        assert!(e.contains(f.name), "{} missing from: {e}", f.name);
    }
    assert!(e.contains("--list"), "{e}");
}

#[test]
fn the_list_names_every_function_and_argument_with_units() {
    let text = corners::call::list();
    for f in corners::call::FUNCTIONS {
        assert!(text.contains(&format!("\n{}\n", f.name)), "{}", f.name);
        for a in f.args {
            assert!(text.contains(a.meaning), "{}.{}", f.name, a.name);
        }
    }
    // Every function of the table is answered (no listed function is unknown).
    for f in corners::call::FUNCTIONS {
        let out = call(&format!(r#"{{"fn":"{}"}}"#, f.name));
        let e = out[0]["error"].as_str().unwrap();
        assert!(e.contains("needs the argument"), "{}: {e}", f.name);
    }
}

/// A square whose vertex 2 moves down through edge 0 within the look-ahead.
const SWEEP: &str = r#""poly":[[0,0],[2,0],[2,2],[0,2]],"vels":[[0,0],[0,0],[0,-3],[0,0]]"#;

#[test]
fn a_warping_cell_that_stops_being_simple_gets_a_result_and_a_warning() {
    let lines = [
        format!(
            r#"{{"fn":"detect_3d","t":1,"s":[1,1],"v":[0,0],"sz":0.5,"vz":0,{SWEEP},"pmin":0,"pmax":1,"vsp":0,"buff":0.01,"f":0.001}}"#
        ),
        format!(
            r#"{{"fn":"conflict_intervals","t":1,"s":[1,1],"v":[0,0],"sz":0.5,"vz":0,{SWEEP},"pmin":0,"pmax":1,"vsp":0,"buff":0.01,"f":0.001}}"#
        ),
        format!(
            r#"{{"fn":"detect_diff_2d","t":1,"s":[1,1],"v":[0,0],{SWEEP},"f":0.001,"buff":0.01}}"#
        ),
    ];
    let out = call(&lines.join("\n"));
    assert_eq!(out.len(), 3);
    for (o, line) in out.iter().zip(&lines) {
        assert!(o.get("error").is_none(), "{line}: {o}");
        let w = o["warning"]
            .as_str()
            .unwrap_or_else(|| panic!("{line}: {o}"));
        assert!(w.contains("may meet edge"), "{w}");
    }
    assert_eq!(out[0]["result"], serde_json::json!(true));
    assert_eq!(out[2]["result"], serde_json::json!(true));
    // The interval covers the start, when the point is inside the square.
    assert_eq!(out[1]["result"][0][0], serde_json::json!(0.0));
    // A short look-ahead stays simple: no warning.
    let short = format!(
        r#"{{"fn":"detect_3d","t":0.1,"s":[1,1],"v":[0,0],"sz":0.5,"vz":0,{SWEEP},"pmin":0,"pmax":1,"vsp":0,"buff":0.01,"f":0.001}}"#
    );
    assert_eq!(raw(&short), "{\"result\":true}\n");
}
