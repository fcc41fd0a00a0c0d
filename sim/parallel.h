#pragma once
// Items 0 .. n-1 shared among up to `threads` threads (this one included), handed out one at a
// time from an atomic counter. Each item writes only its own results, so what a run computes
// does not depend on which thread took which item.

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace balance::sim {

template <typename F>
void parallelFor(int n, int threads, const F& item) {
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < n; i = next++) item(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, std::min(threads, n)); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace balance::sim
