#include "lab/realtime/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace balance::lab {

FrameStats::FrameStats(double period_s) : period_s_(period_s) {}

FrameTiming FrameStats::add(std::int64_t present_ns, std::int64_t cpu_ns,
                            std::int64_t core_cpu_ns) {
  FrameTiming f;
  f.index = frames_;
  if (frames_ > 0) {
    f.interval_s = static_cast<double>(present_ns - last_present_) * 1e-9;
    f.dropped = f.interval_s > kDroppedFactor * period_s_;
    intervals_.push_back(static_cast<float>(f.interval_s * 1e3));
    if (f.dropped) ++dropped_;
  }
  cpu_.push_back(static_cast<float>(static_cast<double>(cpu_ns) * 1e-6));
  core_cpu_.push_back(static_cast<float>(static_cast<double>(core_cpu_ns) * 1e-6));
  last_present_ = present_ns;
  ++frames_;
  return f;
}

Distribution distribution(std::vector<float> v) {
  Distribution d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  // Nearest-rank percentiles.
  const auto pct = [&](double p) {
    const auto rank =
        static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
    return static_cast<double>(v[std::clamp<std::size_t>(rank, 1, v.size()) - 1]);
  };
  d.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  d.p50 = pct(50);
  d.p95 = pct(95);
  d.p99 = pct(99);
  d.max = v.back();
  d.min = v.front();
  return d;
}

FrameSummary FrameStats::summary() const {
  FrameSummary s;
  s.frames = frames_;
  s.dropped = dropped_;
  s.period_s = period_s_;
  s.interval_ms = distribution(intervals_);
  s.cpu_ms = distribution(cpu_);
  s.core_cpu_ms = distribution(core_cpu_);
  return s;
}

}  // namespace balance::lab
