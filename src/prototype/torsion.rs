//! Torsion of the drillstring (`docs/prototype.md`, "Torsion"): the pipe nodes turn about the string axis, joined by
//! the torsional compliance of the pipe, `GJ/dl`, as force elements (`docs/prototype.md`).
//!
//! Every pipe node body below the top (nodes 1..n; node n carries the BHA) is free to turn
//! about z (rapier locked axes: z translation and z rotation free). Node 0 turns with the top
//! drive, whose angle is prescribed, `phi_0 = Omega t` (an ideal speed-controlled top drive, as
//! the ideal hoisting drive). Element k (between nodes k-1 and k) carries the torque
//! `M_k = k_t (phi_{k-1} - phi_k) + c_t (w_{k-1} - w_k)`, `k_t = G J_p / dl` (Saint-Venant
//! torsion of a tube), applied `+M_k` on node k and `-M_k` on node k-1 every substep, as the
//! axial springs are; on node 0 the reaction goes into the top drive, whose torque on the string
//! is `M_1`. A constant torque `T_bit` may act on the bit. Node polar inertias are the rapier
//! bodies' (the URDF `izz`: `rho J_p l_k`, plus the BHA's on node n).
//!
//! Angles: rapier stores a unit quaternion; for a rotation about z only, `phi = 2 atan2(q_z,
//! q_w)` modulo `2 pi`. Each substep turns a node by far less than `pi` (`|w| h << pi`), so the
//! angle is unwrapped by adding the increment reduced to `(-pi, pi]`: a string twisted many
//! turns keeps its true angles. Rapier turns a body by the linearised quaternion step
//! `q <- normalize((h w/2, 1) q)`, an increment `2 atan(h w / 2)`, not `h w`; the rate in the
//! damping and the record is therefore the increment over the substep, `dphi / h`, the rate at
//! which the angle really advances (as the axial `v` is `dz/h`), so a string turning steadily
//! with the top drive has no spurious damping torque (with rapier's `w` it would be
//! `c_t Omega (h Omega)^2/12`).
//!
//! Rapier's gyroscopic term is switched off on these bodies: turning about a principal axis
//! only, `w x J w = 0` exactly, while rapier's implicit gyroscopic step ignores the rotation
//! locks and seeded a tilt growing about e^1.5 per second (measured: 1e-19 to 1e-7 rad/s in
//! 18 s) that coupled the twist into axial motion through the BHA's off-origin centre of mass.

use std::f64::consts::{PI, TAU};

use rapier3d_f64::glamx::{DQuat, DVec3};
use rapier3d_f64::prelude::*;

use super::error::PrototypeError;
use super::string::{ElementConstants, StringElements};

/// What drives the string's torsion. Not a scenario field: the shipped scenarios do not rotate
/// the string and the analytical models are axial, so the scenario map leaves it at rest
/// (`docs/prototype.md`, "Torsion").
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TorsionParams {
    /// Top-drive speed Omega (rad/s, about +z), a step at t = 0; 0: the top drive is held.
    pub top_drive_speed: f64,
    /// Constant torque on the bit about +z (N m), e.g. the rock's reactive torque (negative
    /// against a positive rotation).
    pub bit_torque: f64,
}

/// Element torsional damping `c_t` (N m s/rad) with the axial element's damping ratio:
/// `c_t / (2 sqrt(k_t J_e)) = c_e / (2 sqrt(k_e m_e))`, so `c_t = c_e sqrt(k_t J_e / (k_e m_e))`
/// (`docs/prototype.md`, "Torsion", damping). Both chains then give mode k the same damping
/// ratio (their modes have the same shapes), and the torsional highest mode stays within the
/// axial one's stability margin.
pub fn element_torsional_damping(elements: &ElementConstants, element_damping: f64) -> f64 {
    let me = elements.element_mass;
    element_damping
        * (elements.element_torsional_stiffness * elements.element_polar_inertia
            / (elements.element_stiffness * me))
            .sqrt()
}

/// Rapier's angle of a rotation about z, in `(-2 pi, 2 pi]` (exact modulo `2 pi`).
fn raw_angle(q: &DQuat) -> f64 {
    2.0 * q.z.atan2(q.w)
}

/// The torsional chain's constants: which bodies turn, their inertias, the element law.
#[derive(Debug, Clone)]
pub(crate) struct Torsion {
    params: TorsionParams,
    /// Rapier bodies of nodes 1..n.
    handles: Vec<RigidBodyHandle>,
    /// Polar inertia of each (kg m^2).
    inertia: Vec<f64>,
    /// k_t (N m/rad).
    stiffness: f64,
    /// c_t (N m s/rad).
    damping: f64,
}

/// The torsional chain's state.
#[derive(Debug, Clone)]
pub(crate) struct TorsionState {
    /// Unwrapped angles `phi_k` of nodes 0..n (rad); node 0 the top drive's.
    angle: Vec<f64>,
    /// Angular velocities `w_k` of nodes 0..n (rad/s).
    rate: Vec<f64>,
    /// Rapier's angle of nodes 1..n at the last read, for the unwrapping.
    raw: Vec<f64>,
    /// Torque the top drive exerts on the string in the last substep, `M_1` (N m).
    pub top_torque: f64,
    /// Something turns the string (a top-drive speed, a bit torque or an initial twist). A
    /// string at rest with no torque on it stays exactly at rest, so its elements are not
    /// evaluated: the axial-only runs (every shipped scenario) pay nothing for the torsion.
    active: bool,
}

impl Torsion {
    /// The chain of the node bodies `nodes` (1..n), reading their polar inertia from `bodies`.
    pub(crate) fn new(
        bodies: &RigidBodySet,
        nodes: Vec<RigidBodyHandle>,
        elements: &StringElements,
        element_damping: f64,
        params: TorsionParams,
    ) -> Self {
        let inertia = nodes
            .iter()
            .map(|&h| {
                // I_zz in the body frame (rotations about z leave it unchanged).
                bodies[h]
                    .mass_properties()
                    .local_mprops
                    .reconstruct_inertia_matrix()
                    .z_axis
                    .z
            })
            .collect();
        Self {
            params,
            handles: nodes,
            inertia,
            stiffness: elements.element_torsional_stiffness,
            damping: element_torsional_damping(elements, element_damping),
        }
    }

    /// Frees the rotation about z of the node bodies in a world built from the model, without
    /// rapier's gyroscopic term (module doc).
    pub(crate) fn free_rotations(&self, bodies: &mut RigidBodySet) {
        for &h in &self.handles {
            let rb = &mut bodies[h];
            let locks = rb.locked_axes() & !LockedAxes::ROTATION_LOCKED_Z;
            rb.set_locked_axes(locks, false);
            rb.enable_gyroscopic_forces(false);
        }
    }

    /// The chain at rest, untwisted.
    pub(crate) fn initial_state(&self) -> TorsionState {
        let n = self.handles.len();
        TorsionState {
            angle: vec![0.0; n + 1],
            rate: vec![0.0; n + 1],
            raw: vec![0.0; n],
            top_torque: 0.0,
            active: self.params != TorsionParams::default(),
        }
    }

    /// Torque of element k (1..=n) now: `M_k = k_t (phi_{k-1} - phi_k) + c_t (w_{k-1} - w_k)`.
    ///
    /// Source: Saint-Venant torsion of a tube, `k_t = G J_p / dl` (`docs/prototype.md`, "Torsion").
    fn element_torque(&self, st: &TorsionState, k: usize) -> f64 {
        self.stiffness * (st.angle[k - 1] - st.angle[k])
            + self.damping * (st.rate[k - 1] - st.rate[k])
    }

    /// Sets the top drive at `t` (`phi_0 = Omega t`) and applies the element torques and the
    /// bit torque for the coming substep (Saint-Venant elements, module doc).
    pub(crate) fn apply(&self, st: &mut TorsionState, bodies: &mut RigidBodySet, t: f64) {
        if !st.active {
            return;
        }
        st.angle[0] = self.params.top_drive_speed * t;
        st.rate[0] = self.params.top_drive_speed;
        let n = self.handles.len();
        let mut above = self.element_torque(st, 1);
        st.top_torque = above;
        for k in 1..=n {
            let below = if k < n {
                self.element_torque(st, k + 1)
            } else {
                0.0
            };
            let bit = if k == n { self.params.bit_torque } else { 0.0 };
            let rb = &mut bodies[self.handles[k - 1]];
            rb.reset_torques(false);
            rb.add_torque(DVec3::new(0.0, 0.0, above - below + bit), false);
            above = below;
        }
    }

    /// Reads the nodes' angles (unwrapped) and rates after a `substep` ending at `time`.
    ///
    /// Source: rapier's quaternion step `q <- normalize((h w/2, 1) q)` (module doc,
    /// `docs/prototype.md`, "Torsion", angles).
    pub(crate) fn update(
        &self,
        st: &mut TorsionState,
        bodies: &RigidBodySet,
        time: f64,
        substep: f64,
    ) -> Result<(), PrototypeError> {
        if !st.active {
            return Ok(());
        }
        st.angle[0] = self.params.top_drive_speed * time;
        st.rate[0] = self.params.top_drive_speed;
        for (i, &h) in self.handles.iter().enumerate() {
            let rb = &bodies[h];
            let (raw, w) = (raw_angle(rb.rotation()), rb.angvel().z);
            if !(raw.is_finite() && w.is_finite()) {
                return Err(PrototypeError::Unstable {
                    time,
                    reason: format!(
                        "pipe node {} rotation {raw} rad, {w} rad/s is not finite",
                        i + 1
                    ),
                });
            }
            let step = (raw - st.raw[i] + PI).rem_euclid(TAU) - PI;
            st.raw[i] = raw;
            st.angle[i + 1] += step;
            st.rate[i + 1] = step / substep;
        }
        Ok(())
    }

    /// Turns nodes 1..n to `angles` (rad), at rest (an initial twist).
    pub(crate) fn set_angles(
        &self,
        st: &mut TorsionState,
        bodies: &mut RigidBodySet,
        angles: &[f64],
    ) -> Result<(), PrototypeError> {
        if angles.len() != self.handles.len() || angles.iter().any(|a| !a.is_finite()) {
            return Err(PrototypeError::Parameter {
                name: "twist",
                value: angles.len() as f64,
                reason: "needs one finite angle per pipe node 1..n",
            });
        }
        for (i, (&h, &a)) in self.handles.iter().zip(angles).enumerate() {
            let rb = &mut bodies[h];
            let q = DQuat::from_rotation_z(a);
            rb.set_rotation(q, false);
            rb.set_angvel(DVec3::ZERO, false);
            st.raw[i] = raw_angle(&q);
            st.angle[i + 1] = a;
            st.rate[i + 1] = 0.0;
        }
        st.active = true;
        Ok(())
    }

    /// Kinetic `sum 1/2 J_k w_k^2` (rapier's angular velocities, the integrator's state) and
    /// elastic `sum 1/2 k_t (phi_{k-1} - phi_k)^2` energy (J) (the top drive's kinetic energy is
    /// not the string's).
    ///
    /// Source: `docs/prototype.md`, "Torsion" (the energy test of `tests/prototype_torsion.rs`).
    pub(crate) fn energy(&self, st: &TorsionState, bodies: &RigidBodySet) -> (f64, f64) {
        let kinetic = self
            .handles
            .iter()
            .zip(&self.inertia)
            .map(|(&h, j)| 0.5 * j * bodies[h].angvel().z.powi(2))
            .sum();
        let elastic = (1..st.angle.len())
            .map(|k| 0.5 * self.stiffness * (st.angle[k - 1] - st.angle[k]).powi(2))
            .sum();
        (kinetic, elastic)
    }
}

impl TorsionState {
    /// Total twist `phi_0 - phi_n`, top drive to bit (rad).
    pub(crate) fn twist(&self) -> f64 {
        self.angle[0] - self.angle[self.angle.len() - 1]
    }

    /// Angular velocity of the bit `w_n` (rad/s).
    pub(crate) fn bit_rate(&self) -> f64 {
        self.rate[self.rate.len() - 1]
    }
}
