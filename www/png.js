// The resolution of a PNG: a pHYs chunk (PNG 1.2 §4.2.4.2) saying how many pixels make a metre,
// so that a figure drawn at `scale` × the screen prints at the screen's size (96 dpi × scale)
// instead of the viewer's guess. The canvas's encoder writes none; this inserts one after IHDR
// (replacing any other), and reads one back.

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
const INCH = 0.0254; // m

let table = null;

/** CRC-32 of `bytes` (ISO 3309, the PNG chunk CRC). */
export function crc32(bytes) {
  if (!table) {
    table = new Uint32Array(256);
    for (let n = 0; n < 256; n += 1) {
      let c = n;
      for (let k = 0; k < 8; k += 1) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      table[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (const b of bytes) c = table[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** Pixels per metre of 96 dpi × `scale`, rounded: 3780 at scale 1. */
export function pixelsPerMetre(scale) {
  return Math.round((96 * scale) / INCH);
}

/** The chunks of PNG `bytes` (a Uint8Array): [{type, start, end}] (start of the length field, end past the CRC). */
function chunks(bytes) {
  if (!SIGNATURE.every((b, i) => bytes[i] === b)) throw new Error('not a PNG: the signature is missing');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = [];
  for (let at = 8; at + 12 <= bytes.length;) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...bytes.subarray(at + 4, at + 8));
    const end = at + 12 + length;
    if (end > bytes.length) throw new Error(`not a PNG: the ${type} chunk runs past the end`);
    out.push({ type, start: at, end });
    at = end;
  }
  return out;
}

/** PNG `bytes` with a pHYs chunk of 96 dpi × `scale` right after IHDR, any other pHYs removed. */
export function withDensity(bytes, scale) {
  const list = chunks(bytes);
  if (list[0]?.type !== 'IHDR') throw new Error('not a PNG: IHDR is not the first chunk');
  const ppm = pixelsPerMetre(scale);
  const chunk = new Uint8Array(21);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, 9);
  chunk.set([0x70, 0x48, 0x59, 0x73], 4); // "pHYs"
  view.setUint32(8, ppm);
  view.setUint32(12, ppm);
  chunk[16] = 1; // the unit is the metre
  view.setUint32(17, crc32(chunk.subarray(4, 17)));
  const kept = list.filter((c) => c.type !== 'pHYs');
  const parts = [bytes.subarray(0, list[0].end), chunk, ...kept.slice(1).map((c) => bytes.subarray(c.start, c.end))];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/**
 * The pHYs chunk of PNG `bytes`: {x, y, unit, dpi, crcOk} (dpi from x when the unit is the
 * metre), or null when there is none.
 */
export function readDensity(bytes) {
  const c = chunks(bytes).find((k) => k.type === 'pHYs');
  if (!c) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset + c.start, c.end - c.start);
  const x = view.getUint32(8);
  const y = view.getUint32(12);
  const unit = bytes[c.start + 16];
  const crcOk = view.getUint32(17) === crc32(bytes.subarray(c.start + 4, c.start + 17));
  return { x, y, unit, dpi: unit === 1 ? x * INCH : null, crcOk };
}
