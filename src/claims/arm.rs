//! The claims on the two-link arm of SPEC §17 (`sepa claims --mode arm`): the measures of
//! [`super`] with the arm's defaults (g = 9.81 m/s²), once with every law's u adding G(q) (the
//! paper's eqs. 2 and 4) and once without. Without compensation the error settles at the static
//! equilibrium Kp·e = G(q), not at 0: the cells' overshoot and settling then measure gravity's
//! droop against the 2 % band of the step.

use super::{largest_v_rise, law_rows, num, opt, Error, LawRow};
use crate::controller::Law;
use crate::robot::Mode;
use crate::scenario::Scenario;
use crate::sweep::{Sweep, SweepError, SweepResult};
use std::fmt::Write;

/// What `sepa claims --mode arm` prints: the claims on the two-link arm of SPEC §17 (default
/// parameters, g = 9.81 m/s²), with the laws' + G(q) and without it.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmClaims {
    /// Points per sweep axis.
    pub count: usize,
    /// Per variant (compensated first), per law (in [`Law::ALL`] order).
    pub arm_rows: Vec<(bool, Vec<LawRow>)>,
    /// Largest relative rise of V per variant, for NPD and PD: (compensated, NPD's, PD's).
    pub v_rise: Vec<(bool, f64, f64)>,
    /// The laws whose sweep or disturbance run failed, per variant, with the failure's message
    /// (Armstrong's switch may chatter where gravity holds e at eSwitch).
    pub failed: Vec<(bool, Law, String)>,
}

/// Measures the claims on the arm, with and without gravity compensation, on a
/// `count × count` grid of the sweep's axes (d0 the elbow's start angle).
///
/// # Errors
/// A run of NPD's or PD's default experiment that fails (a law whose sweep or disturbance run
/// fails is named in [`ArmClaims::failed`]).
pub fn measure_arm(count: usize) -> Result<ArmClaims, Error> {
    let variants = VARIANTS.map(|compensated| measure_variant(compensated, count, Sweep::run));
    finish(count, variants)
}

/// [`measure_arm`] with the two variants, and each sweep's cells, spread over the current rayon
/// pool (native only): the same claims, bit for bit.
///
/// # Errors
/// As [`measure_arm`].
#[cfg(not(target_arch = "wasm32"))]
pub fn measure_arm_parallel(count: usize) -> Result<ArmClaims, Error> {
    let variants = crate::parallel::map(VARIANTS.len(), |i| {
        measure_variant(VARIANTS[i], count, Sweep::run_parallel)
    });
    finish(count, variants)
}

/// Compensated first, then without.
const VARIANTS: [bool; 2] = [true, false];

/// One variant's numbers: the rows of the laws measured, the largest rise of V under NPD and
/// PD, and the laws that failed with their messages.
type VariantClaims = (Vec<LawRow>, (bool, f64, f64), Vec<(bool, Law, String)>);

fn measure_variant(
    compensated: bool,
    count: usize,
    sweep: impl Fn(&Sweep) -> Result<SweepResult, SweepError>,
) -> Result<VariantClaims, Error> {
    let base = Scenario {
        gravity_compensation: Some(compensated),
        ..Scenario::new(Mode::Arm, [0.0; 2])
    };
    let mut rows = Vec::new();
    let mut failed = Vec::new();
    for law in Law::ALL {
        match law_rows(&base, count, &[law], &sweep) {
            Ok(row) => rows.extend(row),
            Err(e) => failed.push((compensated, law, e.to_string())),
        }
    }
    let rise = (
        compensated,
        largest_v_rise(&base, Law::Npd)?,
        largest_v_rise(&base, Law::Pd)?,
    );
    Ok((rows, rise, failed))
}

/// The claims from each variant's numbers (in [`VARIANTS`] order; the first failure in that
/// order is the answer).
fn finish(
    count: usize,
    variants: impl IntoIterator<Item = Result<VariantClaims, Error>>,
) -> Result<ArmClaims, Error> {
    let mut claims = ArmClaims {
        count,
        arm_rows: Vec::new(),
        v_rise: Vec::new(),
        failed: Vec::new(),
    };
    for (compensated, numbers) in VARIANTS.into_iter().zip(variants) {
        let (rows, rise, failed) = numbers?;
        claims.arm_rows.push((compensated, rows));
        claims.v_rise.push(rise);
        claims.failed.extend(failed);
    }
    Ok(claims)
}

impl ArmClaims {
    /// The row of `law` with (`compensated` true) or without gravity compensation.
    pub fn row(&self, compensated: bool, law: Law) -> Option<&LawRow> {
        self.arm_rows
            .iter()
            .find(|(c, _)| *c == compensated)
            .and_then(|(_, rows)| rows.iter().find(|r| r.law == law))
    }

    /// The claims on the arm and their detail table, in Markdown.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        let variant = |c: bool| if c { "arm" } else { "arm, G not compensated" };
        let cell = |c: bool, law: Law, f: &dyn Fn(&LawRow) -> String| {
            self.row(c, law).map_or("—".into(), f)
        };
        let os = |r: &LawRow| format!("{} %", num(r.worst_overshoot_pct, 2));
        let settle = |r: &LawRow| match (r.worst_settling, r.median_settling) {
            (Some(w), Some(m)) => format!("{}/{} s", num(w, 2), num(m, 2)),
            _ => format!("{} % of the cells not settled", num(r.unsettled_pct, 1)),
        };
        let rise = |c: bool| {
            self.v_rise
                .iter()
                .find(|v| v.0 == c)
                .map_or("—".into(), |v| format!("NPD {:.1e}, PD {:.1e}", v.1, v.2))
        };
        let _ = writeln!(
            out,
            "| claim (paper), on the two-link arm | with + G(q) (eqs. 2, 4) | without |\n\
             |---|---|---|\n\
             | no overshoot over the workspace | NPD {}, PD {} | NPD {}, PD {} |\n\
             | uniform settling (worst/median) | NPD {}; PD {} | NPD {}; PD {} |\n\
             | V never increases (largest rise between samples / V(0)) | {} | {} |",
            cell(true, Law::Npd, &os),
            cell(true, Law::Pd, &os),
            cell(false, Law::Npd, &os),
            cell(false, Law::Pd, &os),
            cell(true, Law::Npd, &settle),
            cell(true, Law::Pd, &settle),
            cell(false, Law::Npd, &settle),
            cell(false, Law::Pd, &settle),
            rise(true),
            rise(false),
        );
        let _ = writeln!(
            out,
            "\nPer variant and law, on the {c} × {c} sweep grid (d0 = the elbow's start angle \
             ∈ [−π, π], m ∈ [0.1, 2] rad, direction (+1, −1), 401 samples over 10 s) and the \
             disturbance run (5 N·m on both joints for 0.2 s at rest on q0 = (0, π/2)):\n\n\
             | robot | law | worst overshoot (%) | worst settling (s) | median settling (s) | \
             unsettled cells (%) | disturbance peak \\|e\\| (rad) | recovery after the pulse (s) |\n\
             |---|---|---|---|---|---|---|---|",
            c = self.count
        );
        for (compensated, rows) in &self.arm_rows {
            for r in rows {
                let _ = writeln!(
                    out,
                    "| {} | {} | {} | {} | {} | {} | {} | {} |",
                    variant(*compensated),
                    r.law.name(),
                    num(r.worst_overshoot_pct, 2),
                    opt(r.worst_settling, 2),
                    opt(r.median_settling, 2),
                    num(r.unsettled_pct, 1),
                    num(r.disturbance_peak, 4),
                    opt(r.disturbance_recovery, 2),
                );
            }
        }
        for (compensated, law, message) in &self.failed {
            let _ = writeln!(
                out,
                "\nNot measured: {} on the {}: {message}",
                law.name(),
                variant(*compensated)
            );
        }
        out
    }
}
