#!/usr/bin/env bash
# The test job on a fresh Debian 12: install what is missing, build with warnings as errors
# and AddressSanitizer + UndefinedBehaviorSanitizer, and run every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBALANCE_WERROR=ON \
  -DBALANCE_SANITIZE=ON -DBALANCE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build/test -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build/test --output-on-failure -j"$(nproc)" --timeout 600
