//! The prototype's numerical settings in one place, after rapier's `IntegrationParameters`:
//! every knob that sets a step size, a subcycle count, a cache threshold or a tolerance of the
//! stepper, with its meaning, unit, default and the reason for the default. The physics
//! parameters are elsewhere ([`super::model::PrototypeParams`]); the defaults reproduce the
//! measured choices of `docs/prototype.md` ("Numerics") and `docs/gears.md` ("Cost in the
//! prototype").
//!
//! Not settings, because the force-element design depends on them (`docs/prototype.md`,
//! "Numerics" and "How the string is built"): one rapier step per substep with
//! `num_solver_iterations = 1` (every force element re-evaluated each substep), CCD off
//! (`max_ccd_substeps = 0`: no colliders) and no velocity clamp (the loader's
//! `normalized_max_linear_velocity`). [`super::model::PrototypeModel`] sets them.

use super::string::{ElementConstants, StringElements};
use super::torsion::element_torsional_damping;
use crate::gear::CacheLimits;

/// Which integrator carries the gear subsystem (`docs/gears.md`, "In the prototype").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GearRig {
    /// The rapier rig: the carriage and the pinions as rapier bodies on multibody joints, built
    /// from the URDF's layout (`gear::rig::RapierRig`).
    Rapier,
    /// The reduced model: the same equations in `(s, theta_k)`, integrated by hand
    /// (`gear::planar_rig::PlanarRig`), for the `gear_rig` cross-check.
    Planar,
}

/// Numerical settings of a prototype run ([`Settings::default`] for the documented choices).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Fixed string substep h (s), replacing the rule of [`Settings::substep_for`]; default
    /// `None` (the rule). The scenario map sets it to the rule bounded by
    /// `simulation.time_step`.
    pub substep: Option<f64>,
    /// Upper bound of the string substep h (s); default 1 ms. With it the reference string's
    /// fundamental has a symplectic Euler phase error `(omega_1 h)^2 / 24` below 1e-6, and the
    /// force elements (motors with a 50 ms lag, the derrick) are sampled finely
    /// (`docs/prototype.md`, "Numerics: time step and substeps").
    pub max_substep: f64,
    /// Largest `omega_m h_m` of the mesh subcycles (dimensionless), `omega_m` the mesh mode;
    /// default 0.7, 9 subcycles per 1 ms substep for the reference gear. Symplectic Euler is
    /// stable below 2 and its phase error `(omega h)^2 / 24` is 2 % at 0.7. Measured against
    /// 0.5: the validation rows moved by at most 0.5 %, the load-reversal rows by under 1e-4,
    /// and the gear's cost fell by a third; at 1.0 the rows degraded (`docs/gears.md`, "Cost in
    /// the prototype", change 4).
    pub mesh_omega_h: f64,
    /// Upper bound of the string substep h (s) where the flexible mast and a compliant mesh are
    /// both in the run; default 0.5 ms. The string world moves the rack once per string substep
    /// (the gear subsystem evaluates its acceleration at every mesh subcycle,
    /// `gear_drive::RackMotion`), and with the derrick moving the rack the full tripping case was
    /// not converged at 1 ms (measured with 000 §2.1's single-degree-of-freedom derrick, before
    /// the mast): halving the step moved its peak BHA acceleration by 0.9 % and its time to steady
    /// velocity by 0.8 %, where from 0.5 ms to 0.25 ms they moved by 0.014 % and 0.038 %, under a
    /// tenth of the 1 % their attribution rows compare them at (`tests/multirate.rs`, which the
    /// mast passes at this bound; `docs/prototype.md`, "Convergence of the multirate stepping").
    pub derrick_mesh_max_substep: f64,
    /// Penetration at which the IMPACT law `F = k d^e` is linearised to estimate the largest
    /// mesh stiffness, `2 k e d^(e-1)` for two tooth pairs (m); default 10 um, the order of the
    /// static tooth deflection under the reference loads (`docs/gears.md`). It sets only the
    /// subcycle count (through [`Settings::mesh_omega_h`]); for `e = 1` it does not enter.
    pub mesh_linearisation_depth: f64,
    /// When `tooth_contact` queries its tooth pairs again (`gear::CacheLimits`); default after
    /// 2 mm of roll (a thirty-seventh of the base pitch; between queries every pair follows in
    /// closed form, so the limit bounds only which pairs are kept, not the loads) or 0.1 mm of
    /// flank approach, a fifth of the normal backlash (a flank change queries about five times
    /// on its way through the backlash). Measured at n = 300: roll limits of 0.5, 1 and 2 mm
    /// gave 2.5, 2.2 and 2.0 times the rigid wall time (`docs/gears.md`, "Cost in the
    /// prototype", change 2).
    pub pair_cache: CacheLimits,
    /// How far inside the guide's `<limit>` the carriage starts, from the stop the operation
    /// moves away from (m); default 1 cm. The mesh deflects and the backlash lets the carriage
    /// settle below its start by up to a millimetre (`docs/gears.md`, reference backlash 0.5 mm),
    /// which a start on the stop would turn into contact with it.
    pub stop_clearance: f64,
    /// Fixed-point passes of a preloaded pinion's start angle (`gear_drive`); default 3. The
    /// mesh is nearly invariant in `s - r theta`, so three passes leave under a nanometre of
    /// travel error (`docs/gears.md`, "In the prototype").
    pub preload_passes: usize,
    /// Which integrator carries the gear subsystem of a compliant coupling; default the rapier
    /// rig. The planar rig integrates the same equations in reduced coordinates: the `gear_rig`
    /// validation case runs both (`docs/gears.md`, "In the prototype").
    pub gear_rig: GearRig,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            substep: None,
            max_substep: 1e-3,
            mesh_omega_h: 0.7,
            derrick_mesh_max_substep: 5e-4,
            mesh_linearisation_depth: 1e-5,
            pair_cache: CacheLimits {
                roll: 2.0e-3,
                approach: 0.1e-3,
            },
            stop_clearance: 0.01,
            preload_passes: 3,
            gear_rig: GearRig::Rapier,
        }
    }
}

impl Settings {
    /// Substep from the highest natural frequency of the lumped chain (`docs/prototype.md`,
    /// "Numerics"). Its highest mode (neighbours in antiphase) obeys
    /// `x'' + beta x' + omega_max^2 x = 0` with `omega_max^2 = 4 k_e/m_e` and
    /// `beta = 4 c_e/m_e`. Symplectic Euler (rapier's integrator) on it is stable for
    /// `(omega h)^2 + 2 beta h < 4` (the Jury conditions of
    /// `l^2 - (2 - beta h - omega^2 h^2) l + 1 - beta h`);
    /// `h = min(max_substep, 1/omega_max, 1/beta)` keeps it below 3. The torsional chain has
    /// the same form with `omega_t,max = 2 sqrt(k_t/J_e)` and `beta_t = 4 c_t/J_e`; for steel
    /// (`sqrt(G/rho)` = 3184 m/s against the axial `sqrt(EA/w)` = 4580 m/s) it is the slower
    /// one and never sets `h`, but it is in the minimum for any other data.
    ///
    /// ```
    /// use rackdrill::prototype::settings::Settings;
    /// use rackdrill::prototype::string::StringElements;
    /// use rackdrill::prototype::urdf_gen::reference_drillstring;
    /// let settings = Settings::default();
    /// let h = |n| settings.substep_for(&StringElements::of(&reference_drillstring(n)), 0.0);
    /// assert_eq!(h(300), 1e-3);
    /// // n = 1000: omega_max = 2 sqrt(k_e / m_e) = 3053 rad/s (`docs/prototype.md`).
    /// assert!((h(1000) - 3.28e-4).abs() < 1e-6);
    /// ```
    ///
    /// It reads only the elements' shared constants, so the run-size guards (`crate::budget`)
    /// call it without building the nodes; a [`StringElements`] passes as its constants.
    pub fn substep_for(&self, elements: &ElementConstants, element_damping: f64) -> f64 {
        let me = elements.element_mass;
        let omega_max = 2.0 * (elements.element_stiffness / me).sqrt();
        let beta = 4.0 * element_damping / me;
        let je = elements.element_polar_inertia;
        let omega_t_max = 2.0 * (elements.element_torsional_stiffness / je).sqrt();
        let beta_t = 4.0 * element_torsional_damping(elements, element_damping) / je;
        [omega_max, beta, omega_t_max, beta_t]
            .into_iter()
            .fold(self.max_substep, |h, rate| h.min(1.0 / rate))
    }

    /// The string substep h (s): [`Settings::substep`] if set, else the rule
    /// [`Settings::substep_for`].
    pub fn string_substep(&self, elements: &StringElements, element_damping: f64) -> f64 {
        self.substep
            .unwrap_or_else(|| self.substep_for(elements, element_damping))
    }
}
