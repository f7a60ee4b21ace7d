#!/usr/bin/env bash
# The `dungeon` sample (issue 16): a game tilemap at tile scale. samples/dungeon/dungeon.map
# is `sgrl generate dungeon --seed 7` (rooms joined by corridors and doors two tiles wide);
# it is baked for an NPC of radius 0.35 tiles with safety 0.1 tiles, clearance to the wall
# faces, and 20 seeded routes at least 15 tiles long are driven twice: by the paper's agent
# and by --agent tight (docs/real-scale.md). The script fails unless the tight agent brings
# at least 19 of 20 NPCs home with 0 blocked moves, and unless the generator still makes
# this very map.
# Usage: samples/dungeon/run.sh [build_dir]   (writes build_dir/samples/dungeon_*.{json,png})
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/sgrl_prelude.sh" "$@"
samples_out="$build_dir/samples"
mkdir -p "$samples_out"
map=samples/dungeon/dungeon.map
level="$samples_out/dungeon.nav"
pairs=${SGRL_SAMPLE_PAIRS:-20}

"$sgrl" generate dungeon --seed 7 -o "$samples_out/dungeon_regenerated.map" >/dev/null
if ! cmp -s "$map" "$samples_out/dungeon_regenerated.map"; then
  echo "error: sgrl generate dungeon --seed 7 no longer makes $map (the generator changed)" >&2
  exit 1
fi
echo "== baking $map for an NPC of radius 0.35 tiles, safety 0.1, clearance to wall faces"
"$sgrl" bake "$map" --robot-radius 0.35 --safety 0.1 --clearance faces -o "$level" --quiet
summary_value() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['summary'][sys.argv[2]])" "$1" "$2"
}
for agent in paper tight; do
  echo "== $pairs routes (seed 1, at least 15 tiles), --agent $agent"
  "$sgrl" run "$level" --pairs "$pairs" --min-length 15 --seed 1 --agent "$agent" --json \
    --png "$samples_out/dungeon_$agent.png" >"$samples_out/dungeon_$agent.json" || true
  report="$samples_out/dungeon_$agent.json"
  echo "   arrived $(summary_value "$report" arrived) of $pairs, $(summary_value "$report" collisions) blocked moves," \
    "switching $(printf '%.3f' "$(summary_value "$report" mean_action_switching_frequency)")," \
    "length ratio $(printf '%.3f' "$(summary_value "$report" mean_length_ratio)")"
done
tight="$samples_out/dungeon_tight.json"
python3 - "$tight" "$pairs" <<'CHECK'
import json, sys
summary = json.load(open(sys.argv[1]))["summary"]
pairs = int(sys.argv[2])
need = -(-pairs * 95 // 100)  # at least 95 %, rounded up
if summary["arrived"] < need or summary["collisions"] != 0:
    sys.exit(f"error: --agent tight: {summary['arrived']} of {pairs} arrived (need {need}), "
             f"{summary['collisions']} blocked moves (need 0)")
print(f"tight agent: {summary['arrived']} of {pairs} arrived, 0 blocked moves")
CHECK
echo "wrote $samples_out/dungeon_{paper,tight}.{json,png}"
