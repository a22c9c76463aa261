//! One pinion meshing with the rack: kinematics in the mesh frame and the coupling forces.
//!
//! The caller gives the world poses of the mesh frame (fixed to the rack, `geometry.rs`) and of
//! the pinion's gear frame (origin on the pinion axis in the mid-face plane, `Z` along the axis
//! in the sense of the mesh frame's `Z`, `X` along the mesh `X` at `theta = 0`), and the two body
//! states. [`GearMesh::evaluate`] fills a [`MeshLoad`] with the forces on the pinion; the rack
//! takes the opposite forces at the same points.

use std::f64::consts::PI;

use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::contact::{contact_halfspace_support_map, contact_support_map_support_map};
use parry3d_f64::shape::{ConvexPolyhedron, HalfSpace, SupportMap};

use super::GearError;
use super::coupling::{BodyState, Coupling};
use super::geometry::{GearGeometry, InvoluteTooth};
use super::loads::{MeshLoad, ToothLoad, lewis_form_factor};

/// A pinion-rack mesh: geometry, coupling, and the tooth shapes built once.
#[derive(Debug, Clone)]
pub struct GearMesh {
    /// Geometry.
    pub geometry: GearGeometry,
    /// Coupling level and its law.
    pub coupling: Coupling,
    /// Lewis form factor Y of the generated tooth (load at the tip).
    pub lewis_y: f64,
    pinion_tooth: InvoluteTooth,
    rack_tooth: ConvexPolyhedron,
    /// Teeth examined on each side of the tooth nearest the rack.
    window: i64,
}

/// Pinion kinematics in the mesh frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshKinematics {
    /// Pinion-centre travel along the rack `s` (m).
    pub travel: f64,
    /// Pinion angle about `-Z`, in (-pi, pi] (rad).
    pub angle: f64,
    /// Transmission error along the pitch line, `s - r theta` wrapped to (-p/2, p/2] (m).
    pub transmission_error: f64,
    /// Flank approach along the line of action, `d = (r theta - s) cos(alpha)` wrapped (m).
    pub approach: f64,
    /// Its rate `d' = (r theta' - s') cos(alpha)` (m/s).
    pub approach_rate: f64,
}

/// A tooth pair near contact, as the parry queries found it (mesh frame): enough to load it
/// while the pinion moves a little, because an involute flank on a straight rack flank keeps
/// its contact normal (the line of action) and its lever arm about the pinion axis (the base
/// radius) as it rolls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothPair {
    /// Pinion tooth index (0..z).
    pub pinion_tooth: u32,
    /// Rack tooth index.
    pub rack_tooth: i64,
    /// Penetration at the query (m); negative: a gap, kept because it is within the margin.
    pub penetration: f64,
    /// Normal out of the pinion tooth (mesh frame).
    pub normal: Vector,
    /// Contact point in the mid-face plane (mesh frame).
    pub point: Vector,
    /// The contact at the query was the pinion's involute flank on the rack's straight flank
    /// (not a corner of either).
    pub flank: bool,
    /// The rack tooth's left flank faces the pinion tooth.
    left: bool,
}

/// The tooth pairs of one pinion found at one pose, reused until the pinion has moved too far
/// from it ([`GearMesh::evaluate_cached`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PairCache {
    /// Pairs within the margin at the query.
    pub pairs: Vec<ToothPair>,
    /// Pinion travel and angle of the query (m, rad); `None` before the first.
    at: Option<(f64, f64)>,
}

/// How far a cached flank contact must stay from the corners of either tooth (m) to be
/// followed without a query: twice the 0.1 mm band in which [`GearMesh::evaluate`] hands the
/// contact near the rack tip corner to the full GJK query.
pub const CORNER_CLEARANCE: f64 = 2e-4;

/// When a [`PairCache`] is refreshed: once the pinion has rolled `roll` (m, along the rack)
/// or its flank approach `r theta - s` has changed by `approach` (m) since the query. The
/// query keeps the pairs within `approach` plus the normal backlash, so a pair that closes
/// before the next query is already in the cache; a pair that ends at a tooth tip is unloaded
/// at most `roll` late.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CacheLimits {
    /// Largest roll along the rack between queries (m).
    pub roll: f64,
    /// Largest change of the flank approach between queries (m).
    pub approach: f64,
}

impl GearMesh {
    /// Builds the tooth shapes; fails on invalid geometry.
    pub fn new(geometry: GearGeometry, coupling: Coupling) -> Result<Self, GearError> {
        geometry.validate()?;
        let dtheta = 2.0 * PI / f64::from(geometry.teeth);
        // A tooth can reach the rack tip line y = h_a m only while its angle from -Y is below
        // acos((r - h_a m)/r_a) plus its own half-width at the root.
        let reach = ((geometry.pitch_radius() - geometry.addendum_coeff * geometry.module)
            / geometry.tip_radius())
        .acos()
            + geometry.tooth_half_angle_at(geometry.root_radius());
        Ok(GearMesh {
            geometry,
            coupling,
            lewis_y: lewis_form_factor(&geometry),
            pinion_tooth: geometry.involute_tooth(),
            rack_tooth: geometry.rack_tooth_shape()?,
            window: (reach / dtheta).ceil() as i64,
        })
    }

    /// Pinion travel, angle, transmission error and flank approach from the two frames.
    pub fn kinematics(
        &self,
        mesh_frame: &Pose,
        rack: &BodyState,
        gear_frame: &Pose,
        pinion: &BodyState,
    ) -> MeshKinematics {
        let g = &self.geometry;
        let q = mesh_frame.inv_mul(gear_frame);
        let xr = q.rotation * Vector::X;
        let angle = -xr.y.atan2(xr.x);
        let travel = q.translation.x;
        let p = g.pitch();
        let te = wrap(travel - g.pitch_radius() * angle, p);
        let ex = mesh_frame.rotation * Vector::X;
        let ez = mesh_frame.rotation * Vector::Z;
        let c = gear_frame.translation;
        let travel_rate = ex.dot(pinion.velocity_at(c) - rack.velocity_at(c));
        let angle_rate = -ez.dot(pinion.angvel - rack.angvel);
        let ca = g.pressure_angle.cos();
        MeshKinematics {
            travel,
            angle,
            transmission_error: te,
            approach: -te * ca,
            approach_rate: (g.pitch_radius() * angle_rate - travel_rate) * ca,
        }
    }

    /// Evaluates the coupling: forces on the pinion (world frame) and the loads, into `out`.
    /// `Rigid` fills only the kinematics (the joints carry the load).
    pub fn evaluate(
        &self,
        mesh_frame: &Pose,
        rack: &BodyState,
        gear_frame: &Pose,
        pinion: &BodyState,
        out: &mut MeshLoad,
    ) {
        let kin = self.kinematics(mesh_frame, rack, gear_frame, pinion);
        out.clear();
        out.transmission_error = kin.transmission_error;
        match self.coupling {
            Coupling::Rigid => {}
            Coupling::MeshSpring(spring) => {
                let g = &self.geometry;
                let f = spring.normal_force(kin.approach, kin.approach_rate, g.normal_backlash());
                if f != 0.0 {
                    let (sa, ca) = g.pressure_angle.sin_cos();
                    // Line of action of the drive (+) flank, pushing the pinion +X and away
                    // from the rack; the coast flank's mirrors X. Both pass the pitch point.
                    let n = Vector::new(f.signum() * ca, sa, 0.0);
                    let point = mesh_frame.transform_point(Vector::new(kin.travel, 0.0, 0.0));
                    let force = mesh_frame.rotation * (f.abs() * n);
                    out.push(
                        self,
                        ToothLoad {
                            pinion_tooth: 0,
                            rack_tooth: 0,
                            normal_force: f.abs(),
                            force,
                            point,
                            penetration: kin.approach.abs() - 0.5 * g.normal_backlash(),
                        },
                        mesh_frame,
                    );
                }
            }
            Coupling::ToothContact(law) => {
                let mut pairs = std::mem::take(&mut out.cache);
                self.find_pairs(mesh_frame, gear_frame, &kin, 0.0, &mut pairs);
                self.load_pairs(
                    &law, &pairs, &kin, mesh_frame, gear_frame, rack, pinion, out,
                );
                out.cache = pairs;
            }
        }
    }

    /// [`Self::evaluate`] with the tooth pairs of `tooth_contact` taken from the cache in `out`,
    /// queried again only when the pinion has moved beyond `limits` since the last query
    /// (`docs/gears.md`, "Cost in the prototype"). The penetration of a cached pair follows the
    /// pinion's motion to first order, `d = d_0 + n . u`, `u` the displacement of the pinion's
    /// material point at the contact; exact while both flanks stay on their involute and
    /// straight parts, because then `n` and the lever arm `r_b` do not change.
    pub fn evaluate_cached(
        &self,
        mesh_frame: &Pose,
        rack: &BodyState,
        gear_frame: &Pose,
        pinion: &BodyState,
        limits: CacheLimits,
        out: &mut MeshLoad,
    ) {
        let Coupling::ToothContact(law) = self.coupling else {
            return self.evaluate(mesh_frame, rack, gear_frame, pinion, out);
        };
        let kin = self.kinematics(mesh_frame, rack, gear_frame, pinion);
        let r = self.geometry.pitch_radius();
        let mut pairs = std::mem::take(&mut out.cache);
        let stale = pairs.at.is_none_or(|(s0, a0)| {
            let (ds, da) = (kin.travel - s0, wrap(kin.angle - a0, 2.0 * PI));
            ds.abs() > limits.roll || (r * da - ds).abs() > limits.approach
        });
        if stale {
            let margin = limits.approach + self.geometry.normal_backlash();
            self.find_pairs(mesh_frame, gear_frame, &kin, margin, &mut pairs);
        }
        out.clear();
        out.transmission_error = kin.transmission_error;
        self.load_pairs(
            &law, &pairs, &kin, mesh_frame, gear_frame, rack, pinion, out,
        );
        out.cache = pairs;
    }

    /// Contact of a pinion tooth (pose `tooth` in the mesh frame) with rack tooth `k` centred at
    /// `xk`, whose left (`left = true`) or right flank faces it: (penetration, mesh-frame normal
    /// out of the pinion tooth, mesh-frame contact point in the mid-face plane, whether it is
    /// involute flank on rack flank); `None` when the gap exceeds `margin` (m).
    ///
    /// First the parry halfspace query against the facing flank's plane: the rack tooth lies in
    /// that halfspace, so no penetration of it means no contact (an exact separating axis). If the
    /// deepest point lies on the flank itself (between the rack root and tip lines, 0.1 mm clear
    /// of the tip corner), the flank normal is the direction of least penetration and the
    /// halfspace contact is the contact. Otherwise (the rack tip corner on the pinion flank, at
    /// the start of approach) the full GJK/EPA query between the two convex shapes decides.
    fn pair_contact(
        &self,
        tooth: &Pose,
        xk: f64,
        left: bool,
        margin: f64,
    ) -> Option<(f64, Vector, Vector, bool)> {
        let g = &self.geometry;
        let (sa, ca) = g.pressure_angle.sin_cos();
        let side = if left { -1.0 } else { 1.0 };
        let normal = Vector::new(side * ca, sa, 0.0);
        let origin =
            Pose::from_translation(Vector::new(xk + side * 0.5 * g.tooth_thickness(), 0.0, 0.0));
        let pos12 = origin.inv_mul(tooth);
        let c = contact_halfspace_support_map(
            &pos12,
            &HalfSpace::new(normal),
            &self.pinion_tooth,
            margin,
        )?;
        if c.dist > margin {
            return None;
        }
        let deepest = tooth.transform_point(c.point2);
        let (y_root, y_tip) = (-g.dedendum_coeff * g.module, g.addendum_coeff * g.module);
        if deepest.y > y_root && deepest.y < y_tip - 1e-4 {
            let mut pt = deepest - 0.5 * c.dist * normal;
            pt.z = 0.0;
            let flank = self.on_involute(c.point2, 1e-9);
            return Some((-c.dist, -normal, pt, flank));
        }
        // Second separating axis, the rack tip line: a tooth wholly above it cannot touch.
        let lowest = tooth.transform_point(
            self.pinion_tooth
                .local_support_point(tooth.rotation.inverse() * -Vector::Y),
        );
        if lowest.y >= y_tip + margin {
            return None;
        }
        let rack_pose = Pose::from_translation(Vector::new(xk, 0.0, 0.0));
        let pos12 = tooth.inv_mul(&rack_pose);
        let c =
            contact_support_map_support_map(&pos12, &self.pinion_tooth, &self.rack_tooth, margin)?;
        if c.dist > margin {
            return None;
        }
        let mut pt = 0.5 * (tooth.transform_point(c.point1) + rack_pose.transform_point(c.point2));
        pt.z = 0.0;
        Some((-c.dist, tooth.rotation * c.normal1, pt, false))
    }

    /// Every tooth pair near mesh whose gap is at most `margin` (m), into `cache`, with the pose
    /// of the query.
    fn find_pairs(
        &self,
        mesh_frame: &Pose,
        gear_frame: &Pose,
        kin: &MeshKinematics,
        margin: f64,
        cache: &mut PairCache,
    ) {
        let g = &self.geometry;
        let z = i64::from(g.teeth);
        let dtheta = 2.0 * PI / z as f64;
        let (r, p) = (g.pitch_radius(), g.pitch());
        let rack_tip = g.addendum_coeff * g.module;
        let beta_max = g.tooth_half_angle_at(g.base_radius().max(g.root_radius()));
        let q = mesh_frame.inv_mul(gear_frame);
        let (teeth_first, teeth_last) = (*g.rack_teeth().start(), *g.rack_teeth().end());
        cache.pairs.clear();
        cache.at = Some((kin.travel, kin.angle));
        // Tooth j's centreline, seen from the centre, points at -Y rotated by j dtheta - theta
        // about +Z; the tooth nearest the rack has j dtheta ~ theta.
        let j0 = (kin.angle / dtheta).round() as i64;
        for j in j0 - self.window..=j0 + self.window {
            let off = j as f64 * dtheta - kin.angle;
            // Lowest point of the tooth, bounded by its angular half-width: skip teeth that
            // cannot come within the margin of the rack tip line.
            let lowest = r - g.tip_radius() * (off.abs() - beta_max).max(0.0).cos();
            if lowest > rack_tip + margin {
                continue;
            }
            let tooth = q * Pose::from_rotation(Rotation::from_rotation_z(j as f64 * dtheta));
            // Pitch-circle point of the tooth centreline, then the rack teeth either side.
            let xc = kin.travel + r * off.sin();
            let k_lo = (xc / p - 0.5).floor() as i64;
            for k in [k_lo, k_lo + 1] {
                if k < teeth_first || k > teeth_last {
                    continue;
                }
                let xk = g.rack_tooth_x(k);
                let left = xc < xk;
                if let Some((d, normal, point, flank)) = self.pair_contact(&tooth, xk, left, margin)
                {
                    cache.pairs.push(ToothPair {
                        pinion_tooth: j.rem_euclid(z) as u32,
                        rack_tooth: k,
                        penetration: d,
                        normal,
                        point,
                        flank,
                        left,
                    });
                }
            }
        }
    }

    /// Whether `p` (pinion tooth frame, or any frame centred on the pinion axis) lies on the
    /// involute, `tol` (m) inside the base (or root) and tip circles.
    fn on_involute(&self, p: Vector, tol: f64) -> bool {
        let g = &self.geometry;
        let rho = p.x.hypot(p.y);
        rho > g.base_radius().max(g.root_radius()) + tol && rho < g.tip_radius() - tol
    }

    /// Loads the pairs of `cache` at the pinion pose `kin` by the IMPACT law, into `out`. The
    /// pinion has moved `ds` along the rack and turned `da` about `-Z` since the query.
    ///
    /// A flank pair (involute on straight flank) follows exactly: the involute's support in the
    /// fixed flank normal `n` grows as `r_b da` and `|rho x n| = r_b` (`rho`, the contact from
    /// the pinion centre, lies on the line of action, tangent to the base circle), so
    /// `d = d_0 + n . u`, `u = (ds + da rho_y, -da rho_x)`; the contact point slides along the
    /// line of action, `x = x_0 + (ds, 0) - n_x ds n`, staying on the rack flank plane. While
    /// that point stays [`CORNER_CLEARANCE`] clear of the rack tip and root lines and of the
    /// pinion's base and tip circles this is the contact; otherwise (and for a pair that was at
    /// a corner at the query) the pair is queried again with parry, unless its gap exceeds the
    /// largest displacement of a tooth point since, `|ds| + |da| r_a`.
    #[allow(clippy::too_many_arguments)]
    fn load_pairs(
        &self,
        law: &super::coupling::ImpactLaw,
        cache: &PairCache,
        kin: &MeshKinematics,
        mesh_frame: &Pose,
        gear_frame: &Pose,
        rack: &BodyState,
        pinion: &BodyState,
        out: &mut MeshLoad,
    ) {
        let Some((s0, a0)) = cache.at else {
            return;
        };
        let g = &self.geometry;
        let (ds, da) = (kin.travel - s0, wrap(kin.angle - a0, 2.0 * PI));
        let r = g.pitch_radius();
        let (c0, c) = (Vector::new(s0, r, 0.0), Vector::new(kin.travel, r, 0.0));
        let (y_root, y_tip) = (-g.dedendum_coeff * g.module, g.addendum_coeff * g.module);
        let q = mesh_frame.inv_mul(gear_frame);
        let dtheta = 2.0 * PI / f64::from(g.teeth);
        for pair in &cache.pairs {
            let (n0, rho) = (pair.normal, pair.point - c0);
            let x = pair.point + Vector::new(ds, 0.0, 0.0) - n0.x * ds * n0;
            let interior = pair.flank
                && x.y > y_root + CORNER_CLEARANCE
                && x.y < y_tip - CORNER_CLEARANCE
                && self.on_involute(x - c, CORNER_CLEARANCE);
            let (d, nm, pm) = if interior {
                let u = Vector::new(ds + da * rho.y, -da * rho.x, 0.0);
                (pair.penetration + n0.dot(u), n0, x)
            } else if pair.penetration + ds.abs() + da.abs() * g.tip_radius() <= 0.0 {
                // No point of the tooth has moved as far as the gap.
                continue;
            } else {
                let tooth = q * Pose::from_rotation(Rotation::from_rotation_z(
                    f64::from(pair.pinion_tooth) * dtheta,
                ));
                let xk = g.rack_tooth_x(pair.rack_tooth);
                match self.pair_contact(&tooth, xk, pair.left, 0.0) {
                    Some((d, n, p, _)) => (d, n, p),
                    None => continue,
                }
            };
            if d <= 0.0 {
                continue;
            }
            let n = mesh_frame.rotation * nm;
            let point = mesh_frame.transform_point(pm);
            let rel = pinion.velocity_at(point) - rack.velocity_at(point);
            let d_rate = rel.dot(n);
            let fnorm = law.normal_force(d, d_rate);
            if fnorm == 0.0 {
                continue;
            }
            let sliding = rel - d_rate * n;
            let force = -fnorm * n + law.friction_force(fnorm, sliding);
            out.push(
                self,
                ToothLoad {
                    pinion_tooth: pair.pinion_tooth,
                    rack_tooth: pair.rack_tooth,
                    normal_force: fnorm,
                    force,
                    point,
                    penetration: d,
                },
                mesh_frame,
            );
        }
    }
}

/// `x` wrapped into (-p/2, p/2].
fn wrap(x: f64, p: f64) -> f64 {
    x - p * (x / p).round()
}
