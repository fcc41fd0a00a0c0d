#pragma once
// The console's stability-chart panel's computation (issue 12): after each trial, the
// subject's law is identified from what the trial logged (sim/analysis/identify.h: the
// displayed state and the subject's output) and placed on the stability chart of the
// trial's condition at the fitted delay (identify_chart.h), on a thread of its own. The
// loop hands a finished trial over (a move) and reads the newest view (a copy under a lock,
// once per change): no frame waits for an identification.
//
// CaptureSink sits between the session and the store: it forwards everything and keeps the
// current trial's displayed states and outputs (a push per physics step) for the worker.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "protocols/trial_sink.h"
#include "ui/console_model.h"

namespace balance::lab {

// One finished trial, as the worker identifies it.
struct CapturedTrial {
  int index = 0;          // 1-based in the session
  std::string condition;  // block and condition: the chart's points are per condition
  sim::TrialConfig config;
  int width = 0;                  // state size
  std::vector<double> displayed;  // steps x width, row-major
  std::vector<double> output;     // the subject's output per step (mv units)
  double fall_time = -1;          // s; < 0: did not fall
};

struct IdentifyWorkerOptions {
  int bootstrap = 40;              // replicates for the points' 95 % regions
  std::vector<std::string> gains;  // the gains fitted (empty: every primary gain, as analyze)
  int chart_points = 40;           // grid points per axis
  std::uint64_t seed = 1;          // + the trial's index: each trial's bootstrap seed
};

class IdentifyWorker {
 public:
  explicit IdentifyWorker(IdentifyWorkerOptions o = {});
  ~IdentifyWorker();  // finishes the trial in hand, drops the queue, joins
  IdentifyWorker(const IdentifyWorker&) = delete;
  IdentifyWorker& operator=(const IdentifyWorker&) = delete;

  void submit(CapturedTrial t);
  // Copies the view into `out` if it changed since `generation` (updated); false otherwise.
  bool latest(ui::StabilityChartView& out, std::uint64_t& generation) const;
  // Blocks until every submitted trial is done (tests).
  void wait() const;
  // While a trial runs the worker gives way: it stops at its next checkpoint (before each
  // phase of the point estimate, each bootstrap replicate and each chart row, one fit of work
  // apart at the most) and goes on when the
  // trial has ended, so the identification takes only the rests between trials and never
  // competes with a running trial's frames (issue 12). Called by CaptureSink.
  void trialRunning(bool running);
  // Whether the worker is stopped at a checkpoint now, giving way to a trial (tests).
  bool givingWay() const;
  // Whether the worker has taken a trial from its queue and not finished it (tests).
  bool busy() const;

 private:
  void run();
  void identifyOne(const CapturedTrial& t);
  void publish(const ui::StabilityChartView& v);
  void checkpoint() const;  // blocks while a trial runs (and the worker is not stopping)

  IdentifyWorkerOptions opt_;
  mutable std::mutex m_;
  mutable std::condition_variable cv_;
  std::deque<CapturedTrial> queue_;
  bool busy_ = false, stop_ = false;
  bool trial_running_ = false;
  mutable bool giving_way_ = false;
  ui::StabilityChartView view_;
  std::uint64_t generation_ = 0;
  // The worker thread's own: every condition's points so far.
  std::vector<std::pair<std::string, std::vector<ui::ChartPointView>>> points_;
  std::thread thread_;
};

class CaptureSink final : public protocols::TrialSink {
 public:
  CaptureSink(protocols::TrialSink& inner, IdentifyWorker& worker)
      : inner_(inner), worker_(worker) {}
  std::int64_t beginSession(const protocols::SessionInfo& s) override {
    return inner_.beginSession(s);
  }
  std::int64_t beginTrial(const protocols::TrialInfo& t) override;
  void sample(const sim::StepRecord& r) override;
  void frame(const protocols::FrameRecord& f) override { inner_.frame(f); }
  void event(const protocols::EventRecord& e) override { inner_.event(e); }
  void endTrial(const protocols::TrialResult& r) override;
  void endSession(const std::string& status) override { inner_.endSession(status); }

 private:
  protocols::TrialSink& inner_;
  IdentifyWorker& worker_;
  CapturedTrial trial_;
  bool capturing_ = false;
};

}  // namespace balance::lab
