#!/usr/bin/env bash
# The `crowd` sample (issue 10): 1,000 NPCs with crossing goals (at least 100 cells from
# their starts) on the building in the
# paper's regime, sensing each other, stepped together in one NavWorld with staggered
# decisions; reports arrival, blocked moves and the wall time per 0.1 s step.
# Usage: samples/crowd/run.sh [build_dir]   (writes build_dir/samples/crowd.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../sample_common.sh"
bake_building_cells
agents=${SGRL_SAMPLE_AGENTS:-1000}
seconds=${SGRL_SAMPLE_SECONDS:-1500}  # an uncongested route takes up to about 700 s
# Twice: with the paper's subgoal rule (each subgoal passed within 1.5), and with
# --skip-visible-subgoals (AgentDef::skipVisibleSubgoals), which lets an agent pass a
# subgoal once the next is in sight, so that a crowd does not queue at shared corners.
for mode in paper skip; do
  flags=()
  [[ $mode == skip ]] && flags=(--skip-visible-subgoals)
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
echo "wrote $samples_out/crowd_{paper,skip}.{json,png}"
