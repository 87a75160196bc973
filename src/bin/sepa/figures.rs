//! `sepa figures [FILE|- | --link QUERY] [--paper] --out DIR`: the SVG figures of an
//! experiment, one file each, every written path printed on its own line.

use crate::io::{read_json, Failure};
use clap::builder::NonEmptyStringValueParser;
use std::io::Write;

/// Draw the figures of an experiment as SVG files
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Draws SVG figures into DIR (created if missing) and prints each written path\n\
                  on its own line. Without --paper: the figure set (MODE-CHART[-PART].svg) of\n\
                  the playground's default experiment for every mode, or of the given experiment\n\
                  for its mode. With --paper: the paper's Figs. 3–21, one file each\n\
                  (fig03-parallel-link-BD.svg, …), captioned as in the paper, each in its\n\
                  figure's mode with the given experiment's gains, steps and laws (default: the\n\
                  playground's).",
    after_help = "Example:\n  sepa figures --link '?mode=serial&c1=npd&c2=pd&steps=0.5,1' --out figures"
)]
pub struct Args {
    /// A scenario (an object with a `target`) or a view (an experiment spec) in JSON; `-` reads
    /// stdin
    #[arg(value_name = "FILE|-", conflicts_with = "link")]
    file: Option<String>,
    /// A permalink's query string (or the whole URL) instead of a file
    #[arg(long, value_name = "QUERY", value_parser = NonEmptyStringValueParser::new())]
    link: Option<String>,
    /// The paper's Figs. 3–21 instead of the figure set
    #[arg(long)]
    paper: bool,
    /// The directory to write into (created if missing)
    #[arg(long, value_name = "DIR", value_parser = NonEmptyStringValueParser::new())]
    out: String,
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

/// Writes the figures of `args` (the long help above says which).
pub fn run(args: Args) -> Result<(), Failure> {
    let paper = args.paper;
    let source = match (args.file, args.link) {
        (Some(file), _) => Source::File(file),
        (None, Some(link)) => Source::Link(link),
        (None, None) => Source::Default,
    };
    let dir = std::path::PathBuf::from(args.out);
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
        e.study.base.mode = mode;
        e.validate().map_err(|e| Failure::usage(e.to_string()))?;
        Ok(e)
    };
    std::fs::create_dir_all(&dir)
        .map_err(|e| Failure::run(format!("cannot create {}: {e}", dir.display())))?;
    let mut out = std::io::stdout().lock();
    let mut write = |file: &str, svg: String| -> Result<(), Failure> {
        let path = dir.join(file);
        std::fs::write(&path, svg)
            .map_err(|e| Failure::run(format!("cannot write {}: {e}", path.display())))?;
        writeln!(out, "{}", path.display())
            .map_err(|e| Failure::run(format!("cannot write stdout: {e}")))
    };
    let modes = match &given {
        Some(e) if !paper => vec![e.study.base.mode],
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
                let svg = figure
                    .svg(&result, (720, 520))
                    .map_err(|e| Failure::run(format!("{file}: {e}")))?;
                write(&file, svg)?;
            }
            continue;
        }
        for figure in figure_set(mode) {
            let svg = figure
                .render(&result)
                .map_err(|e| Failure::run(format!("{}: {e}", figure.file)))?;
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
