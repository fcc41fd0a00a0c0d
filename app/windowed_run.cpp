#include "app/windowed_run.h"

namespace balance::app {

namespace {
const WindowedRun* g_windowed = nullptr;  // set once by main() (and by tests) before parsing
}  // namespace

const WindowedRun* windowedRun() {
  return g_windowed;
}

void useWindowedRun(const WindowedRun* w) {
  g_windowed = w;
}

}  // namespace balance::app
