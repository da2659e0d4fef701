//! Drawing a [`MissionFigure`]: the raster, cells, obstacles, legs, manoeuvres and legend.

use super::*;

impl MissionFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let p = self.frame.plot;
        let (pl, pt) = (p.left as i32, p.top as i32);
        let (pr, pb) = (pl + p.width as i32, pt + p.height as i32);
        let mut chart = draw::raster_area(
            root,
            self.frame.window,
            p,
            MISSION_RIGHT,
            &self.frame.raster,
        )?;
        let colour = |conflict: bool, normal: RGBColor| if conflict { CONFLICT } else { normal };
        let closed = |pts: &[(f64, f64)]| {
            let mut v: Vec<(i32, i32)> = pts.iter().map(|&q| px(q)).collect();
            if let Some(&first) = v.first() {
                v.push(first);
            }
            v
        };
        for c in &self.corridors {
            if c.pixels.len() >= 3 {
                root.draw(&PathElement::new(
                    closed(&c.pixels),
                    colour(c.conflict, CORRIDOR).stroke_width(2),
                ))
                .map_err(draw_err)?;
            }
        }
        let bounds = self.frame.plot_bounds();
        for c in &self.cells {
            let col = colour(c.conflict, CELL);
            for line in &c.outline {
                root.draw(&PathElement::new(
                    line.iter().map(|&q| px(q)).collect::<Vec<_>>(),
                    col.stroke_width(3),
                ))
                .map_err(draw_err)?;
            }
            let (a, b) = (self.to_pixel(c.drift[0]), self.to_pixel(c.drift[1]));
            if let Some((ca, cb)) = clip::clip_segment(a, b, bounds) {
                root.draw(&PathElement::new(vec![px(ca), px(cb)], col.stroke_width(1)))
                    .map_err(draw_err)?;
                if cb == b && (b.0 - a.0).hypot(b.1 - a.1) > 4.0 {
                    root.draw(&Polygon::new(arrow_head(a, b), col.filled()))
                        .map_err(draw_err)?;
                }
            }
        }
        for o in &self.obstacles {
            let col = colour(o.conflict, OBSTACLE);
            let pts: Vec<(f64, f64)> = o.vertices.iter().map(|&q| self.to_pixel(q)).collect();
            if pts.len() == 1 {
                let (x, y) = px(pts[0]);
                if bounds[0] <= pts[0].0
                    && pts[0].0 <= bounds[1]
                    && bounds[2] <= pts[0].1
                    && pts[0].1 <= bounds[3]
                {
                    root.draw(&Rectangle::new(
                        [
                            (x - MAST_HALF, y - MAST_HALF),
                            (x + MAST_HALF, y + MAST_HALF),
                        ],
                        col.filled(),
                    ))
                    .map_err(draw_err)?;
                }
            } else {
                // Buildings are drawn by their clipped bounding hull's outline and fill.
                let clipped = clip_polygon(&pts, bounds);
                if clipped.len() >= 3 {
                    root.draw(&Polygon::new(
                        clipped.iter().map(|&q| px(q)).collect::<Vec<_>>(),
                        col.filled(),
                    ))
                    .map_err(draw_err)?;
                }
            }
        }
        for line in &self.legs {
            root.draw(&PathElement::new(
                line.iter().map(|&q| px(q)).collect::<Vec<_>>(),
                LEG.stroke_width(LEG_WIDTH),
            ))
            .map_err(draw_err)?;
        }
        for line in &self.conflict_parts {
            root.draw(&PathElement::new(
                line.iter().map(|&q| px(q)).collect::<Vec<_>>(),
                CONFLICT.stroke_width(CONFLICT_WIDTH),
            ))
            .map_err(draw_err)?;
        }
        for (line, hit) in &self.paths {
            root.draw(&DashedPathElement::new(
                line.iter().map(|&q| px(q)).collect::<Vec<_>>(),
                9,
                6,
                colour(*hit, TRAJECTORY).stroke_width(2),
            ))
            .map_err(draw_err)?;
        }
        if let Some(v) = self.vehicle {
            let q = self.to_pixel(v);
            if bounds[0] <= q.0 && q.0 <= bounds[1] && bounds[2] <= q.1 && q.1 <= bounds[3] {
                root.draw(&Circle::new(px(q), DOT_RADIUS + 1, VEHICLE.filled()))
                    .map_err(draw_err)?;
            }
        }
        root.draw(&Rectangle::new([(pl, pt), (pr, pb)], BLACK.stroke_width(1)))
            .map_err(draw_err)?;
        draw::axes_and_title(
            root,
            &mut chart,
            &self.title,
            p,
            ("x (east)", "y (north)"),
            6,
        )?;
        self.draw_legend(root, pr + 18, pt + 8)
    }

    fn draw_legend<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        lx: i32,
        ty: i32,
    ) -> Result<(), PlotError> {
        let at = draw::tick_label(self.at);
        let entries = [
            "straight leg".to_string(),
            "manoeuvre path".to_string(),
            "manoeuvre unsafe region".to_string(),
            "side-view corridor".to_string(),
            format!("cell at t = {at}, drift"),
            "ground obstacle".to_string(),
            "conflict".to_string(),
            format!("vehicle at t = {at}"),
        ];
        draw::legend_rows(root, (lx, ty), 18, &entries, |k, a, b| {
            let (lx, y) = a;
            let (sw, sh) = (b.0 - a.0, b.1 - a.1);
            let mid = vec![(lx, y + sh / 2), (lx + sw, y + sh / 2)];
            match k {
                0 => root.draw(&PathElement::new(mid, LEG.stroke_width(LEG_WIDTH))),
                1 => root.draw(&DashedPathElement::new(
                    mid,
                    9,
                    6,
                    TRAJECTORY.stroke_width(2),
                )),
                2 => root.draw(&Rectangle::new([a, b], UNSAFE.filled())),
                3 => root.draw(&Rectangle::new([a, b], CORRIDOR.stroke_width(2))),
                4 => root.draw(&Rectangle::new([a, b], CELL.stroke_width(3))),
                5 => root.draw(&Rectangle::new([a, b], OBSTACLE.filled())),
                6 => root.draw(&PathElement::new(
                    mid,
                    CONFLICT.stroke_width(CONFLICT_WIDTH),
                )),
                _ => root.draw(&Circle::new(
                    (lx + sw / 2, y + sh / 2),
                    DOT_RADIUS + 1,
                    VEHICLE.filled(),
                )),
            }
            .map_err(draw_err)?;
            Ok(())
        })
    }
}

impl Picture for MissionFigure {
    fn size(&self) -> (u32, u32) {
        self.frame.size
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        self.draw(root)
    }
}

/// A filled arrow head at `b`, pointing from `a` (pixels).
fn arrow_head(a: (f64, f64), b: (f64, f64)) -> Vec<(i32, i32)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let n = dx.hypot(dy);
    let (ux, uy) = (dx / n, dy / n);
    let (l, w) = (10.0, 4.0);
    vec![
        px(b),
        px((b.0 - l * ux - w * uy, b.1 - l * uy + w * ux)),
        px((b.0 - l * ux + w * uy, b.1 - l * uy - w * ux)),
    ]
}
