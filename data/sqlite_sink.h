#pragma once
// The SQLite TrialStore (data/trial_store.h): the producers' side (checks, the bounded
// queue, drop accounting) and the writer thread's loop. The SQL itself is in
// data/store_writer.h.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "data/record_ring.h"
#include "data/store_records.h"
#include "data/store_writer.h"
#include "data/trial_store.h"

namespace balance::data {

class SqliteSink final : public TrialStore {
 public:
  // Opens (creating or recovering) the database; throws DatabaseError.
  SqliteSink(const std::string& path, const StoreOptions& options);
  ~SqliteSink() override;
  SqliteSink(const SqliteSink&) = delete;
  SqliteSink& operator=(const SqliteSink&) = delete;

  std::int64_t beginSession(const protocols::SessionInfo& s) override;
  std::int64_t beginTrial(const protocols::TrialInfo& t) override;
  void sample(const sim::StepRecord& r) override;
  void frame(const protocols::FrameRecord& f) override;
  void event(const protocols::EventRecord& e) override;
  void endTrial(const protocols::TrialResult& r) override;
  void endSession(const std::string& status) override;

  void flush() override;
  StoreStats stats() const override;
  const std::string& path() const override { return path_; }

 private:
  // Producer side; the caller holds producer_mutex_.
  void push(Record::Kind kind, std::unique_ptr<Control> control, bool wake_writer);
  std::int64_t pushAndWait(std::unique_lock<std::mutex>& lock, Record::Kind kind,
                           std::unique_ptr<Control> control);
  void pushOverflowNotice();
  void noteDepth();
  // Whether a sample or frame fits (waiting for room if block_when_full).
  bool roomForData();
  // The next slot for a sample or frame (after the notice of any loss before it), its kind
  // set; the caller fills and publishes it.
  Record& dataSlot(Record::Kind kind);
  [[noreturn]] void throwFailed() const;
  void checkHealthy() const {
    if (failed_.load(std::memory_order_acquire)) throwFailed();
  }

  // Writer thread.
  void run();
  void drain();
  void fail(const std::string& message);
  void publishStats();
  void wake();

  std::string path_;
  StoreOptions options_;
  std::unique_ptr<StoreWriter> writer_;
  RecordRing<Record> ring_;
  std::size_t reserve_;  // slots only control records may use

  mutable std::mutex producer_mutex_;
  bool in_session_ = false;
  bool in_trial_ = false;
  std::int64_t last_step_ = -1;
  OverflowNotice pending_;
  StoreStats producer_stats_;

  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;
  bool wake_ = false;
  std::atomic<bool> stop_{false};

  std::atomic<bool> failed_{false};
  std::atomic<std::int64_t> committed_samples_{0};  // set by the writer after each commit
  mutable std::mutex error_mutex_;
  std::string error_;
  mutable std::mutex stats_mutex_;
  StoreStats writer_stats_;

  std::thread thread_;
};

}  // namespace balance::data
