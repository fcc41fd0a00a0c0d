-- balancelab trial database, schema version 3: what version 3 adds to version 2
-- (data/schema.sql, data/schema_identifications.sql). Run after them when a database is
-- created, and alone when a version-1 or version-2 file is first opened for writing
-- (data/database.cpp, the migration to 3): one text for both.
--
-- Reaction-time trials (protocols/reaction.h): one row per trial of a block with
-- task = "reaction", written when the trial ends (aborted ones too). The trial's row in
-- `trials` holds its identity and outcome; times here are trial times, s since the trial's
-- running phase began (the foreperiod's start), on the clock the frames table uses.
CREATE TABLE reaction_trials (
  trial_id     INTEGER PRIMARY KEY REFERENCES trials (trial_id),
  task         TEXT NOT NULL,     -- simple, choice
  stimulus     TEXT NOT NULL,     -- disc, left, right; none for a catch trial
  catch_trial  INTEGER NOT NULL CHECK (catch_trial IN (0, 1)),
  foreperiod   REAL NOT NULL,     -- s, drawn from the block's foreperiod distribution
  onset_t      REAL,              -- s, presentation (flip) of the first stimulus frame; NULL: none
  onset_frame  INTEGER,           -- that frame's index (headless: on the 60 Hz frame clock)
  response_t   REAL,              -- s, the input event's time; NULL: no response
  response     TEXT NOT NULL DEFAULT '',  -- left, right, button; '' for none
  rt           REAL,              -- s, response_t - onset_t (negative: before the onset)
  correct      INTEGER NOT NULL CHECK (correct IN (0, 1)),       -- or a correct rejection
  anticipation INTEGER NOT NULL CHECK (anticipation IN (0, 1)),
  miss         INTEGER NOT NULL CHECK (miss IN (0, 1)),
  outcome      TEXT NOT NULL      -- correct, wrong, anticipation, miss, correct_rejection, false_alarm, aborted
);
