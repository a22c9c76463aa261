//! Energy test (issue 3 item 5): the undamped, unforced string released from rest under
//! gravity keeps work of gravity = kinetic + elastic energy within 0.5 % over 10 fundamental
//! periods.

use rackdrill::prototype::lumped_chain::fundamental_mode;
use rackdrill::prototype::model::{Drive, Operation, Prototype, PrototypeParams, Start};
use rackdrill::prototype::torsion::TorsionParams;
use rackdrill::prototype::urdf_gen::{RigParams, StringParams};

fn released_string(n: usize) -> PrototypeParams {
    PrototypeParams {
        rig: RigParams::reference(),
        string: StringParams::reference(n),
        element_damping: 0.0,
        mud: None,
        drive: Drive::Prescribed,
        operation: Operation::Hold,
        gravity: 9.81,
        substep: None,
        start: Start::Unstretched,
        gear: None,
        torsion: TorsionParams::default(),
    }
}

/// The balance is checked at every substep against the largest work of gravity in the run
/// (it starts at zero, so a pointwise ratio is undefined at release). Symplectic Euler keeps a
/// shadow energy within O(omega h) of the true one for each mode; with omega_max h <= 1 and
/// little energy in the top modes the measured drift is far below the 0.5 % the issue demands.
#[test]
fn released_string_conserves_energy_over_ten_periods() {
    let n = 100;
    let params = released_string(n);
    let s = &params.string;
    let k = vec![s.element_stiffness(); n];
    let mut m: Vec<f64> = (1..=n).map(|i| s.node_mass(i)).collect();
    m[n - 1] += s.bha_mass;
    let (omega, _) = fundamental_mode(&k, &m);
    let period = 2.0 * std::f64::consts::PI / omega;
    let mut p = Prototype::new(params).unwrap();
    let steps = (10.0 * period / p.substep).ceil() as usize;
    let (mut worst, mut w_max) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        p.step().unwrap();
        let e = p.energy();
        worst = worst.max((e.gravity_work - e.kinetic - e.elastic).abs());
        w_max = w_max.max(e.gravity_work);
    }
    // Released from rest the BHA swings to twice its static stretch: W_max ~ 2 x static work.
    assert!(w_max > 0.0);
    assert!(
        worst <= 0.005 * w_max,
        "energy error {worst} J of {w_max} J"
    );
    println!("energy error {:.3e} of max work of gravity", worst / w_max);
}
