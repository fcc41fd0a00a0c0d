#pragma once
// The generic half of the protocol parser (protocols/protocol_parser.cpp holds the
// protocol's sections: study, subject, staircase, condition, block): reading TOML tables
// into trial keys with every problem reported at its line and column, unknown keys answered
// with the nearest accepted one, and the bookkeeping (Origins) that keeps a refused value
// from cascading into follow-on errors. Internal to protocols/.

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/diagnostics.h"
#include "protocols/toml_json.h"
#include "protocols/trial_keys.h"
#include "protocols/trial_spec.h"

namespace balance::protocols::detail {

inline SourcePos posOf(const toml::source_region& r) {
  return {static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

// Where a trial value was set: the key (for a wrong name) and the value (for a wrong value),
// and whether it came from the condition itself or from [defaults].
struct Origin {
  SourcePos key;
  SourcePos value;
  bool in_condition = false;  // set by the condition or its block, not by [defaults]
  bool bad = false;           // its value was refused (already reported)
};
using Origins = std::map<std::string, Origin>;

// A problem of the merged trial that only repeats a refused value: the key itself, or the
// success criterion when one of its keys was refused (its mode then lacks what was refused).
bool followsFromRefusedValue(const std::string& path, const Origins& origins);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);

// "a table", "a string", ...: what a value is, for messages.
std::string typeName(const toml::node& n);

class Parser {
 public:
  explicit Parser(std::vector<Diagnostic>& out) : out_(out) {}

  void error(SourcePos p, std::string message) { out_.push_back({p, std::move(message)}); }
  void error(const toml::node& n, std::string message) {
    error(posOf(n.source()), std::move(message));
  }

  // Unknown keys of a table against the accepted ones.
  void checkKeys(const toml::table& t, const std::vector<std::string_view>& accepted,
                 const std::string& where) {
    for (auto&& [k, v] : t) {
      const std::string_view name = k.str();
      if (std::find(accepted.begin(), accepted.end(), name) != accepted.end()) continue;
      unknownKey(posOf(k.source()), std::string(name), accepted, where);
    }
  }

  void unknownKey(SourcePos p, const std::string& name,
                  const std::vector<std::string_view>& accepted, const std::string& where) {
    std::string msg = "unknown key '" + name + "' in " + where;
    std::string_view best;
    std::size_t best_d = 3;
    for (auto a : accepted) {
      const std::size_t d = editDistance(name, a);
      if (d < best_d) {
        best_d = d;
        best = a;
      }
    }
    if (!best.empty()) {
      msg += "; did you mean '" + std::string(best) + "'?";
    } else {
      std::string list;
      for (auto a : accepted) list += (list.empty() ? "" : ", ") + std::string(a);
      msg += "; accepted: " + list;
    }
    error(p, msg);
  }

  std::optional<std::string> getString(const toml::table& t, std::string_view key,
                                       const std::string& where, bool required,
                                       SourcePos table_pos) {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      if (required) error(table_pos, where + " needs " + std::string(key) + " (a string)");
      return std::nullopt;
    }
    if (const auto* s = n->as_string()) return s->get();
    error(*n, std::string(key) + " must be a string, not " + typeName(*n) + " (write " +
                  std::string(key) + " = \"...\")");
    return std::nullopt;
  }

  std::optional<bool> getBool(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* b = n->as_boolean()) return b->get();
    error(*n, std::string(key) + " must be true or false, not " + typeName(*n));
    return std::nullopt;
  }

  std::optional<double> getNumber(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n->as_floating_point()) {
      if (std::isfinite(f->get())) return f->get();
      error(*n, std::string(key) + " must be a finite number");
      return std::nullopt;
    }
    error(*n, std::string(key) + " must be a number, not " + typeName(*n));
    return std::nullopt;
  }

  std::optional<int> getInt(const toml::table& t, std::string_view key, int lo, int hi) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    const auto* i = n->as_integer();
    if (i == nullptr) {
      error(*n, std::string(key) + " must be an integer, not " + typeName(*n));
      return std::nullopt;
    }
    if (i->get() < lo || i->get() > hi) {
      error(*n, std::string(key) + " = " + std::to_string(i->get()) +
                    " is out of range: it must be in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
      return std::nullopt;
    }
    return static_cast<int>(i->get());
  }

  // Applies a table of trial keys onto spec. `prefix` is "" or "input." and so on.
  // `local`: the table belongs to a block or condition (not [defaults]); `condition`: it is
  // a condition's own table, which may also carry its name.
  void applyTrialTable(const toml::table& t, TrialSpec& spec, Origins& origins, bool local,
                       bool condition, const std::string& prefix, const std::string& where) {
    if (prefix == "success." && t.contains("mode")) {
      spec.success = SuccessCriterion{};  // a new criterion replaces the old one whole
      for (auto it = origins.begin(); it != origins.end();) {
        it = it->first.rfind("success.", 0) == 0 ? origins.erase(it) : std::next(it);
      }
    }
    // model_code names plant and actuation; both ways in one table would leave one unused.
    std::vector<std::string> clashes;
    if (prefix.empty() && t.contains("model_code")) {
      for (const char* clash : {"plant", "actuation"}) {
        if (const auto* node = t.get(clash)) {
          error(*node, std::string(clash) +
                           " and model_code in the same table: model_code already names the "
                           "plant and the actuation; keep one of them");
          clashes.emplace_back(clash);
        }
      }
    }
    for (auto&& [k, v] : t) {
      const std::string name(k.str());
      if (prefix.empty() && condition && name == "name") continue;
      const std::string path = prefix + name;
      const TrialKey* key = findTrialKey(path);
      if (key == nullptr) {
        std::vector<std::string_view> accepted;
        for (const auto& tk : trialKeys()) {
          const std::string_view p = tk.path;
          if (p.substr(0, prefix.size()) == prefix &&
              p.find('.', prefix.size()) == std::string_view::npos) {
            accepted.push_back(p.substr(prefix.size()));
          }
        }
        if (prefix.empty() && condition) accepted.push_back("name");
        unknownKey(posOf(k.source()), name, accepted, where);
        continue;
      }
      const Origin origin{posOf(k.source()), posOf(v.source()), local};
      switch (key->kind) {
        case KeyKind::Group: {
          const auto* sub = v.as_table();
          if (sub == nullptr) {
            error(v, path + " must be a table of keys, not " + typeName(v));
            break;
          }
          origins[path] = origin;
          applyTrialTable(*sub, spec, origins, local, false, path + ".", where);
          break;
        }
        case KeyKind::NamedNumbers: {
          const auto* sub = v.as_table();
          if (sub == nullptr) {
            error(v, path + " must be a table of name = number (e.g. " + path + " = { " +
                         std::string(key->example) + " }), not " + typeName(v));
            break;
          }
          if (path == "model.gains") {
            clearNamedTable(spec, path);
            for (auto it = origins.begin(); it != origins.end();) {
              it = it->first.rfind("model.gains.", 0) == 0 ? origins.erase(it) : std::next(it);
            }
            spec.model_declared = true;
          }
          origins[path] = origin;
          for (auto&& [ek, ev] : *sub) {
            const std::string entry = path + "." + std::string(ek.str());
            const auto value = numberOf(ev);
            if (!value) {
              error(ev, entry + " must be a number, not " + typeName(ev));
              continue;
            }
            const std::string problem = setTrialKey(spec, entry, *value);
            if (!problem.empty()) {
              error(ev, problem);
              origins[entry] = Origin{posOf(ek.source()), posOf(ev.source()), local, true};
              continue;
            }
            origins[entry] = Origin{posOf(ek.source()), posOf(ev.source()), local};
          }
          break;
        }
        case KeyKind::Number: {
          const auto value = numberOf(v);
          if (!value) {
            error(v, path + " must be a number" + unitSuffix(key->unit) + ", not " + typeName(v));
            markBad(origins, path, origin);
            break;
          }
          setOrReport(spec, path, *value, v, origins, origin);
          break;
        }
        case KeyKind::Choice:
        case KeyKind::Text: {
          const auto* s = v.as_string();
          if (s == nullptr) {
            error(v, path + " must be a string, not " + typeName(v));
            markBad(origins, path, origin);
            break;
          }
          setOrReport(spec, path, s->get(), v, origins, origin);
          break;
        }
      }
    }
    for (const auto& clash : clashes) origins[clash].bad = true;  // reported above
  }

  // Problems of a merged trial, placed at the key that caused them.
  void reportProblems(const std::vector<KeyProblem>& problems, const Origins& origins,
                      SourcePos fallback, const std::string& context,
                      std::set<std::pair<std::pair<int, int>, std::string>>& reported_defaults) {
    for (const auto& p : problems) {
      if (followsFromRefusedValue(p.path, origins)) continue;
      // The nearest key that was set: the entry, its table, its group.
      const Origin* o = nullptr;
      std::string path = p.path;
      bool exact = true;
      while (!path.empty()) {
        auto it = origins.find(path);
        if (it != origins.end()) {
          o = &it->second;
          break;
        }
        const auto dot = path.rfind('.');
        path = dot == std::string::npos ? "" : path.substr(0, dot);
        exact = false;
      }
      const SourcePos pos = o == nullptr ? fallback : ((p.at_name && exact) ? o->key : o->value);
      if (o != nullptr && !o->in_condition) {
        // Set in [defaults]: report once, naming the first condition it breaks.
        if (!reported_defaults.insert({{pos.line, pos.column}, p.message}).second) continue;
        error(pos, p.message + (context.empty() ? "" : " (" + context + ")"));
      } else {
        error(pos, p.message);
      }
    }
  }

 private:
  static void markBad(Origins& origins, const std::string& path, Origin o) {
    o.bad = true;
    origins[path] = o;
  }

  static std::optional<double> numberOf(const toml::node& v) {
    if (const auto* i = v.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = v.as_floating_point()) return f->get();
    return std::nullopt;
  }

  static std::string unitSuffix(std::string_view unit) {
    return unit.empty() || unit == "1" || unit == "SI" ? "" : " (" + std::string(unit) + ")";
  }

  void setOrReport(TrialSpec& spec, const std::string& path, const KeyValue& value,
                   const toml::node& v, Origins& origins, const Origin& origin) {
    const std::string problem = setTrialKey(spec, path, value);
    if (!problem.empty()) {
      error(v, problem);
      Origin bad = origin;
      bad.bad = true;
      origins[path] = bad;
      return;
    }
    origins[path] = origin;
  }

  std::vector<Diagnostic>& out_;
};

}  // namespace balance::protocols::detail
