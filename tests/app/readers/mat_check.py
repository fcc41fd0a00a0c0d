"""Loads balancelab's MATLAB export with scipy.io.loadmat and checks every value against the
database, bit for bit.

usage: mat_check.py DB FILE.mat    (exit 0 and "ok ...", or an AssertionError)
"""
import sys

import numpy as np
import scipy.io

import db_truth

db_path, mat_path = sys.argv[1:3]
db = db_truth.open_db(db_path)
ids = db_truth.trial_ids(db)
m = scipy.io.loadmat(mat_path, squeeze_me=True, struct_as_record=False)
assert m["export_info"].format == "balancelab-export"
checked = 0
for tid in ids:
    s = m[f"trial_{tid}"]
    truth = db_truth.samples(db, tid)
    for name, want in truth.items():
        got = np.atleast_1d(getattr(s, name))
        assert got.dtype == (np.int64 if name == "step" else np.float64), (name, got.dtype)
        assert db_truth.same_bits(got, want), (tid, name)
        checked += len(got)
    assert s.units.x == "m" and s.units.t == "s", (s.units.x, s.units.t)
    assert s.trial_id == tid and s.config_json.startswith("{"), s.trial_id
    cfg = db.execute("SELECT config_json, plant FROM trials WHERE trial_id = ?", (tid,)).fetchone()
    assert s.config_json == cfg[0] and s.plant == cfg[1]

trials = np.atleast_1d(m["trials"])
assert [int(t.trial_id) for t in trials] == ids
ev = np.atleast_1d(m["events"])
want = db_truth.events(db)
assert len(ev) == len(want), (len(ev), len(want))
for e, w in zip(ev, want):
    assert int(e.session_id) == w[0] and e.kind == w[3] and e.payload_json == w[4], (e.kind, w)
    assert (np.isnan(e.trial_id) if w[1] is None else e.trial_id == w[1])
    assert db_truth.same_bits(np.float64(e.t), np.float64(w[2]))
sessions = np.atleast_1d(m["sessions"])
assert len(sessions) == db.execute("SELECT count(*) FROM sessions").fetchone()[0]
print(f"ok: {len(ids)} trials, {checked} sample values bit-identical (scipy.io.loadmat)")
