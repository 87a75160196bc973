// <sepa-chart>: one chart of the playground in any page (SPEC §19). Its attributes are the
// permalink's query parameters (`mode`, `kp`, `c2`, `c2.kv`, `steps`, `view`, …; `view` defaults
// to `response`); it computes that view state with the core and draws the chart as `view=NAME`
// does (the same spec, the same drawing call, the chart's own legend), sized by its box in device
// pixels. An attribute change recomputes and redraws; a resize or a new pixel density redraws.
// `view=map` sweeps the uniformity map on the main thread (element-map.js), after a frame that
// says so.
//
//   loaded by a module script (src="sepa-element.js", type="module"), then in the page:
//   <sepa-chart mode="serial" kp="9,9" view="phase" style="height: 20rem"></sepa-chart>
//
// Every element of a page shares one wasm instance (compiled and instantiated once, at the first
// element's connection), each keeping its own computed experiment (a Playground) in it. A
// parameter the link reading refuses keeps its default, as on the page, and a refused or failed
// computation is written on the canvas; both are also said in the element's note line.
//
// The module's default export is an anywidget front end (`render({ model, el })`): a <sepa-chart>
// showing the model's `query` (a permalink query string), redrawn on `change:query`.
// `scripts/bundle-element.mjs` writes it with the wasm inlined to dist/sepa-element.js.
import { Playground } from './pkg/sepa_lite.js';
import { sizeCanvas, writeOnCanvas } from './dom.js';
import { computeMap, drawMap } from './element-map.js';
import { CHARTS, spec } from './state.js';
import { fromQuery } from './url.js';
import { parameterNames } from './laws.js';
import { fullWasm, initWasm } from './wasm.js';

export const TAG = 'sepa-chart';

/** The page's `view=` names, each of which an element draws. */
const VIEWS = [...CHARTS, 'robot', 'map'];
/** The map's parameters: read by the core with the others, but kept out of the experiment's key. */
const MAP_KEYS = ['mapScale', 'mapDirection', 'mapAxis'];

/** Each canvas's accessible name, as on the page (index.html); the robot's without its drag. */
export const LABELS = {
  response: 'Joint angle response: q (rad) against time t (s), one curve per step, target dashed',
  torque: 'Motor torque: τ (N·m) against time t (s), one panel per acting motor',
  phase: 'Joint phase planes: error rate ė (rad/s) against error e (rad), with the switching line and the shaded desirable region',
  omega: 'Damping modulation Ω (dimensionless, log scale) against time t (s)',
  lyapunov: 'Lyapunov function V (J) against time t (s)',
  robot: 'robot: the linkage drawn to scale, linkage inferred from eq. 9, with the start pose, the target pose and the end-effector paths',
  map: 'Uniformity map: worst overshoot over d0 and the step magnitude or a real-time quantity, one heat map per contender',
};

/** Attributes of every HTML element, never a permalink parameter. */
const GLOBAL = /^(?:id|class|style|title|hidden|slot|lang|dir|tabindex|role|part|inert|is|aria-.*|data-.*|on.*)$/;

/** The permalink names that HTML lower-cases in an attribute, besides the laws' parameters. */
const CAMEL = ['torqueLimit', 'controlRate', 'velocityFilterHz', 'gravityCompensation', 'mapScale', 'mapDirection', 'mapAxis'];
let cased = null;

/**
 * The permalink name of a lower-cased attribute name (`torquelimit` → `torqueLimit`, `c2.emax`'s
 * `emax` → `eMax`): the names above and the schema's law parameters (laws.js), read once the wasm
 * is instantiated (before that, only the names above).
 */
function casedName(name) {
  if (!cased) {
    let params = null;
    try { params = parameterNames(); } catch { /* the wasm is not instantiated yet */ }
    const map = new Map([...CAMEL, ...(params ?? [])].map((n) => [n.toLowerCase(), n]));
    if (!params) return map.get(name) ?? name;
    cased = map;
  }
  return cased.get(name) ?? name;
}

/** The permalink parameter of attribute `name`, or null for an element's own attribute. */
export function parameterOf(name) {
  if (GLOBAL.test(name)) return null;
  const contender = /^(c\d+)\.(.+)$/.exec(name);
  if (contender) return `${contender[1]}.${casedName(contender[2])}`;
  return casedName(name);
}

let wasm = null; // the page's one instantiation, once an element asked for it

/** The wasm of every element of the page, instantiated on first call. */
export function wasmReady() {
  wasm ??= initWasm();
  return wasm;
}

const STYLE = `
:host { display: block; position: relative; aspect-ratio: 16 / 9; min-height: 4rem; }
:host([view="robot"]) { aspect-ratio: 1 / 1; }
:host([view="map"]) { aspect-ratio: 21 / 9; }
:host([hidden]) { display: none; }
canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
p { position: absolute; left: 0; bottom: 0; margin: 0; padding: .15rem .4rem; max-width: 100%;
    box-sizing: border-box; font: .8rem/1.3 system-ui, sans-serif; color: #7a1f1f;
    background: rgba(255, 255, 255, .92); }
p:empty { display: none; }
`;

/** The custom element `<sepa-chart>`. */
export class SepaChart extends HTMLElement {
  #canvas;
  #note;
  #playground = null; // this element's computed experiment, in the shared wasm
  #computed = null; // the query of the experiment kept in #playground
  #view = 'response';
  #state = null; // the view state of the kept query
  #failure = ''; // why the kept query drew nothing (a refusal), or ''
  #map = null; // view=map: { key, result | failure } once swept, { key } while waiting
  #scale = 'shared'; // view=map: its colour scale
  #notes = []; // what the link reading and the core said of the kept query
  #skipped = []; // names of the last `query` set that are no attribute names
  #observers = []; // the attributes' and the size's, while connected
  #connection = new AbortController(); // aborted at disconnection (the density listener)
  #queued = false;
  #draws = 0;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = STYLE;
    this.#canvas = document.createElement('canvas');
    this.#canvas.setAttribute('role', 'img');
    this.#canvas.setAttribute('part', 'canvas');
    this.#note = document.createElement('p');
    this.#note.setAttribute('role', 'status');
    this.#note.setAttribute('part', 'note');
    root.append(style, this.#canvas, this.#note);
  }

  /** The permalink query string of the element's attributes (`mode=serial&kp=9,9`). */
  get query() {
    const params = new URLSearchParams();
    for (const { name, value } of this.attributes) {
      const key = parameterOf(name);
      if (key !== null) params.append(key, value);
    }
    return params.toString();
  }

  /** Replaces the element's parameters with those of a permalink query string (`?` optional). */
  set query(text) {
    const params = new URLSearchParams(String(text ?? ''));
    for (const { name } of [...this.attributes]) if (parameterOf(name) !== null) this.removeAttribute(name);
    const skipped = [];
    for (const [key, value] of params) {
      try {
        if (parameterOf(key.toLowerCase()) === null) skipped.push(key);
        else this.setAttribute(key, value);
      } catch {
        skipped.push(key); // not an attribute name (a space, a quote…)
      }
    }
    this.#skipped = skipped;
  }

  /** How many times the element has drawn its canvas (for tests and benches). */
  get drawCount() {
    return this.#draws;
  }

  /** The canvas (in the element's open shadow root). */
  get canvas() {
    return this.#canvas;
  }

  connectedCallback() {
    const attributes = new MutationObserver((records) => {
      if (records.some((r) => parameterOf(r.attributeName) !== null)) this.#schedule();
    });
    attributes.observe(this, { attributes: true });
    const size = new ResizeObserver(() => this.#schedule());
    size.observe(this);
    this.#observers = [attributes, size];
    this.#connection = new AbortController();
    this.#watchDensity();
    this.#schedule();
  }

  disconnectedCallback() {
    for (const o of this.#observers) o.disconnect();
    this.#observers = [];
    this.#connection.abort();
    this.#playground?.free();
    this.#playground = null;
    this.#computed = null;
    this.#map = null;
  }

  /** Redraws at a new device pixel ratio (a window moved to another screen: no resize fires). */
  #watchDensity() {
    const ratio = matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    ratio.addEventListener('change', () => {
      this.#schedule();
      this.#watchDensity();
    }, { once: true, signal: this.#connection.signal });
  }

  /** Updates once the wasm is ready, once for what changed together (a microtask later). */
  #schedule() {
    if (this.#queued) return;
    this.#queued = true;
    wasmReady().then(() => {
      this.#queued = false;
      if (this.isConnected) this.#update();
    }, (e) => {
      this.#queued = false;
      this.#say(`The chart could not start: ${e.message}`);
    });
  }

  /** Computes the attributes' view state if it changed (the view alone needs no compute), then draws. */
  #update() {
    const params = new URLSearchParams(this.query);
    const notes = this.#skipped.map((key) => `“${key.slice(0, 24)}” is not a parameter name; ignored`);
    this.#view = params.get('view') ?? 'response';
    if (!VIEWS.includes(this.#view)) {
      notes.push(`view=“${this.#view.slice(0, 40)}” is not one of ${VIEWS.join(', ')}; showing the joint angles`);
      this.#view = 'response';
    }
    this.#canvas.setAttribute('aria-label', LABELS[this.#view]);
    params.delete('view');
    const mapParams = new URLSearchParams();
    for (const name of MAP_KEYS) {
      if (params.has(name)) mapParams.set(name, params.get(name));
      params.delete(name);
    }
    const { state: mapState, notes: mapNotes } = fromQuery(mapParams.toString());
    notes.push(...mapNotes);
    const choice = { mapScale: mapState.mapScale, mapDirection: mapState.mapDirection, mapAxis: mapState.mapAxis };
    this.#scale = choice.mapScale;
    const key = params.toString();
    if (key !== this.#computed) this.#compute(key);
    const mapKey = `${key}#${choice.mapDirection}#${choice.mapAxis}`;
    if (this.#view === 'map' && !this.#failure && this.#map?.key !== mapKey) this.#sweepSoon(mapKey, choice);
    const mapFailure = this.#view === 'map' && this.#map?.failure ? [`Map not computed: ${this.#map.failure}`] : [];
    this.#note.textContent = [...notes, ...this.#notes, ...mapFailure].join(' · ');
    this.#draw();
  }

  /** Sweeps the map once the frame that says so has painted (a sweep holds the main thread). */
  #sweepSoon(key, choice) {
    this.#map = { key };
    requestAnimationFrame(() => setTimeout(async () => {
      if (!this.isConnected || this.#map?.key !== key) return; // superseded meanwhile
      if (this.#view !== 'map') {
        this.#map = null; // swept when the map is asked for again
        return;
      }
      try {
        await fullWasm(); // the sweep and the map's drawing are in the page's full module
      } catch (e) {
        this.#map.failure = `the map's wasm did not load: ${e.message}`;
      }
      if (!this.isConnected || this.#map?.key !== key) return;
      if (this.#view !== 'map') {
        this.#map = null;
        return;
      }
      if (!this.#map.failure) Object.assign(this.#map, computeMap(this.#state, choice));
      if (this.#map.failure) this.#addNote(`Map not computed: ${this.#map.failure}`);
      this.#draw();
    }));
  }

  #addNote(text) {
    this.#note.textContent = [this.#note.textContent, text].filter(Boolean).join(' · ');
  }

  /** Runs the experiment of a query (without view=) into the element's Playground. */
  #compute(query) {
    this.#computed = query;
    this.#playground ??= new Playground();
    const { state, notes } = fromQuery(query);
    this.#state = state;
    this.#notes = notes;
    this.#failure = '';
    try {
      this.#playground.compute(spec(state));
    } catch (e) {
      this.#failure = e.message;
      this.#notes.push(`Not computed: ${e.message}`);
    }
  }

  /**
   * Draws the kept experiment's chart at the canvas's size (nothing while it has none); a map not
   * swept yet is a message, not a draw.
   */
  #draw() {
    const canvas = this.#canvas;
    if (canvas.clientWidth === 0 || canvas.clientHeight === 0) return;
    const dpr = sizeCanvas(canvas);
    const map = this.#view === 'map' ? this.#map : null;
    if (map && !this.#failure && !map.result && !map.failure) {
      writeOnCanvas(canvas, 'Computing the uniformity map…', dpr);
      return;
    }
    let layout = null;
    if (this.#failure) writeOnCanvas(canvas, `Not computed: ${this.#failure}`, dpr);
    else if (map?.failure) writeOnCanvas(canvas, `Map not computed: ${map.failure}`, dpr);
    else {
      try {
        if (map) layout = drawMap(canvas, map.result, dpr, this.#scale);
        else if (this.#view === 'robot') layout = this.#playground.drawRobot(canvas, dpr, 0, true);
        else layout = this.#playground.draw(this.#view, canvas, dpr, true);
      } catch (e) {
        writeOnCanvas(canvas, `The ${this.#view} plot could not be drawn: ${e.message}`, dpr);
        this.#addNote(`The ${this.#view} plot could not be drawn: ${e.message}`);
      }
    }
    this.#draws += 1;
    this.dispatchEvent(new CustomEvent('sepa:drawn', { bubbles: true, detail: { view: this.#view, layout, query: this.#computed } }));
  }

  /** Writes a message where the chart would be (the wasm did not start). */
  #say(message) {
    this.#note.textContent = message;
    if (this.#canvas.clientWidth) writeOnCanvas(this.#canvas, message, sizeCanvas(this.#canvas));
  }
}

// A second copy of this module on the page (a notebook's widgets each load their own) leaves the
// first definition, and with it the first copy's wasm, in place.
if (!customElements.get(TAG)) customElements.define(TAG, SepaChart);

/** The anywidget front end: the model's `query` in a <sepa-chart>, redrawn on `change:query`. */
export default {
  render({ model, el }) {
    const chart = document.createElement(TAG);
    chart.style.width = '100%';
    chart.query = model.get('query') ?? '';
    const follow = () => { chart.query = model.get('query') ?? ''; };
    model.on('change:query', follow);
    el.append(chart);
    return () => {
      model.off('change:query', follow);
      chart.remove();
    };
  },
};
