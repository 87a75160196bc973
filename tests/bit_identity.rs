//! Scenarios that use none of the fields of SPEC §10–§12 (the rival laws, references,
//! disturbances, load, the real-time controller) take the default path, and it computes the very
//! bits pinned below.
//!
//! The hashes are FNV-1a 64 over the result's JSON restricted to SPEC §6's fields (serde_json
//! writes every f64 in its shortest round-trip form, so equal hashes mean equal bits in every
//! series, metric and counter), as this file computes them on commit 2132690, whose default path
//! this one keeps. They are not results copied to pass: any change of arithmetic on the default
//! path fails here.

use sepa::robot::Mode;
use sepa::{controller::Law, Scenario};

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The scenarios pinned: every mode and both laws at the defaults, plus friction, a velocity
/// kick, tight tolerances and a short grid.
fn pinned() -> Vec<(&'static str, Scenario)> {
    let mut out = Vec::new();
    for (mname, mode) in [
        ("parallel", Mode::Parallel),
        ("redundant", Mode::Redundant),
        ("serial", Mode::Serial),
    ] {
        for law in [Law::Npd, Law::Pd] {
            let mut s = Scenario::new(mode, [1.0, 0.5]);
            s.controller = law;
            out.push((mname, s.clone()));
            s.friction = [0.3, 0.1];
            s.qdot0 = [2.0, -3.0];
            s.rtol = 1e-10;
            s.atol = 1e-12;
            s.samples = 257;
            s.t_end = 7.5;
            out.push((mname, s));
        }
    }
    out
}

fn hashes() -> Vec<u64> {
    pinned()
        .iter()
        .map(|(_, s)| fnv1a(old_fields_json(&sepa::simulate(s).unwrap()).as_bytes()))
        .collect()
}

/// The result's JSON restricted to the eleven fields of SPEC §6 (the fields of §9–§12, such as
/// `events` or `endEffector`, are left out; the object's keys come out sorted).
fn old_fields_json(r: &sepa::SimResult) -> String {
    const OLD: [&str; 11] = [
        "t", "q", "qdot", "e", "u", "omega", "lyapunov", "motors", "metrics", "torque", "stats",
    ];
    let serde_json::Value::Object(all) = serde_json::to_value(r).unwrap() else {
        panic!("a result is an object");
    };
    let kept: serde_json::Map<String, serde_json::Value> = all
        .into_iter()
        .filter(|(k, _)| OLD.contains(&k.as_str()))
        .collect();
    assert_eq!(
        kept.len(),
        OLD.len(),
        "every field of SPEC §6 is in the result"
    );
    serde_json::to_string(&kept).unwrap()
}

#[test]
fn default_path_results_are_bit_identical_to_the_pinned_ones() {
    let got = hashes();
    assert_eq!(got, OLD_HASHES.to_vec());
}

/// [`hashes`] of commit 2132690's default path, in `pinned()` order.
const OLD_HASHES: [u64; 12] = [
    0x0a35_dc6c_2f0e_9bc3,
    0x366e_5f43_6b59_0db5,
    0xcbfe_9d3b_25dc_38f7,
    0x7cbe_8b08_9059_7622,
    0xf775_6f0d_e384_4311,
    0x5e78_5680_bde3_e1b1,
    0x7dd7_883b_77d5_63fd,
    0x38f8_c714_2650_6497,
    0xae9a_fc62_faa2_a32a,
    0x7cb0_3c94_3f67_6404,
    0xe1f4_e8e2_6ba0_0c0d,
    0x9199_d1ae_27c4_f181,
];
