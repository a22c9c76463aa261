//! The immutable 3D string (after MuJoCo's `mjModel`): segments with their mass, inertia and
//! contact constants, the beam elements between them, the hook, the borehole, the time step
//! and the start configuration, built once from a survey path and a string file.
//!
//! Elements (`docs/string3d.md`, "Formulation"): each section is cut into equal rigid
//! segments; neighbours are joined at their facing end points by an element with the
//! stiffnesses of the two half segments in series, `k = 1 / (h_a / 2X_a + h_b / 2X_b)` for
//! `X` = `EA` (axial), `kappa G A` (shear), `EI` (bending), `GJ` (torsion). The top segment is
//! joined to the hook by its upper half alone. The segment's inertia is that of a tube of the
//! section's linear mass (tool joints included, as the string file gives it).

use rapier3d_f64::glamx::{DQuat, DVec3};

use super::borehole::Borehole;
use super::settings::Settings;
use crate::well::WellError;
use crate::well::min_curvature::WellPath;
use crate::well::string::{DrillString, PlacedSection, Section};

/// Poisson's ratio of steel (labelled assumption, the handbook value 0.3), for `G = E/(2(1+nu))`.
pub const POISSON: f64 = 0.3;

/// Timoshenko shear coefficient of a hollow circular section, Cowper (1966, "The shear
/// coefficient in Timoshenko's beam theory", J. Appl. Mech. 33, 335-340, Table 1):
/// `kappa = 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2)`, `m = id/od`.
pub fn shear_coefficient(od: f64, id: f64, nu: f64) -> f64 {
    let m2 = (id / od).powi(2);
    let a = (1.0 + m2).powi(2);
    6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
}

/// One rigid segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Length `h` (m).
    pub length: f64,
    /// Mass (kg), the section's linear mass times `h`.
    pub mass: f64,
    /// Moment of inertia about its axis (kg m^2): `m (r_o^2 + r_i^2) / 2`.
    pub inertia_polar: f64,
    /// Moment of inertia about a transverse axis through its centre (kg m^2):
    /// `m h^2 / 12 + m (r_o^2 + r_i^2) / 4`.
    pub inertia_transverse: f64,
    /// Buoyed weight `beta m g h` (N), applied at the centre (effective tension).
    pub weight: f64,
    /// Contact radius at its end points: the tool-joint radius (m).
    pub contact_radius: f64,
    /// Index of its string section (bit first, as [`DrillString::place`]).
    pub section: usize,
    /// Measured depth of its top at the layout (m).
    pub top_md: f64,
    /// Penalty stiffness of each of its two contact points (N/m).
    pub contact_stiffness: f64,
    /// Damping of each contact point (N s/m).
    pub contact_damping: f64,
}

/// The beam element at the top of segment `k` (joining segment `k - 1`, or the hook for
/// `k = 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Axial, shear, bending and torsional stiffness (N/m, N/m, N m/rad, N m/rad).
    pub stiffness: [f64; 4],
    /// Their Kelvin-Voigt damping (N s/m, N s/m, N m s/rad, N m s/rad).
    pub damping: [f64; 4],
}

/// The 3D string in its borehole.
#[derive(Debug, Clone)]
pub struct String3dModel {
    /// The hole.
    pub borehole: Borehole,
    /// Segments from the surface down.
    pub segments: Vec<Segment>,
    /// `joints[k]` sits at the top of `segments[k]`.
    pub joints: Vec<Joint>,
    /// The string sections, bit first.
    pub sections: Vec<PlacedSection>,
    /// Friction coefficient (-).
    pub mu: f64,
    /// Time step (s).
    pub step: f64,
    /// Numerical settings.
    pub settings: Settings,
    /// Hook (top connection) point at the surface, the hole tangent there, and its frame at
    /// rest (body `z` along the tangent).
    pub hook: (DVec3, DVec3, DQuat),
    /// Start configuration: each segment's centre and orientation (body `z` down the string).
    pub start: Vec<(DVec3, DQuat)>,
    /// Start md of each segment's top and bottom contact points (2 per segment).
    pub start_md: Vec<f64>,
    /// Axial and torsional fundamental periods of the fixed-free string, `4 sum h/c` (s).
    pub periods: (f64, f64),
}

/// One section's cross-section constants.
struct CrossSection {
    ea: f64,
    ga: f64,
    ei: f64,
    gj: f64,
    linear_mass: f64,
    /// `r_o^2 + r_i^2` (m^2).
    radii_sq: f64,
}

impl CrossSection {
    /// The constants of section `s` of steel with Young's modulus `e`.
    fn of(s: &Section, e: f64) -> Self {
        let g = e / (2.0 * (1.0 + POISSON));
        let area = std::f64::consts::PI * (s.od * s.od - s.id * s.id) / 4.0;
        let i = std::f64::consts::PI * (s.od.powi(4) - s.id.powi(4)) / 64.0;
        CrossSection {
            ea: e * area,
            ga: shear_coefficient(s.od, s.id, POISSON) * g * area,
            ei: e * i,
            gj: g * 2.0 * i,
            linear_mass: s.linear_mass,
            radii_sq: 0.25 * (s.od * s.od + s.id * s.id),
        }
    }

    /// The axial `sqrt(EA/m')`, torsional `sqrt(GJ/J')` and shear-rocking `sqrt(12 kappa G A /
    /// m')` speeds (m/s), `m'` the linear mass and `J' = m' (r_o^2 + r_i^2) / 2`.
    fn speeds(&self) -> WaveSpeeds {
        let jp = 0.5 * self.linear_mass * self.radii_sq;
        WaveSpeeds {
            axial: (self.ea / self.linear_mass).sqrt(),
            torsional: (self.gj / jp).sqrt(),
            shear: (12.0 * self.ga / self.linear_mass).sqrt(),
        }
    }
}

/// The speeds that set a section's element modes and its fundamental periods (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveSpeeds {
    /// Axial wave speed `c = sqrt(EA/m')`.
    pub axial: f64,
    /// Torsional wave speed `c_t = sqrt(GJ/J')`.
    pub torsional: f64,
    /// Shear-rocking speed `sqrt(12 kappa G A / m')`: the rocking mode of a segment of length
    /// `h` on its shear springs is this over `h`.
    pub shear: f64,
}

impl WaveSpeeds {
    /// The speeds of string section `s` of steel with Young's modulus `e` (Pa).
    pub fn of(s: &Section, e: f64) -> Self {
        CrossSection::of(s, e).speeds()
    }

    /// The highest element mode of a segment of length `h` (rad/s): the axial `2 c / h`, the
    /// torsional `2 c_t / h` and the shear rocking (`docs/string3d.md`, "Time step").
    pub fn element_omega(&self, h: f64) -> f64 {
        (2.0 * self.axial).max(2.0 * self.torsional).max(self.shear) / h
    }
}

/// The number of equal segments a section `length` metres long is cut into: the fewest no
/// longer than `segment_length` (`docs/string3d.md`, "Formulation").
pub fn section_segments(length: f64, segment_length: f64) -> usize {
    section_segment_count(length, segment_length) as usize
}

/// [`section_segments`] as a float, for any `segment_length` (the run-size guards,
/// `crate::budget`, count segments that would not fit in a `usize`'s worth of memory).
pub fn section_segment_count(length: f64, segment_length: f64) -> f64 {
    (length / segment_length - 1e-9).ceil().max(1.0)
}

/// The rocking mode of a segment on its two wall contacts, `sqrt(6 k_c / m)` with
/// `k_c = k_w h / 2` and `m = m' h` (rad/s): `sqrt(3 k_w / m')`, the same for every segment
/// length (`docs/string3d.md`, "Time step").
pub fn wall_omega(contact_stiffness: f64, linear_mass: f64) -> f64 {
    (3.0 * contact_stiffness / linear_mass).sqrt()
}

impl String3dModel {
    /// Builds the model from a survey path, a string file and a friction coefficient. Errors
    /// (exit code 2): the string does not fit the survey ([`DrillString::place`]), a
    /// non-positive `settings.segment_length` (`--segment-length`), or a segment whose chord
    /// leaves the hole's curvature by more than its pipe body's clearance.
    pub fn new(
        path: &WellPath,
        string: &DrillString,
        mu: f64,
        settings: Settings,
    ) -> Result<Self, WellError> {
        let seg_len = settings.segment_length;
        if !(seg_len.is_finite() && seg_len > 0.0) {
            return Err(WellError::Mismatch(format!(
                "--segment-length {seg_len}: must be a positive length (m)"
            )));
        }
        let sections = string.place(path.total_md())?;
        let borehole = Borehole::new(path, string.hole.diameter);
        let e = string.pipe.youngs_modulus;
        let cross: Vec<CrossSection> = string
            .section
            .iter()
            .map(|s| CrossSection::of(s, e))
            .collect();
        // Segments from the surface down: the sections top first.
        let mut segments = Vec::new();
        let mut k = 0;
        for (si, s) in sections.iter().enumerate().rev() {
            let len = s.bottom_md - s.top_md;
            let n = section_segments(len, seg_len);
            let h = len / n as f64;
            let c = &cross[si];
            for j in 0..n {
                let top = s.top_md + j as f64 * h;
                let (a, _) = borehole.at(top, &mut k);
                let (m, _) = borehole.at(top + 0.5 * h, &mut k);
                let (b, _) = borehole.at(top + h, &mut k);
                let sagitta = (m - 0.5 * (a + b)).length();
                if sagitta > s.clearance {
                    return Err(WellError::Mismatch(format!(
                        "--segment-length {seg_len}: the {h:.3} m segment at md {top:.1} m leaves the hole's \
                         curvature by {:.1} mm at its middle, more than the {:.1} mm radial clearance of \
                         section `{}`; use shorter segments",
                        sagitta * 1e3,
                        s.clearance * 1e3,
                        s.name
                    )));
                }
                let mass = c.linear_mass * h;
                let inertia_polar = 0.5 * mass * c.radii_sq;
                let r_c = s.contact_radius;
                let k_c = settings.contact_stiffness * 0.5 * h;
                segments.push(Segment {
                    length: h,
                    mass,
                    inertia_polar,
                    inertia_transverse: mass * h * h / 12.0 + 0.25 * mass * c.radii_sq,
                    weight: s.weight_buoyed * h,
                    contact_radius: r_c,
                    section: si,
                    top_md: top,
                    contact_stiffness: k_c,
                    contact_damping: 2.0
                        * settings.contact_damping_ratio
                        * (k_c * 0.5 * mass).sqrt(),
                });
            }
        }
        // The highest frequency of a segment: the elements' axial 2c/h, torsional 2c_t/h and
        // the rocking of the segments on the shear springs sqrt(12 kappa G A / m')/h; the wall's
        // rocking of a segment on its two contacts sqrt(6 k_c / m) (docs/string3d.md, "Time
        // step"). The elements' grow as 1/h, the wall's does not (k_c and m both scale with h).
        let speeds = |s: &Segment| cross[s.section].speeds();
        let element_omega = |s: &Segment| speeds(s).element_omega(s.length);
        let omega_elements = segments.iter().map(element_omega).fold(0.0, f64::max);
        let omega_max = segments
            .iter()
            .map(|s| element_omega(s).max((6.0 * s.contact_stiffness / s.mass).sqrt()))
            .fold(0.0, f64::max);
        let step = settings
            .time_step
            .unwrap_or(settings.step_fraction * 2.0 / omega_max);
        let periods = segments.iter().fold((0.0, 0.0), |(a, t), s| {
            let c = speeds(s);
            (
                a + 4.0 * s.length / c.axial,
                t + 4.0 * s.length / c.torsional,
            )
        });
        let beta = 2.0 * settings.element_damping_ratio / omega_elements;
        let half = |s: &Segment| {
            let c = &cross[s.section];
            [c.ea, c.ga, c.ei, c.gj].map(|x| 0.5 * s.length / x)
        };
        let joints: Vec<Joint> = (0..segments.len())
            .map(|k| {
                let below = half(&segments[k]);
                let above = if k == 0 {
                    [0.0; 4]
                } else {
                    half(&segments[k - 1])
                };
                let stiffness = [0, 1, 2, 3].map(|i| 1.0 / (above[i] + below[i]));
                Joint {
                    stiffness,
                    damping: stiffness.map(|x| beta * x),
                }
            })
            .collect();
        let mut model = Self {
            borehole,
            segments,
            joints,
            sections,
            mu,
            step,
            settings,
            hook: (DVec3::ZERO, DVec3::Z, DQuat::IDENTITY),
            start: Vec::new(),
            start_md: Vec::new(),
            periods,
        };
        model.lay_out();
        Ok(model)
    }

    /// The start configuration: each segment the chord of the path between its end mds, the
    /// mds shifted by the static stretch of the frictionless hanging string
    /// (`T_k = sum_{j >= k} W_j u_j . z` over each joint's axial stiffness), its frame
    /// parallel-transported from the hook's (no twist between neighbours), so that the
    /// relaxation starts near equilibrium.
    fn lay_out(&mut self) {
        let mut k = 0;
        let (p0, t0) = self.borehole.at(0.0, &mut k);
        let q0 = DQuat::from_rotation_arc(DVec3::Z, t0);
        self.hook = (p0, t0, q0);
        let n = self.segments.len();
        let chord = |m: &Self, top: f64, h: f64, k: &mut usize| {
            let (a, _) = m.borehole.at(top, k);
            let (b, _) = m.borehole.at(top + h, k);
            (a, b)
        };
        let mut tension = vec![0.0; n];
        let mut below = 0.0;
        for i in (0..n).rev() {
            let s = &self.segments[i];
            let (a, b) = chord(self, s.top_md, s.length, &mut k);
            below += s.weight * (b - a).normalize().z;
            tension[i] = below;
        }
        let (mut shift, mut u_prev, mut q_prev) = (0.0, t0, q0);
        self.start.clear();
        self.start_md.clear();
        for i in 0..n {
            shift += tension[i] / self.joints[i].stiffness[0];
            let s = &self.segments[i];
            let top = s.top_md + shift;
            let (a, b) = chord(self, top, s.length, &mut k);
            let u = (b - a).normalize();
            let q = (DQuat::from_rotation_arc(u_prev, u) * q_prev).normalize();
            self.start.push((0.5 * (a + b), q));
            self.start_md.extend([top, top + s.length]);
            (u_prev, q_prev) = (u, q);
        }
    }

    /// Total string length (m).
    pub fn length(&self) -> f64 {
        self.segments.iter().map(|s| s.length).sum()
    }

    /// Buoyed weight of the whole string (N).
    pub fn buoyed_weight(&self) -> f64 {
        self.segments.iter().map(|s| s.weight).sum()
    }
}
