#!/usr/bin/env bash
# make tidy: the checks of .clang-tidy over the runtime, the plugin and the editor tools,
# with the compile commands of the clang build ($1). Prints only the findings.
set -euo pipefail
build_dir="$1"
jobs="${2:-2}"
if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "tidy: run 'make test-clang' first (it writes $build_dir/compile_commands.json)" >&2
  exit 1
fi
cd "$(dirname "$0")/.."
# clang-tidy prints "N warnings generated." for the (suppressed) system-header warnings of
# every file; drop those lines so that only findings remain.
git ls-files 'runtime/src/*.cpp' 'plugin/src/*.cpp' 'editor_tools/*.cpp' |
  xargs -P "$jobs" -n 4 clang-tidy -p "$build_dir" --quiet 2>&1 |
  { grep -v -E '^[0-9]+ warnings? generated\.$' || true; }
echo "tidy: no findings"
