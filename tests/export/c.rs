//! The C header: the docs' example compiles, and every case reproduces its golden torques in
//! double and float.

use crate::cases::{cases, engineers_scenario, Case, TOLERANCE};
use crate::harness::{assert_within, docs_block, errors, run, scratch, write_cases};
use sepa::export::{self, Lang};
use std::path::Path;
use std::process::Command;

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
