// Outside oracle for the EPC decoder: decodes each hex EPC given on the command line with the npm
// package node-epc (Sean Arme, Apache-2.0) and prints one JSON object per line:
//   {"hex": "...", "name": "SGTIN", "parts": {...node-epc parts...}}
// or {"hex": "...", "error": "..."}. Usage: NODE_PATH=<dir with node_modules> node node_epc_oracle.js HEX...
'use strict';
const epc = require('node-epc');

async function main() {
    for (const hex of process.argv.slice(2)) {
        try {
            // node-epc parsers are singletons whose parts are reset by every parse, so decode one
            // EPC at a time and copy the parts before starting the next.
            const parsed = await epc.parse(hex);
            process.stdout.write(JSON.stringify({hex, name: parsed.getName(), parts: Object.assign({}, parsed.parts)}) + '\n');
        } catch (e) {
            process.stdout.write(JSON.stringify({hex, error: String(e && e.message || e)}) + '\n');
        }
    }
}
main();
