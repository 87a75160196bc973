//! `sepa claims` on a coarse grid: the table has one row per claim and its numbers obey the
//! physics they summarise.

use sepa::claims::{measure, MODES};
use sepa::controller::Law;

#[test]
fn the_claims_table_holds_one_row_per_claim_and_numbers_that_obey_the_physics() {
    let claims = measure(3).unwrap();
    for mode in MODES {
        for law in Law::ALL {
            let r = claims.row(mode, law).expect("every mode and law");
            assert!(r.worst_overshoot_pct >= 0.0 && r.worst_overshoot_pct.is_finite());
            // A 5 N·m pulse for 0.2 s from rest moves the joints: peak |e| > 0, but well below
            // the impulse's free-flight bound (1 N·m·s over the smallest inertia, 0.6 rad/s, for
            // at most the pulse and its recovery).
            assert!(
                r.disturbance_peak > 1e-3 && r.disturbance_peak < 1.0,
                "{law:?}"
            );
            if let (Some(w), Some(m)) = (r.worst_settling, r.median_settling) {
                assert!(m <= w);
            }
        }
    }
    // V is a Lyapunov function for NPD and PD: no rise beyond round-off.
    for (_, npd, pd) in &claims.v_rise {
        assert!(*npd < 1e-9 && *pd < 1e-9, "{npd} {pd}");
    }
    // NPD comes to rest after the double pulse; Lewis with β = 2.5 does not.
    assert!(claims.npd_double_pulse < 1e-3);
    match &claims.lewis {
        Ok(ratio) => assert!(*ratio > 1e3, "{ratio}"),
        Err(e) => assert!(e.contains("integration failed"), "{e}"),
    }
    let text = claims.markdown();
    let first_table: Vec<&str> = text.lines().take_while(|l| !l.is_empty()).collect();
    assert_eq!(
        first_table.len(),
        2 + 5,
        "header, rule, five claims:\n{text}"
    );
}
