#pragma once
// The one exception type of sim/: a trial description that cannot be simulated (unknown
// name, value out of range). Thrown while a simulation is being set up, never while it runs.
// The message is one line, names the offending item and what would be accepted.

#include <stdexcept>
#include <string>

namespace balance::sim {

class SpecError : public std::invalid_argument {
 public:
  explicit SpecError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace balance::sim
