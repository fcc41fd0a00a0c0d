#pragma once
// The last few seconds of named signals, decimated, for the console's live plots.

#include <string>
#include <vector>

namespace balance::ui {

class LiveSeries {
 public:
  // `names`: one per channel; keeps `capacity` points, one every `every`-th push.
  LiveSeries(std::vector<std::string> names, int capacity = 1000, int every = 10);

  void push(const double* values);  // one value per channel
  void clear();

  int channels() const { return static_cast<int>(names_.size()); }
  const std::string& name(int c) const { return names_[static_cast<std::size_t>(c)]; }
  // Channel c's points, oldest first (copied into `out`).
  void points(int c, std::vector<float>& out) const;
  int size() const { return count_; }
  int every() const { return every_; }

 private:
  std::vector<std::string> names_;
  int capacity_, every_;
  std::vector<float> ring_;  // capacity x channels
  int head_ = 0, count_ = 0, phase_ = 0;
};

}  // namespace balance::ui
