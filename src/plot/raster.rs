//! The raster: the safe/unsafe verdict of every pixel cell of the plot area.

/// Unsafe/safe verdicts of the plot area's cells, one cell per pixel, row 0 at the top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Raster {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `cells[row * width + col]`: is the cell's centre unsafe?
    pub cells: Vec<bool>,
}

impl Raster {
    /// The verdict of the cell in column `col`, row `row` (row 0 at the top).
    pub fn get(&self, col: usize, row: usize) -> bool {
        self.cells[row * self.width + col]
    }

    /// Runs of unsafe cells `(row, first col, last col + 1, rows)`, each run of a row merged
    /// with the same run of the rows just below it: the rectangles that cover the unsafe cells.
    pub fn unsafe_rects(&self) -> Vec<(usize, usize, usize, usize)> {
        let mut done = Vec::new();
        // Open rectangles: (col0, col1, first row, rows).
        let mut open: Vec<(usize, usize, usize, usize)> = Vec::new();
        for row in 0..self.height {
            let runs = self.row_runs(row);
            let mut next = Vec::with_capacity(runs.len());
            for (a, b) in runs {
                if let Some(i) = open.iter().position(|o| o.0 == a && o.1 == b) {
                    let o = open.swap_remove(i);
                    next.push((a, b, o.2, o.3 + 1));
                } else {
                    next.push((a, b, row, 1));
                }
            }
            done.extend(open.drain(..).map(|(a, b, r, n)| (r, a, b, n)));
            open = next;
        }
        done.extend(open.drain(..).map(|(a, b, r, n)| (r, a, b, n)));
        done.sort_unstable();
        done
    }

    fn row_runs(&self, row: usize) -> Vec<(usize, usize)> {
        let cells = &self.cells[row * self.width..(row + 1) * self.width];
        let mut runs = Vec::new();
        let mut start = None;
        for (col, &u) in cells.iter().enumerate() {
            match (u, start) {
                (true, None) => start = Some(col),
                (false, Some(a)) => {
                    runs.push((a, col));
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(a) = start {
            runs.push((a, self.width));
        }
        runs
    }
}
