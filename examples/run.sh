#!/usr/bin/env bash
# The main job on the shipped examples: check the paper's four rule configurations, read the
# wall from the IFC model, compile each configuration against it, verify every spec
# independently, draw the elevations and the shop drawings, and export each spec for Isaac Sim,
# ROS and the site; then lay configuration (c) in each laying order and re-plan it from a
# measured wall.
# Everything lands in out/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
mkdir -p "$out"

cargo build --release --quiet --bin asmc
asmc=target/release/asmc
model=examples/wall_opening_column.ifc

echo "== check the rules"
$asmc check examples/*.asm

echo "== the wall, from $model"
$asmc elem "$model" --format table
$asmc elem "$model" > "$out/elem.json"

for rules in examples/[a-d]_*.asm; do
  name=$(basename "$rules" .asm)
  echo "== $name"
  # Wall-dependent warnings (course lines, dropped slivers) are printed, and kept in the spec.
  $asmc compile "$rules" --elem "$out/elem.json" -o "$out/$name.json" 2> "$out/$name.warnings.txt" \
    || { cat "$out/$name.warnings.txt"; exit 1; }
  grep -E '^\[[EW][0-9]+\]' "$out/$name.warnings.txt" | sed 's/^/   /' || true
  $asmc verify "$out/$name.json"
  $asmc render "$rules" --elem "$out/elem.json" -o "$out/$name.svg" 2>/dev/null
  $asmc draw "$rules" --elem "$out/elem.json" -o "$out/$name.drawing.png" 2>/dev/null
  $asmc export "$out/$name.json" --format usda --with-wall -o "$out/$name.usda"
  $asmc export "$out/$name.json" --format ros -o "$out/$name.ros.json"
  $asmc export "$out/$name.json" --format csv -o "$out/$name.csv"
done

echo "== laying orders of configuration (c): the paper's, a mason's, a robot's"
for strategy in centre_out leads_first reach_windows; do
  # The rules with a sequence section added: the same units, another order (summary on stderr).
  { cat examples/c_running_opening_center.asm; printf '\nsequence {\n    strategy = %s\n}\n' "$strategy"; } > "$out/c_$strategy.asm"
  $asmc compile "$out/c_$strategy.asm" --elem "$out/elem.json" -o "$out/c_$strategy.json" 2>&1 | grep -F 'laid '
  $asmc verify "$out/c_$strategy.json"
done

echo "== re-planning (c) from the measured wall: courses 0-1 and six units of course 2 laid, one 3 mm off, course 1 2 mm high"
$asmc replan "$out/c_running_opening_center.json" --as-built examples/c_running_opening_center.as_built.json -o "$out/c.replanned.json"
$asmc verify "$out/c.replanned.json"

echo "== a whole building: the room of examples/house, its corners bonded, one order for its four walls"
$asmc build examples/house/asmrep.toml --out-dir "$out/house" 2> "$out/house.build.txt" \
  || { cat "$out/house.build.txt"; exit 1; }
tail -3 "$out/house.build.txt"
$asmc verify "$out/house/building.json" | tail -1

echo "== done: specs, elevations (.svg), shop drawings (.drawing.png), USD stages, ROS documents, cut lists, laying orders, a re-planned spec and a building (house/) in $out/"
