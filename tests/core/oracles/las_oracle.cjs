// Outside oracle for the LAS reader tests: decodes LAS files with @loaders.gl/las (an independent
// JavaScript implementation; LAS <= 1.3, point formats 0-3) and prints one JSON line per file
// argument with what the C++ test compares: point count, bounds, first and last point, their
// intensity and colour, or {"error": ...} when the package refuses the file. Exit code 3 means the package is not installed, so the
// test skips instead of failing. The package is found through SCANTAG_NODE_MODULES (a folder
// holding node_modules, or node_modules itself), then node's usual lookup.
'use strict';
const fs = require('fs');
const path = require('path');

function resolveLoaders() {
  const roots = (process.env.SCANTAG_NODE_MODULES || '').split(path.delimiter).filter(Boolean);
  for (const r of roots.concat([process.cwd(), __dirname])) {
    try {
      return require.resolve('@loaders.gl/las', { paths: [r, path.dirname(r)] });
    } catch (e) { /* try the next root */ }
  }
  return null;
}

async function decode(core, LASLoader, file) {
  const bytes = fs.readFileSync(file);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  let mesh;
  try {
    mesh = await core.parse(buffer, LASLoader, { worker: false, las: { fp64: true, colorDepth: 'auto', skip: 1 } });
  } catch (e) {
    return { file, error: String((e && e.message) || e) };
  }
  const pos = mesh.attributes.POSITION.value;
  const n = pos.length / 3;
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; ++i)
    for (let k = 0; k < 3; ++k) {
      const v = pos[3 * i + k];
      if (v < min[k]) min[k] = v;
      if (v > max[k]) max[k] = v;
    }
  const pt = (i) => [pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]];
  const inten = mesh.attributes.intensity.value;
  const col = mesh.attributes.COLOR_0 ? mesh.attributes.COLOR_0.value : null;
  const rgb = (i) => (col ? [col[4 * i], col[4 * i + 1], col[4 * i + 2]] : null);
  const out = { file, count: n };
  if (n > 0)
    Object.assign(out, { min, max, first: pt(0), last: pt(n - 1), firstIntensity: inten[0], lastIntensity: inten[n - 1],
                         firstRgb: rgb(0), lastRgb: rgb(n - 1) });
  return out;
}

async function main() {
  const where = resolveLoaders();
  if (!where) { console.error('@loaders.gl/las not found'); process.exit(3); }
  const { LASLoader } = require(where);
  const core = require(require.resolve('@loaders.gl/core', { paths: [path.dirname(where)] }));
  for (const file of process.argv.slice(2)) console.log(JSON.stringify(await decode(core, LASLoader, file)));
}

main().catch((e) => { console.error(String(e)); process.exit(1); });
