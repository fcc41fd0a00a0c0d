-- balancelab trial database, schema version 3 (PRAGMA user_version = 3,
-- PRAGMA application_id = 0x424C6162, "BLab"): this file is version 1's tables, unchanged;
-- data/schema_identifications.sql holds what version 2 adds and runs after it,
-- data/schema_reaction.sql what version 3 adds, after that.
--
-- Compiled into balance_data (data/CMakeLists.txt embeds this file), run in one transaction
-- when a database is created. Units: SI throughout; times "_utc" are ISO 8601 UTC text
-- (2026-12-13T20:29:46.123Z), sim times are seconds since the trial's t = 0. Seeds are
-- decimal text: they are unsigned 64-bit, which SQLite's signed INTEGER cannot hold.
-- The README section "The trial database" documents every column.

CREATE TABLE store_info (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;

CREATE TABLE studies (
  study_id INTEGER PRIMARY KEY,
  name     TEXT NOT NULL,             -- protocol [study] name
  version  TEXT NOT NULL DEFAULT '',  -- protocol [study] version
  UNIQUE (name, version)
);

CREATE TABLE subjects (
  subject_id  INTEGER PRIMARY KEY,
  study_id    INTEGER NOT NULL REFERENCES studies (study_id),
  code        TEXT NOT NULL,          -- pseudonymous code; no names anywhere
  fields_json TEXT NOT NULL DEFAULT '{}',  -- fields the protocol declares, latest session's
  UNIQUE (study_id, code)
);

CREATE TABLE sessions (
  session_id          INTEGER PRIMARY KEY,
  uuid                TEXT NOT NULL UNIQUE,  -- random, identifies the session across machines (merge)
  study_id            INTEGER NOT NULL REFERENCES studies (study_id),
  subject_id          INTEGER NOT NULL REFERENCES subjects (subject_id),
  session_number      INTEGER NOT NULL,      -- the subject's session number in the study
  subject_fields_json TEXT NOT NULL DEFAULT '{}',  -- as given at this session
  protocol_path       TEXT NOT NULL DEFAULT '',
  protocol_text       TEXT NOT NULL DEFAULT '',
  protocol_sha256     TEXT NOT NULL DEFAULT '',
  app_version         TEXT NOT NULL DEFAULT '',
  git_revision        TEXT NOT NULL DEFAULT '',
  seed                TEXT NOT NULL,         -- session seed (decimal, unsigned 64-bit)
  schedule_json       TEXT NOT NULL DEFAULT '[]',
  host                TEXT NOT NULL DEFAULT '',
  display_width       INTEGER NOT NULL DEFAULT 0,  -- px, 0 when headless
  display_height      INTEGER NOT NULL DEFAULT 0,  -- px
  refresh_hz          REAL NOT NULL DEFAULT 0,     -- Hz, 0 when headless
  input_source        TEXT NOT NULL DEFAULT '',    -- model, script:<file>, joystick, mouse, keyboard
  input_device_name   TEXT NOT NULL DEFAULT '',
  input_device_id     TEXT NOT NULL DEFAULT '',
  mode                TEXT NOT NULL DEFAULT '',    -- headless, window
  started_utc         TEXT NOT NULL,
  ended_utc           TEXT,                        -- NULL while running
  last_activity_utc   TEXT NOT NULL,               -- wall time of the latest commit
  status              TEXT NOT NULL DEFAULT 'running'
                      CHECK (status IN ('running', 'completed', 'aborted', 'interrupted', 'failed')),
  status_reason       TEXT NOT NULL DEFAULT '',
  dropped_samples     INTEGER NOT NULL DEFAULT 0,  -- lost to a full queue (each also an event)
  dropped_frames      INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX sessions_by_subject ON sessions (subject_id, session_number);

CREATE TABLE trials (
  trial_id        INTEGER PRIMARY KEY,
  session_id      INTEGER NOT NULL REFERENCES sessions (session_id),
  trial_index     INTEGER NOT NULL,          -- 1-based position in the session
  block           INTEGER NOT NULL,          -- 1-based block index
  block_name      TEXT NOT NULL DEFAULT '',
  practice        INTEGER NOT NULL DEFAULT 0 CHECK (practice IN (0, 1)),
  repetition      INTEGER NOT NULL DEFAULT 0,
  condition_name  TEXT NOT NULL DEFAULT '',
  condition_json  TEXT NOT NULL DEFAULT '{}',  -- the protocol's overrides of its defaults
  config_json     TEXT NOT NULL,               -- the full sim::TrialConfig (data/trial_config_json.h)
  -- typed copies of the common parts of config_json, for queries and export
  plant           TEXT NOT NULL,
  actuation       TEXT NOT NULL,
  mv_unit         TEXT NOT NULL,               -- unit of input gain, mv, mv_cmd
  model_subject   INTEGER NOT NULL CHECK (model_subject IN (0, 1)),
  dt              REAL NOT NULL,               -- s, physics step
  duration        REAL NOT NULL,               -- s, planned length
  visual_delay    REAL NOT NULL,               -- s
  visual_interpolation TEXT NOT NULL,          -- linear, hold
  reaction_delay  REAL NOT NULL,               -- s, model subject's tau (kernel mode)
  kernel          TEXT NOT NULL,               -- discrete, gamma:N
  input_gain      REAL NOT NULL,               -- mv units per unit input
  dead_zone       REAL NOT NULL,               -- fraction of the input range
  sampling_period REAL NOT NULL,               -- s, 0 = every step
  quantum         REAL NOT NULL,               -- mv units, 0 = none
  saturation      REAL,                        -- mv units, NULL = none
  motor_delay     REAL NOT NULL,               -- s
  motor_noise     REAL NOT NULL,               -- mv units (SD)
  noise_period    REAL NOT NULL,               -- s
  seed            TEXT NOT NULL,               -- decimal, unsigned 64-bit
  -- the model subject's PD gains in physical units by coordinate (sim/gains.h); NULL when the
  -- coordinate carries no gain (driven, absent, or no model subject)
  Px REAL, Dx REAL, Ppsi REAL, Dpsi REAL, Pphi REAL, Dphi REAL,
  status          TEXT NOT NULL DEFAULT 'running'
                  CHECK (status IN ('running', 'ended', 'interrupted')),
  outcome         TEXT,                        -- fell, succeeded, timed_out, aborted, interrupted
  survival_s      REAL,                        -- s
  reason          TEXT NOT NULL DEFAULT '',
  end_t           REAL,                        -- s, sim time of the last logged sample
  n_samples       INTEGER,                     -- samples logged (set at the end or at recovery)
  dropped_samples INTEGER NOT NULL DEFAULT 0,
  started_utc     TEXT NOT NULL,
  ended_utc       TEXT
);
CREATE INDEX trials_by_session ON trials (session_id, trial_index);

-- Every plant parameter of the trial, defaults and overrides alike (sim::Plant::params()).
CREATE TABLE trial_params (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id),
  name     TEXT NOT NULL,                      -- as in the papers: m1, l1, J_A, ...
  value    REAL NOT NULL,
  unit     TEXT NOT NULL,
  PRIMARY KEY (trial_id, name)
) WITHOUT ROWID;

-- One row per physics step; the state by name (a plant's coordinates are among x, psi, phi;
-- absent ones are NULL). Clustered by (trial_id, step): export and replay read in that order.
-- The value columns have no declared type on purpose: SQLite's REAL affinity stores a
-- whole-number double as an integer, which turns -0.0 into 0; untyped columns keep every
-- double's bits, so replay can compare bit for bit. SQLite stores NaN as NULL: a NULL in a
-- column the plant has means NaN.
CREATE TABLE samples (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id),
  step     INTEGER NOT NULL,                   -- k, t = k dt
  t,                                           -- s
  input,                                       -- normalized input u in [-1, 1] (model: mv_cmd / gain)
  mv_cmd,                                      -- commanded manipulated variable (mv_unit)
  mv,                                          -- applied over [t, t + dt) (mv_unit)
  x, psi, phi, x_dot, psi_dot, phi_dot,        -- m or rad, m/s or rad/s
  perceived_x, perceived_psi, perceived_phi,   -- the state displayed at t (t - visual_delay)
  perceived_x_dot, perceived_psi_dot, perceived_phi_dot,
  PRIMARY KEY (trial_id, step)
) WITHOUT ROWID;

CREATE TABLE frames (
  frame_id       INTEGER PRIMARY KEY,
  session_id     INTEGER NOT NULL REFERENCES sessions (session_id),
  trial_id       INTEGER REFERENCES trials (trial_id),  -- NULL between trials
  frame_index    INTEGER NOT NULL,
  present_s      REAL NOT NULL,                -- s, wall time since the trial's start
  sim_time_shown REAL NOT NULL,                -- s, sim time whose delayed state was shown
  interval_s     REAL NOT NULL,                -- s, since the previous frame
  dropped        INTEGER NOT NULL CHECK (dropped IN (0, 1))
);
CREATE INDEX frames_by_trial ON frames (trial_id, frame_index);

CREATE TABLE events (
  event_id     INTEGER PRIMARY KEY,
  session_id   INTEGER NOT NULL REFERENCES sessions (session_id),
  trial_id     INTEGER REFERENCES trials (trial_id),    -- NULL for session events
  t            REAL NOT NULL,                -- s, trial sim time (session time between trials)
  kind         TEXT NOT NULL,                -- countdown, start, fall, abort, device_lost, note, queue_overflow, ...
  payload_json TEXT NOT NULL DEFAULT '{}'
);
CREATE INDEX events_by_trial ON events (trial_id, t);
CREATE INDEX events_by_session ON events (session_id);
