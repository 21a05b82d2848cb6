#!/usr/bin/env bash
# Applies .clang-format to every C++ file of the project; with --check, only reports.
set -euo pipefail
cd "$(dirname "$0")/.."
# Tracked files and new ones not yet added (but not ignored), so a new file is checked too.
files=$(git ls-files --cached --others --exclude-standard '*.hpp' '*.cpp')
if [[ "${1:-}" == "--check" ]]; then
  clang-format --dry-run --Werror $files
else
  clang-format -i $files
fi
