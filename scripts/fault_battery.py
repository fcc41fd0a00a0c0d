#!/usr/bin/env python3
"""The fault battery of issue 17, rerunnable: kills and bad inputs against the real binary.

  scripts/fault_battery.py [--bin build/test/app/balancelab] [--kills 60] [--seed 17]

Kills: SIGKILL at seeded random moments during `run` (as fast as possible), `run --realtime`
and `simulate --db`, on a new file (killed in its first 300 ms: the file-creation window), on
an existing file, and through a symbolic link. A kill is survived when, afterwards:
`export check` says ok; after the next open no row is 'running'; every trial's samples are
gap-free from step 0; a model trial replays bit-identically; and a new session appends.

Bad inputs: arguments, protocol files and scripts a lab gets wrong, each run under a memory
cap (prlimit --as, 2 GB) and a time limit (60 s). Each ends as a clear error (exit 2 or 3,
every stderr line short), unclear (exit 0 or 1 for bad input, or a line of megabytes), a crash
(a signal: abort, segfault, out-of-memory kill) or a hang (the time limit).

Prints the figures and exits 1 if any kill was not survived or any bad input crashed or hung.
"""

import argparse
import os
import random
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
LIBRARY = os.path.join(SOURCE, "protocols", "library")
QUICK = os.path.join(LIBRARY, "quickstart.toml")
BALL = ("simulate --model 1.4.2 --delay 0.08 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,"
        "Dpsi=4.41983 --init x=0.1 --noise 0.05 --seed 11").split()


def run(binary, args, timeout=120, cap=True):
    """(exit code or 'hang', stdout, stderr); a negative code is the signal that ended it."""
    cmd = ([ "prlimit", "--as=2147483648"] if cap and shutil.which("prlimit") else []) + [binary] + args
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "hang", b"", b""
    return p.returncode, p.stdout, p.stderr


# ---- kills ----

def writer_command(kind, db):
    if kind == "run":
        return ["run", QUICK, "--subject", "S01", "--seed", "3", "--quiet", "--db", db]
    if kind == "run --realtime":
        return ["run", QUICK, "--subject", "S01", "--seed", "3", "--quiet", "--realtime",
                "--db", db]
    return BALL + ["--duration", "600", "--db", db]


def gap_free(db):
    con = sqlite3.connect("file:" + db + "?mode=ro", uri=True)
    try:
        for trial, n, top in con.execute(
                "SELECT trial_id, count(*), max(step) FROM samples GROUP BY trial_id"):
            if n != top + 1:
                return "trial %d: %d samples up to step %d" % (trial, n, top)
        running = con.execute("SELECT (SELECT count(*) FROM trials WHERE status = 'running') + "
                              "(SELECT count(*) FROM sessions WHERE status = 'running')").fetchone()[0]
        if running:
            return "%d rows still 'running'" % running
        model = con.execute("SELECT trial_id FROM trials WHERE model_subject = 1 AND n_samples > 0 "
                            "ORDER BY trial_id DESC LIMIT 1").fetchone()
        return model[0] if model else None
    finally:
        con.close()


def one_kill(binary, work, rng, index):
    kind = rng.choice(["run", "run --realtime", "simulate --db"])
    place = rng.choice(["new file", "existing file", "symlink"])
    target = os.path.join(work, "kill_%d.db" % index)
    db = target
    # A link points at a database that exists (balancelab refuses a dangling link, naming it).
    if place in ("existing file", "symlink"):
        code, _, err = run(binary, BALL + ["--duration", "0.5", "--db", target])
        if code != 0:
            return kind, place, "could not prepare: " + err.decode(errors="replace")
    if place == "symlink":
        db = os.path.join(work, "kill_%d_link.db" % index)
        os.symlink(target, db)
    # In the creation window (first 300 ms) for a new file, else anywhere in 0.05-2 s.
    after = rng.uniform(0.0, 0.3) if place == "new file" else rng.uniform(0.05, 2.0)
    p = subprocess.Popen([binary] + writer_command(kind, db), stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    time.sleep(after)
    p.send_signal(signal.SIGKILL)
    p.wait()
    where = "%s, %s, killed after %.3f s" % (kind, place, after)
    if not os.path.exists(target):
        # Killed before the file was complete: no file, never an empty one. The next open
        # creates it.
        code, _, err = run(binary, BALL + ["--duration", "0.1", "--db", db])
        return kind, place, None if code == 0 else where + ": no file, then " + err.decode()
    if os.path.getsize(target) == 0:
        return kind, place, where + ": an empty database file"
    code, out, err = run(binary, ["export", "check", db])
    if code != 0:
        return kind, place, where + ": export check exit %s: %s" % (code, err.decode())
    code, out, err = run(binary, ["export", db, "--out", os.path.join(work, "out_%d" % index)])
    if code != 0:
        return kind, place, where + ": export exit %s: %s" % (code, err.decode())
    problem = gap_free(target)
    if isinstance(problem, str):
        return kind, place, where + ": " + problem
    if problem is not None:
        code, out, err = run(binary, ["replay", db, "--trial", str(problem)])
        if code != 0:
            return kind, place, where + ": replay exit %s: %s" % (code, out.decode())
    code, _, err = run(binary, BALL + ["--duration", "0.1", "--db", db])
    if code != 0:
        return kind, place, where + ": appending failed: " + err.decode()
    return kind, place, None


# ---- bad inputs ----

def protocol(work, name, defaults, extra=""):
    path = os.path.join(work, name + ".toml")
    with open(path, "wb") as f:
        f.write(("[study]\nname = \"t\"\nversion = \"1\"\n[defaults]\nplant = \"ball-beam\"\n"
                 "actuation = \"angle\"\nduration = 2.0\ninitial = { x = 0.1 }\n").encode())
        f.write(defaults if isinstance(defaults, bytes) else defaults.encode())
        f.write(("\n[defaults.model]\ngains = { Px = 0.0896164, Dx = 0.156697 }\n"
                 "reaction_delay = 0.1\n[[blocks]]\nname = \"b\"\n" + extra).encode())
    return path


def script(work, name, data):
    path = os.path.join(work, name + ".csv")
    with open(path, "wb") as f:
        f.write(data)
    return path


def bad_inputs(work):
    db = os.path.join(work, "bad.db")
    stick = "--plant stick-cart --actuation force --gains P=40,D=10".split()
    cases = []
    for key, value in [("dt", "1e-9"), ("dt", "1e-8"), ("dt", "0"), ("dt", "-1"), ("dt", "1e300"),
                       ("duration", "1e12"), ("duration", "-5"), ("duration", "nan"),
                       ("visual_delay", "1e6"), ("visual_delay", "1e300"), ("visual_delay", "-1"),
                       ("countdown", "1e300"), ("plant", "\"nowhere\""), ("actuation", "3"),
                       ("initial", "{ q = 1 }"), ("dt", "\"fast\""), ("duration", "inf")]:
        p = protocol(work, "p_%s_%s" % (key, abs(hash(value))), "%s = %s" % (key, value))
        cases.append(["check", p])
        cases.append(["run", p, "--subject", "S01", "--db", db])
    for name, data in [("bom", b"\xef\xbb\xbf[study]\nname = \"x\"\n"), ("nul", b"dt = 0.1\x00\n"),
                       ("binary", bytes(range(256)) * 8), ("empty", b""),
                       ("huge_string", b"[study]\nname = \"" + b"x" * 2000000 + b"\"\n"),
                       ("deep", b"a = " + b"[" * 5000 + b"]" * 5000 + b"\n")]:
        p = os.path.join(work, "raw_%s.toml" % name)
        with open(p, "wb") as f:
            f.write(data)
        cases.append(["check", p])
    folder = os.path.join(work, "a_folder")
    os.makedirs(folder, exist_ok=True)
    fifo = os.path.join(work, "fifo.csv")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    cases += [["check", folder], ["run", folder, "--subject", "S01", "--db", db],
              ["check", "/nonexistent.toml"], ["check", "/dev/zero"], ["check", fifo]]
    for name, data in [("nul", b"t,u\n0,0.1\x00\n"), ("header", b"time,u\n0,0\n"),
                       ("range", b"t,u\n0,5\n"), ("order", b"t,u\n1,0\n0,0\n"),
                       ("binary", bytes(range(256)) * 4), ("empty", b"")]:
        cases.append(["run", QUICK, "--subject", "S01", "--db", db, "--input",
                      "script:" + script(work, "s_" + name, data)])
    for s in [folder, "/dev/zero", fifo, "/nonexistent.csv"]:
        cases.append(["run", QUICK, "--subject", "S01", "--db", db, "--input", "script:" + s])
    for opt, value in [("--dt", "1e-9"), ("--dt", "1e-12"), ("--dt", "0"), ("--dt", "1"),
                       ("--duration", "1e12"), ("--duration", "0"), ("--duration", "1e-300"),
                       ("--delay", "1e6"), ("--delay", "1e300"), ("--delay", "-1"),
                       ("--visual-delay", "1e9"), ("--motor-delay", "1e9"),
                       ("--sampling", "1e300"), ("--noise-period", "1e-300"),
                       ("--kernel", "gamma:1000000"), ("--seed", "-1"), ("--seed", "1e400"),
                       ("--gains", "Px=1e400"), ("--param", "m1=nan"), ("--init", "x=1e309"),
                       ("--duration", "7" * 100000)]:
        cases.append(BALL + [opt, value])
        cases.append(BALL + [opt, value, "--db", db])
    for sub in [["roots"], ["chart", "--x", "P:0:100:10", "--y", "D:0:50:10"], ["dcurves"]]:
        for opt, value in [("--delay", "1e6"), ("--delay", "1e300"), ("--visual-delay", "1e300")]:
            cases.append(["analyze"] + sub + stick + [opt, value])
    cases += [["analyze", "critical-delay", "--plant", "stick-cart", "--actuation", "force",
               "--tau-max", "1e300"],
              ["analyze", "sweep", "--model", "3.4.2", "--delay", "0.01", "--sampling", "0.01",
               "--duration", "1e12", "--x", "P:0:10:5", "--y", "D:0:10:5"],
              ["analyze", "frobnicate"], ["frobnicate"],
              ["simulate", "--model", "1.4.2", "--delay", "0.08", "--subject", "Jane Doe",
               "--db", db],
              ["simulate", "--model", "1.4.2", "--delay", "0.08", "--subject", "A" * 100000,
               "--db", db],
              ["run", QUICK, "--subject", "Jane Doe", "--db", db],
              ["run", os.path.join(LIBRARY, "seesaw-ball.toml"), "--subject", "S01", "--db", db,
               "--field", "age=30", "--field", "age=31", "--field", "handedness=left"]]
    empty = os.path.join(work, "empty.db")
    open(empty, "wb").close()
    text = os.path.join(work, "text.db")
    with open(text, "w") as f:
        f.write("not a database\n" * 100)
    for f in [empty, text, folder, "/dev/zero", "/nonexistent.db"]:
        cases += [["export", f, "--out", os.path.join(work, "x")], ["export", "check", f],
                  ["replay", f, "--trial", "1"], BALL + ["--duration", "0.1", "--db", f]]
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.path.join(SOURCE, "build", "test", "app", "balancelab"))
    ap.add_argument("--kills", type=int, default=60)
    ap.add_argument("--seed", type=int, default=17)
    a = ap.parse_args()
    binary = os.path.abspath(a.bin)
    work = tempfile.mkdtemp(prefix="balancelab_battery_")
    rng = random.Random(a.seed)
    env_ok = True
    try:
        survived, failures, by_place = 0, [], {}
        for i in range(a.kills):
            kind, place, problem = one_kill(binary, work, rng, i)
            key = (kind, place)
            by_place.setdefault(key, [0, 0])
            by_place[key][1] += 1
            if problem is None:
                survived += 1
                by_place[key][0] += 1
            else:
                failures.append(problem)
        print("kills survived: %d / %d (seed %d)" % (survived, a.kills, a.seed))
        for (kind, place), (ok, n) in sorted(by_place.items()):
            print("  %-15s %-14s %d / %d" % (kind, place, ok, n))
        for f in failures:
            print("  NOT SURVIVED: " + f.strip())

        cases = bad_inputs(work)
        clear, unclear, crashes, hangs = 0, [], [], []
        for args in cases:
            code, out, err = run(binary, args, timeout=60)
            shown = " ".join(x if len(x) < 80 else x[:40] + "...(%d chars)" % len(x) for x in args)
            text = err.decode(errors="replace")
            if code == "hang":
                hangs.append(shown)
            elif code < 0 or code >= 128:
                crashes.append("%s: %s %s" % (shown, code, text[:200]))
            elif code in (2, 3) and text.strip() and all(len(l) <= 2100 for l in text.splitlines()):
                clear += 1
            else:
                unclear.append("%s: exit %s: %s" % (shown, code, text[:200]))
        print("bad inputs tried: %d, clear errors: %d, unclear: %d, crashes: %d, hangs: %d"
              % (len(cases), clear, len(unclear), len(crashes), len(hangs)))
        for u in unclear:
            print("  UNCLEAR: " + u.strip())
        for c in crashes:
            print("  CRASH: " + c.strip())
        for h in hangs:
            print("  HANG: " + h)
        env_ok = not failures and not crashes and not hangs
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if env_ok else 1


if __name__ == "__main__":
    sys.exit(main())
