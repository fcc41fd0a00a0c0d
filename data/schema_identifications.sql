-- balancelab trial database, schema version 2: what version 2 adds to version 1
-- (data/schema.sql). Run after schema.sql when a database is created, and alone when a
-- version-1 file is first opened for writing (data/database.cpp, the migration to 2): one
-- text for both, so a migrated file and a new one have the same table.
--
-- Subject identifications (`balancelab analyze identify`, sim/analysis/identify.h), one row per
-- run of the estimator on a trial; a trial identified again (another model, other options)
-- gets another row. Numbers NULL where the trial could not be identified (quality other than
-- 'ok') or the value does not apply. Gains are per plant, so they are a JSON array.
CREATE TABLE identifications (
  identification_id INTEGER PRIMARY KEY,
  trial_id          INTEGER NOT NULL REFERENCES trials (trial_id),
  method            TEXT NOT NULL,   -- estimator and its version, e.g. 'identify/1'
  model             TEXT NOT NULL,   -- pd, pda, pd-lag, gamma:N
  options_json      TEXT NOT NULL DEFAULT '{}',  -- bootstrap, seed, delay range, ...
  input_path        TEXT NOT NULL,   -- model (mv_cmd as logged) or device (input_gain * input)
  quality           TEXT NOT NULL,   -- ok, too_short, fell_early, no_excitation, worse_than_constant, delay_at_bound
  reason            TEXT NOT NULL DEFAULT '',  -- one line when quality is not 'ok'
  tau_s             REAL,            -- s, the subject's own delay
  tau_s_lo          REAL,            -- s, 95 % bootstrap interval
  tau_s_hi          REAL,
  tau_profile_lo    REAL,            -- s, 95 % profile-likelihood interval
  tau_profile_hi    REAL,
  tau_total         REAL,            -- s, tau_s + visual delay + motor delay (the loop's)
  lag               REAL,            -- s, pd-lag's time constant
  lag_lo            REAL,
  lag_hi            REAL,
  gains_json        TEXT NOT NULL DEFAULT '[]',  -- [{name, unit, value, se, lo, hi}], aliases too
  noise_order       INTEGER,         -- p of the AR(p) noise model
  noise_sd          REAL,            -- mv units, stationary SD of the noise
  vaf               REAL,            -- 1, of mv_cmd by the law over the fitted window
  vaf_one_step      REAL,            -- 1, by the one-step predictor
  holdout_vaf       REAL,            -- 1, on the held-out last 20 %
  holdout_vaf_one_step REAL,
  log_likelihood    REAL,
  aic               REAL,
  bic               REAL,
  samples_fitted    INTEGER,
  replicates        INTEGER NOT NULL DEFAULT 0,  -- bootstrap replicates refitted
  replicates_failed INTEGER NOT NULL DEFAULT 0,
  chart_verdict     TEXT NOT NULL DEFAULT '',    -- stable, unstable, marginal, undetermined; '' not placed
  rightmost_re      REAL,            -- 1/s, the fitted loop's rightmost root
  rightmost_im      REAL,
  stable_fraction   REAL,            -- 1, of the bootstrap replicates
  tau_crit          REAL,            -- s, the plant's critical delay
  delay_ratio       REAL,            -- 1, tau_total / tau_crit
  margins_json      TEXT NOT NULL DEFAULT '[]',  -- [{gain, value, boundary_down, boundary_up, rel_down, rel_up}]
  created_utc       TEXT NOT NULL
);
CREATE INDEX identifications_by_trial ON identifications (trial_id);
