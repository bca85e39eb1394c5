#!/usr/bin/env bash
# Style and static checks with the repo's own configs (.clang-format, .clang-tidy):
#   ./launch_scripts/lint.sh            check formatting of every project source, tidy changed files
#   ./launch_scripts/lint.sh --fix      reformat in place
#   ./launch_scripts/lint.sh --tidy-all clang-tidy on every project source (slow)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
cd "$repo"
mapfile -t sources < <(git ls-files 'components/*.cpp' 'components/*.hpp' 'sim/*.cpp' 'sim/*.hpp' 'harness/*.cpp' \
                                     'harness/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'bench/*.cpp' 'bench/*.hpp')
case "${1:-}" in
  --fix) clang-format -i "${sources[@]}"; exit 0 ;;
  --tidy-all) tidy=("${sources[@]}") ;;
  *) mapfile -t tidy < <(git diff --name-only HEAD -- '*.cpp' | grep -E '^(components|sim|harness)/' || true) ;;
esac
status=0
clang-format --dry-run --Werror "${sources[@]}" || status=1
if [ ${#tidy[@]} -gt 0 ]; then
  [ -f "$build_dir/compile_commands.json" ] || { echo "lint: build first (no compile_commands.json)"; exit 1; }
  clang-tidy -p "$build_dir" --quiet "${tidy[@]}" || status=1
fi
exit $status
