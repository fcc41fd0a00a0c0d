"""Loads balancelab's export with pandas and no options, as an analyst would, and checks it
against the time series `balancelab simulate --out` wrote for the same run.

usage: pandas_load.py EXPORT_DIR SERIES_CSV     (exit 0 and "ok", or an AssertionError)
"""
import math
import sys

import numpy as np
import pandas as pd

export_dir, series_path = sys.argv[1], sys.argv[2]
samples = pd.read_csv(f"{export_dir}/samples.csv")
trials = pd.read_csv(f"{export_dir}/trials.csv")
series = pd.read_csv(series_path)
jsonl = pd.read_json(f"{export_dir}/samples.jsonl", lines=True)
jsonl_exact = pd.read_json(f"{export_dir}/samples.jsonl", lines=True, precise_float=True)

# One row per sample, the condition repeated on each.
assert len(samples) == len(series), (len(samples), len(series))
assert (samples["plant"] == "ball-beam").all()
assert (samples["reaction_delay"] == 0.08).all()
assert samples["subject"].nunique() == 1 and samples["trial_id"].nunique() == 1

# Numbers load as numbers; the coordinate the ball-beam lacks loads as missing.
for col in ["t", "input", "mv_cmd", "mv", "x", "psi", "x_dot", "psi_dot", "perceived_x"]:
    assert pd.api.types.is_float_dtype(samples[col]), (col, samples[col].dtype)
assert samples["phi"].isna().all()
assert pd.api.types.is_integer_dtype(samples["step"])

# The values are the logged ones. pandas' default float parsers are not correctly rounded:
# read_csv (xstrtod) and read_json (ujson) may land a few units in the last place away (the
# export writes fractions in scientific notation, which keeps that small: in fixed notation
# they were up to ~7000 ulp off). With read_csv(float_precision="round_trip") and
# read_json(precise_float=True) every value is exact.
exact = pd.read_csv(f"{export_dir}/samples.csv", float_precision="round_trip")
exact_series = pd.read_csv(series_path, float_precision="round_trip")
worst_ulps = 0.0
worst_json_ulps = 0.0
for col in series.columns:
    ulps = ((samples[col] - exact[col]).abs() / np.spacing(exact[col].abs())).max()
    worst_ulps = max(worst_ulps, ulps)
    assert ulps <= 4, f"{col}: pandas' default parser is {ulps} units in the last place off"
    json_ulps = ((jsonl[col] - exact[col]).abs() / np.spacing(exact[col].abs())).max()
    worst_json_ulps = max(worst_json_ulps, json_ulps)
    assert json_ulps <= 16, f"{col}: read_json is {json_ulps} units in the last place off"
    diff = (exact[col] - exact_series[col]).abs().max()
    assert (exact[col] == exact_series[col]).all(), f"{col}: largest difference {diff}"
    assert (jsonl_exact[col] == exact_series[col]).all(), f"{col} in samples.jsonl"

# trials.csv: one row per trial, statistics as pandas computes them.
assert len(trials) == 1
t = trials.iloc[0]
for col in ["x", "psi", "x_dot", "psi_dot"]:
    want = math.sqrt((exact_series[col] ** 2).mean())
    assert abs(t[f"rms_{col}"] - want) <= 1e-12 * want, (col, t[f"rms_{col}"], want)
u = exact_series["input"]
assert abs(t["input_mean"] - u.mean()) <= 1e-12 * abs(u.mean()) + 1e-15
assert abs(t["input_sd"] - u.std()) <= 1e-12 * u.std()
assert t["n_samples"] == len(series)
assert t["outcome"] == "timed_out"
assert math.isnan(t["rms_phi"])
print(f"ok (default parsers within {worst_ulps:.0f} ulp (read_csv), {worst_json_ulps:.0f} ulp "
      "(read_json); round_trip / precise_float exact)")
