//! Metrics computed from any [`crate::record::Record`] channel, for every model alike.
//!
//! Definitions (issue 2, item 7):
//! - peak |a| over the run;
//! - time to steady velocity: the earliest t after which `|v - v_cmd| <= 2 % |v_cmd|` for the
//!   rest of the run (`None` if never);
//! - steady value: mean over the last 20 % of the run;
//! - oscillation frequency: from interpolated zero crossings of the mean-free signal after a
//!   start time, or from the Hann-windowed FFT peak refined by parabolic interpolation;
//! - decay time constant: least-squares fit of `ln |peak|` of successive extrema of
//!   `z - z_ss` against time (logarithmic decrement), `tau = -1 / slope`.

use serde::Serialize;

use crate::record::Record;

/// A named metric value with its unit; `value = None` with a note when it does not occur.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metric {
    /// The value, or `None` (JSON `null`).
    pub value: Option<f64>,
    /// SI unit.
    pub unit: &'static str,
    /// Why the value is missing, or a remark.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl Metric {
    /// A present value.
    pub fn of(value: f64, unit: &'static str) -> Self {
        Self {
            value: Some(value),
            unit,
            note: None,
        }
    }

    /// An optional value; `note` explains a `None`.
    pub fn maybe(value: Option<f64>, unit: &'static str, note: impl FnOnce() -> String) -> Self {
        match value {
            Some(v) if v.is_finite() => Self::of(v, unit),
            _ => Self {
                value: None,
                unit,
                note: Some(note()),
            },
        }
    }
}

/// Largest absolute value (0 for an empty signal).
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Earliest time after which `|v - v_cmd| <= tol_frac |v_cmd|` holds to the end.
pub fn time_to_steady(t: &[f64], v: &[f64], v_cmd: f64, tol_frac: f64) -> Option<f64> {
    let band = tol_frac * v_cmd.abs();
    let last_out = v.iter().rposition(|vi| (vi - v_cmd).abs() > band);
    match last_out {
        None => t.first().copied(),
        Some(k) if k + 1 < t.len() => Some(t[k + 1]),
        Some(_) => None,
    }
}

/// Mean over the final `frac` of the run (by time).
pub fn steady_value(t: &[f64], x: &[f64], frac: f64) -> Option<f64> {
    let (t0, t1) = (*t.first()?, *t.last()?);
    let from = t1 - frac * (t1 - t0);
    let tail: Vec<f64> = t
        .iter()
        .zip(x)
        .filter(|(ti, _)| **ti >= from)
        .map(|(_, xi)| *xi)
        .collect();
    (!tail.is_empty()).then(|| tail.iter().sum::<f64>() / tail.len() as f64)
}

/// Least-squares slope of `x(t)` over the final `frac` of the run: the mean rate of a
/// signal that still carries an oscillation (less biased than the tail mean of its derivative).
pub fn steady_slope(t: &[f64], x: &[f64], frac: f64) -> Option<f64> {
    let (t0, t1) = (*t.first()?, *t.last()?);
    let from = t1 - frac * (t1 - t0);
    let pts: Vec<(f64, f64)> = t
        .iter()
        .zip(x)
        .filter(|(ti, _)| **ti >= from)
        .map(|(a, b)| (*a, *b))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, mx) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - mx)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    Some(sxy / sxx)
}

/// Times of sign changes of `x - mean(x)` for `t >= t_start`, linearly interpolated.
pub fn zero_crossings(t: &[f64], x: &[f64], t_start: f64) -> Vec<f64> {
    let idx: Vec<usize> = (0..t.len()).filter(|&k| t[k] >= t_start).collect();
    if idx.len() < 2 {
        return Vec::new();
    }
    let mean = idx.iter().map(|&k| x[k]).sum::<f64>() / idx.len() as f64;
    let mut out = Vec::new();
    for w in idx.windows(2) {
        let (a, b) = (x[w[0]] - mean, x[w[1]] - mean);
        if a == 0.0 {
            out.push(t[w[0]]);
        } else if a * b < 0.0 {
            out.push(t[w[0]] + (t[w[1]] - t[w[0]]) * a / (a - b));
        }
    }
    out
}

/// Oscillation frequency (Hz) from zero crossings after `t_start`: `(N - 1) / (2 (t_N - t_1))`.
pub fn frequency_zero_crossings(t: &[f64], x: &[f64], t_start: f64) -> Option<f64> {
    let z = zero_crossings(t, x, t_start);
    if z.len() < 3 {
        return None;
    }
    Some((z.len() - 1) as f64 / (2.0 * (z[z.len() - 1] - z[0])))
}

/// Dominant frequency (Hz) of a uniformly sampled signal after `t_start`: Hann window, FFT,
/// parabolic interpolation of the log-magnitude around the largest non-DC bin.
pub fn frequency_fft(t: &[f64], x: &[f64], t_start: f64) -> Option<f64> {
    let k0 = t.iter().position(|ti| *ti >= t_start)?;
    let n = t.len() - k0;
    if n < 8 {
        return None;
    }
    let dt = (t[t.len() - 1] - t[k0]) / (n - 1) as f64;
    let mean = x[k0..].iter().sum::<f64>() / n as f64;
    let mut buf: Vec<rustfft::num_complex::Complex64> = x[k0..]
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).cos();
            rustfft::num_complex::Complex64::new((v - mean) * w, 0.0)
        })
        .collect();
    rustfft::FftPlanner::new()
        .plan_fft_forward(n)
        .process(&mut buf);
    let mags: Vec<f64> = buf[..n / 2].iter().map(|c| c.norm()).collect();
    let (kmax, _) = mags
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let delta = if kmax + 1 < mags.len() {
        let (a, b, c) = (mags[kmax - 1].ln(), mags[kmax].ln(), mags[kmax + 1].ln());
        let d = a - 2.0 * b + c;
        if d.abs() > 0.0 {
            0.5 * (a - c) / d
        } else {
            0.0
        }
    } else {
        0.0
    };
    Some((kmax as f64 + delta) / (n as f64 * dt))
}

/// Decay time constant (s) of `x - x_ss` from its successive extrema after `t_start`:
/// least-squares slope of `ln |x_k - x_ss|` against `t_k`, `tau = -1 / slope`. Peaks smaller
/// than `floor` times the first peak are ignored (they are dominated by numerical noise).
pub fn decay_time_constant(
    t: &[f64],
    x: &[f64],
    x_ss: f64,
    t_start: f64,
    floor: f64,
) -> Option<f64> {
    let mut peaks = Vec::new();
    for k in 1..t.len().saturating_sub(1) {
        if t[k] < t_start {
            continue;
        }
        let (a, b, c) = (
            (x[k - 1] - x_ss).abs(),
            (x[k] - x_ss).abs(),
            (x[k + 1] - x_ss).abs(),
        );
        if b > a && b >= c {
            peaks.push((t[k], b));
        }
    }
    let first = peaks.first()?.1;
    let pts: Vec<(f64, f64)> = peaks
        .into_iter()
        .filter(|p| p.1 > floor * first)
        .map(|(tk, p)| (tk, p.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, ml) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    let slope = sxy / sxx;
    (slope < 0.0).then(|| -1.0 / slope)
}

/// Named metrics, in report order.
pub type MetricSet = Vec<(&'static str, Metric)>;

fn channel<'a>(r: &'a Record, name: &str) -> &'a [f64] {
    r.get(name)
        .unwrap_or_else(|| panic!("record lacks channel `{name}` (a model bug)"))
}

/// Tripping metrics (issue 2): on the BHA coordinate, from channels `bha_accel`,
/// `bha_velocity` and `hook_load`, for hoisting speed `v_hoist` reached at `t_ramp`.
pub fn tripping(r: &Record, v_hoist: f64, t_ramp: f64) -> MetricSet {
    let t = &r.time;
    let acc = channel(r, "bha_accel");
    let t_end = t.last().copied().unwrap_or(0.0);
    vec![
        ("bha_peak_accel", Metric::of(peak_abs(acc), "m/s^2")),
        (
            "time_to_steady_velocity",
            Metric::maybe(
                time_to_steady(t, channel(r, "bha_velocity"), v_hoist, 0.02),
                "s",
                || {
                    format!(
                        "the BHA velocity is still outside 2 % of {v_hoist} m/s at the end of the run ({t_end} s)"
                    )
                },
            ),
        ),
        (
            "steady_hook_load",
            Metric::maybe(steady_value(t, channel(r, "hook_load"), 0.2), "N", || {
                "empty run".into()
            }),
        ),
        (
            "oscillation_frequency",
            // The FFT peak, not the zero crossings: tooth contact adds the tooth-passing ripple
            // (v / p = 6.4 Hz at 0.5 m/s), which multiplies the zero crossings of a decaying
            // first mode but leaves its spectral peak in place.
            Metric::maybe(frequency_fft(t, acc, t_ramp), "Hz", || {
                "no spectral peak of the BHA acceleration after the ramp".into()
            }),
        ),
    ]
}

/// Drilling metrics (issue 2): on the bit, from channels `bit_accel`, `bit_position` and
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

/// Force-control metrics (issue 4), from channel `mesh_force_per_pinion` (the mean over the
/// engaged pinions, up positive): the largest pull and push per pinion and the load reversals
/// (sign changes outside a band of 1 % of the largest force,
/// [`crate::gear::loads::loaded_sign_changes`]).
pub fn force_control(r: &Record) -> MetricSet {
    let f = channel(r, "mesh_force_per_pinion");
    let pull = f.iter().copied().fold(0.0, f64::max);
    let push = f.iter().copied().fold(0.0, f64::min);
    vec![
        ("mesh_force_pull_max", Metric::of(pull, "N")),
        ("mesh_force_push_max", Metric::of(-push, "N")),
        (
            "load_reversals",
            Metric::of(
                crate::gear::loads::loaded_sign_changes(f, 0.01 * peak_abs(f)) as f64,
                "1",
            ),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn grid(dt: f64, n: usize) -> Vec<f64> {
        (0..n).map(|k| k as f64 * dt).collect()
    }

    #[test]
    fn peak_of_a_sine_is_its_amplitude() {
        let t = grid(1e-3, 10_001);
        let x: Vec<f64> = t
            .iter()
            .map(|t| -3.0 * (2.0 * PI * 0.25 * t).sin())
            .collect();
        // Sampled at 1 ms, the sine's extremum at t = 1 s and 3 s is hit exactly.
        assert!((peak_abs(&x) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn time_to_steady_of_exponential_approach() {
        // v = 1 - e^{-t/2}: within 2 % once e^{-t/2} <= 0.02, t = 2 ln 50 = 7.824 s.
        let t = grid(1e-3, 20_001);
        let v: Vec<f64> = t.iter().map(|t| 1.0 - (-t / 2.0).exp()).collect();
        let ts = time_to_steady(&t, &v, 1.0, 0.02).unwrap();
        assert!((ts - 2.0 * 50f64.ln()).abs() <= 1e-3, "{ts}");
        // A signal that leaves the band at the end never settles.
        let mut w = v.clone();
        *w.last_mut().unwrap() = 0.5;
        assert_eq!(time_to_steady(&t, &w, 1.0, 0.02), None);
    }

    #[test]
    fn steady_value_is_tail_mean() {
        // x = t on [0, 10]: the last 20 % is [8, 10], mean 9.
        let t = grid(1e-3, 10_001);
        let m = steady_value(&t, &t, 0.2).unwrap();
        assert!((m - 9.0).abs() < 1e-9, "{m}");
    }

    #[test]
    fn frequencies_of_a_damped_sine() {
        // 0.37 Hz decaying sine plus offset; zero crossings of the mean-free signal keep the
        // period to within the sampling error (dt = 1 ms over 20 periods: < 1e-4 relative).
        let f = 0.37;
        let t = grid(1e-3, 60_001);
        let x: Vec<f64> = t
            .iter()
            .map(|t| 2.0 + (-t / 40.0).exp() * (2.0 * PI * f * t).sin())
            .collect();
        let fz = frequency_zero_crossings(&t, &x, 5.0).unwrap();
        assert!((fz - f).abs() / f < 2e-3, "{fz}");
        let ff = frequency_fft(&t, &x, 5.0).unwrap();
        // FFT resolution 1/55 s = 0.018 Hz; parabolic interpolation of a Hann peak is good to a
        // few per cent of a bin, i.e. < 1e-3 Hz.
        assert!((ff - f).abs() < 2e-3, "{ff}");
    }

    #[test]
    fn decay_constant_of_known_envelope() {
        // z - z_ss = e^{-t/tau} cos(w t) with tau = 7 s: peaks of |.| lie on the envelope
        // up to the phase shift of the extremum, identical for all peaks, so the fit is exact
        // to sampling error.
        let tau = 7.0;
        let t = grid(1e-3, 40_001);
        let x: Vec<f64> = t
            .iter()
            .map(|t| 5.0 + (-t / tau).exp() * (2.0 * PI * 1.3 * t).cos())
            .collect();
        let fit = decay_time_constant(&t, &x, 5.0, 0.0, 1e-6).unwrap();
        assert!((fit - tau).abs() / tau < 1e-3, "{fit}");
    }

    #[test]
    fn steady_slope_of_ramp_with_ripple() {
        // x = 0.5 t + 0.01 sin(2 pi t) over a 10 s tail: the regression slope of a sine of
        // amplitude A over a window T is at most 12 A / (w T^2) = 1.9e-4 (from
        // 12 / T^3 * int (t - t_m) A sin(w t) dt), against the true 0.5.
        let t = grid(1e-3, 50_001);
        let x: Vec<f64> = t
            .iter()
            .map(|t| 0.5 * t + 0.01 * (2.0 * PI * t).sin())
            .collect();
        let s = steady_slope(&t, &x, 0.2).unwrap();
        assert!((s - 0.5).abs() < 2e-4, "{s}");
    }

    #[test]
    fn missing_metric_has_a_note() {
        let m = Metric::maybe(None, "s", || "never settles".into());
        assert_eq!(m.value, None);
        assert_eq!(m.note.as_deref(), Some("never settles"));
        let json = serde_json::to_value(&m).unwrap();
        assert!(json["value"].is_null());
    }
}
