// The single-file playground: www/ (page, styles, ES modules, the wasm, the page's worker) as one
// self-contained HTML file that works opened from file:// with no server and no network.
//   node scripts/bundle.mjs [WWW_DIR] [OUT_FILE]   (defaults www/ and dist/sepa-playground.html)
//
// How the modules travel. From file:// a module script may not load another file (the origin is
// opaque, so every fetch is cross-origin and refused), and an import map of blob: or data: URLs
// would be a second inline script the CSP must allow, loaded before any module. So the modules
// are combined here into ONE inline module script: each module's body runs in its own
// function (its own scope, so two modules may both declare `status`), in dependency order (an
// ES module graph without cycles evaluates in post order too); each `import { a } from './x.js'`
// becomes `const { a } = __modules['x.js']`, and each module returns its exports as getters.
// The page's modules are ours and small, so the rewriting is a handful of regular expressions
// that refuse, rather than guess, anything they do not recognise (`export let`, a bare import,
// a dynamic import of a local file).
//
// The wasm is inlined gzipped, as base64, and inflated once by the browser's DecompressionStream
// (Chromium 80+, Firefox 113+, Safari 16.4+): a third of its size inlined raw. wasm-bindgen's
// default export `init()` is wrapped to pass those bytes (`init({ module_or_path: bytes })`). A worker named in the page's
// code (`new Worker('./worker.js', …)`) is bundled the same way into a string, started
// from a Blob URL as a classic worker (Chromium refuses a module worker from a blob: URL under
// file://); the page sends it the compiled wasm module (www/wasm.js: no second copy of the wasm).
//
// CSP: `script-src 'sha256-…' 'wasm-unsafe-eval'` with the hash of the one inline script, so a
// script injected by a parameter still cannot run; `worker-src blob:`; the styles inlined under
// their own hash; no 'unsafe-inline'.
import { createHash } from 'node:crypto';
import { gzipSync } from 'node:zlib';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, posix } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const WASM_MODULE = 'pkg/sepa.js';
// The served page loads a first-load module before the full one (www/wasm.js); the single file
// and the element module hold the full one alone, and the first-load module's name reads it.
const ALIASES = { 'pkg/sepa_lite.js': WASM_MODULE };

/** Fails the build with a message naming the file. */
function refuse(file, why) {
  throw new Error(`scripts/bundle: ${file}: ${why}`);
}

/** `{ a, b as c }` → `a, b: c` (an import's names as a destructuring pattern). */
function namedPattern(list) {
  return list.split(',').map((s) => s.trim()).filter(Boolean).map((s) => {
    const [name, alias] = s.split(/\s+as\s+/);
    return alias ? `${name}: ${alias}` : name;
  }).join(', ');
}

/**
 * One module's source as a function body: imports become reads of `__modules`, exports a
 * returned object of getters. Returns { body, deps } (deps: module paths relative to www/).
 */
export function transform(file, source) {
  const deps = [];
  const exports = new Map(); // exported name → local expression
  let body = source.replace(/^import\s+([\s\S]*?)\s+from\s+'([^']+)';?[ \t]*$/gm, (_, clause, spec) => {
    if (!spec.startsWith('.')) refuse(file, `imports ${spec}, which is not a file of the page`);
    const path = posix.normalize(posix.join(posix.dirname(file), spec));
    const dep = ALIASES[path] ?? path;
    deps.push(dep);
    const from = `__modules[${JSON.stringify(dep)}]`;
    const ns = clause.match(/^\*\s+as\s+([\w$]+)$/);
    if (ns) return `const ${ns[1]} = ${from};`;
    const m = clause.match(/^(?:([\w$]+)\s*,?\s*)?(?:\{([\s\S]*)\})?$/);
    if (!m) refuse(file, `cannot read the import clause “${clause}”`);
    const parts = [m[1] && `default: ${m[1]}`, m[2] && namedPattern(m[2])].filter(Boolean);
    return `const { ${parts.join(', ')} } = ${from};`;
  });
  body = body.replace(/^export\s+((?:async\s+)?function\*?|class|const|var)\s+([\w$]+)/gm, (_, kind, name) => {
    exports.set(name, name);
    return `${kind} ${name}`;
  });
  body = body.replace(/^export\s*\{([^}]*)\};?[ \t]*$/gm, (_, list) => {
    for (const s of list.split(',').map((x) => x.trim()).filter(Boolean)) {
      const [local, alias] = s.split(/\s+as\s+/);
      exports.set(alias ?? local, local);
    }
    return '';
  });
  body = body.replace(/^export\s+default\s+/gm, () => {
    exports.set('default', '__default');
    return 'const __default = ';
  });
  if (/^\s*export\s/m.test(body)) refuse(file, 'has an export form the bundler does not know (export let?)');
  if (/^\s*import\s*['"]/m.test(body)) refuse(file, 'has a bare import');
  if (/\bimport\(\s*['"]\./.test(body)) refuse(file, 'imports a local file dynamically');
  if (/^(?:(?:const|let|var)\s[^\n]*=\s*)?await\b/m.test(body)) refuse(file, 'awaits at its top level, which a function scope cannot hold');
  if (/<\/script|<!--/i.test(body)) refuse(file, 'contains “</script” or “<!--”, which would end the inline script');
  if (file === WASM_MODULE) {
    // wasm-bindgen's init() fetches sepa_bg.wasm next to the module; here it gets the inlined
    // bytes (or, in a worker, a promise of the bytes the page posts).
    if (!exports.has('default')) refuse(file, 'has no default export (wasm-bindgen init)');
    const init = exports.get('default');
    exports.set('default', `((arg) => ${init}(arg ?? { module_or_path: __wasmBytes() }))`);
  }
  const getters = [...exports].map(([name, local]) => `get ${name}() { return ${local}; }`);
  return { body: `${body}\nreturn { ${getters.join(', ')} };`, deps };
}

/** The modules reachable from `entry`, dependencies first, as one script's text. */
export function combine(www, entry) {
  const order = [];
  const seen = new Set();
  const visiting = new Set();
  const bodies = new Map();
  const visit = (file) => {
    if (seen.has(file)) return;
    if (visiting.has(file)) refuse(file, 'is part of an import cycle');
    visiting.add(file);
    const { body, deps } = transform(file, readFileSync(join(www, file), 'utf8'));
    bodies.set(file, body);
    for (const dep of deps) visit(dep);
    visiting.delete(file);
    seen.add(file);
    order.push(file);
  };
  visit(entry);
  const parts = order.map((file) => `// ---- ${file}\n__modules[${JSON.stringify(file)}] = (() => {\n${bodies.get(file)}\n})();`);
  return { text: parts.join('\n'), files: order };
}

/** Workers the page's modules start (`new Worker('./x.js'…)`), as paths relative to www/. */
function workersOf(www, files) {
  const found = new Set();
  for (const file of files) {
    for (const m of readFileSync(join(www, file), 'utf8').matchAll(/new Worker\(\s*'\.\/([\w./-]+\.js)'/g)) found.add(m[1]);
  }
  return [...found];
}

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

/**
 * The script that defines `__wasmBytes()`: a promise of `wasm`'s bytes, inflated once from the
 * gzipped base64 inlined here (Uint8Array.fromBase64 where the browser has it: Chromium 140+,
 * Firefox 133+, Safari 18.2+; else atob).
 */
export function inlineWasm(wasm) {
  const base64 = gzipSync(wasm, { level: 9 }).toString('base64');
  return `const __wasmGzipBase64 = ${JSON.stringify(base64)};
let __wasmInflated = null;
const __wasmBytes = () => {
  __wasmInflated ??= (async () => {
    let gzipped = Uint8Array.fromBase64?.(__wasmGzipBase64);
    if (!gzipped) {
      const text = atob(__wasmGzipBase64);
      gzipped = new Uint8Array(text.length);
      for (let i = 0; i < text.length; i += 1) gzipped[i] = text.charCodeAt(i);
    }
    const inflated = new Blob([gzipped]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Uint8Array(await new Response(inflated).arrayBuffer());
  })();
  return __wasmInflated;
};`;
}

/** Builds the single file; returns { out, bytes, wasmBytes }. */
export function bundle(www = join(ROOT, 'www'), out = join(ROOT, 'dist', 'sepa-playground.html')) {
  const wasm = readFileSync(join(www, 'pkg', 'sepa_bg.wasm'));
  const page = combine(www, 'app.js');
  const workers = workersOf(www, page.files).map((file) => {
    const worker = combine(www, file);
    // The page sends each worker its compiled wasm module first (www/wasm.js, worker-wasm.js),
    // so a worker needs no bytes of its own.
    // A classic worker: Chromium refuses a module worker from a blob: URL under file://. The
    // one `import.meta.url` (wasm-bindgen's fetch fallback, unused here) reads the worker's URL.
    const text = worker.text.replaceAll('import.meta.url', 'self.location.href');
    if (/\bimport\.meta\b/.test(text)) refuse(file, 'uses import.meta, which a classic worker cannot');
    const source = `'use strict';
const __modules = {};
const __wasmBytes = () => Promise.reject(new Error('a worker instantiates the module its page sends'));
${text}`;
    return { file, source };
  });
  // JSON strings with "<" escaped, so no text inside can end the inline script.
  const literal = (value) => JSON.stringify(value).replace(/</g, '\\u003c');
  const script = `// SEPA PD Playground, single file (scripts/bundle): ${page.files.join(', ')}
const __modules = {};
${inlineWasm(wasm)}
// The page's workers, from Blob URLs of their bundled sources.
const __workerSources = { ${workers.map((w) => `${literal(`./${w.file}`)}: ${literal(w.source)}`).join(', ')} };
const __workerUrls = {};
const __PageWorker = globalThis.Worker;
globalThis.Worker = class extends __PageWorker {
  constructor(url, options) {
    const source = __workerSources[String(url)];
    if (source === undefined) { super(url, options); return; }
    __workerUrls[url] ??= URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    super(__workerUrls[url], { ...options, type: 'classic' });
  }
};
${page.text}
`;
  const css = readFileSync(join(www, 'style.css'), 'utf8');
  if (/<\/style/i.test(css)) refuse('style.css', 'contains “</style”');
  const csp = [
    "default-src 'none'", `script-src ${sha256(script)} 'wasm-unsafe-eval'`, 'worker-src blob:',
    `style-src ${sha256(css)}`, 'img-src data: blob:', "object-src 'none'", "base-uri 'none'", "form-action 'none'",
  ].join('; ');
  let html = readFileSync(join(www, 'index.html'), 'utf8');
  const swap = (pattern, replacement, what) => {
    if (!pattern.test(html)) refuse('index.html', `has no ${what}`);
    html = html.replace(pattern, () => replacement);
  };
  swap(/<meta http-equiv="Content-Security-Policy"[^>]*>/, `<meta http-equiv="Content-Security-Policy" content="${csp}">`, 'CSP meta element');
  swap(/<link rel="stylesheet" href="style.css">/, `<style>${css}</style>`, 'style.css link');
  swap(/<script type="module" src="app.js"><\/script>/, `<script type="module">${script}</script>`, 'app.js module script');
  // The served page's file:// guard and its note are for the page that needs a server.
  html = html.replace(/[ \t]*<script src="file-guard.js"><\/script>\n?/, '');
  html = html.replace(/<p id="needs-server"[\s\S]*?<\/p>\n?/, '');
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, html);
  return { out, bytes: Buffer.byteLength(html), wasmBytes: wasm.length };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [www, out] = process.argv.slice(2);
  const r = bundle(www, out);
  console.log(`${r.out}: ${(r.bytes / 1024).toFixed(0)} KiB (wasm ${(r.wasmBytes / 1024).toFixed(0)} KiB, inlined gzipped as base64)`);
}
