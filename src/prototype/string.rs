//! The drillstring as the prototype discretises it: the scenario's
//! [`crate::scenario::Drillstring`] cut into `n` equal pipe elements, with the
//! element quantities derived from it once (`docs/prototype.md`, "Reference rig";
//! `docs/urdf.md` for the lumping).

use std::f64::consts::{FRAC_PI_4, PI};

use crate::scenario::Drillstring;

/// Element quantities of a drillstring in `n` elements, derived once
/// ([`StringElements::of`]). Pipe mass is lumped at the element ends (`m_e/2` per end), the
/// lumped mass model of the analytical n-element chain (000 §2.2 generalised,
/// `docs/models.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct StringElements {
    /// Number of pipe elements n (>= 1).
    pub elements: usize,
    /// The constants every element shares (also reachable as fields of `self`, through
    /// `Deref`: `e.element_stiffness`).
    pub constants: ElementConstants,
    /// Inner diameter of the BHA as a hollow steel cylinder of its mass, length and OD,
    /// `ID^2 = OD^2 - 4 m_b / (pi rho L_b)` (m); the scenario has no BHA ID, and its validation
    /// already requires that the BHA's steel fits in its OD.
    pub bha_id: f64,
    /// Lumped pipe mass of each node 0..=n (kg): `m_e/2` per adjacent element, plus the
    /// scenario's `top_lump_mass` `m_p1` at node 0.
    node_mass: Vec<f64>,
}

impl StringElements {
    /// Derives the element quantities of `d` (its `mass_model` does not enter: rigid bodies
    /// carry lumped masses, `docs/prototype.md`).
    ///
    /// ```
    /// use rackdrill::prototype::string::StringElements;
    /// use rackdrill::prototype::urdf_gen::reference_drillstring;
    /// let e = StringElements::of(&reference_drillstring(10));
    /// // k_e = E A / dl: 207 GPa x 3.405e-3 m^2 / 300 m = 2.35e6 N/m (`docs/prototype.md`).
    /// assert!((e.element_stiffness / 2.35e6 - 1.0).abs() < 1e-3);
    /// // The pipe mass is all in the nodes: w L = 100.8 t.
    /// let total: f64 = (0..=10).map(|k| e.node_mass(k)).sum();
    /// assert!((total - 33.6 * 3000.0).abs() < 1e-9);
    /// ```
    pub fn of(d: &Drillstring) -> Self {
        let n = d.elements;
        let c = ElementConstants::of(d);
        let steel = 4.0 * d.bha_mass / (PI * d.density * d.bha_length);
        let node_mass = (0..=n)
            .map(|k| {
                let ends = usize::from(k > 0) + usize::from(k < n);
                0.5 * c.element_mass * ends as f64 + if k == 0 { d.top_lump_mass } else { 0.0 }
            })
            .collect();
        Self {
            elements: n,
            constants: c,
            bha_id: (d.bha_od.powi(2) - steel).max(0.0).sqrt(),
            node_mass,
        }
    }

    /// Lumped pipe mass of node k (0..=n) (kg).
    pub fn node_mass(&self, k: usize) -> f64 {
        self.node_mass[k]
    }

    /// Lumped length of node k (m): `dl/2` at the ends, `dl` inside (000 §2.2, the lumped
    /// `C_p` per node and the nodes' polar inertia `rho J_p l_k`).
    pub fn lumped_length(&self, k: usize) -> f64 {
        if k == 0 || k == self.elements {
            self.element_length / 2.0
        } else {
            self.element_length
        }
    }
}

/// The constants every one of the `n` equal elements shares, in O(1) whatever `n` (the
/// run-size guards of `crate::budget` read the substep from them without building the nodes;
/// `docs/scenario.md`, "Run-size guards").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementConstants {
    /// Element length `dl = L / n` (m).
    pub element_length: f64,
    /// Pipe body cross-section `A = pi/4 (OD^2 - ID^2)` (m^2).
    pub area: f64,
    /// Element axial stiffness `k_e = E A / dl` (N/m), the bar element of 000 §2.2.
    pub element_stiffness: f64,
    /// Element mass `m_e = w dl`, tool joints included (kg).
    pub element_mass: f64,
    /// Polar moment of area of the pipe body `J_p = pi/32 (OD^4 - ID^4)` (m^4).
    pub polar_moment: f64,
    /// Element torsional stiffness `k_t = G J_p / dl` (N m/rad): Saint-Venant torsion of a
    /// circular tube (uniform shear flow, plane sections stay plane).
    pub element_torsional_stiffness: f64,
    /// Polar inertia of the pipe body per element `J_e = rho J_p dl` (kg m^2). The tool joints
    /// count in the axial mass `w` but not here: the torsional wave speed is then the pipe's
    /// `c_t = sqrt(G / rho)` (the usual drillstring torsion model, `docs/prototype.md`).
    pub element_polar_inertia: f64,
}

/// A string's elements read as their shared constants (`e.element_stiffness`): the constants
/// are one struct so that the run-size guards can derive them without building the nodes.
impl std::ops::Deref for StringElements {
    type Target = ElementConstants;

    fn deref(&self) -> &ElementConstants {
        &self.constants
    }
}

impl ElementConstants {
    /// The element constants of `d` in `d.elements` elements.
    pub fn of(d: &Drillstring) -> Self {
        let element_length = d.length / d.elements as f64;
        let area = FRAC_PI_4 * (d.pipe_od.powi(2) - d.pipe_id.powi(2));
        let polar_moment = PI / 32.0 * (d.pipe_od.powi(4) - d.pipe_id.powi(4));
        Self {
            element_length,
            area,
            element_stiffness: d.elastic_modulus * area / element_length,
            element_mass: d.linear_mass * element_length,
            polar_moment,
            element_torsional_stiffness: d.shear_modulus * polar_moment / element_length,
            element_polar_inertia: d.density * polar_moment * element_length,
        }
    }
}
