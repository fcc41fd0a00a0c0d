#pragma once
// The writer thread's half of the store: turns queued records (data/store_records.h) into
// SQL on its own connection, inside batches it commits when told. Used by data/sqlite_sink.cpp
// only; single-threaded by construction.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "data/database.h"
#include "data/store_records.h"
#include "data/trial_store.h"

namespace balance::data {

class StoreWriter {
 public:
  StoreWriter(Database db, const StoreOptions& options);
  ~StoreWriter();

  // Applies one record inside the open batch (begun on demand). Records that must be durable
  // before their caller hears back (session and trial starts, session end, flush, abandon)
  // commit the batch and return the caller's answer (the new id, or 0); the others return
  // nothing. Throws DatabaseError.
  std::optional<std::int64_t> apply(Record& r);
  // Commits the open batch, if any. Throws DatabaseError.
  void commit();
  bool inBatch() const { return batch_open_; }
  std::chrono::steady_clock::time_point batchStart() const { return batch_start_; }

  // After a failure: roll back, and try once to record the failure in the session and trial
  // rows (on a full disk that may fail too; recovery then marks them when the file reopens).
  void recordFailure(const std::string& message) noexcept;

  StoreStats stats() const { return stats_; }

 private:
  struct Statements;

  void begin();
  void beginSession(Control& c);
  void beginTrial(Control& c);
  void endTrial(const protocols::TrialResult& r);
  void endSession(const std::string& status);
  void abandon(const std::string& reason);
  void writeSample(const SampleRow& s);
  void writeFrame(const protocols::FrameRecord& f);
  void writeEvent(const protocols::EventRecord& e);
  void writeOverflow(const OverflowNotice& n);
  std::int64_t studyId(const protocols::SessionInfo& s);
  std::int64_t subjectId(std::int64_t study, const protocols::SessionInfo& s);

  Database database_;
  Db& db_;
  StoreOptions options_;
  std::unique_ptr<Statements> st_;
  bool batch_open_ = false;
  std::chrono::steady_clock::time_point batch_start_;
  std::int64_t batch_samples_ = 0;

  std::int64_t session_id_ = 0;
  std::int64_t last_session_id_ = 0;  // the latest session begun (a failure marks it)
  std::int64_t trial_id_ = 0;
  std::int64_t trial_samples_ = 0;
  std::int64_t trial_last_step_ = -1;
  std::optional<double> trial_last_t_;
  std::array<int, sim::kMaxState> column_of_state_{};
  StoreStats stats_;
};

}  // namespace balance::data
