#!/usr/bin/env bash
# Fails when any C++ file of ours differs from .clang-format's layout. Lists the
# files it checked by count, so a glob that silently matches nothing is noticed.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.hpp.in' | grep -v '\.in$')
if [ ${#files[@]} -eq 0 ]; then echo "check-format: no C++ files found" >&2; exit 1; fi
clang-format --dry-run -Werror "${files[@]}"
echo "check-format: ${#files[@]} files formatted"
