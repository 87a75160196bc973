//! `sepa export FILE|- --lang c|rust --out DIR`: the scenario's sampled controller as
//! `sepa_controller.h` or `sepa_controller.rs`, and `golden.csv` (SPEC §18), every written path
//! printed on its own line.

use crate::io::{read_json, Failure};
use clap::builder::NonEmptyStringValueParser;
use sepa::export::{self, ExportError, Lang};
use sepa::scenario::{Input, ScenarioError};
use std::io::Write;

/// Write the scenario's sampled controller as C or Rust, with its golden vectors
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Writes the scenario's controller (its law and gains, controlRate, velocityFilterHz,\n\
                  torqueLimit and the mode's motor split) into DIR (created if missing):\n\
                  sepa_controller.h (C99, header-only, no heap, no globals, math.h only; double, or\n\
                  float with -DSEPA_FLOAT=float) or sepa_controller.rs (core and the libm crate\n\
                  only, for a #![no_std] crate), and golden.csv, one row per control instant of\n\
                  the scenario's sampled run, which the exported code reproduces. The encoder and\n\
                  the delay are the loop's, stated in the file's header. A scenario without\n\
                  controlRate is refused (exit 2, naming the field).",
    after_help = "Example:\n  echo '{\"mode\": \"parallel\", \"target\": [1, 0.5], \"controlRate\": 500, \"encoder\": 4096, \"velocityFilterHz\": 50, \"torqueLimit\": [20, 20, 20]}' | sepa export - --lang c --out controller"
)]
pub struct Args {
    /// The scenario file (JSON, one object); `-` reads stdin
    #[arg(value_name = "FILE|-")]
    file: String,
    /// The language of the controller
    #[arg(long, value_enum)]
    lang: LangArg,
    /// The directory to write into (created if missing)
    #[arg(long, value_name = "DIR", value_parser = NonEmptyStringValueParser::new())]
    out: String,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum LangArg {
    C,
    Rust,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let value = read_json(Some(&args.file))?;
    let parsed = sepa::scenario::parse(value).map_err(|e| Failure::usage(e.to_string()))?;
    let scenario = match parsed {
        Input::One(s) => s,
        Input::Many(list) => {
            return Err(Failure::usage(
                ScenarioError::Invalid {
                    path: "scenario".into(),
                    rule: "one object (one controller is exported)".into(),
                    value: format!("an array of {}", list.len()),
                }
                .to_string(),
            ))
        }
    };
    let lang = match args.lang {
        LangArg::C => Lang::C,
        LangArg::Rust => Lang::Rust,
    };
    let exported = export::export(&scenario, lang).map_err(|e| match e {
        ExportError::Invalid(_) => Failure::usage(e.to_string()),
        ExportError::Numerical(_) => Failure::run(e.to_string()),
    })?;
    let dir = std::path::PathBuf::from(args.out);
    std::fs::create_dir_all(&dir)
        .map_err(|e| Failure::run(format!("cannot create {}: {e}", dir.display())))?;
    let mut out = std::io::stdout().lock();
    for (name, text) in [
        (lang.file_name(), &exported.source),
        (export::GOLDEN_FILE, &exported.golden),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text)
            .map_err(|e| Failure::run(format!("cannot write {}: {e}", path.display())))?;
        writeln!(out, "{}", path.display())
            .map_err(|e| Failure::run(format!("cannot write stdout: {e}")))?;
    }
    Ok(())
}
