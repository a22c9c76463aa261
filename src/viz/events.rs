//! Events of a finished run, read from its record (`docs/architecture.md`, "Sinks"): what the sink logs as
//! `TextLog` entries under `events`. Pure functions of the record, so they are tested without
//! Rerun.

use crate::results::RunOutput;
use crate::results::signal::{loaded_sign_change_indices, peak_abs};

/// One event: time (s), level (`INFO`, `WARN`), text.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Simulated time (s).
    pub time: f64,
    /// Rerun text-log level.
    pub level: &'static str,
    /// What happened.
    pub text: String,
}

/// The events of a run:
/// - the motors saturating and recovering (channel `motor_saturated`);
/// - the carriage reaching and leaving its stops, the `carriage_guide` `<limit>` (channel
///   `carriage_stop_force`: nonzero on a stop, down on the upper one, up on the lower one);
/// - every change of the loaded flank of pinion k (channels `mesh_force_k`, outside 1 % of the
///   largest mesh force of any pinion, as [`crate::results::metrics::gear::record_metrics`]
///   counts them).
pub fn events(out: &RunOutput) -> Vec<Event> {
    let r = &out.record;
    let mut ev = Vec::new();
    if let Some(sat) = r.get("motor_saturated") {
        let mut last = 0.0;
        for (&t, &s) in r.time.iter().zip(sat) {
            if s != last {
                ev.push(Event {
                    time: t,
                    level: if s > 0.0 { "WARN" } else { "INFO" },
                    text: format!(
                        "{}: motors {} their torque limit",
                        out.model,
                        if s > 0.0 { "reach" } else { "leave" }
                    ),
                });
            }
            last = s;
        }
    }
    if let Some(stop) = r.get("carriage_stop_force") {
        let mut on = false;
        for (&t, &f) in r.time.iter().zip(stop) {
            if (f != 0.0) != on {
                on = f != 0.0;
                let which = if f < 0.0 { "upper" } else { "lower" };
                ev.push(Event {
                    time: t,
                    level: if on { "WARN" } else { "INFO" },
                    text: if on {
                        format!(
                            "{}: the carriage reaches its {which} stop (carriage_guide <limit>), {f:.0} N",
                            out.model
                        )
                    } else {
                        format!("{}: the carriage leaves its stop", out.model)
                    },
                });
            }
        }
    }
    let forces: Vec<(usize, &[f64])> = (1..)
        .map_while(|k| r.get(&format!("mesh_force_{k}")).map(|f| (k, f)))
        .collect();
    let largest = forces.iter().map(|(_, f)| peak_abs(f)).fold(0.0, f64::max);
    let band = 0.01 * largest;
    for (k, f) in forces {
        for i in loaded_sign_change_indices(f, band) {
            let x = f[i];
            ev.push(Event {
                time: r.time[i],
                level: "INFO",
                text: format!(
                    "{}: pinion {k} changes flank to the {} flank ({:.0} N)",
                    out.model,
                    if x > 0.0 {
                        "drive (pull)"
                    } else {
                        "coast (push)"
                    },
                    x
                ),
            });
        }
    }
    ev.sort_by(|a, b| a.time.total_cmp(&b.time));
    ev
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::MetricSet;
    use crate::results::Record;

    fn run(channels: &[(&str, &str)], rows: &[[f64; 3]]) -> RunOutput {
        let mut r = Record::new(channels);
        for row in rows {
            r.push(row[0], &row[1..]);
        }
        RunOutput::new(
            "test",
            "prototype",
            Vec::<(String, f64)>::new(),
            MetricSet::new(),
            r,
        )
    }

    /// Saturation on at 0.1 s and off at 0.3 s; pinion 1 pulls, rattles at 1 N (ignored), pushes
    /// at 0.3 s: one flank change, at the first loaded sample past zero.
    #[test]
    fn saturation_and_flank_changes() {
        let out = run(
            &[("motor_saturated", "1"), ("mesh_force_1", "N")],
            &[
                [0.0, 0.0, 1000.0],
                [0.1, 1.0, 500.0],
                [0.2, 1.0, -1.0],
                [0.3, 0.0, -800.0],
            ],
        );
        let ev = events(&out);
        let times: Vec<f64> = ev.iter().map(|e| e.time).collect();
        assert_eq!(times, [0.1, 0.3, 0.3]);
        assert!(
            ev.iter()
                .any(|e| e.text.contains("pinion 1 changes flank to the coast"))
        );
        assert_eq!(ev.iter().filter(|e| e.level == "WARN").count(), 1);
    }

    /// The carriage on its upper stop from 0.1 to 0.3 s (a downward stop force), then off it:
    /// one event each way, the first naming the upper stop and the force.
    #[test]
    fn the_carriage_on_its_stop() {
        let out = run(
            &[("carriage_stop_force", "N"), ("motor_saturated", "1")],
            &[
                [0.0, 0.0, 0.0],
                [0.1, -5.0e5, 0.0],
                [0.2, -4.9e5, 0.0],
                [0.3, 0.0, 0.0],
            ],
        );
        let ev = events(&out);
        let times: Vec<f64> = ev.iter().map(|e| e.time).collect();
        assert_eq!(times, [0.1, 0.3]);
        assert!(ev[0].text.contains("upper stop") && ev[0].text.contains("-500000 N"));
        assert_eq!(ev[0].level, "WARN");
        assert!(ev[1].text.contains("leaves its stop"));
    }
}
