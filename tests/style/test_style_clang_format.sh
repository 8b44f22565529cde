#!/bin/sh
# The tree follows the project's .clang-format: every tracked C++ file is formatted as
# clang-format would write it. Usage: test_style_clang_format.sh SOURCE_DIR
# A change that drifts fails here with the files and lines clang-format would change; fix it with
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -eu
cd "$1"
command -v clang-format >/dev/null || { echo "FAIL: clang-format is not installed"; exit 1; }
command -v git >/dev/null && [ -d .git ] || [ -f .git ] || { echo "SKIP: not a git checkout"; exit 0; }
files=$(git ls-files '*.cpp' '*.h')
[ -n "$files" ] || { echo "FAIL: no C++ files found: the check would pass vacuously"; exit 1; }
out=$(echo "$files" | xargs clang-format --dry-run 2>&1 || true)
if [ -n "$out" ]; then
  echo "$out" | grep 'warning:' | head -40
  echo "FAIL: $(echo "$out" | grep -c 'warning:') lines differ from .clang-format"
  exit 1
fi
echo "OK: $(echo "$files" | wc -l) files formatted as .clang-format says"
