#!/usr/bin/env bash
# The Debian package of this build tree, end to end (issue 16): cpack -G DEB, its Depends, a
# dpkg install into an empty root, the installed program run from a copy in another prefix with
# the source and build trees hidden (a private mount namespace puts empty folders over them),
# its man page read by man, its bash completion asked for a subcommand, an option and a bundled
# protocol, the installed manual's links, and dpkg --remove leaving no file behind.
#
# Usage: package_test.sh BUILD_DIR SOURCE_DIR VERSION REVISION    (ctest: install.package)
set -euo pipefail
build=$(cd "$1" && pwd -P)
source=$(cd "$2" && pwd -P)
version=$3 revision=$4
here=$(cd "$(dirname "$0")" && pwd -P)
work=$(mktemp -d "${TMPDIR:-/tmp}/balancelab-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() {
  echo "package_test: $*" >&2
  exit 1
}
step() { echo "== $*"; }

step "cpack -G DEB (the program of $build)"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/pkg" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
debs=("$work"/pkg/balancelab_*.deb)
[ -f "${debs[0]}" ] || fail "cpack wrote no balancelab_*.deb into $work/pkg"
deb=${debs[0]}

step "dpkg-deb -I: the package's name, and Depends computed from the shared libraries"
dpkg-deb -I "$deb" >"$work/info"
grep -qx ' Package: balancelab' "$work/info" || fail "no Package: balancelab in $(cat "$work/info")"
depends=$(sed -n 's/^ Depends: //p' "$work/info")
[ -n "$depends" ] || fail "the package has no Depends"
# A library the program links from each layer, with dpkg-shlibdeps' minimum version.
for lib in libc6 libstdc++6 libsqlite3-0 libpng16-16 libtomlplusplus3; do
  [[ ", $depends," =~ ,\ "$lib"\ \(\>=\ [^\)]+\), ]] || fail "Depends lacks '$lib (>= ...)': $depends"
done
if grep -q '^BALANCE_BUILD_UI:BOOL=ON' "$build/CMakeCache.txt"; then
  for pkg in libsdl2-2.0-0 libosmesa6 fonts-dejavu-core libgl1; do
    [[ ", $depends," == *", $pkg"[\ ,]* ]] || fail "Depends lacks $pkg: $depends"
  done
fi
dpkg-deb -c "$deb" | awk '{print $6}' >"$work/contents"
for f in ./usr/bin/balancelab ./usr/share/balancelab/protocols/quickstart.toml \
  ./usr/share/balancelab/scripts/sine-0.5hz.csv ./usr/share/man/man1/balancelab.1 \
  ./usr/share/man/man1/balancelab-run.1 ./usr/share/bash-completion/completions/balancelab \
  ./usr/share/doc/balancelab/README.md ./usr/share/doc/balancelab/protocols/README.md; do
  grep -qxF "$f" "$work/contents" || fail "the package lacks $f"
done

step "dpkg -i into an empty root"
root=$work/root
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
: >"$root/var/lib/dpkg/status"
# --path-include: a host's dpkg.cfg.d may drop man pages and docs (slim images); not here.
dpkg_root=(dpkg --instdir="$root" --admindir="$root/var/lib/dpkg" --log=/dev/null --path-include='*')
[ "$(id -u)" -eq 0 ] || dpkg_root+=(--force-not-root)
# --force-depends: the empty root has none of the libraries; the host's serve the program.
"${dpkg_root[@]}" --force-depends -i "$deb" >"$work/dpkg-i.log" 2>&1 ||
  { cat "$work/dpkg-i.log" >&2; fail "dpkg -i failed"; }
"${dpkg_root[@]}" -s balancelab | grep -qx 'Status: install ok installed' ||
  fail "dpkg does not list balancelab as installed"

step "every subcommand has its man page"
for sub in $("$root/usr/bin/balancelab" --help | awk '/^[^ ].*:$/ {s = ($0 == "Subcommands:"); next} s && /^  [^ ]/ {print $1}'); do
  [ -f "$root/usr/share/man/man1/balancelab-$sub.1" ] || fail "no man page balancelab-$sub.1"
done
[ -f "$root/usr/share/man/man1/balancelab-analyze-roots.1" ] || fail "no page for analyze roots"

step "the installed manual's links resolve"
python3 "$source/tests/docs/check_links.py" "$root/usr/share/doc/balancelab"
[ -n "$(find "$root/usr/share/doc/balancelab/docs" -name '*.png')" ] || fail "the manual has no pictures"

step "the installed program, copied to another prefix, with the source and build trees hidden"
moved=$work/elsewhere/lab
mkdir -p "$moved"
cp -a "$root/usr/." "$moved/"
cp "$here/installed_program_checks.sh" "$work/"
hide=("$source")
[[ $build == "$source"/* ]] || hide+=("$build")
inner=(bash "$work/installed_program_checks.sh" "$moved" "$work/session" "$source" "$build" "$version"
  "$revision")
if unshare --mount --propagation private true 2>/dev/null; then
  ns=(unshare --mount --propagation private)
elif unshare --user --map-root-user --mount true 2>/dev/null; then
  ns=(unshare --user --map-root-user --mount)
else
  fail "cannot hide the source and build trees: unshare --mount is not permitted here (root, or user namespaces, are needed)"
fi
# Inside: empty read-only folders over the trees, then the checks (a script outside them).
# shellcheck disable=SC2016 # the inner script's own arguments
"${ns[@]}" bash -c 'set -e; n=$1; shift; for ((k = 0; k < n; k++)); do mount -t tmpfs -o ro,size=4k balancelab-hidden "$1"; shift; done; exec "$@"' \
  _ "${#hide[@]}" "${hide[@]}" "${inner[@]}" || fail "the installed program failed (above)"

step "man balancelab-run from the installed files"
man_text=$(MANWIDTH=100 MANPAGER=cat man -l "$root/usr/share/man/man1/balancelab-run.1" 2>&1) ||
  fail "man -l balancelab-run.1 failed: $man_text"
for word in NAME SYNOPSIS balancelab-run --subject --db --seed 'SEE ALSO'; do
  grep -qF -- "$word" <<<"$man_text" || fail "man balancelab-run has no '$word': $man_text"
done
man_path=$(MANPATH="$root/usr/share/man" MANWIDTH=100 MANPAGER=cat man balancelab-run 2>&1) ||
  fail "MANPATH=... man balancelab-run failed: $man_path"
[ "$man_path" == "$man_text" ] || fail "man balancelab-run through MANPATH differs from man -l"

step "bash completion: a subcommand, an option, a nested subcommand, a bundled protocol"
bash --norc --noprofile "$here/completion_checks.sh" "$root/usr/share/bash-completion/completions/balancelab" \
  "$moved" || fail "the bash completion failed (above)"

step "dpkg --remove: nothing left under the root's usr/"
"${dpkg_root[@]}" --remove balancelab >"$work/dpkg-r.log" 2>&1 ||
  { cat "$work/dpkg-r.log" >&2; fail "dpkg --remove failed"; }
left=$(find "$root/usr" ! -type d 2>/dev/null || true)
[ -z "$left" ] || fail "dpkg --remove left files: $left"
"${dpkg_root[@]}" --purge balancelab >/dev/null 2>&1 || true
if "${dpkg_root[@]}" -s balancelab 2>/dev/null | grep -q '^Status: install'; then
  fail "dpkg still lists balancelab after --remove and --purge"
fi
echo "package_test: ok: $(basename "$deb"), Depends: $depends"
