#!/usr/bin/env bash
# Checks that every C++ file of the project is laid out as .clang-format says (clang-format-14,
# Debian 12's), and names the files that are not. With --fix, formats them in place.
#
#   deploy/check-format.sh [--fix]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

clang_format=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$clang_format" ] || { echo "check-format: clang-format-14 is not installed (deploy/install-deps.sh installs it)" >&2; exit 1; }

mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.c' | grep -v '^tests/fuzz/corpus/')
if [ "${1:-}" = "--fix" ]; then
  "$clang_format" -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
if ! "$clang_format" --dry-run --Werror "${files[@]}" 2>/tmp/check-format.$$; then
  grep -oE '^[^:]+\.(cpp|hpp|h|c):' /tmp/check-format.$$ | sort -u | sed 's/:$//' | head -50 >&2
  rm -f /tmp/check-format.$$
  echo "check-format: the files above differ from .clang-format (deploy/check-format.sh --fix formats them)" >&2
  exit 1
fi
rm -f /tmp/check-format.$$
echo "check-format: ${#files[@]} files follow .clang-format"
