//! The pinion-rack mesh inside the prototype (`docs/gears.md`, "In the prototype"): the
//! carriage, the pinions and the rack are the gear subsystem, the carriage and the pinions rapier
//! bodies on multibody joints laid out as the rig URDF has them ([`PinionLayout`],
//! `gear::rig::RapierRig`; exact joints, so every compliance in it is the mesh's), stepped at its
//! own substep `h_m` inside each string substep `h` (multirate, a co-simulation of two rapier
//! worlds). `gear::planar_rig::PlanarRig` integrates the same equations by hand: the reduced
//! model ([`GearRig::Planar`]).
//!
//! Why multirate: the mesh mode, `omega_m^2 = k_max (r^2 / J + N / m_c)` (one pinion's
//! rotation against its mesh, plus the carriage on all meshes), is about 6000 rad/s for the
//! reference gear, the string's highest mode about 900 rad/s; one world at `h_m` would cost the
//! whole string `h / h_m` times.
//!
//! Coupling over one string substep (first order in `h`, like the force elements): the gear
//! subsystem takes the force of the string, gravity and fluid on the carriage `F_c` from the
//! start of the substep, the rack's motion where it meshes (the mast's flexibility: its
//! acceleration evaluated at every subcycle from its balance, [`RackMotion`]), and the motor
//! torques; the string sees the carriage where the gear subsystem put it (`z_c = z_rack + s`,
//! a kinematic body); the rack takes the mean mesh force over the subcycles (the impulse the
//! mesh transmitted, divided by `h`).

use rapier3d_f64::glamx::{DMat3, DVec3};

use crate::gear::iso6336::static_contact;
use crate::gear::planar_rig::{PlanarRig, PlanarState};
use crate::gear::rig::{Carriage, RapierRig, RigSpec, phase};
use crate::gear::{CacheLimits, Coupling, GearGeometry, GearMesh, MeshLoad};

use super::error::{PrototypeError, UrdfErrorKind};
use super::settings::{GearRig, Settings};
use super::urdf_gen::names;
use super::urdf_loader::{JointKind, KinematicTree};

/// The gear of a compliant coupling: geometry and coupling law. The pinions' number, spacing,
/// mass and inertia are the rig URDF's ([`PinionLayout::of`]).
#[derive(Debug, Clone)]
pub struct GearParams {
    /// Geometry and coupling law (`mesh_spring` or `tooth_contact`).
    pub mesh: GearMesh,
}

impl PartialEq for GearParams {
    fn eq(&self, other: &Self) -> bool {
        self.mesh.geometry == other.mesh.geometry && self.mesh.coupling == other.mesh.coupling
    }
}

impl GearParams {
    /// Largest mesh stiffness (N/m): the `mesh_spring` k, or two tooth pairs of the IMPACT law
    /// `F = k d^e` linearised at `settings.mesh_linearisation_depth` (contact ratio below 2;
    /// ADAMS IMPACT, `docs/gears.md`).
    fn max_stiffness(&self, settings: &Settings) -> f64 {
        match self.mesh.coupling {
            Coupling::Rigid => 0.0,
            Coupling::MeshSpring(s) => s.stiffness,
            Coupling::ToothContact(law) => {
                let d = settings.mesh_linearisation_depth;
                2.0 * law.stiffness * law.exponent * d.powf(law.exponent - 1.0)
            }
        }
    }

    /// Mesh substep `h_m = settings.mesh_omega_h / omega_m` (s) for the pinions of `layout` on a
    /// carriage of mass `carriage_mass` (kg, pinions excluded), with the mesh mode
    /// `omega_m^2 = k_max (r^2 / J + N / m_c)` (module doc).
    pub fn mesh_substep(
        &self,
        layout: &PinionLayout,
        carriage_mass: f64,
        settings: &Settings,
    ) -> f64 {
        let r = self.mesh.geometry.pitch_radius();
        let omega2 = self.max_stiffness(settings)
            * (r * r / layout.inertia + f64::from(layout.pinions) / carriage_mass);
        settings.mesh_omega_h / omega2.sqrt()
    }
}

/// The pinions as the rig URDF has them: `pinion_k` (k = 1..N) on `pinion_k_joint`, revolute or
/// continuous joints on the `carriage`, which slides on `carriage_guide` (`docs/urdf.md`, "The
/// rig's links").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PinionLayout {
    /// Number of pinions N.
    pub pinions: u32,
    /// Distance between neighbouring pinion axes along the guide (m).
    pub spacing: f64,
    /// Mass of one pinion (kg).
    pub mass: f64,
    /// Moment of inertia of one pinion about its axis (kg m^2).
    pub inertia: f64,
    /// Viscous damping of one pinion's joint, its `<dynamics damping>` (N m s/rad).
    pub damping: f64,
    /// Coulomb friction of one pinion's joint, its `<dynamics friction>` (N m).
    pub friction: f64,
    /// Coulomb friction of `carriage_guide`, its `<dynamics friction>` (N).
    pub guide_friction: f64,
}

impl PinionLayout {
    /// Reads the layout from the tree and checks it against the gear: every pinion axis at
    /// right angles to the guide and parallel to pinion 1's, the pinions in a row along the
    /// guide at one spacing, the carriage's `<mimic>` multiplier the gear's pitch radius, all
    /// pinions of one mass and inertia (the gear subsystem takes identical pinions). Each
    /// failure names the joint or link.
    ///
    /// Source: the moment of inertia about an axis `a`, `a^T R I R^T a` with `R` the link's
    /// world rotation; `docs/urdf.md`, "The rig's links".
    pub fn of(tree: &KinematicTree, gear: &GearGeometry) -> Result<Self, UrdfErrorKind> {
        let not_a_rig = |element, name: &str, reason: String| UrdfErrorKind::NotARig {
            element,
            name: name.to_owned(),
            reason,
        };
        let guide = tree
            .joint(names::CARRIAGE_GUIDE)
            .ok_or_else(|| not_a_rig("joint", names::CARRIAGE_GUIDE, "missing".into()))?;
        let g = &tree.joints[guide];
        if g.kind != JointKind::Prismatic || tree.links[g.child].name != names::CARRIAGE {
            return Err(not_a_rig(
                "joint",
                &g.name,
                format!(
                    "must be a prismatic joint to the `{}` link",
                    names::CARRIAGE
                ),
            ));
        }
        let r = gear.pitch_radius();
        let multiplier = g.mimic.map(|m| m.multiplier);
        if multiplier.is_none_or(|m| (m - r).abs() > 1e-6 * r) {
            return Err(not_a_rig(
                "joint",
                &g.name,
                format!(
                    "its <mimic> multiplier {multiplier:?} must be the gear's pitch radius m z / 2 = {r} m"
                ),
            ));
        }
        let poses = tree.zero_poses();
        let along = (poses[g.parent] * g.origin).rotation * g.axis;
        let mut layout = PinionLayout {
            pinions: 0,
            spacing: 0.0,
            mass: 0.0,
            inertia: 0.0,
            damping: 0.0,
            friction: 0.0,
            guide_friction: g.friction,
        };
        let mut first: Option<(DVec3, DVec3)> = None;
        for k in 1.. {
            let Some(j) = tree.joint(&names::pinion_joint(k)) else {
                break;
            };
            let j = &tree.joints[j];
            let link = &tree.links[j.child];
            if !matches!(j.kind, JointKind::Revolute | JointKind::Continuous) || j.parent != g.child
            {
                return Err(not_a_rig(
                    "joint",
                    &j.name,
                    format!(
                        "must be a revolute or continuous joint on the `{}`",
                        names::CARRIAGE
                    ),
                ));
            }
            let axis = (poses[j.parent] * j.origin).rotation * j.axis;
            let centre = poses[j.child].translation;
            let Some(i) = &link.inertial else {
                return Err(not_a_rig(
                    "link",
                    &link.name,
                    "a pinion needs its mass".into(),
                ));
            };
            let rot = DMat3::from_quat(poses[j.child].rotation);
            let (mass, inertia) = (i.mass, axis.dot(rot * i.inertia * rot.transpose() * axis));
            match first {
                None => {
                    if axis.dot(along).abs() > 1e-9 {
                        return Err(not_a_rig(
                            "joint",
                            &j.name,
                            "its axis must be at right angles to the carriage guide".into(),
                        ));
                    }
                    first = Some((axis, centre));
                    layout.mass = mass;
                    layout.inertia = inertia;
                    layout.damping = j.damping;
                    layout.friction = j.friction;
                }
                Some((axis_1, centre_1)) => {
                    let d = centre - centre_1;
                    let x = d.dot(along);
                    if k == 2 {
                        layout.spacing = x;
                    }
                    let off_row = (d - x * along).length();
                    let step = x - f64::from(k - 1) * layout.spacing;
                    // Either sense: a reversed axis is a motor turning the other way
                    // ([`motor_senses`]).
                    let reason = if axis.dot(axis_1).abs() < 1.0 - 1e-9 {
                        Some("its axis must be parallel to pinion 1's".to_owned())
                    } else if off_row > 1e-9 || step.abs() > 1e-9 || layout.spacing <= 0.0 {
                        Some(format!(
                            "the pinions must sit in a row up the guide at one spacing (pinion {k} is {x} m from pinion 1 and {off_row} m off the row)"
                        ))
                    } else if (mass - layout.mass).abs() > 1e-9 * layout.mass
                        || (inertia - layout.inertia).abs() > 1e-9 * layout.inertia
                        || (j.damping - layout.damping).abs() > 1e-9 * layout.damping
                        || (j.friction - layout.friction).abs() > 1e-9 * layout.friction
                    {
                        Some(format!(
                            "mass {mass} kg, inertia {inertia} kg m^2, joint damping {} N m s/rad and friction {} N m differ from pinion 1's; the gear subsystem takes identical pinions",
                            j.damping, j.friction
                        ))
                    } else {
                        None
                    };
                    if let Some(reason) = reason {
                        return Err(not_a_rig("joint", &j.name, reason));
                    }
                }
            }
            layout.pinions = k;
        }
        if layout.pinions == 0 {
            return Err(not_a_rig(
                "joint",
                &names::pinion_joint(1),
                "missing".into(),
            ));
        }
        if layout.pinions > 1 && layout.spacing <= 2.0 * gear.tip_radius() {
            return Err(not_a_rig(
                "joint",
                &names::pinion_joint(2),
                format!(
                    "pinion spacing {} m must exceed the tip diameter {} m",
                    layout.spacing,
                    2.0 * gear.tip_radius()
                ),
            ));
        }
        Ok(layout)
    }
}

/// The sense of each pinion's motor, `pinion_k_joint` for k = 1.. in order: `+1` where the joint's
/// axis is the mesh's turn axis, `-1` where it is reversed. A motor's torque acts about its
/// joint's axis (URDF: the positive joint coordinate turns the child about `<axis>`), so a
/// motor on a reversed joint turns its pinion, and pushes the carriage, the other way.
///
/// The mesh's turn axis is the one about which a pinion turns as it climbs the rack: `n x u`,
/// with `u` the `carriage_guide` axis (up the rack) and `n` the unit normal from the rack's pitch
/// line to the pinion's centre (`docs/urdf.md`, "Tree": the `rack` link's frame on the pitch
/// line). Rolling without slip, the centre moves at `w x (-r n) = r (n x w)`, along `u` for
/// `w = |w| (n x u)`. Every pinion's centre must lie `r` (the `<mimic>` multiplier of
/// `carriage_guide`, the gear's pitch radius) from the pitch line, its axis along `n x u`: the
/// mesh takes its centre distance and its plane from the gear, not from the file. Each failure
/// names the joint.
pub fn motor_senses(tree: &KinematicTree) -> Result<Vec<f64>, UrdfErrorKind> {
    let not_a_rig = |name: &str, reason: String| UrdfErrorKind::NotARig {
        element: "joint",
        name: name.to_owned(),
        reason,
    };
    let guide = tree
        .joint(names::CARRIAGE_GUIDE)
        .ok_or_else(|| not_a_rig(names::CARRIAGE_GUIDE, "missing".into()))?;
    let g = &tree.joints[guide];
    let r = g.mimic.map_or(0.0, |m| m.multiplier);
    let poses = tree.zero_poses();
    let u = (poses[g.parent] * g.origin).rotation * g.axis;
    let rack = poses[g.parent].translation;
    let mut senses = Vec::new();
    for k in 1.. {
        let Some(j) = tree.joint(&names::pinion_joint(k)) else {
            break;
        };
        let j = &tree.joints[j];
        let axis = (poses[j.parent] * j.origin).rotation * j.axis;
        let d = poses[j.child].translation - rack;
        let normal = d - d.dot(u) * u - d.dot(axis) * axis;
        let distance = normal.length();
        if (distance - r).abs() > 1e-9 * r.max(1.0) {
            return Err(not_a_rig(
                &j.name,
                format!(
                    "its pinion's centre is {distance} m from the rack's pitch line (the `{}` link's frame), not the pitch radius {r} m",
                    names::RACK
                ),
            ));
        }
        let sense = axis.dot((normal / distance).cross(u));
        if (sense.abs() - 1.0).abs() > 1e-9 {
            return Err(not_a_rig(
                &j.name,
                "its axis must be at right angles to the carriage guide and to the rack's normal"
                    .into(),
            ));
        }
        senses.push(sense.signum());
    }
    Ok(senses)
}

/// How the gear subsystem's carriage starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarriageStart {
    /// The tangential force each engaged pinion carries at the start (N, up positive) and the
    /// engaged count: the engaged pinions start on their loaded flank, deflected, the others
    /// centred in the backlash; `None`: all centred.
    pub preload: Option<(f64, u32)>,
    /// The way the carriage will travel (+1 up, -1 down, 0 either): it starts at the rack's
    /// other end (or mid-rack).
    pub direction: f64,
    /// The carriage's travel allowed from its start `[lower, upper]` (m), the guide joint's
    /// `<limit>`: one-sided stops (`gear::rig::stop_velocity`).
    pub stops: [f64; 2],
}

/// The gear subsystem of a prototype model, built once: the rig's spec, its subcycling and its
/// start.
#[derive(Debug, Clone)]
pub(crate) struct GearDrive {
    planar: PlanarRig,
    rig: GearRig,
    cache: CacheLimits,
    layout: PinionLayout,
    subcycles: usize,
    /// Start angle of each pinion from its centred alignment (rad).
    start_angles: Vec<f64>,
}

/// The integrator's state.
enum RigState {
    Rapier(Box<RapierRig>),
    Planar(PlanarState),
}

/// The rack's motion where the carriage meshes, for [`GearDrive::advance`]: its acceleration
/// `a_r = accel - mobility F` under the reaction `F` of the carriage's mesh and stops (N, up
/// positive on the carriage), and the carriage's mass `M` (kg, pinions included) that its
/// inertial force `-M a_r` acts on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RackMotion {
    /// The rack's acceleration without the reaction (m/s^2): the forces on the mast's nodes
    /// there over their masses, weighted by the rail (`PrototypeModel::rail`).
    pub accel: f64,
    /// The rack's acceleration per newton of reaction (1/kg): `sum_k w_k^2 / m_k`; 0 on a rigid
    /// derrick.
    pub mobility: f64,
    /// The carriage's mass M (kg).
    pub mass: f64,
}

impl RigState {
    fn loads(&self) -> &[MeshLoad] {
        match self {
            RigState::Rapier(r) => &r.loads,
            RigState::Planar(p) => &p.loads,
        }
    }

    /// The stops' force on the carriage in the last subcycle (N).
    fn stop_force(&self) -> f64 {
        match self {
            RigState::Rapier(r) => r.stop_force,
            RigState::Planar(p) => p.stop_force,
        }
    }
}

/// The gear subsystem's state in a running prototype.
pub(crate) struct GearState {
    rig: RigState,
    /// Mean mesh force on each pinion along the rack over the last substep (N, up positive).
    pub mean_force: Vec<f64>,
    /// Mean force of the carriage's stops on it over the last substep (N, up positive).
    pub mean_stop_force: f64,
    /// Sum of [`GearState::mean_force`] over the substeps since the record's last sample, and
    /// their count: the record's mesh forces are their mean over the output interval
    /// ([`GearState::take_interval_force`]).
    interval_force: Vec<f64>,
    interval_steps: usize,
}

impl GearState {
    /// The mean mesh force on each pinion over the substeps since the last call (N, up
    /// positive), the last substep's if none passed, and a new interval begun. A record sample
    /// is the mean over its output interval, a window fixed by the output rate: the mean over
    /// the last substep alone would change with the substep, since it averages the mesh mode's
    /// ringing (about a millisecond's period for the reference gear) over the substep
    /// (`tests/multirate.rs`).
    pub(crate) fn take_interval_force(&mut self) -> Vec<f64> {
        let mean = if self.interval_steps == 0 {
            self.mean_force.clone()
        } else {
            let n = self.interval_steps as f64;
            self.interval_force.iter().map(|f| f / n).collect()
        };
        self.interval_force.fill(0.0);
        self.interval_steps = 0;
        mean
    }
}

impl GearDrive {
    /// Builds the subsystem for string substep `h`: the pinions of `layout` (the URDF's) on a
    /// carriage of mass `carriage_mass` (kg, pinions included), started as `start` says.
    pub fn new(
        p: &GearParams,
        layout: PinionLayout,
        carriage_mass: f64,
        h: f64,
        start: CarriageStart,
        settings: &Settings,
    ) -> Result<Self, PrototypeError> {
        let pinions = layout.pinions;
        let carriage_mass = carriage_mass - f64::from(pinions) * layout.mass;
        if carriage_mass <= 0.0 {
            return Err(PrototypeError::Parameter {
                name: "rig.top_drive_mass",
                value: carriage_mass,
                reason: "the pinions of the rig URDF outweigh the travelling assembly",
            });
        }
        let subcycles = (h / p.mesh_substep(&layout, carriage_mass, settings))
            .ceil()
            .max(1.0) as usize;
        let pitch = p.mesh.geometry.pitch();
        let spacing_pitches = layout.spacing / pitch;
        let CarriageStart {
            preload,
            direction,
            stops,
        } = start;
        let mut spec = RigSpec {
            mesh: p.mesh.clone(),
            pinions: pinions as usize,
            spacing_pitches,
            pinion_mass: layout.mass,
            pinion_inertia: layout.inertia,
            pinion_damping: layout.damping,
            pinion_friction: layout.friction,
            carriage: Carriage::Free {
                mass: carriage_mass,
                stops,
                friction: layout.guide_friction,
            },
            substep: h / subcycles as f64,
            start_travel: 0.0,
        };
        // Start at the end of the meshing range the carriage moves away from, a whole pitch.
        let [lo, hi] = spec.meshing_range();
        if hi <= lo {
            return Err(PrototypeError::Parameter {
                name: "gear.rack_length",
                value: spec.mesh.geometry.rack_length,
                reason: "the rack is shorter than the row of pinions",
            });
        }
        // As far inside the meshing range as the start is inside the stops (the stop's
        // clearance), so that the pinions mesh wherever the stops let the carriage go.
        let inside = |stop: f64| if stop.is_finite() { stop.abs() } else { 0.0 };
        let start_position = match direction.partial_cmp(&0.0) {
            Some(std::cmp::Ordering::Greater) => ((lo + inside(stops[0])) / pitch).ceil(),
            Some(std::cmp::Ordering::Less) => ((hi - inside(stops[1])) / pitch).floor(),
            _ => (0.5 * (lo + hi) / pitch).round(),
        };
        spec.start_travel = start_position * pitch;
        let mut start_angles = vec![0.0; pinions as usize];
        if let Some((force, engaged)) = preload {
            for (k, a) in start_angles.iter_mut().take(engaged as usize).enumerate() {
                let x = phase(spec.pinion_offset(k), pitch);
                *a = preloaded_angle(&p.mesh, force, x, settings.preload_passes);
            }
        }
        let drive = Self {
            planar: PlanarRig::new(spec, Some(settings.pair_cache)),
            rig: settings.gear_rig,
            cache: settings.pair_cache,
            layout,
            subcycles,
            start_angles,
        };
        // Build the start once, so that `initial_state` cannot fail.
        drive.start()?;
        Ok(drive)
    }

    /// The subsystem at rest at its start.
    pub fn initial_state(&self) -> GearState {
        self.start()
            .expect("the start was built once when the drive was built")
    }

    fn start(&self) -> Result<GearState, PrototypeError> {
        // The start's loads evaluated: the reaction the first subcycle's rack motion takes
        // ([`GearDrive::advance`]) is the preloaded mesh's.
        let rig = match self.rig {
            GearRig::Planar => {
                let mut state = self.planar.initial_state(&self.start_angles)?;
                self.planar.evaluate_meshes(&mut state);
                RigState::Planar(state)
            }
            GearRig::Rapier => {
                let mut rig = RapierRig::with_angles(self.planar.spec.clone(), &self.start_angles)?
                    .with_cache(self.cache);
                rig.evaluate_meshes();
                RigState::Rapier(Box::new(rig))
            }
        };
        Ok(GearState {
            rig,
            mean_force: vec![0.0; self.planar.spec.pinions],
            mean_stop_force: 0.0,
            interval_force: vec![0.0; self.planar.spec.pinions],
            interval_steps: 0,
        })
    }

    /// Mesh subcycles per string substep.
    pub fn subcycles(&self) -> usize {
        self.subcycles
    }

    /// The pinions the subsystem carries (the URDF's).
    pub fn layout(&self) -> &PinionLayout {
        &self.layout
    }

    /// Advances `st` one string substep under the carriage force `force` (N, up positive, the
    /// pinions' weight included), the rack's motion `rack` and the motor torque on each pinion
    /// `torques` (N m): the subcycles of the rig's step, and the mean mesh force over them.
    ///
    /// The rig's carriage coordinate is its travel relative to the rack, so the carriage (of
    /// mass `M`, pinions included) takes the inertial force `-M a_r` of the rack where it meshes.
    /// The rack's acceleration is evaluated at every subcycle from its own balance,
    /// `a_r = A - mu F`, with the reaction `F` (the mesh and stop forces on the carriage) of the
    /// subcycle before: where the rack's point is light against the mesh (a mast node), taking
    /// `a_r` once per string substep made the mesh's coupling to it explicit at the string step,
    /// unconverged in it (`docs/prototype.md`, "The mast").
    ///
    /// Source: `docs/gears.md`, "In the prototype" (multirate coupling, first order in `h`).
    pub fn advance(
        &self,
        st: &mut GearState,
        force: f64,
        rack: RackMotion,
        torques: &[f64],
    ) -> Result<(), PrototypeError> {
        match &mut st.rig {
            RigState::Rapier(r) => r.torques.copy_from_slice(torques),
            RigState::Planar(p) => p.torques.copy_from_slice(torques),
        }
        st.mean_force.fill(0.0);
        st.mean_stop_force = 0.0;
        let [lo, hi] = self.planar.spec.meshing_range();
        for _ in 0..self.subcycles {
            let reaction: f64 = st
                .rig
                .loads()
                .iter()
                .map(|l| l.tangential_force)
                .sum::<f64>()
                + st.rig.stop_force();
            let carriage_force = force - rack.mass * (rack.accel - rack.mobility * reaction);
            match &mut st.rig {
                RigState::Rapier(r) => r.carriage_force = carriage_force,
                RigState::Planar(p) => p.carriage_force = carriage_force,
            }
            let x = self.first_pinion_x(st);
            if x < lo || x > hi {
                return Err(PrototypeError::Unstable {
                    time: st.time(),
                    reason: format!(
                        "the pinions ran off the rack: first pinion at {x:.3} m, meshing range [{lo:.3}, {hi:.3}] m (gear.rack_length)"
                    ),
                });
            }
            st.mean_stop_force += match &mut st.rig {
                RigState::Rapier(r) => {
                    r.step()?;
                    r.stop_force
                }
                RigState::Planar(p) => {
                    self.planar.step(p)?;
                    p.stop_force
                }
            };
            for (m, l) in st.mean_force.iter_mut().zip(st.rig.loads()) {
                *m += l.tangential_force;
            }
        }
        if let RigState::Rapier(r) = &mut st.rig {
            r.sync_bodies();
        }
        let n = self.subcycles as f64;
        st.mean_force.iter_mut().for_each(|m| *m /= n);
        st.mean_stop_force /= n;
        for (sum, m) in st.interval_force.iter_mut().zip(&st.mean_force) {
            *sum += m;
        }
        st.interval_steps += 1;
        Ok(())
    }

    /// The first pinion's centre along the rack in the mesh frame (m).
    fn first_pinion_x(&self, st: &GearState) -> f64 {
        self.planar.spec.start_travel + st.carriage_travel()
    }

    /// Pinion k's centre along the rack in the mesh frame (m), where its contact points are
    /// measured from.
    pub fn pinion_centre(&self, st: &GearState, k: usize) -> f64 {
        self.first_pinion_x(st) + self.planar.spec.pinion_offset(k)
    }
}

impl GearState {
    /// Carriage travel along the rack from the start (m).
    pub fn carriage_travel(&self) -> f64 {
        match &self.rig {
            RigState::Rapier(r) => r.carriage_travel(),
            RigState::Planar(p) => p.carriage_travel(),
        }
    }

    /// The loads of the last subcycle, per pinion.
    pub fn loads(&self) -> &[MeshLoad] {
        self.rig.loads()
    }

    /// The gear subsystem's simulated time (s).
    fn time(&self) -> f64 {
        match &self.rig {
            RigState::Rapier(r) => r.time,
            RigState::Planar(p) => p.time,
        }
    }
}

/// The turn from the centred alignment at which a pinion at rack phase `x` (m, from
/// [`phase`]) carries the tangential force `force` (N) at rest: the fixed point of
/// `theta <- theta - (s(theta) - x) / r`, `s` the static travel of [`static_contact`] (ISO
/// 6336-1 stiffness through the coupling law, `docs/gears.md`) from the pinion angle
/// `x / r + theta`, iterated `passes` times (the mesh is nearly invariant in `s - r theta`, so
/// three passes leave under a nanometre); a pushing force loads the coast flank, the mirror
/// image `-theta(-x, -F)`.
fn preloaded_angle(mesh: &GearMesh, force: f64, x: f64, passes: usize) -> f64 {
    if force == 0.0 {
        return 0.0;
    }
    let r = mesh.geometry.pitch_radius();
    let x = x * force.signum();
    let mut theta = 0.0;
    for _ in 0..passes {
        theta -= (static_contact(mesh, x / r + theta, force.abs()).0 - x) / r;
    }
    theta * force.signum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear::ImpactLaw;
    use crate::gear::solid::PINION_DENSITY;
    use crate::prototype::urdf_gen::{RigParams, SPACING_PITCHES, reference_drillstring, rig_urdf};
    use crate::prototype::urdf_loader::parse_str;

    fn tooth_contact() -> (GearParams, PinionLayout) {
        let law = ImpactLaw {
            stiffness: 2.84e9,
            exponent: 1.0,
            max_damping: 2.0e5,
            damping_depth: 1.0e-5,
            friction: 0.0,
            friction_velocity: 0.01,
        };
        let rig = RigParams::reference();
        let urdf = rig_urdf(&rig, &reference_drillstring(1)).unwrap();
        let tree = parse_str(&urdf, std::path::Path::new("rig.urdf")).unwrap();
        let layout = PinionLayout::of(&tree, &rig.gear).unwrap();
        let mesh = GearMesh::new(rig.gear, Coupling::ToothContact(law)).unwrap();
        (GearParams { mesh }, layout)
    }

    /// The layout read back from the reference URDF is the generator's: 8 pinions at 8 1/8
    /// pitches, each the steel pinion of the gear (exact up to the URDF's float text, 1e-12).
    #[test]
    fn layout_is_the_generators() {
        let (p, layout) = tooth_contact();
        let g = p.mesh.geometry;
        let solid = g.pinion_solid(PINION_DENSITY);
        assert_eq!(layout.pinions, 8);
        assert!((layout.spacing / (SPACING_PITCHES * g.pitch()) - 1.0).abs() < 1e-12);
        assert!((layout.mass / solid.mass - 1.0).abs() < 1e-12);
        assert!((layout.inertia / solid.axial_inertia - 1.0).abs() < 1e-12);
    }

    /// A preloaded start is an equilibrium on both integrators: every engaged pinion, whatever
    /// its mesh phase, carries the preload (the static solution is found to 1e-9 m of travel,
    /// 2.84e9 N/m per pair makes that 3 N, so 1e-4 of 160 kN is ample); the idle ones carry
    /// nothing.
    #[test]
    fn preloaded_pinions_carry_the_preload_at_every_phase() {
        for rig in [GearRig::Rapier, GearRig::Planar] {
            for (force, direction) in [(160_000.0, 0.0), (-62_500.0, 1.0), (160_000.0, -1.0)] {
                preloaded_start_holds(rig, force, direction);
            }
        }
    }

    fn preloaded_start_holds(rig: GearRig, force: f64, direction: f64) {
        let (p, layout) = tooth_contact();
        let settings = Settings {
            gear_rig: rig,
            ..Settings::default()
        };
        let d = GearDrive::new(
            &p,
            layout,
            40_000.0,
            1e-3,
            CarriageStart {
                preload: Some((force, 5)),
                direction,
                stops: [f64::NEG_INFINITY, f64::INFINITY],
            },
            &settings,
        )
        .unwrap();
        let mut st = d.initial_state();
        match &mut st.rig {
            RigState::Rapier(r) => r.evaluate_meshes(),
            RigState::Planar(s) => d.planar.evaluate_meshes(s),
        }
        for (k, l) in st.loads().iter().enumerate() {
            let expected = if k < 5 { force } else { 0.0 };
            assert!(
                (l.tangential_force - expected).abs() <= 1e-4 * force.abs(),
                "{rig:?}, pinion {k}: {} N, expected {expected} N",
                l.tangential_force
            );
        }
        // ... and it stays so under the motor torques `F r` and the carriage load `-5 F`
        // (before the stale-centre-of-mass fix in `gear::rig` the first substep kicked the
        // pinions to 1.3 rad/s).
        let r = p.mesh.geometry.pitch_radius();
        let mut torques = [0.0; 8];
        torques[..5].fill(force * r);
        for _ in 0..100 {
            let fixed = RackMotion {
                accel: 0.0,
                mobility: 0.0,
                mass: 0.0,
            };
            d.advance(&mut st, -5.0 * force, fixed, &torques).unwrap();
        }
        // A residual torque of 1e-4 F r (the static solution's tolerance above) turns a
        // pinion by at most 1e-4 F r t / J in t = 0.1 s.
        let bound = 1e-4 * force.abs() * r * 0.1 / layout.inertia;
        for k in 0..8 {
            let w = match &st.rig {
                RigState::Rapier(rr) => rr.pinion_rate(k),
                RigState::Planar(s) => s.pinion_rate(k),
            };
            assert!(
                w.abs() < bound,
                "{rig:?}, pinion {k} turns at {w} rad/s (bound {bound})"
            );
            let expected = if k < 5 { force } else { 0.0 };
            let dev = (st.mean_force[k] - expected).abs();
            // The 1e-4 static residual leaves the lightly damped mesh mode ringing at about
            // 1e-3 F; without the fix the first substep moved the forces by 80 %.
            assert!(
                dev <= 1e-2 * force.abs(),
                "{rig:?}, pinion {k}: {dev} N off"
            );
        }
    }
}
