//! URDF loader on urdf-rs: text -> validated [`KinematicTree`] -> rapier bodies and joints.
//!
//! Validation (each failure a [`UrdfError`] naming the file, the link or joint and the reason):
//! unique names, known parent and child links, one parent per link, no joint cycle, exactly one
//! root, supported joint types (fixed, revolute, continuous, prismatic), finite numbers, unit
//! axes, ordered limits, non-negative `<dynamics>`, existing `<mimic>` targets, positive masses
//! and physical inertia tensors (principal moments `I_i >= 0` and the triangle inequality
//! `I_i + I_j >= I_k`, which holds for any mass distribution since e.g.
//! `I_x + I_y - I_z = 2 sum m z^2 >= 0`).
//!
//! Building ([`build_rapier`]), see `docs/urdf.md`:
//! - links joined by `fixed` joints become one rapier body (mass properties summed);
//! - the root link's body is fixed (it is the world);
//! - a prismatic joint along a world coordinate axis whose parent body is fixed or itself only
//!   translates along that axis is realised by locking the child body's other five degrees of
//!   freedom ([`JointRealisation::AxisLocked`]): the same constraint, with no solver cost;
//! - other revolute, continuous and prismatic joints become rapier impulse joints with their limits;
//! - with [`MimicMode::Rigid`] a mimic group (a target joint and the joints that mimic it)
//!   collapses to the one prismatic joint of the group (the driver): the other members are
//!   eliminated, their child links merged into their parents, and their inertia about their
//!   axis reflected onto the driver, `m_refl = sum_j J_j (dq_j/dq_d)^2` (Lagrange: the member's
//!   kinetic energy `1/2 J_j qdot_j^2` with `q_j = a_j q_t + b_j`, `q_d = a_d q_t + b_d`);
//! - with [`MimicMode::Translational`] the same, without the reflected inertia of the
//!   eliminated revolute members (their mass translates with their parents);
//! - `<dynamics damping>` is not built here: it is a force element applied by the stepper.

use std::collections::HashMap;
use std::path::Path;

use rapier3d_f64::glamx::{DMat3, DQuat, DVec3, EulerRot};
use rapier3d_f64::math::Pose;
use rapier3d_f64::prelude::*;

use super::error::{UrdfError, UrdfErrorKind};

/// Joint types the loader builds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rigid connection.
    Fixed,
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis, unlimited.
    Continuous,
    /// Translation along the axis, within limits.
    Prismatic,
}

/// Mass properties of a link, in the link frame.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkInertial {
    /// Mass (kg), positive.
    pub mass: f64,
    /// Centre of mass (m).
    pub com: DVec3,
    /// Inertia tensor about the centre of mass, in link axes (kg m^2).
    pub inertia: DMat3,
}

/// A validated link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkNode {
    /// URDF name.
    pub name: String,
    /// `None` for a massless frame (no `<inertial>`, or an all-zero one).
    pub inertial: Option<LinkInertial>,
    /// Index of the joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
}

/// `<mimic>`: `q = multiplier * q_target + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MimicSpec {
    /// Index of the target joint.
    pub target: usize,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset (URDF default 0).
    pub offset: f64,
}

/// A validated joint.
#[derive(Debug, Clone, PartialEq)]
pub struct JointNode {
    /// URDF name.
    pub name: String,
    /// Type.
    pub kind: JointKind,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Joint frame in the parent link frame.
    pub origin: Pose,
    /// Unit axis in the joint frame.
    pub axis: DVec3,
    /// `[lower, upper]` (m or rad) for revolute and prismatic joints; infinite bounds mean none.
    pub limits: Option<[f64; 2]>,
    /// `<limit effort>` (N or N m).
    pub effort: f64,
    /// `<dynamics damping>` (N s/m or N m s/rad).
    pub damping: f64,
    /// `<dynamics friction>` (N or N m).
    pub friction: f64,
    /// `<mimic>`, if any.
    pub mimic: Option<MimicSpec>,
}

/// A URDF checked to be a tree of supported joints with physical mass properties.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicTree {
    /// Robot name.
    pub name: String,
    /// Links, in file order.
    pub links: Vec<LinkNode>,
    /// Joints, in file order.
    pub joints: Vec<JointNode>,
    /// Index of the root link.
    pub root: usize,
}

impl KinematicTree {
    /// Index of the link called `name`.
    pub fn link(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint called `name`.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// World pose of every link with all joints at zero, `X_child = X_parent X_origin`.
    pub fn zero_poses(&self) -> Vec<Pose> {
        let mut poses: Vec<Option<Pose>> = vec![None; self.links.len()];
        poses[self.root] = Some(Pose::IDENTITY);
        // The tree is validated: every link reaches the root, so this terminates.
        fn pose_of(t: &KinematicTree, poses: &mut [Option<Pose>], l: usize) -> Pose {
            if let Some(p) = poses[l] {
                return p;
            }
            let j = &t.joints[t.links[l].parent_joint.expect("non-root has a parent")];
            let p = pose_of(t, poses, j.parent) * j.origin;
            poses[l] = Some(p);
            p
        }
        (0..self.links.len())
            .map(|l| pose_of(self, &mut poses, l))
            .collect()
    }
}

/// Reads and validates a URDF file.
pub fn load_file(path: &Path) -> Result<KinematicTree, UrdfError> {
    tree_of(&read_robot(path)?, path)
}

/// Validates urdf-rs's parse of a URDF; `file` names it in errors.
pub fn tree_of(robot: &urdf_rs::Robot, file: &Path) -> Result<KinematicTree, UrdfError> {
    validate(robot).map_err(|kind| UrdfError {
        file: file.to_owned(),
        kind,
    })
}

/// Reads a URDF file into urdf-rs's [`urdf_rs::Robot`], not yet validated (errors name the
/// file: unreadable or malformed).
pub fn read_robot(path: &Path) -> Result<urdf_rs::Robot, UrdfError> {
    let text = std::fs::read_to_string(path).map_err(|e| UrdfError {
        file: path.to_owned(),
        kind: UrdfErrorKind::Unreadable(e),
    })?;
    robot_of(&text, path)
}

/// Parses and validates URDF text; `file` names it in errors.
pub fn parse_str(text: &str, file: &Path) -> Result<KinematicTree, UrdfError> {
    tree_of(&robot_of(text, file)?, file)
}

/// urdf-rs's parse of URDF text; `file` names it in errors.
fn robot_of(text: &str, file: &Path) -> Result<urdf_rs::Robot, UrdfError> {
    urdf_rs::read_from_string(text).map_err(|e| UrdfError {
        file: file.to_owned(),
        kind: UrdfErrorKind::Malformed(e.to_string()),
    })
}

fn finite(
    ok: bool,
    element: &'static str,
    name: &str,
    field: &'static str,
) -> Result<(), UrdfErrorKind> {
    if ok {
        Ok(())
    } else {
        Err(UrdfErrorKind::NonFinite {
            element,
            name: name.to_owned(),
            field,
        })
    }
}

/// URDF `<origin xyz rpy>`: `R = Rz(yaw) Ry(pitch) Rx(roll)` (URDF spec, "origin").
pub fn pose_of(p: &urdf_rs::Pose) -> Pose {
    let [r, pi, y] = p.rpy.0;
    Pose::from_parts(
        DVec3::from_array(p.xyz.0),
        DQuat::from_euler(EulerRot::ZYX, y, pi, r),
    )
}

fn validate_inertial(link: &urdf_rs::Link) -> Result<Option<LinkInertial>, UrdfErrorKind> {
    let n = &link.name;
    let i = &link.inertial;
    let m = i.mass.value;
    let t = [
        i.inertia.ixx,
        i.inertia.ixy,
        i.inertia.ixz,
        i.inertia.iyy,
        i.inertia.iyz,
        i.inertia.izz,
    ];
    finite(m.is_finite(), "link", n, "mass")?;
    finite(t.iter().all(|v| v.is_finite()), "link", n, "inertia")?;
    finite(
        i.origin
            .xyz
            .iter()
            .chain(i.origin.rpy.iter())
            .all(|v| v.is_finite()),
        "link",
        n,
        "inertial origin",
    )?;
    // urdf-rs gives an all-zero inertial for a link without one: a massless frame.
    if m == 0.0 && t.iter().all(|v| *v == 0.0) {
        return Ok(None);
    }
    if m <= 0.0 {
        return Err(UrdfErrorKind::NonPositiveMass {
            link: n.clone(),
            mass: m,
        });
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = t;
    let local = DMat3::from_cols_array(&[ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz]);
    let eig =
        nalgebra::Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz).symmetric_eigenvalues();
    // Relative tolerance for round-off in the file's decimal values.
    let tol = 1e-9 * (ixx.abs() + iyy.abs() + izz.abs());
    for k in 0..3 {
        let (a, b, c) = (eig[k], eig[(k + 1) % 3], eig[(k + 2) % 3]);
        if a < -tol {
            return Err(UrdfErrorKind::UnphysicalInertia {
                link: n.clone(),
                reason: format!("negative principal moment {a} kg m^2"),
            });
        }
        if a + b < c - tol {
            return Err(UrdfErrorKind::UnphysicalInertia {
                link: n.clone(),
                reason: format!(
                    "principal moments {a}, {b}, {c} kg m^2 violate the triangle inequality {a} + {b} >= {c}"
                ),
            });
        }
    }
    let rot = DMat3::from_quat(pose_of(&i.origin).rotation);
    Ok(Some(LinkInertial {
        mass: m,
        com: DVec3::from_array(i.origin.xyz.0),
        inertia: rot * local * rot.transpose(),
    }))
}

fn validate(robot: &urdf_rs::Robot) -> Result<KinematicTree, UrdfErrorKind> {
    if robot.links.is_empty() {
        return Err(UrdfErrorKind::NoLinks);
    }
    let mut link_index = HashMap::new();
    let mut links = Vec::with_capacity(robot.links.len());
    for l in &robot.links {
        if link_index.insert(l.name.as_str(), links.len()).is_some() {
            return Err(UrdfErrorKind::DuplicateLink(l.name.clone()));
        }
        links.push(LinkNode {
            name: l.name.clone(),
            inertial: validate_inertial(l)?,
            parent_joint: None,
        });
    }
    let mut joint_index = HashMap::new();
    for (k, j) in robot.joints.iter().enumerate() {
        if joint_index.insert(j.name.as_str(), k).is_some() {
            return Err(UrdfErrorKind::DuplicateJoint(j.name.clone()));
        }
    }
    let mut joints = Vec::with_capacity(robot.joints.len());
    for (k, j) in robot.joints.iter().enumerate() {
        joints.push(validate_joint(j, &link_index, &joint_index)?);
        let child = joints[k].child;
        if let Some(first) = links[child].parent_joint {
            return Err(UrdfErrorKind::TwoParents {
                link: links[child].name.clone(),
                first: robot.joints[first].name.clone(),
                second: j.name.clone(),
            });
        }
        links[child].parent_joint = Some(k);
    }
    // Cycles: with one parent per link, a link whose parent chain revisits a link is on a loop.
    for start in 0..links.len() {
        let mut seen = vec![false; links.len()];
        let mut path = Vec::new();
        let mut l = start;
        while let Some(j) = links[l].parent_joint {
            if seen[l] {
                let first = path
                    .iter()
                    .position(|&p: &usize| joints[p].child == l)
                    .unwrap_or(0);
                let mut names: Vec<String> = path[first..]
                    .iter()
                    .rev()
                    .map(|&p: &usize| joints[p].name.clone())
                    .collect();
                names.push(names[0].clone());
                return Err(UrdfErrorKind::Cycle(names));
            }
            seen[l] = true;
            path.push(j);
            l = joints[j].parent;
        }
    }
    let roots: Vec<usize> = (0..links.len())
        .filter(|&l| links[l].parent_joint.is_none())
        .collect();
    if roots.len() != 1 {
        return Err(UrdfErrorKind::NotOneTree(
            roots.iter().map(|&l| links[l].name.clone()).collect(),
        ));
    }
    for j in &joints {
        if let Some(m) = j.mimic {
            let t = &joints[m.target];
            if t.mimic.is_some() {
                return Err(UrdfErrorKind::InvalidMimic {
                    joint: j.name.clone(),
                    reason: format!(
                        "target `{}` itself mimics a joint (chains are not supported)",
                        t.name
                    ),
                });
            }
            if t.kind == JointKind::Fixed {
                return Err(UrdfErrorKind::InvalidMimic {
                    joint: j.name.clone(),
                    reason: format!("target `{}` is a fixed joint", t.name),
                });
            }
        }
    }
    Ok(KinematicTree {
        name: robot.name.clone(),
        links,
        joints,
        root: roots[0],
    })
}

fn validate_joint(
    j: &urdf_rs::Joint,
    links: &HashMap<&str, usize>,
    joints: &HashMap<&str, usize>,
) -> Result<JointNode, UrdfErrorKind> {
    let n = &j.name;
    let kind = match j.joint_type {
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        ref other => {
            return Err(UrdfErrorKind::UnsupportedJointType {
                joint: n.clone(),
                kind: format!("{other:?}").to_lowercase(),
            });
        }
    };
    let parent =
        *links
            .get(j.parent.link.as_str())
            .ok_or_else(|| UrdfErrorKind::UnknownParent {
                joint: n.clone(),
                link: j.parent.link.clone(),
            })?;
    let child = *links
        .get(j.child.link.as_str())
        .ok_or_else(|| UrdfErrorKind::UnknownChild {
            joint: n.clone(),
            link: j.child.link.clone(),
        })?;
    if parent == child {
        return Err(UrdfErrorKind::SelfJoint(n.clone()));
    }
    finite(
        j.origin
            .xyz
            .iter()
            .chain(j.origin.rpy.iter())
            .all(|v| v.is_finite()),
        "joint",
        n,
        "origin",
    )?;
    let axis = DVec3::from_array(j.axis.xyz.0);
    finite(axis.is_finite(), "joint", n, "axis")?;
    if kind != JointKind::Fixed && axis.length() < 1e-12 {
        return Err(UrdfErrorKind::ZeroAxis(n.clone()));
    }
    let limits = match kind {
        JointKind::Revolute | JointKind::Prismatic => {
            let (lo, hi) = (j.limit.lower, j.limit.upper);
            finite(!lo.is_nan() && !hi.is_nan(), "joint", n, "limit")?;
            if lo > hi {
                return Err(UrdfErrorKind::InvalidLimit {
                    joint: n.clone(),
                    lower: lo,
                    upper: hi,
                });
            }
            Some([lo, hi])
        }
        _ => None,
    };
    finite(!j.limit.effort.is_nan(), "joint", n, "limit effort")?;
    let (damping, friction) = j
        .dynamics
        .as_ref()
        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
    finite(damping.is_finite(), "joint", n, "dynamics damping")?;
    finite(friction.is_finite(), "joint", n, "dynamics friction")?;
    for (field, value) in [("damping", damping), ("friction", friction)] {
        if value < 0.0 {
            return Err(UrdfErrorKind::NegativeDynamics {
                joint: n.clone(),
                field,
                value,
            });
        }
    }
    let mimic = match &j.mimic {
        None => None,
        Some(m) => {
            let target =
                *joints
                    .get(m.joint.as_str())
                    .ok_or_else(|| UrdfErrorKind::MissingMimicTarget {
                        joint: n.clone(),
                        target: m.joint.clone(),
                    })?;
            let multiplier = m.multiplier.unwrap_or(1.0);
            let offset = m.offset.unwrap_or(0.0);
            finite(
                multiplier.is_finite() && offset.is_finite(),
                "joint",
                n,
                "mimic",
            )?;
            let bad = |reason: &str| UrdfErrorKind::InvalidMimic {
                joint: n.clone(),
                reason: reason.to_owned(),
            };
            if m.joint == *n {
                return Err(bad("a joint cannot mimic itself"));
            }
            if multiplier == 0.0 {
                return Err(bad("multiplier is zero"));
            }
            if kind == JointKind::Fixed {
                return Err(bad("a fixed joint cannot mimic"));
            }
            Some(MimicSpec {
                target,
                multiplier,
                offset,
            })
        }
    };
    Ok(JointNode {
        name: n.clone(),
        kind,
        parent,
        child,
        origin: pose_of(&j.origin),
        axis: axis.normalize_or_zero(),
        limits,
        effort: j.limit.effort,
        damping,
        friction,
        mimic,
    })
}

/// How `<mimic>` couplings are realised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MimicMode {
    /// Rigid: each mimic group collapses to its prismatic driver joint (see the module doc).
    Rigid,
    /// As [`MimicMode::Rigid`], but the eliminated revolute members' turning carries no inertia:
    /// their links are mass that translates with their parents, and nothing is reflected. It is
    /// 000's travelling assembly, whose mass `m_t` includes the pinions and whose pinions have
    /// no rotary inertia (`docs/urdf.md`, "How the loader realises joints").
    Translational,
    /// Every joint keeps its own degree of freedom; the coupling is left to force elements.
    Free,
}

/// How a URDF joint was realised in rapier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointRealisation {
    /// A fixed joint: parent and child are one body.
    Merged,
    /// A prismatic joint realised by locking the child body to translation along one world axis.
    AxisLocked,
    /// A rapier impulse joint.
    Impulse(ImpulseJointHandle),
    /// A rigid-mimic member eliminated into the driver joint; `ratio = dq_member / dq_driver`.
    Eliminated {
        /// The driver joint index.
        driver: usize,
        /// `dq_member / dq_driver`.
        ratio: f64,
    },
}

/// One built joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BuiltJoint {
    /// How it is realised.
    pub realisation: JointRealisation,
    /// Body of the parent link.
    pub parent_body: RigidBodyHandle,
    /// Body of the child link.
    pub child_body: RigidBodyHandle,
    /// Joint axis in world coordinates at the zero configuration.
    pub world_axis: DVec3,
    /// Mass reflected onto this joint's child body by eliminated mimic members (kg).
    pub reflected_mass: f64,
}

/// A URDF built into rapier sets.
pub struct RapierModel {
    /// The tree it was built from.
    pub tree: KinematicTree,
    /// The rapier world (no gravity set: gravity is a force element).
    pub world: PhysicsWorld,
    /// Body of each link.
    pub link_body: Vec<RigidBodyHandle>,
    /// Realisation of each joint.
    pub joints: Vec<BuiltJoint>,
}

/// Which world coordinate axis `a` is (within round-off), if any.
fn coordinate_axis(a: DVec3) -> Option<usize> {
    (0..3).find(|&k| (a[k].abs() - 1.0).abs() < 1e-12)
}

/// Mimic groups in rigid mode: for each member joint, `(driver, dq_member/dq_driver)`.
fn rigid_mimic_groups(
    tree: &KinematicTree,
    file: &Path,
) -> Result<HashMap<usize, (usize, f64)>, UrdfError> {
    // Relation of each joint to its group's target: q = a q_target + b.
    let mut groups: HashMap<usize, Vec<(usize, f64)>> = HashMap::new();
    for (k, j) in tree.joints.iter().enumerate() {
        if let Some(m) = j.mimic {
            groups
                .entry(m.target)
                .or_insert_with(|| vec![(m.target, 1.0)])
                .push((k, m.multiplier));
        }
    }
    let mut out = HashMap::new();
    for (target, members) in groups {
        let drivers: Vec<&(usize, f64)> = members
            .iter()
            .filter(|(k, _)| tree.joints[*k].kind == JointKind::Prismatic)
            .collect();
        let &&(driver, a_d) = match drivers.as_slice() {
            [d] => d,
            _ => {
                return Err(UrdfError {
                    file: file.to_owned(),
                    kind: UrdfErrorKind::InvalidMimic {
                        joint: tree.joints[target].name.clone(),
                        reason: format!(
                            "rigid mimic needs exactly one prismatic joint in the group, found {}",
                            drivers.len()
                        ),
                    },
                });
            }
        };
        for &(k, a) in &members {
            if k != driver {
                out.insert(k, (driver, a / a_d));
            }
        }
    }
    Ok(out)
}

/// Builds rapier bodies and joints from a validated tree (see the module doc); `file` names the
/// URDF in errors.
pub fn build_rapier(
    tree: KinematicTree,
    mode: MimicMode,
    file: &Path,
) -> Result<RapierModel, UrdfError> {
    let err = |kind| UrdfError {
        file: file.to_owned(),
        kind,
    };
    let eliminated = match mode {
        MimicMode::Rigid | MimicMode::Translational => rigid_mimic_groups(&tree, file)?,
        MimicMode::Free => HashMap::new(),
    };
    for (&k, _) in eliminated.iter() {
        let child = tree.joints[k].child;
        if tree
            .joints
            .iter()
            .any(|j| j.parent == child && j.kind != JointKind::Fixed)
        {
            return Err(err(UrdfErrorKind::InvalidMimic {
                joint: tree.joints[k].name.clone(),
                reason: "a rigidly mimicked joint's child must carry no moving joints".to_owned(),
            }));
        }
    }
    let poses = tree.zero_poses();
    // Group root of each link: follow fixed (and eliminated) joints up.
    let merges = |j: usize| tree.joints[j].kind == JointKind::Fixed || eliminated.contains_key(&j);
    let group_root: Vec<usize> = (0..tree.links.len())
        .map(|mut l| {
            while let Some(j) = tree.links[l].parent_joint {
                if !merges(j) {
                    break;
                }
                l = tree.joints[j].parent;
            }
            l
        })
        .collect();
    // Mass properties of each group in its root link's frame, and reflected masses.
    let mut mass: HashMap<usize, MassProperties> = HashMap::new();
    for (l, link) in tree.links.iter().enumerate() {
        if let Some(i) = &link.inertial {
            let in_root = poses[group_root[l]].inverse() * poses[l];
            let mp = MassProperties::with_inertia_matrix(i.com, i.mass, i.inertia)
                .transform_by(&in_root);
            *mass.entry(group_root[l]).or_default() += mp;
        }
    }
    let mut reflected: HashMap<usize, f64> = HashMap::new();
    for (&k, &(driver, ratio)) in &eliminated {
        let j = &tree.joints[k];
        if mode == MimicMode::Translational && j.kind != JointKind::Prismatic {
            continue;
        }
        // Inertia of the member's child about the member axis line (parallel-axis theorem).
        let jw = poses[j.parent] * j.origin;
        let axis = jw.rotation * j.axis;
        let generalized = match (&tree.links[j.child].inertial, j.kind) {
            (None, _) => 0.0,
            (Some(i), JointKind::Prismatic) => i.mass,
            (Some(i), _) => {
                let rot = DMat3::from_quat(poses[j.child].rotation);
                let iw = rot * i.inertia * rot.transpose();
                let r = poses[j.child] * i.com - jw.translation;
                axis.dot(iw * axis) + i.mass * axis.cross(r).length_squared()
            }
        };
        *reflected
            .entry(group_root[tree.joints[driver].child])
            .or_default() += generalized * ratio * ratio;
    }
    // Bodies, parents before children (the tree order from the root).
    let mut order = Vec::with_capacity(tree.links.len());
    let mut stack = vec![tree.root];
    while let Some(l) = stack.pop() {
        order.push(l);
        for j in tree.joints.iter().filter(|j| j.parent == l) {
            stack.push(j.child);
        }
    }
    let mut world = PhysicsWorld::new();
    world.gravity = DVec3::ZERO;
    // Disable the per-substep velocity clamp (a game-engine safeguard, 400 m/s by default).
    world.integration_parameters.normalized_max_linear_velocity = Real::MAX;
    let mut body_of_root: HashMap<usize, RigidBodyHandle> = HashMap::new();
    // World axis a body translates along when axis-locked; `Some(None)` = fixed body.
    let mut locked_axis: HashMap<usize, Option<usize>> = HashMap::new();
    let mut joints_out: Vec<Option<BuiltJoint>> = vec![None; tree.joints.len()];
    for &l in &order {
        if group_root[l] != l {
            continue;
        }
        let pose = poses[l];
        let Some(pj) = tree.links[l].parent_joint else {
            let h = world.insert_body(RigidBodyBuilder::fixed().pose(pose));
            body_of_root.insert(l, h);
            locked_axis.insert(l, None);
            continue;
        };
        let j = &tree.joints[pj];
        let mp = mass.get(&l).copied().unwrap_or_default();
        let extra = reflected.get(&l).copied().unwrap_or(0.0);
        if mp.mass() + extra <= 0.0 {
            return Err(err(UrdfErrorKind::MasslessBody(tree.links[l].name.clone())));
        }
        let mut mp = mp;
        if extra > 0.0 {
            mp += MassProperties::new(mp.local_com, extra, DVec3::ZERO);
        }
        let parent_root = group_root[j.parent];
        let world_axis = (poses[j.parent] * j.origin).rotation * j.axis;
        let mut builder = RigidBodyBuilder::dynamic()
            .pose(pose)
            .additional_mass_properties(mp)
            .can_sleep(false);
        let axis_k = coordinate_axis(world_axis);
        let lockable = j.kind == JointKind::Prismatic
            && axis_k.is_some()
            && match locked_axis.get(&parent_root) {
                Some(None) => true,
                Some(Some(k)) => Some(*k) == axis_k,
                None => false,
            };
        if lockable {
            let k = axis_k.expect("checked");
            let mut locks = LockedAxes::ROTATION_LOCKED;
            for (kk, flag) in [
                LockedAxes::TRANSLATION_LOCKED_X,
                LockedAxes::TRANSLATION_LOCKED_Y,
                LockedAxes::TRANSLATION_LOCKED_Z,
            ]
            .into_iter()
            .enumerate()
            {
                if kk != k {
                    locks |= flag;
                }
            }
            builder = builder.locked_axes(locks);
            locked_axis.insert(l, Some(k));
        }
        let h = world.insert_body(builder);
        // Rapier applies additional mass properties lazily at the first step; do it now so the
        // built model reports its masses.
        world.bodies[h].recompute_mass_properties_from_colliders(&world.colliders);
        body_of_root.insert(l, h);
        let parent_body = body_of_root[&parent_root];
        let realisation = if lockable {
            JointRealisation::AxisLocked
        } else {
            // Joint frame: x axis along the joint axis, in each body's frame.
            let frame_world = poses[j.parent]
                * j.origin
                * Pose::from_rotation(GenericJoint::complete_ang_frame(j.axis));
            let locked = match j.kind {
                JointKind::Prismatic => JointAxesMask::LOCKED_PRISMATIC_AXES,
                _ => JointAxesMask::LOCKED_REVOLUTE_AXES,
            };
            let mut b = GenericJointBuilder::new(locked)
                .local_frame1(poses[parent_root].inverse() * frame_world)
                .local_frame2(pose.inverse() * frame_world);
            if let Some([lo, hi]) = j.limits
                && (lo.is_finite() || hi.is_finite())
            {
                let axis = if j.kind == JointKind::Prismatic {
                    JointAxis::LinX
                } else {
                    JointAxis::AngX
                };
                b = b.limits(axis, [lo.max(-Real::MAX), hi.min(Real::MAX)]);
            }
            JointRealisation::Impulse(world.insert_impulse_joint(parent_body, h, b.build()))
        };
        joints_out[pj] = Some(BuiltJoint {
            realisation,
            parent_body,
            child_body: h,
            world_axis,
            reflected_mass: extra,
        });
    }
    let link_body: Vec<RigidBodyHandle> = (0..tree.links.len())
        .map(|l| body_of_root[&group_root[l]])
        .collect();
    let joints = tree
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| {
            joints_out[k].unwrap_or_else(|| BuiltJoint {
                realisation: match eliminated.get(&k) {
                    Some(&(driver, ratio)) => JointRealisation::Eliminated { driver, ratio },
                    None => JointRealisation::Merged,
                },
                parent_body: link_body[j.parent],
                child_body: link_body[j.child],
                world_axis: (poses[j.parent] * j.origin).rotation * j.axis,
                reflected_mass: 0.0,
            })
        })
        .collect();
    Ok(RapierModel {
        tree,
        world,
        link_body,
        joints,
    })
}
