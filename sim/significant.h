#pragma once
// A number as printf's %.Ng writes it, `digits` significant digits: for the messages and
// summaries people read (a file that must read back the same double uses data::formatNumber's
// shortest round-trip form instead).

#include <cstdio>
#include <string>

namespace balance::sim {

inline std::string significant(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace balance::sim
