//! Reading a link: [`from_query`], the view state a query asks for, every parameter that cannot
//! be taken as given at its default (or left out) with a [`Refusal`] saying why. A parameter
//! given twice is read at its first occurrence, as `URLSearchParams.get` does.

use super::text::{clip, decode, parse_list, parse_number};
use super::{Reading, Refusal, ViewState, MAP_AXES, MAP_DIRECTIONS, MAP_SCALES, PRESETS, VIEWS};
use crate::contender::{Contender, CONTENDERS_MAX, LABEL_MAX};
use crate::controller::{Law, ParamId};
use crate::robot::{Mode, RobotFields};
use crate::scenario::{Disturbance, Reference};
use std::collections::BTreeMap;

/// The parameters the grammar knows besides the line-up's `cN` and `cN.<name>`.
const KNOWN: [&str; 26] = [
    "mode",
    "controller",
    "kp",
    "kv",
    "lambda",
    "k",
    "direction",
    "q0",
    "steps",
    "tend",
    "gravityCompensation",
    "torqueLimit",
    "controlRate",
    "delay",
    "encoder",
    "velocityFilterHz",
    "reference",
    "width",
    "gap",
    "load",
    "disturbances",
    "embed",
    "view",
    "mapScale",
    "mapDirection",
    "mapAxis",
];

/// The query's parameters, decoded, in order.
struct Query {
    pairs: Vec<(String, String)>,
}

impl Query {
    fn new(search: &str) -> Self {
        let search = search.strip_prefix('?').unwrap_or(search);
        let pairs = search
            .split('&')
            .filter(|p| !p.is_empty())
            .map(|pair| {
                let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
                (decode(key), decode(value))
            })
            .collect();
        Query { pairs }
    }

    /// The first value of `key`.
    fn get(&self, key: &str) -> Option<&str> {
        self.pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

/// The refusals of one reading.
struct Refusals(Vec<Refusal>);

impl Refusals {
    /// `param`'s value `value` refused for `path`: `why`, then `fallback`.
    fn add(&mut self, path: &str, param: &str, value: &str, why: &str, fallback: &str) {
        self.0.push(Refusal {
            path: path.into(),
            param: param.into(),
            text: format!("the link's {param}=“{}” {why}", clip(value)),
            fallback: fallback.into(),
        });
    }
}

const DEFAULT: &str = "using the default";

/// The view state `search` (a query string, with or without its `?`) asks for, and each
/// parameter refused: not a value the field takes (`kp=9,x`, `mode=fast`), a field that means
/// nothing without another (`delay` without `controlRate`), a contender's parameter its law
/// does not have, or a parameter the grammar does not know. Values the core would refuse
/// (a negative gain) are the core's to refuse: this reads the link's shape.
pub fn from_query(search: &str) -> Reading {
    let q = Query::new(search);
    let mut state = ViewState::default();
    let mut refused = Refusals(Vec::new());
    let r = &mut refused;
    let mut preset = None;
    if let Some(v) = q.get("mode") {
        match Mode::EVERY.into_iter().find(|m| m.name() == v) {
            Some(m) => state.mode = m,
            None => r.add(
                "mode",
                "mode",
                v,
                "is not one of parallel, redundant, serial, arm",
                DEFAULT,
            ),
        }
    }
    if let Some(v) = q.get("controller") {
        match PRESETS.iter().find(|(name, _)| *name == v) {
            Some((_, laws)) => preset = Some(*laws),
            None => r.add(
                "controller",
                "controller",
                v,
                "is not one of npd, pd, both",
                DEFAULT,
            ),
        }
    }
    for (name, field) in [
        ("kp", &mut state.kp),
        ("kv", &mut state.kv),
        ("lambda", &mut state.lambda),
        ("k", &mut state.k),
        ("direction", &mut state.direction),
        ("q0", &mut state.q0),
    ] {
        if let Some(v) = q.get(name) {
            match parse_list(v, Some(2)) {
                Ok(x) => *field = [x[0], x[1]],
                Err(why) => r.add(
                    name,
                    name,
                    v,
                    &format!("is not two numbers ({why})"),
                    DEFAULT,
                ),
            }
        }
    }
    if let Some(v) = q.get("steps") {
        match parse_list(v, None) {
            Ok(x) => state.steps = x,
            Err(why) => r.add("steps", "steps", v, &format!("was refused: {why}"), DEFAULT),
        }
    }
    state.contenders = match read_contenders(&q, r) {
        Some(lineup) => lineup,
        None => preset
            .map(|laws| laws.iter().map(|&l| Contender::of(l)).collect())
            .unwrap_or(state.contenders),
    };
    if let Some(v) = q.get("tend") {
        match parse_number(v) {
            Some(x) => state.tend = x,
            None => r.add("tend", "tend", v, "is not a number", DEFAULT),
        }
    }
    read_robot(&q, &mut state, r);
    read_realtime(&q, &mut state, r);
    read_inputs(&q, &mut state, r);
    read_layout(&q, &mut state, r);
    for (key, value) in &q.pairs {
        let robot_key = key.starts_with("robot.");
        if !KNOWN.contains(&key.as_str()) && contender_key(key).is_none() && !robot_key {
            r.add(
                "",
                key,
                value,
                "is not a parameter of the playground's links",
                "ignored",
            );
        }
    }
    let mut given = BTreeMap::new();
    for (key, value) in &q.pairs {
        given.entry(key.clone()).or_insert_with(|| value.clone());
    }
    Reading {
        state,
        refusals: refused.0,
        given,
    }
}

/// `c2` → (2, None), `c2.kv` → (2, Some("kv")); any other key → None.
fn contender_key(key: &str) -> Option<(u64, Option<&str>)> {
    let rest = key.strip_prefix('c')?;
    let (number, field) = match rest.split_once('.') {
        Some((n, f)) => (n, Some(f)),
        None => (rest, None),
    };
    if number.is_empty() || !number.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    Some((number.parse().unwrap_or(u64::MAX), field))
}

/// A contender's parameters in a link: (its field, `None` for `cN` itself; the parameter's
/// name; its value).
type ContenderParams<'a> = Vec<(Option<&'a str>, &'a str, &'a str)>;

/// The line-up a link asks for in c1, c2, … (in number order, up to [`CONTENDERS_MAX`]; a gap
/// in the numbers closes), or None when it has no `cN`. A broken law is NPD, a broken
/// parameter the shared one, a label too long dropped, each refused.
fn read_contenders(q: &Query, r: &mut Refusals) -> Option<Vec<Contender>> {
    let mut numbered: BTreeMap<u64, ContenderParams> = BTreeMap::new();
    for (key, value) in &q.pairs {
        if let Some((n, field)) = contender_key(key) {
            numbered
                .entry(n)
                .or_default()
                .push((field, key.as_str(), value.as_str()));
        }
    }
    if numbered.is_empty() {
        return None;
    }
    let mut lineup = Vec::new();
    for (k, fields) in numbered {
        if lineup.len() >= CONTENDERS_MAX {
            r.0.push(Refusal {
                path: "contenders".into(),
                param: format!("c{k}"),
                text: format!("the link asks for more than {CONTENDERS_MAX}"),
                fallback: format!("only the first {CONTENDERS_MAX} were loaded"),
            });
            break;
        }
        let at = format!("contenders[{}]", lineup.len());
        let key = format!("c{k}");
        let named = fields.iter().find(|(f, _, _)| f.is_none());
        let law = named.and_then(|(_, _, v)| Law::ALL.into_iter().find(|l| l.name() == *v));
        if law.is_none() {
            let why = match named {
                None => "is missing".to_string(),
                Some(_) => format!("is not one of {}", Law::ALL.map(Law::name).join(", ")),
            };
            r.add(
                &format!("{at}.law"),
                &key,
                named.map_or("", |(_, _, v)| v),
                &why,
                "using npd",
            );
        }
        let law = law.unwrap_or(Law::Npd);
        let mut contender = Contender::of(law);
        for &(field, param, value) in &fields {
            let Some(field) = field else { continue };
            if field == "label" {
                if value.chars().count() > LABEL_MAX {
                    let why = format!("is longer than {LABEL_MAX} characters");
                    r.add(&format!("{at}.label"), param, value, &why, "no label");
                } else if !value.trim().is_empty() {
                    contender.label = Some(value.trim().into());
                }
            } else if let Some(id) = law.parameters().find(|id| id.name() == field) {
                match parse_list(value, Some(2)) {
                    Ok(x) => contender.set(id, Some([x[0], x[1]])),
                    Err(why) => r.add(
                        &format!("{at}.{field}"),
                        param,
                        value,
                        &format!("is not two numbers ({why})"),
                        "using the shared value",
                    ),
                }
            } else {
                let names: Vec<&str> = law.parameters().map(ParamId::name).collect();
                let why = format!(
                    "is not a parameter of {} ({})",
                    law.name(),
                    names.join(", ")
                );
                r.add(&format!("{at}.law"), param, value, &why, "ignored");
            }
        }
        lineup.push(contender);
    }
    Some(lineup)
}

/// The robot's parameters of SPEC §17 (`robot.NAME`, the mode's fields) and
/// `gravityCompensation`; another robot's field, or a value of the wrong shape, is refused.
fn read_robot(q: &Query, state: &mut ViewState, r: &mut Refusals) {
    let own = RobotFields::names(state.mode);
    for (key, value) in &q.pairs {
        let Some(name) = key.strip_prefix("robot.") else {
            continue;
        };
        if !own.contains(&name) {
            let whose = if state.mode.is_sepa() {
                "the SEPA"
            } else {
                "the arm"
            };
            let why = format!(
                "is not a parameter of {whose} in mode {} ({})",
                state.mode.name(),
                own.join(", ")
            );
            r.add("robot", key, value, &why, "ignored");
            continue;
        }
        if state.robot.get(name).is_some() {
            continue; // the first occurrence counts
        }
        let pair = RobotFields::defaults(state.mode)
            .get(name)
            .is_some_and(|d| d.len() == 2);
        let read = if pair {
            parse_list(value, Some(2)).map_err(|why| format!("is not two numbers ({why})"))
        } else {
            parse_number(value)
                .map(|x| vec![x])
                .ok_or_else(|| "is not a number".to_string())
        };
        match read {
            Ok(v) => {
                state.robot.set(name, &v);
            }
            Err(why) => r.add(&format!("robot.{name}"), key, value, &why, DEFAULT),
        }
    }
    if let Some(v) = q.get("gravityCompensation") {
        match v {
            "true" => state.gravity_compensation = true,
            "false" => state.gravity_compensation = false,
            _ => r.add(
                "gravityCompensation",
                "gravityCompensation",
                v,
                "is not true or false",
                DEFAULT,
            ),
        }
    }
}

/// The real-time fields of SPEC §12; one that means nothing without another (a delay without a
/// rate, a filter without an encoder and a rate) is refused and off.
fn read_realtime(q: &Query, state: &mut ViewState, r: &mut Refusals) {
    if let Some(v) = q.get("torqueLimit") {
        let count = state.mode.motor_count();
        match parse_list(v, Some(count)) {
            Ok(x) => state.torque_limit = Some(x),
            Err(why) => {
                let what = if count == 2 {
                    "two numbers, one per motor (shoulder, elbow)"
                } else {
                    "three numbers"
                };
                r.add(
                    "torqueLimit",
                    "torqueLimit",
                    v,
                    &format!("is not {what} ({why})"),
                    DEFAULT,
                )
            }
        }
    }
    for name in ["controlRate", "delay", "encoder", "velocityFilterHz"] {
        let Some(v) = q.get(name) else { continue };
        let Some(x) = parse_number(v) else {
            r.add(name, name, v, "is not a number", DEFAULT);
            continue;
        };
        let whole = x.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&x);
        match name {
            "controlRate" => state.control_rate = Some(x),
            "velocityFilterHz" => state.velocity_filter_hz = Some(x),
            _ if !whole => r.add(name, name, v, "is not a whole number", DEFAULT),
            "delay" => state.delay = x as u32,
            _ => state.encoder = Some(x as u32),
        }
    }
    if state.delay != 0 && state.control_rate.is_none() {
        let why = "was refused: Delay needs a Control rate (it counts control periods)";
        r.add("delay", "delay", q.get("delay").unwrap_or(""), why, DEFAULT);
        state.delay = 0;
    }
    if state.velocity_filter_hz.is_some()
        && (state.encoder.is_none() || state.control_rate.is_none())
    {
        let why = "was refused: Velocity filter needs an Encoder and a Control rate (it filters the velocity estimated from the encoder at each control instant)";
        r.add(
            "velocityFilterHz",
            "velocityFilterHz",
            q.get("velocityFilterHz").unwrap_or(""),
            why,
            DEFAULT,
        );
        state.velocity_filter_hz = None;
    }
}

/// The inputs of SPEC §11: the reference (a double pulse's width and gap with it), the load and
/// one disturbance pulse.
fn read_inputs(q: &Query, state: &mut ViewState, r: &mut Refusals) {
    if let Some(kind) = q.get("reference") {
        match kind {
            "step" => state.reference = Reference::Step,
            "doublePulse" => {
                let width = q.get("width").unwrap_or("");
                let gap = q.get("gap").unwrap_or("");
                match (parse_number(width), parse_number(gap)) {
                    (None, _) => r.add(
                        "reference.width",
                        "width",
                        width,
                        "is not a number",
                        DEFAULT,
                    ),
                    (_, None) => r.add("reference.gap", "gap", gap, "is not a number", DEFAULT),
                    (Some(width), Some(gap)) => {
                        state.reference = Reference::DoublePulse { width, gap }
                    }
                }
            }
            _ => r.add(
                "reference",
                "reference",
                kind,
                "is not step or doublePulse",
                DEFAULT,
            ),
        }
    }
    if let Some(v) = q.get("load") {
        match parse_list(v, Some(2)) {
            Ok(x) => state.load = [x[0], x[1]],
            Err(why) => r.add(
                "load",
                "load",
                v,
                &format!("is not two numbers ({why})"),
                DEFAULT,
            ),
        }
    }
    if let Some(v) = q.get("disturbances") {
        match parse_list(v, Some(4)) {
            Ok(x) => {
                state.disturbances = vec![Disturbance {
                    t: x[0],
                    duration: x[1],
                    torque: [x[2], x[3]],
                }]
            }
            Err(why) => r.add(
                "disturbances",
                "disturbances",
                v,
                &format!("is not four numbers: t, duration, torque 1, torque 2 ({why})"),
                DEFAULT,
            ),
        }
    }
}

/// The layout: `embed=1`, `view=NAME`, and the map's choices (blanks in a value ignored).
fn read_layout(q: &Query, state: &mut ViewState, r: &mut Refusals) {
    state.embed = q.get("embed") == Some("1");
    if let Some(v) = q.get("view") {
        if VIEWS.contains(&v) {
            state.view = Some(v.into());
        } else {
            let why = format!("is not one of {}", VIEWS.join(", "));
            r.add("view", "view", v, &why, "showing the whole playground");
        }
    }
    for (name, choices, field) in [
        ("mapScale", &MAP_SCALES[..], &mut state.map_scale),
        (
            "mapDirection",
            &MAP_DIRECTIONS[..],
            &mut state.map_direction,
        ),
        ("mapAxis", &MAP_AXES[..], &mut state.map_axis),
    ] {
        let Some(v) = q.get(name) else { continue };
        let compact: String = v.chars().filter(|c| !c.is_whitespace()).collect();
        match choices.iter().find(|c| **c == compact) {
            Some(c) => *field = (*c).into(),
            None => r.add(
                name,
                name,
                v,
                &format!("is not one of {}", choices.join(", ")),
                DEFAULT,
            ),
        }
    }
}
