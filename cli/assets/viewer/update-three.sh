#!/usr/bin/env bash
# Rebuilds the vendored three.js (three.min.js, three.LICENSE) from its npm package:
#   bash cli/assets/viewer/update-three.sh [VERSION]
# three ships no single-file minified build any more (build/three.module.js imports
# three.core.js), and a self-contained page cannot import modules, so the package's ES module
# build and its OrbitControls addon are bundled by esbuild into one minified script that
# defines the global THREE. Bump VERSION below (and in README's Performance and licence notes)
# to update; the viewer's browser test (cli/tests/browser) checks the result.
set -euo pipefail
VERSION="${1:-0.187.0}"
ESBUILD=0.25.12
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
npm install --silent --no-audit --no-fund --prefix . "three@$VERSION" "esbuild@$ESBUILD" >/dev/null
printf '%s\n' "export * from 'three';" \
  "export { OrbitControls } from 'three/addons/controls/OrbitControls.js';" >entry.mjs
npx --no-install esbuild entry.mjs --bundle --minify --format=iife --global-name=THREE \
  --legal-comments=inline --log-level=warning --outfile="$here/three.min.js"
cp node_modules/three/LICENSE "$here/three.LICENSE"
echo "three $VERSION: $(wc -c <"$here/three.min.js") bytes"
