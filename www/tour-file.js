// An instructor's tour (`tour=PATH`, SPEC §16): a same-origin JSON file
// {"title": "…", "steps": [{"title": "…", "text": "…", "query": "?…"}]}, read and checked here.
// Anything else (another site, not JSON, another shape) is refused with a message that says why.

const STEPS_MAX = 50;
const TEXT_MAX = 4000;
const clip = (s) => (s.length > 60 ? `${s.slice(0, 60)}…` : s);

/** The problem with a tour's data (`null` when it is a tour): "steps[2].query is not a string". */
export function tourProblem(data) {
  const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
  const unknown = (v, keys) => Object.keys(v).find((k) => !keys.includes(k));
  const text = (v) => typeof v === 'string' && v.length <= TEXT_MAX;
  if (!isObject(data)) return 'is not an object {"title", "steps"}';
  const extra = unknown(data, ['title', 'steps']);
  if (extra !== undefined) return `has a field “${clip(extra)}” that a tour does not have (title, steps)`;
  if (!text(data.title) || !data.title.trim()) return `has no title (a text of 1 to ${TEXT_MAX} characters)`;
  if (!Array.isArray(data.steps) || !data.steps.length) return 'has no steps (a list of {"title", "text", "query"})';
  if (data.steps.length > STEPS_MAX) return `has ${data.steps.length} steps, more than ${STEPS_MAX}`;
  for (const [i, step] of data.steps.entries()) {
    if (!isObject(step)) return `steps[${i}] is not an object {"title", "text", "query"}`;
    const other = unknown(step, ['title', 'text', 'query']);
    if (other !== undefined) return `steps[${i}] has a field “${clip(other)}” that a step does not have (title, text, query)`;
    for (const key of ['title', 'text', 'query']) {
      if (!text(step[key])) return `steps[${i}].${key} is not a text of at most ${TEXT_MAX} characters`;
    }
    if (step.query !== '' && !step.query.startsWith('?')) return `steps[${i}].query “${clip(step.query)}” does not start with ?`;
  }
  return null;
}

/**
 * Reads the tour file at `path` (relative to the page): resolves with the tour, or rejects with
 * the reason ("the tour file “x.json” is not JSON (…)").
 */
export async function readTourFile(path) {
  const named = `the tour file “${clip(path)}”`;
  let url;
  try {
    url = new URL(path, location.href);
  } catch {
    throw new Error(`${named} is not an address`);
  }
  if (url.origin !== location.origin) throw new Error(`${named} is on another site (${url.origin}); a tour is read from this page's own site only`);
  let response;
  try {
    response = await fetch(url, { credentials: 'same-origin' });
  } catch (e) {
    throw new Error(`${named} could not be read (${e.message})`);
  }
  if (!response.ok) throw new Error(`${named} could not be read (HTTP ${response.status})`);
  let data;
  try {
    data = JSON.parse(await response.text());
  } catch (e) {
    throw new Error(`${named} is not JSON (${e.message})`);
  }
  const problem = tourProblem(data);
  if (problem) throw new Error(`${named} ${problem}`);
  return data;
}
