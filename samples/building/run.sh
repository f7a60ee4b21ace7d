#!/usr/bin/env bash
# The `building` sample (issue 10): the laser-built willow-full floor, 20 seeded routes,
# the paper's Table 3-5 figures beside its own. Baked twice: in the paper's regime
# (--units cells, radius 0.3, safety 0.9, routes at least 200 cells), where Tables 3-5
# are reproduced, and in metres as a user bakes a floor for a real robot (0.2 m cells,
# radius 0.3 m, safety 0.1 m, routes at least 15 m), reported as measured.
# Usage: samples/building/run.sh [build_dir]   (writes build_dir/samples/building_*.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../sample_common.sh"
bake_building_cells
pairs=${SGRL_SAMPLE_PAIRS:-20}

echo "== $pairs routes in the paper's regime (seed 1, at least 200 cells apart)"
"$sgrl" run "$building_cells" --pairs "$pairs" --min-length 200 --seed 1 --json --png "$samples_out/building_cells.png" \
  >"$samples_out/building_cells.json"

metres="$samples_out/willow_metres.nav"
echo "== baking $building_map in metres (0.2 m cells, radius 0.3 m, safety 0.1 m)"
"$sgrl" bake "$building_map" --cell-size 0.2 --robot-radius 0.3 --safety 0.1 -o "$metres" --quiet
echo "== $pairs routes in metres (seed 1, at least 15 m apart); the issue on real scale owns these targets"
"$sgrl" run "$metres" --pairs "$pairs" --min-length 15 --seed 1 --json --png "$samples_out/building_metres.png" \
  >"$samples_out/building_metres.json" || true
metres_json="$samples_out/building_metres.json"
echo "   arrived $(summary_value "$metres_json" arrived) of $pairs, $(summary_value "$metres_json" collisions) blocked moves"
tight="$samples_out/willow_metres_faces.nav"
echo "== the same floor baked with clearance to the wall faces, driven by --agent tight (docs/real-scale.md)"
"$sgrl" bake "$building_map" --cell-size 0.2 --robot-radius 0.3 --safety 0.1 --clearance faces -o "$tight" --quiet \
  >/dev/null
"$sgrl" run "$tight" --pairs "$pairs" --min-length 15 --seed 1 --agent tight --json \
  --png "$samples_out/building_metres_tight.png" >"$samples_out/building_metres_tight.json" || true
tight_json="$samples_out/building_metres_tight.json"
echo "   arrived $(summary_value "$tight_json" arrived) of $pairs, $(summary_value "$tight_json" collisions) blocked" \
  "moves, switching $(printf '%.3f' "$(summary_value "$tight_json" mean_action_switching_frequency)"), length ratio" \
  "$(printf '%.3f' "$(summary_value "$tight_json" mean_length_ratio)")"

cells_json="$samples_out/building_cells.json"
cat <<TABLE

Paper's regime, willow-full-0.05 ($pairs routes)     sgrl          paper (Buildings 1-3)
  arrived                                      $(summary_value "$cells_json" arrived) of $pairs      all
  blocked moves (collisions)                   $(summary_value "$cells_json" collisions)             0
  Table 3: action-switching frequency (mean)   $(printf '%.4f' "$(summary_value "$cells_json" mean_action_switching_frequency)")        0.0492 / 0.0849 / 0.0827
  Table 4: trajectory / SSG length (mean)      $(printf '%.4f' "$(summary_value "$cells_json" mean_length_ratio)")        0.991 / 0.971 / 0.978
  Table 5: SSG H-time (mean, us)               $(printf '%.2f' "$(summary_value "$cells_json" mean_h_time_us)")        117 / 541 / 371
  Table 5: grid A* H-time / SSG H-time         $(printf '%.1f' "$(summary_value "$cells_json" astar_over_ssg_h_time)")         178 / 195 / 107
TABLE
echo "wrote $samples_out/building_cells.{json,png}, building_metres.{json,png} and building_metres_tight.{json,png}"
