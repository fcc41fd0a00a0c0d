#!/usr/bin/env bash
# The main job on a fresh Debian 12: install what is missing, build in Release, and run a
# headless demo on the bundled defaults. Output goes to ./demo/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBALANCE_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target balancelab
out="${1:-demo}"
mkdir -p "$out"
bin=build/release/app/balancelab
# One trial of paper 000's model 1.4.2 (ball on a see-saw, torque control, 80 ms delay) with
# the model subject; gains from balancelab's maximal-multiplicity design at that delay.
"$bin" simulate --model 1.4.2 --delay 0.08 \
  --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 \
  --init x=0.1 --duration 20 --seed 1 --out "$out/trial.csv"
echo "demo output in $out/"
