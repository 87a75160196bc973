// The SEPA PD Playground page: reads the controls (or the URL), asks the wasm engine to compute
// the experiment, draws every chart, fills the metrics table, and keeps the URL a permalink.
// No framework, no bundler: ES modules loading the `wasm-pack build --target web` output, each
// with one job; this one only wires them and starts the page.
//
//   store.js     a value with listeners: the page's view state (made here, in `page`)
//   state.js     the view state's vocabulary (gains, limits, charts) and its experiment for the core
//   dom.js       $, labelOf, sizeCanvas          parse.js   numbers and lists, short, clip
//   url.js       toQuery(state) / fromQuery(search): the core's permalink grammar, its messages
//   fields.js    which control a view-state path (a link's refusal, a core error) is about
//   form.js      writeForm / readForm, the messages beside the fields, the field edited last
//   view.js      update(): form → state → core → plots, table, URL → afterCompute listeners
//   plots.js     the charts' canvases, on screen first  table.js   the metrics table
//   downloads.js PNG, CSV, copy link               presets.js the gain and line-up presets
//   contenders.js the line-up: a row per contender (law, label, own gains), its events
//   laws.js      the laws and their parameters from the core's schema (names, labels, defaults)
//   legend.js    the figures' one legend (steps' colours, contenders' line styles)
//   map.js       the uniformity map (on the pool, drawing, hover, keyboard, click to load)
//   overlay.js   a canvas over a chart's canvas, and a chart layout's data ↔ pixel mapping
//   cursor.js    the time cursor: Time, Play/Pause, speed, Focus, readout, the charts' overlays
//   robot.js     the robot view: the core's chart, the pose at the cursor, drag P to set q0
//   robot-fields.js the Robot group: the mode's robot parameters (from the core's schema)
//   link.js      opening a link: the linked view, refused parameters at their defaults
//   embed.js     view= (one chart alone, with a link to the full playground) and embed=1
//   paper.js     the "Paper figures" list, each a link to its figure's view
//   design.js    the gain design panel, wired: design-panel.js (its form and spec), design-run.js
//                (designs on the pool), design-answer.js (progress, answers), design-plot.js
//   pool.js      the page's one worker pool (worker.js), for the map and the design
//   progress.js  the time left of a running job, from the work done so far
//   sliders.js   a range slider beside each gain field, in sync with it both ways
//   sheet.js     on a phone, the controls as a sheet under the charts (the Controls button)
//   wasm.js      the page's two wasm modules, each compiled once: the first-load one before the
//                first plot, the full one for the map's drawing and the files, and sent by
//                withWasm(worker) to a pool's worker (worker-wasm.js instantiates it there)
//   folds.js     the folded groups (first visit), unfolded by a link that sets their fields
//   glossary.js  the `What is …?` buttons and their definitions
//   tour.js      `Start here` and the Tour region: tour-paper.js (the built-in steps), tour-file.js
//                (an instructor's JSON file, checked)
//   goal.js      the Goal region of an exercise link (goal=, goalContender=; goal-parse.js reads them)
//
// The page's context, `page` below, is made here and handed to the modules that need it (their
// wire functions): the wasm engine (`Playground`), which keeps the result on screen, and the view
// state in a store (the link's at first, then the one computed last: view.js sets it, the map's
// choices update it; the URL is toQuery of it). `page.shown()` is the view state on screen, or
// null while nothing is computed.
//
// Wiring: a module that draws from the kept result registers here with afterCompute(...) like
// the map and the time cursor, is redrawn by the resize and density watchers below (drawAll
// tells afterDraw listeners, so the cursor's overlays follow), and reads only the view state
// (never the form); the robot view poses the linkage from the cursor (onCursor), and its drag
// writes q0 into the form as presets.js writes gains; the design panel writes gains into the form
// as presets.js does and calls update(). The line-up changes through contenders.js (its rows, and
// the events `sepa:add-contender` / `sepa:set-contenders` that the design panel dispatches).
import { Playground } from './pkg/sepa_lite.js';
import { initWasm } from './wasm.js';
import { drawCursor, followResult, wireCursor } from './cursor.js';
import { $ } from './dom.js';
import { wireContenders } from './contenders.js';
import { wireDownloads } from './downloads.js';
import { applyView, followLink } from './embed.js';
import { followDesign, wireDesign } from './design.js';
import { markEdited, prepareMessages } from './form.js';
import { foldFor, unfoldMessages } from './folds.js';
import { wireGlossary } from './glossary.js';
import { wireGoal } from './goal.js';
import { fillLegend } from './legend.js';
import { openLink } from './link.js';
import { drawMap, followMap, wireMap } from './map.js';
import { addPaperFigures } from './paper.js';
import { afterDraw, drawAll, drawStale, wirePlots } from './plots.js';
import { wirePresets } from './presets.js';
import { followDrag, followFocus, wireRobot } from './robot.js';
import { buildRobotFields } from './robot-fields.js';
import { wireSheet } from './sheet.js';
import { wireSliders } from './sliders.js';
import { createStore } from './store.js';
import { writeTable } from './table.js';
import { wireTour } from './tour.js';
import { fromQuery, keepPageParams } from './url.js';
import { afterCompute, schedule, update, wireView } from './view.js';

const status = $('status');

/** The page's context: its engine and its view state (see above). */
export const page = {
  engine: null,
  /** The spec the engine computed last (what it holds), or null. */
  computed: null,
  view: createStore(null),
  /** The view state on screen, or null while nothing is computed. */
  shown() {
    return this.engine?.runCount() ? this.view.get() : null;
  },
};

async function main() {
  $('needs-server')?.remove(); // the module runs: no server problem to report (file-guard.js)
  const general = prepareMessages(status);

  await initWasm();
  page.engine = new Playground();
  buildRobotFields(); // from the core's schema: before the link fills the form
  const reading = fromQuery(location.search);
  keepPageParams(reading.own); // tour=, goal=, goalContender= stay in the address
  page.view.set(reading.state);
  foldFor(reading.given);
  const viewNote = applyView(reading.state);
  wireView(page);
  wirePlots(page);
  wireContenders(() => update());
  wireCursor(page);
  wireRobot(page);
  afterDraw(drawCursor);
  afterCompute(fillLegend);
  afterCompute(followResult);
  afterCompute(followFocus); // after followResult: the focus of the new runs
  afterCompute(followMap);
  afterCompute(followLink);
  afterCompute(followDrag);
  afterCompute(followDesign);
  wireMap(page); // before the first compute: followMap reads the map's choices
  wireDesign(page);
  wireGoal(reading.own); // before the link's compute: it checks every computed view
  openLink(page, reading, general);
  unfoldMessages();
  if (viewNote) general.textContent = [general.textContent, viewNote].filter(Boolean).join(' · ');

  const form = $('controls');
  form.addEventListener('input', (e) => {
    markEdited(e.target.id);
    schedule();
  });
  form.addEventListener('change', schedule);
  form.addEventListener('submit', (e) => e.preventDefault());
  wireDownloads(page);
  addPaperFigures();
  wirePresets();
  wireSliders();
  wireSheet();
  wireGlossary();
  await wireTour(page, general, reading.own);
  new ResizeObserver(() => { if (page.shown()) drawAll(); }).observe(document.querySelector('.plots'));
  // A printout shows every chart and the table at once: none may wait for the viewport.
  window.addEventListener('beforeprint', () => { drawStale(); writeTable(); });
  new ResizeObserver(() => drawMap()).observe($('map'));
  // A window moved to a screen of another pixel density: redraw sharp there (no resize fires).
  const watchDensity = () => {
    matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
      if (page.shown()) drawAll();
      drawMap();
      watchDensity();
    }, { once: true });
  };
  watchDensity();
}

main().catch((e) => {
  status.textContent = `The simulator could not start: ${e.message}`;
});
