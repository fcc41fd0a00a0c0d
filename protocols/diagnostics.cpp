#include "protocols/diagnostics.h"

#include <algorithm>
#include <tuple>

namespace balance::protocols {

namespace {

// A message quoting a huge value (a 1 MB string in a protocol) is cut to what a terminal
// shows; the position still says where the value is.
constexpr std::size_t kMessageMax = 1000;

std::string cut(const std::string& message) {
  if (message.size() <= kMessageMax) return message;
  return message.substr(0, kMessageMax) + "... (" + std::to_string(message.size()) + " characters)";
}

}  // namespace

std::string formatDiagnostic(const std::string& file, const Diagnostic& d) {
  if (d.pos.line <= 0) return file + ": " + cut(d.message);
  return file + ":" + std::to_string(d.pos.line) + ":" + std::to_string(d.pos.column) + ": " +
         cut(d.message);
}

std::vector<Diagnostic> sortedUnique(std::vector<Diagnostic> ds) {
  const auto key = [](const Diagnostic& d) {
    return std::tie(d.pos.line, d.pos.column, d.message);
  };
  std::stable_sort(ds.begin(), ds.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
  ds.erase(std::unique(ds.begin(), ds.end(),
                       [&](const Diagnostic& a, const Diagnostic& b) { return key(a) == key(b); }),
           ds.end());
  return ds;
}

namespace {

std::string joinAll(const std::string& file, const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += (s.empty() ? "" : "\n") + formatDiagnostic(file, d);
  return s;
}

}  // namespace

InputError::InputError(std::string file, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinAll(file, diagnostics)),
      file_(std::move(file)),
      diagnostics_(std::move(diagnostics)) {}

}  // namespace balance::protocols
