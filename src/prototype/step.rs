//! The stepper: advances a [`PrototypeState`] of a [`PrototypeModel`] by substeps, with the
//! force elements, the drive and the record.
//!
//! One rapier step is one substep `h` (`num_solver_iterations = 1`), so every force element is
//! re-evaluated each substep. Rapier integrates symplectic Euler: `v += h F/m`, then
//! `z += h v`. The order in a substep: read z, v; evaluate the force elements
//! (`PrototypeModel::axial_forces`) and the drive, the drive's reaction on the rack where the
//! carriage is (`PrototypeModel::rail`); the joints' Coulomb friction and the carriage's stops,
//! velocity-level on the forces so far (`gear::rig::friction_impulse`, `stop_velocity`); apply
//! them, with the torsional elements (`torsion.rs`); step; check the state.
//!
//! Rock (000 "Discussion"): `K_rock ROP` up on the bit while it moves down, nothing while it
//! lifts off, at the substep's end velocity ([`rock_force`]).
//!
//! Drive (`docs/prototype.md`):
//! - prescribed: the carriage is a kinematic body moved by the exact increment of the reference
//!   position over the substep, `v = (X(t+h) - X(t))/h`, so its positions are exact at every
//!   substep; the pinion force it needs is reported, `F_p = m_c a_c - F_other`;
//! - motors: the controller commands
//!   `F_cmd = m_c (a_ref + K_v e + K_i int e dt) - F_other`, `e = v_ref - v_c` (inverse dynamics
//!   on the measured forces, a load cell, plus a PI velocity loop whose integral is held at the
//!   torque limit: anti-windup)
//!   or the push-down force; each engaged motor is commanded `T_cmd = F_cmd r / N_e`, clamped to
//!   `+-T_max` (saturation is recorded), and follows a first-order lag
//!   `tau dT/dt = T_cmd - T`, integrated exactly over the substep,
//!   `T += (1 - exp(-h/tau)) (T_cmd - T)`; the pinion force is `N_e T / r` on the carriage and
//!   its reaction on the rack (rigid rack and pinion, `docs/urdf.md`);
//! - drawworks: the rope's hook force on the carriage and the crown load on the derrick, the drum
//!   advanced beside the world (`drawworks.rs`); `pinion_force` records the hook force,
//!   `motor_torque` the drum motors' torque at the drum.

use rapier3d_f64::glamx::DVec3;

use super::error::PrototypeError;
use super::gear_drive::RackMotion;
use super::model::{Drive, PrototypeModel, Start, rail_react, rail_sum};
use super::state::PrototypeState;
use crate::gear::rig::{friction_impulse, stop_velocity};
use crate::results::Record;
use crate::results::channels::{GEAR_CHANNELS, prototype_channels};
use crate::scenario::Operation;

/// Energies of the model (J).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// `sum 1/2 m v^2` (reflected inertia included) plus the string's rotation
    /// `sum 1/2 J w^2`.
    pub kinetic: f64,
    /// `sum 1/2 k e^2` over the springs plus `sum 1/2 k_t (phi_{k-1} - phi_k)^2` over the
    /// torsional elements.
    pub elastic: f64,
    /// Work done by gravity since the zero configuration, `sum m g (z0 - z)`.
    pub gravity_work: f64,
}

/// The reference top-drive motion `(X, v, a)` of the operation at `t`
/// ([`Operation::top_drive_motion`]: the 000 §2.2 hoist ramp, steady lowering); at rest for a
/// held carriage.
fn reference(operation: Option<Operation>, t: f64) -> (f64, f64, f64) {
    operation.map_or((0.0, 0.0, 0.0), |op| op.top_drive_motion(t))
}

/// The rock's force on the bit (N, up positive) over the coming substep: `K_rock ROP` (000
/// "Discussion") with the rate of penetration at the end of the substep, made one-sided (the rock
/// only pushes, it never holds the bit).
///
/// Rapier's step is `v' = v + h (f + F_rock)/m`, `f` the bit's other forces. An explicit
/// `F_rock = -K_rock v` is unstable for `h K_rock / m > 2` (a stiff rock: 2.4 for
/// `drilling_push_down.toml` at 1 ms) and, one-sided, chatters between contact and lift-off.
/// Taken at the end velocity, `F_rock = -K_rock v'`, so
/// `v' = (v + h f/m) / (1 + h K_rock/m)` (backward Euler on the damper: stable for every `h`,
/// the steady `K_rock ROP` exact); where the bit would not move down without the rock
/// (`v + h f/m >= 0`) the rock gives nothing.
fn rock_force(rock_resistance: f64, v_bit: f64, other: f64, mass: f64, h: f64) -> f64 {
    let free = v_bit + h * other / mass;
    if free >= 0.0 {
        return 0.0;
    }
    -rock_resistance * free / (1.0 + h * rock_resistance / mass)
}

impl PrototypeState {
    /// Advances one substep of the model (module doc).
    ///
    /// Sources: the force elements of `docs/prototype.md` ("Force elements": 000 Table 1 buoyancy,
    /// 000 §2.2 drag and element springs, 000 §2.1 derrick, 000 "Discussion" rock), the drive and
    /// motors of "Drive and controllers" (000 §2.2 hoist ramp, first-order motor lag), rapier's
    /// symplectic Euler.
    pub fn step(&mut self, model: &PrototypeModel) -> Result<(), PrototypeError> {
        let m = model;
        let h = m.substep;
        let t = self.time;
        let st = self;
        for (i, b) in m.bodies.iter().enumerate() {
            let rb = &st.world.bodies[b.handle];
            st.z[i] = rb.translation().z;
            st.v[i] = rb.linvel().z;
        }
        // Force elements, and the hook load but its m_0 a_0 term, which follows the step.
        st.load_elements(m);
        let (p, m0) = (m.pipe_top, m.pipe_top_mass);
        let bodies = &mut st.world.bodies;
        let m_b = m.bodies[m.bha].mass;
        match m.params.operation {
            Some(Operation::ForceControl {
                rock_resistance, ..
            }) => {
                st.f[m.bha] += rock_force(rock_resistance, st.v[m.bha], st.f[m.bha], m_b, h);
            }
            Some(Operation::Drilling {
                push_down_force,
                rock_resistance,
                pinion_force,
                ..
            }) => {
                // Down on the bit F_wob (or F_pinion(t)) of the 2.3 model; zero where the
                // pinions push the top drive instead (`drilling_push_down.toml`).
                let drive = pinion_force.map_or(push_down_force, |f| f.at(t));
                st.f[m.bha] -= drive;
                st.f[m.bha] += rock_force(rock_resistance, st.v[m.bha], st.f[m.bha], m_b, h);
            }
            Some(Operation::Tripping { .. }) | None => {}
        }
        let c = m.carriage;
        let m_c = m.bodies[c].mass;
        // The rack where the carriage is on it (`PrototypeModel::rail`): the mast's nodes there
        // and their weights, from the last substep's travel. Its displacement since the start,
        // velocity and acceleration are the weighted nodes'; a force on the rack loads them
        // with the same weights.
        let rail = m.rail(st.travel);
        let inv = &m.inverse_mass;
        // The rail point's acceleration per newton on it, `sum_k w_k^2 / m_k`.
        let rail_mobility = rail_sum(&rail, |n, w| w * w * inv[n]);
        match m.params.drive {
            Drive::Prescribed => {
                let op = m.params.operation;
                let v = (reference(op, t + h).0 - reference(op, t).0) / h;
                bodies[m.bodies[c].handle].set_linvel(DVec3::new(0.0, 0.0, v), true);
            }
            Drive::Motors(motors) => {
                let (command, error) = match m.params.operation {
                    Some(Operation::ForceControl { pinion_force, .. }) => (pinion_force.at(t), 0.0),
                    op => {
                        let (_, v_ref, a_ref) = reference(op, t);
                        let e = v_ref - st.v[c];
                        let loop_accel = motors.velocity_gain * e
                            + motors.integral_gain * st.velocity_error_integral;
                        (m_c * (a_ref + loop_accel) - st.f[c], e)
                    }
                };
                let r = m.params.rig.pitch_radius;
                let ne = f64::from(motors.engaged);
                let engaged = motors.engaged as usize;
                let t_cmd = command * r / ne;
                st.saturated = t_cmd.abs() > motors.torque_max;
                if st.saturated {
                    st.saturated_time += h;
                }
                // Anti-windup by conditional integration: at the torque limit the integral is
                // held unless the error would drive the command back inside it.
                if !st.saturated || error * t_cmd < 0.0 {
                    st.velocity_error_integral += error * h;
                }
                let t_cmd = t_cmd.clamp(-motors.torque_max, motors.torque_max);
                if t == 0.0 && m.params.start == Start::StaticEquilibrium {
                    // Starting in equilibrium: the motors already hold the load.
                    st.motor_torque = t_cmd;
                }
                st.motor_torque +=
                    (1.0 - (-h / motors.time_constant).exp()) * (t_cmd - st.motor_torque);
                match (&m.gear, &mut st.gear) {
                    (Some(drive), Some(gear)) => {
                        // The gear subsystem moves the carriage (`gear_drive.rs`): it takes the
                        // other forces on the carriage and the rack frame's inertial force.
                        // Each motor's torque about its joint's axis: `sense T` on the mesh.
                        let mut torques = vec![0.0; m.params.rig.pinions as usize];
                        for (t, sense) in torques.iter_mut().zip(&m.motor_senses).take(engaged) {
                            *t = sense * st.motor_torque;
                        }
                        let rack = RackMotion {
                            accel: rail_sum(&rail, |n, w| w * st.f[n] * inv[n]),
                            mobility: rail_mobility,
                            mass: m_c,
                        };
                        drive.advance(gear, st.f[c], rack, &torques)?;
                        st.pinion_force = gear.mean_force.iter().sum();
                    }
                    _ => {
                        // The engaged motors' senses summed: `N_e` with every axis as the
                        // mesh's, two fewer for each reversed one.
                        let net: f64 = m.motor_senses[..engaged].iter().sum();
                        st.pinion_force = net * st.motor_torque / r;
                        st.f[c] += st.pinion_force;
                    }
                }
                rail_react(&rail, &mut st.f, st.pinion_force);
            }
            Drive::Drawworks(dw) => {
                let drum = st
                    .drum
                    .as_mut()
                    .expect("a drawworks model starts its state with a drum");
                let z_b = dw.hoist.block_height + (st.z[c] - st.start_z[c]);
                let (_, v_ref, a_ref) = reference(m.params.operation, t);
                let (w, saturated) = dw.advance(drum, z_b, (v_ref, a_ref), h);
                st.saturated = saturated;
                if saturated {
                    st.saturated_time += h;
                }
                st.motor_torque = drum.force * dw.hoist.drum_radius / dw.hoist.lines;
                st.pinion_force = w;
                st.f[c] += w;
                st.f[m.rack] -= dw.hoist.derrick_load(w);
            }
        }
        // Coulomb friction (`gear::rig::friction_impulse`): on the carriage's travel along the
        // rack where the rack is, then on the other axis-locked joints, each on the velocities the
        // forces so far would give (a kinematic body's is the one its drive set, and a joint that
        // only kinematic or fixed bodies bound slides against the full friction force); before
        // the stops, which hold whatever friction leaves (as in `gear::rig`).
        let velocity = |i: usize, f: &[f64]| {
            let rb = &bodies[m.bodies[i].handle];
            if rb.is_kinematic() {
                rb.linvel().z
            } else {
                st.v[i] + h * f[i] * inv[i]
            }
        };
        let coulomb = |w: f64, mobility: f64, force: f64| {
            if mobility > 0.0 {
                friction_impulse(w, mobility, h * force) / h
            } else {
                -force * w.signum() * f64::from(u8::from(w != 0.0))
            }
        };
        if m.guide_friction > 0.0 {
            let w = velocity(c, &st.f) - rail_sum(&rail, |n, w| w * velocity(n, &st.f));
            let friction = coulomb(w, inv[c] + rail_mobility, m.guide_friction);
            st.f[c] += friction;
            rail_react(&rail, &mut st.f, friction);
        }
        for fr in &m.frictions {
            let w = velocity(fr.child, &st.f) - velocity(fr.parent, &st.f);
            let friction = coulomb(w, inv[fr.child] + inv[fr.parent], fr.force);
            st.f[fr.child] += friction;
            st.f[fr.parent] -= friction;
        }
        st.stop_force = match &st.gear {
            Some(gear) => gear.mean_stop_force,
            None if m.kinematic_carriage => 0.0,
            None => {
                // The carriage's stops on the rack (the guide's `<limit>`), on the travel
                // relative to the rack where the carriage is: an inelastic one-sided limit
                // (`gear::rig::stop_velocity`) on the relative coordinate, whose mobility is
                // `1/m_c + sum_k w_k^2 / m_k` over the rail's mast nodes (0 on a rigid
                // derrick).
                let s = (st.z[c] - st.start_z[c])
                    - rail_sum(&rail, |n, w| w * (st.z[n] - st.start_z[n]));
                let w = (st.v[c] - rail_sum(&rail, |n, w| w * st.v[n]))
                    + h * (st.f[c] * inv[c] - rail_sum(&rail, |n, w| w * st.f[n] * inv[n]));
                stop_velocity(s, w, m.travel, h)
                    .map_or(0.0, |target| (target - w) / (h * (inv[c] + rail_mobility)))
            }
        };
        if st.gear.is_none() {
            st.f[c] += st.stop_force;
        }
        // The stop's reaction is on the rack (the gear subsystem's stop acted on its carriage).
        rail_react(&rail, &mut st.f, st.stop_force);
        for (i, b) in m.bodies.iter().enumerate() {
            let rb = &mut bodies[b.handle];
            if rb.is_dynamic() {
                rb.reset_forces(false);
                rb.add_force(DVec3::new(0.0, 0.0, st.f[i]), false);
            }
        }
        if let Some(gear) = &st.gear {
            // The carriage where the gear subsystem puts it at t + h, on the rack moved on by
            // its current velocity (error h^2 a_rack per step, not accumulated): the kinematic
            // body's velocity takes it there in the step. Setting its velocity, not its pose,
            // spares rapier's pose-change handling (measured: a third of the gear's cost).
            let travel = gear.carriage_travel();
            let ahead = rail_sum(&rail, |n, w| {
                let rb = &bodies[m.bodies[n].handle];
                w * (rb.translation().z + h * rb.linvel().z - st.start_z[n])
            });
            let z = st.start_z[c] + ahead + travel;
            let rb = &mut bodies[m.bodies[c].handle];
            rb.set_linvel(DVec3::new(0.0, 0.0, (z - st.z[c]) / h), false);
        }
        m.torsion.apply(&mut st.torsion, bodies, t);
        st.world.step();
        st.time += h;
        let bodies = &st.world.bodies;
        m.torsion.update(&mut st.torsion, bodies, st.time, h)?;
        for (i, b) in m.bodies.iter().enumerate() {
            let rb = &bodies[b.handle];
            let (z, v) = (rb.translation().z, rb.linvel().z);
            if !(z.is_finite() && v.is_finite()) {
                return Err(PrototypeError::Unstable {
                    time: st.time,
                    reason: format!("body {i} state z = {z} m, v = {v} m/s is not finite"),
                });
            }
            st.a[i] = (v - st.v[i]) / h;
            st.v[i] = v;
            st.z[i] = z;
        }
        // The travel along the rack, relative to the rack where the carriage is.
        st.travel = match &st.gear {
            Some(gear) => gear.carriage_travel(),
            None => {
                let u = rail_sum(&m.rail(st.travel), |n, w| w * (st.z[n] - st.start_z[n]));
                (st.z[c] - st.start_z[c]) - u
            }
        };
        if m.params.drive == Drive::Prescribed {
            // The pinion force the ideal drive supplied: m_c a_c = F_p + F_other.
            st.pinion_force = m_c * st.a[c] - st.f[c];
        }
        st.hook_load += m0 * st.a[p];
        let limit = m.elements.element_length;
        for s in &m.springs[..m.params.string.elements] {
            let e = (st.z[s.parent] - st.z[s.child]) - s.rest;
            if e.abs() >= limit {
                return Err(PrototypeError::Unstable {
                    time: st.time,
                    reason: format!(
                        "pipe element elongation {e} m beyond its joint limit +-{limit} m"
                    ),
                });
            }
        }
        if m.params.drive == Drive::Prescribed {
            // An ideal drive cannot be stopped: a reference motion through the guide's limit is
            // an input the model cannot run.
            let travel = reference(m.params.operation, st.time).0;
            if travel < m.travel[0] || travel > m.travel[1] {
                return Err(PrototypeError::Parameter {
                    name: "carriage_guide limit",
                    value: travel,
                    reason: "the prescribed drive's reference motion takes the carriage past the \
                             guide joint's <limit>; an ideal drive cannot be stopped (drive the rig \
                             with its motors, or give the joint the travel)",
                });
            }
        }
        Ok(())
    }

    /// Energies now (see [`Energy`]).
    ///
    /// Source: the energy balance of the released string (`docs/prototype.md`, "Tests",
    /// `tests/prototype_energy.rs`).
    pub fn energy(&self, model: &PrototypeModel) -> Energy {
        let g = model.params.gravity;
        let bodies = &self.world.bodies;
        let mut e = Energy {
            kinetic: 0.0,
            elastic: 0.0,
            gravity_work: 0.0,
        };
        for b in &model.bodies {
            let rb = &bodies[b.handle];
            e.kinetic += 0.5 * b.mass * rb.linvel().z.powi(2);
            e.gravity_work += b.weight_mass * g * (b.z0 - rb.translation().z);
        }
        for s in &model.springs {
            let z = |i: usize| bodies[model.bodies[i].handle].translation().z;
            e.elastic += 0.5 * s.stiffness * ((z(s.parent) - z(s.child)) - s.rest).powi(2);
        }
        let (kinetic, elastic) = model.torsion.energy(&self.torsion, bodies);
        e.kinetic += kinetic;
        e.elastic += elastic;
        e
    }

    /// The record's channels: [`prototype_channels`], then [`GEAR_CHANNELS`] per pinion with a
    /// compliant coupling.
    fn channels(model: &PrototypeModel) -> Vec<(String, &'static str)> {
        let mut spec: Vec<(String, &'static str)> = prototype_channels()
            .map(|(n, u)| (n.to_owned(), u))
            .collect();
        if model.params.gear.is_some() {
            for k in 1..=model.params.rig.pinions {
                spec.extend(GEAR_CHANNELS.iter().map(|&(n, u)| (format!("{n}_{k}"), u)));
            }
        }
        spec
    }

    /// The force elements' forces on every body into `f`, and the hook load without its
    /// `m_0 a_0` term: the force the top drive exerts on the pipe top, from the pipe-top lump's
    /// balance `m_0 a_0 = F_hook - T_1 - m_0 g + B_0 - c_0 v_0` (`docs/prototype.md`, "Hook
    /// load").
    fn load_elements(&mut self, m: &PrototypeModel) {
        let (rho_mud, rho_steel) = (
            m.params.mud.map_or(0.0, |m| m.density),
            m.params.string.density,
        );
        let (g, p, m0, c0) = (
            m.params.gravity,
            m.pipe_top,
            m.pipe_top_mass,
            m.pipe_top_drag,
        );
        self.hook_load = m.axial_forces(&self.z, &self.v, &mut self.f);
        self.hook_load += m0 * g - rho_mud * g * m0 / rho_steel + c0 * self.v[p];
    }

    fn sample(&mut self, model: &PrototypeModel, record: &mut Record, row: &mut Vec<f64>) {
        let interval_force = self.gear.as_mut().map(|g| g.take_interval_force());
        let (m, st) = (model, self);
        let (c, b) = (m.carriage, m.bha);
        let dz = |i: usize| st.z[i] - st.start_z[i];
        let unstretched = |i: usize| st.z[i] - m.bodies[i].z0;
        let engaged = m.engaged();
        row.clear();
        row.extend([
            dz(c),
            st.v[c],
            st.a[c],
            dz(b),
            st.v[b],
            st.a[b],
            st.hook_load,
            unstretched(c) - unstretched(b),
            st.v[c] - st.v[b],
            st.a[c] - st.a[b],
            -st.v[b],
            -unstretched(b),
            st.pinion_force,
            st.motor_torque,
            f64::from(u8::from(st.saturated)),
            unstretched(m.rack),
            m.springs.first().map_or(0.0, |s| {
                s.stiffness * ((st.z[s.parent] - st.z[s.child]) - s.rest)
                    + s.damping * (st.v[s.parent] - st.v[s.child])
            }),
            interval_force
                .as_ref()
                .map_or(st.pinion_force / f64::from(engaged), |force| {
                    let driven = &force[..engaged as usize];
                    driven.iter().sum::<f64>() / driven.len() as f64
                }),
            st.torsion.twist(),
            st.torsion.bit_rate(),
            st.torsion.top_torque,
            st.stop_force,
        ]);
        if let (Some(drive), Some(g), Some(force)) = (&m.gear, &st.gear, &interval_force) {
            // At t = 0 the start's loads (`GearDrive::initial_state` evaluates them).
            for k in 0..m.params.rig.pinions as usize {
                let l = &g.loads()[k];
                row.extend([
                    force[k],
                    l.pairs() as f64,
                    l.conjugate_pairs() as f64,
                    l.max_tooth_force,
                    l.max_root_stress,
                    l.transmission_error,
                ]);
                let centre = drive.pinion_centre(g, k);
                for t in l.most_loaded::<2>() {
                    row.extend(t.map_or([0.0; 4], |t| {
                        [t.normal_force, t.penetration, t.point.x - centre, t.point.y]
                    }));
                }
            }
        }
        record.push(st.time, row);
    }

    /// Runs the model for `duration` seconds from this state, sampling every `1/output_rate`
    /// seconds (rounded to whole substeps), the initial state included.
    pub fn run(
        &mut self,
        model: &PrototypeModel,
        duration: f64,
        output_rate: f64,
    ) -> Result<Record, PrototypeError> {
        if !(duration.is_finite() && duration > 0.0 && output_rate.is_finite() && output_rate > 0.0)
        {
            return Err(PrototypeError::Parameter {
                name: "simulation.duration/output_rate",
                value: duration,
                reason: "duration and output rate must be positive",
            });
        }
        let every = ((1.0 / (output_rate * model.substep)).round() as usize).max(1);
        let steps = (duration / model.substep).round() as usize;
        let spec = Self::channels(model);
        let spec: Vec<(&str, &str)> = spec.iter().map(|(n, u)| (n.as_str(), *u)).collect();
        let mut record = Record::new(&spec);
        let mut row = Vec::with_capacity(spec.len());
        for (i, b) in model.bodies.iter().enumerate() {
            let rb = &self.world.bodies[b.handle];
            self.z[i] = rb.translation().z;
            self.v[i] = rb.linvel().z;
        }
        self.start_z = self.z.clone();
        // At rest at t = 0 (`Start`): the hook load carries no inertia term yet.
        self.load_elements(model);
        self.sample(model, &mut record, &mut row);
        for k in 1..=steps {
            self.step(model)?;
            if k % every == 0 {
                self.sample(model, &mut record, &mut row);
            }
        }
        Ok(record)
    }
}

#[cfg(test)]
mod tests {
    use super::rock_force;

    /// The rock never pulls: over bit velocities up and down and other forces either way,
    /// `F_rock >= 0`, and it is zero wherever the bit would not move down without it.
    #[test]
    fn the_rock_only_pushes() {
        let (k, m, h) = (3.6e7, 1.5e4, 1e-3);
        for v in [-0.1, -1e-3, 0.0, 1e-3, 0.1] {
            for f in [-1e6, -1e3, 0.0, 1e3, 1e6] {
                let r = rock_force(k, v, f, m, h);
                assert!(r >= 0.0, "pulls {r} at v {v}, f {f}");
                if v + h * f / m >= 0.0 {
                    assert_eq!(r, 0.0);
                }
            }
        }
    }

    /// Steady penetration is a fixed point whatever `h K_rock / m` (backward Euler on the damper):
    /// at `v = -ROP` with the other forces `-K_rock ROP` the rock gives exactly `K_rock ROP` (the
    /// Discussion's law) and the end velocity is `v` again.
    #[test]
    fn steady_penetration_is_exact_for_a_stiff_rock() {
        let (k, m, rop) = (3.6e7, 1.5e4, 0.016667);
        for h in [1e-4, 1e-3, 1e-2] {
            let r = rock_force(k, -rop, -k * rop, m, h);
            assert!((r - k * rop).abs() <= 1e-12 * k * rop, "h {h}: {r}");
        }
    }
}
