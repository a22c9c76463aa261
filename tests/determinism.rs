//! Determinism: the same scenario run twice gives bit-identical CSV, for the analytical chain
//! and for the full-fidelity prototype (flexible mast, motors, tooth contact through parry
//! queries and the pair cache). A user comparing two runs of a design must see only the
//! design's difference.

use std::path::Path;

use rackdrill::analytical;
use rackdrill::prototype::{self, Fidelity};
use rackdrill::results::RunOutput;
use rackdrill::scenario::Scenario;

fn scenario() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out.toml");
    let mut s = Scenario::load(&path).unwrap();
    s.drillstring.elements = 20;
    s
}

fn csv(out: &RunOutput) -> Vec<u8> {
    let mut buf = Vec::new();
    out.record.write_csv(&mut buf).unwrap();
    buf
}

#[test]
fn analytical_runs_are_bit_identical() {
    let s = scenario();
    let a = csv(&analytical::run::run(&s, 5.0).unwrap());
    let b = csv(&analytical::run::run(&s, 5.0).unwrap());
    assert!(a.len() > 1000);
    assert!(a == b, "two analytical runs differ");
}

#[test]
fn full_prototype_runs_are_bit_identical() {
    let s = scenario();
    let a = csv(&prototype::run(&s, 1.0, Fidelity::FULL).unwrap());
    let b = csv(&prototype::run(&s, 1.0, Fidelity::FULL).unwrap());
    assert!(a.len() > 1000);
    assert!(a == b, "two full-fidelity prototype runs differ");
}
