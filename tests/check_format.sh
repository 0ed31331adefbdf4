#!/usr/bin/env bash
# Fails when a tracked C++ file differs from clang-format's output with the
# repository's .clang-format (Google base). Fix with:
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
clang_format=${CLANG_FORMAT:-clang-format}
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find atmosphere demo tests -name '*.cpp' -o -name '*.h')
# shellcheck disable=SC2086
"$clang_format" --dry-run --Werror $files
echo "clang-format: $(echo "$files" | wc -w) files formatted"
