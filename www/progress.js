// How long a running job still needs, from the work done so far: the progress lines of the map
// and of the design say "about 12 s left". The rate is the whole run's so far (work done over
// the time since it started), so a job whose parts cost alike (a map's rows, a design's
// evaluations) converges on its remaining time as it runs.

/** Below this much elapsed time or work done, the rate says too little to estimate from. */
const SETTLE_MS = 400;
const SETTLE_FRACTION = 0.01;

/**
 * "about 12 s left" for `done` of `total` units of work after `elapsedMs`, or '' while too
 * little is done to tell (and once everything is).
 */
export function timeLeft(done, total, elapsedMs) {
  if (!(total > 0) || done >= total || elapsedMs < SETTLE_MS || done / total < SETTLE_FRACTION) return '';
  const s = (elapsedMs * (total - done)) / done / 1000;
  if (s < 1.5) return 'about 1 s left';
  if (s < 60) return `about ${Math.round(s)} s left`;
  if (s < 90 * 60) return `about ${Math.round(s / 60)} min left`;
  return `about ${Math.round(s / 3600)} h left`;
}
