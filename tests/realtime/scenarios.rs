//! The scenarios the tests start from and the distance between two runs.

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::{Scenario, SimResult};

pub fn base(mode: Mode, law: Law) -> Scenario {
    Scenario {
        controller: law,
        ..Scenario::new(mode, [1.0, 0.5])
    }
}

/// The largest |Δq| over both joints and every sample.
pub fn q_distance(a: &SimResult, b: &SimResult) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..2 {
        for (x, y) in a.q[i].iter().zip(&b.q[i]) {
            d = d.max((x - y).abs());
        }
    }
    d
}
