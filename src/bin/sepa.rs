//! The `sepa` command line (SPEC §6).
//!
//! ```text
//! sepa simulate [FILE|-]     scenario object or array → result JSON on stdout
//! sepa figures [FILE | --link QUERY] [--paper] --out DIR
//!                            SVG figure sets (of the default experiment per mode, or of the
//!                            file's scenario or view, or a permalink); --paper: Figs. 3–21
//! sepa sweep FILE [--svg F [--map-scale shared|per]]  uniformity map (JSON on stdout, heat
//!                            maps as SVG, on one colour scale or one per map)
//! sepa design FILE|-         gain design of SPEC §13 (answer JSON on stdout)
//! sepa design --table [--laws L,L] [--budget N]
//!                            each law's best gains per mode (Markdown on stdout)
//! sepa claims [--count N]    the paper's claims measured (Markdown on stdout; N × N sweep grid,
//!                            default 64) and each law's cost per default run (µs)
//! ```
//!
//! Exit codes: 0 success; 1 a run failed numerically (message with the time reached); 2 invalid
//! input or usage (one line on stderr naming the field; nothing on stdout).

use sepa::charts::colour_scale::ColourScale;
use std::io::{Read, Write};
use std::process::ExitCode;

const USAGE: &str =
    "usage: sepa simulate [FILE|-] | sepa figures [FILE | --link QUERY] [--paper] --out DIR | \
     sepa sweep FILE [--svg OUT] [--map-scale shared|per] | sepa design FILE|- | sepa design --table [--laws L,L] \
     [--budget N] | sepa claims [--count N]";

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
        Some("claims") => claims(&args[1..]),
        Some("design") => design(&args[1..]),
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

/// Where `sepa figures` takes its experiment from.
enum Source {
    /// The playground's default experiment of each mode.
    Default,
    /// A scenario (one object with a `target`) or a view (an experiment spec, SPEC §4) file.
    File(String),
    /// A permalink's query string (or the whole URL).
    Link(String),
}

/// `sepa figures [FILE | --link QUERY] [--paper] --out DIR`: SVG files in DIR (created if
/// missing), each written path printed on its own line. Without `--paper`: the figure set
/// (`MODE-CHART[-PART].svg`) of the default experiment for every mode, or of the given
/// experiment for its mode. With `--paper`: the paper's Figs. 3–21 one file each
/// (`fig03-parallel-link-BD.svg` …), captioned as in the paper, each in its figure's mode with
/// the given experiment's gains, steps and laws (default: the playground's).
fn figures(args: &[String]) -> Result<(), Failure> {
    let (mut dir, mut paper, mut source) = (None, false, Source::Default);
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        let mut value = |flag: &str| -> Result<String, Failure> {
            match arg.strip_prefix(&format!("{flag}=")) {
                Some(v) if !v.is_empty() => Ok(v.to_string()),
                Some(_) => Err(Failure::usage(USAGE)),
                None => rest.next().cloned().ok_or_else(|| Failure::usage(USAGE)),
            }
        };
        match arg.as_str() {
            "--paper" => paper = true,
            a if a == "--out" || a.starts_with("--out=") => dir = Some(value("--out")?),
            a if (a == "--link" || a.starts_with("--link="))
                && matches!(source, Source::Default) =>
            {
                source = Source::Link(value("--link")?)
            }
            a if !a.starts_with("--") && matches!(source, Source::Default) => {
                source = Source::File(a.to_string())
            }
            _ => return Err(Failure::usage(USAGE)),
        }
    }
    let dir = std::path::PathBuf::from(dir.ok_or_else(|| Failure::usage(USAGE))?);
    let given = match &source {
        Source::Default => None,
        Source::File(path) => Some(experiment_of(read_json(Some(path))?)?),
        Source::Link(query) => {
            Some(sepa::permalink::parse(query).map_err(|e| Failure::usage(e.to_string()))?)
        }
    };
    // The given experiment in `mode` (the paper's figures span the three modes).
    let experiment = |mode: sepa::robot::Mode| -> Result<sepa::Experiment, Failure> {
        let Some(given) = &given else {
            return Ok(sepa::Experiment::playground_default(mode));
        };
        let mut e = given.clone();
        e.base.mode = mode;
        e.validate().map_err(|e| Failure::usage(e.to_string()))?;
        Ok(e)
    };
    std::fs::create_dir_all(&dir).map_err(|e| Failure {
        code: 1,
        message: format!("cannot create {}: {e}", dir.display()),
    })?;
    let mut out = std::io::stdout().lock();
    let mut write = |file: &str, svg: String| -> Result<(), Failure> {
        let path = dir.join(file);
        std::fs::write(&path, svg).map_err(|e| Failure {
            code: 1,
            message: format!("cannot write {}: {e}", path.display()),
        })?;
        writeln!(out, "{}", path.display()).map_err(|e| Failure {
            code: 1,
            message: format!("cannot write stdout: {e}"),
        })
    };
    let modes = match &given {
        Some(e) if !paper => vec![e.base.mode],
        _ => sepa::robot::Mode::ALL.to_vec(),
    };
    for mode in modes {
        let result = experiment(mode)?.run()?;
        if paper {
            for figure in sepa::charts::paper::FIGURES
                .iter()
                .filter(|f| f.mode == mode)
            {
                let file = figure.file_name();
                let svg = figure.svg(&result, (720, 520)).map_err(|e| Failure {
                    code: 1,
                    message: format!("{file}: {e}"),
                })?;
                write(&file, svg)?;
            }
            continue;
        }
        for figure in figure_set(mode) {
            let svg = figure.render(&result).map_err(|e| Failure {
                code: 1,
                message: format!("{}: {e}", figure.file),
            })?;
            write(&figure.file, svg)?;
        }
    }
    Ok(())
}

/// The experiment of a figure file: a scenario (an object with a `target`: its law, the default
/// steps and direction) or a view (an experiment spec, as the page's CSV header holds it).
fn experiment_of(value: serde_json::Value) -> Result<sepa::Experiment, Failure> {
    let invalid = |e: sepa::ScenarioError| Failure::usage(e.to_string());
    if value.get("target").is_some() {
        match sepa::scenario::parse(value).map_err(invalid)? {
            sepa::Input::One(s) => Ok(sepa::Experiment::new(s)),
            sepa::Input::Many(_) => Err(Failure::usage(
                "a figure file holds one scenario or one view, not an array",
            )),
        }
    } else {
        sepa::experiment::parse(value).map_err(invalid)
    }
}

/// One SVG file of `sepa figures`.
struct Figure {
    file: String,
    chart: sepa::charts::Chart,
    size: (u32, u32),
    joint: Option<usize>,
    /// Only these motors (torque figures of one motor).
    motors: Option<Vec<sepa::charts::torque::Motor>>,
}

impl Figure {
    fn render(&self, result: &sepa::ExperimentResult) -> Result<String, sepa::charts::ChartError> {
        let options = sepa::charts::Options {
            joint: self.joint,
            ..Default::default()
        };
        match &self.motors {
            Some(motors) => sepa::charts::render_svg(self.size, |root| {
                sepa::charts::with_subtitle(root, result, &options, |area| {
                    sepa::charts::torque::draw_motors(area, result, &options, motors)
                })
                .map(|_| ())
            }),
            None => sepa::charts::svg(self.chart, result, self.size, &options),
        }
    }
}

/// The figures of one mode: every chart with all its panels, then the per-joint and per-motor
/// panels on their own (the paper's one-plot figures).
fn figure_set(mode: sepa::robot::Mode) -> Vec<Figure> {
    use sepa::charts::{torque::Motor, Chart};
    let m = mode.name();
    let motors = Motor::active(mode);
    let mut set = Vec::new();
    for chart in Chart::ALL {
        let panels = match chart {
            Chart::Torque => motors.len() as u32,
            Chart::Lyapunov | Chart::Robot => 1,
            _ => 2,
        };
        // The robot is drawn to scale with equal axes: a squarer figure.
        let height = if chart == Chart::Robot { 720 } else { 500 };
        set.push(Figure {
            file: format!("{m}-{chart}.svg"),
            chart,
            size: (if panels == 1 { 760 } else { 500 * panels }, height),
            joint: None,
            motors: None,
        });
        if chart.is_per_joint() && chart != Chart::Omega {
            for j in 0..2 {
                set.push(Figure {
                    file: format!("{m}-{chart}-q{}.svg", j + 1),
                    chart,
                    size: (640, 480),
                    joint: Some(j),
                    motors: None,
                });
            }
        }
        if chart == Chart::Torque {
            for &motor in &motors {
                set.push(Figure {
                    file: format!("{m}-torque-{}.svg", motor.name()),
                    chart,
                    size: (640, 480),
                    joint: None,
                    motors: Some(vec![motor]),
                });
            }
        }
    }
    set
}

/// `sepa sweep FILE [--svg OUT [--map-scale shared|per]]`: the uniformity map of a sweep spec
/// (FILE `-` is stdin), its heat maps on one colour scale or one per map.
fn sweep(args: &[String]) -> Result<(), Failure> {
    let (mut file, mut svg, mut colours) = (None, None, ColourScale::Shared);
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--svg" => svg = Some(rest.next().ok_or_else(|| Failure::usage(USAGE))?.as_str()),
            "--map-scale" => {
                let name = rest.next().ok_or_else(|| Failure::usage(USAGE))?;
                colours = name
                    .parse()
                    .map_err(|e: sepa::charts::ChartError| Failure::usage(e.to_string()))?;
            }
            f if file.is_none() && (f == "-" || !f.starts_with("--")) => file = Some(f),
            _ => return Err(Failure::usage(USAGE)),
        }
    }
    let file = file.ok_or_else(|| Failure::usage(USAGE))?;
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
        write_uniformity_svg(out, &result, colours)?;
    }
    // A failed cell is a cell of the map (exit 0); stderr says how many, the JSON which and why.
    let failed: usize = result.maps.iter().map(|m| m.failed.len()).sum();
    if failed > 0 {
        let cells = if failed == 1 { "cell" } else { "cells" };
        eprintln!("sepa: {failed} {cells} failed (their maps' `failed` lists say why)");
    }
    write_json(&result)
}

fn design_failure(e: sepa::design::DesignError) -> Failure {
    Failure {
        code: match e {
            sepa::design::DesignError::Invalid(_) => 2,
            _ => 1,
        },
        message: e.to_string(),
    }
}

/// `sepa design FILE|-`: the answer of a design spec; `sepa design --table`: the default design
/// of each law (all six, or `--laws npd,pd`) in each mode, as a Markdown table, then NPD against
/// PD per mode ([`sepa::design::table`]).
fn design(args: &[String]) -> Result<(), Failure> {
    if let [file] = args {
        if file != "--table" {
            let answer = sepa::design::run_json(read_json(Some(file))?).map_err(design_failure)?;
            return write_json(&answer);
        }
    }
    if args.first().map(String::as_str) != Some("--table") {
        return Err(Failure::usage(USAGE));
    }
    let mut laws = sepa::controller::Law::ALL.to_vec();
    let mut budget = sepa::design::DEFAULT_BUDGET;
    for pair in args[1..].chunks(2) {
        match pair {
            [flag, v] if flag == "--laws" => {
                laws = v
                    .split(',')
                    .map(|n| {
                        serde_json::from_value(serde_json::Value::String(n.into()))
                            .map_err(|e| Failure::usage(format!("--laws: {e}")))
                    })
                    .collect::<Result<_, _>>()?;
            }
            [flag, v] if flag == "--budget" => {
                budget = v
                    .parse()
                    .map_err(|_| Failure::usage(format!("--budget must be an integer, got {v}")))?;
            }
            _ => return Err(Failure::usage(USAGE)),
        }
    }
    let modes = [
        sepa::robot::Mode::Serial,
        sepa::robot::Mode::Parallel,
        sepa::robot::Mode::Redundant,
    ];
    let rows = sepa::design::table::run(&modes, &laws, budget).map_err(design_failure)?;
    print!("{}", sepa::design::table::markdown(&rows));
    Ok(())
}

/// `sepa claims`: the claims table, then each law's native cost per default run.
fn claims(args: &[String]) -> Result<(), Failure> {
    let count = match args {
        [] => 64,
        [flag, n] if flag == "--count" => n
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=128).contains(n))
            .ok_or_else(|| Failure::usage(format!("--count must be 1 to 128, got {n}")))?,
        _ => return Err(Failure::usage(USAGE)),
    };
    let claims = sepa::claims::measure(count).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    let mut text = claims.markdown();
    text.push_str(
        "\nCost of one default run (parallel, target (1, 0.5), 1001 samples), median of 200, \
         this machine:\n\n| law | µs per run | × NPD |\n|---|---|---|\n",
    );
    let cost = |law: sepa::controller::Law| {
        let s = sepa::Scenario {
            controller: law,
            ..sepa::Scenario::new(sepa::robot::Mode::Parallel, [1.0, 0.5])
        };
        let mut times: Vec<f64> = (0..200)
            .map(|_| {
                let start = std::time::Instant::now();
                let r = sepa::simulate(&s);
                let dt = start.elapsed().as_secs_f64() * 1e6;
                std::hint::black_box(r).ok();
                dt
            })
            .collect();
        times.sort_by(f64::total_cmp);
        times[times.len() / 2]
    };
    let npd = cost(sepa::controller::Law::Npd);
    for law in sepa::controller::Law::ALL {
        let us = if law == sepa::controller::Law::Npd {
            npd
        } else {
            cost(law)
        };
        text.push_str(&format!("| {} | {us:.0} | {:.2} |\n", law.name(), us / npd));
    }
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| Failure {
            code: 1,
            message: format!("cannot write: {e}"),
        })
}

/// Draws the side-by-side heat maps of `result` into the SVG file `path`.
fn write_uniformity_svg(
    path: &str,
    result: &sepa::sweep::SweepResult,
    colours: ColourScale,
) -> Result<(), Failure> {
    let fail = |message: String| Failure { code: 1, message };
    // 520 px per map and the colour bar (per map: 60 more each); the maps come out roughly
    // square, up to three in a row.
    let n = result.maps.len().clamp(1, 6) as u32;
    let (columns, rows) = (n.min(3), n.div_ceil(3));
    let bars = if colours == ColourScale::PerMap {
        60 * columns
    } else {
        90
    };
    let size = (40 + 520 * columns + bars, 40 + 520 * rows);
    let options = sepa::charts::uniformity::MapOptions {
        scale: 1.0,
        colours,
    };
    let svg = sepa::charts::uniformity::svg_with(result, size, &options)
        .map_err(|e| fail(format!("cannot draw {path}: {e}")))?;
    std::fs::write(path, svg).map_err(|e| fail(format!("cannot write {path}: {e}")))
}
