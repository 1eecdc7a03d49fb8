// Reads a LAS file with @loaders.gl/las (a reader hamilton did not write) and compares it with
// the values the writer was given, listed in a CSV beside it (tests/independent/write_las.cpp):
// the header's point count, scale, offset and bounds exactly, each point's coordinates within
// half the scale (the writer's rounding to counts), intensity and classification exactly, and for
// format 7 the 16-bit red, green and blue exactly (the loader gives 8 bits of each: read once for
// the low byte, colorDepth 8, and once for the high byte, colorDepth 16).
//   usage: node read_las.mjs FILE.las EXPECTED.csv      (exit 0: all agree; 1: a difference)
import {readFileSync} from 'fs';

// Without the packages (`npm ci` in tests/independent) the test is skipped: ctest's code 77.
let load, LAZRsLoader;
try {
  ({load} = await import('@loaders.gl/core'));
  ({LAZRsLoader} = await import('@loaders.gl/las'));
} catch (e) {
  console.log('skipped: @loaders.gl/las is not installed (run `npm ci` in tests/independent): ' + e.message);
  process.exit(77);
}

// The loader fetches its wasm decoder by URL, which Node's fetch does not do for files.
const networkFetch = globalThis.fetch;
globalThis.fetch = async (url, ...rest) => {
  const u = String(url);
  if (u.startsWith('file:')) return new Response(readFileSync(new URL(u)), {headers: {'Content-Type': 'application/wasm'}});
  return networkFetch(url, ...rest);
};

const [file, expectedFile] = process.argv.slice(2);
const bytes = readFileSync(file);
const read = (colorDepth) => load(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
                                  LAZRsLoader, {worker: false, las: {shape: 'mesh', fp64: true, colorDepth}});
const mesh = await read(8);
const h = mesh.loaderData;
const lines = readFileSync(expectedFile, 'utf8').trim().split('\n');
const head = Object.fromEntries(lines[0].split(';').map((kv) => kv.split('=')));
const rows = lines.slice(2).map((l) => l.split(',').map(Number));
let failures = 0;
const check = (ok, what) => { if (!ok) { console.error('differs: ' + what); ++failures; } };
check(h.versionAsString === '1.4', `version ${h.versionAsString}`);
const format = Number(head.format);
check(h.pointsFormatId === format && h.pointsStructSize === (format === 7 ? 36 : 30),
      `format ${h.pointsFormatId}, record ${h.pointsStructSize}`);
check(h.pointsCount === rows.length, `count ${h.pointsCount} against ${rows.length}`);
const scale = head.scale.split(' ').map(Number), offset = head.offset.split(' ').map(Number);
for (let k = 0; k < 3; ++k) {
  check(h.scale[k] === scale[k], `scale ${k}: ${h.scale[k]}`);
  check(h.offset[k] === offset[k], `offset ${k}: ${h.offset[k]}`);
}
const pos = mesh.attributes.POSITION.value, intensity = mesh.attributes.intensity.value;
const cls = mesh.attributes.classification.value;
const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
let worst = 0;
rows.forEach((r, i) => {
  for (let k = 0; k < 3; ++k) {
    worst = Math.max(worst, Math.abs(pos[3 * i + k] - r[k]) / scale[k]);
    lo[k] = Math.min(lo[k], pos[3 * i + k]);
    hi[k] = Math.max(hi[k], pos[3 * i + k]);
  }
  if (intensity[i] !== r[3]) check(false, `intensity of point ${i}: ${intensity[i]} against ${r[3]}`);
  if (cls[i] !== r[4]) check(false, `classification of point ${i}: ${cls[i]} against ${r[4]}`);
});
check(worst <= 0.5 + 1e-6, `coordinates ${worst} counts from the values given (at most 0.5)`);
if (format === 7) {
  const low = mesh.attributes.COLOR_0.value, high = (await read(16)).attributes.COLOR_0.value;
  let wrong = 0;
  rows.forEach((r, i) => {
    for (let k = 0; k < 3; ++k) wrong += low[4 * i + k] + 256 * high[4 * i + k] !== r[5 + k];
  });
  check(wrong === 0, `${wrong} colour values differ from those given`);
} else {
  check(mesh.attributes.COLOR_0 === undefined, 'format 6 has no colour');
}
for (let k = 0; k < 3; ++k) {
  check(Math.abs(h.mins[k] - lo[k]) <= 1e-9 * Math.abs(lo[k]), `min ${k}: ${h.mins[k]} against ${lo[k]}`);
  check(Math.abs(h.maxs[k] - hi[k]) <= 1e-9 * Math.abs(hi[k]), `max ${k}: ${h.maxs[k]} against ${hi[k]}`);
}
console.log(`@loaders.gl/las read ${h.pointsCount} points of ${file}: worst coordinate ${worst.toFixed(3)} counts; ` +
            `${failures} differences`);
process.exit(failures === 0 ? 0 : 1);
