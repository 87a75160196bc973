//! The exported controller's cost per call (SPEC §18): one `step` of `sepa export`'s C (gcc -O2)
//! and Rust (a release build of a `#![no_std]` crate) for each law, natively, under the
//! engineer's conditions (redundant mode, 500 Hz, 4096-count encoder, 50 Hz velocity filter,
//! 20 N·m limits), fed the golden run's measured q in a loop; and the C header's size.
//!
//! ```text
//! cargo bench --bench export_step        # one JSON line per language and law on stdout
//! ```
//!
//! Each round times [`PASSES`] pass over the golden rows (5,000 calls, ~0.1 ms); of [`ROUNDS`]
//! rounds after one of warm-up it reports the fastest and the median time per call. On a
//! shared machine the fastest is the one a preemption did not reach, so it is the figure to
//! quote; the median shows the load. The compilers see the step and the loop in one unit, as a
//! header-only include or a module would be in firmware.

use sepa::controller::Law;
use sepa::export::{self, golden, Lang};
use sepa::robot::Mode;
use sepa::Scenario;
use std::path::Path;
use std::process::Command;

/// Rounds timed per law.
const ROUNDS: usize = 301;
/// Passes over the golden rows per round.
const PASSES: usize = 1;

fn scenario(law: Law) -> Scenario {
    Scenario {
        controller: law,
        control_rate: Some(500.0),
        encoder: Some(4096),
        velocity_filter_hz: Some(50.0),
        torque_limit: Some([20.0; 3]),
        ..Scenario::new(Mode::Redundant, [1.0, 0.57])
    }
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const C_UNIT: &str = r#"#define _POSIX_C_SOURCE 199309L
#define SEPA_API static
#define SEPA_CONTROLLER_IMPLEMENTATION
#include "LAW/sepa_controller.h"
#include <time.h>

double bench_LAW(const double *rows, int n, int passes, double *sink);
/* The time per step (ns) of `passes` passes over `rows`; the torques summed into *sink. */
double bench_LAW(const double *rows, int n, int passes, double *sink) {
    sepa_controller c;
    struct timespec a, b;
    double sum = 0.0;
    int p, j;
    sepa_real tau0[SEPA_MOTORS];
    /* step_with_velocity once, so that the static function is used; then from rest. */
    sepa_controller_init(&c);
    sepa_controller_step_with_velocity(&c, rows + 1, rows + 3, rows + 5, tau0);
    sum += tau0[0];
    sepa_controller_init(&c);
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (p = 0; p < passes; ++p) {
        for (j = 0; j < n; ++j) {
            const double *r = rows + 10 * j;
            sepa_real tau[SEPA_MOTORS];
            sepa_controller_step(&c, r + 1, r + 5, tau);
            sum += tau[0] + tau[1] + tau[2];
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    *sink += sum;
    return ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / ((double)passes * n);
}
"#;

fn bench_c(dir: &Path, rows: &[Vec<f64>]) -> Vec<(f64, f64)> {
    let mut main = String::from("#include <stdio.h>\n#include <stdlib.h>\n");
    let mut units = Vec::new();
    for law in Law::ALL {
        let name = law.name();
        let unit = dir.join(format!("{name}.c"));
        std::fs::write(&unit, C_UNIT.replace("LAW", name)).unwrap();
        units.push(unit);
        main.push_str(&format!(
            "double bench_{name}(const double *rows, int n, int passes, double *sink);\n"
        ));
    }
    let flat: Vec<String> = rows.iter().flatten().map(|v| format!("{v:?}")).collect();
    main.push_str(&format!(
        "static const double rows[] = {{{}}};\n",
        flat.join(",")
    ));
    main.push_str(&format!(
        "static int cmp(const void *a, const void *b) {{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}}
int main(void) {{
    double sink = 0.0, t[{ROUNDS}];
    int n = {}, r;
",
        rows.len()
    ));
    for law in Law::ALL {
        let name = law.name();
        main.push_str(&format!(
            "    bench_{name}(rows, n, {PASSES}, &sink);
    for (r = 0; r < {ROUNDS}; ++r) t[r] = bench_{name}(rows, n, {PASSES}, &sink);
    qsort(t, {ROUNDS}, sizeof t[0], cmp);
    printf(\"%.3f %.3f\\n\", t[0], t[{}]);
",
            ROUNDS / 2
        ));
    }
    main.push_str("    fprintf(stderr, \"sink %g\\n\", sink);\n    return 0;\n}\n");
    std::fs::write(dir.join("main.c"), main).unwrap();
    let exe = dir.join("bench_c");
    run(Command::new("gcc")
        .current_dir(dir)
        .args([
            "-std=c99",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
        ])
        .arg("main.c")
        .args(&units)
        .args(["-lm", "-o"])
        .arg(&exe));
    fastest_and_median(&run(&mut Command::new(&exe)))
}

/// Lines `FASTEST MEDIAN` (ns per call) as pairs.
fn fastest_and_median(output: &str) -> Vec<(f64, f64)> {
    output
        .lines()
        .map(|l| {
            let (a, b) = l.split_once(' ').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

fn bench_rust(dir: &Path, golden_path: &Path) -> Vec<(f64, f64)> {
    let mut lib = String::from("#![no_std]\n");
    let mut main = String::from(
        "use std::hint::black_box;
use std::time::Instant;

fn main() {
    let text = std::fs::read_to_string(std::env::args().nth(1).unwrap()).unwrap();
    let rows: Vec<[f64; 10]> = text.lines().skip(1).map(|l| {
        let mut r = [0.0; 10];
        for (j, f) in l.split(',').enumerate() { r[j] = f.parse().unwrap(); }
        r
    }).collect();
    let mut sink = 0.0;
",
    );
    for law in Law::ALL {
        let name = law.name();
        lib.push_str(&format!(
            "#[path = \"../{name}/sepa_controller.rs\"]\npub mod {name};\n"
        ));
        main.push_str(&format!(
            "    let mut t: Vec<f64> = (0..{}).map(|_| {{
        let mut c = bench_export::{name}::Controller::new();
        let start = Instant::now();
        for _ in 0..{PASSES} {{
            for r in &rows {{
                let tau = c.step(black_box([r[1], r[2]]), black_box([r[5], r[6]]));
                sink += tau[0] + tau[1] + tau[2];
            }}
        }}
        start.elapsed().as_secs_f64() * 1e9 / ({PASSES} * rows.len()) as f64
    }}).skip(1).collect();
    t.sort_by(f64::total_cmp);
    println!(\"{{:.3}} {{:.3}}\", t[0], t[{}]);
",
            ROUNDS + 1,
            ROUNDS / 2
        ));
    }
    main.push_str("    eprintln!(\"sink {sink}\");\n}\n");
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(
        dir.join("Cargo.toml"),
        "[package]\nname = \"bench_export\"\nversion = \"0.0.0\"\nedition = \"2021\"\n\
         publish = false\n\n[dependencies]\nlibm = \"0.2\"\n\n[profile.release]\n\
         codegen-units = 1\n\n[workspace]\n",
    )
    .unwrap();
    std::fs::write(dir.join("src/lib.rs"), lib).unwrap();
    std::fs::write(dir.join("src/main.rs"), main).unwrap();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(Command::new(cargo)
        .current_dir(dir)
        .args(["build", "--release", "--quiet", "--offline"])
        .env("CARGO_TARGET_DIR", dir.join("target")));
    fastest_and_median(&run(
        Command::new(dir.join("target/release/bench_export")).arg(golden_path)
    ))
}

fn main() {
    // `cargo bench` passes --bench; nothing else is read.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/tmp/export-bench");
    std::fs::create_dir_all(&dir).unwrap();
    let mut golden_text = String::new();
    for law in Law::ALL {
        let s = scenario(law);
        let c = export::export(&s, Lang::C).unwrap();
        let rust = export::source(&c.plan, Lang::Rust);
        let at = dir.join(law.name());
        std::fs::create_dir_all(&at).unwrap();
        std::fs::write(at.join(Lang::C.file_name()), &c.source).unwrap();
        std::fs::write(at.join(Lang::Rust.file_name()), rust).unwrap();
        println!(
            "{{\"file\":\"sepa_controller.h\",\"law\":\"{}\",\"bytes\":{}}}",
            law.name(),
            c.source.len()
        );
        if law == Law::Npd {
            golden_text = c.golden;
        }
    }
    // One input sequence for every law: the NPD run's measured q and q_ref.
    let golden_path = dir.join("golden.csv");
    std::fs::write(&golden_path, &golden_text).unwrap();
    let rows = golden::read(&golden_text).unwrap();
    let c = bench_c(&dir, &rows);
    let rust = bench_rust(&dir, &golden_path);
    for (j, law) in Law::ALL.iter().enumerate() {
        for (lang, (fastest, median)) in [("c", c[j]), ("rust", rust[j])] {
            println!(
                "{{\"lang\":\"{lang}\",\"law\":\"{}\",\"nsPerStepFastest\":{fastest},\"nsPerStepMedian\":{median}}}",
                law.name()
            );
        }
    }
}
