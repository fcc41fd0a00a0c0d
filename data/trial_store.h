#pragma once
// The trial database as a protocols::TrialSink: what sessions are written through.
//
//   auto sink = data::openTrialSink("lab.db");   // creates it, or opens it and recovers
//   sink->beginSession(info); sink->beginTrial(t); sink->sample(r) ... sink->endTrial(res);
//
// How it keeps a session safe (README "The trial database", "Crash safety"):
// - The caller never waits on disk. Every call but beginSession/beginTrial puts a record on a
//   bounded queue and returns; one writer thread drains it into SQLite (WAL mode).
// - Samples are committed in batches every commit_interval (default 50 ms), so a killed process
//   loses at most the last batch: in real time the samples of the last commit_interval plus
//   those of the commit in progress; with block_when_full (as fast as possible) at most
//   max_uncommitted_samples, because the producer waits for the writer from there on.
// - beginSession and beginTrial wait until their row is committed (they return its id), so
//   an interrupted trial is always visible. They are called outside the real-time loop.
// - A full queue drops samples (and frames), never events or the session's structure; each
//   run of drops is logged as a "queue_overflow" event and counted in the session and trial.
// - When the writer fails (disk full, I/O error), the next call throws DatabaseError with a
//   one-line message; everything committed before stays in the file, and the unfinished
//   trial is marked interrupted when the file is next opened.
// - Opening a file left by a killed process marks its unfinished trials and sessions
//   interrupted and says so once on stderr (or through StoreOptions::notice).
//
// Calls follow protocols/trial_sink.h's order; a call out of order (sample() outside a trial,
// a step that does not increase) throws std::logic_error. Calls may come from any thread,
// one at a time or concurrently (they are serialized among themselves; the writer thread
// never holds the producers' lock).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "data/database_error.h"
#include "protocols/trial_sink.h"

namespace balance::data {

// After each commit, on the writer thread (monitoring, tests). Must be quick.
struct CommitInfo {
  std::int64_t trial_id = 0;       // the trial being written, 0 between trials
  std::int64_t last_step = -1;     // its last committed step, -1 if none yet
  std::int64_t samples = 0;        // samples in this commit
  std::int64_t samples_total = 0;  // samples committed since the store opened
  double commit_s = 0.0;           // s, duration of the COMMIT itself
};

struct StoreOptions {
  bool synchronous_full = false;  // PRAGMA synchronous = FULL: a commit survives power loss
                                  // (NORMAL, the default, survives a crash of the process)
  std::chrono::milliseconds commit_interval{50};  // longest time a sample waits for its commit
  std::size_t queue_capacity = 1 << 16;           // records (65 s of 1 kHz samples)
  // For producers that are not real-time (simulate --db runs far faster than any disk): wait
  // for room in a full queue instead of dropping samples.
  bool block_when_full = false;
  // With block_when_full: wait as soon as this many samples are not yet committed (queued, or
  // in the batch being written), so a kill loses at most these many. 8192 is about one commit
  // interval of what the writer commits (~190k samples/s): the loss is bounded by the commit
  // cadence as in real time, not by the queue's size.
  std::int64_t max_uncommitted_samples = 8192;
  // Test and measurement aids:
  std::chrono::milliseconds extra_commit_delay{0};  // sleep after each commit (a slow disk)
  std::int64_t max_page_count = 0;  // PRAGMA max_page_count (a size limit; 0 = none): a real
                                    // SQLITE_FULL when reached, as on a full disk
  std::function<void(const std::string&)> notice;  // one-line notices; nullptr: stderr
  std::function<void(const CommitInfo&)> on_commit;
};

struct StoreStats {
  std::int64_t samples_queued = 0;
  std::int64_t samples_committed = 0;
  std::int64_t samples_dropped = 0;  // queue full
  std::int64_t frames_dropped = 0;
  std::int64_t commits = 0;
  double max_commit_s = 0.0;        // longest COMMIT (s)
  std::size_t max_queue_depth = 0;  // most records waiting at once
};

class TrialStore : public protocols::TrialSink {
 public:
  // Waits until everything queued so far is committed. Throws DatabaseError if the writer
  // failed.
  virtual void flush() = 0;
  virtual StoreStats stats() const = 0;
  virtual const std::string& path() const = 0;
};

// Creates the file or opens an existing balancelab database (running recovery); throws
// DatabaseError with a one-line message (the CLI exits with code 3).
std::unique_ptr<TrialStore> openTrialStore(const std::string& path,
                                           const StoreOptions& options = {});
std::unique_ptr<protocols::TrialSink> openTrialSink(const std::string& path,
                                                    const StoreOptions& options = {});

}  // namespace balance::data
