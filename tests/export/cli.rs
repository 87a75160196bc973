//! `sepa export`: it writes the files, and refuses a scenario without a control rate.

use sepa::export::golden;
use std::path::Path;

#[test]
fn sepa_export_writes_the_files_and_refuses_a_scenario_without_a_control_rate() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("export-cli");
    let _ = std::fs::remove_dir_all(&dir);
    use crate::common::sepa;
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
