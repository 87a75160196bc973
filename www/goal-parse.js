// The goal of an exercise link, read (SPEC §16): `goal=` comma-separated conditions
// `QUANTITY<NUMBER` or `QUANTITY>NUMBER`, and `goalContender=N` (1-based). Pure: no DOM, no core.

/** The quantities a goal may bound: its name on the page, its unit, and whether the map computes it. */
export const GOAL_QUANTITIES = {
  overshoot: { name: 'worst overshoot', unit: '%', map: false },
  settling: { name: 'worst settling time', unit: 's', map: false },
  rise: { name: 'worst rise time', unit: 's', map: false },
  peakTorque: { name: 'worst peak motor torque', unit: 'N·m', map: false },
  mapOvershoot: { name: 'worst overshoot over the map', unit: '%', map: true },
  mapSettling: { name: 'worst settling time over the map', unit: 's', map: true },
  mapPeakTorque: { name: 'worst peak motor torque over the map', unit: 'N·m', map: true },
};

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const clip = (s) => (s.length > 40 ? `${s.slice(0, 40)}…` : s);

/**
 * The conditions of a goal's text: `{ conditions: [{ quantity, op, bound, text }] }`, or
 * `{ error }`, the message saying which condition is malformed and why.
 */
export function parseGoal(text) {
  const conditions = [];
  const parts = text.split(',');
  for (const [i, raw] of parts.entries()) {
    const part = raw.trim();
    const where = parts.length > 1 ? ` (condition ${i + 1}, “${clip(part)}”)` : '';
    const refuse = (why) => ({ error: `the link's goal=“${clip(text)}” ${why}${where}` });
    if (!part) return refuse('has an empty condition; write QUANTITY<NUMBER or QUANTITY>NUMBER');
    const at = part.search(/[<>]/);
    if (at < 0) return refuse('has no < or >; write QUANTITY<NUMBER or QUANTITY>NUMBER');
    const quantity = part.slice(0, at).trim();
    const op = part[at];
    const number = part.slice(at + 1).trim();
    if (!Object.hasOwn(GOAL_QUANTITIES, quantity)) {
      return refuse(`names “${clip(quantity)}”, not one of ${Object.keys(GOAL_QUANTITIES).join(', ')}`);
    }
    const bound = Number(number);
    if (!NUMBER.test(number) || !Number.isFinite(bound)) return refuse(`bounds ${quantity} by “${clip(number)}”, not a number`);
    conditions.push({ quantity, op, bound, text: `${quantity} ${op} ${bound}` });
  }
  return { conditions };
}

/**
 * The goal contender of `goalContender=` (0-based) among `count` contenders: `{ index }`, or
 * `{ index: 0, error }` when the text is not a contender's number.
 */
export function parseGoalContender(text, count) {
  if (text == null) return { index: 0 };
  const n = Number(text);
  if (/^\d+$/.test(text.trim()) && n >= 1 && n <= count) return { index: n - 1 };
  return { index: 0, error: `the link's goalContender=“${clip(text)}” is not a contender's number (1 to ${count}); using 1` };
}

/** Whether `value` meets condition `c` (a value that is not a number, "not settled", never does). */
export function holds(c, value) {
  if (value == null || Number.isNaN(value)) return false;
  return c.op === '<' ? value < c.bound : value > c.bound;
}
