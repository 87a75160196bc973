//! What the C and Rust runs share: scratch directories, the cases written out, a command run to
//! success, the drivers' error lines, and docs/export.md's examples.

use crate::cases::Case;
use sepa::export::{self, Lang};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The first fenced block of `lang` in docs/export.md.
pub fn docs_block(lang: &str) -> String {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/export.md"))
            .unwrap();
    let fence = format!("\n```{lang}\n");
    let start = text.find(&fence).expect("a fenced block") + fence.len();
    let len = text[start..].find("\n```").unwrap();
    text[start..start + len + 1].to_string()
}

pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(dir.join("cases"));
    std::fs::create_dir_all(dir.join("cases")).unwrap();
    dir
}

/// Writes each case's exported file and golden.csv under DIR/cases/cN.
pub fn write_cases(dir: &Path, cases: &[Case], lang: Lang) {
    for (n, case) in cases.iter().enumerate() {
        let out = export::export(&case.scenario, lang).unwrap();
        let at = dir.join(format!("cases/c{n}"));
        std::fs::create_dir_all(&at).unwrap();
        std::fs::write(at.join(lang.file_name()), &out.source).unwrap();
        std::fs::write(at.join(export::GOLDEN_FILE), &out.golden).unwrap();
    }
}

pub fn run(cmd: &mut Command) -> String {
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
pub fn errors(output: &str, cases: &[Case]) -> Vec<f64> {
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

pub fn assert_within(worst: &[f64], cases: &[Case], tolerance: f64, what: &str) {
    for (case, &w) in cases.iter().zip(worst) {
        assert!(
            w <= tolerance,
            "{what}, {}: worst |Δτ| {w:e} N·m",
            case.what
        );
    }
}
