//! A study's metric over its first two keys as a picture (`sweep --rerun`): one grid value per
//! cell, coloured, with the axis ticks of the grid's values. Pure functions, tested without
//! Rerun; the sink logs the image and its axes in the image's pixel frame.

/// Pixels per grid cell, each side: a 14 x 5 map is 560 x 200 pixels, large enough for the
/// viewer's nearest-neighbour magnification to keep the cells square-edged.
pub const CELL: usize = 40;

/// Colour of a cell without a value (a run that stopped, or no stick-slip period found).
pub const MISSING: [u8; 3] = [90, 90, 90];

/// One axis of a map: the key and the labels of its values, in grid order.
#[derive(Debug, Clone, PartialEq)]
pub struct MapAxis {
    /// The dotted scenario key (`drive.top_speed`).
    pub key: String,
    /// Each value as the study's CSV writes it.
    pub labels: Vec<String>,
}

/// One map of a study: a value per grid cell, `values[i * columns.labels.len() + j]` at row
/// value `i` and column value `j` (the grid order of `crate::study::Design::grid`: the first
/// key outer, so the first key runs up the rows and the second along the columns).
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// Entity name (the metric: `stick_fraction`).
    pub name: String,
    /// Title with unit (`stick_fraction [-]`).
    pub title: String,
    /// The second key: the columns left to right.
    pub columns: MapAxis,
    /// The first key: the rows bottom to top.
    pub rows: MapAxis,
    /// Values in grid order; `None` is drawn [`MISSING`].
    pub values: Vec<Option<f64>>,
}

/// A sequential colour map from dark blue (`x = 0`) through teal and yellow-green to yellow
/// (`x = 1`), piecewise linear between five stops read off matplotlib's viridis (0, 0.25,
/// 0.5, 0.75, 1): perceptually ordered, and distinct from the grey of [`MISSING`].
pub fn sequential_rgb(x: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let x = if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = x * 4.0;
    let i = (s.floor() as usize).min(3);
    let f = s - i as f64;
    let c = |k: usize| (STOPS[i][k] + f * (STOPS[i + 1][k] - STOPS[i][k])).round() as u8;
    [c(0), c(1), c(2)]
}

impl Map {
    /// The colour scale: `(min, max)` over the values present, so that a metric that varies
    /// by a small share of its size (a hook load of about 1 MN moving by 1 %) still spans the
    /// colours; `(min, min + 1)`, one colour, when the values differ by rounding only (a spread
    /// below 1e-9 of their size: the same frequency computed at each point), `(0, 1)` when
    /// there is none.
    pub fn range(&self) -> (f64, f64) {
        let (lo, hi) = self
            .values
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo > 1e-9 * hi.abs().max(lo.abs()) {
            (lo, hi)
        } else {
            (lo, lo + 1.0)
        }
    }

    /// Image width and height (pixels).
    pub fn size(&self) -> (usize, usize) {
        (
            self.columns.labels.len() * CELL,
            self.rows.labels.len() * CELL,
        )
    }

    /// The RGB image, row-major from the top-left pixel: the last row value on top, the first
    /// column value on the left, each grid cell [`CELL`] pixels square.
    pub fn rgb(&self) -> Vec<u8> {
        let (w, h) = self.size();
        let (lo, hi) = self.range();
        let (ns, nw) = (self.columns.labels.len(), self.rows.labels.len());
        let mut px = Vec::with_capacity(w * h * 3);
        for y in 0..h {
            let i = nw - 1 - y / CELL;
            for x in 0..w {
                let j = x / CELL;
                let c = self.values[i * ns + j]
                    .map_or(MISSING, |v| sequential_rgb((v - lo) / (hi - lo)));
                px.extend_from_slice(&c);
            }
        }
        px
    }

    /// Tick labels and their positions in the image's pixel frame (x right, y down): below
    /// the image, the centres of at most 5 columns (every `ceil(n / 5)`-th, the first one
    /// kept); left of it, every row's centre. The labels are the values as the CSV writes them.
    pub fn ticks(&self) -> Vec<([f32; 2], String)> {
        let (_, h) = self.size();
        let half = CELL as f32 / 2.0;
        let every = self.columns.labels.len().div_ceil(5).max(1);
        let mut t: Vec<([f32; 2], String)> = self
            .columns
            .labels
            .iter()
            .enumerate()
            .filter(|(j, _)| j % every == 0)
            .map(|(j, s)| ([(j * CELL) as f32 + half, h as f32 + half], s.clone()))
            .collect();
        let nw = self.rows.labels.len();
        t.extend(self.rows.labels.iter().enumerate().map(|(i, w)| {
            (
                [-1.5 * CELL as f32, ((nw - 1 - i) * CELL) as f32 + half],
                w.clone(),
            )
        }));
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(key: &str, labels: &[&str]) -> MapAxis {
        MapAxis {
            key: key.into(),
            labels: labels.iter().map(|s| (*s).to_owned()).collect(),
        }
    }

    fn map() -> Map {
        Map {
            name: "stick_fraction".into(),
            title: "stick_fraction [-]".into(),
            columns: axis("drive.top_speed", &["4", "17", "30"]),
            rows: axis("axial.applied_wob", &["50000", "150000"]),
            // WOB 50 kN: 0, 0.5, missing; WOB 150 kN: 1, 0.25, 0.
            values: vec![Some(0.0), Some(0.5), None, Some(1.0), Some(0.25), Some(0.0)],
        }
    }

    #[test]
    fn colour_stops() {
        assert_eq!(sequential_rgb(0.0), [68, 1, 84]);
        assert_eq!(sequential_rgb(1.0), [253, 231, 37]);
        assert_eq!(sequential_rgb(0.5), [33, 145, 140]);
        // Halfway between the first two stops, rounded.
        assert_eq!(sequential_rgb(0.125), [64, 42, 112]);
        assert_eq!(sequential_rgb(f64::NAN), [68, 1, 84]);
    }

    /// The top-left cell is the highest WOB at the lowest speed (value 1: the top colour);
    /// the bottom-right is the lowest WOB at the highest speed (missing: grey).
    #[test]
    fn image_orientation() {
        let m = map();
        assert_eq!(m.range(), (0.0, 1.0));
        let level = Map {
            values: vec![Some(2.0), Some(3.0), None, Some(2.5), Some(2.0), Some(2.0)],
            ..map()
        };
        assert_eq!(level.range(), (2.0, 3.0));
        let flat = Map {
            values: vec![Some(7.0), Some(7.0 + 1e-14), None, None, None, None],
            ..map()
        };
        assert_eq!(flat.range(), (7.0, 8.0));
        let (w, h) = m.size();
        assert_eq!((w, h), (3 * CELL, 2 * CELL));
        let px = m.rgb();
        assert_eq!(px.len(), w * h * 3);
        let at = |x: usize, y: usize| -> [u8; 3] {
            let k = 3 * (y * w + x);
            [px[k], px[k + 1], px[k + 2]]
        };
        assert_eq!(at(0, 0), sequential_rgb(1.0));
        assert_eq!(at(w - 1, h - 1), MISSING);
        assert_eq!(at(CELL, h - 1), sequential_rgb(0.5));
        assert_eq!(at(CELL, 0), sequential_rgb(0.25));
    }

    #[test]
    fn tick_labels_are_the_values() {
        let labels: Vec<String> = map().ticks().into_iter().map(|(_, l)| l).collect();
        assert_eq!(labels, ["4", "17", "30", "50000", "150000"]);
        // Eight columns: every second one.
        let m = Map {
            columns: axis("k", &["1", "2", "3", "4", "5", "6", "7", "8"]),
            rows: axis("w", &["50000"]),
            values: vec![None; 8],
            ..map()
        };
        let labels: Vec<String> = m.ticks().into_iter().map(|(_, l)| l).collect();
        assert_eq!(labels, ["1", "3", "5", "7", "50000"]);
    }
}
