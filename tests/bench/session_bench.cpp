// What protocols/ adds to the physics, quoted as ratios against a baseline in the same
// process: one physics step of the bare simulation vs one step driven through a Session (the
// trial's criteria checked after every step, the record handed to a sink that drops it), and
// the cost of loading (parsing and validating) and scheduling the bundled protocols.
// Run: build/<dir>/tests/bench/session_bench

#include <benchmark/benchmark.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "protocols/protocol_parser.h"
#include "protocols/schedule.h"
#include "protocols/session.h"
#include "sim/simulation.h"

namespace balance::protocols {
namespace {

// The session's trials are long enough never to end within a benchmark run.
const std::string kProtocol =
    "[study]\nname = \"bench\"\nversion = \"1\"\n"
    "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\nparams = { l = 1.0 }\n"
    "duration = 3600.0\ncountdown = 0.0\ninitial = { phi = 0.05 }\n"
    "model = { gains = { P = 1.2, D = 0.2 }, reaction_delay = 0.08 }\n"
    "[[blocks]]\nname = \"b\"\nrepetitions = 1000\n";

class NullSink final : public TrialSink {
 public:
  std::int64_t beginSession(const SessionInfo&) override { return 1; }
  std::int64_t beginTrial(const TrialInfo&) override { return 1; }
  void sample(const sim::StepRecord& r) override { benchmark::DoNotOptimize(r.state.data()); }
  void frame(const FrameRecord&) override {}
  void event(const EventRecord&) override {}
  void endTrial(const TrialResult&) override {}
  void endSession(const std::string&) override {}
};

Protocol protocol() {
  return *parseProtocol(kProtocol, "bench.toml").protocol;
}

void BM_BaselineSimulationStep(benchmark::State& st) {
  const Protocol p = protocol();
  const auto r = sim::resolve(trialConfigFor(p.blocks[0].conditions[0].spec, 1, true));
  sim::Simulation s(r.plant, r.spec);
  for (auto _ : st) benchmark::DoNotOptimize(s.stepModel().state.data());
}
BENCHMARK(BM_BaselineSimulationStep);

void BM_SessionStep(benchmark::State& st) {
  const Protocol p = protocol();
  NullSink sink;
  SessionInfo info;
  info.subject = "S01";
  SessionOptions o;
  o.model_subject = true;
  Session s(p, info, sink, o);
  s.begin(0.0);
  for (auto _ : st) benchmark::DoNotOptimize(s.stepModel().state.data());
}
BENCHMARK(BM_SessionStep);

std::string bundled(const std::string& name) {
  std::ifstream f(std::string(BALANCE_SOURCE_DIR) + "/protocols/library/" + name + ".toml");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void BM_LoadProtocol(benchmark::State& st, const std::string& name) {
  const std::string text = bundled(name);
  for (auto _ : st) benchmark::DoNotOptimize(parseProtocol(text, name).protocol.has_value());
}
BENCHMARK_CAPTURE(BM_LoadProtocol, quickstart, std::string("quickstart"));
BENCHMARK_CAPTURE(BM_LoadProtocol, seesaw_ball, std::string("seesaw-ball"));

void BM_Schedule(benchmark::State& st) {
  const Protocol p = *parseProtocol(bundled("seesaw-ball"), "b").protocol;
  std::uint64_t seed = 0;
  for (auto _ : st) benchmark::DoNotOptimize(makeSchedule(p, "S01", ++seed).blocks.size());
}
BENCHMARK(BM_Schedule);

}  // namespace
}  // namespace balance::protocols

BENCHMARK_MAIN();
