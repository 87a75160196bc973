//! `sepa design FILE|-`: the answer of a design spec (SPEC §13) as JSON on stdout;
//! `sepa design --table`: the default design of each law in each mode as a Markdown table, then
//! NPD against PD per mode ([`sepa::design::table`]).

use crate::io::{read_json, write_json, write_text, Failure, Threads};
use clap::builder::PossibleValuesParser;
use sepa::controller::Law;
use sepa::design::DesignError;

/// Search the gains of one law over the workspace (or every law's: --table)
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Searches the gains of one law that minimise the worst settling time over a\n\
                  workspace grid subject to an overshoot bound and, optionally, a peak torque\n\
                  bound (SPEC §13), and writes the answer as JSON to stdout: the gains, their\n\
                  worst values on the design grid and verified on the map's 64 × 64 grid, the\n\
                  values at a search bound, the history and the stats. With --table: the default\n\
                  design of each law in each mode (serial, parallel, redundant), as a Markdown\n\
                  table, then NPD against PD per mode. A\n\
                  candidate's cells, and the table's designs, are spread over the threads; the\n\
                  answer does not depend on how many (the table's time column does).",
    override_usage = "sepa design [--threads N] FILE|-\n       \
                      sepa design --table [--laws L,L] [--budget N] [--threads N]",
    after_help = "Example:\n  \
                  echo '{\"mode\": \"parallel\", \"law\": \"npd\", \"budget\": 40}' | sepa design -",
    group = clap::ArgGroup::new("what").required(true).args(["file", "table"]),
)]
pub struct Args {
    /// The design spec (JSON); `-` reads stdin
    #[arg(value_name = "FILE|-")]
    file: Option<String>,
    /// Each law's default design in each mode, as a Markdown table
    #[arg(long, conflicts_with = "file")]
    table: bool,
    /// With --table: the laws, comma-separated (default all six)
    #[arg(long, value_name = "L,L", value_delimiter = ',', conflicts_with = "file",
          value_parser = PossibleValuesParser::new(Law::ALL.map(Law::name)))]
    laws: Vec<String>,
    /// With --table: objective evaluations per design
    #[arg(long, value_name = "N", conflicts_with = "file", default_value_t = sepa::design::DEFAULT_BUDGET)]
    budget: usize,
    #[command(flatten)]
    threads: Threads,
}

fn design_failure(e: DesignError) -> Failure {
    Failure {
        code: match e {
            DesignError::Invalid(_) => 2,
            _ => 1,
        },
        message: e.to_string(),
    }
}

pub fn run(args: Args) -> Result<(), Failure> {
    let Some(file) = &args.file else {
        return table(&args);
    };
    let design = sepa::design::parse(read_json(Some(file))?)
        .map_err(|e| design_failure(DesignError::Invalid(e)))?;
    let answer = args
        .threads
        .run(
            || sepa::design::design(&design),
            || sepa::design::design_parallel(&design),
        )?
        .map_err(design_failure)?;
    write_json(&answer)
}

/// The design table of the laws `--laws` (all six by default) in the three modes.
fn table(args: &Args) -> Result<(), Failure> {
    let laws: Vec<Law> = if args.laws.is_empty() {
        Law::ALL.to_vec()
    } else {
        args.laws
            .iter()
            .filter_map(|name| Law::ALL.into_iter().find(|l| l.name() == name))
            .collect()
    };
    let modes = [
        sepa::robot::Mode::Serial,
        sepa::robot::Mode::Parallel,
        sepa::robot::Mode::Redundant,
    ];
    let table = sepa::design::table::run;
    let rows = args
        .threads
        .run(
            || table(&modes, &laws, args.budget),
            || sepa::design::table::run_parallel(&modes, &laws, args.budget),
        )?
        .map_err(design_failure)?;
    write_text(&sepa::design::table::markdown(&rows))
}
