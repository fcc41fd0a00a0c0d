#!/usr/bin/env python3
"""The cost of sharding (issue 15): each job run by one process, and as N shards run one after
another followed by `analyze merge`, everything with one thread, so the difference is what
sharding adds (process starts, per-process set-up, writing and merging the part files). Times
are wall and CPU (user + system of the children), best of R runs; the merged file is checked
to be the single process's byte for byte. Prints a markdown table.

    scripts/shard_overhead.py BALANCELAB [--shards 4] [--runs 3] [--only chart,sweep,identify]
"""

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

CHART = ("analyze chart --plant stick-cart --actuation force --delay 0.05 "
         "--x P:0.75:1.75:200 --y D:0:0.2:200")
SWEEP = ("analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x pphi:0:150:200 "
         "--y dphi:0:25:200 --fixed dpsi=0.2 --quantum 0.000537 --saturation 0.0537 --duration 90")
# Eight 20 s trials of the stick's model subject (coloured noise), one session.
PROTOCOL = """[study]
name = "shard-overhead"
version = "1"
[defaults]
plant = "stick-cart"
actuation = "force"
params = { l = 1.0 }
duration = 20.0
countdown = 0
feedback = 0
rest = 0
[defaults.model]
gains = { P = 1.5, D = 0.22 }
reaction_delay = 0.06
noise = 0.02
noise_tau = 0.1
[[blocks]]
name = "b"
repetitions = 8
[[blocks.conditions]]
name = "c"
"""


def run(cmd):
    """Runs `cmd` (a list); returns (wall s, CPU s of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def measure(bin_path, job, shards, runs, tmp):
    args = job.split() + ["--threads", "1"]
    whole = os.path.join(tmp, "whole.csv")
    merged = os.path.join(tmp, "merged.csv")
    best = None
    for _ in range(runs):
        single = run([bin_path] + args + ["--out", whole])
        parts, shard_wall, shard_cpu = [], 0.0, 0.0
        for k in range(1, shards + 1):
            parts.append(os.path.join(tmp, f"part-{k}.csv"))
            w, c = run([bin_path] + args + ["--shard", f"{k}/{shards}", "--out", parts[-1]])
            shard_wall += w
            shard_cpu += c
        merge = run([bin_path, "analyze", "merge"] + parts + ["--out", merged])
        with open(whole, "rb") as a, open(merged, "rb") as b:
            if a.read() != b.read():
                sys.exit(f"{job}: the merged file differs from the single process's")
        sample = (single, (shard_wall, shard_cpu), merge)
        if best is None or sample[1][0] + sample[2][0] - sample[0][0] < \
                best[1][0] + best[2][0] - best[0][0]:
            best = sample
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("balancelab")
    ap.add_argument("--shards", type=int, default=4)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--only", default="chart,sweep,identify")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="balancelab_shard_overhead_")
    try:
        jobs = []
        only = a.only.split(",")
        if "chart" in only:
            jobs.append(("chart, stick 200 x 200", CHART))
        if "sweep" in only:
            jobs.append(("sweep, wheel 200 x 200, 90 s per point", SWEEP))
        if "identify" in only:
            db = os.path.join(tmp, "ids.db")
            proto = os.path.join(tmp, "ids.toml")
            with open(proto, "w") as f:
                f.write(PROTOCOL)
            run([a.balancelab, "run", proto, "--subject", "S01", "--seed", "5", "--quiet",
                 "--db", db])
            jobs.append(("identify, 8 trials of 20 s, 50 replicates",
                         f"analyze identify {db} --session 1 --gains P,D --bootstrap 50 "
                         "--no-store"))
        print(f"load average before: {os.getloadavg()[0]:.2f}; {a.shards} shards, "
              f"best of {a.runs}, one thread each")
        print()
        print("| job | one process wall (CPU) | "
              f"{a.shards} shards wall (CPU) | merge wall | (shards + merge) / one, wall (CPU) |")
        print("|---|---|---|---|---|")
        for name, job in jobs:
            single, shards, merge = measure(a.balancelab, job, a.shards, a.runs, tmp)
            rw = (shards[0] + merge[0]) / single[0]
            rc = (shards[1] + merge[1]) / single[1]
            print(f"| {name} | {single[0]:.3f} s ({single[1]:.3f} s) | {shards[0]:.3f} s "
                  f"({shards[1]:.3f} s) | {merge[0] * 1000:.1f} ms | {rw:.3f} ({rc:.3f}) |")
        print()
        print(f"load average after: {os.getloadavg()[0]:.2f}")
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
