"""The database's own values, read with Python's sqlite3 (independent of balancelab's reader),
for the reader checks: per trial the sample columns as numpy arrays (NULL -> NaN, as the
export documents), the trial ids, the events. Used by hdf5_check.py, mat_check.py and
dump_check.py."""
import sqlite3

import numpy as np

STATE = ["x", "psi", "phi", "x_dot", "psi_dot", "phi_dot"]
SIGNALS = ["t", "input", "mv_cmd", "mv"] + STATE + ["perceived_" + s for s in STATE]


def open_db(path):
    return sqlite3.connect(f"file:{path}?mode=ro", uri=True)


def trial_ids(db):
    return [r[0] for r in db.execute(
        "SELECT trial_id FROM trials ORDER BY session_id, trial_index, trial_id")]


def samples(db, trial_id):
    """{column: array} for every column that holds a value in this trial (a plant's own
    columns; another plant's are all NULL), step as int64, the rest float64."""
    rows = db.execute(
        "SELECT step, " + ", ".join(SIGNALS) + " FROM samples WHERE trial_id = ? ORDER BY step",
        (trial_id,)).fetchall()
    out = {"step": np.array([r[0] for r in rows], dtype=np.int64)}
    for i, c in enumerate(SIGNALS, start=1):
        vals = [r[i] for r in rows]
        if c in STATE or c.startswith("perceived_"):
            if all(v is None for v in vals):
                continue
        out[c] = np.array([np.nan if v is None else float(v) for v in vals], dtype=np.float64)
    return out


def same_bits(a, b):
    """Equal bit for bit (NaN is NaN with the same bits)."""
    a = np.ascontiguousarray(a)
    b = np.ascontiguousarray(b)
    if a.shape != b.shape or a.dtype.itemsize != 8 or b.dtype.itemsize != 8:
        return False
    return bool((a.view(np.uint64) == b.view(np.uint64)).all())


def events(db):
    return db.execute("SELECT session_id, trial_id, t, kind, payload_json FROM events "
                      "ORDER BY event_id").fetchall()
