#pragma once
// A TOML table as JSON text, for the record: a condition "as the protocol wrote it" is
// stored with every trial (TrialInfo::condition_json). Internal to protocols/ (it exposes
// toml++ types); dates and times become their TOML text.

#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

namespace balance::protocols {

nlohmann::ordered_json tomlToJson(const toml::node& node);

}  // namespace balance::protocols
