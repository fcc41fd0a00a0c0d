// The console's stability-chart panel's computation (lab/identify_worker.h): a model subject
// with known gains (the validation's stick case, tests/sim/analysis/identify_cases.h) plays
// trials through CaptureSink, which forwards every call to the store's sink unchanged; the
// worker identifies each trial on its own thread and places the point on the chart of its
// condition. Checked against the truth: the point within 10 % of the true gains (the
// validation table's p95 relative error at 30 s is 6 %), its region around it, the chart's
// cell at the true gains stable (paper 001: P = 1.5, D = 0.22 is inside the stable region
// at a loop delay of 0.08 s), the points kept per condition, a short trial said why.

#include "lab/identify_worker.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "sim/simulation.h"
#include "tests/sim/analysis/identify_cases.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

// The store's side: counts what reaches it.
struct CountingSink final : protocols::TrialSink {
  std::int64_t beginSession(const protocols::SessionInfo&) override { return 1; }
  std::int64_t beginTrial(const protocols::TrialInfo&) override { return ++trials; }
  void sample(const sim::StepRecord&) override { ++samples; }
  void frame(const protocols::FrameRecord&) override {}
  void event(const protocols::EventRecord&) override {}
  void endTrial(const protocols::TrialResult&) override { ++ended; }
  void endSession(const std::string&) override {}
  int trials = 0, ended = 0;
  long samples = 0;
};

// One trial of `c` through the sink, as the session plays it.
void play(protocols::TrialSink& sink, int index, const std::string& block,
          const sim::TrialConfig& c) {
  protocols::TrialInfo info;
  info.index = index;
  info.block_name = block;
  info.config = c;
  sink.beginTrial(info);
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  const long steps = std::lround(c.duration / c.dt);
  for (long k = 0; k < steps; ++k) sink.sample(s.stepModel());
  sink.endTrial({"timed_out", c.duration, "", "", std::nullopt});
}

const ui::ChartPointView* pointOf(const ui::StabilityChartView& v, int trial) {
  for (const auto& p : v.points) {
    if (p.trial == trial) return &p;
  }
  return nullptr;
}

// The worker of both tests, with the stick's 20 s trial (seed 3) played through its sink.
struct StickWorker {
  static IdentifyWorkerOptions options() {
    IdentifyWorkerOptions o;
    o.bootstrap = 10;  // the fewest that give a 95 % interval: cheap under sanitizers
    o.chart_points = 20;
    // The true law has no cart feedback: P and D only, as the validation fits it (with the
    // cart's gains fitted too, their small estimates leave the cart's mode at +0.06 1/s and
    // every cell of the (P, D) chart one root unstable: analyze identify says the same).
    o.gains = {"P", "D"};
    return o;
  }
  StickWorker() : c(sim::testing::stickTrial(20.0)) {
    c.seed = 3;
    play(sink, 1, "stick", c);
  }
  CountingSink store;
  IdentifyWorker worker{options()};
  CaptureSink sink{store, worker};
  sim::TrialConfig c;
};

TEST(IdentifyWorker, PlacesEachTrialsIdentifiedGainsOnItsConditionsChart) {
  StickWorker w;
  CountingSink& store = w.store;
  IdentifyWorker& worker = w.worker;
  CaptureSink& sink = w.sink;
  sim::TrialConfig& c = w.c;
  EXPECT_EQ(store.samples, 20000) << "every step reaches the store";
  EXPECT_EQ(store.ended, 1);
  worker.wait();
  ui::StabilityChartView v;
  std::uint64_t generation = 0;
  ASSERT_TRUE(worker.latest(v, generation));
  EXPECT_FALSE(worker.latest(v, generation)) << "no change, no copy";
  ASSERT_EQ(v.points.size(), 1u) << v.status;
  EXPECT_EQ(v.status, "");
  const ui::ChartPointView& p = v.points[0];
  EXPECT_NEAR(p.x, 1.5, 0.15) << "P [N/rad]";
  EXPECT_NEAR(p.y, 0.22, 0.022) << "D [N s/rad]";
  EXPECT_LT(p.x_lo, p.x);
  EXPECT_GT(p.x_hi, p.x);
  EXPECT_LT(p.y_lo, p.y);
  EXPECT_GT(p.y_hi, p.y);
  EXPECT_NE(v.x_label.find("P ["), std::string::npos);
  ASSERT_EQ(v.nx, 20);
  ASSERT_EQ(v.unstable.size(), 400u);
  // The grid point nearest the truth (the grid includes both ends).
  const auto i = std::lround((1.5 - v.x_lo) / (v.x_hi - v.x_lo) * (v.nx - 1));
  const auto j = std::lround((0.22 - v.y_lo) / (v.y_hi - v.y_lo) * (v.ny - 1));
  EXPECT_EQ(v.unstable[static_cast<std::size_t>(j * v.nx + i)], 0) << "the truth is stable";
  int unstable_cells = 0;
  for (const int u : v.unstable) unstable_cells += u > 0;
  EXPECT_GT(unstable_cells, 0) << "+-100 % of each gain reaches the boundary";

  // A second trial of the condition adds its point; another condition's chart starts anew.
  c.seed = 4;
  play(sink, 2, "stick", c);
  worker.wait();
  ASSERT_TRUE(worker.latest(v, generation));
  EXPECT_EQ(v.points.size(), 2u);
  EXPECT_NE(pointOf(v, 1), nullptr);
  EXPECT_NE(pointOf(v, 2), nullptr);
  c.seed = 5;
  play(sink, 3, "other", c);
  worker.wait();
  ASSERT_TRUE(worker.latest(v, generation));
  ASSERT_EQ(v.points.size(), 1u);
  EXPECT_EQ(v.points[0].trial, 3);

  // Too short to identify (5 s is the least): said, and the chart is kept.
  c.duration = 2.0;
  play(sink, 4, "other", c);
  worker.wait();
  ASSERT_TRUE(worker.latest(v, generation));
  EXPECT_EQ(v.status.rfind("trial 4: too_short", 0), 0u) << v.status;
  EXPECT_EQ(v.points.size(), 1u);
}

// While a trial runs the worker gives way (issue 12: the identification must not compete with
// a running trial's frames): the trial before it is identified only once this one has ended.
TEST(IdentifyWorker, GivesWayWhileATrialRunsAndGoesOnAfterIt) {
  StickWorker w;
  IdentifyWorker& worker = w.worker;
  CaptureSink& sink = w.sink;
  const sim::TrialConfig& c = w.c;
  // The worker takes trial 1 only between trials: wait until it has, or trial 2's start
  // would simply leave trial 1 in the queue (a race this test lost at times before stop 14).
  for (int i = 0; i < 600 && !worker.busy(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(worker.busy()) << "the worker did not take trial 1 within 30 s";
  // Trial 2 starts: the worker stops at its next checkpoint (before the next phase of trial
  // 1's point estimate, or before a bootstrap replicate) and stays there.
  protocols::TrialInfo info;
  info.index = 2;
  info.block_name = "stick";
  info.config = c;
  sink.beginTrial(info);
  for (int i = 0; i < 600 && !worker.givingWay(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(worker.givingWay()) << "the worker did not give way within 30 s";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(worker.givingWay());
  ui::StabilityChartView v;
  std::uint64_t generation = 0;
  ASSERT_TRUE(worker.latest(v, generation));
  EXPECT_EQ(v.status, "identifying trial 1 ...") << "trial 1 finished during trial 2";
  EXPECT_TRUE(v.points.empty());
  // Trial 2 runs and ends: both are identified.
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  for (long k = 0; k < 20000; ++k) sink.sample(s.stepModel());
  sink.endTrial({"timed_out", c.duration, "", "", std::nullopt});
  worker.wait();
  EXPECT_FALSE(worker.givingWay());
  ASSERT_TRUE(worker.latest(v, generation));
  EXPECT_EQ(v.points.size(), 2u) << v.status;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
