#include "app/cli_util.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace balance::app {

namespace {

constexpr std::size_t kQuotedMax = 60;     // characters of a value shown in a message
constexpr std::size_t kMessageMax = 2000;  // characters of a whole message

}  // namespace

std::string quoteCut(std::string_view value) {
  if (value.size() <= kQuotedMax) return "'" + std::string(value) + "'";
  return "'" + std::string(value.substr(0, kQuotedMax)) + "...' (" + std::to_string(value.size()) +
         " characters)";
}

std::string cutMessage(std::string_view message) {
  if (message.size() <= kMessageMax) return std::string(message);
  return std::string(message.substr(0, kMessageMax)) + "... (" + std::to_string(message.size()) +
         " characters)";
}

std::optional<std::string> subjectCodeProblem(const std::string& code) {
  const bool ok =
      !code.empty() && code.size() <= 32 && std::all_of(code.begin(), code.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
  if (ok) return std::nullopt;
  return quoteCut(code) +
         " is not a subject code: 1-32 letters, digits, _ or - "
         "(a pseudonymous code such as S01, never a name)";
}

double parseNumber(std::string_view text, std::string_view arg) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == nullptr || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(arg, quoteCut(s) + " is not a finite number");
  }
  return v;
}

unsigned long long parseCount(std::string_view text, std::string_view arg) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || end == nullptr || *end != '\0' || errno == ERANGE) {
    throw UsageError(arg, quoteCut(s) + " is not a non-negative integer");
  }
  return v;
}

std::vector<std::string> splitAtCommas(std::string_view text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    parts.emplace_back(text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    start = comma == std::string_view::npos ? text.size() + 1 : comma + 1;
  }
  return parts;
}

std::vector<std::pair<std::string, double>> parseAssignments(const std::vector<std::string>& items,
                                                             std::string_view arg) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& item : items) {
    for (const std::string& part : splitAtCommas(item)) {
      if (part.empty()) continue;
      const std::size_t eq = part.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw UsageError(arg, quoteCut(part) + " is not of the form name=value");
      }
      out.emplace_back(part.substr(0, eq), parseNumber(part.substr(eq + 1), arg));
    }
  }
  return out;
}

}  // namespace balance::app
