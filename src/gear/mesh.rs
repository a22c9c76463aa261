//! One pinion meshing with the rack: kinematics in the mesh frame and the coupling forces.
//!
//! The caller gives the world poses of the mesh frame (fixed to the rack, `geometry.rs`) and of
//! the pinion's gear frame (origin on the pinion axis in the mid-face plane, `Z` along the axis
//! in the sense of the mesh frame's `Z`, `X` along the mesh `X` at `theta = 0`), and the two body
//! states. [`GearMesh::evaluate`] fills a [`MeshLoad`] with the forces on the pinion; the rack
//! takes the opposite forces at the same points.

use std::f64::consts::PI;

use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::Contact;
use parry3d_f64::query::contact::{contact_halfspace_support_map, contact_support_map_support_map};
use parry3d_f64::shape::{ConvexPolyhedron, HalfSpace, SupportMap};

use super::GearError;
use super::coupling::{BodyState, Coupling};
use super::geometry::{GearGeometry, InvoluteTooth, involute_fn};
use super::loads::{MeshLoad, ToothLoad, lewis_form_factor, lewis_root_stress};
pub use super::pairs::{CacheLimits, PairCache, ToothPair};

/// Clearance below the rack tip line (m) within which the deepest point of a halfspace query
/// is taken as a flank-on-flank contact: 0.1 mm, a fifth of the reference normal backlash;
/// closer to the tip corner the full GJK/EPA query decides (`docs/gears.md`, "Coupling
/// levels").
const TIP_CLEARANCE: f64 = 1e-4;

/// A pinion-rack mesh: geometry, coupling, and the tooth shapes built once.
#[derive(Debug, Clone)]
pub struct GearMesh {
    /// Geometry.
    pub geometry: GearGeometry,
    /// Coupling level and its law.
    pub coupling: Coupling,
    /// Lewis form factor Y of the generated tooth (load at the tip).
    pub lewis_y: f64,
    /// Lewis root stress per newton of tooth normal force (Pa/N,
    /// [`super::loads::lewis_root_stress`] at 1 N), read for every tooth in contact.
    root_stress_per_newton: f64,
    pinion_tooth: InvoluteTooth,
    rack_tooth: ConvexPolyhedron,
    /// Teeth examined on each side of the tooth nearest the rack.
    window: i64,
    /// Polar half-angle of a tooth at the base circle (rad), and `inv` of the pressure angle at
    /// the tip circle: constants of [`Self::load_pairs`].
    base_half_angle: f64,
    tip_involute: f64,
    /// `(sin, cos, tan)` of the pressure angle, read in every mesh subcycle.
    pressure: (f64, f64, f64),
    /// Base radius `r_b` (m, [`GearGeometry::base_radius`]), read in every mesh subcycle.
    base_radius: f64,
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
        let lewis_y = lewis_form_factor(&geometry);
        Ok(GearMesh {
            geometry,
            coupling,
            lewis_y,
            root_stress_per_newton: lewis_root_stress(&geometry, lewis_y, 1.0),
            pinion_tooth: geometry.involute_tooth(),
            rack_tooth: geometry.rack_tooth_shape()?,
            window: (reach / dtheta).ceil() as i64,
            base_half_angle: geometry.tooth_half_angle_at(geometry.base_radius()),
            tip_involute: involute_fn((geometry.base_radius() / geometry.tip_radius()).acos()),
            pressure: {
                let (sa, ca) = geometry.pressure_angle.sin_cos();
                (sa, ca, sa / ca)
            },
            base_radius: geometry.base_radius(),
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
        let q = mesh_frame.inv_mul(gear_frame);
        let xr = q.rotation * Vector::X;
        let ex = mesh_frame.rotation * Vector::X;
        let ez = mesh_frame.rotation * Vector::Z;
        let c = gear_frame.translation;
        self.kinematics_at(
            q.translation.x,
            -xr.y.atan2(xr.x),
            ex.dot(pinion.velocity_at(c) - rack.velocity_at(c)),
            -ez.dot(pinion.angvel - rack.angvel),
        )
    }

    /// The same from the pinion-centre travel along the rack `s` (m), its angle about `-Z`
    /// (rad, any turn) and their rates: `te = s - r theta` wrapped to a pitch,
    /// `d = -te cos(a)`, `d' = (r theta' - s') cos(a)`.
    ///
    /// Source: the transmission error of rolling on the pitch line, `te = s - r theta`
    /// (`docs/gears.md`, "Coupling levels").
    pub fn kinematics_at(
        &self,
        travel: f64,
        angle: f64,
        travel_rate: f64,
        angle_rate: f64,
    ) -> MeshKinematics {
        let g = &self.geometry;
        let angle = wrap(angle, 2.0 * PI);
        let te = wrap(travel - g.pitch_radius() * angle, g.pitch());
        let ca = self.pressure.1;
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
    ///
    /// Source: `docs/gears.md`, "Coupling levels" (rigid, linear mesh spring, ADAMS IMPACT tooth
    /// contact).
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
            Coupling::MeshSpring(spring) => self.spring_load(&spring, &kin, mesh_frame, out),
            Coupling::ToothContact(law) => {
                let q = mesh_frame.inv_mul(gear_frame);
                let rel = |p: Vector| pinion.velocity_at(p) - rack.velocity_at(p);
                self.candidates(&kin, &q, 0.0, |j, k, tooth, xk, left| {
                    if let Some((d, n, point)) = self.pair_contact(tooth, xk, left) {
                        let contact = PairContact {
                            d,
                            n,
                            point,
                            pitch: kin.travel,
                        };
                        self.load_contact(&law, (j, k), contact, mesh_frame, &rel, out);
                    }
                });
            }
        }
    }

    /// The `mesh_spring` force along the line of action of the loaded flank, at the pitch point.
    ///
    /// Source: the linear mesh spring with backlash ([`crate::gear::MeshSpring::normal_force`],
    /// `docs/gears.md`).
    fn spring_load(
        &self,
        spring: &super::coupling::MeshSpring,
        kin: &MeshKinematics,
        mesh_frame: &Pose,
        out: &mut MeshLoad,
    ) {
        let g = &self.geometry;
        let f = spring.normal_force(kin.approach, kin.approach_rate, g.normal_backlash());
        if f != 0.0 {
            let (sa, ca, _) = self.pressure;
            // Line of action of the drive (+) flank, pushing the pinion +X and away from the
            // rack; the coast flank's mirrors X. Both pass the pitch point.
            let n = Vector::new(f.signum() * ca, sa, 0.0);
            let point = mesh_frame.transform_point(Vector::new(kin.travel, 0.0, 0.0));
            let force = mesh_frame.rotation * (f.abs() * n);
            out.push(
                self.root_stress_per_newton,
                ToothLoad {
                    pinion_tooth: 0,
                    rack_tooth: 0,
                    normal_force: f.abs(),
                    force,
                    point,
                    penetration: kin.approach.abs() - 0.5 * g.normal_backlash(),
                    conjugate: true,
                },
                mesh_frame,
            );
        }
    }

    /// [`Self::evaluate`] with the tooth pairs of `tooth_contact` taken from the cache in `out`,
    /// queried again only when the pinion has moved beyond `limits` since the last query
    /// (`docs/gears.md`, "Cost in the prototype"); between queries each pair follows the
    /// pinion exactly (`Self::load_pairs`). The pinion axis is taken at the pitch radius from
    /// the rack's pitch line, in the mid-face plane, as in the mesh frame's definition.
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
        let rel = |p: Vector| pinion.velocity_at(p) - rack.velocity_at(p);
        self.cached_loads(&law, &kin, mesh_frame, &rel, limits, out);
    }

    /// [`Self::evaluate_cached`] in the mesh frame, against a fixed rack, for a pinion at travel
    /// `s` (m) and angle `theta` (rad, about `-Z`) with their rates: what a rig integrated in
    /// those coordinates ([`super::planar_rig`]) has, without building poses.
    pub fn evaluate_planar(
        &self,
        (travel, angle): (f64, f64),
        (travel_rate, angle_rate): (f64, f64),
        limits: CacheLimits,
        out: &mut MeshLoad,
    ) {
        let kin = self.kinematics_at(travel, angle, travel_rate, angle_rate);
        out.clear();
        out.transmission_error = kin.transmission_error;
        match self.coupling {
            Coupling::Rigid => {}
            Coupling::MeshSpring(spring) => self.spring_load(&spring, &kin, &Pose::IDENTITY, out),
            Coupling::ToothContact(law) => {
                let c = Vector::new(travel, self.geometry.pitch_radius(), 0.0);
                let omega = Vector::new(0.0, 0.0, -angle_rate);
                let rel = |p: Vector| Vector::new(travel_rate, 0.0, 0.0) + omega.cross(p - c);
                self.cached_loads(&law, &kin, &Pose::IDENTITY, &rel, limits, out);
            }
        }
    }

    /// A pinion at travel `s` (its centre along the rack, m) and angle `theta` (rad, about `-Z`)
    /// with their rates, against the fixed rack of the mesh frame: [`Self::evaluate_planar`]
    /// with the tooth pairs cached within `cache`, else [`Self::evaluate`] at the pose and
    /// velocities those coordinates give (pairs queried every call). What a rig stepped in
    /// joint coordinates reads ([`super::planar_rig`], [`super::rig`]).
    pub fn evaluate_pinion(
        &self,
        (travel, angle): (f64, f64),
        (travel_rate, angle_rate): (f64, f64),
        cache: Option<CacheLimits>,
        out: &mut MeshLoad,
    ) {
        match cache {
            Some(limits) => {
                self.evaluate_planar((travel, angle), (travel_rate, angle_rate), limits, out)
            }
            None => {
                let c = Vector::new(travel, self.geometry.pitch_radius(), 0.0);
                let pose = Pose::from_parts(c, Rotation::from_rotation_z(-angle));
                let pinion = BodyState {
                    pose,
                    center_of_mass: c,
                    linvel: Vector::new(travel_rate, 0.0, 0.0),
                    angvel: Vector::new(0.0, 0.0, -angle_rate),
                };
                let rack = BodyState::at_rest(Pose::IDENTITY);
                self.evaluate(&Pose::IDENTITY, &rack, &pose, &pinion, out)
            }
        }
    }

    /// The cached `tooth_contact` loads at `kin`; `rel(p)`: the pinion's velocity relative to
    /// the rack at world point `p`.
    fn cached_loads(
        &self,
        law: &super::coupling::ImpactLaw,
        kin: &MeshKinematics,
        mesh_frame: &Pose,
        rel: &dyn Fn(Vector) -> Vector,
        limits: CacheLimits,
        out: &mut MeshLoad,
    ) {
        let r = self.geometry.pitch_radius();
        let mut pairs = std::mem::take(&mut out.cache);
        let stale = pairs.at.is_none_or(|(s0, a0)| {
            let (ds, da) = (kin.travel - s0, wrap(kin.angle - a0, 2.0 * PI));
            ds.abs() > limits.roll || (r * da - ds).abs() > limits.approach
        });
        if stale {
            self.find_pairs(kin, limits, &mut pairs);
        }
        out.clear();
        out.transmission_error = kin.transmission_error;
        self.load_pairs(law, &pairs, kin, mesh_frame, rel, out);
        out.cache = pairs;
    }

    /// The pinion's gear frame in the mesh frame at `kin`.
    fn gear_pose(&self, kin: &MeshKinematics) -> Pose {
        Pose::from_parts(
            Vector::new(kin.travel, self.geometry.pitch_radius(), 0.0),
            Rotation::from_rotation_z(-kin.angle),
        )
    }

    /// Contact of a pinion tooth (pose `tooth` in the mesh frame) with rack tooth `k` centred at
    /// `xk`, whose left (`left = true`) or right flank faces it: (penetration, mesh-frame normal
    /// out of the pinion tooth, mesh-frame contact point in the mid-face plane); `None` when the
    /// teeth do not touch.
    ///
    /// First the parry halfspace query against the facing flank's plane: the rack tooth lies in
    /// that halfspace, so no penetration of it means no contact (an exact separating axis). If the
    /// deepest point lies on the flank itself (between the rack root and tip lines, 0.1 mm clear
    /// of the tip corner), the flank normal is the direction of least penetration and the
    /// halfspace contact is the contact. Otherwise (the rack tip corner on the pinion flank, at
    /// the start of approach) the full GJK/EPA query between the two convex shapes decides.
    fn pair_contact(&self, tooth: &Pose, xk: f64, left: bool) -> Option<(f64, Vector, Vector)> {
        let g = &self.geometry;
        let (normal, c) = self.plane_contact(tooth, xk, left, 0.0)?;
        let deepest = tooth.transform_point(c.point2);
        let (y_root, y_tip) = (-g.dedendum_coeff * g.module, g.addendum_coeff * g.module);
        if deepest.y > y_root && deepest.y < y_tip - TIP_CLEARANCE {
            let mut pt = deepest - 0.5 * c.dist * normal;
            pt.z = 0.0;
            return Some((-c.dist, -normal, pt));
        }
        // Second separating axis, the rack tip line: a tooth wholly above it cannot touch.
        let lowest = tooth.transform_point(
            self.pinion_tooth
                .local_support_point(tooth.rotation.inverse() * -Vector::Y),
        );
        if lowest.y >= y_tip {
            return None;
        }
        let rack_pose = Pose::from_translation(Vector::new(xk, 0.0, 0.0));
        let pos12 = tooth.inv_mul(&rack_pose);
        let c = contact_support_map_support_map(&pos12, &self.pinion_tooth, &self.rack_tooth, 0.0)?;
        if c.dist >= 0.0 {
            return None;
        }
        let mut pt = 0.5 * (tooth.transform_point(c.point1) + rack_pose.transform_point(c.point2));
        pt.z = 0.0;
        Some((-c.dist, tooth.rotation * c.normal1, pt))
    }

    /// The parry halfspace query of a pinion tooth (pose `tooth`, mesh frame) against the plane
    /// of rack tooth `xk`'s flank facing it: the plane's normal (out of the rack, mesh frame)
    /// and the contact (`point2`, the tooth's deepest point, in the tooth's frame); `None` when
    /// the gap exceeds `margin` (m).
    fn plane_contact(
        &self,
        tooth: &Pose,
        xk: f64,
        left: bool,
        margin: f64,
    ) -> Option<(Vector, Contact)> {
        let (normal, origin) = self.flank_plane(xk, left);
        let pos12 = Pose::from_translation(origin).inv_mul(tooth);
        let c = contact_halfspace_support_map(
            &pos12,
            &HalfSpace::new(normal),
            &self.pinion_tooth,
            margin,
        )?;
        (c.dist <= margin).then_some((normal, c))
    }

    /// The plane of rack tooth `xk`'s left or right flank: its normal out of the tooth and its
    /// point on the pitch line (mesh frame).
    fn flank_plane(&self, xk: f64, left: bool) -> (Vector, Vector) {
        let g = &self.geometry;
        let (sa, ca, _) = self.pressure;
        let side = if left { -1.0 } else { 1.0 };
        (
            Vector::new(side * ca, sa, 0.0),
            Vector::new(xk + side * 0.5 * g.tooth_thickness(), 0.0, 0.0),
        )
    }

    /// The tip corner of rack tooth `xk`'s left or right flank: on the flank's plane, at the
    /// rack tip line `h_a m` (mesh frame).
    fn rack_tip_corner(&self, xk: f64, left: bool) -> Vector {
        let (_, origin) = self.flank_plane(xk, left);
        let side = if left { -1.0 } else { 1.0 };
        let y_tip = self.geometry.addendum_coeff * self.geometry.module;
        origin + Vector::new(-side * self.pressure.2 * y_tip, y_tip, 0.0)
    }

    /// The tooth pairs near mesh: `each(j, k, tooth, xk, left)` for pinion tooth `j` (pose
    /// `tooth` in the mesh frame) against rack tooth `k` centred at `xk`, whose left flank faces
    /// it when `left`. The teeth within the angular window whose lowest point comes within
    /// `margin` of the rack tip line, each against the two rack teeth either side of its
    /// centreline; `q` is the pinion's gear frame in the mesh frame.
    fn candidates(
        &self,
        kin: &MeshKinematics,
        q: &Pose,
        margin: f64,
        mut each: impl FnMut(i64, i64, &Pose, f64, bool),
    ) {
        let g = &self.geometry;
        let dtheta = 2.0 * PI / f64::from(g.teeth);
        let (r, p) = (g.pitch_radius(), g.pitch());
        let rack_tip = g.addendum_coeff * g.module;
        let beta_max = g.tooth_half_angle_at(g.base_radius().max(g.root_radius()));
        let (teeth_first, teeth_last) = (*g.rack_teeth().start(), *g.rack_teeth().end());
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
            let tooth = *q * Pose::from_rotation(Rotation::from_rotation_z(j as f64 * dtheta));
            // Pitch-circle point of the tooth centreline, then the rack teeth either side.
            let xc = kin.travel + r * off.sin();
            let k_lo = (xc / p - 0.5).floor() as i64;
            for k in [k_lo, k_lo + 1] {
                if (teeth_first..=teeth_last).contains(&k) {
                    let xk = g.rack_tooth_x(k);
                    each(j, k, &tooth, xk, xc < xk);
                }
            }
        }
    }

    /// The tooth pairs near mesh that can touch before the cache goes stale, into `cache`, with
    /// the pose of the query. The gap of a pinion flank to a rack flank's plane is invariant in
    /// pure roll while the flank's support lies on the involute (`r_b da = cos(a) ds`), and it
    /// changes by at most the approach change otherwise, so such pairs are kept within
    /// `limits.approach` of the plane. A pair whose deepest point is a corner can close by the
    /// displacement of a tooth point, `|ds| + |da| r_a <= 2.1 roll + 1.1 approach` for the
    /// reference gear's `r_a / r = 1.1`; those are kept within that (bounded with `r_a / r`).
    fn find_pairs(&self, kin: &MeshKinematics, limits: CacheLimits, cache: &mut PairCache) {
        let g = &self.geometry;
        let z = i64::from(g.teeth);
        let r_start = g.base_radius().max(g.root_radius());
        let reach = g.tip_radius() / g.pitch_radius();
        let margin = (1.0 + reach) * limits.roll + reach * limits.approach;
        cache.pairs.clear();
        cache.at = Some((kin.travel, kin.angle));
        let q = self.gear_pose(kin);
        self.candidates(kin, &q, margin, |j, k, tooth, xk, left| {
            if let Some((_, c)) = self.plane_contact(tooth, xk, left, margin) {
                let rho = c.point2.x.hypot(c.point2.y);
                if rho <= r_start + 1e-9 && !self.rack_corner_within(tooth, xk, left, margin) {
                    // The root corner under the plane, far above the rack tooth: only the rack
                    // tip corner could reach this flank, and it is angularly out of reach.
                    return;
                }
                let on_involute = rho > r_start + 1e-9 && rho < g.tip_radius() - 1e-9;
                if on_involute && -c.dist < -limits.approach {
                    return;
                }
                let mut deepest = tooth.transform_point(c.point2);
                deepest.z = 0.0;
                cache.pairs.push(ToothPair {
                    pinion_tooth: j.rem_euclid(z) as u32,
                    rack_tooth: k,
                    left,
                    plane_depth: -c.dist,
                    deepest: on_involute.then_some(deepest),
                });
            }
        });
    }

    /// Whether rack tooth `xk`'s tip corner on its `left` (or right) flank lies within the
    /// pinion tooth (pose `tooth`, mesh frame) or within `margin` (m) of it, judged by its
    /// radius and its polar angle from the tooth centreline (a tooth spans at most
    /// `beta(r_start)` either side): a bound, not the contact.
    fn rack_corner_within(&self, tooth: &Pose, xk: f64, left: bool, margin: f64) -> bool {
        let g = &self.geometry;
        // In the tooth's frame the centreline is -Y.
        let b = tooth.inverse_transform_point(self.rack_tip_corner(xk, left));
        let rho = b.x.hypot(b.y);
        let r_start = g.base_radius().max(g.root_radius());
        let off = b.x.atan2(-b.y).abs();
        rho < g.tip_radius() + margin
            && rho > r_start - margin
            && off < g.tooth_half_angle_at(r_start) + margin / r_start
    }

    /// Involute angle of a point `b` (pinion frame) for the flank side `sigma`:
    /// `F(b) = phi + sigma inv(acos(r_b/|b|))`, `phi` its polar angle, `inv(a) = tan a - a`
    /// ([`involute_fn`]). `F` is constant on a flank, `gamma = phi_c + sigma beta(r_b)` for the
    /// tooth whose centreline is at `phi_c` ([`GearGeometry::tooth_half_angle_at`]); the
    /// involutes of one base circle are parallel curves, so a point lies
    /// `-sigma r_b (F(b) - gamma)` deep under the flank, along the flank's normal through it,
    /// tangent to the base circle.
    ///
    /// Source: ISO 21771 (involute of the base circle in polar form).
    fn involute_angle(&self, b: Vector, sigma: f64) -> f64 {
        let rb = self.base_radius;
        // `inv(acos(c)) = tan(acos(c)) - acos(c) = sqrt(1 - c^2)/c - acos(c)`, `c = r_b/|b|`.
        let c = rb / b.x.hypot(b.y).max(rb);
        b.y.atan2(b.x) + sigma * ((1.0 - c * c).sqrt() / c - c.acos())
    }

    /// Loads the pairs of `cache` at the pinion pose `kin` by the IMPACT law, into `out`, each in
    /// closed form from the geometry (pinion frame `b`, turned by `theta` from the mesh frame;
    /// `n`, the rack flank's plane normal into the rack; the pinion flank facing it has side
    /// `sigma` and involute angle `gamma`, [`Self::involute_angle`]):
    /// - the flank's support point in `n` lies on the line of action, tangent to the base
    ///   circle at `r_b e_B`, `e_B = n_b` turned by `-sigma 90 deg`:
    ///   `X_b = r_b e_B + L n_b`, `L = sigma r_b (gamma - phi(e_B))` (for a pair found on the
    ///   involute, the same point follows from the query's, without trigonometry); its depth
    ///   under the plane is the contact while it meets the plane on the rack flank, between root
    ///   and tip lines, and lies on the involute (`r_b < |X_b| < r_a`);
    /// - where that point has passed the rack's tip line, the rack tip corner `P` in the pinion
    ///   flank: `d = -sigma r_b (F(P) - gamma)`, along the flank normal through `P`,
    ///   `sigma cos(a) e_phi + sin(a) e_rho`, `cos(a) = r_b / |P|`;
    /// - where it has passed the pinion's tip circle, the pinion's tip corner `T` (the
    ///   involute's end: `F(T) = gamma`, `|T| = r_a`) under the rack flank's plane.
    ///
    /// At each boundary the contact point is the corner, so the regimes join continuously.
    /// Near the rack root or the pinion's base circle the pair is queried with parry. A pair
    /// whose gap to the flank's plane at the query exceeds the largest displacement of a tooth
    /// point since, `|ds| + |da| r_a`, is skipped (the plane separates the teeth).
    ///
    /// Source: the ADAMS IMPACT law ([`crate::gear::ImpactLaw`]) on the penetration of involute
    /// flanks (ISO 21771), `docs/gears.md`, "Cost in the prototype", change 2.
    #[allow(clippy::too_many_arguments)]
    fn load_pairs(
        &self,
        law: &super::coupling::ImpactLaw,
        cache: &PairCache,
        kin: &MeshKinematics,
        mesh_frame: &Pose,
        rel: &dyn Fn(Vector) -> Vector,
        out: &mut MeshLoad,
    ) {
        let Some((s0, a0)) = cache.at else {
            return;
        };
        let g = &self.geometry;
        let (ds, da) = (kin.travel - s0, wrap(kin.angle - a0, 2.0 * PI));
        let (rb, ra) = (self.base_radius, g.tip_radius());
        let r_start = rb.max(g.root_radius());
        let (c0, c) = (
            Vector::new(s0, g.pitch_radius(), 0.0),
            Vector::new(kin.travel, g.pitch_radius(), 0.0),
        );
        let (y_root, y_tip) = (-g.dedendum_coeff * g.module, g.addendum_coeff * g.module);
        let to_body = Rotation::from_rotation_z(kin.angle);
        let to_mesh = to_body.inverse();
        let dtheta = 2.0 * PI / f64::from(g.teeth);
        let reach = ds.abs() + da.abs() * ra;
        for pair in &cache.pairs {
            if pair.plane_depth + reach <= 0.0 {
                // The flank's plane separates the teeth: no tooth point has moved as far as
                // the gap.
                continue;
            }
            let xk = g.rack_tooth_x(pair.rack_tooth);
            let (normal, origin) = self.flank_plane(xk, pair.left);
            let n0 = -normal;
            // The rack's left flank faces the pinion flank counter-clockwise of its centreline.
            let sigma = if pair.left { 1.0 } else { -1.0 };
            let gamma =
                -0.5 * PI + f64::from(pair.pinion_tooth) * dtheta + sigma * self.base_half_angle;
            let depth = |x: Vector| n0.dot(x - origin);
            let (xs, d_flank, roll) = match pair.deepest {
                // Found on the involute: the support moves along the line of action as
                // `n . u`, `u = (ds + da rho_y, -da rho_x)`, exact because `|rho x n| = r_b`.
                Some(p0) => {
                    let rho = p0 - c0;
                    let d =
                        pair.plane_depth + n0.dot(Vector::new(ds + da * rho.y, -da * rho.x, 0.0));
                    let xs =
                        p0 + Vector::new(ds, 0.0, 0.0) + (d - pair.plane_depth - n0.x * ds) * n0;
                    (xs, d, 0.0)
                }
                None => {
                    let nb = to_body * n0;
                    let e_b = Vector::new(sigma * nb.y, -sigma * nb.x, 0.0);
                    // `n0` points at `-sigma alpha - (1 - sigma) pi/2`, so `e_B` (it turned
                    // by `theta`, then by `-sigma 90 deg`) at `theta - pi/2 - sigma alpha`
                    // modulo a turn: its polar angle without `atan2`.
                    let phi_b = kin.angle - 0.5 * PI - sigma * g.pressure_angle;
                    let roll = sigma * rb * wrap(gamma - phi_b, 2.0 * PI);
                    let xs = c + to_mesh * (rb * e_b + roll * nb);
                    (xs, depth(xs), roll)
                }
            };
            let rs = (xs - c).length();
            let xr = xs - d_flank * n0;
            // The rack tip corner in the pinion flank.
            let rack_corner = || {
                let p = self.rack_tip_corner(xk, pair.left);
                let b = to_body * (p - c);
                let rho = b.length();
                (rho > r_start && rho < ra).then(|| {
                    let d = -sigma * rb * wrap(self.involute_angle(b, sigma) - gamma, 2.0 * PI);
                    let (ca, e_rho) = (rb / rho, b / rho);
                    let e_phi = Vector::new(-e_rho.y, e_rho.x, 0.0);
                    let n = to_mesh * (sigma * ca * e_phi + (1.0 - ca * ca).sqrt() * e_rho);
                    (d, n, p + 0.5 * d * n)
                })
            };
            let followed = if roll < 0.0 || rs <= r_start {
                // The flank faces the plane nowhere: only the rack corner can reach it.
                rack_corner()
            } else if rs < ra {
                if xr.y >= y_tip {
                    rack_corner()
                } else {
                    (xr.y > y_root).then_some((d_flank, n0, xs - 0.5 * d_flank * n0))
                }
            } else if xr.y < y_tip {
                // The pinion's tip corner, where the involute ends.
                let phi = gamma - sigma * self.tip_involute;
                let t = c + to_mesh * Vector::new(ra * phi.cos(), ra * phi.sin(), 0.0);
                let d = depth(t);
                let on_rack = t - d * n0;
                (on_rack.y > y_root && on_rack.y < y_tip).then_some((d, n0, t - 0.5 * d * n0))
            } else {
                // Past both tips: apart.
                continue;
            };
            let (d, n, point) = match followed {
                Some(contact) => contact,
                None => {
                    let tooth = self.gear_pose(kin)
                        * Pose::from_rotation(Rotation::from_rotation_z(
                            f64::from(pair.pinion_tooth) * dtheta,
                        ));
                    match self.pair_contact(&tooth, xk, pair.left) {
                        Some(contact) => contact,
                        None => continue,
                    }
                }
            };
            let ids = (i64::from(pair.pinion_tooth), pair.rack_tooth);
            let contact = PairContact {
                d,
                n,
                point,
                pitch: kin.travel,
            };
            self.load_contact(law, ids, contact, mesh_frame, rel, out);
        }
    }

    /// Loads one contact (`PairContact`: penetration, normal out of the pinion tooth and point, mesh
    /// frame) by the IMPACT law with its friction, and records it in `out`; `ids`: the pinion
    /// tooth (any integer, taken modulo z) and the rack tooth; `rel(p)`: the pinion's velocity
    /// relative to the rack at world point `p`.
    ///
    /// Source: the ADAMS IMPACT law with regularised Coulomb friction (`docs/gears.md`, "Coupling
    /// levels").
    fn load_contact(
        &self,
        law: &super::coupling::ImpactLaw,
        ids: (i64, i64),
        PairContact { d, n, point, pitch }: PairContact,
        mesh_frame: &Pose,
        rel: &dyn Fn(Vector) -> Vector,
        out: &mut MeshLoad,
    ) {
        if d <= 0.0 {
            return;
        }
        let conjugate = self.on_line_of_action(point, pitch);
        let n = mesh_frame.rotation * n;
        let point = mesh_frame.transform_point(point);
        let rel = rel(point);
        let d_rate = rel.dot(n);
        let fnorm = law.normal_force(d, d_rate);
        if fnorm == 0.0 {
            return;
        }
        let sliding = rel - d_rate * n;
        let force = -fnorm * n + law.friction_force(fnorm, sliding);
        out.push(
            self.root_stress_per_newton,
            ToothLoad {
                pinion_tooth: ids.0.rem_euclid(i64::from(self.geometry.teeth)) as u32,
                rack_tooth: ids.1,
                normal_force: fnorm,
                force,
                point,
                penetration: d,
                conjugate,
            },
            mesh_frame,
        );
    }

    /// Whether a contact point (mesh frame, mid-face) lies on a line of action, within
    /// [`LINE_OF_ACTION_TOLERANCE`]: the involute flank in conjugate contact with the rack flank
    /// touches it on the line through the pitch point `(pitch, 0)` along the flank normal
    /// `(+-cos(alpha), sin(alpha))` (ISO 21771, the path of contact), for either flank. A tip
    /// corner (a pinion tip or the rack tip, which only a loaded mesh brings into contact
    /// outside the path of contact) touches off it (`docs/gears.md`, "Loads").
    fn on_line_of_action(&self, point: Vector, pitch: f64) -> bool {
        let (sa, ca, _) = self.pressure;
        let (x, y) = (point.x - pitch, point.y);
        // Distance to the drive flank's line (direction (cos a, sin a)) and the coast flank's.
        let off = (x * sa - y * ca).abs().min((x * sa + y * ca).abs());
        off <= LINE_OF_ACTION_TOLERANCE
    }
}

/// One contact of a tooth pair, in the mesh frame: penetration `d` (m), normal `n` out of the
/// pinion tooth, contact point in the mid-face plane, and the travel `pitch` of the pinion's
/// pitch point along the rack (m).
struct PairContact {
    d: f64,
    n: Vector,
    point: Vector,
    pitch: f64,
}

/// How far off a line of action a contact point may lie and still count as conjugate (m). The
/// flank contacts are computed on the line (closed form) or from the deepest vertex of the
/// polygonal involute (parry), well inside 10 um; a tip corner leaves the line at `sin(alpha)`
/// times the roll past the end of the path of contact, so 10 um misclassifies 30 um of roll per
/// corner, 4e-4 of a base pitch (`docs/gears.md`, "Loads").
const LINE_OF_ACTION_TOLERANCE: f64 = 1e-5;

/// `x` wrapped into (-p/2, p/2].
fn wrap(x: f64, p: f64) -> f64 {
    x - p * (x / p).round()
}
