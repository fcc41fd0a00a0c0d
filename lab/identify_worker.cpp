#include "lab/identify_worker.h"

#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/analysis/identify.h"
#include "sim/analysis/identify_chart.h"
#include "sim/analysis/subject_output.h"
#include "sim/significant.h"
#include "sim/trial_config.h"

namespace balance::lab {

namespace {

std::string fmt(double v) {
  return sim::significant(v, 3);
}

}  // namespace

IdentifyWorker::IdentifyWorker(IdentifyWorkerOptions o) : opt_(o), thread_([this] { run(); }) {}

IdentifyWorker::~IdentifyWorker() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  thread_.join();
}

void IdentifyWorker::submit(CapturedTrial t) {
  {
    std::lock_guard<std::mutex> l(m_);
    view_.status = "identifying trial " + std::to_string(t.index) + " ...";
    ++generation_;
    queue_.push_back(std::move(t));
  }
  cv_.notify_all();
}

bool IdentifyWorker::latest(ui::StabilityChartView& out, std::uint64_t& generation) const {
  std::lock_guard<std::mutex> l(m_);
  if (generation == generation_) return false;
  out = view_;
  generation = generation_;
  return true;
}

void IdentifyWorker::wait() const {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [&] { return queue_.empty() && !busy_; });
}

void IdentifyWorker::trialRunning(bool running) {
  {
    std::lock_guard<std::mutex> l(m_);
    trial_running_ = running;
  }
  cv_.notify_all();
}

void IdentifyWorker::checkpoint() const {
  std::unique_lock<std::mutex> l(m_);
  giving_way_ = trial_running_ && !stop_;
  cv_.wait(l, [&] { return stop_ || !trial_running_; });
  giving_way_ = false;
}

bool IdentifyWorker::givingWay() const {
  std::lock_guard<std::mutex> l(m_);
  return giving_way_;
}

bool IdentifyWorker::busy() const {
  std::lock_guard<std::mutex> l(m_);
  return busy_;
}

void IdentifyWorker::publish(const ui::StabilityChartView& v) {
  std::lock_guard<std::mutex> l(m_);
  view_ = v;
  ++generation_;
}

void IdentifyWorker::run() {
  // Below the loop, but not SCHED_IDLE: an idle-class thread gets no CPU at all while
  // anything else wants it, and a clean-clone test run at load 8 saw the worker's test time
  // out after 600 s. The worker gives way while a trial runs (trialRunning), so its priority
  // matters only between trials; nice 10 measured the same dropped frames as SCHED_IDLE
  // (docs/lab.md "Measured").
  setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
  for (;;) {
    CapturedTrial t;
    {
      std::unique_lock<std::mutex> l(m_);
      cv_.wait(l, [&] { return stop_ || (!queue_.empty() && !trial_running_); });
      if (stop_) return;
      t = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    identifyOne(t);
    {
      std::lock_guard<std::mutex> l(m_);
      busy_ = false;
    }
    cv_.notify_all();
  }
}

void IdentifyWorker::identifyOne(const CapturedTrial& t) {
  ui::StabilityChartView v;
  {
    std::lock_guard<std::mutex> l(m_);
    v = view_;
  }
  const std::string which = "trial " + std::to_string(t.index);
  try {
    const sim::ResolvedTrial r = sim::resolve(t.config);
    sim::TrialSamples s;
    s.plant = r.plant;
    s.spec = r.spec;
    s.device_input = !t.config.model_subject;
    const auto n = static_cast<Eigen::Index>(t.output.size());
    s.perceived =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            t.displayed.data(), n, t.width);
    s.mv_cmd = Eigen::Map<const Eigen::VectorXd>(t.output.data(), n);
    if (t.fall_time >= 0) s.fall_time = t.fall_time;
    sim::IdentifyOptions o;
    o.bootstrap = opt_.bootstrap;
    o.gains = opt_.gains;
    o.seed = opt_.seed + static_cast<std::uint64_t>(t.index);  // logged: the session's seed
    o.threads = 1;
    o.checkpoint = [this] { checkpoint(); };
    const sim::IdentifyResult res = sim::identify(s, o);
    if (res.quality != sim::IdentifyQuality::Ok) {
      v.status = which + ": " + std::string(sim::qualityName(res.quality)) + ": " + res.reason;
      publish(v);
      return;
    }
    if (res.gains.size() < 2) {
      v.status = which + ": one gain identified; the chart needs two";
      publish(v);
      return;
    }
    auto it = std::find_if(points_.begin(), points_.end(),
                           [&](const auto& p) { return p.first == t.condition; });
    if (it == points_.end()) it = points_.insert(points_.end(), {t.condition, {}});
    const auto& gx = res.gains[0];
    const auto& gy = res.gains[1];
    it->second.push_back({t.index, gx.value, gy.value, gx.ci.lo, gx.ci.hi, gy.ci.lo, gy.ci.hi});
    // The chart spans the newest point +-100 % of each gain, widened to hold every point
    // of the condition and its region.
    double xl = gx.value - std::max(std::abs(gx.value), 1e-9);
    double xh = gx.value + std::max(std::abs(gx.value), 1e-9);
    double yl = gy.value - std::max(std::abs(gy.value), 1e-9);
    double yh = gy.value + std::max(std::abs(gy.value), 1e-9);
    for (const ui::ChartPointView& p : it->second) {
      for (const double x : {p.x, p.x_lo, p.x_hi}) {
        if (std::isfinite(x)) xl = std::min(xl, x), xh = std::max(xh, x);
      }
      for (const double y : {p.y, p.y_lo, p.y_hi}) {
        if (std::isfinite(y)) yl = std::min(yl, y), yh = std::max(yh, y);
      }
    }
    const sim::IdentifiedLoop loop = sim::IdentifiedLoop::of(s, res);
    const sim::ChartResult chart = sim::identifiedChart(
        loop, res, 0, 1, xl, xh, yl, yh, opt_.chart_points, 1, [this] { checkpoint(); });
    v.title = t.condition + ": " + which + ", tau_s " + fmt(res.tau_s) + " s";
    v.status = "";
    v.x_label = gx.name + " [" + gx.unit + "]";
    v.y_label = gy.name + " [" + gy.unit + "]";
    v.x_lo = xl, v.x_hi = xh, v.y_lo = yl, v.y_hi = yh;
    v.nx = chart.x_n, v.ny = chart.y_n;
    v.unstable.clear();
    for (const sim::ChartCell& c : chart.cells) v.unstable.push_back(c.unstable);
    v.points = it->second;
    publish(v);
  } catch (const std::exception& e) {
    v.status = which + ": not identified (" + e.what() + ")";
    publish(v);
  }
}

std::int64_t CaptureSink::beginTrial(const protocols::TrialInfo& t) {
  trial_ = {};
  trial_.index = t.index;
  trial_.condition = t.block_name + (t.condition_name.empty() ? "" : " / " + t.condition_name);
  trial_.config = t.config;
  // Reserved here, so that the loop's thread does not reallocate while the trial runs (up to
  // 20 min of steps; longer trials grow past it).
  const double steps = std::min(t.config.duration / t.config.dt, 1.2e6);
  if (steps > 0) {
    trial_.output.reserve(static_cast<std::size_t>(steps));
    trial_.displayed.reserve(static_cast<std::size_t>(steps) * sim::kMaxState);
  }
  capturing_ = true;
  worker_.trialRunning(true);
  return inner_.beginTrial(t);
}

void CaptureSink::sample(const sim::StepRecord& r) {
  inner_.sample(r);
  if (!capturing_) return;
  trial_.width = static_cast<int>(r.displayed.size());
  trial_.displayed.insert(trial_.displayed.end(), r.displayed.data(),
                          r.displayed.data() + r.displayed.size());
  trial_.output.push_back(sim::subjectOutput(trial_.config, r.input, r.mv_cmd));
}

void CaptureSink::endTrial(const protocols::TrialResult& r) {
  inner_.endTrial(r);
  if (!capturing_) return;
  capturing_ = false;
  if (r.outcome == "fell") trial_.fall_time = r.survival_s;
  if (r.outcome != "aborted") worker_.submit(std::move(trial_));
  worker_.trialRunning(false);
}

}  // namespace balance::lab
