//! What every subcommand shares: the failure it ends with (exit code and one line), reading
//! JSON from a file or stdin, writing to stdout, and running on a number of threads.

use std::io::{Read, Write};

/// A failure with its exit code (1 a run failed, 2 invalid input or usage) and one-line
/// message.
pub struct Failure {
    pub code: u8,
    pub message: String,
}

impl Failure {
    /// Invalid input or usage: exit code 2.
    pub fn usage(message: impl Into<String>) -> Self {
        Failure {
            code: 2,
            message: message.into(),
        }
    }

    /// A run or a write that failed: exit code 1.
    pub fn run(message: impl Into<String>) -> Self {
        Failure {
            code: 1,
            message: message.into(),
        }
    }
}

impl From<sepa::experiment::Error> for Failure {
    fn from(e: sepa::experiment::Error) -> Self {
        let code = match e {
            sepa::experiment::Error::Invalid(_) => 2,
            sepa::experiment::Error::Run { .. } => 1,
        };
        Failure {
            code,
            message: e.to_string(),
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

/// Reads JSON from the file `path`, or from stdin for `-` or no path.
pub fn read_json(path: Option<&str>) -> Result<serde_json::Value, Failure> {
    let text = match path {
        None | Some("-") => {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| Failure::usage(format!("cannot read stdin: {e}")))?;
            text
        }
        Some(p) => std::fs::read_to_string(p)
            .map_err(|e| Failure::usage(format!("cannot read {p}: {e}")))?,
    };
    serde_json::from_str(&text).map_err(|e| Failure::usage(format!("input is not JSON: {e}")))
}

/// Writes `value` as one line of JSON to stdout.
pub fn write_json<T: serde::Serialize>(value: &T) -> Result<(), Failure> {
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    serde_json::to_writer(&mut out, value)
        .map_err(std::io::Error::from)
        .and_then(|()| writeln!(out))
        .and_then(|()| out.flush())
        .map_err(|e| Failure::run(format!("cannot write stdout: {e}")))
}

/// Writes `text` to stdout as it is.
pub fn write_text(text: &str) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Failure::run(format!("cannot write stdout: {e}")))
}

/// `--threads N`, shared by the subcommands that run many independent cells.
#[derive(clap::Args, Debug, Clone, Copy)]
pub struct Threads {
    /// Threads for the runs (default: one per core; 1: one run after another, in this thread)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    threads: Option<u32>,
}

impl Threads {
    /// `one()` for `--threads 1`; otherwise `many()` inside a pool of N threads (of every core
    /// when N is not given), where the library's `*_parallel` functions spread their runs.
    pub fn run<T: Send>(
        self,
        one: impl FnOnce() -> T,
        many: impl FnOnce() -> T + Send,
    ) -> Result<T, Failure> {
        if self.threads == Some(1) {
            return Ok(one());
        }
        // 0 is rayon's default: RAYON_NUM_THREADS if set, else one thread per core.
        let n = self.threads.unwrap_or(0) as usize;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| Failure::run(format!("cannot start {n} threads: {e}")))?;
        Ok(pool.install(many))
    }
}
