//! The sweep itself: every cell of every map (of the rows asked for), with progress and
//! cancellation, gathered into a [`SweepResult`] — in this thread, or spread over the cores
//! ([`Sweep::run_parallel`], native only) with the same result bit for bit.

use super::*;
use crate::contender::Contender;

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
    /// `lineup.len() · d0.count · rows`; returning `false` cancels the sweep.
    ///
    /// # Errors
    /// [`SweepError::Invalid`] from [`Sweep::validate`]; [`SweepError::Numerical`] or
    /// [`SweepError::NonFinite`] for the first cell that fails, naming the law, the cell and the
    /// time reached; [`SweepError::Cancelled`] if `progress` returned `false`.
    pub fn run_with_progress<P>(&self, mut progress: P) -> Result<SweepResult, SweepError>
    where
        P: FnMut(usize, usize) -> bool,
    {
        self.validate()?;
        let grid = self.study.base.grid();
        let rows: Vec<usize> = self.row_indices().collect();
        let cells = rows.len() * self.d0.count;
        let lineup = &self.study.lineup;
        let total = cells * lineup.len();
        let mut done = 0;
        let mut maps = Vec::with_capacity(lineup.len());
        for c in lineup {
            let mut map = SweepMap::empty(c, cells);
            for &i in &rows {
                for j in 0..self.d0.count {
                    map.push(&self.cell_at(c, i, j, &grid)?);
                }
                done += self.d0.count;
                if !progress(done, total) {
                    return Err(SweepError::Cancelled { done, total });
                }
            }
            maps.push(map);
        }
        Ok(self.result(&rows, maps))
    }

    /// [`Sweep::run`] with the cells of every map spread over the current rayon pool
    /// ([`crate::parallel`]); the same result, bit for bit, and the same first failure (in
    /// the order [`Sweep::run`] meets the cells).
    ///
    /// # Errors
    /// As [`Sweep::run`].
    #[cfg(not(target_arch = "wasm32"))]
    pub fn run_parallel(&self) -> Result<SweepResult, SweepError> {
        self.validate()?;
        let grid = self.study.base.grid();
        let rows: Vec<usize> = self.row_indices().collect();
        let cells = rows.len() * self.d0.count;
        let lineup = &self.study.lineup;
        let computed = crate::parallel::map(lineup.len() * cells, |k| {
            let (c, cell) = (k / cells, k % cells);
            let (i, j) = (rows[cell / self.d0.count], cell % self.d0.count);
            self.cell_at(&lineup[c], i, j, &grid)
        });
        let mut computed = computed.into_iter();
        let mut maps = Vec::with_capacity(lineup.len());
        for c in lineup {
            let mut map = SweepMap::empty(c, cells);
            for cell in computed.by_ref().take(cells) {
                map.push(&cell?);
            }
            maps.push(map);
        }
        Ok(self.result(&rows, maps))
    }

    /// The cell (row `i`, column `j`) of contender `c` on the output `grid`, its failure named
    /// by law, d0, step and row.
    fn cell_at(&self, c: &Contender, i: usize, j: usize, grid: &[f64]) -> Result<Cell, SweepError> {
        let law = c.law;
        let (d0, step) = (self.d0.value(j), self.row_step(i));
        let row = || match &self.y_axis {
            Some(a) if a.quantity != Quantity::Step => {
                format!(", {} = {}", a.quantity.name(), a.values[i])
            }
            _ => String::new(),
        };
        let scenario = c.apply(&self.row_scenario(law, d0, i));
        cell_on(&scenario, grid).map_err(|e| match e {
            CellError::Numerical(source) => SweepError::Numerical {
                law,
                d0,
                step,
                row: row(),
                source,
            },
            CellError::NonFinite { t } => SweepError::NonFinite {
                law,
                d0,
                step,
                row: row(),
                t,
            },
        })
    }

    /// The result of the computed `maps` over the rows `rows`.
    fn result(&self, rows: &[usize], maps: Vec<SweepMap>) -> SweepResult {
        let axis = self.row_axis();
        SweepResult {
            mode: self.study.base.mode,
            direction: self.study.direction,
            t_end: self.study.base.t_end,
            samples: self.study.base.samples,
            d0: self.d0.values(),
            steps: rows.iter().map(|&i| self.row_step(i)).collect(),
            y_axis: YAxis {
                quantity: axis.quantity,
                values: rows.iter().map(|&i| axis.values[i]).collect(),
            },
            maps,
        }
    }
}

impl SweepMap {
    /// The map of contender `c` before its first cell, with room for `cells`.
    fn empty(c: &Contender, cells: usize) -> Self {
        SweepMap {
            controller: c.law,
            contender: c.name(),
            overshoot_pct: Vec::with_capacity(cells),
            settling_time: Vec::with_capacity(cells),
            peak_torque: Vec::with_capacity(cells),
            extra_crossings: Vec::with_capacity(cells),
            stats: Stats::default(),
        }
    }

    /// Appends cell `c` (the next in row-major order) and adds its work to the stats.
    fn push(&mut self, c: &Cell) {
        self.overshoot_pct.push(c.overshoot_pct);
        self.settling_time.push(c.settling_time);
        self.peak_torque.push(c.peak_torque);
        self.extra_crossings.push(c.extra_crossings);
        self.stats.rhs_evals += c.stats.rhs_evals;
        self.stats.accepted_steps += c.stats.accepted_steps;
        self.stats.rejected_steps += c.stats.rejected_steps;
    }
}
