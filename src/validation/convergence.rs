//! Convergence of the n-element chain to the continuum bar with an end mass (`docs/validation.md`).
//!
//! The clamped fundamental of the chain (`Chain::clamped_fundamental`) for n = 1, 2, 4, ..., 512
//! against `beta tan(beta) = m_pipe / m_b`, `omega = beta c / L`
//! ([`crate::analytical::continuum`]); observed order `log2(e_n / e_2n)`, about 2 for linear
//! elements.

use std::f64::consts::PI;

use super::report::{Comparison, Row};
use crate::analytical::chain::{Chain, ChainParams};
use crate::analytical::continuum;
use crate::scenario::{MassModel, Scenario, StringProperties};

/// Upper bound on the relative frequency error of the clamped chain of `n` consistent linear
/// elements against the continuum (the tolerance of the n = 512 row), from the Rayleigh-Ritz
/// property of consistent elements: the chain's `lambda_h = omega_h^2` is the minimum of the
/// Rayleigh quotient over the element space, so `lambda <= lambda_h <= R(I_h u)`, `I_h u` the
/// nodal interpolant of the continuum mode `u = sin(kappa x)`, `kappa = beta / L`. With
/// `e = u - I_h u` (zero at the nodes, so `a(I_h u, e) = 0` in 1D and `a(u, e) = lambda m(u, e)`),
/// `R(I_h u) - lambda = a(e, e) / m(u, u)` to leading order, and the interpolation error of a
/// linear element gives `a(e, e) = EA h^2/12 int u''^2 = lambda (kappa h)^2/12 P`, `P` the pipe's
/// part of the modal mass. So
///
/// `(f_h - f) / f <= (kappa h)^2 / 24 * P / (P + m_b sin^2 beta)`,
/// `P = m_pipe (1/2 - sin(2 beta) / (4 beta))`,
///
/// the uniform bar's `(kappa h)^2 / 24` (its consistent-mass dispersion) times the pipe's share of
/// the modal mass, the end mass adding kinetic energy but no interpolation error: 1.89e-7 at
/// n = 512 on `tripping_out.toml` (`beta` = 1.32, `P / (P + m_b sin^2 beta)` = 0.69). The
/// neglected terms are `O((kappa h)^2)` = 7e-6 of it at n = 512 and the round-off of the
/// inverse iteration's Rayleigh quotient (quadratic forms of 512 terms: about 1e-13 of
/// `lambda`, 5e-7 of the bound); the tolerance adds 1e-3 to it. In 1D the element solution is
/// the interpolant to leading order, so the bound is also the error's leading term: measured
/// 1.8887617e-7 against 1.8887625e-7. A lumped chain is not Rayleigh-Ritz (its error is negative
/// and of another size), so the bound is for consistent elements only.
pub fn error_bound(s: &Scenario, n: usize) -> f64 {
    let p = StringProperties::of(s);
    let m_b = s.drillstring.bha_mass;
    let beta = continuum::first_root(p.pipe_mass / m_b);
    let pipe_modal = p.pipe_mass * (0.5 - (2.0 * beta).sin() / (4.0 * beta));
    let kh = beta / n as f64;
    kh * kh / 24.0 * pipe_modal / (pipe_modal + m_b * beta.sin().powi(2))
}

/// Margin on [`error_bound`] for the n = 512 row's tolerance: the neglected terms are under 1e-5
/// of the bound.
pub const BOUND_MARGIN: f64 = 1.001;

/// One convergence row per n, the observed order in the remark.
pub fn rows(s: &Scenario) -> Vec<Row> {
    let p = StringProperties::of(s);
    let exact = continuum::fundamental_omega(
        p.pipe_mass,
        s.drillstring.bha_mass,
        p.wave_speed,
        s.drillstring.length,
    ) / (2.0 * PI);
    let mut prev: Option<f64> = None;
    let mut out = Vec::new();
    for k in 0..=9 {
        let n = 1usize << k;
        let mut c = ChainParams::of(s);
        c.elements = n;
        c.top_mass = 0.0;
        let f = Chain::assemble(&c).clamped_fundamental() / (2.0 * PI);
        let err = (f - exact).abs() / exact;
        let order = prev.map(|e: f64| (e / err).log2());
        prev = Some(err);
        let remark = match order {
            Some(o) => format!(
                "n = {n} {:?} elements; observed order {o:.3} (expected 2)",
                c.mass_model
            ),
            None => format!(
                "n = {n} {:?} element (the seed's model); reference: continuum bar with end mass",
                c.mass_model
            ),
        };
        // The Rayleigh-Ritz bound holds for consistent elements; a lumped chain (no shipped case
        // runs one here) keeps the order-of-magnitude bound 1e-3.
        let tol = (n == 512).then(|| match c.mass_model {
            MassModel::Consistent => BOUND_MARGIN * error_bound(s, n),
            MassModel::Lumped => 1e-3,
        });
        out.push(Row::new(
            &format!("fundamental_frequency_n{n}"),
            "Hz",
            Some(f),
            Some(exact),
            tol,
            Comparison::Convergence,
            remark,
        ));
    }
    out
}
