//! The sweep itself: every cell of every map (of the rows asked for), with progress and
//! cancellation, gathered into a [`SweepResult`].

use super::*;

impl Sweep {
    /// Validates, then computes every map.
    ///
    /// # Errors
    /// As [`Sweep::run_with_progress`], never [`SweepError::Cancelled`].
    ///
    /// ```
    /// use sepa::{robot::Mode, sweep::{Axis, Sweep}};
    /// let sweep = Sweep {
    ///     d0: Axis { min: -3.0, max: 3.0, count: 3 },
    ///     steps: Axis { min: 0.5, max: 1.5, count: 2 },
    ///     ..Sweep::new(Mode::Serial)
    /// };
    /// let result = sweep.run().unwrap();
    /// let (pd, npd) = (&result.maps[0], &result.maps[1]);
    /// assert!(npd.worst_overshoot_pct() < pd.worst_overshoot_pct());
    /// ```
    pub fn run(&self) -> Result<SweepResult, SweepError> {
        self.run_with_progress(|_, _| true)
    }

    /// Validates, then computes every map (of the rows asked for), calling `progress(done, total)`
    /// after each row (one step magnitude under one law) with the number of cells done out of
    /// `laws.len() · d0.count · rows`; returning `false` cancels the sweep.
    ///
    /// # Errors
    /// [`SweepError::Invalid`] from [`Sweep::validate`]; [`SweepError::Cancelled`] if
    /// `progress` returned `false`. A cell whose run fails is not an error: it is recorded in
    /// its map's [`SweepMap::failed`] and the sweep goes on.
    pub fn run_with_progress<P>(&self, mut progress: P) -> Result<SweepResult, SweepError>
    where
        P: FnMut(usize, usize) -> bool,
    {
        self.validate()?;
        let grid = self.base.grid();
        let rows: Vec<usize> = self.row_indices().collect();
        let cells = rows.len() * self.d0.count;
        let lineup = self.lineup();
        let total = cells * lineup.len();
        let mut done = 0;
        let mut maps = Vec::with_capacity(lineup.len());
        for c in &lineup {
            let law = c.law;
            let mut map = SweepMap {
                controller: law,
                contender: c.name(),
                overshoot_pct: Vec::with_capacity(cells),
                settling_time: Vec::with_capacity(cells),
                peak_torque: Vec::with_capacity(cells),
                extra_crossings: Vec::with_capacity(cells),
                stats: Stats::default(),
                failed: Vec::new(),
            };
            for &i in &rows {
                for j in 0..self.d0.count {
                    let d0 = self.d0.value(j);
                    let scenario = c.apply(&self.row_scenario(law, d0, i));
                    let c = cell_on(&scenario, &grid).unwrap_or_else(|e| {
                        map.failed.push(FailedCell {
                            index: map.overshoot_pct.len(),
                            message: e.to_string(),
                        });
                        Cell::FAILED
                    });
                    map.overshoot_pct.push(c.overshoot_pct);
                    map.settling_time.push(c.settling_time);
                    map.peak_torque.push(c.peak_torque);
                    map.extra_crossings.push(c.extra_crossings);
                    map.stats.rhs_evals += c.stats.rhs_evals;
                    map.stats.accepted_steps += c.stats.accepted_steps;
                    map.stats.rejected_steps += c.stats.rejected_steps;
                }
                done += self.d0.count;
                if !progress(done, total) {
                    return Err(SweepError::Cancelled { done, total });
                }
            }
            maps.push(map);
        }
        let axis = self.row_axis();
        Ok(SweepResult {
            mode: self.base.mode,
            direction: self.direction,
            t_end: self.base.t_end,
            samples: self.base.samples,
            d0: self.d0.values(),
            steps: rows.iter().map(|&i| self.row_step(i)).collect(),
            y_axis: YAxis {
                quantity: axis.quantity,
                values: rows.iter().map(|&i| axis.values[i]).collect(),
            },
            maps,
        })
    }
}
