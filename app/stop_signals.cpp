#include "app/stop_signals.h"

#include <atomic>
#include <csignal>
#include <iterator>

namespace balance::app {

namespace {

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);  // the first one decides the exit code
}

struct sigaction g_previous[std::size(kStopSignals)];

}  // namespace

void setUpProcessSignals() {
  std::signal(SIGXFSZ, SIG_IGN);
}

StopSignals::StopSignals() {
  g_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i) {
    sigaction(kStopSignals[i], &sa, &g_previous[i]);
    // Started ignoring it (nohup, a background job): keep ignoring it.
    if (g_previous[i].sa_handler == SIG_IGN) sigaction(kStopSignals[i], &g_previous[i], nullptr);
  }
}

StopSignals::~StopSignals() {
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i) {
    sigaction(kStopSignals[i], &g_previous[i], nullptr);
  }
}

bool StopSignals::requested() {
  return g_signal.load() != 0;
}

int StopSignals::exitCode() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

}  // namespace balance::app
