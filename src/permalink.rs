//! A page's permalink as an experiment: the query string the playground writes
//! (`?mode=serial&controller=both&kp=9,9&steps=0.5,1&tend=10`, SPEC §8 and §14) read into the
//! [`ExperimentSpec`](crate::experiment::ExperimentSpec) JSON the page computes, so
//! `sepa figures --link QUERY` draws what the page showed.
//!
//! `controller=npd|pd|both` becomes `controllers`, `tend` becomes `tEnd`; the line-up
//! `c1=npd&c2=pd&c2.kv=9,9&c2.label=…` becomes `contenders` (in number order, each `cN.<name>` a
//! field of contender N: `label` as text, the rest as numbers), which wins over `controller`;
//! `embed` and `view` only lay the page out and are skipped; any other parameter keeps its name (the scenario's JSON
//! names, SPEC §14), a comma list becoming an array of numbers. Validation is the experiment's:
//! its errors name the field (`kp[1] must be > 0, got -3`).
//!
//! The inputs of SPEC §11 are written flat by the page: `reference=doublePulse&width=0.5&gap=0.5`
//! becomes `"reference": {"kind": "doublePulse", "width": 0.5, "gap": 0.5}` (`reference=step`
//! the default), and `disturbances=t,duration,u1,u2` (4 numbers per pulse, s, s, N·m, N·m)
//! becomes `[{"t", "duration", "torque": [u1, u2]}]`. The real-time fields of SPEC §12 keep
//! their JSON names (`controlRate=500`, `torqueLimit=20,20,20`).

use crate::experiment::{self, Experiment};
use crate::scenario::ScenarioError;
use serde_json::{Map, Value};
use std::collections::BTreeMap;

/// Reads a permalink's query (with or without the leading `?`, or a whole URL) into a
/// validated experiment.
///
/// # Errors
/// A parameter that is not valid percent-encoding or not a number where one is needed
/// (`kp: “9,x” is not a list of numbers`), or the experiment's own validation error.
pub fn parse(link: &str) -> Result<Experiment, ScenarioError> {
    experiment::parse(Value::Object(spec_json(link)?))
}

/// The experiment spec JSON of a permalink's query, not yet validated.
///
/// # Errors
/// As [`parse`], before validation.
pub fn spec_json(link: &str) -> Result<Map<String, Value>, ScenarioError> {
    let query = link.split_once('?').map_or(link, |(_, q)| q);
    let query = query.split_once('#').map_or(query, |(q, _)| q);
    let mut spec = Map::new();
    let mut contenders: BTreeMap<u32, Map<String, Value>> = BTreeMap::new();
    // The double pulse's width and gap, wherever they stand in the query.
    let mut pulse: Map<String, Value> = Map::new();
    for pair in query.split('&').filter(|p| !p.is_empty()) {
        let (key, raw) = pair.split_once('=').unwrap_or((pair, ""));
        let key = decode(key)?;
        let text = decode(raw)?;
        let shape = |rule: &str| ScenarioError::Invalid {
            path: key.clone(),
            rule: rule.into(),
            value: format!("{text:?}"),
        };
        let numbers = || -> Result<Vec<Value>, ScenarioError> {
            text.split(',')
                .map(|s| {
                    s.trim()
                        .replace('\u{2212}', "-")
                        .parse::<f64>()
                        .map_err(|_| shape("a list of numbers"))
                        .and_then(|v| {
                            serde_json::Number::from_f64(v).ok_or_else(|| shape("finite"))
                        })
                        .map(Value::Number)
                })
                .collect()
        };
        if let Some((n, field)) = contender_key(&key) {
            let value = match field {
                None => ("law", Value::String(text.clone())),
                Some("label") => ("label", Value::String(text.clone())),
                Some(name) => (name, Value::Array(numbers()?)),
            };
            contenders
                .entry(n)
                .or_default()
                .insert(value.0.into(), value.1);
            continue;
        }
        match key.as_str() {
            "embed" | "view" => {}
            "mode" => {
                spec.insert(key.clone(), Value::String(text.clone()));
            }
            "controller" => {
                let laws = match text.as_str() {
                    "both" => vec!["npd", "pd"],
                    one => vec![one],
                };
                spec.insert(
                    "controllers".into(),
                    laws.into_iter().map(Value::from).collect(),
                );
            }
            "steps" => {
                spec.insert(key.clone(), Value::Array(numbers()?));
            }
            "reference" => {
                pulse.insert("kind".into(), Value::String(text.clone()));
            }
            "width" | "gap" => {
                let mut v = numbers()?;
                if v.len() != 1 {
                    return Err(shape("one number"));
                }
                pulse.insert(key.clone(), v.remove(0));
            }
            "disturbances" => {
                let v = numbers()?;
                if v.len() % 4 != 0 {
                    return Err(shape(
                        "4 numbers per pulse: t, duration, torque 1, torque 2",
                    ));
                }
                let pulses = v
                    .chunks(4)
                    .map(|p| {
                        serde_json::json!({"t": p[0], "duration": p[1], "torque": [p[2], p[3]]})
                    })
                    .collect();
                spec.insert(key.clone(), Value::Array(pulses));
            }
            "tend" => {
                let mut v = numbers()?;
                if v.len() != 1 {
                    return Err(shape("one number"));
                }
                spec.insert("tEnd".into(), v.remove(0));
            }
            _ => {
                let mut v = numbers()?;
                let value = if v.len() == 1 && !text.contains(',') {
                    v.remove(0)
                } else {
                    Value::Array(v)
                };
                spec.insert(key.clone(), value);
            }
        }
    }
    if !contenders.is_empty() {
        let lineup = contenders.into_values().map(Value::Object).collect();
        spec.insert("contenders".into(), Value::Array(lineup));
    }
    // A width or gap without `reference` is the experiment's to refuse (`reference.width`).
    if !pulse.is_empty() {
        spec.insert("reference".into(), Value::Object(pulse));
    }
    Ok(spec)
}

/// `c2` → (2, None), `c2.kv` → (2, Some("kv")); any other key → None.
fn contender_key(key: &str) -> Option<(u32, Option<&str>)> {
    let rest = key.strip_prefix('c')?;
    let (number, field) = match rest.split_once('.') {
        Some((n, f)) => (n, Some(f)),
        None => (rest, None),
    };
    if number.is_empty() || !number.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    Some((number.parse().ok()?, field))
}

/// Percent-decoding of a query component (`+` is a space).
fn decode(text: &str) -> Result<String, ScenarioError> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = text
                    .get(i + 1..i + 3)
                    .and_then(|h| u8::from_str_radix(h, 16).ok());
                out.push(hex.ok_or_else(|| ScenarioError::Invalid {
                    path: "link".into(),
                    rule: "percent-encoded (%XX)".into(),
                    value: format!("{text:?}"),
                })?);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| ScenarioError::Invalid {
        path: "link".into(),
        rule: "UTF-8".into(),
        value: format!("{text:?}"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::Law;
    use crate::robot::Mode;

    #[test]
    fn a_page_link_reads_back_as_its_experiment() {
        let e = parse("https://x/?mode=serial&controller=pd&kp=9,12.5&kv=4.5,3.25&lambda=2,2&k=2,2&direction=1,-1&q0=0,1.5707963267948966&steps=0.5%2C1&tend=7&embed=1&view=phase").unwrap();
        assert_eq!(e.study.base.mode, Mode::Serial);
        assert_eq!(e.study.laws(), vec![Law::Pd]);
        assert_eq!(e.study.base.params[crate::controller::KP], [9.0, 12.5]);
        assert_eq!(e.study.base.params[crate::controller::KV], [4.5, 3.25]);
        assert_eq!(e.study.base.q0, [0.0, std::f64::consts::FRAC_PI_2]);
        assert_eq!(e.steps, vec![0.5, 1.0]);
        assert_eq!(e.study.base.t_end, 7.0);
        let both = parse("mode=parallel&controller=both").unwrap();
        assert_eq!(both.study.laws(), vec![Law::Npd, Law::Pd]);
    }

    #[test]
    fn a_line_up_link_reads_back_as_its_contenders() {
        let e = parse("?mode=parallel&controller=pd&c1=npd&c3=lewis&c3.beta=2.5,1.5&c2=pd&c2.kv=9,9&c2.label=PD%2C%20Kv%C2%B72&steps=1").unwrap();
        let lineup = &e.study.lineup;
        let laws: Vec<Law> = lineup.iter().map(|c| c.law).collect();
        assert_eq!(
            laws,
            [Law::Npd, Law::Pd, Law::Lewis],
            "cN wins over controller"
        );
        assert_eq!(lineup[1].get(crate::controller::KV), Some([9.0, 9.0]));
        assert_eq!(lineup[1].label.as_deref(), Some("PD, Kv·2"));
        assert_eq!(
            lineup[2].get(crate::controller::lewis::BETA),
            Some([2.5, 1.5])
        );
        assert_eq!(lineup[0].get(crate::controller::KV), None);
        let err = parse("?mode=parallel&c1=pd&c1.kv=-1,9").unwrap_err();
        assert_eq!(err.to_string(), "contenders[0].kv[0] must be ≥ 0, got -1");
    }

    #[test]
    fn the_page_inputs_and_real_time_fields_read_back() {
        use crate::scenario::{Disturbance, Reference};
        let e = parse(
            "?mode=parallel&width=0.4&reference=doublePulse&gap=0.8&load=1,-0.5\
             &disturbances=6,0.25,3,-2&controlRate=500&delay=1&encoder=4096\
             &velocityFilterHz=50&torqueLimit=20,25,30",
        )
        .unwrap();
        assert_eq!(
            e.study.base.reference,
            Reference::DoublePulse {
                width: 0.4,
                gap: 0.8
            }
        );
        assert_eq!(e.study.base.load, [1.0, -0.5]);
        let pulse = Disturbance {
            t: 6.0,
            duration: 0.25,
            torque: [3.0, -2.0],
        };
        assert_eq!(e.study.base.disturbances, vec![pulse]);
        assert_eq!(e.study.base.control_rate, Some(500.0));
        assert_eq!((e.study.base.delay, e.study.base.encoder), (1, Some(4096)));
        assert_eq!(e.study.base.velocity_filter_hz, Some(50.0));
        assert_eq!(e.study.base.torque_limit, Some([20.0, 25.0, 30.0]));
        let step = parse("?mode=serial&reference=step").unwrap();
        assert_eq!(step.study.base.reference, Reference::Step);
        let err = parse("?mode=serial&disturbances=1,2,3").unwrap_err();
        assert_eq!(
            err.to_string(),
            "disturbances must be 4 numbers per pulse: t, duration, torque 1, torque 2, got \"1,2,3\""
        );
        let err = parse("?mode=serial&reference=doublePulse&width=-1&gap=0").unwrap_err();
        assert_eq!(err.to_string(), "reference.width must be > 0, got -1");
    }

    #[test]
    fn a_broken_link_names_the_parameter() {
        let err = parse("?mode=serial&kp=9,x").unwrap_err();
        assert_eq!(err.to_string(), "kp must be a list of numbers, got \"9,x\"");
        let err = parse("?mode=serial&kp=9,-3").unwrap_err();
        assert_eq!(err.to_string(), "kp[1] must be > 0, got -3");
        let err = parse("?mode=serial&steps=1%ZZ").unwrap_err();
        assert!(
            err.to_string().starts_with("link must be percent-encoded"),
            "{err}"
        );
    }
}
