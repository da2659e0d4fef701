//! `corners plot` (src/plot.rs): every example is drawn to SVG, the SVG is read back, and its
//! marks are checked against the region: one dashed trajectory, a dot per transition point, a
//! hatched outline per notch, and unsafe rectangles covering exactly the cells whose centres
//! `region.formula` (what `corners check` evaluates) calls unsafe. PNGs are decoded and their
//! pixels checked the same way. Set `CORNERS_PLOT_OUT=DIR` to keep the pictures (SVG and PNG of
//! every example) for a look.

use corners::expr::Expr;
use corners::lang::Spec;
use corners::plot::{self, Figure, PlotError, SAFE, TRAJECTORY, TRANSITION, UNSAFE};
use corners::region::Region;
use plotters::style::RGBColor;
use std::path::{Path, PathBuf};

/// Values for the symbolic examples' parameters (the papers' instances where they give them;
/// the same as tests/region_oracle.rs).
fn param_value(file: &str, name: &str) -> Option<&'static str> {
    match (file, name) {
        ("acasx_symbolic.corners", "b") => Some("2"),
        ("uav_symbolic.corners", "r") => Some("2"),
        ("dubins_symbolic.corners", "w") => Some("1"),
        ("dubins_symbolic.corners", "h") => Some("1/2"),
        (_, "R") => Some("10"),
        (_, "theta") => Some("pi/3"),
        (_, "p") => Some("3"),
        (_, "b") => Some("1"),
        (_, "c") => Some("1/4"),
        (_, "w") => Some("2"),
        (_, "h") => Some("1"),
        (_, "wo") => Some("1/2"),
        (_, "ho") => Some("1/4"),
        (_, "r") => Some("1/2"),
        (_, "k") => Some("3/2"),
        (_, "a") => Some("3/2"),
        _ => None,
    }
}

/// Every `examples/*.corners`, instantiated, with its region: `(file name, spec, region)`.
fn examples() -> Vec<(String, Spec, Region)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "corners"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let src = std::fs::read_to_string(&path).unwrap();
            let spec = corners::lang::parse(&src, &name).unwrap_or_else(|e| panic!("{e}"));
            let sets: Vec<(String, Expr)> = spec
                .params
                .iter()
                .map(|p| {
                    let v = param_value(&name, &p.name)
                        .unwrap_or_else(|| panic!("{name}: no test value for `{}`", p.name));
                    (p.name.clone(), corners::lang::parse_expr(v).unwrap())
                })
                .collect();
            let spec = if sets.is_empty() {
                spec
            } else {
                spec.instantiate(&sets)
                    .unwrap_or_else(|e| panic!("{name}: {e}"))
            };
            let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, spec, region)
        })
        .collect()
}

fn out_dir(sub: &str) -> PathBuf {
    let dir = match std::env::var_os("CORNERS_PLOT_OUT") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("plot")
            .join(sub),
    };
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

// ---------------------------------------------------------------------------------------------
// A small reader of the SVG plotters writes: one element per line, attributes in quotes.
// ---------------------------------------------------------------------------------------------

/// An element: its tag and attributes.
struct Elem {
    tag: String,
    attrs: Vec<(String, String)>,
}

impl Elem {
    fn get(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
    fn num(&self, name: &str) -> i64 {
        self.get(name)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or_else(|| panic!("<{}> has no number {name}", self.tag)) as i64
    }
    fn points(&self) -> Vec<(i64, i64)> {
        self.get("points")
            .unwrap_or("")
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect()
    }
}

fn parse_svg(svg: &str) -> Vec<Elem> {
    let mut out = Vec::new();
    for chunk in svg.split('<').skip(1) {
        if chunk.starts_with('/') {
            continue;
        }
        let end = chunk.find('>').expect("an element ends with >");
        let body = &chunk[..end];
        let tag: String = body.chars().take_while(|c| c.is_alphanumeric()).collect();
        let mut attrs = Vec::new();
        let mut rest = &body[tag.len()..];
        while let Some(eq) = rest.find("=\"") {
            let name = rest[..eq].trim().to_string();
            let after = &rest[eq + 2..];
            let close = after.find('"').expect("a closing quote");
            attrs.push((name, after[..close].to_string()));
            rest = &after[close + 1..];
        }
        out.push(Elem { tag, attrs });
    }
    out
}

fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

const NOTCH_HEX: &str = "#D60000";

/// The plot area `(left, top, width, height)`: the safe-coloured rectangle under the raster.
fn plot_area(elems: &[Elem]) -> (i64, i64, i64, i64) {
    let r = elems
        .iter()
        .filter(|e| e.tag == "rect" && e.get("fill") == Some(hex(SAFE).as_str()))
        .max_by_key(|e| e.num("width") * e.num("height"))
        .expect("a safe background");
    (r.num("x"), r.num("y"), r.num("width"), r.num("height"))
}

/// Cell centres in data coordinates, from the window and the plot area alone.
fn centre(window: [f64; 4], (w, h): (i64, i64), col: i64, row: i64) -> (f64, f64) {
    let [x0, x1, y0, y1] = window;
    (
        x0 + (col as f64 + 0.5) / w as f64 * (x1 - x0),
        y1 - (row as f64 + 0.5) / h as f64 * (y1 - y0),
    )
}

fn unsafe_at(region: &Region, (x, y): (f64, f64)) -> bool {
    region.formula.eval(&[("xo", x), ("yo", y)]).unwrap()
}

/// Cells to compare with the formula: a lattice, and the cells where the raster changes.
fn probe_cells(fig: &Figure) -> Vec<(usize, usize)> {
    let r = &fig.raster;
    let mut cells: Vec<(usize, usize)> = (0..r.height)
        .step_by(11)
        .flat_map(|row| (0..r.width).step_by(11).map(move |col| (col, row)))
        .collect();
    let mut edges = Vec::new();
    for row in 0..r.height {
        for col in 0..r.width {
            let u = r.get(col, row);
            if (col + 1 < r.width && r.get(col + 1, row) != u)
                || (row + 1 < r.height && r.get(col, row + 1) != u)
            {
                edges.push((col, row));
            }
        }
    }
    let step = (edges.len() / 1500).max(1);
    cells.extend(edges.into_iter().step_by(step));
    cells
}

/// The checks every example's SVG must pass.
fn check_svg(name: &str, svg: &str, fig: &Figure, region: &Region) {
    assert!(svg.starts_with("<svg"), "{name}: not an SVG");
    assert!(
        svg.trim_end().ends_with("</svg>"),
        "{name}: unterminated SVG"
    );
    let elems = parse_svg(svg);
    let (left, top, w, h) = plot_area(&elems);
    assert_eq!(
        (left, top, w, h),
        (
            fig.plot.left as i64,
            fig.plot.top as i64,
            fig.plot.width as i64,
            fig.plot.height as i64
        ),
        "{name}: plot area"
    );
    let inside = |(x, y): (i64, i64)| left <= x && x <= left + w && top <= y && y <= top + h;

    // The trajectory: dashed purple polylines within the plot area (the legend has one more).
    let dashes: Vec<&Elem> = elems
        .iter()
        .filter(|e| e.tag == "polyline" && e.get("stroke") == Some(hex(TRAJECTORY).as_str()))
        .collect();
    let in_plot = dashes
        .iter()
        .filter(|e| e.points().into_iter().all(inside))
        .count();
    assert!(in_plot >= 2, "{name}: no dashed trajectory");
    let in_legend = dashes
        .iter()
        .filter(|e| e.points().into_iter().all(|(x, _)| x > left + w + 8))
        .count();
    assert!(in_legend >= 1, "{name}: no trajectory in the legend");
    assert_eq!(in_plot + in_legend, dashes.len(), "{name}: stray dashes");

    // A dot per transition point (and the legend's).
    let dots = elems
        .iter()
        .filter(|e| e.tag == "circle" && e.get("fill") == Some(hex(TRANSITION).as_str()))
        .count();
    assert_eq!(
        fig.transition_points.len(),
        region.transition_points.len(),
        "{name}: the default window shows every transition point"
    );
    assert_eq!(dots, region.transition_points.len() + 1, "{name}: dots");

    // One closed red outline per notch, hatched inside.
    let red: Vec<&Elem> = elems
        .iter()
        .filter(|e| e.tag == "polyline" && e.get("stroke") == Some(NOTCH_HEX))
        .collect();
    let outlines: Vec<Vec<(i64, i64)>> = red
        .iter()
        .filter(|e| e.get("stroke-width") == Some("2"))
        .map(|e| e.points())
        .collect();
    assert_eq!(
        outlines.len(),
        region.notches.len(),
        "{name}: notch outlines"
    );
    for (o, n) in outlines.iter().zip(&fig.notches) {
        assert!(
            o.len() >= 4 && o.first() == o.last(),
            "{name}: open outline"
        );
        assert_eq!(o.len(), n.outline.len() + 1, "{name}: outline vertices");
    }
    let hatch = red
        .iter()
        .filter(|e| e.get("stroke-width") == Some("1"))
        .count();
    if !region.notches.is_empty() {
        assert!(hatch > region.notches.len(), "{name}: no hatching");
    }

    // The unsafe rectangles cover exactly the raster's unsafe cells...
    let mut mask = vec![false; (w * h) as usize];
    for e in elems
        .iter()
        .filter(|e| e.tag == "rect" && e.get("fill") == Some(hex(UNSAFE).as_str()))
    {
        let (x, y, rw, rh) = (e.num("x"), e.num("y"), e.num("width"), e.num("height"));
        if !inside((x, y)) {
            continue; // the legend's swatch
        }
        for row in (y - top)..(y - top + rh) {
            for col in (x - left)..(x - left + rw) {
                let cell = &mut mask[(row * w + col) as usize];
                assert!(!*cell, "{name}: cell ({col}, {row}) covered twice");
                *cell = true;
            }
        }
    }
    assert_eq!(mask, fig.raster.cells, "{name}: SVG rectangles vs raster");
    // ... and those are the formula's verdicts at the cell centres.
    for (col, row) in probe_cells(fig) {
        let c = centre(fig.window, (w, h), col as i64, row as i64);
        assert_eq!(
            mask[row * w as usize + col],
            unsafe_at(region, c),
            "{name}: cell ({col}, {row}) at {c:?} disagrees with the formula"
        );
    }
}

#[test]
fn every_example_plots_to_svg_and_agrees_with_the_formula() {
    let exs = examples();
    assert!(exs.iter().any(|(n, _, _)| n == "uav.corners"));
    let dir = out_dir("svg");
    for (name, spec, region) in &exs {
        let fig = Figure::new(spec, region, None).unwrap_or_else(|e| panic!("{name}: {e}"));
        let svg = fig.svg().unwrap();
        assert_eq!(svg, fig.svg().unwrap(), "{name}: SVG not deterministic");
        std::fs::write(dir.join(name.replace(".corners", ".svg")), &svg).unwrap();
        check_svg(name, &svg, &fig, region);
        // Equal scales on both axes.
        let [x0, x1, y0, y1] = fig.window;
        let sx = fig.plot.width as f64 / (x1 - x0);
        let sy = fig.plot.height as f64 / (y1 - y0);
        assert!((sx / sy - 1.0).abs() < 0.01, "{name}: scales {sx} vs {sy}");
    }
}

fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let dec = png::Decoder::new(bytes);
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
fn png_pixels_agree_with_the_formula_and_carry_text() {
    let dir = out_dir("png");
    for (name, spec, region) in examples()
        .into_iter()
        .filter(|(n, _, _)| n == "uav.corners" || n == "figure1.corners" || n == "xofy.corners")
    {
        let path = dir.join(name.replace(".corners", ".png"));
        plot::plot(&spec, &region, &path, None).unwrap();
        let (w, h, px) = decode_png(&std::fs::read(&path).unwrap());
        let fig = Figure::new(&spec, &region, None).unwrap();
        assert_eq!((w, h), fig.size, "{name}");
        let at = |x: u32, y: u32| {
            let i = ((y * w + x) * 3) as usize;
            RGBColor(px[i], px[i + 1], px[i + 2])
        };
        let p = fig.plot;
        let (mut shaded, mut other) = (0, 0);
        for (col, row) in probe_cells(&fig) {
            let c = at(p.left + col as u32, p.top + row as u32);
            let verdict = unsafe_at(&region, fig.cell_centre(col, row));
            if c == UNSAFE || c == SAFE {
                shaded += 1;
                assert_eq!(
                    c == UNSAFE,
                    verdict,
                    "{name}: pixel of cell ({col}, {row}) disagrees with the formula"
                );
            } else {
                other += 1; // under a notch, the trajectory or a dot
            }
        }
        assert!(
            other * 4 < shaded,
            "{name}: {other} covered, {shaded} shaded"
        );
        // Text was rendered: the title band and the tick-label band have dark pixels.
        let dark = |x0: u32, x1: u32, y0: u32, y1: u32| {
            (y0..y1)
                .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                .filter(|&(x, y)| {
                    let c = at(x, y);
                    (c.0 as u32 + c.1 as u32 + c.2 as u32) < 384
                })
                .count()
        };
        assert!(
            dark(p.left, p.left + p.width, 0, p.top - 4) > 50,
            "{name}: no title"
        );
        assert!(
            dark(p.left, p.left + p.width, p.top + p.height + 8, h) > 100,
            "{name}: no x tick labels"
        );
        assert!(
            dark(0, p.left - 8, p.top, p.top + p.height) > 100,
            "{name}: no y labels"
        );
        assert!(
            dark(p.left + p.width + 40, w, p.top, p.top + 140) > 100,
            "{name}: no legend text"
        );
    }
}

#[test]
fn default_window_holds_the_trajectory_and_the_notches() {
    for (name, spec, region) in examples() {
        let [x0, x1, y0, y1] = plot::default_window(&spec, &region);
        assert!(x0 < x1 && y0 < y1, "{name}");
        let aspect = (y1 - y0) / (x1 - x0);
        assert!((0.49..=1.51).contains(&aspect), "{name}: aspect {aspect}");
        let poly: Vec<(f64, f64)> = region
            .polygon
            .iter()
            .map(|(x, y)| (x.eval(&[]).unwrap(), y.eval(&[]).unwrap()))
            .collect();
        for n in &region.notches {
            let (ax, ay) = (n.at.0.eval(&[]).unwrap(), n.at.1.eval(&[]).unwrap());
            for (vx, vy) in &poly {
                let (x, y) = (ax + vx, ay + vy);
                assert!(
                    x0 < x && x < x1 && y0 < y && y < y1,
                    "{name}: notch vertex ({x}, {y}) outside {:?}",
                    [x0, x1, y0, y1]
                );
            }
        }
    }
}

#[test]
fn explicit_window_and_errors() {
    let exs = examples();
    let (_, spec, region) = exs.iter().find(|(n, _, _)| n == "figure1.corners").unwrap();
    let fig = Figure::new(spec, region, Some([-4.0, 4.0, -6.0, 2.0])).unwrap();
    assert_eq!((fig.plot.width, fig.plot.height), (600, 600));
    assert_eq!(
        fig.notches.iter().filter(|n| !n.outline.is_empty()).count(),
        1
    );
    let svg = fig.svg().unwrap();
    let outlines = parse_svg(&svg)
        .into_iter()
        .filter(|e| e.get("stroke") == Some(NOTCH_HEX) && e.get("stroke-width") == Some("2"))
        .count();
    assert_eq!(
        outlines, 1,
        "only the notch at the origin is in this window"
    );

    let dir = out_dir("window");
    plot::plot(
        spec,
        region,
        &dir.join("figure1_window.svg"),
        Some([-4.0, 4.0, -6.0, 2.0]),
    )
    .unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("figure1_window.svg")).unwrap(),
        svg
    );
    let bad = plot::plot(spec, region, &dir.join("figure1.txt"), None);
    assert!(matches!(bad, Err(PlotError::Format(_))), "{bad:?}");
    for w in [
        [1.0, 1.0, 0.0, 1.0],
        [0.0, 1.0, 2.0, 1.0],
        [f64::NAN, 1.0, 0.0, 1.0],
        // Issue 15, item 9: a width that overflows to infinity used to hang the axis code.
        [-1e308, 1e308, 0.0, 1.0],
        [0.0, 1.0, -1.7e308, 1.7e308],
    ] {
        let bad = Figure::new(spec, region, Some(w));
        assert!(matches!(bad, Err(PlotError::Window(_))), "{w:?}");
    }
    let mut symbolic = region.clone();
    symbolic.params = vec!["w".to_string()];
    let bad = Figure::new(spec, &symbolic, None);
    assert!(matches!(bad, Err(PlotError::Unset(_))));
    let bad = plot::plot(spec, region, &dir.join("no/such/dir/f.svg"), None);
    assert!(matches!(bad, Err(PlotError::Io { .. })), "{bad:?}");
}

/// The figure of Fig. 1, summarised (the full SVG is ~60 kB of rectangles): the window, the
/// picture's size, how many elements of each kind and colour, and every text.
#[test]
fn figure1_svg_summary() {
    let exs = examples();
    let (_, spec, region) = exs.iter().find(|(n, _, _)| n == "figure1.corners").unwrap();
    let fig = Figure::new(spec, region, None).unwrap();
    let svg = fig.svg().unwrap();
    let elems = parse_svg(&svg);
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut texts = Vec::new();
    for e in &elems {
        let key = format!(
            "{} fill={} stroke={} width={}",
            e.tag,
            e.get("fill").unwrap_or("-"),
            e.get("stroke").unwrap_or("-"),
            e.get("stroke-width").unwrap_or("-")
        );
        *counts.entry(key).or_default() += 1;
    }
    // Text content follows the `<text ...>` tag up to `</text>`.
    for chunk in svg.split("<text").skip(1) {
        let body = &chunk[chunk.find('>').unwrap() + 1..chunk.find("</text>").unwrap()];
        texts.push(body.trim().to_string());
    }
    let mut out = format!(
        "window: {:?}\nsize: {:?}\nplot area: {:?}\nsvg bytes: {}\nunsafe cells: {} of {}\n",
        fig.window.map(|v| (v * 1e6).round() / 1e6),
        fig.size,
        fig.plot,
        svg.len(),
        fig.raster.cells.iter().filter(|&&u| u).count(),
        fig.raster.cells.len(),
    );
    out += "notches at:";
    for n in &fig.notches {
        out += &format!(" ({}, {})", n.at.0, n.at.1);
    }
    out += "\nelements:\n";
    for (k, n) in &counts {
        out += &format!("  {n:5} {k}\n");
    }
    out += "texts:\n";
    for t in &texts {
        out += &format!("  {t}\n");
    }
    insta::assert_snapshot!(out);
}
