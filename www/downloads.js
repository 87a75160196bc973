// Downloads: each chart as PNG, the runs as CSV (SPEC §7), and the view's link copied.
import { $ } from './dom.js';
import { view } from './state.js';

/** Saves `blob` as a file called `name`. */
export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

const baseName = () => `sepa-${view.lastGood?.mode ?? 'view'}`;

/** The PNG buttons, the CSV button and Copy link. */
export function wireDownloads() {
  for (const b of document.querySelectorAll('button.png')) {
    b.addEventListener('click', () => $(b.dataset.chart).toBlob((blob) => download(`${baseName()}-${b.dataset.chart}.png`, blob)));
  }
  $('download-csv').addEventListener('click', () => download(`${baseName()}.csv`, new Blob([view.playground.csv()], { type: 'text/csv' })));
  $('copy-link').addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      $('copy-note').textContent = 'Link copied.';
    } catch {
      $('copy-note').textContent = `Link: ${location.href}`;
    }
  });
}
