#include "protocols/toml_json.h"

#include <sstream>

namespace balance::protocols {

nlohmann::ordered_json tomlToJson(const toml::node& node) {
  if (const auto* t = node.as_table()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (auto&& [k, v] : *t) j[std::string(k.str())] = tomlToJson(v);
    return j;
  }
  if (const auto* a = node.as_array()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& v : *a) j.push_back(tomlToJson(v));
    return j;
  }
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* b = node.as_boolean()) return b->get();
  std::ostringstream o;
  node.visit([&](const auto& n) { o << n; });
  return o.str();
}

}  // namespace balance::protocols
