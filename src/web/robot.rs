//! The robot exports of the wasm facade (SPEC §9, §17): the critically damped Kv of the page's
//! preset (`criticallyDampedKv`), and the linkage's pose and inverse kinematics (`linkagePose`,
//! `inverseKinematics`), each with the scenario's optional `robot` object (a mode's robot
//! fields and their defaults are in `schema()`).

use super::*;
use crate::robot::{Mode, Robot, RobotFields};

/// Kv that damps each joint critically at the workspace centre for `mode` and `kp`, with the
/// scenario's optional `robot` parameters (the page's "Critically damped PD at the centre"
/// preset).
///
/// # Errors
/// An unknown mode, a `kp` that is not two numbers, or a refused `robot`.
#[wasm_bindgen(js_name = criticallyDampedKv)]
pub fn critically_damped_kv(mode: &str, kp: Vec<f64>, robot: JsValue) -> Result<Vec<f64>, Thrown> {
    let mode = parse_mode(mode)?;
    let kp: [f64; 2] = kp
        .try_into()
        .map_err(|v: Vec<f64>| Thrown::new(&format!("kp must have 2 entries, got {}", v.len())))?;
    let robot = robot_of(mode, robot)?;
    Ok(crate::controller::critically_damped_kv_of(&robot, kp).to_vec())
}

/// Reads a mode name (`parallel`, `redundant`, `serial`, `arm`).
fn parse_mode(mode: &str) -> Result<Mode, Thrown> {
    serde_json::from_value(serde_json::Value::from(mode))
        .map_err(|e| Thrown::new(&format!("mode: {e}")))
}

/// Two numbers from JS, named `name` in the error.
fn pair(values: Vec<f64>, name: &str) -> Result<[f64; 2], Thrown> {
    values
        .try_into()
        .map_err(|v: Vec<f64>| Thrown::new(&format!("{name} must have 2 entries, got {}", v.len())))
}

/// The robot of `mode` with the scenario's `robot` object (`undefined` or `null`: the defaults;
/// SPEC §17), validated as a scenario's.
fn robot_of(mode: Mode, robot: JsValue) -> Result<Robot, Thrown> {
    let fields: RobotFields = if robot.is_undefined() || robot.is_null() {
        RobotFields::default()
    } else {
        crate::scenario::deserialize_with_path(to_json(robot)?)
            .map_err(|e| thrown(e.under("robot")))?
    };
    Ok(Robot {
        model: fields.model(mode).map_err(thrown)?,
        ..Robot::new(mode)
    })
}

/// The geometry of `mode` with the scenario's optional `robot` object ([`robot_of`]).
fn geometry(mode: Mode, robot: JsValue) -> Result<crate::linkage::Geometry, Thrown> {
    Ok(crate::linkage::Geometry::of(&robot_of(mode, robot)?))
}

/// The joint positions `{A, B, C, D, P}` (each `[x, y]` in m) of the linkage inferred from
/// eq. 9 in `mode` at `q` (rad) ([`crate::linkage::Geometry::pose`]; the arm's base A = B,
/// elbow C = D and tip P), with the scenario's optional `robot` parameters (SPEC §17).
///
/// # Errors
/// An unknown mode, a `q` that is not two numbers, a non-finite angle, or a refused `robot`.
#[wasm_bindgen(js_name = linkagePose)]
pub fn linkage_pose(mode: &str, q: Vec<f64>, robot: JsValue) -> Result<JsValue, Thrown> {
    let mode = parse_mode(mode)?;
    let q = pair(q, "q")?;
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(Thrown::new(&format!(
            "q[{i}] must be a finite number, got {}",
            q[i]
        )));
    }
    serialize(&geometry(mode, robot)?.pose(q))
}

/// The joint angles `{q, p, clamped}` that put the end effector at `p` (m), keeping the elbow
/// side of `qNear` (rad) and each angle nearest `qNear`'s; a point out of reach is clamped just
/// inside the reach (`clamped: true`, `p` the point reached), with the scenario's optional
/// `robot` parameters: [`crate::linkage::Geometry::inverse_kinematics`].
///
/// # Errors
/// An unknown mode, `p` or `qNear` not two numbers, a non-finite coordinate
/// (`p[0] must be a finite number, got NaN`), or a refused `robot`.
#[wasm_bindgen(js_name = inverseKinematics)]
pub fn inverse_kinematics(
    mode: &str,
    p: Vec<f64>,
    q_near: Vec<f64>,
    robot: JsValue,
) -> Result<JsValue, Thrown> {
    let mode = parse_mode(mode)?;
    let p = pair(p, "p")?;
    let q_near = pair(q_near, "qNear")?;
    let ik = geometry(mode, robot)?
        .inverse_kinematics(p, q_near)
        .map_err(js_error)?;
    serialize(&ik)
}
