#include "ui/panels/live_series.h"

#include <algorithm>

namespace balance::ui {

LiveSeries::LiveSeries(std::vector<std::string> names, int capacity, int every)
    : names_(std::move(names)),
      capacity_(std::max(2, capacity)),
      every_(std::max(1, every)),
      ring_(static_cast<std::size_t>(capacity_) * names_.size()) {}

void LiveSeries::push(const double* values) {
  if (phase_++ % every_ != 0) return;
  const std::size_t n = names_.size();
  for (std::size_t c = 0; c < n; ++c) {
    ring_[static_cast<std::size_t>(head_) * n + c] = static_cast<float>(values[c]);
  }
  head_ = (head_ + 1) % capacity_;
  count_ = std::min(count_ + 1, capacity_);
}

void LiveSeries::clear() {
  head_ = count_ = phase_ = 0;
}

void LiveSeries::points(int c, std::vector<float>& out) const {
  out.resize(static_cast<std::size_t>(count_));
  const std::size_t n = names_.size();
  const int start = (head_ - count_ + capacity_) % capacity_;
  for (int i = 0; i < count_; ++i) {
    out[static_cast<std::size_t>(i)] =
        ring_[static_cast<std::size_t>((start + i) % capacity_) * n + static_cast<std::size_t>(c)];
  }
}

}  // namespace balance::ui
