#!/usr/bin/env bash
# The main job on a fresh Debian 12: install what is missing, build in Release, and run the
# headless demo: protocols/library/quickstart.toml (five short trials) played by the model
# subject, recorded in demo/demo.db, exported to demo/export/, and its first trial drawn as
# the subject saw it (PNG frames, off-screen) in demo/frames/. Output goes to ./demo/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBALANCE_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target balancelab
out="${1:-demo}"
mkdir -p "$out"
bin=build/release/app/balancelab
protocol=protocols/library/quickstart.toml
"$bin" check "$protocol"
# A fresh database each time, so the demo is the same on every run (seed 1).
rm -f "$out/demo.db" "$out/demo.db-wal" "$out/demo.db-shm" "$out/demo.db.lock"
"$bin" run "$protocol" --subject S01 --seed 1 --input model --db "$out/demo.db"
"$bin" export "$out/demo.db" --out "$out/export"
# Pictures of the first trial from the database, two per second of sim time (no display).
rm -rf "$out/frames"
"$bin" render --db "$out/demo.db" --trial 1 --fps 2 --out "$out/frames"
echo "demo: the session is in $out/demo.db, its export (samples.csv, trials.csv, events.csv,"
echo "frames.csv, identifications.csv, reaction_trials.csv, sessions.json) in $out/export/, pictures of"
echo "trial 1 in $out/frames/"
