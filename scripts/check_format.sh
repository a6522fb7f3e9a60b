#!/usr/bin/env bash
# Fails when a C++ file of the project does not match .clang-format (clang-format-14, as
# Debian 12 ships it), new files included. `scripts/check_format.sh --fix` rewrites them instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h' | grep -E '^(core|sim|web|studio|cli|train|tests|bench|fuzz)/')
if [ "${1:-}" = "--fix" ]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
if ! clang-format-14 --dry-run --Werror "${files[@]}" 2> /tmp/cogddn-format.log; then
  grep -E "^[^ ]+:[0-9]+:[0-9]+: error" /tmp/cogddn-format.log | cut -d: -f1 | sort -u | sed 's/^/  /' >&2
  echo "format: the files above do not match .clang-format; run scripts/check_format.sh --fix" >&2
  exit 1
fi
