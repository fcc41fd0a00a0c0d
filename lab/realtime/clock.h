#pragma once
// The real-time loop's clocks. Wall time is steady_clock in int64 nanoseconds; everything
// that decides from a time takes it as an argument (clock injection), so the loop's pieces
// are tested with scripted times.

#include <cstdint>
#include <functional>

namespace balance::lab {

using NowFn = std::function<std::int64_t()>;

std::int64_t steadyNowNs();
// CPU time used by the calling thread (ns): the loop's own work, excluding sleeps and the
// threads of a software GL rasterizer.
std::int64_t threadCpuNs();
// Sleeps until steady_clock reaches `deadline_ns` (absolute; no drift from repeated waits).
void sleepUntilNs(std::int64_t deadline_ns);

}  // namespace balance::lab
