// The laws and their parameters as the core describes them (`schema()`, SPEC §20): the names the
// `Law to compare` select offers, in the schema's order, each law's name on the page (NPD, PD …),
// each parameter's label, unit and default, and the core's limits. Read from the core once, at
// the first call: every caller runs after the wasm is instantiated (app.js's initWasm, the
// element's wasmReady).
import { schema } from './pkg/sepa_lite.js';

let described = null;

/** The schema's laws and limits, indexed: read once. */
function read() {
  if (described) return described;
  const { laws, limits } = schema();
  const params = new Map();
  for (const law of laws) for (const p of law.parameters) if (!params.has(p.name)) params.set(p.name, p);
  described = { laws, byName: new Map(laws.map((l) => [l.name, l])), params, limits };
  return described;
}

/** The laws' JSON names in the schema's order (npd, pd, …). */
export function lawNames() {
  return read().laws.map((l) => l.name);
}

/** A law's name on the page (the schema's label: NPD, PD, PID …), or undefined for no law. */
export function lawLabel(law) {
  return read().byName.get(law)?.label;
}

/** The parameters' JSON names of `law`, in the order its row shows them; undefined for no law. */
export function lawParams(law) {
  return read().byName.get(law)?.parameters.map((p) => p.name);
}

/** Parameter `name` of some law: {name, label, unit, default: [j1, j2], bounds, …}, or undefined. */
export function parameter(name) {
  return read().params.get(name);
}

/** Every law parameter's JSON name (kp, kv, lambda, …), each once. */
export function parameterNames() {
  return [...read().params.keys()];
}

/** The core's limits (contendersMax, labelMax, …). */
export function limits() {
  return read().limits;
}
