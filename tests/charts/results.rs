//! The experiment results the tests draw (computed once per mode) and their SVG.

use sepa::charts::{self, Chart, Options};
use sepa::controller::Law;
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::robot::Mode;
use std::sync::OnceLock;

pub fn default_result(mode: Mode) -> &'static ExperimentResult {
    static RESULTS: OnceLock<Vec<ExperimentResult>> = OnceLock::new();
    let all = RESULTS.get_or_init(|| {
        Mode::ALL
            .iter()
            .map(|&m| Experiment::playground_default(m).run().unwrap())
            .collect()
    });
    &all[Mode::ALL.iter().position(|&m| m == mode).unwrap()]
}

pub fn svg(chart: Chart, result: &ExperimentResult, joint: Option<usize>) -> String {
    let options = Options {
        joint,
        ..Options::default()
    };
    charts::svg(chart, result, (900, 500), &options).unwrap()
}

pub fn custom(mode: Mode, lambda: [f64; 2], steps: Vec<f64>, laws: Vec<Law>) -> ExperimentResult {
    let mut e = Experiment::playground_default(mode);
    e.study.base.params[sepa::controller::npd::LAMBDA] = lambda;
    e.steps = steps;
    e.study.set_laws(&laws);
    e.run().unwrap()
}

pub fn svg_of(chart: Chart, result: &ExperimentResult) -> String {
    svg(chart, result, None)
}
