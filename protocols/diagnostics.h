#pragma once
// Problems found in an input file (protocol, input script), each with where it is:
// printed as "file:line:column: message", the form compilers use, so editors jump to it.
// Validation collects every problem it can find before reporting (a syntax error stops the
// TOML parser itself, so that one comes alone).

#include <stdexcept>
#include <string>
#include <vector>

namespace balance::protocols {

// A position in a file: 1-based line and column; 0 when unknown (the whole file).
struct SourcePos {
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  SourcePos pos;
  std::string message;  // one line, says what is wrong and what would be accepted
};

// "file:line:column: message" (or "file: message" without a position).
std::string formatDiagnostic(const std::string& file, const Diagnostic& d);

// Sorted by position, duplicates (same position and message) removed.
std::vector<Diagnostic> sortedUnique(std::vector<Diagnostic> ds);

// Thrown by the loaders when a file has problems; what() is every problem, one per line.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::vector<Diagnostic> diagnostics);
  const std::string& file() const { return file_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace balance::protocols
