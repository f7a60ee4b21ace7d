#!/usr/bin/env bash
# The `dynamic` sample (issue 10, paper Figure 7): on the building in the paper's regime,
# 3 boxes of 2 x 2 cells are dropped on each route's subgoal sequence right after
# planning (conventions 9.3), over 200 seeded routes; the agent keeps its plan. Reported
# with re-planning off (the paper's protocol) and on (a stuck agent plans again once,
# around the boxes, which are written into planning for it).
# A stuck agent is one that got no closer to its subgoal for --stuck-seconds: 30 here,
# not the library's 10, because the OA detour around a 2 x 2 box at these speeds can take
# 10-25 s without approaching the subgoal (docs/nav-world-results.md gives both figures).
# Usage: samples/dynamic/run.sh [build_dir]   (writes build_dir/samples/dynamic_*.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../sample_common.sh"
bake_building_cells
pairs=${SGRL_SAMPLE_PAIRS:-200}
stuck=${SGRL_STUCK_SECONDS:-30}
for replan in off on; do
  echo "== $pairs routes with 3 boxes each, re-planning $replan, stuck after $stuck s without progress"
  "$sgrl" run "$building_cells" --pairs "$pairs" --min-length 200 --seed 1 --obstacles 3 --replan "$replan" \
    --stuck-seconds "$stuck" --json \
    >"$samples_out/dynamic_replan_$replan.json" || true
  arrived=$(summary_value "$samples_out/dynamic_replan_$replan.json" arrived)
  clean=$(summary_value "$samples_out/dynamic_replan_$replan.json" arrived_without_collisions)
  placed=$(summary_value "$samples_out/dynamic_replan_$replan.json" obstacles_placed)
  echo "   arrived $arrived of $pairs, $clean of them with 0 blocked moves; $placed boxes dropped"
done
# One route drawn as Figure 7: boxes grey, plan blue, trajectory black.
"$sgrl" run "$building_cells" --pairs 1 --min-length 200 --seed 1 --obstacles 3 --replan off \
  --png "$samples_out/dynamic.png" >/dev/null || true
echo "wrote $samples_out/dynamic_replan_{off,on}.json and dynamic.png"
