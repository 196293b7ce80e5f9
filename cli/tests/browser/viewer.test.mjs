// The page of `asmc view` in headless Chromium (Debian's, WebGL through SwiftShader), driven by
// playwright-core with the network off: it renders the wall where it belongs, shows as many
// units as the spec has, k units at laying step k, and a click on a unit shows its id.
//
//   ASMC=target/debug/asmc bash cli/tests/browser/run.sh       (what .ci/run does)
//   ASMREP_VIEWER_BENCH=1 ...                                   also times a 100,000-unit wall
// It lives under cli/ because lang's build script watches every file under the root's tests/
// (its golden cases): an npm install there would rebuild the workspace.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const root = path.resolve(import.meta.dirname, "../../..");
// ASMC is relative to where the test was started (as in .ci/run); the default, to the root.
const asmc = process.env.ASMC ? path.resolve(process.env.ASMC) : path.join(root, "target/debug/asmc");
const dir = fs.mkdtempSync(path.join(os.tmpdir(), "asmrep-viewer-"));
// The flags of shared/recipes/chromium: WebGL on SwiftShader, nothing fetched in the background.
const FLAGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--use-gl=angle",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
  "--disable-background-networking",
  "--disable-component-update",
  "--no-first-run",
];
const VIEWPORT = { width: 900, height: 600 };
// The scene's background (viewer.js).
const BACKGROUND = [0xee, 0xf1, 0xf4];

let browser;
let spec;
let page;
const requests = [];

function run(...args) {
  return execFileSync(asmc, args, { cwd: root, stdio: ["ignore", "pipe", "pipe"], maxBuffer: 1 << 30 });
}

/** Opens `html` in a fresh page that may load nothing but files. */
async function open(html) {
  const context = await browser.newContext({ viewport: VIEWPORT, offline: true });
  await context.route("**/*", (route) =>
    route.request().url().startsWith("file:") ? route.continue() : route.abort(),
  );
  const opened = await context.newPage();
  opened.on("request", (request) => requests.push(request.url()));
  const errors = [];
  opened.on("pageerror", (error) => errors.push(error));
  await opened.goto(pathToFileURL(html).href);
  await opened.waitForFunction(() => window.asmrepViewer !== undefined, null, { timeout: 120_000 });
  assert.deepEqual(errors, [], "no script error");
  return opened;
}

/** The colours at `points` of a screenshot of the page, decoded by the browser itself. */
async function screenshotColours(points) {
  const png = (await page.screenshot()).toString("base64");
  return page.evaluate(
    async ({ png, points }) => {
      const bytes = Uint8Array.from(atob(png), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext("2d");
      context.drawImage(bitmap, 0, 0);
      const size = [bitmap.width, bitmap.height];
      const colours = points.map(([x, y]) => Array.from(context.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3)));
      return { size, colours };
    },
    { png, points },
  );
}

before(async () => {
  const json = path.join(dir, "c.json");
  run("compile", "examples/c_running_opening_center.asm", "--ifc", "examples/wall_opening_column.ifc", "-o", json);
  spec = JSON.parse(fs.readFileSync(json, "utf8"));
  const html = path.join(dir, "c.html");
  run("view", json, "-o", html);
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium", args: FLAGS });
  page = await open(html);
});

after(async () => {
  await browser?.close();
  fs.rmSync(dir, { recursive: true, force: true });
});

test("the page loads from its file alone and draws the wall where it belongs", async () => {
  assert.deepEqual(
    requests.filter((url) => !url.startsWith("file:")),
    [],
    "nothing requested from the network",
  );
  const { width, height } = VIEWPORT;
  // Units across the laying order, where their centres project: each drawn there.
  const ids = spec.units.filter((_, i) => i % 43 === 0).map((u) => u.id);
  const units = await page.evaluate((ids) => ids.map((id) => window.asmrepViewer.screenPoint(id)), ids);
  for (const [i, p] of units.entries()) {
    assert.ok(p.x > 0 && p.x < width && p.y > 0 && p.y < height, `${ids[i]} is in view`);
  }
  // Beyond the wall's ends, left and right of its middle, and above it: the background.
  const xs = units.map((p) => p.x);
  const ys = units.map((p) => p.y);
  const [left, right, top] = [Math.min(...xs), Math.max(...xs), Math.min(...ys)];
  const outside = [
    [left / 4, height / 2],
    [(right + width * 3) / 4, height / 2],
    [width / 2, top / 3 + 50],
  ];
  const { size, colours } = await screenshotColours([...units.map((p) => [p.x, p.y]), ...outside]);
  assert.deepEqual(size, [width, height]);
  const isBackground = (colour) => BACKGROUND.every((c, k) => Math.abs(colour[k] - c) <= 3);
  for (const [i, id] of ids.entries()) {
    assert.ok(!isBackground(colours[i]), `${id} is drawn at (${units[i].x}, ${units[i].y}): ${colours[i]}`);
  }
  for (const [i, p] of outside.entries()) {
    assert.ok(isBackground(colours[ids.length + i]), `background at (${p}): ${colours[ids.length + i]}`);
  }
});

test("it shows every unit of the spec, and k at laying step k", async () => {
  const n = spec.units.length;
  assert.equal(await page.evaluate(() => window.asmrepViewer.unitCount), n);
  assert.equal(await page.evaluate(() => window.asmrepViewer.shown()), n);
  for (const k of [0, 1, 2, 100, n - 1, n]) {
    assert.equal(await page.evaluate((k) => (window.asmrepViewer.setStep(k), window.asmrepViewer.shown()), k), k);
  }
  // The slider, as a person moves it.
  await page.locator("#step").fill("37");
  assert.equal(await page.evaluate(() => window.asmrepViewer.shown()), 37);
  assert.match(await page.locator("#count").textContent(), /^37 \/ \d+ laid, 37 shown$/);
  // The course filter, at the last step.
  await page.evaluate((n) => window.asmrepViewer.setStep(n), n);
  await page.locator("#course").selectOption("5");
  const course5 = spec.units.filter((u) => u.course === 5).length;
  assert.equal(await page.evaluate(() => window.asmrepViewer.shown()), course5);
  await page.locator("#course").selectOption("");
  assert.equal(await page.evaluate(() => window.asmrepViewer.shown()), n);
});

test("a click on a unit shows its record", async () => {
  const unit = spec.units[Math.floor(spec.units.length / 3)];
  const p = await page.evaluate((id) => window.asmrepViewer.screenPoint(id), unit.id);
  await page.mouse.click(p.x, p.y);
  const info = await page.locator("#info").textContent();
  assert.match(info, new RegExp(`^id: ${unit.id}$`, "m"));
  assert.match(info, new RegExp(`^course: ${unit.course}$`, "m"));
  assert.match(info, new RegExp(`^kind: ${unit.kind}`, "m"));
  const index = spec.sequence.indexOf(unit.id) + 1;
  assert.match(info, new RegExp(`^sequence: ${index} of ${spec.units.length}$`, "m"));
  // Nothing beyond the wall.
  assert.equal(await page.evaluate(() => window.asmrepViewer.pick(5, 300)), null);
});

// Recorded, not asserted: README's Performance section.
test("benchmark: a 100,000-unit wall loads", { skip: !process.env.ASMREP_VIEWER_BENCH }, async () => {
  const elem = JSON.parse(fs.readFileSync(path.join(root, "tests/compile/paper_c_running_opening_center/elem.json")));
  // The shipped wall, 695 m long and without its opening: about 100,000 NF units.
  Object.assign(elem, { openings: [], reference: null });
  elem.wall.length = 695_000;
  const elemPath = path.join(dir, "long.elem.json");
  fs.writeFileSync(elemPath, JSON.stringify(elem));
  const html = path.join(dir, "long.html");
  run("view", "examples/b_running_wall_center.asm", "--elem", elemPath, "-o", html);
  const started = performance.now();
  const long = await open(html);
  const opened = performance.now() - started;
  // Until the first frame is on the screen (SwiftShader draws on the CPU).
  await long.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  const total = performance.now() - started;
  const { unitCount, loadMs, setupMs } = await long.evaluate(() => window.asmrepViewer);
  const stepped = await long.evaluate(() => {
    const t = performance.now();
    window.asmrepViewer.setStep(window.asmrepViewer.unitCount >> 1);
    return performance.now() - t;
  });
  const mb = fs.statSync(html).size / 1e6;
  console.log(
    `viewer bench: ${unitCount} units, ${mb.toFixed(1)} MB page: opened in ${opened.toFixed(0)} ms, ` +
      `first frame drawn at ${total.toFixed(0)} ms ` +
      `(page's own: ${loadMs.toFixed(0)} ms from navigation, ${setupMs.toFixed(0)} ms of it the viewer's setup); ` +
      `one slider step ${stepped.toFixed(0)} ms`,
  );
  assert.ok(unitCount >= 100_000, `${unitCount} units`);
});
