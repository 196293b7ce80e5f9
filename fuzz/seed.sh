#!/usr/bin/env bash
# Builds the fuzz targets' seed corpora in fuzz/corpus/<target>/ from the test data, so that no
# corpus is committed: the rule files, the IFC models and broken STEP files, the ElemRep, rules
# and task-spec JSON of the tests, every regression input (tests/fuzz/<target>/), and for `lsp`
# whole sessions over the example rule files (written by seed_lsp.py). Idempotent: a seed is
# named by its content's hash, and what the fuzzer added to a corpus stays.
set -euo pipefail
cd "$(dirname "$0")/.."

corpus=fuzz/corpus
mkdir -p "$corpus"/{asm,ifc,json_verify,lsp}

# Copies each file named on standard input into the corpus of $1, under its SHA-1.
seed() {
    local target=$1 file hash
    while IFS= read -r file; do
        hash=$(sha1sum "$file" | cut -c1-40)
        cp "$file" "$corpus/$target/$hash"
    done
}

find tests examples stdlib -name '*.asm' | seed asm
# The IFC models under 64 KB (the fuzzer's inputs are small; a big model is only slow).
find tests/fixtures/ifc tests/elem-errors examples tests/lsp -name '*.ifc' -size -64k | seed ifc
find tests/elem-errors -name 'input.json' | seed ifc
find tests/compile tests/elem-errors tests/verify tests/lsp tests/export tests/draw \
    -name '*.json' ! -name 'session.json' -size -64k | seed json_verify

for target in asm ifc json_verify lsp; do
    if [ -d "tests/fuzz/$target" ]; then
        find "tests/fuzz/$target" -type f | seed "$target"
    fi
done

python3 fuzz/seed_lsp.py "$corpus/lsp" examples/*.asm \
    tests/check/{syntax_keyword_typo,types_missing_unit,names_british_spelling}/input.asm

for target in asm ifc json_verify lsp; do
    echo "$target: $(find "$corpus/$target" -type f | wc -l) inputs"
done
