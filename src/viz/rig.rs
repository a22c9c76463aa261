//! The rig drawn from its URDF (`docs/viewer.md`, "The rig from its URDF"): every link's
//! `<visual>` geometry in the link's own transform frame, as Rerun's URDF loader lays it out
//! (`visual_geometries/{link}/{visual}`, one `CoordinateFrame` per link), and one `Transform3D`
//! per joint from its parent link's frame to its child's, animated along the run's time line
//! from the record; at the loaded tooth pairs an arrow of the normal force, and per pinion a
//! bar of its share of the load.
//!
//! The Rust SDK of this build has no data loaders (`docs/urdf.md`, "Viewing"), so the sink
//! logs the URDF's geometry itself, from the drawing's parsed robot and mesh bytes.

use rapier3d_f64::glamx::{DQuat, DVec3};
use rerun::{RecordingStream, TimeColumn};
use urdf_rs::{Geometry, JointType, Robot};

use super::error::{VizError, log_err};
use super::eye::EyeFrame;
use crate::prototype::urdf_gen::{RigDrawing, names};
use crate::prototype::urdf_loader::{KinematicTree, pose_of};
use crate::results::Record;

/// Length of the arrow of the largest tooth normal force of the run (m): under half the
/// reference rig's pinion spacing (0.64 m), so that neighbouring pinions' arrows stay apart.
const ARROW_LENGTH: f64 = 0.3;

/// A sum of the pinions' mesh forces below this fraction of the run's largest is a load
/// reversal crossing the backlash: the shares are undefined there and drawn as zeros.
const SHARE_MIN_LOAD: f64 = 0.05;

/// The transform frame of link `link` of the rig logged under `prefix`: the link's name, after
/// the prefix (each `validate` case draws its own rig).
pub(super) fn frame(prefix: &str, link: &str) -> String {
    format!("{prefix}{link}")
}

/// A URDF `<origin>` as a translation and a rotation (the loader's [`pose_of`]).
fn origin(o: &urdf_rs::Pose) -> (DVec3, DQuat) {
    let p = pose_of(o);
    (p.translation, p.rotation)
}

fn f32s(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn quat(q: DQuat) -> rerun::Quaternion {
    rerun::Quaternion::from_xyzw([q.x as f32, q.y as f32, q.z as f32, q.w as f32])
}

/// The rig's joint coordinates over the record, as the drawing moves the joints.
pub(super) struct Motion {
    /// The derrick's deflection, up positive (m): the derrick's joint to the world.
    derrick: Vec<f64>,
    /// The carriage's coordinate on its guide (m): its roll along the rack,
    /// `top_drive_position - derrick_deflection`, less the constant that centres the pinion
    /// row's travel of the run on the rack's teeth.
    guide: Vec<f64>,
    /// Where along the rack's teeth the guide's zero lies (m): the pinion at guide coordinate
    /// `q` and offset `z` on the carriage is at `q + z - rack_zero` from the rack's mesh frame.
    rack_zero: f64,
    /// Each pinion joint's offset along the guide on the carriage (m), pinion 1 first.
    pinions: Vec<f64>,
}

impl Motion {
    /// The motion of `r` (a record with the rig's channels) on the rig of `robot`.
    pub(super) fn of(r: &Record, robot: &Robot, top: &[f64]) -> Self {
        let derrick = r
            .get("derrick_deflection")
            .map_or_else(|| vec![0.0; top.len()], <[f64]>::to_vec);
        let roll: Vec<f64> = top.iter().zip(&derrick).map(|(s, d)| s - d).collect();
        let guide_z = joint(robot, names::CARRIAGE_GUIDE).map_or(0.0, |j| j.origin.xyz[2]);
        // The rack's mesh frame is its first visual's origin (the generated rig's and the
        // shipped rigs' rack mesh, `urdf_gen::rig_meshes`).
        let rack_z = robot
            .links
            .iter()
            .find(|l| l.name == names::RACK)
            .and_then(|l| l.visual.first())
            .map_or(guide_z, |v| v.origin.xyz[2]);
        let pinions = pinion_offsets(robot);
        let span = pinions.last().copied().unwrap_or(0.0) - pinions.first().copied().unwrap_or(0.0);
        let (lo, hi) = roll
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
                (a.min(*s), b.max(*s))
            });
        let shift = if lo.is_finite() { 0.5 * (lo + hi) } else { 0.0 };
        // Row centre at the rack's centre at mid travel: `q + span / 2 = rack_z - guide_z`.
        let centre = rack_z - guide_z - 0.5 * span;
        Self {
            derrick,
            guide: roll.iter().map(|s| s - shift + centre).collect(),
            rack_zero: rack_z - guide_z,
            pinions,
        }
    }
}

/// The world height of `link`'s frame at each sample (m): its height with every joint at zero
/// (`KinematicTree::zero_poses`), plus the derrick's deflection, plus the carriage's
/// displacement along its guide's axis in the world when the link rides on the carriage.
pub(super) fn link_height(tree: &KinematicTree, link: &str, m: &Motion) -> Vec<f64> {
    let poses = tree.zero_poses();
    let l = tree.link(link);
    let z = l.map_or(0.0, |l| poses[l].translation.z);
    // The joints from `link` up to the root.
    let above = std::iter::successors(l.and_then(|l| tree.links[l].parent_joint), |&j| {
        tree.links[tree.joints[j].parent].parent_joint
    });
    let guide_up = above
        .map(|j| &tree.joints[j])
        .find(|j| j.name == names::CARRIAGE_GUIDE)
        .map_or(0.0, |j| {
            (poses[j.parent].rotation * j.origin.rotation * j.axis).z
        });
    m.derrick
        .iter()
        .zip(&m.guide)
        .map(|(d, g)| z + d + guide_up * g)
        .collect()
}

fn joint<'a>(robot: &'a Robot, name: &str) -> Option<&'a urdf_rs::Joint> {
    robot.joints.iter().find(|j| j.name == name)
}

/// Each pinion joint's offset along the guide on the carriage (m), pinion 1 first.
fn pinion_offsets(robot: &Robot) -> Vec<f64> {
    (1..)
        .map_while(|k| joint(robot, &names::pinion_joint(k)).map(|j| j.origin.xyz[2]))
        .collect()
}

/// Logs the geometry of every link's `<visual>` elements, statically, under
/// `{prefix}world/rig/visual_geometries/{link}/{visual}` in the link's frame.
pub(super) fn log_geometry(
    rec: &RecordingStream,
    prefix: &str,
    d: &RigDrawing,
) -> Result<(), VizError> {
    for link in &d.robot.links {
        for (i, v) in link.visual.iter().enumerate() {
            let name = v.name.clone().unwrap_or_else(|| format!("visual_{i}"));
            let path = format!("{prefix}world/rig/visual_geometries/{}/{name}", link.name);
            let (t, q) = origin(&v.origin);
            let color = v
                .material
                .as_ref()
                .and_then(|m| m.color.as_ref())
                .map(|c| {
                    let [r, g, b, a] = *c.rgba;
                    let u = |x: f64| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
                    rerun::Color::from_unmultiplied_rgba(u(r), u(g), u(b), u(a))
                })
                .unwrap_or(rerun::Color::from_rgb(160, 160, 160));
            let mut poses = rerun::InstancePoses3D::new()
                .with_translations([f32s(t)])
                .with_quaternions([quat(q)]);
            let frame = rerun::CoordinateFrame::new(frame(prefix, &link.name));
            let solid = rerun::components::FillMode::Solid;
            let logged = match &v.geometry {
                Geometry::Box { size } => rec.log_static(
                    path.as_str(),
                    &[
                        &frame as &dyn rerun::AsComponents,
                        &poses,
                        &rerun::Boxes3D::from_half_sizes([f32s(DVec3::from(size.0) * 0.5)])
                            .with_colors([color])
                            .with_fill_mode(solid),
                    ],
                ),
                Geometry::Cylinder { radius, length } => rec.log_static(
                    path.as_str(),
                    &[
                        &frame as &dyn rerun::AsComponents,
                        &poses,
                        &rerun::Cylinders3D::from_lengths_and_radii(
                            [*length as f32],
                            [*radius as f32],
                        )
                        .with_colors([color])
                        .with_fill_mode(solid),
                    ],
                ),
                Geometry::Sphere { radius } => rec.log_static(
                    path.as_str(),
                    &[
                        &frame as &dyn rerun::AsComponents,
                        &poses,
                        &rerun::Ellipsoids3D::from_radii([*radius as f32])
                            .with_colors([color])
                            .with_fill_mode(solid),
                    ],
                ),
                Geometry::Mesh { filename, scale } => {
                    let bytes = d
                        .meshes
                        .iter()
                        .find(|(f, _)| f == filename)
                        .map(|(_, b)| b.clone())
                        .ok_or_else(|| {
                            VizError::Log(format!(
                                "link `{}`: the drawing has no mesh `{filename}`",
                                link.name
                            ))
                        })?;
                    if let Some(s) = scale {
                        poses = poses.with_scales([f32s(DVec3::from(s.0))]);
                    }
                    rec.log_static(
                        path.as_str(),
                        &[
                            &frame as &dyn rerun::AsComponents,
                            &poses,
                            &rerun::Asset3D::from_file_contents(
                                bytes,
                                Some(rerun::MediaType::obj()),
                            )
                            .with_albedo_factor(color.0),
                        ],
                    )
                }
                // A shape Rerun has no archetype for is left out of the picture, not the run.
                _ => Ok(()),
            };
            logged.map_err(log_err)?;
        }
    }
    Ok(())
}

/// Logs one `Transform3D` per joint under `{prefix}world/rig/joints/{joint}`, from its parent
/// link's frame to its child's (URDF: the child's pose is the joint's origin, then its motion
/// along or about its axis): the carriage guide, the pinions and the derrick along the run's
/// `times` on `timeline` (each pinion at `x / r`, which keeps it in its tooth space at its
/// place `x` on the rack; the transmission error of a few micro-radians left out), every other
/// joint statically at its origin; and the root link's frame tied to the view's entity
/// `{prefix}world`.
pub(super) fn log_joints(
    rec: &RecordingStream,
    prefix: &str,
    d: &RigDrawing,
    m: &Motion,
    timeline: &'static str,
    times: &[f64],
) -> Result<(), VizError> {
    let robot = &d.robot;
    let r = d.gear.pitch_radius();
    let root = robot
        .links
        .iter()
        .find(|l| !robot.joints.iter().any(|j| j.child.link == l.name))
        .map_or(names::WORLD, |l| l.name.as_str());
    rec.log_static(
        format!("{prefix}world/rig/joints/root").as_str(),
        &rerun::Transform3D::default()
            .with_parent_frame(format!("tf#/{prefix}world"))
            .with_child_frame(frame(prefix, root)),
    )
    .map_err(log_err)?;
    let offsets = &m.pinions;
    for j in &robot.joints {
        let path = format!("{prefix}world/rig/joints/{}", j.name);
        let (t0, q0) = origin(&j.origin);
        let axis = DVec3::from(*j.axis.xyz);
        let pinion = (1..=offsets.len() as u32).find(|&k| j.name == names::pinion_joint(k));
        let poses: Option<Vec<(DVec3, DQuat)>> =
            if j.name == names::CARRIAGE_GUIDE && j.joint_type == JointType::Prismatic {
                Some(
                    m.guide
                        .iter()
                        .map(|q| (t0 + q0 * (axis * *q), q0))
                        .collect(),
                )
            } else if let Some(k) = pinion {
                let z = offsets[k as usize - 1];
                Some(
                    m.guide
                        .iter()
                        .map(|q| {
                            let theta = (q + z - m.rack_zero) / r;
                            (t0, q0 * DQuat::from_axis_angle(axis.normalize(), theta))
                        })
                        .collect(),
                )
            } else if j.child.link == names::DERRICK {
                // The derrick's deflection along the mast, whatever the joint's type: a rigid
                // derrick's deflection channel is zero.
                Some(
                    m.derrick
                        .iter()
                        .map(|dz| (t0 + DVec3::Z * *dz, q0))
                        .collect(),
                )
            } else {
                None
            };
        let (parent, child) = (frame(prefix, &j.parent.link), frame(prefix, &j.child.link));
        match poses {
            None => rec
                .log_static(
                    path.as_str(),
                    &rerun::Transform3D::from_translation(f32s(t0))
                        .with_quaternion(quat(q0))
                        .with_parent_frame(parent)
                        .with_child_frame(child),
                )
                .map_err(log_err)?,
            Some(p) => {
                let n = p.len();
                let cols = rerun::Transform3D::update_fields()
                    .with_many_translation(p.iter().map(|(t, _)| f32s(*t)))
                    .with_many_quaternion(p.iter().map(|(_, q)| quat(*q)))
                    .with_many_parent_frame(std::iter::repeat_n(parent, n))
                    .with_many_child_frame(std::iter::repeat_n(child, n))
                    .columns_of_unit_batches()
                    .map_err(log_err)?;
                rec.send_columns(path.as_str(), [time_column(timeline, times)], cols)
                    .map_err(log_err)?;
            }
        }
    }
    Ok(())
}

fn time_column(timeline: &'static str, times: &[f64]) -> TimeColumn {
    TimeColumn::new_duration_secs(timeline, times.iter().copied())
}

/// One tooth pair's channels of a pinion: normal force, contact point along the rack from the
/// pinion centre, and off the rack's pitch line.
type ToothPair<'a> = (&'a [f64], &'a [f64], &'a [f64]);

/// Logs the tooth pairs' normal forces (`{prefix}world/rig/tooth_forces`, in the carriage's
/// frame) and the pinions' load shares (`{prefix}gear/load_share`, percent) of a record with
/// the gear channels (`crate::results::channels::GEAR_CHANNELS`), and returns the eye of a
/// close-up on the pinions in the carriage's frame; nothing, and `None`, for one without.
/// The rows are on `timeline` at the record's times.
///
/// Each loaded pair of the two most loaded per pinion is an arrow of the force the rack puts on
/// the pinion's tooth, from its contact point: along the line of action of the loaded flank,
/// `F_n (sign(F_t) cos a, sin a)` in the mesh frame (tangential along the rack, up positive,
/// and radial away from the rack; ISO 21771's rack pressure angle `a`), drawn in front of the
/// pinion's face, `ARROW_LENGTH` for the run's largest force, and coloured white to red by
/// magnitude. The share of pinion k is `100 F_k / sum F` of the mean mesh forces, zero where
/// the sum is under `SHARE_MIN_LOAD` of its largest (a reversal crossing the backlash).
pub(super) fn log_tooth_loads(
    rec: &RecordingStream,
    prefix: &str,
    d: &RigDrawing,
    m: &Motion,
    r: &Record,
    timeline: &'static str,
) -> Result<Option<EyeFrame>, VizError> {
    let offsets = &m.pinions;
    let series = |name: &str, k: usize| r.get(&format!("{name}_{k}"));
    let Some(forces) = (1..=offsets.len())
        .map(|k| series("mesh_force", k))
        .collect::<Option<Vec<_>>>()
        .filter(|f| !f.is_empty())
    else {
        return Ok(None);
    };
    let g = &d.gear;
    let (radius, (sin_a, cos_a)) = (g.pitch_radius(), g.pressure_angle.sin_cos());
    let face = 0.5 * g.face_width + 0.02;
    let pairs: Vec<[ToothPair; 2]> = (1..=offsets.len())
        .map(|k| {
            ["a", "b"].map(|p| {
                let c = |n: &str| series(&format!("{n}_{p}"), k).unwrap_or(&[]);
                (c("tooth_force"), c("contact_along"), c("contact_off"))
            })
        })
        .collect();
    let largest = pairs
        .iter()
        .flatten()
        .flat_map(|(f, _, _)| f.iter())
        .fold(0.0f64, |m, f| m.max(f.abs()));
    let (mut origins, mut vectors, mut colors, mut counts) = (
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::with_capacity(r.len()),
    );
    for t in 0..r.len() {
        let before = origins.len();
        for (k, ps) in pairs.iter().enumerate() {
            let sign = forces[k][t].signum();
            for (f, along, off) in ps {
                let Some(&fn_) = f.get(t).filter(|f| **f > 0.0 && largest > 0.0) else {
                    continue;
                };
                let len = ARROW_LENGTH * fn_ / largest;
                // Mesh frame (x along the rack, y from the rack to the pinion) to the
                // carriage's frame (z along the guide, y from the rack): x -> z, y -> y.
                origins.push([
                    face as f32,
                    (off[t] - radius) as f32,
                    (offsets[k] + along[t]) as f32,
                ]);
                vectors.push([0.0, (len * sin_a) as f32, (len * sign * cos_a) as f32]);
                let [cr, cg, cb] = super::colormap::diverging_rgb(fn_, largest);
                colors.push(rerun::Color::from_rgb(cr, cg, cb));
            }
        }
        counts.push(origins.len() - before);
    }
    let path = format!("{prefix}world/rig/tooth_forces");
    rec.log_static(
        path.as_str(),
        &rerun::CoordinateFrame::new(frame(prefix, names::CARRIAGE)),
    )
    .map_err(log_err)?;
    let arrows = rerun::Arrows3D::update_fields()
        .with_origins(origins)
        .with_vectors(vectors)
        .with_colors(colors)
        .columns(counts)
        .map_err(log_err)?;
    rec.send_columns(path.as_str(), [time_column(timeline, &r.time)], arrows)
        .map_err(log_err)?;
    let total: Vec<f64> = (0..r.len())
        .map(|t| forces.iter().map(|f| f[t]).sum())
        .collect();
    let peak = total.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let share_path = format!("{prefix}gear/load_share");
    for (t, sum) in total.iter().enumerate() {
        let shares: Vec<f64> = forces
            .iter()
            .map(|f| {
                if sum.abs() >= SHARE_MIN_LOAD * peak && peak > 0.0 {
                    100.0 * f[t] / sum
                } else {
                    0.0
                }
            })
            .collect();
        rec.set_duration_secs(timeline, r.time[t]);
        rec.log(share_path.as_str(), &rerun::BarChart::new(shares))
            .map_err(log_err)?;
    }
    // The close-up's eye, in the carriage's frame: the row of pinions on the rack's teeth
    // and the arrows in front of the pinions' faces, seen face on from the arrows' side (+x),
    // where the involute teeth show in profile and the contact points lie outside the motors'
    // outline (from either side the motors or the mast legs hide them), a little from above.
    let (lo, hi) = (offsets[0], offsets[offsets.len() - 1]);
    let tip = g.tip_radius();
    let corners = (0..8).map(|k| {
        [
            if k & 1 == 0 {
                -face
            } else {
                face + ARROW_LENGTH
            },
            if k & 2 == 0 { -radius - tip } else { tip },
            if k & 4 == 0 { lo - tip } else { hi + tip },
        ]
    });
    Ok(Some(EyeFrame::fitting(corners, [1.0, 0.0, 0.08])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prototype::urdf_gen::{RigParams, rig_drawing};

    /// On the reference rig (`docs/urdf.md`: the carriage guide prismatic along the vertical
    /// mast, z up) a link the carriage carries rises one for one with the guide coordinate, a
    /// link of the mast does not, and both rise with the derrick's deflection: the chain from
    /// the link to the root decides, not the link's name.
    #[test]
    fn link_heights_follow_the_joints_above_the_link() {
        let d = rig_drawing(&RigParams::reference()).expect("the reference rig draws");
        let m = Motion {
            derrick: vec![0.0, 0.0, 0.01],
            guide: vec![0.0, 2.0, 2.0],
            rack_zero: 0.0,
            pinions: Vec::new(),
        };
        let top = link_height(&d.tree, names::TOP_DRIVE, &m);
        let rack = link_height(&d.tree, names::RACK, &m);
        // Sums of three terms of order 10 m: a few ulps of 10 m.
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(top[1] - top[0], 2.0), "{top:?}");
        assert!(close(top[2] - top[1], 0.01), "{top:?}");
        assert!(close(rack[1], rack[0]), "{rack:?}");
        assert!(close(rack[2] - rack[1], 0.01), "{rack:?}");
    }
}
