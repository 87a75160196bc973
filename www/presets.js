// The gain presets: the paper's gains, and Kv for critical damping of PD at the typed Kp.
import { criticallyDampedKv } from './pkg/sepa.js';
import { $ } from './dom.js';
import { PAPER } from './state.js';
import { update } from './view.js';

export function wirePresets() {
  $('preset-paper').addEventListener('click', () => {
    for (const name of ['kp', 'kv', 'lambda', 'k']) {
      $(`${name}1`).value = String(PAPER[name][0]);
      $(`${name}2`).value = String(PAPER[name][1]);
    }
    update();
  });
  $('preset-critical').addEventListener('click', () => {
    const kp = [Number($('kp1').value), Number($('kp2').value)].map((v) => (Number.isFinite(v) && v > 0 ? v : 9));
    const kv = criticallyDampedKv($('mode').value, Float64Array.from(kp));
    $('kp1').value = String(kp[0]);
    $('kp2').value = String(kp[1]);
    $('kv1').value = String(+kv[0].toPrecision(6));
    $('kv2').value = String(+kv[1].toPrecision(6));
    $('controller').value = 'pd';
    update();
  });
}
