#!/usr/bin/env bash
# usage: fuzz/run.sh SECONDS [TARGET…]
# Runs each fuzz target (all by default) for SECONDS on one core, from the corpora seed.sh
# builds, and fails if any target crashed, leaked, timed out or ran out of memory; the input is
# left in fuzz/artifacts/TARGET/ (replay it with `cargo +nightly fuzz run TARGET FILE`, then keep
# it as a regression case in tests/fuzz/TARGET/). Needs the nightly toolchain; installs
# cargo-fuzz if it is missing. FUZZ_ARGS adds libFuzzer flags (-runs=N, -print_final_stats=1).
set -euo pipefail
cd "$(dirname "$0")"

seconds=${1:?usage: fuzz/run.sh SECONDS [TARGET…]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(asm ifc json_verify lsp)

command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
bash seed.sh

# The language server writes the stdlib for "go to definition" into the user's cache: here,
# a folder of the fuzz build's own.
export XDG_CACHE_HOME=$PWD/target/cache
# cargo-fuzz's default build: optimised, with debug assertions and overflow checks (an
# overflow in the core is a crash, as in the tests) and AddressSanitizer.
cargo +nightly fuzz build

failed=()
for target in "${targets[@]}"; do
    echo "== fuzz $target for ${seconds}s"
    # -timeout: no input of a few KB may take a second's worth of work, let alone 10 s.
    # -rss_limit_mb: the default, also the largest single allocation (-malloc_limit_mb).
    # shellcheck disable=SC2086 # FUZZ_ARGS is a list of flags
    if ! cargo +nightly fuzz run "$target" "corpus/$target" -- \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        ${FUZZ_ARGS:-} 2>&1 | { grep -v '^#[0-9]*\s*\(NEW\|REDUCE\|pulse\)' || true; }; then
        failed+=("$target")
    fi
done

if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzzing failed: ${failed[*]} (inputs in fuzz/artifacts/)" >&2
    exit 1
fi
echo "fuzzing: no crash in ${targets[*]}"
