#!/usr/bin/env bash
# Man pages for balancelab and every subcommand (balancelab.1, balancelab-run.1,
# balancelab-analyze-roots.1, ...), written by Debian's help2man from the program's own --help,
# so they cannot drift from the program. The build runs it after linking the binary
# (cmake/install.cmake); the subcommands are read from --help too, nested ones included.
#
# Usage: make_man_pages.sh BALANCELAB OUTDIR VERSION
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: make_man_pages.sh BALANCELAB OUTDIR VERSION" >&2
  exit 2
fi
bin=$1 out=$2 version=$3
if ! command -v help2man >/dev/null; then
  echo "make_man_pages.sh: help2man is missing: install the Debian package help2man (scripts/deps.sh)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$out"
mkdir -p "$out"

# The subcommands of a --help text on stdin, one "NAME<TAB>DESCRIPTION" a line.
subcommands() {
  awk '/^[^ ].*:$/ { in_s = ($0 == "Subcommands:"); next }
       in_s && /^  [^ ]/ { name = $1; sub(/^  [^ ]+ +/, ""); print name "\t" $0 }'
}

# page WORDS DESCRIPTION PARENT CHILDREN: one page for `balancelab WORDS` (WORDS may be empty).
page() {
  local words=$1 description=$2 parent=$3 children=$4
  local name="balancelab${words:+-${words// /-}}"
  # help2man runs a program, under the page's name: this one prints what `balancelab WORDS
  # --help` printed (walk saved it; it runs the program once per page).
  printf '#!/bin/sh\nexec cat "%s"\n' "$work/$name.help" >"$work/$name"
  chmod +x "$work/$name"
  {
    echo "[SEE ALSO]"
    local refs=() r
    if [ -n "$parent" ]; then refs+=("$parent"); fi
    for r in $children; do refs+=("$r"); done
    if [ "$name" != balancelab ] && [ "$parent" != balancelab ]; then refs=(balancelab "${refs[@]}"); fi
    for r in "${refs[@]}"; do echo ".BR $r (1),"; done
    echo "and the manual (README.md and docs/) in share/doc/balancelab of the installation."
  } >"$work/$name.h2m"
  help2man --no-info --version-string="$version" --name="$description" --section=1 \
    --source="balancelab $version" --manual="balancelab manual" --include="$work/$name.h2m" \
    --output="$out/$name.1" "$work/$name"
}

# walk WORDS DESCRIPTION PARENT: the page of `balancelab WORDS` and of each of its subcommands.
walk() {
  local words=$1 description=$2 parent=$3
  local name="balancelab${words:+-${words// /-}}"
  local subs children="" sub desc
  # argv[0] "balancelab": the usage line names no path of the build machine.
  # shellcheck disable=SC2086 # WORDS are subcommand names (no spaces inside one)
  (exec -a balancelab "$bin" $words --help) </dev/null >"$work/$name.help"
  subs=$(subcommands <"$work/$name.help")
  while IFS=$'\t' read -r -u 3 sub desc; do
    if [ -n "$sub" ]; then children+=" $name-$sub"; fi
  done 3<<<"$subs"
  page "$words" "$description" "$parent" "$children" </dev/null
  # fd 3: the programs run inside must not read the list
  while IFS=$'\t' read -r -u 3 sub desc; do
    if [ -n "$sub" ]; then walk "${words:+$words }$sub" "$desc" "$name" </dev/null; fi
  done 3<<<"$subs"
}

# The root's description: its --help's first line after "balancelab VERSION: ".
root=$("$bin" --help </dev/null | head -n 1)
walk "" "${root#*: }" ""
