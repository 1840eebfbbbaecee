// Independent E57 decode for test_io_e57_oracle.cpp: runs the npm package web-e57 (the Rust
// "e57" crate compiled to WebAssembly) and prints one JSON line: point count, bounds, first and
// last point of its XYZ export (all scans concatenated, as the package writes them).
// Usage: NODE_PATH=<prefix>/node_modules node --experimental-wasm-modules e57_oracle.mjs FILE.e57
// (bare ESM imports ignore NODE_PATH, so the script resolves the package through it itself).
import { promises as fs } from "fs";
import { createRequire } from "module";

let convertE57;
try {
    ({ convertE57 } = await import("web-e57"));
} catch (e) {
    // Fall back to NODE_PATH, which bare ESM imports ignore.
    const req = createRequire(process.cwd() + "/");
    const dirs = (process.env.NODE_PATH || "").split(":").filter(Boolean);
    let found = null;
    for (const d of dirs) {
        try { found = req.resolve(d + "/web-e57/e57.js"); break; } catch (_) {}
    }
    if (!found) { console.log(JSON.stringify({ error: "web-e57 not installed" })); process.exit(3); }
    ({ convertE57 } = await import(found));
}

const data = new Uint8Array(await fs.readFile(process.argv[2]));
let text;
try {
    const out = convertE57(data, "XYZ");
    text = typeof out === "string" ? out : new TextDecoder().decode(out);
} catch (e) {
    console.log(JSON.stringify({ error: String(e) }));
    process.exit(2);
}
const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
let count = 0, first = null, last = null;
for (const line of text.split("\n")) {
    const t = line.trim();
    if (!t) continue;
    const v = t.split(/\s+/).map(Number);
    if (v.length < 3) continue;
    for (let k = 0; k < 3; ++k) { min[k] = Math.min(min[k], v[k]); max[k] = Math.max(max[k], v[k]); }
    if (!first) first = v;
    last = v;
    ++count;
}
console.log(JSON.stringify({ count, min, max, first, last }));
