// Nothing is lost: a writer killed at random moments (SIGKILL) under load, as fast as
// possible, while creating its file and through a symlinked path; a slow disk, a full queue,
// a full disk. Each test runs the real store on a real file and then reads the file.

#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "data/check.h"
#include "data/database.h"
#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "sim/rng.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

using Clock = std::chrono::steady_clock;
using testing::RawDb;

// Open options whose one-line notices go to `f`.
OpenOptions noticesTo(std::function<void(const std::string&)> f) {
  OpenOptions o;
  o.notice = std::move(f);
  return o;
}

void writeLine(int fd, const std::string& line) {
  // Shorter than PIPE_BUF: written at once even from two threads.
  [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
}

enum class Pace { RealTime, AsFastAsPossible };

// The child: a session that never ends, at 1 kHz (as `run --realtime`) or as fast as possible
// (as `run` and `simulate --db`, block_when_full), reporting on `fd` what it produced
// ("P <step>" every few steps, after sample() returned) and what the writer committed
// ("C <last step> <commit ms>").
[[noreturn]] void childSession(const std::string& path, int fd, Pace pace = Pace::RealTime) {
  StoreOptions o;
  o.notice = [](const std::string&) {};
  o.block_when_full = pace == Pace::AsFastAsPossible;
  o.on_commit = [fd](const CommitInfo& c) {
    if (c.trial_id != 0 && c.last_step >= 0)
      writeLine(fd, "C " + std::to_string(c.last_step) + " " +
                        std::to_string(static_cast<long>(c.commit_s * 1e3)) + "\n");
  };
  const long every = pace == Pace::RealTime ? 10 : 64;
  try {
    auto store = openTrialStore(path, o);
    store->beginSession(testing::sessionInfo());
    const sim::TrialConfig c = testing::ballTorqueConfig(1e4);
    const std::int64_t trial = store->beginTrial(testing::trialInfo(c));
    writeLine(fd, "T " + std::to_string(trial) + "\n");
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    const auto start = Clock::now();
    for (long k = 0; k < 10000000; ++k) {
      if (pace == Pace::RealTime) {
        std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
      }
      store->sample(s.stepModel());
      if (k % every == 0) writeLine(fd, "P " + std::to_string(k) + "\n");
    }
  } catch (const std::exception& e) {
    writeLine(fd, std::string("E ") + e.what() + "\n");
  }
  ::_exit(0);
}

struct ChildReport {
  std::int64_t trial = 0;
  std::int64_t last_committed = -1;
  long longest_commit_ms = 0;
  std::vector<std::pair<Clock::time_point, std::int64_t>> produced;
  std::string errors;
  Clock::time_point killed;
  std::int64_t lastProduced() const { return produced.empty() ? -1 : produced.back().second; }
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
    if (line[0] == 'C') {
      r.last_committed = std::max(r.last_committed, v);
      const auto space = line.find(' ', 2);
      if (space != std::string::npos) {
        r.longest_commit_ms = std::max(r.longest_commit_ms, std::atol(line.c_str() + space + 1));
      }
    }
    if (line[0] == 'P') r.produced.emplace_back(when, v);
  }
}

// From when a kill's delay is counted: the child's start, or the start of its trial (so a
// kill meant for mid-trial lands there however slow a loaded machine is to open the file).
enum class From { Start, Trial };

// Forks a child writing `path`, lets it run `after_s` from `from` (calling `meanwhile` once,
// `meanwhile_after_s` after the same moment, if given), SIGKILLs it and collects what it
// reported.
ChildReport killChild(const std::string& path, double after_s, Pace pace, From from = From::Start,
                      const std::function<void()>& meanwhile = {}, double meanwhile_after_s = 0) {
  ChildReport rep;
  int fds[2];
  if (::pipe(fds) != 0) {
    rep.errors = "pipe failed";
    return rep;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    childSession(path, fds[1], pace);
  }
  ::close(fds[1]);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  std::string pending;
  char buf[4096];
  auto begun = Clock::now();
  const auto give_up = begun + std::chrono::seconds(60);
  bool anchored = from == From::Start;
  bool called = !meanwhile;
  while (!anchored || Clock::now() < begun + std::chrono::duration<double>(after_s)) {
    pollfd p{fds[0], POLLIN, 0};
    ::poll(&p, 1, 1);
    ssize_t n = 0;
    while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) {
      parse(std::string(buf, static_cast<std::size_t>(n)), Clock::now(), pending, rep);
    }
    if (!anchored && (rep.trial != 0 || !rep.errors.empty() || Clock::now() > give_up)) {
      anchored = true;
      begun = Clock::now();
    }
    if (!anchored) continue;
    if (!called && Clock::now() >= begun + std::chrono::duration<double>(meanwhile_after_s)) {
      meanwhile();
      called = true;
    }
  }
  rep.killed = Clock::now();
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFSIGNALED(status)) rep.errors += "the child ended by itself; ";
  // What the child wrote before it died (a "C" line is written after its COMMIT returned).
  ssize_t n = 0;
  while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) {
    parse(std::string(buf, static_cast<std::size_t>(n)), rep.killed, pending, rep);
  }
  ::close(fds[0]);
  return rep;
}

// Load on the machine while a test runs: `n` processes spinning on the CPU (a lab PC busy
// with other work, or two cores shared with a build).
class CpuLoad {
 public:
  explicit CpuLoad(int n) {
    for (int i = 0; i < n; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        volatile unsigned long x = 0;
        for (;;) x = x + 1;
      }
      pids_.push_back(pid);
    }
  }
  ~CpuLoad() {
    for (const pid_t p : pids_) {
      ::kill(p, SIGKILL);
      ::waitpid(p, nullptr, 0);
    }
  }
  CpuLoad(const CpuLoad&) = delete;
  CpuLoad& operator=(const CpuLoad&) = delete;

 private:
  std::vector<pid_t> pids_;
};

// What the file holds after the kill, read after reopening it as the next session would.
struct AfterKill {
  long long samples = 0;
  long long max_step = -1;
  std::vector<std::string> notices;
};

// Reopens (recovery runs and says so once), then checks what any kill must leave: an intact
// file, nothing 'running', the trial interrupted, samples gap-free from step 0, every
// reported commit present.
AfterKill checkAfterKill(const std::string& path, const ChildReport& rep) {
  AfterKill a;
  {
    StoreOptions o;
    o.notice = [&](const std::string& s) { a.notices.push_back(s); };
    openTrialStore(path, o).reset();
    openTrialStore(path, o).reset();  // a second open finds nothing left to recover
  }
  RawDb db(path);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(db.integer("SELECT count(*) FROM trials WHERE status = 'running'"), 0);
  EXPECT_EQ(db.integer("SELECT count(*) FROM sessions WHERE status = 'running'"), 0);
  EXPECT_LE(a.notices.size(), 1u);
  if (rep.trial == 0) return a;  // killed before the trial began: nothing to count
  EXPECT_EQ(a.notices.size(), 1u);
  if (!a.notices.empty()) {
    EXPECT_NE(a.notices[0].find("trial " + std::to_string(rep.trial) + " marked interrupted"),
              std::string::npos)
        << a.notices[0];
  }
  const std::string where = " WHERE trial_id = " + std::to_string(rep.trial);
  const auto t = db.rows("SELECT status, outcome, n_samples, end_t, (SELECT count(*) FROM samples" +
                         where + "), (SELECT max(step) FROM samples" + where +
                         "), (SELECT max(t) FROM samples" + where + ") FROM trials" + where)[0];
  EXPECT_EQ(t[0], "interrupted");
  EXPECT_EQ(t[1], "interrupted");
  a.samples = std::stoll(t[4]);
  EXPECT_EQ(t[2], t[4]);
  a.max_step = a.samples > 0 ? std::stoll(t[5]) : -1;
  EXPECT_EQ(a.samples, a.max_step + 1);  // no gap: steps 0 .. max_step are all there
  if (a.samples > 0) {
    EXPECT_EQ(t[3], t[6]);
  }
  EXPECT_GE(a.max_step, rep.last_committed);  // every reported commit is present
  return a;
}

// The stated bound in real time (docs/data.md, "Crash safety"): a sample is committed within
// commit_interval (50 ms) + the commit's own time + the writer thread's scheduling delay.
// The slack for scheduling is what two busy processes on the test machine's 2 cores can cost
// the writer thread.
constexpr auto kSchedulingSlack = std::chrono::milliseconds(100);

TEST(CrashSafety, KilledAtRandomMomentsLosesOnlyTheLastBatch) {
  const std::string path = testing::tempDb("kill");
  constexpr std::uint64_t kSeed = 20261213;
  constexpr int kKills = 20;
  sim::Rng rng(kSeed);
  std::cout << "kill moments drawn with seed " << kSeed << ", under load of 2 busy processes\n";
  const CpuLoad load(2);
  int recovered_trials = 0;
  for (int iteration = 0; iteration < kKills; ++iteration) {
    // Mostly mid-trial (counted from the trial's start); every fourth kill lands within 30 ms
    // of the child's start (while opening, or beginning the session or trial).
    const bool early = iteration % 4 == 0;
    const double after_s = early ? 0.03 * rng.uniform() : 0.1 + 1.1 * rng.uniform();
    const ChildReport rep =
        killChild(path, after_s, Pace::RealTime, early ? From::Start : From::Trial);
    ASSERT_TRUE(rep.errors.empty()) << rep.errors;
    SCOPED_TRACE("kill " + std::to_string(iteration) + " after " + std::to_string(after_s) + " s");
    const AfterKill a = checkAfterKill(path, rep);
    if (rep.trial == 0) continue;
    ++recovered_trials;
    // Every sample produced longer ago than the stated bound is present.
    const auto bound = std::chrono::milliseconds(50 + rep.longest_commit_ms) + kSchedulingSlack;
    std::int64_t old_enough = -1;
    for (const auto& [when, step] : rep.produced) {
      if (rep.killed - when >= bound) old_enough = step;
    }
    EXPECT_GE(a.max_step, old_enough)
        << "samples produced >= " << bound.count() << " ms before the kill are missing";
    // The loss in trial time, at 1 kHz: from the newest kept sample to the newest produced.
    std::cout << "kill " << iteration << " at " << after_s << " s: " << a.samples
              << " samples kept, last reported commit " << rep.last_committed << ", lost "
              << (rep.lastProduced() - a.max_step) << " ms of trial (bound " << bound.count()
              << " ms; longest commit " << rep.longest_commit_ms << " ms)\n";
  }
  EXPECT_GE(recovered_trials, kKills / 2) << "too few kills landed inside a trial";
}

TEST(CrashSafety, AsFastAsPossibleAKillLosesAtMostTheUncommittedBound) {
  // The producer outruns the disk (simulate --db, run without --realtime): it waits for the
  // writer once max_uncommitted_samples are not committed, so that is all a kill can lose
  // (before, a whole queue of 65,536).
  const std::string path = testing::tempDb("kill_fast");
  constexpr std::uint64_t kSeed = 20261218;
  constexpr int kKills = 10;
  const std::int64_t bound = StoreOptions{}.max_uncommitted_samples;
  sim::Rng rng(kSeed);
  const CpuLoad load(2);
  int inside = 0;
  for (int iteration = 0; iteration < kKills; ++iteration) {
    const double after_s = 0.2 + 0.8 * rng.uniform();
    const ChildReport rep = killChild(path, after_s, Pace::AsFastAsPossible, From::Trial);
    ASSERT_TRUE(rep.errors.empty()) << rep.errors;
    SCOPED_TRACE("fast kill " + std::to_string(iteration) + " after " + std::to_string(after_s));
    const AfterKill a = checkAfterKill(path, rep);
    if (rep.trial == 0) continue;
    ++inside;
    // sample() had returned for every step up to the last one reported produced.
    EXPECT_LE(rep.lastProduced() - a.max_step, bound);
    std::cout << "fast kill " << iteration << " at " << after_s << " s: " << a.samples
              << " samples kept, " << (rep.lastProduced() - a.max_step)
              << " reported produced after the last kept one (bound " << bound << ")\n";
  }
  EXPECT_GE(inside, kKills / 2);
}

TEST(CrashSafety, KilledWhileCreatingTheFileLeavesNoFileOrAWholeOne) {
  // Kills in the first 300 ms of a new file: while the schema is being built, renamed into
  // place, or the session begun. The path never names an empty or half-made database.
  constexpr std::uint64_t kSeed = 300;
  constexpr int kKills = 20;
  sim::Rng rng(kSeed);
  int absent = 0, whole = 0;
  for (int iteration = 0; iteration < kKills; ++iteration) {
    const std::string path = testing::tempDb("kill_create_" + std::to_string(iteration));
    const double after_s = 0.3 * rng.uniform();
    const ChildReport rep = killChild(path, after_s, Pace::RealTime);
    ASSERT_TRUE(rep.errors.empty()) << rep.errors;
    SCOPED_TRACE("creation kill " + std::to_string(iteration) + " after " +
                 std::to_string(after_s));
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      ++absent;
    } else {
      ++whole;
      EXPECT_GT(st.st_size, 0);
      const CheckReport c = checkDatabase(path);  // a balancelab database, readable
      EXPECT_TRUE(c.ok());
      EXPECT_EQ(c.schema_version, kSchemaVersion);
    }
    checkAfterKill(path, rep);  // the next session opens it (or creates it) and goes on
    // The next creation removed what the killed creator left; nothing else is beside it.
    const std::string base = path.substr(path.rfind('/') + 1);
    DIR* d = ::opendir(::testing::TempDir().c_str());
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      EXPECT_NE(name.rfind(base + ".creating-", 0), 0u) << name;
      EXPECT_NE(name, base + ".lock");
    }
    ::closedir(d);
  }
  std::cout << "killed while creating: " << absent << " left no file, " << whole
            << " a whole database\n";
}

TEST(CrashSafety, KilledThroughASymlinkedPathWithASecondWriterTurnedAway) {
  const std::string path = testing::tempDb("kill_target");
  const std::string link = testing::tempDb("kill_link");
  openTrialStore(path).reset();  // the database exists; the lab links to it
  ASSERT_EQ(::symlink(path.c_str(), link.c_str()), 0);
  constexpr int kKills = 6;
  sim::Rng rng(7);
  for (int iteration = 0; iteration < kKills; ++iteration) {
    std::string second, live, reader_status;
    const auto meanwhile = [&] {
      // While the child writes through the link: the real path meets the same lock.
      try {
        openTrialStore(path).reset();
        second = "admitted";
      } catch (const DatabaseError& e) {
        second = e.what();
      }
      live = checkDatabase(path).live_writer ? "live" : "not live";
      TrialReader reader(path, OpenMode::Read, noticesTo([](const std::string&) {}));
      const auto trials = reader.trials();
      reader_status = trials.empty() ? "none" : trials.back().status;
    };
    const double after_s = 0.4 + 0.6 * rng.uniform();
    const ChildReport rep = killChild(link, after_s, Pace::RealTime, From::Trial, meanwhile, 0.3);
    ASSERT_TRUE(rep.errors.empty()) << rep.errors;
    SCOPED_TRACE("symlink kill " + std::to_string(iteration));
    EXPECT_NE(second.find("in use by another balancelab process"), std::string::npos) << second;
    EXPECT_EQ(live, "live");
    EXPECT_EQ(reader_status, "running");  // not "recovered" while it was being written
    checkAfterKill(iteration % 2 == 0 ? link : path, rep);
  }
  std::remove(link.c_str());
}

// Per-call times (s) of sample() over a 1 kHz trial of `steps` steps, and the store's stats.
struct Timing {
  std::vector<double> call_s;
  StoreStats stats;
};

Timing timeProducer(const std::string& path, std::chrono::milliseconds commit_delay, long steps) {
  StoreOptions o;
  o.extra_commit_delay = commit_delay;
  const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
  auto store = testing::storeAtATrialStart(path, o, c);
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
  store->endTrial({"timed_out", steps * 1e-3, "", "", std::nullopt});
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
  const Timing fast =
      timeProducer(testing::tempDb("fastdisk"), std::chrono::milliseconds(0), kSteps);
  const Timing slow =
      timeProducer(testing::tempDb("slowdisk"), std::chrono::milliseconds(50), kSteps);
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
  const auto slow_calls =
      std::count_if(slow.call_s.begin(), slow.call_s.end(), [](double s) { return s >= 0.025; });
  EXPECT_GE(slow.stats.commits, 20);
  EXPECT_EQ(slow.stats.samples_dropped, 0);
  EXPECT_EQ(slow.stats.samples_committed, kSteps);
  EXPECT_LE(slow_calls, 1) << "sample() calls of >= 25 ms (half a commit); slowest "
                           << slow_max * 1e3 << " ms";
  EXPECT_LT(slow_p99, 3 * fast_p99 + 20e-6) << "the producer's time per step is not flat";
}

TEST(CrashSafety, AFullQueueDropsSamplesAndSaysSo) {
  const std::string path = testing::tempDb("overflow");
  StoreOptions o;
  o.queue_capacity = 1024;  // 768 slots for data, 256 kept for control
  o.extra_commit_delay = std::chrono::milliseconds(200);
  constexpr long kSteps = 6000;
  StoreStats stats;
  {
    const sim::TrialConfig c = testing::ballTorqueConfig(600.0);
    auto store = testing::storeAtATrialStart(path, o, c);
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    for (long k = 0; k < kSteps; ++k) {
      store->sample(s.stepModel());
      if (k % 1000 == 999) store->event({s.time(), "note", "{}"});  // events are never dropped
      if (k % 100 == 99) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    store->endTrial({"timed_out", kSteps * 1e-3, "", "", std::nullopt});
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
  for (const auto& row :
       db.rows("SELECT payload_json, t FROM events WHERE kind = 'queue_overflow'")) {
    const auto p = nlohmann::json::parse(row[0]);
    const long long first = p["first_step"], last = p["last_step"], n = p["dropped_samples"];
    named += n;
    EXPECT_EQ(db.integer("SELECT count(*) FROM samples WHERE step BETWEEN " +
                         std::to_string(first) + " AND " + std::to_string(last)),
              0);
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
    auto store = testing::storeAtATrialStart(path, o, c);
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
    EXPECT_THROW(store->endTrial({"timed_out", 0, "", "", std::nullopt}),
                 DatabaseError);  // still failed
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

TEST(CrashSafety, ADiskThatFillsAtTheTrialsEndStillMarksTheTrial) {
  // The batch that fails holds the trial's last samples and its end: the writer had already
  // left the trial, yet the failure must mark it (before, the session was marked failed and
  // the trial left 'running', and the next open said "recovered 0 sessions").
  const std::string path = testing::tempDb("full_at_end");
  {
    auto store = openTrialStore(path);
    store->beginSession(testing::sessionInfo());
    store->endSession("completed");
  }
  long long pages = 0;
  {
    RawDb db(path);
    pages = db.integer("PRAGMA page_count");
  }
  StoreOptions o;
  o.max_page_count = pages + 12;  // room for a session and a trial row, not for 3000 samples
  std::string error;
  {
    auto store = openTrialStore(path, o);
    store->beginSession(testing::sessionInfo("S02"));
    const sim::TrialConfig c = testing::ballTorqueConfig(60);
    store->beginTrial(testing::trialInfo(c));
    try {
      testing::runModel(c, *store, 3000);  // queued in a few ms: one batch with the end
      store->endTrial({"timed_out", 3.0, "", "", std::nullopt});
      store->endSession("completed");
    } catch (const DatabaseError& e) {
      error = e.what();
    }
  }
  ASSERT_FALSE(error.empty()) << "the size limit was never reached";
  std::vector<std::string> notices;
  StoreOptions reopen;
  reopen.notice = [&](const std::string& n) { notices.push_back(n); };
  openTrialStore(path, reopen).reset();
  for (const std::string& n : notices) {
    EXPECT_EQ(n.find("recovered 0 sessions"), std::string::npos) << n;
  }
  RawDb db(path);
  EXPECT_EQ(db.text("SELECT status FROM sessions WHERE session_id = 2"), "failed");
  EXPECT_EQ(db.text("SELECT status FROM trials"), "interrupted");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
