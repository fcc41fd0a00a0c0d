#!/bin/sh
# Frame timing of a real-time session with and without the console's stability-chart panel
# (issue 12: identification must never delay a frame). The same seeded session, four 20 s
# trials of a model subject (scripts/chart_panel_timing/protocol.toml), runs in a window under
# Xvfb twice: with the panel (every trial identified on the worker thread, which gives way
# while a trial runs) and with --no-chart-panel. From each database's frames table: frames, dropped frames
# (an interval over 1.5 periods) and the 50th/99th percentiles of the frame interval.
#
#   scripts/chart_panel_timing.sh [BALANCELAB]      (default build/rel/app/balancelab)
set -eu
bin=${1:-build/rel/app/balancelab}
here=$(dirname "$0")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for panel in with without; do
  flag=""
  [ "$panel" = without ] && flag=--no-chart-panel
  xvfb-run -a -s "-screen 0 1280x720x24" "$bin" run "$here/chart_panel_timing/protocol.toml" \
    --window --unattended --pace 60 --input model --subject T01 --seed 5 --quiet \
    --db "$dir/$panel.db" $flag > /dev/null
  /usr/bin/python3 - "$dir/$panel.db" "$panel" <<'PY'
import sqlite3, sys
db, panel = sys.argv[1], sys.argv[2]
rows = [r[0] * 1e3 for r in sqlite3.connect(db).execute(
    "SELECT interval_s FROM frames WHERE trial_id IS NOT NULL AND interval_s > 0 ORDER BY interval_s")]
n = len(rows)
q = lambda p: rows[min(n - 1, int(p * (n - 1) + 0.5))]
dropped = sum(r > 1.5 * 1e3 / 60 for r in rows)
print(f"| {panel} the panel | {n} | {dropped} | {q(0.5):.2f} ms | {q(0.99):.2f} ms | {rows[-1]:.2f} ms |")
PY
done
