#!/usr/bin/env bash
# Checks that every tracked C++ file (third_party/ excepted) is formatted with the project's
# .clang-format, by Debian 12's clang-format 14 (another version formats some lines
# differently). Run by .ci/run; to fix a file it names: clang-format -i FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
format=clang-format-14
command -v "$format" >/dev/null 2>&1 || format=clang-format
git ls-files -z -- '*.cpp' '*.h' ':(exclude)*third_party/*' |
  xargs -0 "$format" --dry-run --Werror
