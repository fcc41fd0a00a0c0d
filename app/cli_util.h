#pragma once
// Small helpers shared by the subcommands: strict number parsing, "a=1,b=2" lists, and the
// usage error that ends a command with exit code 2 and a one-line message.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/spec_error.h"

namespace balance::app {

// Bad command-line input: printed as "balancelab <cmd>: <arg>: <message>", exit code 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(std::string_view arg, const std::string& message)
      : std::runtime_error(std::string(arg) + ": " + message) {}
};

inline constexpr int kExitUsage = 2;  // bad arguments or an invalid protocol
inline constexpr int kExitData = 3;   // a database that cannot be used

// A finite decimal number, the whole text. Throws UsageError naming `arg`.
double parseNumber(std::string_view text, std::string_view arg);
// A non-negative integer, the whole text.
unsigned long long parseCount(std::string_view text, std::string_view arg);
// "a=1,b=2.5" (also repeated options joined). Throws UsageError naming `arg`.
std::vector<std::pair<std::string, double>> parseAssignments(const std::vector<std::string>& items,
                                                             std::string_view arg);

// f() with a sim::SpecError (a model, plant, gain or kernel that cannot be) turned into the
// UsageError of the option `arg` that gave it.
template <typename F>
auto named(std::string_view arg, F&& f) {
  try {
    return f();
  } catch (const sim::SpecError& e) {
    throw UsageError(arg, e.what());
  }
}

}  // namespace balance::app
