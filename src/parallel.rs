//! Independent runs spread over the machine's cores: the native counterpart of the page's Web
//! Workers, on rayon's pool (the global one, or the one a caller
//! [`install`](rayon::ThreadPool::install)s, as the CLI's `--threads N` does). Not in the wasm
//! build.
//!
//! The `*_parallel` functions built on [`map`] ([`crate::sweep::Sweep::run_parallel`],
//! [`crate::design::design_parallel`], [`crate::design::table::run_parallel`],
//! [`crate::claims::measure_parallel`]) return what their one-thread counterparts return, bit
//! for bit, on any number of threads: every run is a pure function of its input, the results
//! are gathered in input order, and every reduction (maxima, sums, the first failure) runs over
//! them in that order afterwards.

use rayon::prelude::*;

/// `f(0), f(1), …, f(n − 1)`, computed on the current rayon pool and returned in index order.
///
/// ```
/// let squares = sepa::parallel::map(5, |i| i * i);
/// assert_eq!(squares, [0, 1, 4, 9, 16]);
/// ```
pub fn map<T, F>(n: usize, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(usize) -> T + Sync + Send,
{
    (0..n).into_par_iter().map(f).collect()
}
