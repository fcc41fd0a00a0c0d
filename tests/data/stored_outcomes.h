#pragma once
// What a stored session came to, as values a test compares in one assertion each: the status
// of every session and the outcome of every trial, in order (data/trial_reader.h).

#include <string>
#include <vector>

#include "data/trial_reader.h"

namespace balance::testing {

inline std::vector<std::string> statusesOf(const std::vector<data::SessionRecord>& sessions) {
  std::vector<std::string> out;
  for (const auto& s : sessions) out.push_back(s.status);
  return out;
}

// "" for a trial with no outcome (still running, or unfinished).
inline std::vector<std::string> outcomesOf(const std::vector<data::TrialRecord>& trials) {
  std::vector<std::string> out;
  for (const auto& t : trials) out.push_back(t.outcome.value_or(""));
  return out;
}

}  // namespace balance::testing
