#!/usr/bin/env bash
# The extension's offline checks: type-check, lint, bundle, grammar assertions, packaging.
# With a built asm-lsp (ASM_LSP=path), the .vsix carries it under server/.
set -euo pipefail
# ASM_LSP may be relative to where this was called from (`ASM_LSP=target/release/asm-lsp`).
if [ -n "${ASM_LSP:-}" ]; then
  ASM_LSP="$(realpath "$ASM_LSP")"
fi
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run -s typecheck
npm run -s lint
npm run -s bundle
npm run -s test:grammar
npm run -s test:commands
rm -rf server && mkdir -p server
if [ -n "${ASM_LSP:-}" ]; then
  # The server ships stripped (the release profile): no debug or symbol sections.
  if readelf -S "$ASM_LSP" | grep -qE '\.(debug_[a-z]+|symtab)\b'; then
    echo "error: $ASM_LSP is not stripped; build it with --release (the profiling profile keeps line tables)" >&2
    exit 1
  fi
  cp "$ASM_LSP" server/
fi
npm run -s package
unzip -l asmrep.vsix | grep -E 'extension/(dist/extension.js|syntaxes/|server/)'
