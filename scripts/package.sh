#!/usr/bin/env bash
# The Debian package for lab PCs: installs what is missing (scripts/deps.sh), builds balancelab
# in Release (build/release, the build demo.sh uses) and packs it with CPack's DEB generator
# (cmake/install.cmake): build/release/balancelab_VERSION_ARCH.deb, copied into $1 if given.
# On each lab PC: sudo apt install ./balancelab_VERSION_ARCH.deb (apt fetches its Depends).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBALANCE_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)"
rm -f build/release/balancelab_*.deb
(cd build/release && cpack -G DEB >/dev/null)
deb=$(ls build/release/balancelab_*.deb)
if [ $# -ge 1 ]; then
  mkdir -p "$1"
  cp "$deb" "$1/"
  deb="$1/$(basename "$deb")"
fi
echo "package: $deb"
dpkg-deb -f "$deb" Depends | sed 's/^/depends: /'
echo "install: sudo apt install ./$deb"
