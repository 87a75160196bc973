//! `sepa` as a user first meets it: `--help` for the tool and every subcommand, each with an
//! example that runs; `--version`; usage errors as one line with exit 2; `-` for stdin wherever
//! a file is read; and docs/cli.md, which is the help of every subcommand.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn sepa(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sepa"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the sepa binary runs");
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// stdout of a run that must succeed with nothing on stderr.
fn stdout(args: &[&str], stdin: &str) -> String {
    let out = sepa(args, stdin);
    assert_eq!(
        out.status.code(),
        Some(0),
        "sepa {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty(), "sepa {args:?} wrote to stderr");
    String::from_utf8(out.stdout).unwrap()
}

/// The subcommands `sepa --help` lists (without clap's `help`).
fn subcommands() -> Vec<String> {
    let help = stdout(&["--help"], "");
    help.split("Commands:\n")
        .nth(1)
        .expect("a Commands section")
        .lines()
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|&name| name != "help")
        .map(String::from)
        .collect()
}

/// The command lines under a help text's `Example:` heading.
fn examples(help: &str) -> Vec<String> {
    help.split("\nExample:\n")
        .nth(1)
        .map(|rest| {
            rest.lines()
                .take_while(|l| l.starts_with("  "))
                .map(|l| l.trim().to_string())
                .collect()
        })
        .unwrap_or_default()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sepa-cli-help-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_help_lists_every_subcommand_and_each_has_help_with_an_example() {
    let names = subcommands();
    for expected in ["simulate", "figures", "sweep", "design", "claims", "schema"] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} in {names:?}"
        );
    }
    assert_eq!(examples(&stdout(&["--help"], "")).len(), 1);
    for name in &names {
        let help = stdout(&[name, "--help"], "");
        assert!(
            help.contains(&format!("Usage: sepa {name}")),
            "{name}: {help}"
        );
        let examples = examples(&help);
        assert_eq!(examples.len(), 1, "{name}: one example\n{help}");
        assert!(
            examples[0].contains(&format!("sepa {name}")),
            "{name}: {examples:?}"
        );
        // `sepa help NAME` is the same text.
        assert_eq!(stdout(&["help", name], ""), help, "sepa help {name}");
    }
}

/// Each example is run as written, by `sh`, with this build's `sepa` first on the PATH, in an
/// empty directory: it must succeed and print something or write a file.
#[test]
fn every_example_in_the_help_runs() {
    let bin = Path::new(env!("CARGO_BIN_EXE_sepa")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut helps = vec![stdout(&["--help"], "")];
    helps.extend(subcommands().iter().map(|n| stdout(&[n, "--help"], "")));
    for example in helps.iter().flat_map(|h| examples(h)) {
        let dir = scratch(&format!("example-{}", example.len()));
        let out = Command::new("sh")
            .args(["-c", &example])
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap();
        let wrote = std::fs::read_dir(&dir).unwrap().count() > 0;
        assert!(
            out.status.success() && (wrote || !out.stdout.is_empty()),
            "{example}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn version_prints_the_package_version() {
    assert_eq!(
        stdout(&["--version"], ""),
        format!("sepa {}\n", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn an_unknown_flag_or_a_bad_value_exits_2_with_one_line_and_nothing_on_stdout() {
    for (args, says) in [
        (vec!["simulate", "--bogus"], "'--bogus'"),
        (vec!["sweep", "-", "--svgg", "x.svg"], "'--svg'"),
        (vec!["design", "-", "--budget", "5"], "--budget"),
        (vec!["design", "--table", "--laws", "npd,foo"], "foo"),
        (vec!["claims", "--count", "0"], "1 to 128"),
        (vec!["claims", "--threads", "0"], "--threads"),
        (vec!["figures", "--paper"], "--out"),
        (vec!["sweep"], "FILE"),
        (vec!["design"], "--table"),
    ] {
        let out = sepa(&args, "");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("sepa: ") && err.contains(says),
            "{args:?}: {err}"
        );
    }
    // A bare `sepa` shows the help, on stderr, and fails.
    let out = sepa(&[], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("Commands:"));
}

/// `sepa ARGS FILE` and `sepa ARGS -` with the file's text on stdin: the same stdout.
fn file_and_dash_agree(args: &[&str], rest: &[&str], input: &str) -> String {
    let dir = scratch(&format!("dash-{}", args[0]));
    let file = dir.join("input.json");
    std::fs::write(&file, input).unwrap();
    let from_file = stdout(&[args, &[file.to_str().unwrap()], rest].concat(), "");
    let from_dash = stdout(&[args, &["-"], rest].concat(), input);
    assert_eq!(from_file, from_dash, "sepa {args:?}: FILE and -");
    std::fs::remove_dir_all(&dir).unwrap();
    from_dash
}

#[test]
fn dash_reads_stdin_for_every_subcommand_that_reads_a_file() {
    let scenario = r#"{"mode": "serial", "target": [0.5, 1.0], "samples": 11}"#;
    file_and_dash_agree(&["simulate"], &[], scenario);
    let sweep = r#"{"mode": "serial", "d0": {"min": -1, "max": 1, "count": 3},
                    "steps": {"min": 0.5, "max": 1, "count": 2}}"#;
    file_and_dash_agree(&["sweep"], &[], sweep);
    let design = r#"{"mode": "serial", "law": "pd", "budget": 4,
                     "d0": {"min": 0.5, "max": 0.5, "count": 1},
                     "steps": {"min": 0.5, "max": 0.5, "count": 1}}"#;
    file_and_dash_agree(&["design"], &[], design);
    // figures: the same files with the same SVGs, whichever way the scenario came in.
    let out = scratch("figures-out");
    let svgs = |listing: &str| -> Vec<(String, String)> {
        listing
            .lines()
            .map(|p| {
                let name = Path::new(p).file_name().unwrap().to_string_lossy().into();
                (name, std::fs::read_to_string(p).unwrap())
            })
            .collect()
    };
    let dir = out.to_str().unwrap();
    let from_dash = stdout(&["figures", "-", "--out", dir], scenario);
    let dashed = svgs(&from_dash);
    let file = scratch("figures-in").join("scenario.json");
    std::fs::write(&file, scenario).unwrap();
    let from_file = stdout(&["figures", file.to_str().unwrap(), "--out", dir], "");
    assert!(!dashed.is_empty() && dashed.iter().all(|(_, svg)| svg.starts_with("<svg")));
    assert_eq!(svgs(&from_file), dashed);
    std::fs::remove_dir_all(&out).unwrap();
}

/// docs/cli.md: `sepa --help` and each subcommand's `--help`, as the binary prints them.
/// `SEPA_WRITE_DOCS=1 cargo test --test cli_help` rewrites it.
#[test]
fn docs_cli_md_is_the_help_of_every_subcommand() {
    let mut doc = String::from(
        "# The `sepa` command line\n\n\
         The help of `sepa` and of each subcommand, as the binary prints it (`sepa --help`, \
         `sepa COMMAND --help`).\nThis file is generated: `SEPA_WRITE_DOCS=1 cargo test --test \
         cli_help` rewrites it, and `cargo test` fails when it differs.\n",
    );
    let block =
        |title: &str, args: &[&str]| format!("\n## {title}\n\n```text\n{}```\n", stdout(args, ""));
    doc += &block("sepa", &["--help"]);
    for name in subcommands() {
        doc += &block(&format!("sepa {name}"), &[&name, "--help"]);
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/cli.md");
    if std::env::var_os("SEPA_WRITE_DOCS").is_some() {
        std::fs::write(&path, &doc).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == doc,
        "docs/cli.md is not the binary's help; rewrite it with \
         SEPA_WRITE_DOCS=1 cargo test --test cli_help"
    );
}
