#!/usr/bin/env bash
# Runs clang-tidy-14 with the root .clang-tidy over showme's own sources (or the files given),
# using the default preset's compilation database, two files at a time.
#
#   deploy/tidy.sh [FILE...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
[ -n "$tidy" ] || { echo "tidy: clang-tidy-14 is not installed (apt-get install clang-tidy-14)" >&2; exit 1; }
[ -f build/compile_commands.json ] || { echo "tidy: no build/compile_commands.json: run cmake --preset default first" >&2; exit 1; }
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files -- '*.cpp' | grep -v '^tests/fuzz/'); fi
printf '%s\n' "${files[@]}" | xargs -P 2 -n 4 "$tidy" -p build --quiet
