// The trial database's speed: what the writer thread sustains (samples/s; the goal is at
// least 100x the 1 kHz of a trial), and what sample() costs the real-time producer. The
// machine is shared and noisy, so each figure has a baseline in the same process:
//   BM_RawSqliteInsert   the same rows through one prepared statement, committed every
//                        1000 rows, on the caller's thread (what SQLite alone does)
//   BM_VectorPush        copying a StepRecord into a reserved vector (the least a producer
//                        can do with a sample)
// Files go to $BALANCE_BENCH_DIR or the current directory (a real disk, not tmpfs).
// Run: build/<dir>/tests/bench/data_bench

#include <benchmark/benchmark.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "data/trial_store.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::data {
namespace {

std::string benchPath(const std::string& name) {
  const char* dir = std::getenv("BALANCE_BENCH_DIR");
  const std::string p =
      std::string(dir != nullptr ? dir : ".") + "/balancelab_bench_" + name + ".db";
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::filesystem::remove(p + s);
  return p;
}

// A realistic record: the ball-beam's four states and their perceived copies.
std::vector<sim::StepRecord> records(long n) {
  sim::SimulationSpec spec;
  spec.actuation = sim::Actuation::Effort;
  spec.visual_delay = 0.04;
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  spec.initial = sim::State::Zero(4);
  spec.initial[0] = 1e-3;
  sim::Simulation s(plant, spec);
  std::vector<sim::StepRecord> out;
  out.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) out.push_back(s.step(0.01 * std::sin(0.01 * k)));
  return out;
}

protocols::TrialInfo trial() {
  protocols::TrialInfo t;
  t.index = 1;
  t.block = 1;
  t.config.plant = sim::PlantKind::BallBeam;
  t.config.actuation = sim::Actuation::Effort;
  t.config.model_subject = false;
  return t;
}

protocols::SessionInfo session() {
  protocols::SessionInfo s;
  s.study = "bench";
  s.subject = "B01";
  return s;
}

constexpr long kSamples = 200000;

// Samples per second through the store: enqueue (waiting when the queue is full) and flush.
void writerThroughput(benchmark::State& st, bool synchronous_full) {
  const auto recs = records(kSamples);
  for (auto _ : st) {
    st.PauseTiming();
    StoreOptions o;
    o.block_when_full = true;
    o.synchronous_full = synchronous_full;
    auto store = openTrialStore(benchPath("writer"), o);
    store->beginSession(session());
    store->beginTrial(trial());
    st.ResumeTiming();
    for (const auto& r : recs) store->sample(r);
    store->flush();
    st.PauseTiming();
    store.reset();
    st.ResumeTiming();
  }
  st.SetItemsProcessed(st.iterations() * kSamples);
  st.counters["x_1kHz"] = benchmark::Counter(
      static_cast<double>(st.iterations() * kSamples) / 1000.0, benchmark::Counter::kIsRate);
}
void BM_WriterThroughput(benchmark::State& st) {
  writerThroughput(st, false);
}
void BM_WriterThroughputSyncFull(benchmark::State& st) {
  writerThroughput(st, true);
}
BENCHMARK(BM_WriterThroughput)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_WriterThroughputSyncFull)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// Baseline: the same rows straight into SQLite on this thread.
void BM_RawSqliteInsert(benchmark::State& st) {
  const auto recs = records(kSamples);
  for (auto _ : st) {
    st.PauseTiming();
    sqlite3* db = nullptr;
    sqlite3_open(benchPath("raw").c_str(), &db);
    sqlite3_exec(db,
                 "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; CREATE TABLE s (trial "
                 "INTEGER, step INTEGER, t, input, mv_cmd, mv, a, b, c, d, e, f, g, h, PRIMARY "
                 "KEY (trial, step)) WITHOUT ROWID",
                 nullptr, nullptr, nullptr);
    sqlite3_stmt* q = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO s VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", -1,
                       &q, nullptr);
    st.ResumeTiming();
    sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
    long n = 0;
    for (const auto& r : recs) {
      sqlite3_bind_int64(q, 1, r.step);
      sqlite3_bind_double(q, 2, r.t);
      sqlite3_bind_double(q, 3, r.input);
      sqlite3_bind_double(q, 4, r.mv_cmd);
      sqlite3_bind_double(q, 5, r.mv);
      for (int i = 0; i < 4; ++i) {
        sqlite3_bind_double(q, 6 + i, r.state[i]);
        sqlite3_bind_double(q, 10 + i, r.displayed[i]);
      }
      sqlite3_step(q);
      sqlite3_reset(q);
      if (++n % 1000 == 0) {
        sqlite3_exec(db, "COMMIT; BEGIN", nullptr, nullptr, nullptr);
      }
    }
    sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
    st.PauseTiming();
    sqlite3_finalize(q);
    sqlite3_close(db);
    st.ResumeTiming();
  }
  st.SetItemsProcessed(st.iterations() * kSamples);
}
BENCHMARK(BM_RawSqliteInsert)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The producer's cost per sample(): bursts of 1000 (a second of a 1 kHz trial) into a queue
// with room, the writer draining in the background.
void BM_ProducerSample(benchmark::State& st) {
  const auto recs = records(1000);
  auto store = openTrialStore(benchPath("producer"));
  store->beginSession(session());
  store->beginTrial(trial());
  std::int64_t step = 0;
  for (auto _ : st) {
    for (const auto& r : recs) {
      sim::StepRecord copy = r;
      copy.step = step++;
      store->sample(copy);
    }
    st.PauseTiming();
    store->flush();
    st.ResumeTiming();
  }
  if (store->stats().samples_dropped != 0) st.SkipWithError("samples were dropped");
  st.SetItemsProcessed(st.iterations() * 1000);
}
BENCHMARK(BM_ProducerSample)->Unit(benchmark::kMicrosecond);

// Baseline: the copy alone (the producer above also copies, then enqueues).
void BM_VectorPush(benchmark::State& st) {
  const auto recs = records(1000);
  std::vector<sim::StepRecord> sink;
  sink.reserve(1000);
  std::int64_t step = 0;
  for (auto _ : st) {
    sink.clear();
    for (const auto& r : recs) {
      sim::StepRecord copy = r;
      copy.step = step++;
      sink.push_back(copy);
    }
    benchmark::DoNotOptimize(sink.data());
  }
  st.SetItemsProcessed(st.iterations() * 1000);
}
BENCHMARK(BM_VectorPush)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace balance::data

BENCHMARK_MAIN();
