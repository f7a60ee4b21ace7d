#!/usr/bin/env bash
# The `crowd` sample (issue 10): 1,000 NPCs with crossing goals (at least 100 cells from
# their starts) on the building in the
# paper's regime, sensing each other, stepped together in one NavWorld with staggered
# decisions; reports arrival, blocked moves and the wall time per 0.1 s step.
# Usage: samples/crowd/run.sh [build_dir]   (writes build_dir/samples/crowd.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../sample_common.sh"
bake_building_cells
agents=${SGRL_SAMPLE_AGENTS:-1000}
seconds=${SGRL_SAMPLE_SECONDS:-3000}  # an uncongested route takes up to about 700 s; a jam slows many
# Twice: on the plans' own subgoals (the paper), and with --lane-offset 3
# (AgentDef::laneOffset), which moves each intermediate subgoal 3 units to the right of
# the direction of travel where the planning grid stays free, so that crossing flows keep
# to separate lanes instead of meeting head-on on the one shortest line.
for mode in paper lanes; do
  flags=()
  [[ $mode == lanes ]] && flags=(--lane-offset 3)
  echo "== $agents agents with crossing goals for at most $seconds simulated seconds (staggered decisions, $mode)"
  "$sgrl" run "$building_cells" --agents "$agents" --seed 1 --stagger --min-length 100 --max-seconds "$seconds" \
    "${flags[@]}" --json --png "$samples_out/crowd_$mode.png" >"$samples_out/crowd_$mode.json" || true
  python3 - "$samples_out/crowd_$mode.json" <<'PY'
import collections, json, sys
r = json.load(open(sys.argv[1]))
for k in r:
    if not isinstance(r[k], (list, dict)):
        print(f"   {k}: {r[k]}")
print("   final status:", dict(collections.Counter(a["status"] for a in r["per_agent"])))
PY
done
echo "wrote $samples_out/crowd_{paper,lanes}.{json,png}"
