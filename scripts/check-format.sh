#!/usr/bin/env bash
# The code's format (.clang-format: Google's style, 120 columns): lists every tracked C++ file that
# clang-format would change and exits 1 when there is one. `scripts/check-format.sh --fix` formats them.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (scripts/check-format.sh --fix)"
    bad=1
  fi
done
long=$(git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | xargs awk 'length > 120 { print FILENAME ":" FNR ": " length " columns" }')
if [ -n "$long" ]; then
  echo "$long"
  bad=1
fi
exit $bad
