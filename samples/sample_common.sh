# Shared set-up of the sample scripts (sourced): the sgrl binary, the output folder, the
# shared maps, and a baked paper-regime building that the building, dynamic and crowd
# samples share (baked once, reused while its inputs are unchanged).
source "$(dirname "${BASH_SOURCE[0]}")/../tools/sgrl_prelude.sh" "$@"
maps=${SGRL_MAPS:-../shared/maps}
building_map="$maps/ros/willow-full-0.05.yaml"
if [[ ! -f "$building_map" ]]; then
  echo "error: $building_map not found; set SGRL_MAPS to the folder that holds ros/willow-full-0.05.yaml" >&2
  exit 2
fi
samples_out="$build_dir/samples"
mkdir -p "$samples_out"

# The paper's regime (conventions 9.1): one cell is one unit at the map's native
# resolution, robot radius 0.3 and safety 0.9 (the SPEC defaults).
building_cells="$samples_out/willow_cells.nav"
bake_building_cells() {
  if [[ ! -f "$building_cells" || "$building_cells" -ot "$sgrl" ]]; then
    echo "== baking $building_map in the paper's regime (--units cells) into $building_cells"
    "$sgrl" bake "$building_map" --units cells -o "$building_cells" --quiet
  fi
}

# Prints one summary key of a JSON report (python3 ships with Debian's base system).
summary_value() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['summary'][sys.argv[2]])" "$1" "$2"
}
