// The goal of an exercise (SPEC §16): `goal=` conditions on the goal contender's worst values
// (goal-parse.js reads them), checked after every compute in the region named `Goal`: each
// condition with its current value and whether it holds, and `Goal met` or `Goal not met`. The
// on-screen quantities are the worst over the contender's runs in the view; the map's the worst
// over the default map grid (64 × 64 cells, m up to 2 rad, the view's direction: map-spec.js),
// swept for that contender alone on the page's worker pool when a condition needs it.
import { $ } from './dom.js';
import { GOAL_QUANTITIES, holds, parseGoal, parseGoalContender } from './goal-parse.js';
import { MAP_DEFAULTS, sweepSpec } from './map-spec.js';
import { lease } from './pool.js';
import { contenderNames } from './state.js';
import { afterCompute } from './view.js';

const goal = { conditions: null, contender: null, latest: null, map: { key: '', values: null, leases: [], id: 0 } };

/** The largest number of `values` (null and NaN left out), or -Infinity for none. */
const worst = (values) => values.reduce((w, v) => (v != null && v > w ? v : w), -Infinity);

/** The goal contender's worst on-screen values: { overshoot, settling, rise, peakTorque }. */
function screenValues(rows, index, count) {
  const per = rows.length / count;
  const runs = rows.slice(index * per, (index + 1) * per);
  const metrics = runs.flatMap((r) => r.metrics.filter(Boolean));
  // A run that never settles or never rises to 90 % is worse than any time: Infinity.
  const time = (key) => (metrics.some((m) => m[key] == null) ? Infinity : worst(metrics.map((m) => m[key])));
  return {
    overshoot: worst(metrics.map((m) => m.overshootPct)),
    settling: time('settlingTime'),
    rise: time('riseTime'),
    peakTorque: worst(runs.map((r) => Math.max(...Object.values(r.torque.peak)))),
    runs: runs.length,
  };
}

/** A value as the region writes it, with its unit. */
function written(quantity, value) {
  const { unit } = GOAL_QUANTITIES[quantity];
  if (value === Infinity) return /settling/i.test(quantity) ? 'not settled' : 'not reached';
  if (value == null || !Number.isFinite(value)) return '—';
  return `${value.toFixed(unit === 's' ? 3 : 2)} ${unit}`;
}

/** Writes the region: each condition, its value (undefined: being computed) and the verdict. */
function render(values, name, note = '') {
  const list = $('goal-conditions');
  const items = goal.conditions.map((c) => {
    const q = GOAL_QUANTITIES[c.quantity];
    const value = values[c.quantity];
    const li = document.createElement('li');
    const verdict = value === undefined ? 'computing the map…' : (holds(c, value) ? 'holds' : 'does not hold');
    li.textContent = `${q.name} ${c.op} ${c.bound} ${q.unit}: ${value === undefined ? '…' : written(c.quantity, value)} — ${verdict}`;
    li.dataset.holds = String(value !== undefined && holds(c, value));
    return li;
  });
  list.replaceChildren(...items);
  const pending = goal.conditions.some((c) => values[c.quantity] === undefined);
  const met = !pending && goal.conditions.every((c) => holds(c, values[c.quantity]));
  $('goal-verdict').textContent = pending ? 'Checking the goal…' : (met ? 'Goal met' : 'Goal not met');
  $('goal-verdict').dataset.met = pending ? '' : String(met);
  $('goal-for').textContent = `For ${name}${note ? ` · ${note}` : ''}`;
}

/** Ends a running map sweep of the goal. */
function stopMap() {
  for (const w of goal.map.leases) w.end();
  goal.map.leases = [];
}

/** The worst map values of a sweep's merged maps (each part one contender's map over some rows). */
function mapValues(parts) {
  const maps = parts.map((p) => p.maps[0]);
  const failed = maps.reduce((n, m) => n + (m.failed?.length ?? 0), 0);
  const settling = maps.flatMap((m) => [...m.settlingTime]);
  return {
    mapOvershoot: worst(maps.flatMap((m) => [...m.overshootPct])),
    // A cell that never settles (NaN; a failed cell too) makes the worst "not settled".
    mapSettling: settling.some(Number.isNaN) ? Infinity : worst(settling),
    mapPeakTorque: worst(maps.flatMap((m) => [...m.peakTorque])),
    failed,
  };
}

/** Sweeps the default map for the goal contender (on up to 4 workers), then calls `done(values)`. */
function sweepMap(spec, done) {
  stopMap();
  const id = ++goal.map.id;
  const n = Math.max(1, Math.min(navigator.hardwareConcurrency || 1, 4));
  const parts = new Array(n).fill(null);
  for (let k = 0; k < n; k += 1) {
    const worker = lease();
    goal.map.leases.push(worker);
    worker.request({ kind: 'sweep', spec: n === 1 ? spec : { ...spec, rows: { start: k, stride: n } } }).then((data) => {
      if (id !== goal.map.id) return;
      parts[k] = data.result;
      if (!parts.every(Boolean)) return;
      for (const w of goal.map.leases) w.release();
      goal.map.leases = [];
      done(mapValues(parts));
    }, (e) => {
      if (id !== goal.map.id || e.cancelled) return;
      stopMap();
      done({ mapOvershoot: NaN, mapSettling: NaN, mapPeakTorque: NaN, error: e.message });
    });
  }
}

/** Checks the goal against a computed view (an afterCompute listener). */
function check(state, rows) {
  const count = state.contenders.length;
  const chosen = parseGoalContender(goal.contender, count);
  $('goal-error').textContent = chosen.error ? `Goal: ${chosen.error}.` : '';
  const name = contenderNames(state.contenders)[chosen.index];
  const screen = screenValues(rows, chosen.index, count);
  const values = { ...screen };
  const runs = `the worst of its ${screen.runs} ${screen.runs === 1 ? 'run' : 'runs'} on screen`;
  if (!goal.conditions.some((c) => GOAL_QUANTITIES[c.quantity].map)) {
    render(values, name, runs);
    return;
  }
  const spec = sweepSpec({ ...state, contenders: [state.contenders[chosen.index]] }, {
    n: MAP_DEFAULTS.resolution, top: MAP_DEFAULTS.stepsMax, axis: 'step', direction: state.direction,
  });
  const key = JSON.stringify(spec);
  const mapNote = `${runs}; the map's worst over ${MAP_DEFAULTS.resolution} × ${MAP_DEFAULTS.resolution} cells (m up to ${MAP_DEFAULTS.stepsMax} rad)`;
  goal.latest = { values, name, note: mapNote };
  if (key === goal.map.key) {
    // The map this view needs is computed, or being computed (its end renders the latest view).
    if (goal.map.values) showMap();
    else render(values, name, mapNote);
    return;
  }
  goal.map.key = key;
  goal.map.values = null;
  render(values, name, mapNote);
  sweepMap(spec, (map) => {
    goal.map.values = map;
    showMap();
  });
}

/** Renders the latest view's values with the map's. */
function showMap() {
  const { values, name, note } = goal.latest;
  const map = goal.map.values;
  const failed = map.error ? `the map failed: ${map.error}` : (map.failed ? `${map.failed} map cells failed` : '');
  render({ ...values, ...map }, name, [note, failed].filter(Boolean).join('; '));
}

/**
 * Reads the link's goal (`own`: url.js's page parameters) into the `Goal` region: nothing when
 * the link has none, its message there when it is malformed (the rest of the link loads as usual).
 */
export function wireGoal(own) {
  if (own.goal == null) return;
  const region = $('goal');
  region.hidden = false;
  goal.contender = own.goalContender ?? null;
  const read = parseGoal(own.goal);
  if (read.error) {
    $('goal-verdict').textContent = 'Goal not checked';
    $('goal-error').textContent = `${read.error[0].toUpperCase()}${read.error.slice(1)}.`;
    return;
  }
  goal.conditions = read.conditions;
  afterCompute(check);
}
