"""Checks the raw doubles another reader (Octave, R) dumped from an export against the
database, bit for bit: DIR holds trial_<id>_<column>.bin, little-endian float64 (step too,
as a double: exact below 2^53).

usage: dump_check.py DB DIR READER    (exit 0 and "ok ...", or an AssertionError)
"""
import os
import sys

import numpy as np

import db_truth

db_path, dump_dir, reader = sys.argv[1:4]
db = db_truth.open_db(db_path)
checked = 0
ids = db_truth.trial_ids(db)
for tid in ids:
    truth = db_truth.samples(db, tid)
    for name, want in truth.items():
        path = os.path.join(dump_dir, f"trial_{tid}_{name}.bin")
        assert os.path.exists(path), f"{reader} wrote no {path}"
        got = np.fromfile(path, dtype="<f8")
        assert db_truth.same_bits(got, want.astype(np.float64)), (reader, tid, name)
        checked += len(got)
print(f"ok: {len(ids)} trials, {checked} values bit-identical ({reader})")
