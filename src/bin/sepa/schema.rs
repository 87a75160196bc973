//! `sepa schema`: the one description of the laws, modes, scenario fields, charts and limits
//! ([`sepa::schema`], SPEC §20) as JSON on stdout.

use crate::io::{write_json, Failure};

/// Print the laws, modes, scenario fields, charts and limits
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Writes the one description the page is built from (SPEC §20) as JSON to\n\
                  stdout: `laws` (each with its name, label, equation and parameters: label,\n\
                  unit, default, rule, design bounds, per-joint), `modes` (their motors and robot\n\
                  fields), `fields` (every scenario field with its type, default and unit),\n\
                  `charts` and `limits` (contendersMax, stepsMax, …).",
    after_help = "Example:\n  sepa schema > schema.json"
)]
pub struct Args {}

pub fn run(_args: Args) -> Result<(), Failure> {
    write_json(&sepa::schema::schema())
}
