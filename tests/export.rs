//! `sepa export` (SPEC §18) against the simulator: the exported C (gcc, C99, -Wall -Wextra
//! -Werror -pedantic, in double and with -DSEPA_FLOAT=float) and Rust (a `#![no_std]` crate
//! with libm, built with -D warnings) run every row of their golden.csv, for the six laws × the
//! three SEPA modes and the two-link arm (with and without its gravity compensation), with and
//! without encoder, velocity filter and torque limits: every torque
//! within 1e-12 N·m in double. One compile per language and precision holds every case; the
//! golden vectors are the simulator's own sampled law, so a law that changes without its export
//! fails here.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::pid::KI;
use sepa::controller::seraji::{E_MAX, OMEGA0};
use sepa::controller::Law;
use sepa::export::{self, golden, Lang, Plan};
use sepa::realtime::SampledLaw;
use sepa::robot::Mode;
use sepa::scenario::Reference;
use sepa::Scenario;
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

/// Within this of the golden torque in double (N·m).
const TOLERANCE: f64 = 1e-12;

/// The conditions each law and mode is exported under (limits per motor of the mode).
fn variants(base: Scenario) -> Vec<(&'static str, Scenario)> {
    let motors = base.mode.motor_count();
    let limits = |l: [f64; 3]| Some(l[..motors].to_vec());
    let mut out = vec![
        (
            "200 Hz, exact q and q̇",
            Scenario {
                control_rate: Some(200.0),
                ..base.clone()
            },
        ),
        (
            "500 Hz, 4096-count encoder, 50 Hz filter, 5 N·m limits",
            Scenario {
                control_rate: Some(500.0),
                encoder: Some(4096),
                velocity_filter_hz: Some(50.0),
                torque_limit: limits([5.0, 5.0, 5.0]),
                ..base.clone()
            },
        ),
        (
            "200 Hz, 4096-count encoder, no filter",
            Scenario {
                control_rate: Some(200.0),
                encoder: Some(4096),
                ..base.clone()
            },
        ),
        (
            "100 Hz, limits 3, 4, 2 N·m, delay 1, double pulse",
            Scenario {
                control_rate: Some(100.0),
                torque_limit: limits([3.0, 4.0, 2.0]),
                delay: 1,
                reference: Reference::DoublePulse {
                    width: 0.75,
                    gap: 0.5,
                },
                ..base.clone()
            },
        ),
    ];
    if base.mode == Mode::Arm {
        out.push((
            "500 Hz, 4096-count encoder, 12 N·m limits, no gravity compensation",
            Scenario {
                control_rate: Some(500.0),
                encoder: Some(4096),
                torque_limit: limits([12.0, 12.0, 12.0]),
                gravity_compensation: Some(false),
                ..base
            },
        ));
    }
    out
}

struct Case {
    scenario: Scenario,
    what: String,
    rows: Vec<Vec<f64>>,
    /// `step` (an encoder: the controller estimates q̇) or `step_with_velocity`.
    by_step: bool,
}

/// Every case with its golden rows, computed once for the tests of this file.
fn cases() -> &'static [Case] {
    static CASES: std::sync::OnceLock<Vec<Case>> = std::sync::OnceLock::new();
    CASES.get_or_init(all_cases)
}

fn all_cases() -> Vec<Case> {
    let mut out = Vec::new();
    for mode in Mode::EVERY {
        for law in Law::ALL {
            let base = Scenario {
                controller: law,
                t_end: 3.0,
                samples: 31,
                ..Scenario::new(mode, [0.9, 0.6])
            }
            .with(KI, [4.0, 3.0]);
            for (what, scenario) in variants(base) {
                let text = golden::csv(&scenario).unwrap();
                let rows = golden::read(&text).unwrap();
                out.push(Case {
                    what: format!("{} {} {what}", mode.name(), law.name()),
                    by_step: scenario.encoder.is_some(),
                    scenario,
                    rows,
                });
            }
        }
    }
    out
}

/// The first fenced block of `lang` in docs/export.md.
fn docs_block(lang: &str) -> String {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/export.md"))
            .unwrap();
    let fence = format!("\n```{lang}\n");
    let start = text.find(&fence).expect("a fenced block") + fence.len();
    let len = text[start..].find("\n```").unwrap();
    text[start..start + len + 1].to_string()
}

/// The issue's engineer: 500 Hz, a 4096-count encoder, a 50 Hz filter, 20 N·m limits.
fn engineers_scenario() -> Scenario {
    Scenario {
        control_rate: Some(500.0),
        encoder: Some(4096),
        velocity_filter_hz: Some(50.0),
        torque_limit: Some(vec![20.0; 3]),
        ..Scenario::new(Mode::Redundant, [1.0, 0.57])
    }
}

#[test]
fn the_docs_c_example_compiles_in_double_and_float() {
    let dir = scratch("export-docs-c");
    let engineer = export::export(&engineers_scenario(), Lang::C).unwrap();
    std::fs::write(dir.join("sepa_controller.h"), engineer.source).unwrap();
    std::fs::write(
        dir.join("board.h"),
        "void board_start_tick(double hz);\nvoid board_wait_tick(void);\n\
         long board_encoder(int joint);\nvoid board_set_torque(int motor, double tau);\n",
    )
    .unwrap();
    let example = docs_block("c");
    assert!(example.lines().count() <= 24, "{example}");
    std::fs::write(dir.join("example.c"), example).unwrap();
    for flags in [&[][..], &["-DSEPA_FLOAT=float"][..]] {
        run(Command::new("gcc")
            .current_dir(&dir)
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c"])
            .args(flags)
            .args(["example.c", "-o", "example.o"]));
    }
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(dir.join("cases"));
    std::fs::create_dir_all(dir.join("cases")).unwrap();
    dir
}

/// Writes each case's exported file and golden.csv under DIR/cases/cN.
fn write_cases(dir: &Path, cases: &[Case], lang: Lang) {
    for (n, case) in cases.iter().enumerate() {
        let out = export::export(&case.scenario, lang).unwrap();
        let at = dir.join(format!("cases/c{n}"));
        std::fs::create_dir_all(&at).unwrap();
        std::fs::write(at.join(lang.file_name()), &out.source).unwrap();
        std::fs::write(at.join(export::GOLDEN_FILE), &out.golden).unwrap();
    }
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The driver's lines `N ERROR ROWS` as (case, worst |Δτ|, rows).
fn errors(output: &str, cases: &[Case]) -> Vec<f64> {
    let mut worst = vec![f64::NAN; cases.len()];
    for line in output.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n: usize = f[0].parse().unwrap();
        let rows: usize = f[2].parse().unwrap();
        assert_eq!(rows, cases[n].rows.len(), "{}: rows read", cases[n].what);
        worst[n] = f[1].parse().unwrap();
    }
    worst
}

fn assert_within(worst: &[f64], cases: &[Case], tolerance: f64, what: &str) {
    for (case, &w) in cases.iter().zip(worst) {
        assert!(
            w <= tolerance,
            "{what}, {}: worst |Δτ| {w:e} N·m",
            case.what
        );
    }
}

const C_RUNNER: &str = r#"/* Runs one exported controller over its golden.csv: the worst |tau - golden tau|. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double sepa_case_run_(const char *path, int by_step, int *rows) {
    FILE *f = fopen(path, "r");
    char line[1024];
    double worst = 0.0;
    sepa_controller c;
    *rows = 0;
    if (!f) {
        return -1.0;
    }
    sepa_controller_init(&c);
    if (!fgets(line, sizeof line, f)) {
        fclose(f);
        return -1.0;
    }
    while (fgets(line, sizeof line, f)) {
        double v[10];
        char *p = line;
        int j, m;
        sepa_real q[2], qdot[2], q_ref[2], tau[SEPA_MOTORS];
        for (j = 0; j < 10; ++j) {
            v[j] = strtod(p, &p);
            if (*p == ',') {
                ++p;
            }
        }
        for (j = 0; j < 2; ++j) {
            q[j] = (sepa_real)v[1 + j];
            qdot[j] = (sepa_real)v[3 + j];
            q_ref[j] = (sepa_real)v[5 + j];
        }
        if (by_step) {
            sepa_controller_step(&c, q, q_ref, tau);
        } else {
            sepa_controller_step_with_velocity(&c, q, qdot, q_ref, tau);
        }
        for (m = 0; m < SEPA_MOTORS; ++m) {
            double d = (double)tau[m] - v[7 + m];
            d = d < 0.0 ? -d : d;
            if (!(d <= worst)) {
                worst = d;
            }
        }
        ++*rows;
    }
    fclose(f);
    return worst;
}
"#;

/// Compiles every case's header into one program (each in its own translation unit, its
/// functions `static`) with `flags`, runs it and returns each case's worst |Δτ|.
fn run_c(dir: &Path, cases: &[Case], flags: &[&str], name: &str) -> Vec<f64> {
    let mut sources = Vec::new();
    let mut main = String::from("#include <stdio.h>\n");
    for n in 0..cases.len() {
        let unit = format!(
            "#define SEPA_API static\n#define SEPA_CONTROLLER_IMPLEMENTATION\n\
             #include \"cases/c{n}/sepa_controller.h\"\n#include \"runner.h\"\n\
             double sepa_case_{n}(const char *path, int by_step, int *rows);\n\
             double sepa_case_{n}(const char *path, int by_step, int *rows) {{\n    \
             return sepa_case_run_(path, by_step, rows);\n}}\n"
        );
        let path = dir.join(format!("case{n}.c"));
        std::fs::write(&path, unit).unwrap();
        sources.push(path);
        main.push_str(&format!(
            "double sepa_case_{n}(const char *path, int by_step, int *rows);\n"
        ));
    }
    main.push_str("int main(void) {\n    int rows;\n    double w;\n");
    for (n, case) in cases.iter().enumerate() {
        main.push_str(&format!(
            "    w = sepa_case_{n}(\"{}/cases/c{n}/golden.csv\", {}, &rows);\n    \
             printf(\"{n} %.17g %d\\n\", w, rows);\n",
            dir.display(),
            i32::from(case.by_step)
        ));
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(dir.join("runner.h"), C_RUNNER).unwrap();
    std::fs::write(dir.join("main.c"), main).unwrap();
    let exe = dir.join(name);
    run(Command::new("gcc")
        .current_dir(dir)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"])
        .args(flags)
        .arg("main.c")
        .args(&sources)
        .arg("-lm")
        .arg("-o")
        .arg(&exe));
    errors(&run(&mut Command::new(&exe)), cases)
}

#[test]
fn the_c_header_reproduces_the_golden_torques_in_double_and_float() {
    let cases = cases();
    let dir = scratch("export-c");
    write_cases(&dir, cases, Lang::C);
    let double = run_c(&dir, cases, &[], "double");
    assert_within(&double, cases, TOLERANCE, "C double");
    let float = run_c(&dir, cases, &["-DSEPA_FLOAT=float"], "float");
    let (n, worst) = float.iter().enumerate().fold(
        (0, 0.0),
        |(n, w), (j, &e)| if e > w { (j, e) } else { (n, w) },
    );
    println!(
        "C: worst |Δτ| double {:e} N·m, float {worst:e} N·m ({})",
        double.iter().fold(0.0_f64, |a, &b| a.max(b)),
        cases[n].what
    );
    let mut by_float: Vec<(f64, &str)> = float
        .iter()
        .zip(cases)
        .map(|(&e, c)| (e, c.what.as_str()))
        .collect();
    by_float.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (e, what) in by_float.iter().take(8) {
        println!("  float {e:.2e} N·m  {what}");
    }
    println!("  float median {:.2e} N·m", by_float[by_float.len() / 2].0);
    // Float keeps 24 bits: torques of a few N·m to ~1e-5 N·m, except where a switch (Armstrong's
    // eSwitch, Seraji's eMax) or the clip flips on a rounded error. Finite everywhere.
    assert!(float.iter().all(|e| e.is_finite()), "{float:?}");
}

/// The no_std crate: each case's module under `#[path]`, and `max_error(case, rows, by_step)`.
fn nostd_crate(dir: &Path, cases: &[Case]) {
    let mut lib = String::from(
        "//! Every exported controller of tests/export.rs, in one no_std crate.\n#![no_std]\n\n",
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

#[test]
fn the_cases_saturate_and_pid_needs_its_back_calculation_to_match() {
    let cases = cases();
    for case in cases {
        let s = &case.scenario;
        assert!(
            case.rows.len() >= 300,
            "{}: {} rows",
            case.what,
            case.rows.len()
        );
        let Some(limit) = &s.torque_limit else {
            continue;
        };
        let at_limit = case
            .rows
            .iter()
            .filter(|r| (0..limit.len()).any(|m| r[7 + m].abs() == limit[m]))
            .count();
        assert!(
            at_limit >= 10,
            "{}: {at_limit} instants at a limit",
            case.what
        );
        if s.controller != Law::Pid {
            continue;
        }
        // The same measurements through the simulator's law without back-calculation: the
        // torques part from the golden ones, so an export that left it out would fail above.
        let mut law = SampledLaw::new(s, s.control_rate.unwrap(), false);
        let mut apart = 0.0_f64;
        for r in &case.rows {
            let d = law.decide(r[0], [r[1], r[2]], [r[3], r[4]], [r[5], r[6]]);
            for m in 0..limit.len() {
                apart = apart.max((d.tau[m] - r[7 + m]).abs());
            }
        }
        // Far above the 1e-12 N·m of the comparison.
        assert!(
            apart > 1e-3,
            "{}: without back-calculation {apart} N·m apart",
            case.what
        );
    }
}

#[test]
fn the_exported_constants_are_the_scenarios() {
    let s = Scenario {
        controller: Law::Seraji,
        control_rate: Some(333.0),
        velocity_filter_hz: Some(20.0),
        ..Scenario::new(Mode::Redundant, [0.5, 0.5])
    }
    .with(OMEGA0, [0.7, 1.3])
    .with(E_MAX, [0.25, 2.0]);
    let plan = Plan::new(&s).unwrap();
    let c = export::source(&plan, Lang::C);
    let rust = export::source(&plan, Lang::Rust);
    for text in [
        "#define SEPA_OMEGA0 {SEPA_R(0.7), SEPA_R(1.3)}",
        "#define SEPA_EMAX {SEPA_R(0.25), SEPA_R(2.0)}",
        "#define SEPA_RATE_HZ SEPA_R(333.0)",
        &format!("#define SEPA_PERIOD SEPA_R({:?})", 1.0 / 333.0),
    ] {
        assert!(c.contains(text), "{text}");
    }
    for text in [
        "pub const OMEGA0: [f64; 2] = [0.7, 1.3];",
        "pub const E_MAX: [f64; 2] = [0.25, 2.0];",
        &format!(
            "pub const FILTER_ALPHA: f64 = {:?};",
            plan.filter.unwrap().1
        ),
    ] {
        assert!(rust.contains(text), "{text}");
    }
    assert!(!c.contains("SEPA_TORQUE_LIMIT") && !rust.contains("TORQUE_LIMIT"));
}

#[test]
fn sepa_export_writes_the_files_and_refuses_a_scenario_without_a_control_rate() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("export-cli");
    let _ = std::fs::remove_dir_all(&dir);
    use common::sepa;
    let out_dir = dir.to_str().unwrap();
    let scenario = r#"{"mode": "serial", "controller": "lewis", "target": [1, 0.5], "controlRate": 250, "tEnd": 2}"#;
    for lang in ["c", "rust"] {
        let out = sepa(&["export", "-", "--lang", lang, "--out", out_dir], scenario);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let file = if lang == "c" {
            "sepa_controller.h"
        } else {
            "sepa_controller.rs"
        };
        assert_eq!(
            String::from_utf8(out.stdout).unwrap(),
            format!("{out_dir}/{file}\n{out_dir}/golden.csv\n")
        );
    }
    let rows = golden::read(&std::fs::read_to_string(dir.join("golden.csv")).unwrap()).unwrap();
    assert_eq!(rows.len(), 500);
    let out = sepa(
        &["export", "-", "--lang", "c", "--out", out_dir],
        r#"{"mode": "serial", "target": [1, 0.5]}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert_eq!(
        String::from_utf8(out.stderr).unwrap(),
        "sepa: controlRate must be a rate in Hz to export the controller (it runs once per \
         period), got null\n"
    );
    let out = sepa(
        &["export", "-", "--lang", "c", "--out", out_dir],
        r#"{"mode": "serial", "target": [1, 0.5], "controlRate": -5}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("controlRate must be > 0, got -5"));
}
