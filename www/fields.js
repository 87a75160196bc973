// Which control of the page a view-state path is about: the path a link's refusal names
// (url.js) or a core error names (`kp[1]` → kp2, `contenders[1].kv[0]` → c2-kv1,
// `disturbances[0].torque[1]` → disturbance-torque2, `robot.com[1]` → robot-com2, `tEnd` → tend), so that its message goes
// beside that control. Pure: the paths and the form's ids, no DOM.
import { parameter } from './laws.js';
import { realtimeField } from './realtime.js';
import { robotField } from './robot-fields.js';
import { PAIRS } from './state.js';

/** The map's choices and their selects. */
const MAP_CHOICES = { mapScale: 'map-scale', mapDirection: 'map-direction', mapAxis: 'map-axis' };
/** Fields named alike in the view state and the form, or by the core's JSON name. */
const PLAIN = { mode: 'mode', controller: 'controller', controllers: 'controller', steps: 'steps', tend: 'tend', tEnd: 'tend', reference: 'reference' };

/** `disturbances[0].torque[1]` → [{name: 'disturbances', index: 0}, {name: 'torque', index: 1}], or null. */
export function segments(path) {
  if (!path) return null;
  const parts = path.split('.').map((s) => /^(\w+)(?:\[(\d+)\])?$/.exec(s));
  if (parts.some((m) => !m)) return null;
  return parts.map((m) => ({ name: m[1], index: m[2] === undefined ? undefined : Number(m[2]) }));
}

/** The control of a shared field's path (no contender in it), or null. */
function sharedField([first, second]) {
  const { name, index } = first;
  const joint = (index ?? 0) + 1;
  if (name === 'gravityCompensation') return 'gravity-compensation';
  if (name === 'robot') return second ? robotField(`robot.${second.name}${second.index === undefined ? '' : `[${second.index}]`}`) : null;
  if (PAIRS.includes(name)) return `${name}${joint}`;
  if (name === 'reference' && second) return { width: 'pulse-width', gap: 'pulse-gap' }[second.name] ?? 'reference';
  if (PLAIN[name]) return PLAIN[name];
  if (name === 'load') return `load${joint}`;
  if (name === 'disturbances') {
    if (second?.name === 'torque') return `disturbance-torque${(second.index ?? 0) + 1}`;
    return { t: 'disturbance-t', duration: 'disturbance-duration' }[second?.name] ?? 'disturbance-t';
  }
  return realtimeField(name, index === undefined ? undefined : String(index)) ?? MAP_CHOICES[name] ?? null;
}

/**
 * The control `path` is about, or null (a parameter the grammar does not know, `view`): a
 * contender's law, label or own parameter in its row (`contenders[2].kv` → c3-kv1), a field the
 * line-up shares (`contenders[0].controlRate`) at its shared control.
 */
export function fieldOfPath(path) {
  const s = segments(path);
  if (!s) return null;
  if (s[0].name !== 'contenders') return sharedField(s);
  if (s[0].index === undefined) return 'lineup';
  const n = s[0].index + 1;
  const own = s[1];
  if (!own || own.name === 'law') return `c${n}-law`;
  if (own.name === 'label') return `c${n}-label`;
  if (parameter(own.name)) return `c${n}-${own.name}${(own.index ?? 0) + 1}`;
  return sharedField(s.slice(1));
}
