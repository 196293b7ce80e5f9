// Every command the extension contributes is registered by its code, and every registered
// command is contributed (a command missing from either is dead in the palette or unreachable).
import assert from "node:assert/strict";
import fs from "node:fs";

const manifest = JSON.parse(fs.readFileSync(new URL("../package.json", import.meta.url), "utf8"));
const source = fs.readFileSync(new URL("../src/extension.ts", import.meta.url), "utf8");
const contributed = manifest.contributes.commands.map((c) => c.command).sort();
const registered = [...source.matchAll(/registerCommand\("([^"]+)"/g)].map((m) => m[1]).sort();
assert.deepEqual(registered, contributed);
console.log(`commands: ${contributed.length} passed, 0 failed`);
