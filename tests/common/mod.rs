//! What the CLI's test targets share: the built `sepa` binary run as a user runs it.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// `sepa ARGS` with `stdin` piped in, its status, stdout and stderr.
pub fn sepa(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sepa"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the sepa binary runs");
    // A child that exits before reading everything closes the pipe; that is its business.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}
