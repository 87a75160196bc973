// Opened from file:// (a downloaded folder), the page's module cannot load: the browser refuses
// every module fetch from a file. This classic script still runs there and says so, in the status
// line and the note; scripts/bundle writes dist/sepa-playground.html, one file that works from
// file://. The note is also in the HTML, and app.js removes it once the module has started.
if (location.protocol === 'file:') {
  document.addEventListener('DOMContentLoaded', () => {
    const status = document.getElementById('status');
    if (status) status.textContent = 'Not started: this page needs a web server (run scripts/serve), or open the single-file playground instead (scripts/bundle writes dist/sepa-playground.html).';
    document.getElementById('needs-server')?.classList.add('shown');
  });
}
