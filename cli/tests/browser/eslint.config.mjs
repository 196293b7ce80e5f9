// Lints the viewer's script (cli/assets/viewer/viewer.js, a classic browser script beside the
// embedded three.js) and this test (a Node ES module). Run from the repository's root:
// `npm run lint` here does.
import js from "@eslint/js";

const browser = Object.fromEntries(
  ["window", "document", "performance", "requestAnimationFrame", "cancelAnimationFrame"].map((name) => [name, "readonly"]),
);
const node = Object.fromEntries(["process", "console", "performance"].map((name) => [name, "readonly"]));
// The test's page functions run in the browser.
const page = Object.fromEntries(
  ["window", "atob", "Blob", "createImageBitmap", "OffscreenCanvas", "requestAnimationFrame"].map((name) => [name, "readonly"]),
);

export default [
  js.configs.recommended,
  { files: ["cli/assets/viewer/viewer.js"], languageOptions: { sourceType: "script", globals: browser } },
  { files: ["cli/tests/browser/*.mjs"], languageOptions: { sourceType: "module", globals: { ...node, ...page } } },
];
