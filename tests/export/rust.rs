//! The Rust module: every case reproduces its golden torques in one no_std crate.

use crate::cases::{cases, engineers_scenario, Case, TOLERANCE};
use crate::harness::{assert_within, docs_block, errors, run, scratch, write_cases};
use sepa::export::{self, Lang};
use std::path::Path;
use std::process::Command;

/// The no_std crate: each case's module under `#[path]`, and `max_error(case, rows, by_step)`.
fn nostd_crate(dir: &Path, cases: &[Case]) {
    let mut lib = String::from(
        "//! Every exported controller of tests/export, in one no_std crate.\n#![no_std]\n\n",
    );
    for n in 0..cases.len() {
        lib.push_str(&format!(
            "#[path = \"../cases/c{n}/sepa_controller.rs\"]\npub mod c{n};\n"
        ));
    }
    // docs/export.md's embedded Rust example, as written, with the engineer's export beside it.
    lib.push_str("pub mod example;\n");
    std::fs::create_dir_all(dir.join("src/example")).unwrap();
    std::fs::write(dir.join("src/example.rs"), docs_block("rust")).unwrap();
    let engineer = export::export(&engineers_scenario(), Lang::Rust).unwrap();
    std::fs::write(dir.join("src/example/sepa_controller.rs"), engineer.source).unwrap();
    lib.push_str(
        "
macro_rules! worst {
    ($m:ident, $rows:expr, $by_step:expr) => {{
        let mut c = $m::Controller::new();
        let mut worst = 0.0_f64;
        for r in $rows {
            let tau = if $by_step {
                c.step([r[1], r[2]], [r[5], r[6]])
            } else {
                c.step_with_velocity([r[1], r[2]], [r[3], r[4]], [r[5], r[6]])
            };
            for m in 0..$m::MOTORS {
                let d = libm::fabs(tau[m] - r[7 + m]);
                if !(d <= worst) {
                    worst = d;
                }
            }
        }
        worst
    }};
}

/// The worst |tau - golden tau| of case `case` over `rows`.
pub fn max_error(case: usize, rows: &[[f64; 10]], by_step: bool) -> f64 {
    match case {
",
    );
    for n in 0..cases.len() {
        lib.push_str(&format!("        {n} => worst!(c{n}, rows, by_step),\n"));
    }
    lib.push_str("        _ => f64::NAN,\n    }\n}\n");
    let main = "use std::io::Write;

fn main() {
    let dir = std::env::args().nth(1).unwrap();
    let mut out = std::io::stdout().lock();
    for arg in std::env::args().skip(2) {
        let (n, by_step) = arg.split_once(':').unwrap();
        let n: usize = n.parse().unwrap();
        let text = std::fs::read_to_string(format!(\"{dir}/cases/c{n}/golden.csv\")).unwrap();
        let rows: Vec<[f64; 10]> = text
            .lines()
            .skip(1)
            .map(|l| {
                let mut r = [0.0; 10];
                for (j, f) in l.split(',').enumerate() {
                    r[j] = f.parse().unwrap();
                }
                r
            })
            .collect();
        let w = export_cases::max_error(n, &rows, by_step == \"1\");
        writeln!(out, \"{n} {w:e} {}\", rows.len()).unwrap();
    }
}
";
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(
        dir.join("Cargo.toml"),
        "[package]\nname = \"export_cases\"\nversion = \"0.0.0\"\nedition = \"2021\"\n\
         publish = false\n\n[dependencies]\nlibm = \"0.2\"\n\n[workspace]\n",
    )
    .unwrap();
    std::fs::write(dir.join("src/lib.rs"), lib).unwrap();
    std::fs::write(dir.join("src/main.rs"), main).unwrap();
}

#[test]
fn the_rust_module_reproduces_the_golden_torques_in_a_no_std_crate() {
    let cases = cases();
    let dir = scratch("export-rust");
    write_cases(&dir, cases, Lang::Rust);
    nostd_crate(&dir, cases);
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let build = |offline: bool| {
        let mut cmd = Command::new(&cargo);
        cmd.current_dir(&dir)
            .args(["build", "--quiet"])
            .env("CARGO_TARGET_DIR", dir.join("target"))
            .env("RUSTFLAGS", "-D warnings")
            .env_remove("CARGO_BUILD_TARGET");
        if offline {
            cmd.arg("--offline");
        }
        cmd.output().unwrap()
    };
    // The registry's copy of libm is usually there already; else cargo fetches it.
    let built = build(true);
    if !built.status.success() {
        let again = build(false);
        assert!(
            again.status.success(),
            "the no_std crate:\n{}\n{}",
            String::from_utf8_lossy(&built.stderr),
            String::from_utf8_lossy(&again.stderr)
        );
    }
    let mut cmd = Command::new(dir.join("target/debug/export_cases"));
    cmd.arg(&dir);
    for (n, case) in cases.iter().enumerate() {
        cmd.arg(format!("{n}:{}", i32::from(case.by_step)));
    }
    let worst = errors(&run(&mut cmd), cases);
    println!(
        "Rust: worst |Δτ| {:e} N·m",
        worst.iter().fold(0.0_f64, |a, &b| a.max(b))
    );
    assert_within(&worst, cases, TOLERANCE, "Rust");
}
