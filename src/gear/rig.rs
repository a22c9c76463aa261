//! The gear subsystem as rapier bodies on joints: a fixed rack, a carriage on a prismatic joint
//! along the rack (or held), and pinions on revolute joints on the carriage, all rapier
//! multibody (reduced-coordinate) joints, so the joints are exact and every compliance in the
//! rig is the mesh's. The prototype builds it from the rig URDF (`prototype::gear_drive`);
//! [`super::planar_rig`] is its reduced model.
//!
//! World frame = mesh frame (`geometry.rs`): rack along `X`, pinions at `Y = r`, axes along `Z`.
//! Pinion k sits at `X = k * spacing` from the first; at a fractional number of pitches it starts
//! turned by `(X mod p) / r`, so that every pinion starts centred in a rack tooth space.
//! Each substep: the mesh forces are evaluated from the joint coordinates and their rates and
//! applied to the pinions (the rack is fixed, its reactions are reported, not applied), with the
//! motor torques and the external carriage force; then the multibody takes one step of symplectic
//! Euler through rapier's multibody API ([`RapierRig::integrate`]).
//!
//! Why not `PhysicsWorld::step`: the pipeline's step of these 10 bodies costs 47 to 81 us
//! (release), most of it the mass matrix (with its Coriolis workspace) built and factorised again
//! and solver scaffolding for constraints the rig does not have; the mesh needs about 9 300 such
//! steps per simulated second (`docs/decisions.md`, "The rig's multibody is stepped through
//! rapier's multibody API"). The rig's configuration space is flat: the carriage translates along
//! one axis, every pinion is a rotor symmetric about its axis and turns about it, the root is
//! fixed. So its mass matrix and its body Jacobians `J_i` are constant and its Coriolis and
//! gyroscopic terms are zero, and one step of rapier's multibody (reduced coordinates, rapier's
//! `Multibody::update_acceleration` and `integrate`) is `v <- v + h M^-1 sum_i J_i^T w_i`,
//! `q <- q + h v`, with `M^-1` the inverse of rapier's factorised mass matrix (taken once, from
//! one pipeline step at rest).
//!
//! The state the mesh reads comes from the same constants: body `i` has moved by `J_i q` since
//! `q = 0` and moves at `J_i v` (the carriage's travel along X, a pinion's turn about Z). The
//! step's displacements `h v` are summed and handed to rapier's `Multibody::apply_displacements`
//! (which adds them to the joint coordinates and rebuilds each revolute joint's rotation, a sine
//! and a cosine per pinion) once per string substep, with rapier's forward kinematics, its most
//! expensive part of the step ([`RapierRig::sync_bodies`]); in between, a coordinate is rapier's
//! plus the displacement not yet handed over. So the world's bodies and joints hold the rig's
//! state at each string substep; the mesh reads the coordinates so completed, never the poses.
//! `tests/gear.rs` checks the step against symplectic Euler in closed form and rapier's own
//! pipeline step, the coordinate readout against rapier's forward kinematics, and the planar rig
//! against this rig.

use nalgebra::{DMatrix, DVector};
use parry3d_f64::math::{Rotation, Vector};
use rapier3d_f64::prelude::*;

use super::GearError;
use super::loads::MeshLoad;
use super::mesh::{CacheLimits, GearMesh};

/// How the carriage moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Carriage {
    /// Fixed: the pinions turn on fixed axes.
    Held,
    /// On a prismatic joint along the rack, with this mass (kg).
    Free {
        /// Carriage mass without the pinions (kg).
        mass: f64,
        /// The joint's limits `[lower, upper]` on the carriage travel from its start (m): one-sided
        /// stops ([`stop_velocity`]); infinite bounds mean none.
        stops: [f64; 2],
        /// Coulomb friction of the guide (N), its `<dynamics friction>` ([`friction_impulse`]).
        friction: f64,
    },
}

impl Carriage {
    /// A free carriage of mass `mass` (kg) without stops.
    pub const fn free(mass: f64) -> Self {
        Carriage::Free {
            mass,
            stops: [f64::NEG_INFINITY, f64::INFINITY],
            friction: 0.0,
        }
    }
}

/// The impulse of Coulomb friction of bound `bound` (N s, the friction force times the step) on a
/// coordinate moving at `w` (m/s or rad/s, after the step's other forces) with mobility `mobility`
/// (the rate's change per unit impulse): the impulse that stops it, `-w / mobility`, where that is
/// within the bound (sticking), else the bound against the motion (sliding). The velocity-level
/// friction of rapier's contact solver, with one coefficient for sticking and sliding: no
/// regularisation speed. 0 for a coordinate that nothing can move (`mobility` 0).
pub fn friction_impulse(w: f64, mobility: f64, bound: f64) -> f64 {
    if mobility <= 0.0 || bound <= 0.0 {
        return 0.0;
    }
    (-w / mobility).clamp(-bound, bound)
}

/// The velocity at which a coordinate at `s` (m) moving at `w` (m/s, after the step's forces)
/// ends the step of `h` (s) on or inside its stops `[lo, hi]` (m), if it would pass one: `(lim -
/// s) / h`, the velocity-level one-sided limit of rapier's joint limits (restitution 0, no
/// bounce: the stop takes the travel's momentum, an inelastic end stop), else `None`.
///
/// The stop's impulse is what takes `w` there: `m_eff (w_stop - w)`, its force that over `h`.
pub fn stop_velocity(s: f64, w: f64, [lo, hi]: [f64; 2], h: f64) -> Option<f64> {
    let next = s + h * w;
    if next > hi {
        Some((hi - s) / h)
    } else if next < lo {
        Some((lo - s) / h)
    } else {
        None
    }
}

/// Rig parameters.
#[derive(Debug, Clone)]
pub struct RigSpec {
    /// The mesh (geometry and coupling) shared by all pinions.
    pub mesh: GearMesh,
    /// Number of pinions.
    pub pinions: usize,
    /// Pinion spacing along the rack, in pitches.
    pub spacing_pitches: f64,
    /// Pinion mass (kg).
    pub pinion_mass: f64,
    /// Pinion moment of inertia about its axis (kg m^2).
    pub pinion_inertia: f64,
    /// Viscous damping of each pinion's joint (N m s/rad): the URDF's `<dynamics damping>`, a
    /// torque `-c w` about the axis.
    pub pinion_damping: f64,
    /// Coulomb friction of each pinion's joint (N m): the URDF's `<dynamics friction>`
    /// ([`friction_impulse`]).
    pub pinion_friction: f64,
    /// Carriage.
    pub carriage: Carriage,
    /// Carriage travel along the rack at the start, a whole number of pitches (m): where on
    /// the rack (centred at 0) the first pinion starts.
    pub start_travel: f64,
    /// Substep (s).
    pub substep: f64,
}

impl RigSpec {
    /// Length of the toothed rack (m): its whole teeth ([`super::GearGeometry::rack_teeth`]).
    pub fn rack_teeth_span(&self) -> f64 {
        let t = self.mesh.geometry.rack_teeth();
        (t.end() - t.start() + 1) as f64 * self.mesh.geometry.pitch()
    }

    /// The rack's extent `[lo, hi]` along X minus the pinion row's, for the first pinion's
    /// centre, each end short by one pitch plus a tip radius (m): where all pinions mesh fully.
    pub fn meshing_range(&self) -> [f64; 2] {
        let g = &self.mesh.geometry;
        let span = (self.pinions.max(1) - 1) as f64 * self.spacing_pitches * g.pitch();
        let margin = g.pitch() + g.tip_radius();
        let half = 0.5 * self.rack_teeth_span();
        [-half + margin, half - margin - span]
    }

    /// One initial angle per pinion, or the error naming the mismatch.
    pub fn check_angles(&self, angles: &[f64]) -> Result<(), GearError> {
        if angles.len() == self.pinions {
            Ok(())
        } else {
            Err(GearError::Geometry {
                field: "pinions",
                reason: format!(
                    "{} initial angles for {} pinions",
                    angles.len(),
                    self.pinions
                ),
            })
        }
    }

    /// Pinion k's centre along X from the first pinion (m).
    pub fn pinion_offset(&self, k: usize) -> f64 {
        k as f64 * self.spacing_pitches * self.mesh.geometry.pitch()
    }

    /// Pinion k's turn about `-Z` at the start that centres it in a rack tooth space at its
    /// offset (rad): `phase(x_k, p) / r`.
    pub fn alignment_angle(&self, k: usize) -> f64 {
        let g = &self.mesh.geometry;
        phase(self.pinion_offset(k), g.pitch()) / g.pitch_radius()
    }
}

/// The rig in a rapier world.
pub struct RapierRig {
    /// Parameters.
    pub spec: RigSpec,
    /// The rapier world (no gravity: loads are external forces).
    pub world: PhysicsWorld,
    carriage: Option<RigidBodyHandle>,
    pinions: Vec<RigidBodyHandle>,
    /// Pinion k's angle about `-Z` at joint coordinate 0 (rad): its start.
    start_angles: Vec<f64>,
    /// The stepper's indices of the carriage's and each pinion's Jacobian.
    carriage_index: Option<usize>,
    pinion_index: Vec<usize>,
    /// Last substep's load of each pinion.
    pub loads: Vec<MeshLoad>,
    /// Motor torque on each pinion about `-Z` (N m): positive drives the carriage toward +X.
    pub torques: Vec<f64>,
    /// External force on the carriage along X (N).
    pub carriage_force: f64,
    /// The force of the carriage's stops on it along X over the last substep (N, 0 off them).
    pub stop_force: f64,
    /// Simulated time (s).
    pub time: f64,
    /// Tooth-pair cache of `tooth_contact` (`None`: the pairs are queried every step).
    cache: Option<CacheLimits>,
    /// The multibody's stepper (module doc).
    stepper: Stepper,
    /// The stops and the joints' friction its steps apply.
    limits: Limits,
}

/// The velocity-level limits of the [`Stepper`]'s steps, built once with the rig: the carriage's
/// stops (its row and `[lower, upper]` travel) and the joints' Coulomb friction (a row and the
/// friction force or torque).
struct Limits {
    stop: Option<(RowLimit, [f64; 2])>,
    friction: Vec<(RowLimit, f64)>,
}

/// One body's row `row` of its Jacobian as `(dof, value)` entries `d` ([`Stepper::row_limit`]),
/// with its mobility `d^T M^-1 d`: constant, as the Jacobians and the mass matrix are.
struct RowLimit {
    body: usize,
    row: usize,
    entries: Vec<(usize, f64)>,
    mobility: f64,
}

/// The rig's multibody stepped through rapier's multibody API (module doc).
struct Stepper {
    /// The multibody of the rack, the carriage and the pinions.
    multibody: MultibodyIndex,
    /// Inverse of the constant mass matrix in the joint coordinates, from rapier's LU factors
    /// (the rig's matrix is diagonal, so the inverse is exact to rounding).
    inverse_mass: DMatrix<f64>,
    /// Generalized force.
    force: DVector<f64>,
    /// Generalized acceleration.
    acceleration: DVector<f64>,
    /// Displacement of the joint coordinates since rapier's last `apply_displacements` (module
    /// doc).
    pending: Vec<f64>,
    /// Each moving body's Jacobian, in link order.
    jacobians: Vec<BodyJacobian>,
}

/// A body's Jacobian `J_i` (body velocity `[v; w] = J_i q'`) as its nonzero entries: constant
/// (module doc), so read once from rapier.
struct BodyJacobian {
    body: RigidBodyHandle,
    entries: Vec<JacobianEntry>,
}

/// One nonzero entry of a [`BodyJacobian`]: row `row` of the body velocity takes `value` times
/// the rate of the joint coordinate of link `link`, at `dof` of the generalized velocity.
struct JacobianEntry {
    row: usize,
    link: usize,
    dof: usize,
    value: f64,
}

/// The coordinate of a joint of one freedom (rapier's `MultibodyJoint::coords` at its free axis,
/// in the order rapier integrates them).
fn coordinate(joint: &MultibodyJoint) -> f64 {
    let free = !joint.data.locked_axes.bits() & 0b11_1111;
    joint.coords()[free.trailing_zeros() as usize]
}

impl Stepper {
    /// Takes rapier's mass matrix of the multibody `link` belongs to, which must hold all
    /// `links` bodies of the rig, each but the fixed root on a joint of one freedom, from one
    /// pipeline step of `world`, which must be at rest and unloaded (so that the step moves
    /// nothing).
    fn new(
        world: &mut PhysicsWorld,
        link: RigidBodyHandle,
        links: usize,
    ) -> Result<Self, GearError> {
        let multibody = world
            .multibody_joints
            .rigid_body_link(link)
            .ok_or(GearError::Geometry {
                field: "coupling",
                reason: "the pinion is on no rapier multibody".into(),
            })?
            .multibody;
        let mb = world
            .multibody_joints
            .get_multibody_mut(multibody)
            .expect("the index was just read");
        if mb.num_links() != links {
            return Err(GearError::Geometry {
                field: "coupling",
                reason: format!(
                    "rapier made a multibody of {} of the rig's {links} bodies",
                    mb.num_links()
                ),
            });
        }
        if let Some(l) = mb.links().skip(1).find(|l| l.joint().ndofs() != 1) {
            return Err(GearError::Geometry {
                field: "coupling",
                reason: format!(
                    "a rig joint has {} freedoms, not one (link {})",
                    l.joint().ndofs(),
                    l.link_id()
                ),
            });
        }
        // rapier gives every angular freedom of a multibody joint a damping of 0.1 N m s/rad
        // (`MultibodyJoint::default_damping`), implicit in its mass matrix; the rig's joints are
        // exact and frictionless, so every damping in the rig is the mesh's.
        mb.damping_mut().fill(0.0);
        world.step();
        let mb = world
            .multibody_joints
            .get_multibody(multibody)
            .expect("the index was just read");
        let n = mb.ndofs();
        let inverse_mass = mb
            .inv_augmented_mass()
            .try_inverse()
            .ok_or(GearError::Geometry {
                field: "coupling",
                reason: "rapier's mass matrix of the rig is singular".into(),
            })?;
        let jacobians = mb
            .links()
            .skip(1)
            .map(|body| {
                let j = mb.body_jacobian(body.link_id());
                let entries = (0..6)
                    .flat_map(|row| mb.links().skip(1).map(move |l| (row, l)))
                    .map(|(row, l)| JacobianEntry {
                        row,
                        link: l.link_id(),
                        dof: l.assembly_id(),
                        value: j[(row, l.assembly_id())],
                    })
                    .filter(|e| e.value != 0.0)
                    .collect();
                BodyJacobian {
                    body: body.rigid_body_handle(),
                    entries,
                }
            })
            .collect();
        Ok(Self {
            multibody,
            inverse_mass,
            force: DVector::zeros(n),
            acceleration: DVector::zeros(n),
            pending: vec![0.0; n],
            jacobians,
        })
    }

    fn multibody<'a>(&self, world: &'a PhysicsWorld) -> &'a Multibody {
        world
            .multibody_joints
            .get_multibody(self.multibody)
            .expect("built with the rig")
    }

    /// The index of `body`'s Jacobian (`None`: not a moving body of the rig).
    fn body_index(&self, body: RigidBodyHandle) -> Option<usize> {
        self.jacobians.iter().position(|j| j.body == body)
    }

    /// Body `body`'s (a [`Self::body_index`]) displacement `J_i[row] q` along row `row` of its
    /// body velocity since the joint coordinates were zero, and its rate `J_i[row] v` (module
    /// doc), on the rig's multibody `mb` ([`Self::multibody`]).
    fn motion(&self, mb: &Multibody, body: usize, row: usize) -> (f64, f64) {
        let v = mb.generalized_velocity();
        let entries = self.jacobians[body].entries.iter().filter(|e| e.row == row);
        entries.fold((0.0, 0.0), |(q, w), e| {
            let joint = mb.link(e.link).expect("a rig link").joint();
            let qe = coordinate(joint) + self.pending[e.dof];
            (q + e.value * qe, w + e.value * v[e.dof])
        })
    }

    /// One step `h` (module doc): the generalized force `sum_i J_i^T [f_i; t_i]` of the bodies'
    /// user forces and torques (about their centres of mass), `v <- v + h M^-1 Q`, then the stop
    /// `stop` (a [`Self::body_index`] and its stops on the body's travel along X,
    /// [`stop_velocity`]), then `q <- q + h v` (the displacement held until
    /// [`Self::sync_bodies`]). The bodies keep the poses and velocities of the last
    /// [`Self::sync_bodies`]. Returns the stop's force on the body along X (N).
    ///
    /// The stop: with `d` the body's row of travel along X in the joint coordinates
    /// (`s = d^T q`), a generalized impulse `d lambda` changes the travel's rate by
    /// `d^T M^-1 d lambda`, so `lambda = (w_stop - w) / (d^T M^-1 d)`, and the force is
    /// `lambda / h` (Lagrange: `d lambda` is the generalized impulse of a force along X on the
    /// body).
    fn step(&mut self, world: &mut PhysicsWorld, h: f64, limits: &Limits) -> f64 {
        let bodies = &world.bodies;
        let mb = world
            .multibody_joints
            .get_multibody_mut(self.multibody)
            .expect("built with the rig");
        self.force.fill(0.0);
        for jacobian in &self.jacobians {
            let rb = &bodies[jacobian.body];
            let (f, t) = (rb.user_force(), rb.user_torque());
            let wrench = [f.x, f.y, f.z, t.x, t.y, t.z];
            for e in &jacobian.entries {
                self.force[e.dof] += e.value * wrench[e.row];
            }
        }
        self.acceleration
            .gemv(1.0, &self.inverse_mass, &self.force, 0.0);
        mb.generalized_velocity_mut()
            .axpy(h, &self.acceleration, 1.0);
        // Joint friction, then the stops: each an impulse along one body's row.
        for (l, force) in &limits.friction {
            let (_, w) = self.motion(mb, l.body, l.row);
            let lambda = friction_impulse(w, l.mobility, force * h);
            self.apply_impulse(mb, &l.entries, lambda);
        }
        let mut stop_force = 0.0;
        if let Some((l, stops)) = &limits.stop {
            let (s, w) = self.motion(mb, l.body, l.row);
            if let Some(target) = stop_velocity(s, w, *stops, h) {
                let lambda = (target - w) / l.mobility;
                self.apply_impulse(mb, &l.entries, lambda);
                stop_force = lambda / h;
            }
        }
        for (d, v) in self
            .pending
            .iter_mut()
            .zip(mb.generalized_velocity().iter())
        {
            *d += h * v;
        }
        stop_force
    }

    /// Body `body`'s row `row` of its Jacobian as `(dof, value)` entries `d`, and its mobility
    /// `d^T M^-1 d`: a generalized impulse `d lambda` changes the body's rate along the row by
    /// `d^T M^-1 d lambda` (Lagrange: `d lambda` is the generalized impulse of a force or torque
    /// `lambda` along the row on the body).
    fn row_limit(&self, body: usize, row: usize) -> RowLimit {
        let entries: Vec<(usize, f64)> = self.jacobians[body]
            .entries
            .iter()
            .filter(|e| e.row == row)
            .map(|e| (e.dof, e.value))
            .collect();
        let mobility = entries
            .iter()
            .flat_map(|&(a, da)| entries.iter().map(move |&(b, db)| (a, da, b, db)))
            .map(|(a, da, b, db)| da * self.inverse_mass[(a, b)] * db)
            .sum();
        RowLimit {
            body,
            row,
            entries,
            mobility,
        }
    }

    /// `v <- v + M^-1 d lambda` for the row `d` ([`Self::row`]).
    fn apply_impulse(&self, mb: &mut Multibody, entries: &[(usize, f64)], lambda: f64) {
        let mut v = mb.generalized_velocity_mut();
        for &(b, db) in entries {
            v.axpy(lambda * db, &self.inverse_mass.column(b), 1.0);
        }
    }

    /// The pending displacement into rapier's joint coordinates, rapier's forward kinematics of
    /// them into the bodies' poses, and each body's velocity `J_i v`.
    fn sync_bodies(&mut self, world: &mut PhysicsWorld) {
        let bodies = &mut world.bodies;
        let mb = world
            .multibody_joints
            .get_multibody_mut(self.multibody)
            .expect("built with the rig");
        mb.apply_displacements(&self.pending);
        self.pending.fill(0.0);
        mb.forward_kinematics(bodies, false);
        mb.update_rigid_bodies(bodies, false);
        // The root (the fixed rack) does not move.
        let v = mb.generalized_velocity();
        for jacobian in &self.jacobians {
            let mut w = [0.0; 6];
            for e in &jacobian.entries {
                w[e.row] += e.value * v[e.dof];
            }
            let rb = &mut bodies[jacobian.body];
            rb.set_linvel(Vector::new(w[0], w[1], w[2]), false);
            rb.set_angvel(Vector::new(w[3], w[4], w[5]), false);
        }
    }
}

/// `x` wrapped to `(-p/2, p/2]`: the offset from the nearest whole pitch (m).
pub fn phase(x: f64, p: f64) -> f64 {
    x - p * (x / p).round()
}

impl RapierRig {
    /// Builds the rig; pinion k's angle and the carriage start at zero (the reference
    /// alignment: a pinion tooth centred in a rack tooth space, flanks `b/2` apart).
    pub fn new(spec: RigSpec) -> Result<Self, GearError> {
        let angles = vec![0.0; spec.pinions];
        Self::with_angles(spec, &angles)
    }

    /// Builds the rig with pinion k turned by `angles[k]` about `-Z` (rad) from its centred
    /// alignment, the carriage at `start_travel`: a preloaded start. The angle is built into the revolute joint's body frame
    /// (`local_frame2` rotated by `+angle` about `Z`, so the body's rotation at joint coordinate
    /// 0 is `R_z(-angle)`).
    pub fn with_angles(spec: RigSpec, angles: &[f64]) -> Result<Self, GearError> {
        spec.check_angles(angles)?;
        let g = spec.mesh.geometry;
        let r = g.pitch_radius();
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = spec.substep;
        // rapier's pipeline steps this world once, at rest, for the mass matrix (`Stepper::new`);
        // the settings are those of the one-pass step the rig takes (module doc), against which
        // `benches/gear.rs` times the pipeline. One solver pass per step: the mesh forces are
        // re-evaluated every step (with the default 4 internal substeps they would be held over 4
        // position updates).
        world.integration_parameters.num_solver_iterations = 1;
        // No colliders (the tooth contact is computed with parry and applied as forces), so
        // continuous collision detection has nothing to do; `max_ccd_substeps = 0` is rapier's
        // switch for it, as in the prototype's string world.
        world.integration_parameters.max_ccd_substeps = 0;
        let rack = world.insert_body(RigidBodyBuilder::fixed());
        let carriage = match spec.carriage {
            Carriage::Held => None,
            Carriage::Free { mass, .. } => {
                let h = world.insert_body(
                    RigidBodyBuilder::dynamic()
                        .translation(Vector::new(spec.start_travel, r, 0.0))
                        .additional_mass_properties(MassProperties::new(
                            Vector::ZERO,
                            mass,
                            Vector::splat(mass),
                        )),
                );
                let joint = PrismaticJointBuilder::new(Vector::X)
                    .local_anchor1(Vector::new(spec.start_travel, r, 0.0))
                    .local_anchor2(Vector::ZERO);
                world
                    .insert_multibody_joint(rack, h, joint)
                    .ok_or(GearError::Geometry {
                        field: "coupling",
                        reason: "rapier refused the carriage joint".into(),
                    })?;
                Some(h)
            }
        };
        let parent = carriage.unwrap_or(rack);
        let mut pinions = Vec::with_capacity(spec.pinions);
        let mut start_angles = Vec::with_capacity(spec.pinions);
        for k in 0..spec.pinions {
            let x = spec.pinion_offset(k);
            let angle = angles[k] + spec.alignment_angle(k);
            start_angles.push(angle);
            let i = spec.pinion_inertia;
            let h = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(spec.start_travel + x, r, 0.0))
                    .rotation(Vector::new(0.0, 0.0, -angle))
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        spec.pinion_mass,
                        Vector::new(i / 2.0, i / 2.0, i),
                    )),
            );
            let anchor = if carriage.is_some() {
                Vector::new(x, 0.0, 0.0)
            } else {
                Vector::new(spec.start_travel + x, r, 0.0)
            };
            let mut joint: GenericJoint = RevoluteJointBuilder::new(Vector::Z)
                .local_anchor1(anchor)
                .local_anchor2(Vector::ZERO)
                .build()
                .into();
            joint.local_frame2.rotation =
                Rotation::from_rotation_z(angle) * joint.local_frame2.rotation;
            world
                .insert_multibody_joint(parent, h, joint)
                .ok_or(GearError::Geometry {
                    field: "coupling",
                    reason: "rapier refused a pinion joint".into(),
                })?;
            pinions.push(h);
        }
        let n = spec.pinions;
        let first = *pinions.first().ok_or(GearError::Geometry {
            field: "pinions",
            reason: "a rig needs at least one pinion".into(),
        })?;
        let stepper = Stepper::new(&mut world, first, 1 + usize::from(carriage.is_some()) + n)?;
        let index = |h| stepper.body_index(h).expect("a rig body on the multibody");
        let carriage_index = carriage.map(index);
        let pinion_index: Vec<usize> = pinions.iter().map(|&h| index(h)).collect();
        // The carriage's stops and guide friction on its travel along X (row 0), each pinion's
        // joint friction on its turn about Z (row 5).
        let mut limits = Limits {
            stop: None,
            friction: Vec::new(),
        };
        if let (
            Carriage::Free {
                stops, friction, ..
            },
            Some(c),
        ) = (spec.carriage, carriage_index)
        {
            limits.stop = Some((stepper.row_limit(c, 0), stops));
            if friction > 0.0 {
                limits.friction.push((stepper.row_limit(c, 0), friction));
            }
        }
        if spec.pinion_friction > 0.0 {
            for &p in &pinion_index {
                limits
                    .friction
                    .push((stepper.row_limit(p, 5), spec.pinion_friction));
            }
        }
        Ok(RapierRig {
            spec,
            world,
            carriage,
            pinions,
            start_angles,
            carriage_index,
            pinion_index,
            loads: vec![MeshLoad::default(); n],
            torques: vec![0.0; n],
            carriage_force: 0.0,
            stop_force: 0.0,
            time: 0.0,
            cache: None,
            stepper,
            limits,
        })
    }

    /// The rig with its tooth pairs cached between queries within `limits`
    /// ([`GearMesh::evaluate_pinion`]), as [`super::planar_rig::PlanarRig`] caches them.
    pub fn with_cache(mut self, limits: CacheLimits) -> Self {
        self.cache = Some(limits);
        self
    }

    /// Evaluates the mesh of every pinion from the joint coordinates and their rates into
    /// `self.loads` (module doc).
    pub fn evaluate_meshes(&mut self) {
        let mb = self.stepper.multibody(&self.world);
        for k in 0..self.spec.pinions {
            let (x, x_rate) = self.pinion_travel(mb, k);
            let (angle, rate) = self.pinion_turn(mb, k);
            self.spec.mesh.evaluate_pinion(
                (x, angle),
                (x_rate, rate),
                self.cache,
                &mut self.loads[k],
            );
        }
    }

    /// One substep: mesh forces, motor torques, carriage force ([`Self::apply_loads`]), then
    /// one step of the multibody ([`Self::integrate`]).
    ///
    /// Source: rapier's symplectic Euler on the multibody (the cross-check of
    /// [`super::planar_rig`], `docs/gears.md`, "Verification").
    pub fn step(&mut self) -> Result<(), GearError> {
        self.apply_loads();
        self.integrate();
        self.time += self.spec.substep;
        let (s, theta) = (self.carriage_travel(), self.pinion_angle(0));
        if !(s.is_finite() && theta.is_finite()) {
            return Err(GearError::Unstable {
                time: self.time,
                state: format!("carriage travel {s} m, pinion 0 angle {theta} rad"),
            });
        }
        Ok(())
    }

    /// Advances the multibody one substep under the bodies' forces and torques, through
    /// rapier's multibody API (module doc). After [`Self::sync_bodies`], `self.world.step()`
    /// takes the same step through rapier's pipeline.
    pub fn integrate(&mut self) {
        self.stop_force = self
            .stepper
            .step(&mut self.world, self.spec.substep, &self.limits);
    }

    /// Puts the rig's state into the world's joints and bodies: the displacement of the steps
    /// since the last call into rapier's joint coordinates, rapier's forward kinematics of them
    /// and each body's velocity (module doc). The mesh does not read them; the prototype calls
    /// this once per string substep.
    pub fn sync_bodies(&mut self) {
        self.stepper.sync_bodies(&mut self.world);
    }

    /// Evaluates the meshes and sets every body's force and torque: the mesh forces, the motor
    /// torques, the pinion joints' damping and the carriage force.
    pub fn apply_loads(&mut self) {
        self.evaluate_meshes();
        let r = self.spec.mesh.geometry.pitch_radius();
        for (k, &h) in self.pinions.iter().enumerate() {
            // The torques about the pinion's centre of mass, on its axis, where the joint
            // coordinates put it (the body's pose is the last synchronised one).
            let c = Vector::new(self.pinion_travel(self.multibody(), k).0, r, 0.0);
            // The joint's viscous damping about -Z, `-c w`.
            let damping = -self.spec.pinion_damping * self.pinion_rate(k);
            let rb = &mut self.world.bodies[h];
            rb.reset_forces(false);
            rb.reset_torques(false);
            for t in &self.loads[k].teeth {
                rb.add_force(t.force, true);
                rb.add_torque((t.point - c).cross(t.force), true);
            }
            rb.add_torque(Vector::new(0.0, 0.0, -(self.torques[k] + damping)), true);
        }
        if let Some(c) = self.carriage {
            let rb = &mut self.world.bodies[c];
            rb.reset_forces(false);
            rb.add_force(Vector::new(self.carriage_force, 0.0, 0.0), true);
        }
    }

    /// The rig's multibody in the world.
    fn multibody(&self) -> &Multibody {
        self.stepper.multibody(&self.world)
    }

    /// Pinion k's centre along X (m) and its velocity (m/s), from the joint coordinates of the
    /// rig's multibody `mb`.
    fn pinion_travel(&self, mb: &Multibody, k: usize) -> (f64, f64) {
        let (x, v) = self.stepper.motion(mb, self.pinion_index[k], 0);
        (self.spec.start_travel + self.spec.pinion_offset(k) + x, v)
    }

    /// Carriage travel along X from its start (m); 0 when held.
    pub fn carriage_travel(&self) -> f64 {
        self.carriage_index
            .map_or(0.0, |c| self.stepper.motion(self.multibody(), c, 0).0)
    }

    /// Carriage velocity along X (m/s).
    pub fn carriage_velocity(&self) -> f64 {
        self.carriage_index
            .map_or(0.0, |c| self.stepper.motion(self.multibody(), c, 0).1)
    }

    /// Pinion k's angle about -Z (rad, unwrapped: its start less its turn about Z) and its rate
    /// (rad/s), from the joint coordinates of the rig's multibody `mb`.
    fn pinion_turn(&self, mb: &Multibody, k: usize) -> (f64, f64) {
        let (turn, rate) = self.stepper.motion(mb, self.pinion_index[k], 5);
        (self.start_angles[k] - turn, -rate)
    }

    /// Pinion k's angular velocity about -Z (rad/s).
    pub fn pinion_rate(&self, k: usize) -> f64 {
        self.pinion_turn(self.multibody(), k).1
    }

    /// Pinion k's angle about -Z (rad, unwrapped): its start less its turn about Z.
    pub fn pinion_angle(&self, k: usize) -> f64 {
        self.pinion_turn(self.multibody(), k).0
    }

    /// Pinion k's body state, as the world's bodies hold it since the last
    /// [`Self::sync_bodies`]: pose, centre of mass (at the pinion's origin) and velocities.
    pub fn pinion_body(&self, k: usize) -> super::BodyState {
        let rb = &self.world.bodies[self.pinions[k]];
        super::BodyState {
            pose: *rb.position(),
            center_of_mass: rb.translation(),
            linvel: rb.linvel(),
            angvel: rb.angvel(),
        }
    }
}
