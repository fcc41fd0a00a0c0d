#include "protocols/protocol_reader.h"

#include "sim/enum_names.h"

namespace balance::protocols::detail {

bool followsFromRefusedValue(const std::string& path, const Origins& origins) {
  for (const auto& [p, o] : origins) {
    if (!o.bad) continue;
    if (p == path) return true;
    if (p.rfind("success.", 0) == 0 && path.rfind("success.", 0) == 0) return true;
    // An unusable plant (or model code) makes every check against the plant meaningless.
    if (p == "plant" || p == "model_code") {
      for (const char* dependent : {"plant", "actuation", "params", "initial", "model.gains",
                                    "model.thresholds", "success.within"}) {
        if (path.rfind(dependent, 0) == 0) return true;
      }
    }
  }
  return false;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string typeName(const toml::node& n) {
  // In toml::node_type's order (none never reaches here: a node always has a type).
  static constexpr std::string_view kNames[] = {
      "nothing",  "a table",   "an array",    "a string",    "an integer",
      "a number", "a boolean", "a date/time", "a date/time", "a date/time"};
  return std::string(sim::enumName(n.type(), kNames));
}

}  // namespace balance::protocols::detail
