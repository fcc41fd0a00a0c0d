"""Loads balancelab's HDF5 export with h5py and with pandas (through h5py, as docs/data.md
shows) and checks every value against the database, bit for bit.

usage: hdf5_check.py DB FILE.h5 TRIALS_CSV    (exit 0 and "ok ...", or an AssertionError)
"""
import sys

import h5py
import numpy as np
import pandas as pd

import db_truth

db_path, h5_path, trials_csv = sys.argv[1:4]
db = db_truth.open_db(db_path)
ids = db_truth.trial_ids(db)
checked = 0
with h5py.File(h5_path, "r") as f:
    assert f.attrs["format"] == "balancelab-export", dict(f.attrs)
    # the schema of the database it was exported from
    user_version = db.execute("PRAGMA user_version").fetchone()[0]
    assert int(f.attrs["schema_version"]) == user_version, (f.attrs["schema_version"], user_version)
    trials = pd.DataFrame(f["trials"][:])
    for c in trials.columns:  # h5py gives variable-length text as bytes
        if trials[c].dtype == object:
            trials[c] = trials[c].str.decode("utf-8")
    assert list(trials["trial_id"]) == ids, (list(trials["trial_id"]), ids)

    # The trials table equals trials.csv (read exactly), column for column.
    csv = pd.read_csv(trials_csv, float_precision="round_trip", keep_default_na=False,
                      na_values=[""])
    assert list(csv.columns) == list(trials.columns), (list(csv.columns), list(trials.columns))
    for c in csv.columns:
        a, b = csv[c], trials[c]
        if b.dtype == object:
            assert list(a.fillna("").astype(str)) == list(b), c
        else:
            assert db_truth.same_bits(a.to_numpy(np.float64), b.to_numpy(np.float64)) or \
                np.array_equal(a.to_numpy(np.float64), b.to_numpy(np.float64), equal_nan=True), c

    for i, tid in enumerate(ids):
        g = f[f"trial_{tid}"]
        truth = db_truth.samples(db, tid)
        assert set(g.keys()) == set(truth.keys()), (sorted(g.keys()), sorted(truth.keys()))
        for name, want in truth.items():
            got = g[name][:]
            assert got.dtype == (np.int64 if name == "step" else np.float64), (name, got.dtype)
            assert db_truth.same_bits(got, want), (tid, name)
            assert "unit" in g[name].attrs, name
            checked += len(got)
        # chunked, shuffle + deflate
        d = g["x"]
        assert d.chunks is not None and d.shuffle and d.compression == "gzip", (d.chunks,)
        # the group's attributes are the trial's row of the trials table
        for c in trials.columns:
            v = g.attrs[c]
            w = trials[c].iloc[i]
            if isinstance(w, str):
                assert v == w, (c, v, w)
            else:
                assert db_truth.same_bits(np.float64(v), np.float64(w)) or (
                    np.isnan(v) and np.isnan(w)), (c, v, w)
        assert g.attrs["config_json"].startswith("{"), g.attrs["config_json"]
        assert g["x"].attrs["unit"] == "m" and g["t"].attrs["unit"] == "s"

        # pandas: one trial as a data frame, the documented way
        frame = pd.DataFrame({k: g[k][:] for k in g.keys()})
        assert len(frame) == len(truth["step"])
        for name, want in truth.items():
            assert db_truth.same_bits(frame[name].to_numpy(), want), ("pandas", tid, name)

    ev = f["events"][:]
    want = db_truth.events(db)
    assert len(ev) == len(want), (len(ev), len(want))
    for row, w in zip(ev, want):
        assert int(row["session_id"]) == w[0]
        assert (np.isnan(row["trial_id"]) if w[1] is None else row["trial_id"] == w[1]), (row, w)
        assert db_truth.same_bits(np.float64(row["t"]), np.float64(w[2]))
        assert row["kind"].decode() == w[3] and row["payload_json"].decode() == w[4]
    sessions = f["sessions"][:]
    n_sessions = db.execute("SELECT count(*) FROM sessions").fetchone()[0]
    assert len(sessions) == n_sessions, (len(sessions), n_sessions)
print(f"ok: {len(ids)} trials, {checked} sample values bit-identical (h5py and pandas)")
