//! The measurement behind the choice of optimiser (docs/design.md): argmin's Nelder–Mead
//! (what `sepa::design` uses) against argmin's particle swarm on the same objective, PD and NPD in the
//! parallel mode, the default 12 × 8 grid, budget 300, a few seeds. Run with
//! `cargo test --release --test design_optimisers -- --ignored --nocapture`.
#![cfg(not(target_arch = "wasm32"))]

use argmin::core::{CostFunction, Error, Executor};
use argmin::solver::particleswarm::ParticleSwarm;
use rand_xoshiro::rand_core::SeedableRng;
use sepa::controller::Law;
use sepa::design::{self, search, Design};
use sepa::robot::Mode;

struct Unit<'a> {
    design: &'a Design,
    bounds: Vec<(f64, f64)>,
}

impl CostFunction for Unit<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> Result<f64, Error> {
        let x: Vec<f64> = u
            .iter()
            .zip(&self.bounds)
            .map(|(&u, &(lo, hi))| search::from_unit(u, lo, hi))
            .collect();
        Ok(search::score(self.design, &x))
    }
}

#[test]
#[ignore = "a measurement: about ten minutes in release on the shared 2-core VM"]
fn nelder_mead_against_particle_swarm() {
    let particles = 20;
    for (mode, law, seed) in [Mode::Parallel, Mode::Serial].into_iter().flat_map(|m| {
        Law::ALL
            .into_iter()
            .flat_map(move |l| (1..=2u64).map(move |s| (m, l, s)))
    }) {
        let d = Design {
            seed,
            ..Design::new(mode, law)
        };
        let t0 = std::time::Instant::now();
        let nm = design::design(&d).unwrap();
        let nm_s = t0.elapsed().as_secs_f64();
        let bounds = search::dimension_bounds(&d);
        let n = bounds.len();
        let pso = ParticleSwarm::new((vec![0.0; n], vec![1.0; n]), particles)
            .with_rng_generator(rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed));
        // 20 particles evaluated at init, then 20 per iteration: 300 evaluations in all.
        let iters = (d.budget / particles - 1) as u64;
        let t0 = std::time::Instant::now();
        let r = Executor::new(
            Unit {
                design: &d,
                bounds: bounds.clone(),
            },
            pso,
        )
        .configure(|s| s.max_iters(iters))
        .run()
        .unwrap();
        let best = r.state.best_cost;
        let u = r.state.best_individual.map(|p| p.position).unwrap();
        let x: Vec<f64> = u
            .iter()
            .zip(&bounds)
            .map(|(&u, &(lo, hi))| search::from_unit(u, lo, hi))
            .collect();
        let pso_s = t0.elapsed().as_secs_f64();
        // Both answers on the 64 × 64 grid, scored as the search scores (feasible: < tEnd).
        let fine = Design {
            sweep: d.verification(),
            ..d.clone()
        };
        let nm_fine = search::score(&fine, &x_of(&d, &nm));
        let pso_fine = search::score(&fine, &x);
        println!(
            "{:?} {} seed {seed}: Nelder–Mead {:.3} s (64 × 64: {nm_fine:.3}) in {nm_s:.1} s with its verification; particle swarm {best:.3} s (64 × 64: {pso_fine:.3}) in {pso_s:.1} s without",
            mode,
            law.name(),
            nm.history.last().unwrap(),
        );
    }
}

/// The natural values of a Nelder–Mead answer's free gains, in the design's dimension order.
fn x_of(d: &Design, a: &design::DesignResult) -> Vec<f64> {
    let g = serde_json::to_value(&a.gains).unwrap();
    let mut x = Vec::new();
    for (name, f) in &d.free {
        let v = &g[name.name()];
        x.push(v[0].as_f64().unwrap());
        if !f.tied {
            x.push(v[1].as_f64().unwrap());
        }
    }
    x
}
