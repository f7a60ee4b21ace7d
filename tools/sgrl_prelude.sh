# Shared start of the scripts that drive the built `sgrl` tool (tools/demo.sh, the samples),
# sourced with the script's arguments: $1 is the build folder (default build). Sets
# build_dir (absolute) and sgrl, and moves to the repository root, which the map paths
# are relative to.
set -euo pipefail
build_dir=${1:-build}
if [[ ! -x "$build_dir/bin/sgrl" ]]; then
  echo "error: $build_dir/bin/sgrl not found; build first (make build)" >&2
  exit 2
fi
build_dir=$(cd "$build_dir" && pwd)
cd "$(dirname "${BASH_SOURCE[0]}")/.."
sgrl="$build_dir/bin/sgrl"
