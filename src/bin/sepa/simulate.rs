//! `sepa simulate [FILE|-]`: one scenario object or an array of them → the result object (or
//! array, in order) as JSON on stdout (SPEC §6).

use crate::io::{read_json, write_json, Failure};

/// Run scenarios and print their results
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Runs one scenario (a JSON object) or an array of them and writes the result\n\
                  object (or the array of results, in order) as JSON to stdout. Invalid input\n\
                  exits 2 with one line naming the field; a run that fails numerically exits 1\n\
                  saying what happened and at what time.",
    after_help = "Example:\n  echo '{\"mode\": \"parallel\", \"target\": [1, 0.5]}' | sepa simulate -"
)]
pub struct Args {
    /// The scenario file (JSON); `-` or none reads stdin
    #[arg(value_name = "FILE|-")]
    file: Option<String>,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let output = sepa::run_json(read_json(args.file.as_deref())?)?;
    write_json(&output)
}
