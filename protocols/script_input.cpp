#include "protocols/script_input.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "protocols/diagnostics.h"
#include "protocols/text_file.h"

namespace balance::protocols {

namespace {

constexpr double kTimeTolerance = 1e-9;  // s

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  // The whole text: a NUL byte inside it would end it for strtod.
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

}  // namespace

InputScript InputScript::parse(std::string_view text, const std::string& path) {
  text = withoutByteOrderMark(text);
  InputScript s;
  std::vector<Diagnostic> errors;
  bool header = false;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::string_view raw =
        text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    start = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    const std::string a = trim(line.substr(0, comma == std::string::npos ? line.size() : comma));
    const std::string b = comma == std::string::npos ? "" : trim(line.substr(comma + 1));
    if (!header) {
      if (a != "t" || b != "u") {
        errors.push_back(
            {{line_no, 1}, "the first line must be the header 't,u' (t in s, u in [-1, 1])"});
        break;
      }
      header = true;
      continue;
    }
    double t = 0, u = 0;
    if (comma == std::string::npos || b.find(',') != std::string::npos) {
      errors.push_back({{line_no, 1}, "expected two values 't,u'"});
      continue;
    }
    if (!number(a, t) || t < 0) {
      errors.push_back({{line_no, 1}, "t = '" + a + "' is not a time >= 0 s"});
      continue;
    }
    if (!number(b, u) || u < -1 || u > 1) {
      errors.push_back(
          {{line_no, static_cast<int>(comma) + 2}, "u = '" + b + "' is not a number in [-1, 1]"});
      continue;
    }
    if (!s.t_.empty() && !(t > s.t_.back())) {
      errors.push_back(
          {{line_no, 1},
           "t must increase strictly (previous sample at " + std::to_string(s.t_.back()) + " s)"});
      continue;
    }
    s.t_.push_back(t);
    s.u_.push_back(u);
  }
  if (errors.empty() && !header)
    errors.push_back({{}, "empty script: expected the header 't,u' and samples"});
  if (errors.empty() && s.t_.empty()) errors.push_back({{}, "the script has no samples"});
  if (!errors.empty()) throw InputError(path, errors);
  return s;
}

InputScript InputScript::load(const std::string& path) {
  const TextFile f = readTextFile(path, kMaxScriptBytes, "input script");
  if (!f.problem.empty()) throw InputError(path, {{{}, f.problem}});
  return parse(f.text, path);
}

std::optional<InputScript::Response> InputScript::firstResponse() const {
  for (std::size_t i = 0; i < t_.size(); ++i) {
    if (std::abs(u_[i]) >= 0.5) return Response{t_[i], u_[i] < 0 ? -1 : 1};
  }
  return std::nullopt;
}

double InputScript::at(double t) const {
  // The first sample later than t (beyond the tolerance); the one before it holds.
  const auto it = std::upper_bound(t_.begin(), t_.end(), t + kTimeTolerance);
  if (it == t_.begin()) return 0.0;
  return u_[static_cast<std::size_t>(it - t_.begin()) - 1];
}

}  // namespace balance::protocols
