//! The `sepa` command line (SPEC §6, §13): one module per subcommand, each with its clap
//! arguments (`Args`, whose help carries an example) and its `run`.
//!
//! Exit codes: 0 success (and `--help`, `--version`); 1 a run failed numerically (a line
//! saying what happened, with the time reached) or a write failed; 2 invalid input or usage
//! (one line on stderr naming the field or the argument; nothing on stdout).
//!
//! A new subcommand is a module here with `Args` and `run`, a variant of [`Command`] and its
//! arm in [`run`].

// Native only: clap and rayon are native dependencies. `cargo test` for wasm32 (`wasm-pack
// test`) builds the binaries too; there this is an empty program.
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

mod claims;
mod design;
mod export;
mod figures;
mod io;
mod schema;
mod simulate;
mod sweep;

use clap::{Parser, Subcommand};
use io::Failure;
use std::process::ExitCode;

/// Simulate, map, design, draw and export the nonlinear PD controller on the SEPA robot
#[derive(Parser, Debug)]
#[command(
    name = "sepa",
    version,
    long_about = "The nonlinear PD controller of \"A New Methodology for Designing PD\n\
                  Controllers\" and the laws it is compared with, on the SEPA robot: scenarios\n\
                  and results as JSON, uniformity maps, gain design, the paper's claims and its\n\
                  figures. Exit codes: 0 success, 1 a run failed (with the time reached), 2\n\
                  invalid input or usage (one line on stderr, nothing on stdout).",
    arg_required_else_help = true,
    after_help = "Example:\n  echo '{\"mode\": \"parallel\", \"target\": [1, 0.5]}' | sepa simulate -\n\n\
                  `sepa help COMMAND` or `sepa COMMAND --help` shows a command's options."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    Simulate(simulate::Args),
    Figures(figures::Args),
    Sweep(sweep::Args),
    Design(design::Args),
    Claims(claims::Args),
    Export(export::Args),
    Schema(schema::Args),
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Simulate(args) => simulate::run(args),
        Command::Figures(args) => figures::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Design(args) => design::run(args),
        Command::Claims(args) => claims::run(args),
        Command::Export(args) => export::run(args),
        Command::Schema(args) => schema::run(args),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return refused(&e),
    };
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("sepa: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

/// What clap refused, or the help and version it was asked for: help and version on stdout
/// with exit 0 (the help of a bare `sepa` on stderr with exit 2), a usage error as one line
/// on stderr with exit 2.
fn refused(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    let code = ExitCode::from(e.exit_code().clamp(0, 255) as u8);
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            // A closed stdout (`sepa --help | head -1`) is not an error of ours.
            let _ = e.print();
        }
        _ => eprintln!("sepa: {}", one_line(&e.render().to_string())),
    }
    code
}

/// Clap's error text on one line: the message (its paragraph joined), its tips, and the usage
/// (alternatives joined by ` | `); the pointer to `--help` is left out.
fn one_line(text: &str) -> String {
    let mut out = Vec::new();
    for paragraph in text.split("\n\n") {
        let lines: Vec<&str> = paragraph
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        let Some(first) = lines.first() else {
            continue;
        };
        if let Some(usage) = first.strip_prefix("Usage: ") {
            let alternatives: Vec<&str> = std::iter::once(usage)
                .chain(lines[1..].iter().copied())
                .collect();
            out.push(format!("usage: {}", alternatives.join(" | ")));
        } else if !first.starts_with("For more information") {
            let joined = lines.join(" ");
            out.push(
                joined
                    .strip_prefix("error: ")
                    .unwrap_or(&joined)
                    .to_string(),
            );
        }
    }
    out.join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_arguments_are_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn a_clap_error_is_one_line_with_the_usage() {
        let e = Cli::try_parse_from(["sepa", "simulate", "a.json", "b.json"]).unwrap_err();
        let line = one_line(&e.render().to_string());
        assert_eq!(
            line,
            "unexpected argument 'b.json' found; usage: sepa simulate [FILE|-]"
        );
        let e = Cli::try_parse_from(["sepa", "design"]).unwrap_err();
        let line = one_line(&e.render().to_string());
        assert!(!line.contains('\n'), "{line}");
        assert!(
            line.contains("<FILE|-|--table>") || line.contains("usage: sepa design"),
            "{line}"
        );
    }
}
