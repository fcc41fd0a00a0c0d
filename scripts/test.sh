#!/usr/bin/env bash
# The test job on a fresh Debian 12: install what is missing, build with warnings as errors
# and AddressSanitizer + UndefinedBehaviorSanitizer, and run every test with CTest but the
# slow suite (the whole stabilizability table, `ctest -L slow`, which .ci/run also runs).
# Extra arguments go to ctest (e.g. -R sim_ or -L slow). BALANCE_TEST_BUILD: the build
# directory (default build/test). Ninja and ccache are used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
build=${BALANCE_TEST_BUILD:-build/test}
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
  generator=(-G Ninja)
fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBALANCE_WERROR=ON \
  -DBALANCE_SANITIZE=ON -DBALANCE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ $# -eq 0 ]; then
  set -- -LE slow
fi
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600 "$@"
