//! The `sepa` command line (SPEC §6).
//!
//! ```text
//! sepa simulate [FILE|-]     scenario object or array → result JSON on stdout
//! sepa figures --out DIR     SVG figure sets of the default experiment, per mode
//! sepa sweep FILE [--svg F]  uniformity map (JSON on stdout, heat map as SVG)
//! ```
//!
//! Exit codes: 0 success; 1 a run failed numerically (message with the time reached); 2 invalid
//! input or usage (one line on stderr naming the field; nothing on stdout).

use std::io::{Read, Write};
use std::process::ExitCode;

const USAGE: &str =
    "usage: sepa simulate [FILE|-] | sepa figures --out DIR | sepa sweep FILE [--svg OUT]";

/// A failure with its exit code and one-line message.
struct Failure {
    code: u8,
    message: String,
}

impl Failure {
    fn usage(message: impl Into<String>) -> Self {
        Failure {
            code: 2,
            message: message.into(),
        }
    }
}

impl From<sepa::Error> for Failure {
    fn from(e: sepa::Error) -> Self {
        let code = match e {
            sepa::Error::Invalid(_) => 2,
            _ => 1,
        };
        Failure {
            code,
            message: e.to_string(),
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match dispatch(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("sepa: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

fn dispatch(args: &[String]) -> Result<(), Failure> {
    match args.first().map(String::as_str) {
        Some("simulate") => simulate(&args[1..]),
        Some("figures") => figures(&args[1..]),
        Some("sweep") => sweep(&args[1..]),
        Some("-h" | "--help") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(Failure::usage(USAGE)),
    }
}

/// Reads JSON from FILE, or stdin for `-` or no argument.
fn read_json(path: Option<&str>) -> Result<serde_json::Value, Failure> {
    let mut text = String::new();
    match path {
        None | Some("-") => std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Failure::usage(format!("cannot read stdin: {e}")))?,
        Some(p) => {
            text = std::fs::read_to_string(p)
                .map_err(|e| Failure::usage(format!("cannot read {p}: {e}")))?;
            text.len()
        }
    };
    serde_json::from_str(&text).map_err(|e| Failure::usage(format!("input is not JSON: {e}")))
}

fn write_json<T: serde::Serialize>(value: &T) -> Result<(), Failure> {
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    serde_json::to_writer(&mut out, value)
        .map_err(std::io::Error::from)
        .and_then(|()| writeln!(out))
        .and_then(|()| out.flush())
        .map_err(|e| Failure {
            code: 1,
            message: format!("cannot write stdout: {e}"),
        })
}

fn simulate(args: &[String]) -> Result<(), Failure> {
    if args.len() > 1 {
        return Err(Failure::usage(USAGE));
    }
    let output = sepa::run_json(read_json(args.first().map(String::as_str))?)?;
    write_json(&output)
}

fn figures(_args: &[String]) -> Result<(), Failure> {
    Err(Failure::usage("figures: not built yet"))
}

/// `sepa sweep FILE [--svg OUT]`: the uniformity map of a sweep spec (FILE `-` is stdin).
fn sweep(args: &[String]) -> Result<(), Failure> {
    let (file, svg) = match args {
        [file] => (file.as_str(), None),
        [file, flag, out] | [flag, out, file] if flag == "--svg" => {
            (file.as_str(), Some(out.as_str()))
        }
        _ => return Err(Failure::usage(USAGE)),
    };
    let spec =
        sepa::sweep::parse(read_json(Some(file))?).map_err(|e| Failure::usage(e.to_string()))?;
    let result = spec.run().map_err(|e| Failure {
        code: match e {
            sepa::sweep::SweepError::Invalid(_) => 2,
            _ => 1,
        },
        message: e.to_string(),
    })?;
    if let Some(out) = svg {
        write_uniformity_svg(out, &result)?;
    }
    write_json(&result)
}

/// Draws the side-by-side heat maps of `result` into the SVG file `path`.
fn write_uniformity_svg(path: &str, _result: &sepa::sweep::SweepResult) -> Result<(), Failure> {
    Err(Failure {
        code: 1,
        message: format!("cannot write {path}: the heat-map chart is not built yet"),
    })
}
