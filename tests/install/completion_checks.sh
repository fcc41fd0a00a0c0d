#!/usr/bin/env bash
# Run by package_test.sh in a bare shell (bash --norc): the installed completion script, with
# the installed balancelab first on PATH, completes subcommands (nested ones too), options, and
# the bundled protocols where a protocol file is expected; an option's value is left to the
# shell's file completion.
#
# Usage: completion_checks.sh COMPLETION_FILE PREFIX
set -uo pipefail
file=$1
prefix=$(cd "$2" && pwd -P)
fail() {
  echo "completion_checks: $*" >&2
  exit 1
}
export PATH="$prefix/bin:$PATH"
unset BALANCELAB_DATA_DIR
cd "$(mktemp -d)" || exit 1  # no *.toml of the current folder among the answers
# shellcheck source=/dev/null
source "$file" || fail "sourcing $file failed"
complete -p balancelab | grep -q -- '-F _balancelab' || fail "no completion registered: $(complete -p)"

# answers WORDS...: the completions of the command line WORDS, the cursor at the last word's end.
answers() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMP_LINE="$*"
  COMP_POINT=${#COMP_LINE}
  COMPREPLY=()
  _balancelab balancelab "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
  printf '%s\n' "${COMPREPLY[@]}"
}
# expect "ANSWER..." WORDS...: the completions of WORDS are exactly ANSWER... (sorted).
expect() {
  local want got
  want=$(tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort)
  shift
  got=$(answers "$@" | sed '/^$/d' | sort)
  [ "$got" == "$want" ] || fail "'$*' completes to [${got//$'\n'/ }], expected [${want//$'\n'/ }]"
}

protocols=$prefix/share/balancelab/protocols
expect "check" balancelab ch
expect "run" balancelab ru
expect "roots" balancelab analyze ro
expect "merge" balancelab export me
expect "--subject" balancelab run --su
expect "--seed --session-number" balancelab run --se
expect "$protocols/quickstart.toml" balancelab run quick
expect "$protocols/quickstart.toml" balancelab run --subject S01 --db x.db quick
expect "$protocols/seesaw-ball.toml $protocols/seesaw-pendulum-cart.toml" balancelab check seesaw-
expect "" balancelab run --db ""  # a file name: left to the shell
# Every subcommand of --help is offered on an empty word.
subs=$(balancelab --help | awk '/^[^ ].*:$/ {s = ($0 == "Subcommands:"); next} s && /^  [^ ]/ {print $1}')
[ -n "$subs" ] || fail "balancelab --help lists no subcommands"
expect "$subs" balancelab ""
echo "completion_checks: ok"
