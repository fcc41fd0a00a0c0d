#pragma once
// Small helpers shared by the subcommands: strict number parsing, "a=1,b=2" lists, the
// subject-code rule, quoting a value in a message, and the usage error that ends a command
// with exit code 2 and a one-line message.

#include <optional>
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
  // A message that names its place itself ("file:3:7: ...", as a compiler would).
  explicit UsageError(const std::string& whole) : std::runtime_error(whole) {}
};

inline constexpr int kExitUsage = 2;  // bad arguments or an invalid protocol
inline constexpr int kExitData = 3;   // a database that cannot be used

// 'value' for a message; a long value is cut: 'abcdefgh...' (100000 characters).
std::string quoteCut(std::string_view value);
// A message cut to a length a terminal can show (a safety net for values quoted in full).
std::string cutMessage(std::string_view message);

// Why `code` is not a subject code, or nothing if it is one. One rule for every command that
// stores a subject (run, simulate --db, the set-up screen): 1-32 letters, digits, _ or -,
// a pseudonymous code such as S01, never a name.
std::optional<std::string> subjectCodeProblem(const std::string& code);

// A finite decimal number, the whole text. Throws UsageError naming `arg`.
double parseNumber(std::string_view text, std::string_view arg);
// A non-negative integer, the whole text.
unsigned long long parseCount(std::string_view text, std::string_view arg);
// The items between commas, empty ones too: "a,,b" -> a, "", b; "" -> one empty item.
std::vector<std::string> splitAtCommas(std::string_view text);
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
