#!/usr/bin/env bash
# Run by package_test.sh inside a mount namespace where the source and build trees are empty:
# the installed program, from a copy in another prefix, must find its bundled files beside
# itself, check the installed protocols and run the demo session (quickstart.toml, model
# subject, into a database, exported) from the installed files alone.
#
# Usage: installed_program_checks.sh PREFIX OUT SOURCE_DIR BUILD_DIR VERSION REVISION
set -euo pipefail
prefix=$(cd "$1" && pwd -P)
out=$2 source=$3 build=$4 version=$5 revision=$6
fail() {
  echo "installed_program_checks: $*" >&2
  exit 1
}
[ ! -e "$source/protocols/library" ] || fail "the source tree is visible: $source/protocols/library"
[ ! -e "$build/CMakeCache.txt" ] || fail "the build tree is visible: $build"
unset BALANCELAB_DATA_DIR
bin=$prefix/bin/balancelab
share=$prefix/share/balancelab

# --version: what sessions record, and the bundled protocols found beside the program.
"$bin" --version >"$out.version" || fail "balancelab --version failed"
expected="balancelab $version (git $revision)
bundled protocols: $share/protocols (beside the executable $bin)"
[ "$(cat "$out.version")" == "$expected" ] ||
  fail "balancelab --version printed '$(cat "$out.version")', expected '$expected'"
# The variable, when set, is the only place looked at (no silent fallback to the prefix).
BALANCELAB_DATA_DIR=$share "$bin" --version | grep -qxF \
  "bundled protocols: $share/protocols (BALANCELAB_DATA_DIR=$share)" ||
  fail "BALANCELAB_DATA_DIR=$share not used"
BALANCELAB_DATA_DIR=$out/nowhere "$bin" --version | grep -q "^bundled protocols: not found: " ||
  fail "a wrong BALANCELAB_DATA_DIR is not reported"

# check: every installed protocol is valid.
"$bin" check "$share"/protocols/*.toml || fail "balancelab check of the installed protocols failed"

# The demo session: quickstart.toml with the model subject, into a database, exported.
mkdir -p "$out"
cd "$out"
"$bin" run "$share/protocols/quickstart.toml" --subject S01 --seed 1 --input model --db demo.db \
  >run.log 2>&1 || { cat run.log >&2; fail "balancelab run quickstart.toml failed"; }
"$bin" export demo.db --out export >export.log 2>&1 ||
  { cat export.log >&2; fail "balancelab export failed"; }
for f in samples.csv trials.csv events.csv sessions.json; do
  [ -s "export/$f" ] || fail "export wrote no $f"
done
trials=$(($(wc -l <export/trials.csv) - 1))
[ "$trials" -eq 5 ] || fail "quickstart.toml has 5 trials; trials.csv holds $trials"
grep -qF "\"app_version\": \"$version\"" export/sessions.json || fail "sessions.json: no app_version $version"
grep -qF "\"git_revision\": \"$revision\"" export/sessions.json || fail "sessions.json: no git_revision $revision"
# An installed example script drives a session too.
"$bin" run "$share/protocols/quickstart.toml" --subject S02 --seed 2 --db script.db \
  --input "script:$share/scripts/sine-0.5hz.csv" >script.log 2>&1 ||
  { cat script.log >&2; fail "balancelab run --input script:.../sine-0.5hz.csv failed"; }
echo "installed_program_checks: ok: $prefix (5 trials run and exported)"
