#!/usr/bin/env bash
# The `dynamic` sample (issue 10, paper Figure 7): on the building in the paper's regime,
# 3 boxes of 2 x 2 cells are dropped on each route's subgoal sequence right after
# planning (conventions 9.3), over 200 seeded routes; the agent keeps its plan. Reported
# with re-planning off (the paper's protocol) and on (a stuck agent plans again once,
# around the boxes, which are written into planning for it).
# Library defaults throughout: an agent is stuck after 10 s without progress (getting
# closer to its subgoal, or leaving a 1.25-unit circle round the place of its last
# progress); with re-planning it then plans again and turns on the spot to face the plan.
# Usage: samples/dynamic/run.sh [build_dir]   (writes build_dir/samples/dynamic_*.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../sample_common.sh"
bake_building_cells
pairs=${SGRL_SAMPLE_PAIRS:-200}
for replan in off on; do
  echo "== $pairs routes with 3 boxes each, re-planning $replan"
  "$sgrl" run "$building_cells" --pairs "$pairs" --min-length 200 --seed 1 --obstacles 3 --replan "$replan" \
    --json \
    >"$samples_out/dynamic_replan_$replan.json" || true
  arrived=$(summary_value "$samples_out/dynamic_replan_$replan.json" arrived)
  clean=$(summary_value "$samples_out/dynamic_replan_$replan.json" arrived_without_collisions)
  placed=$(summary_value "$samples_out/dynamic_replan_$replan.json" obstacles_placed)
  echo "   arrived $arrived of $pairs, $clean of them with 0 blocked moves; $placed boxes dropped"
done
# One route drawn as Figure 7 (boxes grey, plan blue, trajectory black), whole and as a
# close-up of its first box.
"$sgrl" run "$building_cells" --pairs 1 --min-length 200 --seed 1 --obstacles 3 --replan off --json \
  --png "$samples_out/dynamic.png" >"$samples_out/dynamic_route.json" || true
view=$(python3 -c 'import json, sys
c = json.load(open(sys.argv[1]))["routes"][0]["obstacles"][0]["centre"]
print(f"{c[0] - 15:.1f},{c[1] - 10:.1f},{c[0] + 15:.1f},{c[1] + 10:.1f}")' "$samples_out/dynamic_route.json")
"$sgrl" run "$building_cells" --pairs 1 --min-length 200 --seed 1 --obstacles 3 --replan off \
  --png "$samples_out/dynamic_closeup.png" --png-view "$view" >/dev/null || true
echo "wrote $samples_out/dynamic_replan_{off,on}.json, dynamic.png and dynamic_closeup.png (world $view)"
