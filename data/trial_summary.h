#pragma once
// Per-trial summary statistics of the logged samples (trials.csv): the root mean square of
// each state component, and the mean and sample standard deviation (n - 1 in the
// denominator, as pandas' std() and R's sd()) of the input and of the applied mv.
// Accumulated in one pass (Welford's update for mean and variance).

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "data/trial_reader.h"

namespace balance::data {

class RunningMoments {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
  }
  std::int64_t count() const { return n_; }
  std::optional<double> mean() const { return n_ > 0 ? std::optional(mean_) : std::nullopt; }
  std::optional<double> sd() const {
    return n_ > 1 ? std::optional(std::sqrt(m2_ / static_cast<double>(n_ - 1))) : std::nullopt;
  }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0, m2_ = 0;
};

struct TrialSummary {
  std::int64_t samples = 0;
  std::array<double, 6> sum_squares{};  // kStateColumns order
  std::array<std::int64_t, 6> present{};
  RunningMoments input, mv;

  void add(const StoredSample& s) {
    ++samples;
    for (int c = 0; c < 6; ++c) {
      if (!s.has_state[c]) continue;
      sum_squares[c] += s.state[c] * s.state[c];
      ++present[c];
    }
    input.add(s.input);
    mv.add(s.mv);
  }
  // sqrt(mean of x^2) of state column c; none if the plant lacks it or nothing was logged.
  std::optional<double> rms(int c) const {
    if (present[c] == 0) return std::nullopt;
    return std::sqrt(sum_squares[c] / static_cast<double>(present[c]));
  }
};

}  // namespace balance::data
