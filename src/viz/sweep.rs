//! A study's maps in Rerun (`sweep --rerun`, `docs/viewer.md`): each map of
//! [`super::map::Map`] (one metric over the first two keys) as an image with its axes, beside
//! the time series of one grid point.
//!
//! Entity layout, per map `m` (static, in the image's pixel frame):
//! - `sweep/{m}/image`: the map, [`super::map::CELL`] pixels per grid point;
//! - `sweep/{m}/ticks`: tick labels, the second key's values below, the first key's to the left;
//! - `sweep/{m}/axes`: the axis titles (the keys) and the map's title;
//! - `sweep/{m}/colorbar`: the colour scale right of the map, with its end values;
//! - `sweep/point/...`: the chosen grid point's run, as `run --rerun` logs its series.

use rerun::blueprint::{Blueprint, BlueprintActivation, Grid, Horizontal, Spatial2DView, Vertical};

use super::error::{VizError, log_err};
use super::layout::Tab;
use super::map::{CELL, Map, sequential_rgb};
use super::sink::{RerunSink, TIMELINE, with_panels};

/// Height of the colour bar in pixels (one row per colour), and its width.
const BAR: (usize, usize) = (64, 16);

impl RerunSink {
    /// Logs one map (module doc for the entities).
    pub fn log_map(&self, m: &Map) -> Result<(), VizError> {
        let rec = self.stream();
        let base = format!("sweep/{}", m.name);
        let (w, h) = m.size();
        let dims = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
        rec.log_static(
            format!("{base}/image").as_str(),
            &rerun::Image::from_rgb24(m.rgb(), [dims(w), dims(h)]),
        )
        .map_err(log_err)?;
        let label_points = |path: String, items: Vec<([f32; 2], String)>| {
            let (pos, text): (Vec<[f32; 2]>, Vec<String>) = items.into_iter().unzip();
            rec.log_static(
                path.as_str(),
                &rerun::Points2D::new(pos)
                    .with_labels(text)
                    .with_show_labels(true)
                    .with_radii([rerun::Radius::new_ui_points(1.5)])
                    .with_colors([rerun::Color::from_rgb(230, 230, 230)]),
            )
            .map_err(log_err)
        };
        label_points(format!("{base}/ticks"), m.ticks())?;
        let cell = CELL as f32;
        label_points(
            format!("{base}/axes"),
            vec![
                (
                    [w as f32 / 2.0, h as f32 + 1.4 * cell],
                    m.columns.key.clone(),
                ),
                // The first key above its ticks, the title a line above it: a long key name
                // reaches over the map's left edge without covering the title.
                ([-1.5 * cell, -0.6 * cell], m.rows.key.clone()),
                ([w as f32 / 2.0, -1.5 * cell], m.title.clone()),
            ],
        )?;
        // The colour bar: top row the largest value.
        let (rows, width) = BAR;
        let bar: Vec<u8> = (0..rows)
            .flat_map(|y| {
                let c = sequential_rgb(1.0 - y as f64 / (rows - 1) as f64);
                std::iter::repeat_n(c, width).flatten()
            })
            .collect();
        let (lo, hi) = m.range();
        let x0 = w as f32 + 0.5 * cell;
        let scale = h as f32 / rows as f32;
        rec.log_static(
            format!("{base}/colorbar").as_str(),
            &rerun::Transform3D::from_translation([x0, 0.0, 0.0]).with_scale([scale, scale, 1.0]),
        )
        .map_err(log_err)?;
        rec.log_static(
            format!("{base}/colorbar/image").as_str(),
            &rerun::Image::from_rgb24(bar, [dims(width), dims(rows)]),
        )
        .map_err(log_err)?;
        let fmt = |v: f64| format!("{v:.3}");
        label_points(
            format!("{base}/colorbar_ticks"),
            vec![
                ([x0 + 2.2 * cell, 0.0], fmt(hi)),
                ([x0 + 2.2 * cell, h as f32], fmt(lo)),
            ],
        )
    }

    /// Sends the sweep layout: the maps on the left (stacked when there are at most three, else
    /// in a grid of two columns, so that a study of seven metrics keeps its maps readable), the
    /// chosen grid point's run (`tabs` of its channels under `sweep/point/`) on the right.
    pub fn send_sweep_blueprint(&self, maps: &[Map], tabs: &[Tab]) -> Result<(), VizError> {
        let views = maps.iter().map(|m| {
            Spatial2DView::new(m.title.clone())
                .with_origin(format!("sweep/{}", m.name))
                .into()
        });
        let left = if maps.len() <= 3 {
            Vertical::new(views).into()
        } else {
            Grid::new(views).with_grid_columns(2).into()
        };
        // The point's series only: no rig, so no eye.
        let point = super::sink::run_container("sweep/point/", tabs, None, &mut Vec::new());
        with_panels(
            Blueprint::new(Horizontal::new([left, point]).with_column_shares([1.2, 1.0])),
            TIMELINE,
        )
        .send(self.stream(), BlueprintActivation::default())
        .map_err(log_err)
    }
}
