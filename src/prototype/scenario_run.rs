//! The prototype from a [`Scenario`]: the 1:1 map onto [`PrototypeParams`], and a run that
//! reports the same metrics and JSON shape as the analytical model.
//!
//! Map (`docs/prototype.md`): rig and drillstring fields 1:1 (`rack_length` = derrick height;
//! the steel pinions of [`rig_gear`] are part of `m_t`, and with the rigid coupling their
//! rotation carries no inertia, as in 000's model, `docs/urdf.md`); the mud's drag
//! law through [`StringProperties`] (`c' = C_p / L`, `C_b`); motors from `rig.motor_*` and
//! `rig.engaged_motors`; `simulation.time_step` bounds the substep. Rigid bodies carry diagonal
//! (lumped) masses only, so a `mass_model = "consistent"` string is built lumped; the
//! verification against the analytical chain uses `mass_model = "lumped"` on both sides.
//!
//! Drawworks (`rig.kind = "drawworks"`, `docs/rigs.md`): the carriage carries the top drive, the
//! travelling block and the hook, hung from the rope of the drum on its motors
//! ([`super::drawworks`]) at every fidelity (the rope and the drum are that rig); no gear.
//!
//! Drilling (000 §2.3, as `crate::analytical::drilling`): the top drive moves down at the
//! commanded velocity (prescribed by the ideal drive, or the motors' velocity loop's reference
//! where the fidelity has the motors) and the push-down force `F_wob` (or `F_pinion(t)`) acts
//! down on the bit, resisted by `K_rock` times the bit's rate of penetration.

use super::drawworks::DrawworksDrive;
use super::error::PrototypeError;
use super::gear_drive::GearParams;
use super::model::{Drive, MotorParams, MudParams, PrototypeModel, PrototypeParams, Start};
use super::settings::Settings;
use super::state::PrototypeState;
use super::string::StringElements;
use super::torsion::TorsionParams;
use super::urdf_gen::{DerrickParams, RigParams, SPACING_PITCHES};
use crate::analytical::chain::ChainParams;
use crate::analytical::drawworks::drum_loop;
use crate::gear::GearMesh;
use crate::results::RunOutput;
use crate::results::metrics::rig as metrics;
use crate::scenario::hoist::DrawworksHoist;
use crate::scenario::{GearCoupling, Operation, RigKind, Scenario, StringProperties};

/// Fidelity choices the scenario does not make.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fidelity {
    /// The mast as a structure (`urdf_gen::DerrickParams`: N lumped links on axial beam
    /// elements with the legs' section, 000 §2.1's `k_d` and `m_d`) instead of rigid.
    pub flexible_derrick: bool,
    /// Hydraulic motors with lag and limit (velocity control) instead of the ideal drive.
    pub motors: bool,
    /// Pinion-rack coupling replacing the scenario's `gear.coupling` (`None`: the scenario's);
    /// without a `[gear]` table the coupling is rigid. A compliant coupling implies the motors.
    pub coupling: Option<GearCoupling>,
}

impl Fidelity {
    /// The analytical model's physics: rigid derrick, ideal drive (verification).
    pub const VERIFICATION: Self = Self {
        flexible_derrick: false,
        motors: false,
        coupling: Some(GearCoupling::Rigid),
    };

    /// Everything the prototype has: the flexible mast, the hydraulic motors with their
    /// lag, limit and velocity loop, and tooth contact where the scenario has a gear
    /// (validation of the seed's simplifications).
    pub const FULL: Self = Self {
        flexible_derrick: true,
        motors: true,
        coupling: Some(GearCoupling::ToothContact),
    };

    /// 000's ADAMS prototype ("Virtual Prototyping and Model Validation": a rigid derrick with
    /// a fixed rack, the top drive's mass and inertia, pinions on rotary actuator motors, the
    /// string of discrete elements, tooth contact with stiffness and damping, buoyancy and drag
    /// force objects): [`Fidelity::FULL`] with the mast fixed to the ground. The motors' loop
    /// gains are the prototype's own rule (`docs/validation.md`, "The ADAMS configuration").
    pub const ADAMS: Self = Self {
        flexible_derrick: false,
        motors: true,
        coupling: Some(GearCoupling::ToothContact),
    };

    /// The scenario's own choices with the motors, the flexible mast and its coupling.
    pub const SCENARIO: Self = Self {
        flexible_derrick: true,
        motors: true,
        coupling: None,
    };
}

/// The gear of a scenario at the fidelity's coupling: `None` for rigid or no `[gear]`.
pub fn gear_params(s: &Scenario, fidelity: Fidelity) -> Result<Option<GearParams>, PrototypeError> {
    let Some(spec) = &s.gear else {
        return Ok(None);
    };
    let mut spec = spec.clone();
    if let Some(c) = fidelity.coupling {
        spec.coupling = c;
    }
    if spec.coupling == GearCoupling::Rigid {
        return Ok(None);
    }
    let mesh = GearMesh::new(spec.geometry(), spec.coupling())?;
    Ok(Some(GearParams { mesh }))
}

/// The prototype parameters of a scenario.
pub fn params(s: &Scenario, fidelity: Fidelity) -> Result<PrototypeParams, PrototypeError> {
    let d = &s.drillstring;
    let props = StringProperties::of(s);
    let derrick = fidelity
        .flexible_derrick
        .then(|| DerrickParams::of(&s.rig.derrick));
    let operation = s.operation;
    let drawworks = s
        .rig
        .drawworks
        .as_ref()
        .filter(|_| s.rig.kind == RigKind::Drawworks);
    // The drawworks rig has no pinions: the `[gear]` table is the other rig's.
    let gear = match drawworks {
        Some(_) => None,
        None => gear_params(s, fidelity)?,
    };
    // Motors: when asked, and always for force control and a compliant coupling.
    let motors =
        fidelity.motors || matches!(operation, Operation::ForceControl { .. }) || gear.is_some();
    let drive = if let Some(d) = drawworks {
        let hoist = DrawworksHoist::of(d);
        Drive::Drawworks(DrawworksDrive {
            hoist,
            drive: drum_loop(&hoist, d.motor_time_constant),
        })
    } else if motors {
        Drive::Motors(MotorParams {
            torque_max: s.rig.motor_torque_max,
            time_constant: s.rig.motor_time_constant,
            engaged: s.rig.engaged_motors,
            velocity_gain: MotorParams::VELOCITY_GAIN,
            integral_gain: MotorParams::INTEGRAL_GAIN,
        })
    } else {
        Drive::Prescribed
    };
    let mut settings = Settings::default();
    let substep = settings.substep_for(&StringElements::of(d), 0.0);
    // The block on the rope at its stiffest (the block at the crown) bounds the substep too:
    // `omega h <= 0.1`, a symplectic Euler phase error `(omega h)^2 / 24` below 5e-4 (the
    // 1 ms cap of `Settings::max_substep` is finer for the shipped rope, omega = 23 rad/s).
    let substep = drawworks.map_or(substep, |d| {
        let h = DrawworksHoist::of(d);
        let m = s.rig.top_drive_mass + d.block_mass;
        substep.min(0.1 / (h.stiffness(h.crown_height) / m).sqrt())
    });
    // The mast's highest mode (`DerrickParams::omega_max`), as the string's
    // (`Settings::substep_for`).
    let substep = derrick.map_or(substep, |d| substep.min(1.0 / d.omega_max()));
    // The derrick moving the rack under a compliant mesh: the coupling step's bound
    // (`Settings::derrick_mesh_max_substep`).
    let substep = if derrick.is_some() && gear.is_some() {
        substep.min(settings.derrick_mesh_max_substep)
    } else {
        substep
    };
    settings.substep = Some(s.simulation.time_step.map_or(substep, |h| h.min(substep)));
    let rig_gear = s.rig_gear();
    Ok(PrototypeParams {
        rig: RigParams {
            // On a drawworks rig the travelling block and hook move with the top drive.
            top_drive_mass: s.rig.top_drive_mass + drawworks.map_or(0.0, |d| d.block_mass),
            pinions: s.rig.pinions,
            pitch_radius: s.rig.pitch_radius,
            gear: rig_gear,
            pinion_spacing: SPACING_PITCHES * rig_gear.pitch(),
            rack_length: s.rig.derrick.height,
            derrick,
            urdf: s.rig.urdf.clone(),
        },
        string: d.clone(),
        element_damping: 0.0,
        mud: Some(MudParams {
            density: s.mud.density,
            pipe_drag_per_length: props.pipe_drag / d.length,
            bha_drag: props.bha_drag,
        }),
        drive,
        operation: Some(operation),
        gravity: s.simulation.gravity,
        start: Start::StaticEquilibrium,
        gear,
        // The scenarios do not rotate the string (`docs/prototype.md`, "Torsion").
        torsion: TorsionParams::default(),
        settings,
    })
}

/// Builds the prototype model of a scenario with the analytical model's physics
/// ([`Fidelity::VERIFICATION`]).
pub fn build(s: &Scenario) -> Result<PrototypeModel, PrototypeError> {
    PrototypeModel::new(params(s, Fidelity::VERIFICATION)?)
}

/// The mast's free vibration (`docs/validation.md`, "The derrick case"): the scenario's rig with
/// the flexible derrick on the motors and the rigid coupling, the carriage held by its velocity
/// loop (no operation, so the mast carries the constant pinion reaction, no mass at its top), the
/// string hanging in static equilibrium, the mast released at rest from its unloaded position
/// ([`PrototypeState::release_derrick`]) and run for `periods` periods of its lumped chain's first
/// mode, sampled every substep. Returns the record and the frequency of the top node's
/// oscillation about its mean (Hz, from its zero crossings).
///
/// Source: `tests/prototype_verification.rs` checks the frequency against the lumped chain's
/// closed form and the mean against 000 §2.1's static deflection.
pub fn mast_release(
    s: &Scenario,
    periods: f64,
) -> Result<(crate::results::Record, f64), PrototypeError> {
    let fidelity = Fidelity {
        flexible_derrick: true,
        motors: true,
        coupling: Some(GearCoupling::Rigid),
    };
    let mut p = params(s, fidelity)?;
    p.operation = None;
    let d = p.rig.derrick.expect("a flexible derrick");
    let n = d.links as f64;
    let chain = 2.0 * n * (d.stiffness / d.mass).sqrt() * (std::f64::consts::PI / (4.0 * n)).sin()
        / std::f64::consts::TAU;
    let model = PrototypeModel::new(p)?;
    let mut state = PrototypeState::new(&model);
    state.release_derrick(&model)?;
    let record = state.run(&model, periods / chain, 1.0 / model.substep())?;
    let y = record
        .get("derrick_deflection")
        .expect("a prototype record has the derrick's deflection");
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let about: Vec<f64> = y.iter().map(|v| v - mean).collect();
    let freq = crate::results::signal::frequency_zero_crossings(&record.time, &about, 0.0).ok_or(
        PrototypeError::Parameter {
            name: "mast_release periods",
            value: periods,
            reason: "too short a run for three zero crossings of the mast's vibration",
        },
    )?;
    Ok((record, freq))
}

/// Runs the scenario on the prototype for `duration` seconds: parameters, the analytical
/// model's metrics, the record.
pub fn run(s: &Scenario, duration: f64, fidelity: Fidelity) -> Result<RunOutput, PrototypeError> {
    run_params(s, params(s, fidelity)?, duration)
}

/// [`run`] with parameters made from the scenario and then changed (a setting, a fidelity
/// choice): the model, the record and the metrics of `s`.
pub fn run_params(
    s: &Scenario,
    params: PrototypeParams,
    duration: f64,
) -> Result<RunOutput, PrototypeError> {
    let model = PrototypeModel::new(params)?;
    let mut state = PrototypeState::new(&model);
    let record = state.run(&model, duration, s.simulation.output_rate)?;
    let mut parameters = ChainParams::of(s)
        .parameters(model.params.rig.top_drive_mass)
        .to_vec();
    if let Drive::Drawworks(d) = model.params.drive {
        parameters.extend(crate::analytical::drawworks::hoist_parameters(&d.hoist));
    }
    parameters.extend([
        ("duration", duration),
        ("elements", s.drillstring.elements as f64),
        ("time_step", model.substep),
        ("bodies", model.body_count() as f64),
        ("motor_saturated_time", state.saturated_time()),
    ]);
    let mut metrics = match s.operation {
        Operation::Tripping {
            hoisting_speed,
            ramp_time,
        } => {
            parameters.push(("v_hoist", hoisting_speed));
            parameters.push(("t_ramp", ramp_time));
            metrics::tripping(&record, hoisting_speed, ramp_time)
        }
        Operation::ForceControl { pinion_force, .. } => {
            parameters.push((
                "reversals",
                crate::analytical::force_control::reversals(&pinion_force, duration, 100_000)
                    as f64,
            ));
            metrics::force_control(&record)
        }
        Operation::Drilling { .. } => {
            let mut set = metrics::drilling(&record);
            set.push(metrics::pipe_top_tension_steady(&record));
            set
        }
    };
    metrics.push(metrics::carriage_stop_force_max(&record));
    if let Some(spec) = &s.gear {
        parameters.extend([
            ("module", spec.module),
            ("pinion_teeth", f64::from(spec.pinion_teeth)),
            ("pressure_angle_deg", spec.pressure_angle_deg),
            ("addendum_coeff", spec.addendum_coeff),
        ]);
    }
    if let (Some(g), Some(drive)) = (&model.params.gear, &model.gear) {
        let layout = drive.layout();
        parameters.extend([
            ("mesh_subcycles", drive.subcycles() as f64),
            ("pinion_mass", layout.mass),
            ("pinion_inertia", layout.inertia),
        ]);
        metrics.extend(crate::results::metrics::gear::record_metrics(
            &record,
            &g.mesh.geometry,
            model.params.rig.pinions,
            model.engaged(),
        ));
    }
    Ok(RunOutput::new(
        &s.name,
        "prototype",
        parameters,
        metrics,
        record,
    ))
}
