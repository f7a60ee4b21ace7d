#!/usr/bin/env bash
# The main job of `make demo`: import the bundled office tilemap, build its
# distance map and alert areas, and render them as the paper's Figure 3 a-c; then bake
# the office into a .nav level, inspect it, and render the baked level with a path.
source "$(dirname "${BASH_SOURCE[0]}")/sgrl_prelude.sh" "$@"
out="$build_dir/demo"
map=samples/office/office.tmj
mkdir -p "$out"

echo "== importing $map, building the distance map and alert areas"
# Figure 3 a-c in one picture, with the statistics of the map.
"$sgrl" render "$map" -o "$out/office.png" --layers grid,distance,alert --stats
# One picture per panel as well.
for layer in grid distance alert; do
  "$sgrl" render "$map" -o "$out/office_$layer.png" --layers "$layer" --no-captions
done
# The raw layers, rows top-down.
for layer in grid distance alert; do
  "$sgrl" export "$map" --layer "$layer" -o "$out/office_$layer.csv"
done

echo "== baking $map into $out/office.nav (the level a game loads)"
"$sgrl" bake "$map" -o "$out/office.nav"
echo "== inspecting the baked level (through the runtime loader, rebuilt and compared)"
"$sgrl" inspect "$out/office.nav" --verify
"$sgrl" render "$out/office.nav" -o "$out/office_nav.png" --layers grid,alert,alert+edges+subgoals,alert+path \
  --path 3.5,3.5:46.5,46.5

echo "== driving an NPC across the baked level (NavWorld, SA + OA policies)"
"$sgrl" run "$out/office.nav" --from 3.5,3.5 --to 46.5,46.5 --trajectory "$out/office_run.csv" --png "$out/office_run.png"

echo "wrote $out/office.png (Figure 3 a-c)"
echo "      $out/office_{grid,distance,alert}.png and .csv (one layer each)"
echo "      $out/office.nav (the baked level) and $out/office_nav.png (drawn from it)"
echo "      $out/office_run.csv and office_run.png (the NPC's trajectory, one pose per 0.1 s, and its picture)"
