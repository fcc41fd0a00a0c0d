#include "app/cli_util.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace balance::app {

double parseNumber(std::string_view text, std::string_view arg) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == nullptr || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(arg, "'" + s + "' is not a finite number");
  }
  return v;
}

unsigned long long parseCount(std::string_view text, std::string_view arg) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || end == nullptr || *end != '\0' || errno == ERANGE) {
    throw UsageError(arg, "'" + s + "' is not a non-negative integer");
  }
  return v;
}

std::vector<std::pair<std::string, double>> parseAssignments(const std::vector<std::string>& items,
                                                             std::string_view arg) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& item : items) {
    std::size_t start = 0;
    while (start <= item.size()) {
      const std::size_t comma = item.find(',', start);
      const std::string part =
          item.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      start = comma == std::string::npos ? item.size() + 1 : comma + 1;
      if (part.empty()) continue;
      const std::size_t eq = part.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw UsageError(arg, "'" + part + "' is not of the form name=value");
      }
      out.emplace_back(part.substr(0, eq), parseNumber(part.substr(eq + 1), arg));
    }
  }
  return out;
}

}  // namespace balance::app
