//! The Rerun sink (feature `viz`): logs finished [`RunOutput`]s column-wise.

use rerun::blueprint::{
    BarChartView, Blueprint, BlueprintActivation, ContainerLike, Grid, Horizontal, Spatial3DView,
    Tabs, TextDocumentView, TextLogView, TimePanel, TimeSeriesView, Vertical,
};
use rerun::{RecordingStream, TimeColumn};

use super::RerunMode;
use super::error::{VizError, log_err};
use super::eye::{self, EyeFrame, STRING_SHOWN_BELOW_FLOOR};
use super::layout::{Plot, Tab};
use super::rig;
use crate::prototype::urdf_gen::{RigDrawing, names};
use crate::results::RunOutput;
use crate::scenario::Scenario;

/// The time line of every logged series.
pub const TIMELINE: &str = "sim_time";

/// An open recording; [`RerunSink::finish`] flushes it (the `.rrd` footer is written on drop
/// of the stream as well, so an error exit loses nothing already logged).
pub struct RerunSink {
    rec: RecordingStream,
}

impl RerunSink {
    /// Opens a recording for `mode`. `spawn` and `connect` fail with a one-line error when no
    /// viewer can be started or reached, instead of hanging.
    pub fn open(mode: &RerunMode) -> Result<Self, VizError> {
        let builder = rerun::RecordingStreamBuilder::new("rackdrill");
        let opened = match mode {
            RerunMode::Save(path) => {
                if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                    std::fs::create_dir_all(dir).map_err(|e| VizError::Open {
                        mode: format!("save={}", path.display()),
                        reason: e.to_string(),
                    })?;
                }
                builder.save(path)
            }
            RerunMode::Spawn => {
                if which_rerun().is_none() {
                    return Err(VizError::Open {
                        mode: "spawn".into(),
                        reason: "no `rerun` viewer on PATH (pip install rerun-sdk==0.36.3), or use --rerun save=FILE.rrd"
                            .into(),
                    });
                }
                builder.spawn()
            }
            RerunMode::Connect(None) => builder.connect_grpc(),
            RerunMode::Connect(Some(url)) => builder.connect_grpc_opts(url.clone()),
        };
        let rec = opened.map_err(|e| VizError::Open {
            mode: format!("{mode:?}"),
            reason: e.to_string(),
        })?;
        Ok(Self::with_stream(rec))
    }

    /// Wraps an existing stream (e.g. a memory sink in tests).
    pub fn with_stream(rec: RecordingStream) -> Self {
        Self { rec }
    }

    /// The underlying stream.
    pub fn stream(&self) -> &RecordingStream {
        &self.rec
    }

    /// Sends the layout of one run (`run`, and the sweep's chosen grid point): the 3D rig
    /// above the events, when `world` is logged, beside one tab per quantity of `tabs`, each
    /// a grid of plots of one unit. Entities under `prefix` as [`Self::log_series`] and
    /// [`Self::log_world`] log them.
    pub fn send_run_blueprint(
        &self,
        prefix: &str,
        tabs: &[Tab],
        world: Option<RigView>,
    ) -> Result<(), VizError> {
        let mut eyes = Vec::new();
        let root = run_container(prefix, tabs, world, &mut eyes);
        eye::send(
            &self.rec,
            &with_panels(Blueprint::new(root), TIMELINE),
            &eyes,
        )
    }

    /// Sends the layout of `validate`: one tab per case of `cases`, each with the case's
    /// agreement table (logged by [`Self::log_text`] at `cases/{case}/agreement`), the 3D rig
    /// when the case logged one, and one plot per compared signal.
    pub fn send_validate_blueprint(&self, cases: &[CaseLayout]) -> Result<(), VizError> {
        let mut eyes = Vec::new();
        let mut tabs: Vec<ContainerLike> = Vec::with_capacity(cases.len());
        for c in cases {
            let prefix = format!("cases/{}/", c.case);
            let table = TextDocumentView::new("agreement table")
                .with_origin(format!("{prefix}agreement"))
                .into();
            let left: ContainerLike = match c.world {
                Some(frame) => Vertical::new([rig_view(&prefix, frame, &mut eyes), table])
                    .with_row_shares([1.0, 1.0])
                    .into(),
                None => table,
            };
            tabs.push(if c.plots.is_empty() {
                Vertical::new([left]).with_name(c.case.clone()).into()
            } else {
                Horizontal::new([left, plot_grid(&prefix, &c.plots).into()])
                    .with_column_shares([1.0, 1.6])
                    .with_name(c.case.clone())
                    .into()
            });
        }
        eye::send(
            &self.rec,
            &with_panels(Blueprint::new(Tabs::new(tabs)), TIMELINE),
            &eyes,
        )
    }

    /// Logs `markdown` as a static text document at `path`.
    pub fn log_text(&self, path: &str, markdown: &str) -> Result<(), VizError> {
        self.rec
            .log_static(
                path,
                &rerun::TextDocument::new(markdown).with_media_type(rerun::MediaType::markdown()),
            )
            .map_err(log_err)
    }

    /// Sends a comparison layout: one time-series plot per channel of `channels`, holding
    /// that channel of every case, as [`Self::log_series`] logs it with prefix
    /// `{prefix}{case}/` (`compare/vertical/plots/bit_speed/...` beside
    /// `compare/horizontal/plots/bit_speed/...`).
    pub fn send_compare_blueprint(
        &self,
        prefix: &str,
        cases: &[&str],
        channels: &[&str],
    ) -> Result<(), VizError> {
        let views = channels.iter().map(|c| {
            let contents = cases
                .iter()
                .map(|case| format!("+ /{prefix}{case}/plots/{c}/**"));
            TimeSeriesView::new(*c).with_contents(contents).into()
        });
        with_panels(Blueprint::new(Vertical::new(views)), TIMELINE)
            .send(&self.rec, BlueprintActivation::default())
            .map_err(log_err)
    }

    /// Logs every record channel of `out` as `{prefix}plots/{channel}/{model}`, in columns.
    pub fn log_series(&self, prefix: &str, out: &RunOutput) -> Result<(), VizError> {
        let model = model_slug(&out.model);
        for c in &out.record.channels {
            let path = format!("{prefix}plots/{}/{model}", c.name);
            self.rec
                .log_static(
                    path.as_str(),
                    &rerun::SeriesLines::new()
                        .with_names([format!("{} [{}] {model}", c.name, c.unit)]),
                )
                .map_err(log_err)?;
            let times = TimeColumn::new_duration_secs(TIMELINE, out.record.time.iter().copied());
            let scalars = rerun::Scalars::new(c.values.iter().copied())
                .columns_of_unit_batches()
                .map_err(log_err)?;
            self.rec
                .send_columns(path.as_str(), [times], scalars)
                .map_err(log_err)?;
        }
        Ok(())
    }

    /// Logs the rig in 3D (`{prefix}world/...`) from its URDF `drawing` (`super::rig`): every
    /// link's geometry in its frame, the joints moving with the record (derrick, carriage,
    /// pinions), the tooth-pair forces and the pinions' load shares where the record has the
    /// gear channels, and the top of the string as `segments` line segments below the top
    /// drive, each coloured by the axial force interpolated linearly in depth from the hook
    /// load at the top to the buoyed BHA weight at the bottom (`bha_position`). Returns
    /// `None`, logging nothing, for a record without the rig's channels (a BHA run), else
    /// the rig's view.
    pub fn log_world(
        &self,
        prefix: &str,
        s: &Scenario,
        drawing: &RigDrawing,
        out: &RunOutput,
        segments: usize,
    ) -> Result<Option<RigView>, VizError> {
        let r = &out.record;
        let (Some(top), Some(hook)) = (r.get("top_drive_position"), r.get("hook_load")) else {
            return Ok(None);
        };
        let bha = r.get("bha_position").unwrap_or(top);
        self.rec
            .log_static(
                format!("{prefix}world").as_str(),
                &rerun::ViewCoordinates::RIGHT_HAND_Z_UP(),
            )
            .map_err(log_err)?;
        rig::log_geometry(&self.rec, prefix, drawing)?;
        let motion = rig::Motion::of(r, &drawing.robot, top);
        rig::log_joints(&self.rec, prefix, drawing, &motion, TIMELINE, &r.time)?;
        let gear = rig::log_tooth_loads(&self.rec, prefix, drawing, &motion, r, TIMELINE)?;
        // The string in the top drive's frame, from its origin down to the BHA, cut at
        // `STRING_SHOWN_BELOW_FLOOR` derrick heights below the floor.
        let td = rig::link_height(&drawing.tree, names::TOP_DRIVE, &motion);
        let z_cut = -STRING_SHOWN_BELOW_FLOOR * s.rig.derrick.height;
        let length = s.drillstring.length;
        let n = segments.max(1);
        let bottom_load = s.drillstring.bha_mass
            * s.simulation.gravity
            * (1.0 - s.mud.density / s.drillstring.density);
        let f_max = hook.iter().fold(bottom_load, |m, v| m.max(v.abs()));
        let mut strips = Vec::with_capacity(r.len() * n);
        let mut colors = Vec::with_capacity(r.len() * n);
        for k in 0..r.len() {
            let zb = bha[k] - top[k] - length;
            let shown = zb.max(z_cut - td[k]).min(0.0);
            for i in 0..n {
                let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
                let (za, zb2) = (a * shown, b * shown);
                strips.push(vec![[0.0f32, 0.0, za as f32], [0.0f32, 0.0, zb2 as f32]]);
                // The axial force at the segment's middle, linear in depth along the whole
                // string from the hook load to the buoyed BHA weight.
                let depth = 0.5 * (za + zb2) / zb;
                let force = hook[k] + (bottom_load - hook[k]) * depth;
                colors.push(force_color(force / f_max));
            }
        }
        let path = format!("{prefix}world/rig/string");
        self.rec
            .log_static(
                path.as_str(),
                &rerun::CoordinateFrame::new(rig::frame(prefix, names::TOP_DRIVE)),
            )
            .map_err(log_err)?;
        let string = rerun::LineStrips3D::new(strips)
            .with_colors(colors)
            .columns(std::iter::repeat_n(n, r.len()))
            .map_err(log_err)?;
        self.rec
            .send_columns(
                path.as_str(),
                [TimeColumn::new_duration_secs(
                    TIMELINE,
                    r.time.iter().copied(),
                )],
                string,
            )
            .map_err(log_err)?;
        Ok(Some(RigView {
            eye: EyeFrame::rig(s),
            gear,
        }))
    }

    /// Logs a text event at time `t`.
    pub fn log_event(&self, prefix: &str, t: f64, level: &str, text: &str) -> Result<(), VizError> {
        self.rec.set_duration_secs(TIMELINE, t);
        self.rec
            .log(
                format!("{prefix}events").as_str(),
                &rerun::TextLog::new(text).with_level(level),
            )
            .map_err(log_err)
    }

    /// Flushes everything to the sink.
    pub fn finish(self) -> Result<(), VizError> {
        self.rec.flush_blocking().map_err(log_err)
    }
}

/// `analytical (forced bit)` -> `analytical_forced_bit`: one entity-path segment.
fn model_slug(model: &str) -> String {
    model
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect::<String>()
        .split('_')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

/// Blue (compression) through white (zero) to red (full tension), for `x` in [-1, 1]
/// ([`super::colormap::diverging_rgb`]).
pub(super) fn force_color(x: f64) -> rerun::Color {
    let [r, g, b] = super::colormap::diverging_rgb(x, 1.0);
    rerun::Color::from_rgb(r, g, b)
}

fn which_rerun() -> Option<std::path::PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join("rerun"))
            .find(|p| p.is_file())
    })
}

/// `bp` with the panels every layout of the sink opens with: the blueprint tree and the
/// selection panel collapsed, so that the views get the window, and the time panel collapsed
/// to its controls on `timeline`, the time cursor following the data to its end (a cursor
/// left at the start narrows the plots of the `md_mm` sequence to a few millimetres).
pub(super) fn with_panels(bp: Blueprint, timeline: &str) -> Blueprint {
    use rerun::blueprint::components::{PanelState, PlayState};
    use rerun::blueprint::{BlueprintPanel, SelectionPanel};
    bp.with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_state(PanelState::Collapsed)
                .with_timeline(timeline)
                .with_play_state(PlayState::Following),
        )
}

/// One tab of the `validate` layout.
#[derive(Debug, Clone)]
pub struct CaseLayout {
    /// Case name (entities under `cases/{case}/`).
    pub case: String,
    /// The case's 3D rig, when the case logged one.
    pub world: Option<RigView>,
    /// One plot per compared signal.
    pub plots: Vec<Plot>,
}

/// The 3D view of the rig under `prefix`, its eye at `world.eye`, and with a gear, a close-up
/// on the pinions that rides with the carriage (the view's origin is the tooth-force arrows'
/// entity, in the carriage's frame; the mast legs left out) beside a bar chart of the pinions' load shares. The eyes
/// are pushed onto `eyes` for [`eye::send`].
fn rig_view(
    prefix: &str,
    world: RigView,
    eyes: &mut Vec<(rerun::EntityPath, EyeFrame)>,
) -> ContainerLike {
    let view: ContainerLike = Spatial3DView::new("rig")
        .with_origin(format!("{prefix}world"))
        .into();
    if let Some(path) = eye::view_path(&view) {
        eyes.push((path, world.eye));
    }
    let Some(gear_eye) = world.gear else {
        return view;
    };
    let pinions: ContainerLike = Spatial3DView::new("pinions on the rack")
        .with_origin(format!("{prefix}world/rig/tooth_forces"))
        .with_contents([
            format!("+ /{prefix}world/**"),
            format!(
                "- /{prefix}world/rig/visual_geometries/{}/**",
                names::DERRICK
            ),
        ])
        .into();
    if let Some(path) = eye::view_path(&pinions) {
        eyes.push((path, gear_eye));
    }
    let bars = BarChartView::new("load share per pinion [%]")
        .with_origin(format!("{prefix}gear/load_share"))
        .into();
    Horizontal::new([view, pinions, bars])
        .with_column_shares([1.0, 1.2, 0.8])
        .into()
}

/// What a layout's 3D rig shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigView {
    /// The camera on the whole rig (world frame).
    pub eye: EyeFrame,
    /// With a compliant coupling's gear channels: the camera of the close-up on the pinions
    /// (carriage frame).
    pub gear: Option<EyeFrame>,
}

/// A grid of `plots`, each overlaying every model's series of its channels under `prefix`.
fn plot_grid(prefix: &str, plots: &[Plot]) -> Grid {
    let views = plots.iter().map(|p| {
        TimeSeriesView::new(p.title.clone())
            .with_contents(
                p.channels
                    .iter()
                    .map(|c| format!("+ /{prefix}plots/{c}/**")),
            )
            .into()
    });
    Grid::new(views)
}

/// The run layout's root (see [`RerunSink::send_run_blueprint`]); the rig view's eye, when
/// there is one, is pushed onto `eyes`.
pub(super) fn run_container(
    prefix: &str,
    tabs: &[Tab],
    world: Option<RigView>,
    eyes: &mut Vec<(rerun::EntityPath, EyeFrame)>,
) -> ContainerLike {
    let tabs: ContainerLike = Tabs::new(
        tabs.iter()
            .map(|t| plot_grid(prefix, &t.plots).with_name(t.name).into()),
    )
    .into();
    let events = TextLogView::new("events")
        .with_origin(format!("{prefix}events"))
        .into();
    if let Some(frame) = world {
        Horizontal::new([
            Vertical::new([rig_view(prefix, frame, eyes), events])
                .with_row_shares([3.0, 1.0])
                .into(),
            tabs,
        ])
        .with_column_shares([1.0, 2.2])
        .into()
    } else {
        Vertical::new([tabs, events])
            .with_row_shares([4.0, 1.0])
            .into()
    }
}
