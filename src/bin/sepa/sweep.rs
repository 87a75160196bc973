//! `sepa sweep FILE|- [--svg OUT [--map-scale shared|per]]`: the uniformity map of a sweep spec
//! as JSON on stdout, and its heat maps as SVG, on one colour scale or one per map.

use crate::io::{read_json, write_json, Failure, Threads};
use clap::builder::PossibleValuesParser;
use sepa::charts::colour_scale::ColourScale;

/// Map overshoot, settling time and peak torque over the workspace
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Runs the uniformity map of a sweep spec: the worst overshoot, the settling\n\
                  time and the peak motor torque of a step response in every cell of a d0 × step\n\
                  grid (or of a y axis of control rates, encoder resolutions or torque limits),\n\
                  per law or contender. Writes the result as JSON to stdout and, with --svg, its\n\
                  heat maps. The cells are spread over the threads; the output does not depend\n\
                  on how many.",
    after_help = "Example:\n  echo '{\"mode\": \"serial\"}' | sepa sweep - --svg map.svg > map.json"
)]
pub struct Args {
    /// The sweep spec (JSON); `-` reads stdin
    #[arg(value_name = "FILE|-")]
    file: String,
    /// Also draw the heat maps into this SVG file
    #[arg(long, value_name = "OUT")]
    svg: Option<String>,
    /// One colour scale shared by the maps, or one per map
    #[arg(long, value_name = "SCALE", default_value = "shared",
          value_parser = PossibleValuesParser::new(["shared", "per"]))]
    map_scale: String,
    #[command(flatten)]
    threads: Threads,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let colours: ColourScale = args
        .map_scale
        .parse()
        .map_err(|e: sepa::charts::ChartError| Failure::usage(e.to_string()))?;
    let spec = sepa::sweep::parse(read_json(Some(&args.file))?)
        .map_err(|e| Failure::usage(e.to_string()))?;
    let result = args
        .threads
        .run(|| spec.run(), || spec.run_parallel())?
        .map_err(|e| Failure {
            code: match e {
                sepa::sweep::SweepError::Invalid(_) => 2,
                _ => 1,
            },
            message: e.to_string(),
        })?;
    if let Some(out) = &args.svg {
        write_uniformity_svg(out, &result, colours)?;
    }
    write_json(&result)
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
