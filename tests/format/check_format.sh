#!/usr/bin/env bash
# The tree's C and C++ sources follow .clang-format (Debian 12's clang-format
# 14); generated/ is the emitter's output and is left as written. Lists each
# file that differs; exits 1 if any does. Fix with:
#   clang-format -i $(bash tests/format/check_format.sh . --list)
set -euo pipefail
root=$1
cd "$root"
files=$(find compiler runtime grammar sim dds view tools python/src tests examples \
          \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) | sort)
if [ "${2:-}" = --list ]; then echo "$files"; exit 0; fi
bad=0
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "$f: not formatted as .clang-format says (clang-format -i $f)"
    bad=$((bad + 1))
  fi
done
echo "format: $(echo "$files" | wc -l) files, $bad not formatted"
[ "$bad" -eq 0 ]
