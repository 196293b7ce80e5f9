#!/usr/bin/env bash
# The viewer's browser test: Debian's chromium (installed when missing), playwright-core from
# the lock file (it never downloads a browser), the viewer's script linted, then the test.
#   ASMC=target/debug/asmc bash cli/tests/browser/run.sh     (ASMREP_VIEWER_BENCH=1: the benchmark too)
set -euo pipefail
if [ -n "${ASMC:-}" ]; then
  ASMC="$(realpath "$ASMC")"
  export ASMC
fi
cd "$(dirname "$0")"
if ! command -v chromium >/dev/null; then
  sudo=$([ "$(id -u)" = 0 ] || echo sudo)
  $sudo apt-get update -qq && $sudo apt-get install -y -qq chromium >/dev/null
fi
npm ci --silent --no-audit --no-fund
npm run -s lint
node --test viewer.test.mjs
