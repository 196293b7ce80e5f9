#!/usr/bin/env bash
# The tree-sitter grammar's checks: the pinned CLI (built into target/ if missing), the committed
# parser up to date with grammar.js, the corpus and highlight tests, the fold and indent queries,
# and every .asm file of the repository: clean, or an ERROR/MISSING node where it is meant to be.
set -euo pipefail
cd "$(dirname "$0")"
root="$(git rev-parse --show-toplevel)"

VERSION=0.27.1
cli_root="$root/target/tree-sitter-cli"
ts="$cli_root/bin/tree-sitter"
if [ "$("$ts" --version 2>/dev/null)" != "tree-sitter $VERSION" ]; then
  # The fastest build that generates and tests (2 min on 2 cores, against 3 for a release build
  # and 5 with the default features): without the QuickJS runtime, `generate` runs grammar.js
  # with node, which the machine has; unoptimized, it still runs every check here in a second or
  # two. Its npm package downloads a binary, which these machines cannot.
  cargo install --locked --debug --no-default-features --root "$cli_root" "tree-sitter-cli@$VERSION"
fi

# The CLI's config and the compiled parser stay in target/, out of the home directory; the config
# names an empty parser directory, so that the CLI does not warn of none (it uses this one).
state="$root/target/tree-sitter"
mkdir -p "$state/parsers"
printf '{"parser-directories": ["%s"]}\n' "$state/parsers" >"$state/config.json"
export TREE_SITTER_DIR="$state" TREE_SITTER_LIBDIR="$state/lib"

echo "-- generate: the committed src/ is grammar.js's"
# ABI 14, which runtimes from tree-sitter 0.20 on load (Neovim before 0.11, Helix, Zed), not 15.
"$ts" generate --abi 14
git diff --exit-code -- src
untracked="$(git ls-files --others --exclude-standard -- src)"
if [ -n "$untracked" ]; then
  echo "error: generated but not committed: $untracked" >&2
  exit 1
fi

echo "-- corpus and highlight tests"
"$ts" test

echo "-- the fold and indent queries compile"
for query in queries/folds.scm queries/indents.scm; do
  "$ts" query --quiet "$query" test/highlight/rules.asm
done

# Invalid to the grammar, as to the language's parser: each must give an ERROR or MISSING node.
syntax_errors=(
  tests/grammar/invalid/range_without_dots.asm
  tests/grammar/invalid/size_with_two_dims.asm   # a size is three dimensions (E0205)
  tests/grammar/invalid/text_without_quotes.asm
  tests/grammar/invalid/two_facts_on_one_line.asm
  tests/grammar/invalid/unclosed_brace.asm
  tests/grammar/invalid/unknown_unit.asm         # the units are the language's five (E0202)
  tests/grammar/invalid/use_inside_section.asm   # `use` at the top only (E0115)
  tests/grammar/invalid/wrong_version.asm        # the grammar reads version 1 (E0008)
  tests/check/names_use_in_section/input.asm
  tests/check/syntax_bad_character/input.asm
  tests/check/syntax_missing_equals/input.asm
  tests/check/syntax_missing_value/input.asm
  tests/check/syntax_number_with_exponent/input.asm
  tests/check/syntax_stray_close_brace/input.asm
  tests/check/syntax_stray_token/input.asm
  tests/check/syntax_truncated_file/input.asm
  tests/check/syntax_unclosed_brace/input.asm
  tests/check/syntax_unclosed_string/input.asm
  tests/check/syntax_unknown_version/input.asm
  tests/check/types_size_of_two_lengths/input.asm
  tests/check/types_unknown_unit/input.asm
)
# Invalid only to the checker: well-formed lines whose names or values are wrong. The grammar,
# like the parser, leaves names and types to the checker (a typo keeps its highlighting), so
# these must parse clean, as must every other file.
checker_only=(
  tests/grammar/invalid/enum_value_in_length_field.asm  # E0203: which value a field takes
  tests/grammar/invalid/field_in_wrong_section.asm      # E0102: which section a field is in
  tests/grammar/invalid/length_without_unit.asm         # E0201: `10` is a well-formed number
  tests/grammar/invalid/misspelt_bond_value.asm         # E0103: the enum's values
  tests/grammar/invalid/negative_joint.asm              # E0304: a bound on the value
  tests/grammar/invalid/ratio_with_unit.asm             # E0204: a ratio where a length may stand
  tests/grammar/invalid/unknown_field.asm               # E0102: the fields' names
  tests/grammar/invalid/unknown_section.asm             # E0101: the sections' names
  tests/grammar/invalid/missing_header.asm              # W0001: a warning; the header is optional
)

echo "-- every invalid example is one or the other"
for file in "$root"/tests/grammar/invalid/*.asm; do
  file="${file#"$root/"}"
  if ! printf '%s\n' "${syntax_errors[@]}" "${checker_only[@]}" | grep -qxF "$file"; then
    echo "error: $file is in neither list of check.sh" >&2
    exit 1
  fi
done

echo "-- every .asm file of the repository"
git -C "$root" ls-files -z '*.asm' | sed -z "s|^|$root/|" | tr '\0' '\n' >"$state/files.txt"
# --quiet prints a line for each file with an ERROR or MISSING node, and exits 1 if there is one.
"$ts" parse --quiet --paths "$state/files.txt" >"$state/parse.txt" || true
failing="$(grep -E '\((ERROR|MISSING)' "$state/parse.txt" | cut -f1 | sed "s|^$root/||; s/ *$//" | sort)"
expected="$(printf '%s\n' "${syntax_errors[@]}" | sort)"
if [ "$failing" != "$expected" ]; then
  echo "error: the files with an ERROR or MISSING node (>) are not those expected (<):" >&2
  diff <(echo "$expected") <(echo "$failing") >&2 || true
  exit 1
fi
echo "$(wc -l <"$state/files.txt") files: ${#syntax_errors[@]} with the errors they are meant to have, the others clean"
