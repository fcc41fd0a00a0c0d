#include "data/sqlite_sink.h"

#include <algorithm>
#include <stdexcept>

#include "data/database.h"
#include "data/digest.h"

namespace balance::data {

namespace {

// Slots kept free of samples and frames, so events and the session's structure still fit
// when a stalled disk has filled the queue with data.
constexpr std::size_t kControlReserve = 256;
// Records between two looks at the clock while draining a long backlog.
constexpr int kClockEvery = 64;

OpenOptions openOptions(const StoreOptions& o) {
  OpenOptions r;
  r.synchronous_full = o.synchronous_full;
  r.max_page_count = o.max_page_count;
  r.notice = o.notice;
  return r;
}

std::unique_ptr<Control> control() {
  return std::make_unique<Control>();
}

}  // namespace

SqliteSink::SqliteSink(const std::string& path, const StoreOptions& options)
    : path_(path),
      options_(options),
      writer_(std::make_unique<StoreWriter>(
          openDatabase(path, OpenMode::Write, openOptions(options)), options)),
      ring_(std::max<std::size_t>(options.queue_capacity, 2 * kControlReserve)),
      reserve_(std::min(kControlReserve, ring_.capacity() / 4)) {
  thread_ = std::thread([this] { run(); });
}

SqliteSink::~SqliteSink() {
  try {
    std::lock_guard lk(producer_mutex_);
    if (!failed_.load() && (in_session_ || in_trial_)) {
      auto c = control();
      c->status = in_trial_ ? "the program closed the database during the trial"
                            : "the program closed the database before ending the session";
      push(Record::Kind::Abandon, std::move(c), true);
    }
  } catch (const std::exception&) {
    // The writer failed: what it committed is in the file; recovery marks the rest.
  }
  stop_.store(true);
  wake();
  thread_.join();
}

// ---- producer side ----

void SqliteSink::throwFailed() const {
  std::lock_guard lk(error_mutex_);
  throw DatabaseError(error_);
}

void SqliteSink::noteDepth() {
  producer_stats_.max_queue_depth = std::max(producer_stats_.max_queue_depth, ring_.used());
}

bool SqliteSink::roomForData() {
  // Not real-time: wait while too much is uncommitted, which bounds what a kill can lose.
  while (options_.block_when_full &&
         producer_stats_.samples_queued - committed_samples_.load(std::memory_order_acquire) >=
             options_.max_uncommitted_samples) {
    checkHealthy();
    wake();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  while (ring_.freeSlots() <= reserve_) {
    if (!options_.block_when_full) return false;
    checkHealthy();
    wake();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

void SqliteSink::push(Record::Kind kind, std::unique_ptr<Control> c, bool wake_writer) {
  if (kind != Record::Kind::Overflow && (pending_.samples > 0 || pending_.frames > 0)) {
    pushOverflowNotice();
  }
  // Only when the writer is a whole queue behind: control records are never dropped.
  while (ring_.freeSlots() == 0) {
    checkHealthy();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  Record& slot = ring_.next();
  slot.kind = kind;
  slot.control = std::move(c);
  ring_.publish();
  noteDepth();
  if (wake_writer) wake();
}

Record& SqliteSink::dataSlot(Record::Kind kind) {
  if (pending_.samples > 0 || pending_.frames > 0) pushOverflowNotice();
  Record& slot = ring_.next();
  slot.kind = kind;
  return slot;
}

void SqliteSink::pushOverflowNotice() {
  auto c = control();
  c->overflow = pending_;
  pending_ = OverflowNotice{};
  push(Record::Kind::Overflow, std::move(c), false);
}

std::int64_t SqliteSink::pushAndWait(std::unique_lock<std::mutex>& lock, Record::Kind kind,
                                     std::unique_ptr<Control> c) {
  c->wants_reply = true;
  std::future<std::int64_t> reply = c->reply.get_future();
  push(kind, std::move(c), true);
  // Other producers may go on while this one waits for the disk.
  lock.unlock();
  const std::int64_t id = reply.get();
  lock.lock();
  return id;
}

std::int64_t SqliteSink::beginSession(const protocols::SessionInfo& s) {
  std::unique_lock lk(producer_mutex_);
  checkHealthy();
  if (in_session_)
    throw std::logic_error("beginSession: a session is already open (call endSession)");
  auto c = control();
  c->session = s;
  if (c->session.started_utc.empty()) c->session.started_utc = utcNow();
  const std::string digest = sha256Hex(s.protocol_text);
  if (c->session.protocol_sha256.empty() && !s.protocol_text.empty()) {
    c->session.protocol_sha256 = digest;
  } else if (!s.protocol_text.empty() && c->session.protocol_sha256 != digest) {
    throw std::invalid_argument(
        "beginSession: protocol_sha256 is not the SHA-256 of protocol_text");
  }
  c->session_uuid = randomUuid();
  const std::int64_t id = pushAndWait(lk, Record::Kind::BeginSession, std::move(c));
  in_session_ = true;
  return id;
}

std::int64_t SqliteSink::beginTrial(const protocols::TrialInfo& t) {
  std::unique_lock lk(producer_mutex_);
  checkHealthy();
  if (!in_session_) throw std::logic_error("beginTrial: no session is open (call beginSession)");
  if (in_trial_) throw std::logic_error("beginTrial: a trial is already open (call endTrial)");
  auto c = control();
  c->trial = makeTrialRow(t);  // throws sim::SpecError for a config that cannot run
  if (c->trial.info.started_utc.empty()) c->trial.info.started_utc = utcNow();
  const std::int64_t id = pushAndWait(lk, Record::Kind::BeginTrial, std::move(c));
  in_trial_ = true;
  last_step_ = -1;
  return id;
}

void SqliteSink::sample(const sim::StepRecord& r) {
  std::lock_guard lk(producer_mutex_);
  checkHealthy();
  if (!in_trial_) throw std::logic_error("sample: no trial is open (call beginTrial)");
  if (r.step <= last_step_) {
    throw std::logic_error("sample: step " + std::to_string(r.step) + " after step " +
                           std::to_string(last_step_) + " (steps must increase)");
  }
  last_step_ = r.step;
  if (!roomForData()) {
    // The disk is far behind: count the loss; a queue_overflow event will say so.
    if (pending_.samples == 0) {
      pending_.first_step = r.step;
      if (pending_.frames == 0) pending_.first_t = r.t;
    }
    pending_.last_step = r.step;
    ++pending_.samples;
    ++producer_stats_.samples_dropped;
    return;
  }
  Record& slot = dataSlot(Record::Kind::Sample);
  slot.sample = toSampleRow(r);
  ring_.publish();
  ++producer_stats_.samples_queued;
  noteDepth();
}

void SqliteSink::frame(const protocols::FrameRecord& f) {
  std::lock_guard lk(producer_mutex_);
  checkHealthy();
  if (!in_session_) throw std::logic_error("frame: no session is open (call beginSession)");
  if (!roomForData()) {
    if (pending_.samples == 0 && pending_.frames == 0) pending_.first_t = f.sim_time_shown;
    ++pending_.frames;
    ++producer_stats_.frames_dropped;
    return;
  }
  Record& slot = dataSlot(Record::Kind::Frame);
  slot.frame = f;
  ring_.publish();
  noteDepth();
}

void SqliteSink::event(const protocols::EventRecord& e) {
  std::lock_guard lk(producer_mutex_);
  checkHealthy();
  if (!in_session_) throw std::logic_error("event: no session is open (call beginSession)");
  auto c = control();
  c->event = e;
  push(Record::Kind::Event, std::move(c), false);
}

void SqliteSink::endTrial(const protocols::TrialResult& r) {
  std::lock_guard lk(producer_mutex_);
  checkHealthy();
  if (!in_trial_) throw std::logic_error("endTrial: no trial is open");
  auto c = control();
  c->result = r;
  if (c->result.ended_utc.empty()) c->result.ended_utc = utcNow();
  push(Record::Kind::EndTrial, std::move(c), true);
  in_trial_ = false;
}

void SqliteSink::endSession(const std::string& status) {
  std::unique_lock lk(producer_mutex_);
  checkHealthy();
  if (!in_session_) throw std::logic_error("endSession: no session is open");
  if (in_trial_) throw std::logic_error("endSession: a trial is still open (call endTrial)");
  if (status != "completed" && status != "aborted") {
    throw std::invalid_argument("endSession: status '" + status +
                                "' is not one of completed, aborted");
  }
  auto c = control();
  c->status = status;
  pushAndWait(lk, Record::Kind::EndSession, std::move(c));
  in_session_ = false;
}

void SqliteSink::flush() {
  std::unique_lock lk(producer_mutex_);
  checkHealthy();
  pushAndWait(lk, Record::Kind::Flush, control());
}

StoreStats SqliteSink::stats() const {
  StoreStats s;
  {
    std::lock_guard lk(stats_mutex_);
    s = writer_stats_;
  }
  std::lock_guard lk(producer_mutex_);
  s.samples_queued = producer_stats_.samples_queued;
  s.samples_dropped = producer_stats_.samples_dropped;
  s.frames_dropped = producer_stats_.frames_dropped;
  s.max_queue_depth = producer_stats_.max_queue_depth;
  return s;
}

// ---- writer thread ----

void SqliteSink::wake() {
  {
    std::lock_guard lk(wake_mutex_);
    wake_ = true;
  }
  wake_cv_.notify_one();
}

void SqliteSink::run() {
  // Batches start on a fixed cadence: a slow commit shortens the next wait instead of
  // delaying every later batch.
  auto next = std::chrono::steady_clock::now() + options_.commit_interval;
  for (;;) {
    {
      std::unique_lock lk(wake_mutex_);
      wake_cv_.wait_until(lk, next, [this] { return wake_ || stop_.load(); });
      wake_ = false;
    }
    const bool stopping = stop_.load();
    const auto started = std::chrono::steady_clock::now();
    drain();
    if (stopping && ring_.available() == 0) break;
    next = started + options_.commit_interval;
  }
  writer_.reset();  // closes the connection (checkpointing the WAL) on this thread
}

void SqliteSink::fail(const std::string& message) {
  {
    std::lock_guard lk(error_mutex_);
    error_ = message;
  }
  failed_.store(true, std::memory_order_release);
  // The message reaches the user once, through the DatabaseError of the next call.
  writer_->recordFailure(message);
}

void SqliteSink::drain() {
  int since_clock = 0;
  while (ring_.available() > 0) {
    Record& r = ring_.front();
    std::optional<std::int64_t> answer;
    if (!failed_.load(std::memory_order_relaxed)) {
      try {
        answer = writer_->apply(r);
        if (++since_clock == kClockEvery) {
          since_clock = 0;
          if (writer_->inBatch() && std::chrono::steady_clock::now() - writer_->batchStart() >=
                                        options_.commit_interval) {
            writer_->commit();
            publishStats();
          }
        }
      } catch (const std::exception& e) {
        fail(e.what());
      }
    }
    if (r.control && r.control->wants_reply) {
      if (answer && !failed_.load(std::memory_order_relaxed)) {
        publishStats();  // what the caller reads next includes this commit
        r.control->reply.set_value(*answer);
      } else {
        std::lock_guard lk(error_mutex_);
        r.control->reply.set_exception(std::make_exception_ptr(DatabaseError(error_)));
      }
    }
    r.control.reset();
    ring_.release();
  }
  if (!failed_.load(std::memory_order_relaxed)) {
    try {
      writer_->commit();
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  publishStats();
}

void SqliteSink::publishStats() {
  std::lock_guard lk(stats_mutex_);
  writer_stats_ = writer_->stats();
  committed_samples_.store(writer_stats_.samples_committed, std::memory_order_release);
}

}  // namespace balance::data
