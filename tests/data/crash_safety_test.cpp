// Nothing is lost: a writer killed at random moments (SIGKILL), a slow disk, a full queue, a
// full disk. Each test runs the real store on a real file and then reads the file.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "data/trial_store.h"
#include "sim/rng.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {

using Clock = std::chrono::steady_clock;
using testing::RawDb;

void writeLine(int fd, const std::string& line) {
  // Shorter than PIPE_BUF: written at once even from two threads.
  [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
}

// The child: a 1 kHz session that never ends, reporting on `fd` what it produced
// ("P <step>" every 10 steps) and what the writer committed ("C <last step>").
[[noreturn]] void childSession(const std::string& path, int fd) {
  StoreOptions o;
  o.notice = [](const std::string&) {};
  o.on_commit = [fd](const CommitInfo& c) {
    if (c.trial_id != 0 && c.last_step >= 0) writeLine(fd, "C " + std::to_string(c.last_step) + "\n");
  };
  try {
    auto store = openTrialStore(path, o);
    store->beginSession(testing::sessionInfo());
    const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
    const std::int64_t trial = store->beginTrial(testing::trialInfo(c));
    writeLine(fd, "T " + std::to_string(trial) + "\n");
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    const auto start = Clock::now();
    for (long k = 0; k < 60000; ++k) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
      store->sample(s.stepModel());
      if (k % 10 == 0) writeLine(fd, "P " + std::to_string(k) + "\n");
    }
  } catch (const std::exception& e) {
    writeLine(fd, std::string("E ") + e.what() + "\n");
  }
  ::_exit(0);
}

struct ChildReport {
  std::int64_t trial = 0;
  std::int64_t last_committed = -1;
  std::vector<std::pair<Clock::time_point, std::int64_t>> produced;
  std::string errors;
};

void parse(const std::string& chunk, Clock::time_point when, std::string& pending, ChildReport& r) {
  pending += chunk;
  std::size_t nl = 0;
  while ((nl = pending.find('\n')) != std::string::npos) {
    const std::string line = pending.substr(0, nl);
    pending.erase(0, nl + 1);
    if (line.size() < 2) continue;
    if (line[0] == 'E') r.errors += line + "; ";
    const std::int64_t v = std::atoll(line.c_str() + 2);
    if (line[0] == 'T') r.trial = v;
    if (line[0] == 'C') r.last_committed = std::max(r.last_committed, v);
    if (line[0] == 'P') r.produced.emplace_back(when, v);
  }
}

TEST(CrashSafety, KilledAtRandomMomentsLosesOnlyTheLastBatch) {
  const std::string path = testing::tempDb("kill");
  constexpr std::uint64_t kSeed = 20261213;
  constexpr int kKills = 20;
  sim::Rng rng(kSeed);
  std::cout << "kill moments drawn with seed " << kSeed << '\n';
  int recovered_trials = 0;
  for (int iteration = 0; iteration < kKills; ++iteration) {
    // Mostly mid-trial; every fourth kill lands within 30 ms of the start (while opening,
    // creating the schema, or beginning the session or trial).
    const double after_s = iteration % 4 == 0 ? 0.03 * rng.uniform() : 0.1 + 1.1 * rng.uniform();
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      childSession(path, fds[1]);
    }
    ::close(fds[1]);
    ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
    ChildReport rep;
    std::string pending;
    char buf[4096];
    const auto kill_at = Clock::now() + std::chrono::duration<double>(after_s);
    while (Clock::now() < kill_at) {
      pollfd p{fds[0], POLLIN, 0};
      ::poll(&p, 1, 1);
      ssize_t n = 0;
      while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) {
        parse(std::string(buf, static_cast<std::size_t>(n)), Clock::now(), pending, rep);
      }
    }
    const auto killed = Clock::now();
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended by itself: " << rep.errors;
    // What the child wrote before it died (a "C" line is written after its COMMIT returned).
    ssize_t n = 0;
    while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) {
      parse(std::string(buf, static_cast<std::size_t>(n)), killed, pending, rep);
    }
    ::close(fds[0]);
    ASSERT_TRUE(rep.errors.empty()) << rep.errors;

    // Reopen as the next session would: recovery runs and says so once.
    std::vector<std::string> notices;
    {
      StoreOptions o;
      o.notice = [&](const std::string& s) { notices.push_back(s); };
      openTrialStore(path, o).reset();
      openTrialStore(path, o).reset();  // a second open finds nothing left to recover
    }
    SCOPED_TRACE("kill " + std::to_string(iteration) + " after " + std::to_string(after_s) + " s");
    RawDb db(path);
    ASSERT_EQ(db.text("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.integer("SELECT count(*) FROM trials WHERE status = 'running'"), 0);
    EXPECT_EQ(db.integer("SELECT count(*) FROM sessions WHERE status = 'running'"), 0);
    EXPECT_LE(notices.size(), 1u);
    if (rep.trial == 0) continue;  // killed before the trial began: nothing to count
    ++recovered_trials;
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_NE(notices[0].find("trial " + std::to_string(rep.trial) + " marked interrupted"),
              std::string::npos) << notices[0];

    const std::string where = " WHERE trial_id = " + std::to_string(rep.trial);
    const auto t = db.rows("SELECT status, outcome, n_samples, end_t, (SELECT count(*) FROM "
                           "samples" + where + "), (SELECT max(step) FROM samples" + where +
                           "), (SELECT max(t) FROM samples" + where + ") FROM trials" + where)[0];
    EXPECT_EQ(t[0], "interrupted");
    EXPECT_EQ(t[1], "interrupted");
    const long long count = std::stoll(t[4]);
    EXPECT_EQ(t[2], t[4]);
    const long long max_step = count > 0 ? std::stoll(t[5]) : -1;
    // No gap: steps 0 .. max_step are all there.
    EXPECT_EQ(count, max_step + 1);
    if (count > 0) {
      EXPECT_EQ(t[3], t[6]);
    }
    // Every sample the writer had reported committed is present.
    EXPECT_GE(max_step, rep.last_committed);
    // Every sample produced more than 100 ms before the kill is present.
    std::int64_t old_enough = -1;
    for (const auto& [when, step] : rep.produced) {
      if (killed - when >= std::chrono::milliseconds(100)) old_enough = step;
    }
    EXPECT_GE(max_step, old_enough) << "samples produced >= 100 ms before the kill are missing";
    std::cout << "kill " << iteration << " at " << after_s << " s: " << count
              << " samples kept, last reported commit " << rep.last_committed
              << ", produced >= 100 ms before: " << old_enough << '\n';
  }
  EXPECT_GE(recovered_trials, kKills / 2) << "too few kills landed inside a trial";
}

// Per-call times (s) of sample() over a 1 kHz trial of `steps` steps, and the store's stats.
struct Timing {
  std::vector<double> call_s;
  StoreStats stats;
};

Timing timeProducer(const std::string& path, std::chrono::milliseconds commit_delay, long steps) {
  StoreOptions o;
  o.extra_commit_delay = commit_delay;
  auto store = openTrialStore(path, o);
  store->beginSession(testing::sessionInfo());
  const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
  store->beginTrial(testing::trialInfo(c));
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  Timing out;
  out.call_s.reserve(static_cast<std::size_t>(steps));
  const auto start = Clock::now();
  for (long k = 0; k < steps; ++k) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
    const sim::StepRecord& rec = s.stepModel();
    const auto t0 = Clock::now();
    store->sample(rec);
    out.call_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  store->endTrial({"timed_out", steps * 1e-3, "", ""});
  store->endSession("completed");
  out.stats = store->stats();
  return out;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(CrashSafety, TheProducerNeverWaitsForASlowDisk) {
  constexpr long kSteps = 3000;
  const Timing fast = timeProducer(testing::tempDb("fastdisk"), std::chrono::milliseconds(0), kSteps);
  const Timing slow = timeProducer(testing::tempDb("slowdisk"), std::chrono::milliseconds(50), kSteps);
  const double fast_p99 = quantile(fast.call_s, 0.99);
  const double slow_p99 = quantile(slow.call_s, 0.99);
  const double slow_max = *std::max_element(slow.call_s.begin(), slow.call_s.end());
  std::cout << "sample() per call, 1 kHz: normal disk p50 " << quantile(fast.call_s, 0.5) * 1e6
            << " us p99 " << fast_p99 * 1e6 << " us; disk delayed 50 ms per commit p50 "
            << quantile(slow.call_s, 0.5) * 1e6 << " us p99 " << slow_p99 * 1e6 << " us max "
            << slow_max * 1e3 << " ms; commits " << slow.stats.commits << ", deepest queue "
            << slow.stats.max_queue_depth << '\n';
  // The writer did sleep 50 ms per commit, and with ~60 commits in 3 s a producer that
  // waited for them would show ~60 calls of >= 50 ms. On a loaded machine a call may also be
  // preempted now and then (not a wait for the disk): allow one slow call, not a pattern.
  const auto slow_calls = std::count_if(slow.call_s.begin(), slow.call_s.end(),
                                        [](double s) { return s >= 0.025; });
  EXPECT_GE(slow.stats.commits, 20);
  EXPECT_EQ(slow.stats.samples_dropped, 0);
  EXPECT_EQ(slow.stats.samples_committed, kSteps);
  EXPECT_LE(slow_calls, 1) << "sample() calls of >= 25 ms (half a commit); slowest " << slow_max * 1e3 << " ms";
  EXPECT_LT(slow_p99, 3 * fast_p99 + 20e-6) << "the producer's time per step is not flat";
}

TEST(CrashSafety, AFullQueueDropsSamplesAndSaysSo) {
  const std::string path = testing::tempDb("overflow");
  StoreOptions o;
  o.queue_capacity = 1024;                       // 768 slots for data, 256 kept for control
  o.extra_commit_delay = std::chrono::milliseconds(200);
  constexpr long kSteps = 6000;
  StoreStats stats;
  {
    auto store = openTrialStore(path, o);
    store->beginSession(testing::sessionInfo());
    const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
    store->beginTrial(testing::trialInfo(c));
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    for (long k = 0; k < kSteps; ++k) {
      store->sample(s.stepModel());
      if (k % 1000 == 999) store->event({s.time(), "note", "{}"});  // events are never dropped
      if (k % 100 == 99) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    store->endTrial({"timed_out", kSteps * 1e-3, "", ""});
    store->endSession("completed");
    stats = store->stats();
  }
  ASSERT_GT(stats.samples_dropped, 0) << "the queue never filled: the test proves nothing";
  RawDb db(path);
  const long long kept = db.integer("SELECT count(*) FROM samples");
  EXPECT_EQ(kept + stats.samples_dropped, kSteps);
  EXPECT_EQ(db.integer("SELECT dropped_samples FROM sessions"), stats.samples_dropped);
  EXPECT_EQ(db.integer("SELECT dropped_samples FROM trials"), stats.samples_dropped);
  EXPECT_EQ(db.integer("SELECT count(*) FROM events WHERE kind = 'note'"), kSteps / 1000);
  // Each queue_overflow event names exactly the steps missing from the file.
  long long named = 0;
  for (const auto& row : db.rows("SELECT payload_json, t FROM events WHERE kind = 'queue_overflow'")) {
    const auto p = nlohmann::json::parse(row[0]);
    const long long first = p["first_step"], last = p["last_step"], n = p["dropped_samples"];
    named += n;
    EXPECT_EQ(db.integer("SELECT count(*) FROM samples WHERE step BETWEEN " + std::to_string(first) +
                         " AND " + std::to_string(last)), 0);
    EXPECT_EQ(n, last - first + 1);
    EXPECT_DOUBLE_EQ(std::stod(row[1]), first * 1e-3);
  }
  EXPECT_EQ(named, stats.samples_dropped);
}

TEST(CrashSafety, AFullDiskStopsTheSessionWithAClearErrorAndKeepsWhatWasCommitted) {
  const std::string path = testing::tempDb("full");
  StoreOptions o;
  o.max_page_count = 80;  // 320 KiB with 4 KiB pages: a few thousand samples
  const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
  std::vector<sim::StepRecord> fed;
  std::string error;
  {
    auto store = openTrialStore(path, o);
    store->beginSession(testing::sessionInfo());
    store->beginTrial(testing::trialInfo(c));
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    try {
      for (long k = 0; k < 100000; ++k) {
        fed.push_back(s.stepModel());
        store->sample(fed.back());
        if (k == 999) store->flush();  // one batch surely committed before the disk fills
        if (k % 1000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      store->flush();
    } catch (const DatabaseError& e) {
      error = e.what();
    }
    EXPECT_THROW(store->endTrial({"timed_out", 0, "", ""}), DatabaseError);  // still failed
  }
  ASSERT_FALSE(error.empty()) << "the disk never filled";
  EXPECT_NE(error.find(path + ": the disk is full"), std::string::npos) << error;
  EXPECT_NE(error.find("everything committed before is kept"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);

  openTrialStore(path).reset();  // no size limit now; recovery finds nothing left running
  RawDb db(path);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  const long long kept = db.integer("SELECT count(*) FROM samples");
  EXPECT_GE(kept, 1000);
  EXPECT_EQ(db.integer("SELECT max(step) FROM samples"), kept - 1);
  const auto x = db.doubles("SELECT x FROM samples ORDER BY step");
  for (std::size_t k = 0; k < x.size(); ++k) {
    ASSERT_EQ(std::memcmp(&x[k], &fed[k].state[0], sizeof(double)), 0) << "step " << k;
  }
  const auto t = db.rows("SELECT status, reason, n_samples FROM trials")[0];
  EXPECT_EQ(t[0], "interrupted");
  EXPECT_NE(t[1].find("the disk is full"), std::string::npos) << t[1];
  EXPECT_EQ(t[2], std::to_string(kept));
  EXPECT_EQ(db.text("SELECT status FROM sessions"), "failed");
}

}  // namespace
}  // namespace balance::data
