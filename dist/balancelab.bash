# bash completion for balancelab (issue 16), installed as
# PREFIX/share/bash-completion/completions/balancelab (bash-completion loads it on demand).
#
# Subcommands and options come from the program's own --help, read once per shell, so they
# cannot drift from the program; the bundled protocols come from the folder the program itself
# reports in `balancelab --version` (app/resource_paths.h), offered wherever a command's
# positional argument is a protocol file (run, check). Needs no bash-completion helpers.

declare -gA _balancelab_cache

# _balancelab_text BIN ARGS...: the output of `BIN ARGS...`, cached for this shell.
_balancelab_text() {
  local key="$*|${BALANCELAB_DATA_DIR-}"
  if [[ -z ${_balancelab_cache[$key]+set} ]]; then
    _balancelab_cache[$key]=$("$@" 2>/dev/null)
  fi
  printf '%s\n' "${_balancelab_cache[$key]}"
}

# _balancelab_section NAME: the entries (lines indented by two spaces) of the section "NAME:" of
# a CLI11 --help text on stdin.
_balancelab_section() {
  awk -v want="$1:" '/^[^ ].*:$/ { in_s = ($0 == want); next } in_s && /^  [^ ]/' 
}

# _balancelab_options: every option name of a --help text on stdin; with "values", only those
# taking a value (CLI11 prints a type after them: TEXT, UINT, FLOAT, ...).
_balancelab_options() {
  _balancelab_section Options | awk -v values="${1-}" '{
    n = split($1, names, ",")
    if (values != "" && $2 !~ /^[A-Z[{]/) next
    for (i = 1; i <= n; i++) print names[i]
  }'
}

# _balancelab_protocols BIN CUR: the bundled protocol files whose name or path starts with CUR.
_balancelab_protocols() {
  local line dir f
  line=$(_balancelab_text "$1" --version | grep '^bundled protocols: ')
  dir=${line#bundled protocols: }
  dir=${dir%% (*}
  [[ -d $dir ]] || return 0
  for f in "$dir"/*.toml; do
    [[ -f $f ]] || continue
    [[ ${f##*/} == "$2"* || $f == "$2"* ]] && printf '%s\n' "$f"
  done
}

# _balancelab_words: the lines on stdin as one string " a b c " (for [[ == *" w "* ]] tests).
_balancelab_words() {
  local w out=" "
  while read -r w; do out+="$w "; done
  printf '%s' "$out"
}

_balancelab() {
  local bin=${COMP_WORDS[0]} cur=${COMP_WORDS[COMP_CWORD]} help w i subs valued
  local -a path=()
  help=$(_balancelab_text "$bin" --help)
  subs=$(_balancelab_section Subcommands <<<"$help" | awk '{print $1}' | _balancelab_words)
  valued=$(_balancelab_options values <<<"$help" | _balancelab_words)
  # The words before the cursor: descend into subcommands, step over options' values.
  for ((i = 1; i < COMP_CWORD; i++)); do
    w=${COMP_WORDS[i]}
    if [[ $w == -* ]]; then
      if [[ $w != *=* && $valued == *" $w "* ]]; then ((i++)); fi
    elif [[ $subs == *" $w "* ]]; then
      path+=("$w")
      help=$(_balancelab_text "$bin" "${path[@]}" --help)
      subs=$(_balancelab_section Subcommands <<<"$help" | awk '{print $1}' | _balancelab_words)
      valued=$(_balancelab_options values <<<"$help" | _balancelab_words)
    fi
  done
  # The cursor on an option's value (a file, a number): the shell's own completion.
  if ((i > COMP_CWORD)); then
    COMPREPLY=()
    compopt -o default 2>/dev/null
    return 0
  fi
  if [[ $cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_balancelab_options <<<"$help")" -- "$cur")
    return 0
  fi
  mapfile -t COMPREPLY < <(compgen -W "$subs" -- "$cur")
  if [[ $(_balancelab_section Positionals <<<"$help") == *[Pp]rotocol* ]]; then
    # A protocol file: the bundled ones (shown by name), then *.toml files and folders here.
    compopt -o filenames 2>/dev/null
    mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(_balancelab_protocols "$bin" "$cur")
    mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -X '!*.toml' -- "$cur"; compgen -d -- "$cur")
  elif [[ $subs == " " ]]; then
    compopt -o default 2>/dev/null
  fi
  return 0
}

complete -F _balancelab balancelab
