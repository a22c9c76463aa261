//! The camera of a 3D view (the rig, the 3D string's well), sent with the blueprint.
//!
//! A 3D view without an eye of its own frames what the viewer's heuristic picks, and for a rig
//! tens of metres tall and 4 m wide that heuristic cut the crown off (docs/viewer.md).
//! The Python blueprint builder sets the eye as a view property
//! (`Spatial3DView(eye_controls=EyeControls3D(...))`); the Rust builder of `rerun` 0.36.3 has no
//! setter for it (`View::add_property` is crate-private). A view property is one archetype
//! logged in the blueprint's own store at `{view's blueprint path}/{archetype name}`, which is
//! what [`send`] adds: the builder's messages are taken from a memory stream, the eyes are
//! logged into a stream of the same blueprint store (same application and recording id), and
//! both go to the recording, followed by the builder's activation command. When `rerun` gains
//! a setter, [`send`] becomes `Blueprint::send` with the setter on each view.

use rerun::blueprint::components::Eye3DKind;
use rerun::blueprint::{Blueprint, BlueprintActivation, ContainerLike};
use rerun::external::re_sdk_types::blueprint::archetypes::EyeControls3D;
use rerun::log::LogMsg;
use rerun::{EntityPath, RecordingStream, RecordingStreamBuilder};

use super::error::{VizError, log_err};
use crate::scenario::Scenario;

/// How far below the drill floor the 3D rig draws the string, in derrick heights: the whole
/// string is hundreds of derrick heights long, and a view that framed it would show the rig
/// as a dot.
pub(super) const STRING_SHOWN_BELOW_FLOOR: f64 = 0.25;

/// The vertical field of view of the viewer's 3D eye, 55 degrees (`Eye::DEFAULT_FOV_Y` in
/// rerun's `crates/viewer/re_view_spatial/src/eye.rs`; the eye archetype has no field of view
/// to set).
const FOV_Y: f64 = 55.0 * std::f64::consts::PI / 180.0;

/// Where a 3D view looks from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EyeFrame {
    /// The eye, m (world frame, Z up).
    pub position: [f64; 3],
    /// The point the eye orbits and looks at, m.
    pub target: [f64; 3],
}

impl EyeFrame {
    /// The eye that sees all of `points` along `dir`: aimed at the middle of their bounding
    /// box, at the distance `d = R / sin(fov / 2)` at which the sphere of radius `R` (half the
    /// box's diagonal) around it touches the vertical field of view `fov`. The sphere holds
    /// the box whatever `dir`, and the view is at least as wide as it is tall, so every point
    /// is in the picture; a box much longer than it is wide fills `cos(fov / 2)` = 89 % of the
    /// height when seen side on.
    pub fn fitting(points: impl IntoIterator<Item = [f64; 3]>, dir: [f64; 3]) -> Self {
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in points {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        let target = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let radius = 0.5 * (0..3).map(|i| (hi[i] - lo[i]).powi(2)).sum::<f64>().sqrt();
        let d = radius / (0.5 * FOV_Y).sin();
        let n = dir.iter().map(|c| c * c).sum::<f64>().sqrt();
        let position = std::array::from_fn(|i| target[i] + d * dir[i] / n);
        Self { position, target }
    }

    /// The eye on the rig that [`super::RerunSink::log_world`] draws for `s` from the rig URDF
    /// (`docs/urdf.md`, "The rig's links"): the mast legs behind the rack (`y` from -3 m to
    /// 0), the carriage, motors and top drive in front of it (to `y = 2.5` m), `x` in [-2, 2] m,
    /// `z` from `STRING_SHOWN_BELOW_FLOOR H` below the floor, where the drawn string ends, to
    /// the crown `H`; seen from the top drive's side (+y), a little from +x, where the motors and
    /// the tooth-force arrows are, and from above.
    pub fn rig(s: &Scenario) -> Self {
        let h = s.rig.derrick.height;
        let corners = (0..8).map(|k| {
            [
                if k & 1 == 0 { -2.0 } else { 2.0 },
                if k & 2 == 0 { -3.0 } else { 2.5 },
                if k & 4 == 0 {
                    -STRING_SHOWN_BELOW_FLOOR * h
                } else {
                    h
                },
            ]
        });
        Self::fitting(corners, [0.45, 1.0, 0.12])
    }

    fn controls(&self) -> EyeControls3D {
        let f = |v: [f64; 3]| v.map(|c| c as f32);
        EyeControls3D::new()
            .with_kind(Eye3DKind::Orbital)
            .with_position(f(self.position))
            .with_look_target(f(self.target))
            .with_eye_up([0.0f32, 0.0, 1.0])
    }
}

/// The blueprint path of `view` when it is a view, for [`send`]'s list of eyes.
pub(super) fn view_path(view: &ContainerLike) -> Option<EntityPath> {
    match view {
        ContainerLike::View(v) => Some(v.blueprint_path()),
        _ => None,
    }
}

/// Sends `bp` to `rec` with each view of `eyes` looking from its [`EyeFrame`] (see the module
/// documentation for why this is not `Blueprint::send`).
pub(super) fn send(
    rec: &RecordingStream,
    bp: &Blueprint,
    eyes: &[(EntityPath, EyeFrame)],
) -> Result<(), VizError> {
    if eyes.is_empty() {
        return bp
            .send(rec, BlueprintActivation::default())
            .map_err(log_err);
    }
    let app = rec
        .store_info()
        .map(|i| i.application_id().clone())
        .ok_or_else(|| VizError::Log("the recording has no store info".into()))?;
    let (staging, staged) = RecordingStreamBuilder::new(app.clone())
        .memory()
        .map_err(log_err)?;
    bp.send(&staging, BlueprintActivation::default())
        .map_err(log_err)?;
    let msgs = staged.take();
    let cmd = msgs
        .iter()
        .find_map(|m| match m {
            LogMsg::BlueprintActivationCommand(c) => Some(c.clone()),
            _ => None,
        })
        .ok_or_else(|| VizError::Log("the blueprint builder sent no activation".into()))?;
    let mut out: Vec<LogMsg> = msgs
        .into_iter()
        .filter(|m| {
            !matches!(m, LogMsg::BlueprintActivationCommand(_)) && m.store_id() == &cmd.blueprint_id
        })
        .collect();
    let (props, logged) = RecordingStreamBuilder::new(app)
        .recording_id(cmd.blueprint_id.recording_id().clone())
        .blueprint()
        .memory()
        .map_err(log_err)?;
    // The builder's own time line for blueprint data.
    props.set_time_sequence("blueprint", 0);
    for (path, frame) in eyes {
        props
            .log(format!("{path}/EyeControls3D"), &frame.controls())
            .map_err(log_err)?;
    }
    out.extend(
        logged
            .take()
            .into_iter()
            .filter(|m| !matches!(m, LogMsg::SetStoreInfo(_)) && m.store_id() == &cmd.blueprint_id),
    );
    rec.send_blueprint(out, cmd);
    Ok(())
}
