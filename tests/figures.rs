//! `sepa figures` as an author runs it: the paper's Figs. 3–21 one file each (`--paper`), with
//! the paper's captions, each figure in its mode and on the joint or motor the caption names; a
//! permalink (`--link`) or a view or scenario file as the experiment.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn sepa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sepa"))
        .args(args)
        .output()
        .expect("the sepa binary runs")
}

/// A fresh directory under the target dir for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The text of every `<text>` element of an SVG, trimmed (plotters writes it on its own line).
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            Some(
                t.split_once('>')?
                    .1
                    .split_once("</text>")?
                    .0
                    .trim()
                    .to_string(),
            )
        })
        .collect()
}

/// Whether a text of the SVG is `text`, or begins with it and a comma (a phase plane's panel
/// title goes on with its λ).
fn has_text(svg: &str, text: &str) -> bool {
    texts(svg)
        .iter()
        .any(|t| t == text || t.starts_with(&format!("{text},")))
}

fn ok(out: &Output) -> Vec<String> {
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone())
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

/// The paper's list of figures, typed from the paper (its captions verbatim), with what each
/// one must show: file name, the mode's subtitle word, and a panel title it must contain.
const PAPER: [(&str, &str, &str); 19] = [
    (
        "fig03-parallel-link-BD.svg",
        "Fig. 3. Angular position of link BD (Normal Parallel Mode)",
        "q2 = θ2, link BD",
    ),
    (
        "fig04-parallel-link-AC.svg",
        "Fig. 4. Angular position of link AC (Normal Parallel Mode)",
        "q1 = θ1, link AC",
    ),
    (
        "fig05-parallel-motor-A.svg",
        "Fig. 5. Control signal of motor A (Normal Parallel Mode)",
        "motor A",
    ),
    (
        "fig06-parallel-motor-B.svg",
        "Fig. 6. Control signal of motor B (Normal Parallel Mode)",
        "motor B",
    ),
    (
        "fig07-redundant-link-BD.svg",
        "Fig. 7. Angular position of link BD (Redundant Parallel Mode)",
        "q2 = θ2, link BD",
    ),
    (
        "fig08-redundant-link-AC.svg",
        "Fig. 8. Angular position of link AC (Redundant Parallel Mode)",
        "q1 = θ1, link AC",
    ),
    (
        "fig09-redundant-motor-A.svg",
        "Fig. 9. Control signal of motor A (Redundant Parallel Mode)",
        "motor A",
    ),
    (
        "fig10-redundant-motor-B.svg",
        "Fig. 10. Control signal of Motor B (Redundant Parallel Mode)",
        "motor B",
    ),
    (
        "fig11-redundant-motor-C.svg",
        "Fig. 11. Control signal of Motor C (Redundant Parallel Mode)",
        "motor C",
    ),
    (
        "fig12-serial-links-BD-AC.svg",
        "Fig. 12. Angular position of links BD and AC (Serial Mode)",
        "q1 = θ1, links AC &amp; BD",
    ),
    (
        "fig13-serial-links-DP-CP.svg",
        "Fig. 13. Angular position of links DP and CP (Serial Mode)",
        "q2 = θ3, links CP &amp; DP",
    ),
    (
        "fig14-serial-motors-A-B.svg",
        "Fig. 14. Control signal of Motor A and B (Serial Mode)",
        "motor B",
    ),
    (
        "fig15-serial-motor-C.svg",
        "Fig. 15. Control signal of Motor C (Serial Mode)",
        "motor C",
    ),
    (
        "fig16-parallel-link-BD.svg",
        "Fig. 16. Phase plane of link BD (Normal Parallel Mode)",
        "q2 = θ2, link BD",
    ),
    (
        "fig17-parallel-link-AC.svg",
        "Fig. 17. Phase plane of link AC (Normal Parallel Mode)",
        "q1 = θ1, link AC",
    ),
    (
        "fig18-redundant-link-BD.svg",
        "Fig. 18. Phase plane of link BD (Redundant Parallel Mode)",
        "q2 = θ2, link BD",
    ),
    (
        "fig19-redundant-link-AC.svg",
        "Fig. 19. Phase plane of link AC (Redundant Parallel Mode)",
        "q1 = θ1, link AC",
    ),
    (
        "fig20-serial-links-AC-BD.svg",
        "Fig. 20. Phase plane of link AC and BD (Serial Mode)",
        "q1 = θ1, links AC &amp; BD",
    ),
    (
        "fig21-serial-links-DP-CP.svg",
        "Fig. 21. Phase plane of link DP and CP (Serial Mode)",
        "q2 = θ3, links CP &amp; DP",
    ),
];

/// The mode a figure's caption names, as the subtitle writes it.
fn mode_of(caption: &str) -> &'static str {
    if caption.contains("Normal Parallel") {
        "parallel mode"
    } else if caption.contains("Redundant") {
        "redundant mode"
    } else {
        "serial mode"
    }
}

#[test]
fn paper_writes_figs_3_to_21_with_the_papers_captions_each_on_its_joint_or_motor() {
    let dir = scratch("paper");
    let written = ok(&sepa(&[
        "figures",
        "--paper",
        "--out",
        dir.to_str().unwrap(),
    ]));
    let mut names: Vec<String> = written
        .iter()
        .map(|p| {
            Path::new(p)
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    names.sort();
    let wanted: Vec<&str> = PAPER.iter().map(|f| f.0).collect();
    assert_eq!(names, wanted);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 19);
    for (file, caption, panel) in PAPER {
        let svg = std::fs::read_to_string(dir.join(file)).unwrap();
        assert_eq!(texts(&svg)[0], caption, "{file}: the caption comes first");
        assert!(has_text(&svg, panel), "{file}: panel {panel}");
        assert!(
            svg.contains(mode_of(caption)),
            "{file}: mode in the subtitle"
        );
        // One joint or one motor each: the other joint's (or another motor's) panel is absent,
        // except Fig. 14, which shows motors A and B as the paper does.
        let others: Vec<&str> = PAPER
            .iter()
            .map(|f| f.2)
            .filter(|p| *p != panel && !(file.starts_with("fig14") && *p == "motor A"))
            .collect();
        for other in others {
            assert!(!has_text(&svg, other), "{file} shows {other}");
        }
    }
    let fig14 = std::fs::read_to_string(dir.join("fig14-serial-motors-A-B.svg")).unwrap();
    assert!(has_text(&fig14, "motor A") && has_text(&fig14, "motor B"));
}

#[test]
fn a_permalink_or_a_view_file_sets_the_gains_and_the_subtitle_says_so() {
    let dir = scratch("link");
    let link = "https://host/sepa/?mode=redundant&controller=pd&kp=9,9&kv=4.5,3.25&steps=0.5,1&tend=5&view=phase";
    let written = ok(&sepa(&[
        "figures",
        "--link",
        link,
        "--out",
        dir.to_str().unwrap(),
    ]));
    // Without --paper: the link's mode only, every chart.
    assert!(
        !written.is_empty() && written.iter().all(|p| p.contains("redundant-")),
        "{written:?}"
    );
    let phase = std::fs::read_to_string(dir.join("redundant-phase.svg")).unwrap();
    assert!(
        has_text(&phase, "redundant mode · PD · Kv2 = 3.25 · t end 5 s"),
        "subtitle: the gains and t end of the link"
    );
    assert!(
        phase.contains("m = 0.5 rad") && !phase.contains("m = 0.25 rad"),
        "the link's steps"
    );
    // A view file (the page's experiment spec, as its CSV header holds it) with --paper: every
    // figure in its own mode, with the file's gains.
    let paper = scratch("view-paper");
    let view = paper.join("view.json");
    std::fs::write(
        &view,
        r#"{"mode":"serial","controllers":["npd"],"kp":[12,9],"steps":[1]}"#,
    )
    .unwrap();
    let written = ok(&sepa(&[
        "figures",
        view.to_str().unwrap(),
        "--paper",
        "--out",
        paper.join("out").to_str().unwrap(),
    ]));
    assert_eq!(written.len(), 19);
    let fig16 = std::fs::read_to_string(paper.join("out/fig16-parallel-link-BD.svg")).unwrap();
    assert!(
        has_text(&fig16, "parallel mode · NPD · Kp1 = 12"),
        "subtitle of Fig. 16"
    );
}

#[test]
fn a_broken_link_or_usage_exits_2_naming_the_field() {
    let dir = scratch("broken");
    let out = sepa(&[
        "figures",
        "--link",
        "?mode=serial&kp=9,-3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim(),
        "sepa: kp[1] must be > 0, got -3"
    );
    assert_eq!(
        sepa(&["figures", "--paper"]).status.code(),
        Some(2),
        "no --out"
    );
    assert_eq!(sepa(&["figures", "--out"]).status.code(), Some(2));
}
