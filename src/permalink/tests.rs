use super::*;
use crate::contender::CONTENDERS_MAX;
use crate::controller::{armstrong, lewis, pid, seraji};
use crate::robot::RobotFields;
use crate::scenario::{Disturbance, Reference};

/// A view state with every field away from its default.
fn everything() -> ViewState {
    let pd = Contender::of(Law::Pd)
        .with(KV, [9.0, 8.5])
        .labelled("PD, Kv = 9 & 8.5 · ü");
    let lewis = Contender::of(Law::Lewis)
        .with(lewis::BETA, [2.5, 1.5])
        .with(lewis::E0, [0.1, 1e-7]);
    let armstrong = Contender::of(Law::Armstrong)
        .with(KP, [12.0, 13.0])
        .with(armstrong::DKP, [1.0, 2.0])
        .with(armstrong::DKV, [0.5, 0.25])
        .with(armstrong::E_SWITCH, [0.3, 0.4]);
    let seraji = Contender::of(Law::Seraji)
        .with(seraji::OMEGA0, [1.5, 2.0])
        .with(seraji::E_MAX, [0.5, 0.75]);
    let pid = Contender::of(Law::Pid).with(pid::KI, [3.0, 4.0]);
    let npd = Contender::of(Law::Npd)
        .with(npd::LAMBDA, [3.0, 3.5])
        .with(npd::K, [4.0, 4.5])
        .with(KP, [20.0, 21.0]);
    ViewState {
        mode: Mode::Serial,
        contenders: vec![npd, pd, pid, seraji, armstrong, lewis],
        kp: [12.5, 9.0],
        kv: [4.5, 3.25],
        lambda: [3.0, 2.0],
        k: [2.0, 8.0],
        steps: (1..=20)
            .map(|i| -(1.0 + i as f64 / 100.0) * 1.2345678901234567e-6)
            .collect(),
        direction: [-1.0, 0.0],
        q0: [0.0, 0.12345678901234568],
        tend: 6.5,
        robot: RobotFields {
            inertia: Some([3.5, 1.25]),
            coupling: Some(0.75),
            link: Some(1.2),
            ..RobotFields::default()
        },
        gravity_compensation: true,
        torque_limit: Some(vec![20.0, 25.0, 30.0]),
        control_rate: Some(500.0),
        delay: 2,
        encoder: Some(4096),
        velocity_filter_hz: Some(50.0),
        reference: Reference::DoublePulse {
            width: 0.4,
            gap: 0.8,
        },
        load: [1.0, -0.5],
        disturbances: vec![Disturbance {
            t: 6.0,
            duration: 0.25,
            torque: [3.0, -2.0],
        }],
        embed: true,
        view: Some("phase".into()),
        map_scale: "per".into(),
        map_direction: "1,-1".into(),
        map_axis: "controlRate".into(),
    }
}

#[test]
fn every_field_of_the_view_state_round_trips_through_a_link() {
    let state = everything();
    let query = to_query(&state);
    let back = from_query(&query);
    assert_eq!(back.refusals, vec![], "{query}");
    assert_eq!(back.state, state, "{query}");
    // And each field alone, against the default: no field is written as another's.
    let default = ViewState::default();
    assert_eq!(from_query(&to_query(&default)).state, default);
    let json = |s: &ViewState| serde_json::to_value(s).unwrap();
    let all = json(&state);
    for (name, value) in all.as_object().unwrap() {
        let mut one = json(&default);
        one[name] = value.clone();
        if name == "delay" {
            one["controlRate"] = all["controlRate"].clone(); // a delay needs a rate
        }
        if name == "velocityFilterHz" {
            (one["controlRate"], one["encoder"]) =
                (all["controlRate"].clone(), all["encoder"].clone());
        }
        let one: ViewState = serde_json::from_value(one).unwrap();
        let back = from_query(&to_query(&one));
        assert_eq!(back.refusals, vec![], "{name}");
        assert_eq!(back.state, one, "{name}: {}", to_query(&one));
    }
}

#[test]
fn the_arms_robot_compensation_and_two_limits_round_trip_and_another_robots_field_is_refused() {
    let arm = ViewState {
        mode: Mode::Arm,
        robot: RobotFields {
            masses: Some([2.0, 1.0]),
            com: Some([0.5, 0.25]),
            gravity: Some(1.62),
            ..RobotFields::default()
        },
        gravity_compensation: false,
        torque_limit: Some(vec![40.0, 20.0]),
        ..ViewState::default()
    };
    let query = to_query(&arm);
    assert!(
        query.contains("robot.masses=2,1&robot.com=0.5,0.25&robot.gravity=1.62&gravityCompensation=false&torqueLimit=40,20"),
        "{query}"
    );
    let back = from_query(&query);
    assert_eq!(back.refusals, vec![]);
    assert_eq!(back.state, arm);
    let spec = arm.experiment_spec();
    assert_eq!(spec["robot"]["masses"], serde_json::json!([2.0, 1.0]));
    assert_eq!(spec["gravityCompensation"], false);
    // The SEPA's link on the arm, a pair given one number, three limits for two motors.
    let r = from_query("?mode=arm&robot.coupling=0.5&robot.masses=2&torqueLimit=1,2,3");
    let paths: Vec<&str> = r.refusals.iter().map(|x| x.path.as_str()).collect();
    assert_eq!(paths, ["robot", "robot.masses", "torqueLimit"]);
    assert!(
        r.refusals[0].text.contains(
            "not a parameter of the arm in mode arm (masses, lengths, com, inertias, gravity)"
        ),
        "{}",
        r.refusals[0].text
    );
    assert!(
        r.refusals[2].text.contains("two numbers, one per motor"),
        "{}",
        r.refusals[2].text
    );
    assert!(r.state.robot.is_empty());
    // gravityCompensation is the arm's: the SEPA's links never write it.
    let sepa = ViewState {
        gravity_compensation: false,
        ..ViewState::default()
    };
    assert!(!to_query(&sepa).contains("gravityCompensation"));
    assert!(sepa.experiment_spec().get("gravityCompensation").is_none());
}

#[test]
fn the_page_state_json_is_the_view_state() {
    let state = everything();
    let json = serde_json::to_value(&state).unwrap();
    assert_eq!(json["tend"], 6.5);
    assert_eq!(json["torqueLimit"], serde_json::json!([20.0, 25.0, 30.0]));
    assert_eq!(json["contenders"][1]["label"], "PD, Kv = 9 & 8.5 · ü");
    assert_eq!(
        json["contenders"][0].get("kv"),
        None,
        "an own value not set is left out"
    );
    assert_eq!(serde_json::from_value::<ViewState>(json).unwrap(), state);
    let partial: ViewState =
        serde_json::from_value(serde_json::json!({"mode": "redundant"})).unwrap();
    assert_eq!(
        partial,
        ViewState {
            mode: Mode::Redundant,
            ..ViewState::default()
        }
    );
    let typo = serde_json::from_value::<ViewState>(serde_json::json!({"kpp": [1, 1]}));
    assert!(typo
        .unwrap_err()
        .to_string()
        .starts_with("unknown field `kpp`"));
}

#[test]
fn the_query_is_written_in_the_page_order_with_presets_for_the_first_line_ups() {
    assert_eq!(
        to_query(&ViewState::default()),
        "?mode=parallel&controller=both&kp=9,9&kv=4.5,4.5&lambda=2,2&k=2,2&steps=0.25,0.5,1,1.5,2&direction=1,-1&q0=0,1.5707963267948966&tend=10"
    );
    let pd = ViewState {
        contenders: vec![Contender::of(Law::Pd)],
        ..ViewState::default()
    };
    assert!(to_query(&pd).contains("&controller=pd&"));
    let query = to_query(&everything());
    assert!(!query.contains("controller="), "{query}");
    assert!(
        query.contains(
            "&c2=pd&c2.kv=9,8.5&c2.label=PD%2C%20Kv%20%3D%209%20%26%208.5%20%C2%B7%20%C3%BC&"
        ),
        "{query}"
    );
    assert!(query.contains("&c6.e0=0.1,1e-7&"), "{query}");
    assert!(query.ends_with("&torqueLimit=20,25,30&controlRate=500&encoder=4096&velocityFilterHz=50&delay=2&reference=doublePulse&width=0.4&gap=0.8&load=1,-0.5&disturbances=6,0.25,3,-2&embed=1&view=phase&mapScale=per&mapDirection=1,-1&mapAxis=controlRate"), "{query}");
}

#[test]
fn a_page_link_reads_back_as_its_experiment() {
    let e = parse("https://x/?mode=serial&controller=pd&kp=9,12.5&kv=4.5,3.25&lambda=2,2&k=2,2&direction=1,-1&q0=0,1.5707963267948966&steps=0.5%2C1&tend=7&embed=1&view=phase").unwrap();
    assert_eq!(e.study.base.mode, Mode::Serial);
    assert_eq!(e.study.lineup, vec![Contender::of(Law::Pd)]);
    assert_eq!(e.study.base.params[KP], [9.0, 12.5]);
    assert_eq!(e.study.base.params[KV], [4.5, 3.25]);
    assert_eq!(e.study.base.q0, [0.0, std::f64::consts::FRAC_PI_2]);
    assert_eq!(e.steps, vec![0.5, 1.0]);
    assert_eq!(e.study.base.t_end, 7.0);
    let both = parse("mode=parallel&controller=both").unwrap();
    assert_eq!(
        both.study.lineup,
        vec![Contender::of(Law::Npd), Contender::of(Law::Pd)]
    );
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
    assert_eq!(lineup[1].get(KV), Some([9.0, 9.0]));
    assert_eq!(lineup[1].label.as_deref(), Some("PD, Kv·2"));
    assert_eq!(lineup[2].get(lewis::BETA), Some([2.5, 1.5]));
    assert_eq!(lineup[0].get(KV), None);
    let err = parse("?mode=parallel&c1=pd&c1.kv=-1,9").unwrap_err();
    assert_eq!(err.to_string(), "contenders[0].kv[0] must be ≥ 0, got -1");
}

#[test]
fn the_page_inputs_and_real_time_fields_read_back() {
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
    assert_eq!(e.study.base.torque_limit, Some(vec![20.0, 25.0, 30.0]));
    let step = parse("?mode=serial&reference=step").unwrap();
    assert_eq!(step.study.base.reference, Reference::Step);
    let err = parse("?mode=serial&reference=doublePulse&width=-1&gap=0").unwrap_err();
    assert_eq!(err.to_string(), "reference.width must be > 0, got -1");
}

#[test]
fn the_cli_refuses_a_broken_parameter_naming_it() {
    let err = parse("?mode=serial&kp=9,x").unwrap_err();
    assert_eq!(
        err.to_string(),
        "kp: the link's kp=“9,x” is not two numbers (“x” is not a number)"
    );
    let err = parse("?mode=serial&kp=9,-3").unwrap_err();
    assert_eq!(err.to_string(), "kp[1] must be > 0, got -3");
    let err = parse("?mode=serial&disturbances=1,2,3").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("disturbances: the link's disturbances=“1,2,3” is not four numbers"),
        "{err}"
    );
    let err = parse("?mode=serial&samples=301").unwrap_err();
    assert_eq!(
        err.to_string(),
        "samples: the link's samples=“301” is not a parameter of the playground's links"
    );
}

/// The refusals of `query` as (path, message).
fn refused(query: &str) -> Vec<(String, String)> {
    from_query(query)
        .refusals
        .into_iter()
        .map(|r| (r.path.clone(), r.message()))
        .collect()
}

#[test]
fn a_broken_parameter_keeps_its_default_and_says_why_beside_its_field() {
    let r = from_query("?mode=%3Cimg%20src%3Dx%20onerror%3D%22alert(1)%22%3E&kp=1e308,9&tend=&k=1,2,3&lambda=2%3Balert(1),2&steps=0.5;1");
    assert_eq!(r.state.mode, Mode::Parallel);
    assert_eq!(
        r.state.kp,
        [1e308, 9.0],
        "a value the core refuses is the core's to refuse"
    );
    assert_eq!((r.state.k, r.state.lambda), ([2.0; 2], [2.0; 2]));
    assert_eq!(r.state.steps, DEFAULT_STEPS.to_vec());
    let messages: Vec<(&str, String)> = r
        .refusals
        .iter()
        .map(|x| (x.path.as_str(), x.message()))
        .collect();
    assert_eq!(
        messages,
        [
            ("mode", "the link's mode=“<img src=x onerror=\"aler…” is not one of parallel, redundant, serial, arm; using the default".to_string()),
            ("lambda", "the link's lambda=“2;alert(1),2” is not two numbers (“2;alert(1)” is not a number: separate the numbers with commas); using the default".into()),
            ("k", "the link's k=“1,2,3” is not two numbers (expected 2 numbers, got 3); using the default".into()),
            ("steps", "the link's steps=“0.5;1” was refused: “0.5;1” is not a number: separate the numbers with commas; using the default".into()),
            ("tend", "the link's tend=“” is not a number; using the default".into()),
        ]
    );
}

#[test]
fn a_broken_contender_is_refused_field_by_field() {
    let r = from_query("?steps=1&c1=npd&c2=foo&c3=pd&c3.kv=9;9&c3.lambda=3&c4=pd&c4.kp=-2,9&c5.kv=1,1&c6.label=xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx");
    let laws: Vec<Law> = r.state.contenders.iter().map(|c| c.law).collect();
    assert_eq!(
        laws,
        [Law::Npd, Law::Npd, Law::Pd, Law::Pd, Law::Npd, Law::Npd]
    );
    assert_eq!(
        r.state.contenders[3].get(KP),
        Some([-2.0, 9.0]),
        "the core's to refuse"
    );
    assert_eq!(r.state.contenders[4].get(KV), Some([1.0, 1.0]));
    assert_eq!(
        refused("?steps=1&c1=npd&c2=foo&c3=pd&c3.kv=9;9&c3.lambda=3&c5.kv=1,1&c6=pd&c6.label=xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"),
        [
            ("contenders[1].law".into(), "the link's c2=“foo” is not one of npd, pd, pid, seraji, armstrong, lewis; using npd".into()),
            ("contenders[2].kv".into(), "the link's c3.kv=“9;9” is not two numbers (expected 2 numbers, got 1); using the shared value".into()),
            ("contenders[2].law".into(), "the link's c3.lambda=“3” is not a parameter of pd (kp, kv); ignored".into()),
            ("contenders[3].law".into(), "the link's c5=“” is missing; using npd".into()),
            ("contenders[4].label".into(), "the link's c6.label=“xxxxxxxxxxxxxxxxxxxxxxxx…” is longer than 40 characters; no label".into()),
        ]
    );
    let seven = (1..=7)
        .map(|n| format!("c{n}=pd"))
        .collect::<Vec<_>>()
        .join("&");
    let r = from_query(&seven);
    assert_eq!(r.state.contenders.len(), CONTENDERS_MAX);
    assert_eq!(
        r.refusals[0].message(),
        "the link asks for more than 6; only the first 6 were loaded"
    );
    assert_eq!(r.refusals[0].path, "contenders");
}

#[test]
fn real_time_fields_that_need_another_are_refused_with_it_off() {
    let r = from_query("?delay=2&velocityFilterHz=50&encoder=1.5&controlRate=fast");
    assert_eq!(
        (
            r.state.delay,
            r.state.velocity_filter_hz,
            r.state.encoder,
            r.state.control_rate
        ),
        (0, None, None, None)
    );
    let paths: Vec<&str> = r.refusals.iter().map(|x| x.path.as_str()).collect();
    assert_eq!(
        paths,
        ["controlRate", "encoder", "delay", "velocityFilterHz"]
    );
    assert_eq!(
        r.refusals[1].message(),
        "the link's encoder=“1.5” is not a whole number; using the default"
    );
    assert_eq!(r.refusals[2].message(), "the link's delay=“2” was refused: Delay needs a Control rate (it counts control periods); using the default");
}

#[test]
fn the_layout_and_unknown_parameters() {
    let r = from_query("?view=nyquist&embed=1&mapScale=rainbow&mapDirection=1,%201&foo=%3Cb%3E");
    assert!(r.state.embed);
    assert_eq!(r.state.view, None);
    assert_eq!(
        r.state.map_direction, "1,1",
        "blanks in a map choice are ignored"
    );
    assert_eq!(
        r.refusals.iter().map(|x| x.message()).collect::<Vec<_>>(),
        [
            "the link's view=“nyquist” is not one of response, torque, phase, omega, lyapunov, robot, map; showing the whole playground",
            "the link's mapScale=“rainbow” is not one of shared, per; using the default",
            "the link's foo=“<b>” is not a parameter of the playground's links; ignored",
        ]
    );
    assert_eq!(r.refusals[2].path, "");
}

#[test]
fn a_parameter_given_twice_is_read_at_its_first() {
    let r = from_query("kp=1,2&kp=3,4&c1=pd&c1=npd");
    assert_eq!(r.state.kp, [1.0, 2.0]);
    assert_eq!(r.state.contenders, vec![Contender::of(Law::Pd)]);
    let given: Vec<(&str, &str)> = r
        .given
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    assert_eq!(
        given,
        [("c1", "pd"), ("kp", "1,2")],
        "as written, first occurrence"
    );
    assert_eq!(from_query("q0=99.9%2C0").given["q0"], "99.9,0", "decoded");
}
