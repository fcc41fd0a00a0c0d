// protocols/README.md's table of trial keys, written from the declaration
// (protocols/trial_key_table.cpp): the type column from the kind, unit, range and choices, the
// meaning column from the key's doc text and its default (a default-constructed TrialSpec).

#include <cmath>
#include <cstdio>

#include "protocols/trial_keys.h"

namespace balance::protocols {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The range as error messages say it; nothing for any finite number.
std::string rangeMarkdown(const KeyRange& r) {
  return std::isinf(r.lo) && std::isinf(r.hi) && !r.nonzero ? "" : rangeText(r);
}

void appendPart(std::string& s, std::string_view part, std::string_view sep = ", ") {
  if (part.empty()) return;
  if (!s.empty()) s += sep;
  s += part;
}

std::string typeColumn(const TrialKey& k) {
  std::string s;
  switch (k.kind) {
    case KeyKind::Number:
      appendPart(s, k.unit == "1" ? "fraction" : k.unit);
      appendPart(s, rangeMarkdown(k.range));
      appendPart(s, k.constraint);
      return s;
    case KeyKind::Choice:
      for (std::string_view c : k.choices) appendPart(s, "`" + std::string(c) + "`");
      return s;
    case KeyKind::Text:
      return std::string(k.forms);
    case KeyKind::NamedNumbers:
      s = "table " + std::string(k.entry);
      appendPart(s, rangeMarkdown(k.range), " ");
      return s;
    case KeyKind::Group:
      return "table";
  }
  return s;
}

// The default, from a TrialSpec nobody has set: "" when the key has none worth showing (a
// default outside the key's range means "unused until set", e.g. success.hold = 0).
std::string defaultOf(const TrialKey& k) {
  TrialSpec fresh;
  if (k.kind == KeyKind::Number) {
    const double v = k.number(fresh);
    if (std::isinf(v)) return "none";
    return inRange(k.range, v) ? num(v) : "";
  }
  if (k.get_text != nullptr) return "`" + k.get_text(fresh) + "`";
  return "";
}

}  // namespace

std::string trialKeysMarkdown() {
  std::string out = "| key | type, unit, range | meaning |\n|---|---|---|\n";
  for (const TrialKey& k : trialKeys()) {
    std::string meaning(k.doc);
    const std::string d = defaultOf(k);
    if (!d.empty()) meaning += " (" + d + ")";
    out += "| `" + std::string(k.path) + "` | " + typeColumn(k) + " | " + meaning + " |\n";
  }
  return out;
}

}  // namespace balance::protocols
