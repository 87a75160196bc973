// Numbers and lists as typed in the form or written in a link, and numbers as the page prints
// them. Pure functions: no DOM.
import { MAX_PARAM_LENGTH, MAX_STEPS } from './state.js';

/** "0.25, 0.5,1" → [0.25, 0.5, 1], or a message saying what is wrong. */
export function parseList(text, { count } = {}) {
  if (text.length > MAX_PARAM_LENGTH) return `too long (${text.length} characters)`;
  const parts = text.split(',').map((s) => s.trim()).filter((s) => s !== '');
  if (parts.length === 0) return 'enter at least one number';
  if (count === undefined && parts.length > MAX_STEPS) return `at most ${MAX_STEPS} steps, got ${parts.length}`;
  if (count !== undefined && parts.length !== count) return `expected ${count} numbers, got ${parts.length}`;
  const values = parts.map(parseNumber);
  const bad = parts.find((p, i) => Number.isNaN(values[i]));
  if (bad === undefined) return values;
  const hint = /[;\s]/.test(bad) ? ': separate the numbers with commas' : '';
  return `“${clip(bad)}” is not a number${hint}`;
}

/** A finite decimal number, or NaN: Number() would also take "0x10" and "0b1". A typographic
 * minus, as pasted from a document, is a minus. */
export function parseNumber(text) {
  const t = text.trim().replace(/\u2212/g, '-');
  const v = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t) ? Number(t) : NaN;
  return Number.isFinite(v) ? v : NaN;
}

/** A number as the table and the map's readout show it: up to 4 significant digits. */
export const short = (v) => String(Number(v.toPrecision(4)));

/** Text quoted in a message, cut after 24 characters. */
export const clip = (s) => (s.length > 24 ? `${s.slice(0, 24)}…` : s);
