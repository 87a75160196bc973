// The element module alone: www/sepa-element.js, the modules it imports and the wasm as ONE ES
// module, dist/sepa-element.js, which works copied alone into a book's static folder (Jupyter
// Book / MyST, Quarto, Sphinx, plain HTML) and is the anywidget front end of `sepa.Widget`.
//   node scripts/bundle-element.mjs [WWW_DIR] [OUT_FILE]   (defaults www/ and dist/sepa-element.js)
//
// The modules are combined as for the single-file page (scripts/bundle.mjs: each module's body in
// its own function, imports read from `__modules`); the wasm is inlined gzipped as base64
// (scripts/bundle.mjs, inlineWasm) and inflated at the first element's connection, not at
// import. The file is a module: its exports are the
// element module's (the default export is the anywidget front end).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { combine, inlineWasm } from './bundle.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ENTRY = 'sepa-element.js';

/** The names `file` exports by declaration (`export const X`, `export function f`, `export class C`). */
function exportedNames(source) {
  return [...source.matchAll(/^export\s+(?:const|function|class)\s+([\w$]+)/gm)].map((m) => m[1]);
}

/** Builds dist/sepa-element.js; returns { out, bytes, wasmBytes }. */
export function bundleElement(www = join(ROOT, 'www'), out = join(ROOT, 'dist', 'sepa-element.js')) {
  const wasm = readFileSync(join(www, 'pkg', 'sepa_bg.wasm'));
  const element = combine(www, ENTRY);
  const names = exportedNames(readFileSync(join(www, ENTRY), 'utf8'));
  const text = `// SEPA PD Playground, the <sepa-chart> element and anywidget front end (scripts/bundle-element.mjs):
// ${element.files.join(', ')}
const __modules = {};
${inlineWasm(wasm)}
${element.text}
const __element = __modules[${JSON.stringify(ENTRY)}];
export const { ${names.join(', ')} } = __element;
export default __element.default;
`;
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, text);
  return { out, bytes: Buffer.byteLength(text), wasmBytes: wasm.length };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [www, out] = process.argv.slice(2);
  const r = bundleElement(www, out);
  console.log(`${r.out}: ${(r.bytes / 1024).toFixed(0)} KiB (wasm ${(r.wasmBytes / 1024).toFixed(0)} KiB, inlined gzipped as base64)`);
}
