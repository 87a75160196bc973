// The gain presets: the paper's gains with the paper's line-up (NPD against PD), and Kv for critical damping of PD at the typed Kp; and the
// line-up presets (SPEC §10): the paper's NPD against PD, NPD against a PD with NPD's
// damping at rest (Ω = 2 there, so Kv·2), and every law the paper cites at its SPEC §10 defaults.
import { criticallyDampedKv } from './pkg/sepa_lite.js';
import { CONTROLLER_LINEUPS, setContenders, writeLineup } from './contenders.js';
import { $ } from './dom.js';
import { parseNumber } from './parse.js';
import { readRobot } from './robot-fields.js';
import { PAPER } from './state.js';
import { update } from './view.js';

/** The line-up presets by button id: each a function of the shared Kv (the typed one). */
export const LINEUP_PRESETS = {
  'preset-npd-pd': () => [{ law: 'npd' }, { law: 'pd' }],
  'preset-npd-pd-kv2': (kv) => [{ law: 'npd' }, { law: 'pd', label: 'PD, Kv·2', kv: kv.map((v) => 2 * v) }],
  'preset-every-law': () => ['npd', 'pd', 'seraji', 'armstrong', 'lewis'].map((law) => ({ law })),
};

export function wirePresets() {
  for (const [id, lineup] of Object.entries(LINEUP_PRESETS)) {
    $(id).addEventListener('click', () => {
      // A Kv not typed as a number doubles the paper's.
      const kv = ['kv1', 'kv2'].map((f) => parseNumber($(f).value)).map((v) => (Number.isFinite(v) ? v : 4.5));
      setContenders(lineup(kv));
    });
  }
  $('preset-paper').addEventListener('click', () => {
    for (const name of ['kp', 'kv', 'lambda', 'k']) {
      $(`${name}1`).value = String(PAPER[name][0]);
      $(`${name}2`).value = String(PAPER[name][1]);
    }
    // The paper's view: NPD against PD, whatever line-up a preset left.
    writeLineup(structuredClone(CONTROLLER_LINEUPS.both));
    update();
  });
  $('preset-critical').addEventListener('click', () => {
    const kp = [Number($('kp1').value), Number($('kp2').value)].map((v) => (Number.isFinite(v) && v > 0 ? v : 9));
    const mode = $('mode').value;
    // The robot as typed; one the core refuses (its message follows at the update below) gives
    // the default robot's Kv.
    const { robot } = readRobot(mode, {});
    let kv;
    try {
      kv = criticallyDampedKv(mode, Float64Array.from(kp), robot);
    } catch {
      kv = criticallyDampedKv(mode, Float64Array.from(kp));
    }
    $('kp1').value = String(kp[0]);
    $('kp2').value = String(kp[1]);
    $('kv1').value = String(+kv[0].toPrecision(6));
    $('kv2').value = String(+kv[1].toPrecision(6));
    $('controller').value = 'pd';
    writeLineup([{ law: 'pd' }]);
    update();
  });
}
