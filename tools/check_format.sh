#!/usr/bin/env bash
# format lint: fails, listing them, when a C++ file of the repository differs from what
# clang-format (Debian's, with .clang-format) makes of it. `tools/check_format.sh --fix`
# formats them instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed (tools/setup.sh)" >&2; exit 1; }
mapfile -t files < <(git ls-files -- '*.cc' '*.h' '*.cpp' '*.hpp')
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
  echo "check_format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  for f in "${bad[@]}"; do echo "$f: differs from clang-format (tools/check_format.sh --fix)"; done
  echo "check_format: ${#bad[@]} of ${#files[@]} files not formatted"
  exit 1
fi
echo "check_format: ok (${#files[@]} files)"
