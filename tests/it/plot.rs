//! `corners plot` (src/plot.rs): every example is drawn to SVG, the SVG is read back, and its
//! marks are checked against the region: one dashed trajectory, a dot per transition point, a
//! hatched outline per notch, and unsafe rectangles covering exactly the cells whose centres
//! `region.formula` (what `corners check` evaluates) calls unsafe. PNGs are decoded and their
//! pixels checked the same way. Set `CORNERS_PLOT_OUT=DIR` to keep the pictures (SVG and PNG of
//! every example) for a look.

use corners::lang::Spec;
use corners::plot::{self, Figure, PlotError, SAFE, TRAJECTORY, TRANSITION, UNSAFE};
use corners::region::Region;
use plotters::style::RGBColor;
use std::path::{Path, PathBuf};

use super::region_oracle;

/// Every `examples/*.corners`, instantiated, with its region: `(file name, spec, region)`.
fn examples() -> Vec<(String, Spec, Region)> {
    region_oracle::examples()
        .into_iter()
        .map(|(name, spec)| {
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
    let r = &fig.frame.raster;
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
            fig.frame.plot.left as i64,
            fig.frame.plot.top as i64,
            fig.frame.plot.width as i64,
            fig.frame.plot.height as i64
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
    assert_eq!(
        mask, fig.frame.raster.cells,
        "{name}: SVG rectangles vs raster"
    );
    // ... and those are the formula's verdicts at the cell centres.
    for (col, row) in probe_cells(fig) {
        let c = centre(fig.frame.window, (w, h), col as i64, row as i64);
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
        let [x0, x1, y0, y1] = fig.frame.window;
        let sx = fig.frame.plot.width as f64 / (x1 - x0);
        let sy = fig.frame.plot.height as f64 / (y1 - y0);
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
        assert_eq!((w, h), fig.frame.size, "{name}");
        let at = |x: u32, y: u32| {
            let i = ((y * w + x) * 3) as usize;
            RGBColor(px[i], px[i + 1], px[i + 2])
        };
        let p = fig.frame.plot;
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
    assert_eq!((fig.frame.plot.width, fig.frame.plot.height), (600, 600));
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
        fig.frame.window.map(|v| (v * 1e6).round() / 1e6),
        fig.frame.size,
        fig.frame.plot,
        svg.len(),
        fig.frame.raster.cells.iter().filter(|&&u| u).count(),
        fig.frame.raster.cells.len(),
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

// ---------------------------------------------------------------------------------------------
// `corners plot PLAN.json`: a mission in the world frame.
// ---------------------------------------------------------------------------------------------

mod mission {
    use super::{decode_png, out_dir, parse_svg, unsafe_at};
    use corners::plot::{
        MissionFigure, CELL, CONFLICT, LEG, OBSTACLE, SAFE, TRAJECTORY, UNSAFE, VEHICLE,
    };
    use plotters::style::RGBColor;
    use std::path::{Path, PathBuf};
    use std::process::Command;

    fn missions() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/missions")
    }

    /// The example mission, checked, and its figure at `at` over `window`.
    fn figure(at: Option<f64>, window: Option<[f64; 4]>) -> MissionFigure {
        let path = missions().join("mission.json");
        let text = std::fs::read_to_string(&path).unwrap();
        let (mission, conflicts) = corners::plan::mission_or_plan(&text, &missions()).unwrap();
        MissionFigure::new(&mission, &conflicts, "mission.json", at, window).unwrap()
    }

    /// The PNG of a figure, and a reader of its pixels.
    fn pixels(fig: &MissionFigure, name: &str) -> impl Fn((f64, f64)) -> Vec<RGBColor> {
        let bytes = fig.png().unwrap();
        std::fs::write(out_dir("mission").join(name), &bytes).unwrap();
        let (w, h, px) = decode_png(&bytes);
        assert_eq!((w, h), fig.frame.size);
        // The colours within one pixel of a (pixel) position.
        move |(x, y): (f64, f64)| {
            let (x, y) = (x.round() as i64, y.round() as i64);
            let mut out = Vec::new();
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (cx, cy) = ((x + dx) as u32, (y + dy) as u32);
                    let i = ((cy * w + cx) * 3) as usize;
                    out.push(RGBColor(px[i], px[i + 1], px[i + 2]));
                }
            }
            out
        }
    }

    /// The vertex `v` of the example's cell at `t`: `vertices + (t - time) * velocity`.
    fn storm_vertex(v: (f64, f64), t: f64) -> (f64, f64) {
        (v.0, v.1 - 12.0 * t)
    }

    #[test]
    fn the_mission_png_shows_legs_conflicts_cells_and_obstacles_where_they_are() {
        let fig = figure(None, None);
        // The default time is the first conflict's start (the mast, leg 1: 29.849 s).
        assert!((fig.at - 29.849).abs() < 1e-3, "{}", fig.at);
        assert!(
            fig.title.starts_with("mission.json at t = 29.8"),
            "{}",
            fig.title
        );
        let near = pixels(&fig, "mission.png");
        let has = |world: (f64, f64), c: RGBColor, what: &str| {
            let got = near(fig.to_pixel(world));
            assert!(
                got.contains(&c),
                "{what} at {world:?}: {c:?} not in {got:?}"
            );
        };
        // Leg 1 flies (-8000, 0) -> (-2000, 0); away from the mast it is a blue line.
        has((-7000.0, 0.0), LEG, "leg 1");
        has((-3000.0, 0.0), LEG, "leg 1");
        // Leg 3 meets the storm during [98.918, 113.167]: the leg there is red; before, blue.
        let leg3 = |t: f64| (-1180.0 + (t - 75.0) / 60.0 * 5180.0, 820.0);
        has(leg3(106.0), CONFLICT, "leg 3 in conflict");
        has(leg3(80.0), LEG, "leg 3 before the storm");
        // The storm (in conflict) at t = 29.849: red edges where its vertices have drifted.
        let (a, b) = (
            storm_vertex((900.0, 1300.0), fig.at),
            storm_vertex((2100.0, 1300.0), fig.at),
        );
        has(((a.0 + b.0) / 2.0, a.1), CONFLICT, "storm's lower edge");
        let c = storm_vertex((900.0, 2500.0), fig.at);
        has((a.0, (a.1 + c.1) / 2.0), CONFLICT, "storm's left edge");
        // The ridge is in conflict with the climb (red).
        has((6700.0, 800.0), CONFLICT, "ridge");
        // The vehicle at t = 29.849 is on leg 1, at the mast.
        let v = fig.vehicle.expect("on leg 1");
        assert!(
            (v.0 - (-8000.0 + 29.849 * 100.0)).abs() < 1.0 && v.1 == 0.0,
            "{v:?}"
        );
        has(v, VEHICLE, "vehicle");
        // A conflict-free part of the plot is the safe colour.
        has((-6000.0, -2000.0), SAFE, "empty sky");
        // Equal scales.
        let [x0, x1, y0, y1] = fig.frame.window;
        let (sx, sy) = (
            fig.frame.plot.width as f64 / (x1 - x0),
            fig.frame.plot.height as f64 / (y1 - y0),
        );
        assert!((sx / sy - 1.0).abs() < 0.01, "scales {sx} vs {sy}");
    }

    #[test]
    fn the_placed_region_is_the_specs_region_moved_by_the_placement() {
        // Around the UAV turn (leg 2: `at` = (-2000, 600), heading -90 degrees), at t = 65
        // when no straight leg is flown and no cell is near.
        let window = [-2800.0, -900.0, -100.0, 1300.0];
        let fig = figure(Some(65.0), Some(window));
        assert_eq!(
            fig.vehicle, None,
            "on a manoeuvre, the vehicle is not drawn"
        );
        let src = std::fs::read_to_string(missions().join("uav_turn.corners")).unwrap();
        let spec = corners::lang::parse(&src, "uav_turn.corners").unwrap();
        let region = corners::region::generate(&spec).unwrap();
        // World -> frame by hand: the frame's x axis points along -90 degrees (south), its y
        // axis east, so frame = (-(y - 600), x + 2000).
        let frame = |(x, y): (f64, f64)| (-(y - 600.0), x + 2000.0);
        let near = pixels(&fig, "uav_turn_zoom.png");
        let (mut unsafe_cells, mut checked) = (0, 0);
        let r = &fig.frame.raster;
        for row in (0..r.height).step_by(3) {
            for col in (0..r.width).step_by(3) {
                let world = fig.cell_centre(col, row);
                let want = unsafe_at(&region, frame(world));
                assert_eq!(r.get(col, row), want, "cell ({col}, {row}) at {world:?}");
                unsafe_cells += want as usize;
                // The picture shows it, where nothing is drawn over the cell.
                let (x, y) = (
                    fig.frame.plot.left as f64 + col as f64 + 0.5,
                    fig.frame.plot.top as f64 + row as f64 + 0.5,
                );
                let got = near((x - 0.5, y - 0.5));
                if got.iter().all(|c| *c == got[0]) && (got[0] == UNSAFE || got[0] == SAFE) {
                    assert_eq!(got[0] == UNSAFE, want, "pixel of cell ({col}, {row})");
                    checked += 1;
                }
            }
        }
        assert!(
            unsafe_cells > 300,
            "the turn's region shows: {unsafe_cells}"
        );
        assert!(checked > 10_000, "{checked}");
        // The hangar (below the manoeuvre's altitudes) is brown, the tower it meets red.
        let hangar = near(fig.to_pixel((-1560.0, 460.0)));
        assert!(hangar.iter().all(|c| *c == OBSTACLE), "hangar: {hangar:?}");
        let tower = near(fig.to_pixel((-1425.0, 380.0)));
        assert!(tower.contains(&CONFLICT), "tower: {tower:?}");
        // The path: the spec's first point (600, 0) is at the placement's origin... moved:
        // frame (600, 0) -> world (-2000, 0), dashed in red (the manoeuvre meets the tower).
        let start = near(fig.to_pixel((-2000.0, 0.0)));
        assert!(
            start.contains(&CONFLICT) || start.contains(&TRAJECTORY),
            "{start:?}"
        );
    }

    #[test]
    fn a_waypoint_plan_plots_with_its_cells_in_their_colour_or_in_red() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/plan.json");
        let text = std::fs::read_to_string(&path).unwrap();
        let (mission, conflicts) = corners::plan::mission_or_plan(&text, Path::new(".")).unwrap();
        let report = corners::plan::run_plan(&text).unwrap();
        assert_eq!(conflicts.len(), report.conflicts.len());
        let fig = MissionFigure::new(&mission, &conflicts, "plan.json", None, None).unwrap();
        let hit: Vec<bool> = fig.cells.iter().map(|c| c.conflict).collect();
        for (i, h) in hit.iter().enumerate() {
            assert_eq!(*h, report.conflicts.iter().any(|c| c.cell == i + 1));
        }
        let near = pixels(&fig, "plan.png");
        for c in &fig.cells {
            // The middle of an edge of each cell at the figure's time, if in the window.
            let (a, b) = (c.vertices[0], c.vertices[1]);
            let m = fig.to_pixel(((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0));
            let p = fig.frame.plot;
            if m.0 < p.left as f64 + 2.0 || m.0 > (p.left + p.width) as f64 - 2.0 {
                continue;
            }
            let want = if c.conflict { CONFLICT } else { CELL };
            assert!(near(m).contains(&want), "cell {}: {:?}", c.name, near(m));
        }
    }

    /// Runs `corners plot input -o out extra...`: its exit status and its stderr.
    fn run_plot(input: &str, out: &Path, extra: &[&str]) -> (Option<i32>, String) {
        let out = Command::new(env!("CARGO_BIN_EXE_corners"))
            .args(["plot", input, "-o", out.to_str().unwrap()])
            .args(extra)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("the binary runs");
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    }

    /// [`run_plot`], which must succeed (exit status 0).
    fn plot_ok(input: &str, out: &Path, extra: &[&str]) {
        let (code, err) = run_plot(input, out, extra);
        assert_eq!(code, Some(0), "{err}");
    }

    /// [`run_plot`], which must fail with exit status 1: its stderr.
    fn plot_err(input: &str, out: &Path, extra: &[&str]) -> String {
        let (code, err) = run_plot(input, out, extra);
        assert_eq!(code, Some(1));
        err
    }

    #[test]
    fn the_cli_plots_a_plan_to_png_and_svg_and_names_the_bad_field() {
        let dir = out_dir("mission-cli");
        let png = dir.join("mission.png");
        plot_ok("examples/missions/mission.json", &png, &[]);
        assert_eq!(
            std::fs::read(&png).unwrap(),
            figure(None, None).png().unwrap()
        );
        let svg = dir.join("mission.svg");
        plot_ok("examples/missions/mission.json", &svg, &["--at", "100"]);
        let svg = std::fs::read_to_string(&svg).unwrap();
        // Deterministic, and the library's figure.
        assert_eq!(svg, figure(Some(100.0), None).svg().unwrap());
        assert!(svg.contains("mission.json at t = 100"));
        assert!(svg.contains("conflict") && svg.contains("ground obstacle"));
        let red = format!("#{:02X}{:02X}{:02X}", CONFLICT.0, CONFLICT.1, CONFLICT.2);
        assert!(parse_svg(&svg)
            .iter()
            .any(|e| e.get("stroke") == Some(red.as_str())));

        // A bad plan: the error names the field, exit status 1.
        let text = std::fs::read_to_string(missions().join("mission.json")).unwrap();
        let bad = text.replacen("\"t1\": 60,", "", 1);
        let bad_path = missions().join(format!("bad-{}.json", std::process::id()));
        std::fs::write(&bad_path, bad).unwrap();
        let err = plot_err(bad_path.to_str().unwrap(), &png, &[]);
        std::fs::remove_file(&bad_path).unwrap();
        assert!(err.contains("legs[0].t1: missing"), "{err}");
        // `--at` is for plans, `--set` for specs.
        let err = plot_err("examples/uav.corners", &png, &["--at", "3"]);
        assert!(err.contains("--at is for plans"));
        let err = plot_err("examples/missions/mission.json", &png, &["--set", "R=1"]);
        assert!(err.contains("--set is for specs"));
    }
}
