//! The measurement behind the choice of optimiser (README "Gain design"): argmin's Nelder–Mead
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
#[ignore = "a measurement: about a minute in release"]
fn nelder_mead_against_particle_swarm() {
    let particles = 20;
    for (law, seed) in [Law::Pd, Law::Npd]
        .into_iter()
        .flat_map(|l| (1..=3u64).map(move |s| (l, s)))
    {
        let d = Design {
            seed,
            ..Design::new(Mode::Parallel, law)
        };
        let nm = design::design(&d).unwrap();
        let bounds = search::dimension_bounds(&d);
        let n = bounds.len();
        let pso = ParticleSwarm::new((vec![0.0; n], vec![1.0; n]), particles)
            .with_rng_generator(rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed));
        // 20 particles evaluated at init, then 20 per iteration: 300 evaluations in all.
        let iters = (d.budget / particles - 1) as u64;
        let r = Executor::new(Unit { design: &d, bounds }, pso)
            .configure(|s| s.max_iters(iters))
            .run()
            .unwrap();
        let best = r.state.best_cost;
        println!(
            "{} seed {seed}: Nelder–Mead best {:.3} s (feasible {}), particle swarm best {best:.3} s",
            law.name(),
            nm.history.last().unwrap(),
            nm.feasible
        );
    }
}
