//! Rig metrics of the seed `000_…` models: tripping (2.2, Table 3), drilling start (2.3) and
//! force control (Discussion), from the channels every rig model writes.

use super::{Metric, MetricSet, channel};
use crate::results::record::Record;
use crate::results::signal::{
    NotSteady, decay_time_constant, frequency_fft, loaded_sign_changes, peak_abs, steady_slope,
    steady_value, time_to_steady,
};

/// Tripping metrics (000 Table 3; definitions in [`crate::results::signal`]): on the BHA coordinate, from channels `bha_accel`,
/// `bha_velocity`, `bha_position`, `top_drive_position` and `hook_load`, for hoisting speed
/// `v_hoist` reached at `t_ramp`.
pub fn tripping(r: &Record, v_hoist: f64, t_ramp: f64) -> MetricSet {
    let t = &r.time;
    let acc = channel(r, "bha_accel");
    let stretch: Vec<f64> = channel(r, "top_drive_position")
        .iter()
        .zip(channel(r, "bha_position"))
        .map(|(top, bha)| top - bha)
        .collect();
    let t_end = t.last().copied().unwrap_or(0.0);
    vec![
        ("bha_peak_accel", Metric::of(peak_abs(acc), "m/s^2")),
        (
            "time_to_steady_velocity",
            // The decay envelope of v - v_hoist after the ramp crossing the 2 % band, or the
            // first entry into the band if later ([`time_to_steady`]): continuous in the
            // parameters, where the last exit from the band jumps by half a period.
            match time_to_steady(t, channel(r, "bha_velocity"), v_hoist, 0.02, t_ramp) {
                Ok(value) => Metric::of(value, "s"),
                Err(why) => Metric::maybe(None, "s", || match why {
                    NotSteady::NeverInBand => format!(
                        "the BHA velocity never comes within 2 % of {v_hoist} m/s in the run ({t_end} s)"
                    ),
                    NotSteady::NoRecordAfterRamp => format!(
                        "fewer than 8 samples after the ramp ({t_ramp} s) in the run ({t_end} s)"
                    ),
                    NotSteady::NotDecaying(rate) => format!(
                        "the envelope of the BHA velocity's oscillation about {v_hoist} m/s does not decay \
                         (fitted rate {rate:+.3e} 1/s)"
                    ),
                }),
            },
        ),
        (
            "steady_hook_load",
            Metric::maybe(steady_value(t, channel(r, "hook_load"), 0.2), "N", || {
                "empty run".into()
            }),
        ),
        (
            "oscillation_frequency",
            // The string's oscillation (000 Table 3: `sqrt(k_eq / m_eq) / 2 pi`, the BHA on the
            // string's spring) is the string's stretch, the top drive's position less the BHA's.
            // The BHA's acceleration alone also carries the top's motion: on the motors'
            // velocity loop the top drifts slowly after the ramp (the loop's double pole at
            // -K_v/2), the largest peak of a short run's spectrum, and with tooth contact it
            // rings on the mesh (tens of Hz), which an acceleration weights by `omega^2`; both
            // leave the stretch. The FFT peak, not the zero crossings: tooth contact adds the
            // tooth-passing ripple (v / p = 6.4 Hz at 0.5 m/s), which multiplies the zero
            // crossings of a decaying first mode but leaves its spectral peak in place.
            Metric::maybe(frequency_fft(t, &stretch, t_ramp), "Hz", || {
                "no spectral peak of the string's stretch after the ramp".into()
            }),
        ),
    ]
}

/// Drilling metrics (000 §2.3): on the bit, from channels `bit_accel`, `bit_position` and
/// `bit_displacement` (z, relative to the top drive). The steady ROP is the least-squares
/// slope of the bit position over the last 20 % ([`steady_slope`]).
pub fn drilling(r: &Record) -> MetricSet {
    let t = &r.time;
    let z = channel(r, "bit_displacement");
    let z_ss = steady_value(t, z, 0.2);
    let tau = z_ss.and_then(|zs| decay_time_constant(t, z, zs, 0.0, 1e-3));
    vec![
        (
            "bit_peak_accel",
            Metric::of(peak_abs(channel(r, "bit_accel")), "m/s^2"),
        ),
        (
            "decay_time_constant",
            Metric::maybe(tau, "s", || {
                "fewer than three decaying extrema of z - z_ss (overdamped or too short a run)"
                    .into()
            }),
        ),
        (
            "steady_rop",
            Metric::maybe(
                steady_slope(t, channel(r, "bit_position"), 0.2),
                "m/s",
                || "empty run".into(),
            ),
        ),
        (
            "steady_bit_displacement",
            Metric::maybe(z_ss, "m", || "empty run".into()),
        ),
    ]
}

/// The steady force in the pipe at its top (N, tension positive, negative in compression): the
/// mean of channel `pipe_top_tension` (the tension of the first pipe element) over the steady
/// window, the last 20 % of the run ([`steady_value`]). In steady drilling it is the statics of
/// the string below that element (000 §2.3: "the drillstring is in compression at the top" when
/// the rig pushes): its buoyed weight minus the WOB minus the drag of the lowering.
pub fn pipe_top_tension_steady(r: &Record) -> (&'static str, Metric) {
    (
        "pipe_top_tension_steady",
        Metric::maybe(
            steady_value(&r.time, channel(r, "pipe_top_tension"), 0.2),
            "N",
            || "empty run".into(),
        ),
    )
}

/// The largest force of the carriage's stops on it (N), from channel `carriage_stop_force` (the
/// guide joint's `<limit>`, an inelastic one-sided stop): 0 in a run that never reaches them.
pub fn carriage_stop_force_max(r: &Record) -> (&'static str, Metric) {
    (
        "carriage_stop_force_max",
        Metric::of(peak_abs(channel(r, "carriage_stop_force")), "N"),
    )
}

/// Force-control metrics (000 "Discussion"), from channel `mesh_force_per_pinion` (the mean over the
/// engaged pinions, up positive): the largest pull and push per pinion and the load reversals
/// (sign changes outside a band of 1 % of the largest force,
/// [`loaded_sign_changes`]).
pub fn force_control(r: &Record) -> MetricSet {
    let f = channel(r, "mesh_force_per_pinion");
    let pull = f.iter().copied().fold(0.0, f64::max);
    let push = f.iter().copied().fold(0.0, f64::min);
    vec![
        ("mesh_force_pull_max", Metric::of(pull, "N")),
        ("mesh_force_push_max", Metric::of(-push, "N")),
        (
            "load_reversals",
            Metric::of(loaded_sign_changes(f, 0.01 * peak_abs(f)) as f64, "1"),
        ),
    ]
}
