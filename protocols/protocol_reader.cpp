#include "protocols/protocol_reader.h"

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
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

}  // namespace balance::protocols::detail
