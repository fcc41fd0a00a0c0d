#include "protocols/protocol_parser.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "protocols/toml_json.h"
#include "protocols/trial_keys.h"

namespace balance::protocols {

std::string blockOrderName(BlockOrder o) {
  switch (o) {
    case BlockOrder::Fixed:
      return "fixed";
    case BlockOrder::Shuffled:
      return "shuffled";
    case BlockOrder::LatinSquare:
      return "latin_square";
  }
  return "?";
}

namespace {

SourcePos posOf(const toml::source_region& r) {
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
bool followsFromRefusedValue(const std::string& path, const Origins& origins) {
  for (const auto& [p, o] : origins) {
    if (!o.bad) continue;
    if (p == path) return true;
    if (p.rfind("success.", 0) == 0 && path.rfind("success.", 0) == 0) return true;
  }
  return false;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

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
                         exampleEntry(path) + " }), not " + typeName(v));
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

  static std::string exampleEntry(const std::string& path) {
    if (path == "params") return "l = 0.3";
    if (path == "model.gains") return "P = 1.3, D = 0.1";
    if (path == "success.within") return "x = 0.05";
    return "phi = 0.05";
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

const std::vector<std::string_view> kTopKeys = {"study", "subject", "defaults", "blocks"};
const std::vector<std::string_view> kStudyKeys = {"name", "version", "description", "citation"};
const std::vector<std::string_view> kSubjectKeys = {"fields"};
const std::vector<std::string_view> kBlockKeys = {
    "name",  "practice",       "repetitions", "order",      "instructions",
    "break", "repeat_aborted", "defaults",    "conditions", "staircase"};
const std::vector<std::string_view> kStaircaseKeys = {
    "parameter", "start", "steps",          "rule",       "harder",
    "min",       "max",   "stop_reversals", "max_trials", "estimate_last"};

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

void parseStudy(Parser& p, const toml::table& root, Protocol& proto) {
  const toml::node* n = root.get("study");
  if (n == nullptr) {
    p.error(SourcePos{1, 1}, "missing [study] table (name and version are required)");
    return;
  }
  const auto* t = n->as_table();
  if (t == nullptr) {
    p.error(*n, "study must be a table ([study])");
    return;
  }
  p.checkKeys(*t, kStudyKeys, "[study]");
  const SourcePos at = posOf(t->source());
  if (auto s = p.getString(*t, "name", "[study]", true, at)) proto.study.name = *s;
  if (auto s = p.getString(*t, "version", "[study]", true, at)) proto.study.version = *s;
  if (auto s = p.getString(*t, "description", "[study]", false, at)) proto.study.description = *s;
  if (auto s = p.getString(*t, "citation", "[study]", false, at)) proto.study.citation = *s;
  if (proto.study.name.empty() && t->contains("name"))
    p.error(*t->get("name"), "study name is empty");
}

void parseSubject(Parser& p, const toml::table& root, Protocol& proto) {
  const toml::node* n = root.get("subject");
  if (n == nullptr) return;
  const auto* t = n->as_table();
  if (t == nullptr) {
    p.error(*n, "subject must be a table ([subject])");
    return;
  }
  p.checkKeys(*t, kSubjectKeys, "[subject]");
  const toml::node* f = t->get("fields");
  if (f == nullptr) return;
  const auto* a = f->as_array();
  if (a == nullptr) {
    p.error(*f, "fields must be an array of names, e.g. fields = [\"age\", \"handedness\"]");
    return;
  }
  std::set<std::string> seen;
  for (const auto& e : *a) {
    const auto* s = e.as_string();
    if (s == nullptr || !isIdentifier(s->get())) {
      p.error(e, "a subject field must be a name of letters, digits and _ (e.g. \"age\")");
      continue;
    }
    if (!seen.insert(s->get()).second) {
      p.error(e, "subject field '" + s->get() + "' is listed twice");
      continue;
    }
    proto.subject_fields.push_back(s->get());
  }
}

std::optional<StaircaseSpec> parseStaircase(Parser& p, const toml::table& t, const TrialSpec& base,
                                            const std::string& where) {
  p.checkKeys(t, kStaircaseKeys, where);
  const SourcePos at = posOf(t.source());
  StaircaseSpec s;
  bool ok = true;
  const auto need = [&](std::string_view key, const char* what) {
    if (!t.contains(key)) {
      p.error(at, where + " needs " + std::string(key) + " (" + what + ")");
      ok = false;
    }
  };
  need("parameter", "the trial key it moves, e.g. \"visual_delay\"");
  need("start", "the first level");
  need("steps", "step sizes, e.g. [0.04, 0.02, 0.01]");
  need("rule", "e.g. \"1-up/1-down\" or \"2-down/1-up\"");
  need("harder", "\"increase\" or \"decrease\": which way makes the task harder");
  need("min", "the lowest level");
  need("max", "the highest level");
  need("estimate_last", "how many last reversals the threshold averages");

  if (auto v = p.getString(t, "parameter", where, false, at)) {
    s.parameter = *v;
    const std::string problem = staircaseParameterProblem(base, s.parameter);
    if (!problem.empty()) {
      p.error(*t.get("parameter"), problem);
      ok = false;
    }
  } else if (t.contains("parameter")) {
    ok = false;
  }
  const auto num = [&](std::string_view key, double& into) {
    if (auto v = p.getNumber(t, key)) {
      into = *v;
    } else if (t.contains(key)) {
      ok = false;
    }
  };
  num("start", s.start);
  num("min", s.min);
  num("max", s.max);
  if (const toml::node* n = t.get("steps")) {
    const auto* a = n->as_array();
    if (a == nullptr || a->empty()) {
      p.error(*n, "steps must be a non-empty array of step sizes > 0, e.g. [0.04, 0.02, 0.01]");
      ok = false;
    } else {
      for (const auto& e : *a) {
        const double* d = nullptr;
        double value = 0;
        if (const auto* i = e.as_integer()) value = static_cast<double>(i->get()), d = &value;
        if (const auto* f = e.as_floating_point()) value = f->get(), d = &value;
        if (d == nullptr || !std::isfinite(value) || value <= 0) {
          p.error(e, "a step size must be a number > 0");
          ok = false;
          continue;
        }
        s.steps.push_back(value);
      }
    }
  }
  if (auto v = p.getString(t, "rule", where, false, at)) {
    if (!parseStaircaseRule(*v, s.down, s.up)) {
      p.error(*t.get("rule"), "rule '" + *v +
                                  "' is not of the form \"N-down/M-up\" with N, M in "
                                  "1..10 (e.g. \"1-up/1-down\", \"2-down/1-up\")");
      ok = false;
    }
  }
  if (auto v = p.getString(t, "harder", where, false, at)) {
    if (*v == "increase" || *v == "decrease") {
      s.harder_increases = *v == "increase";
    } else {
      p.error(*t.get("harder"),
              "harder = '" + *v + "' is not accepted; accepted: increase, decrease");
      ok = false;
    }
  }
  if (auto v = p.getInt(t, "stop_reversals", 1, 1000)) s.stop_reversals = *v;
  if (auto v = p.getInt(t, "max_trials", 1, 10000)) s.max_trials = *v;
  if (auto v = p.getInt(t, "estimate_last", 1, 1000)) s.estimate_last = *v;
  if (!t.contains("stop_reversals") && !t.contains("max_trials")) {
    p.error(at, where + " needs a stop rule: stop_reversals, max_trials, or both");
    ok = false;
  }
  if (!ok) return std::nullopt;

  if (s.min >= s.max) {
    p.error(*t.get("max"), "max must be greater than min");
    return std::nullopt;
  }
  if (s.start < s.min || s.start > s.max) {
    p.error(*t.get("start"), "start must lie within [min, max]");
    return std::nullopt;
  }
  if (s.stop_reversals > 0 && s.estimate_last > s.stop_reversals) {
    p.error(*t.get("estimate_last"),
            "estimate_last = " + std::to_string(s.estimate_last) +
                " exceeds stop_reversals = " + std::to_string(s.stop_reversals));
    return std::nullopt;
  }
  // Both bounds must give a trial that can run (e.g. a stick length > 0).
  for (const char* bound : {"min", "max"}) {
    TrialSpec probe = base;
    const double level = std::string(bound) == "min" ? s.min : s.max;
    std::string problem = setTrialKey(probe, s.parameter, level);
    if (problem.empty()) {
      const auto problems = finalizeTrialSpec(probe);
      if (!problems.empty()) problem = problems.front().message;
    }
    if (!problem.empty()) {
      p.error(*t.get(bound), std::string(bound) + " = " + std::to_string(level) +
                                 " gives a trial that cannot run: " + problem);
      return std::nullopt;
    }
  }
  return s;
}

// The condition's spec: defaults + its table, checked as a whole.
std::optional<Condition> parseCondition(
    Parser& p, const toml::table* t, SourcePos at, const TrialSpec& defaults,
    const Origins& default_origins, const nlohmann::ordered_json& block_overrides,
    const std::string& block_name, int index,
    std::set<std::pair<std::pair<int, int>, std::string>>& reported) {
  Condition c;
  c.pos = at;
  c.spec = defaults;
  Origins origins = default_origins;
  // A block without conditions runs its defaults as one condition named after the block.
  c.name = t == nullptr ? block_name : "condition " + std::to_string(index);
  if (t != nullptr) {
    if (auto n = p.getString(*t, "name", "condition", false, at)) c.name = *n;
    p.applyTrialTable(*t, c.spec, origins, true, true, "",
                      "condition '" + c.name + "' of block '" + block_name + "'");
    nlohmann::ordered_json j = block_overrides;
    j.merge_patch(tomlToJson(*t));
    c.overrides_json = j.dump();
  } else {
    c.overrides_json = block_overrides.dump();
  }
  if (origins.count("plant") == 0) {
    p.error(at, "no plant for condition '" + c.name + "' of block '" + block_name +
                    "': set plant in [defaults] or in the condition");
    return std::nullopt;
  }
  const auto problems = finalizeTrialSpec(c.spec);
  p.reportProblems(problems, origins, at,
                   "in block '" + block_name + "', condition '" + c.name + "'", reported);
  if (!problems.empty()) return std::nullopt;
  return c;
}

std::optional<Block> parseBlock(Parser& p, const toml::table& t, int index,
                                const TrialSpec& defaults, const Origins& default_origins,
                                std::set<std::pair<std::pair<int, int>, std::string>>& reported) {
  Block b;
  b.pos = posOf(t.source());
  b.name = "block " + std::to_string(index);
  if (auto s = p.getString(t, "name", "block", false, b.pos)) b.name = *s;
  const std::string where = "block '" + b.name + "'";
  p.checkKeys(t, kBlockKeys, where);
  bool ok = true;
  if (auto v = p.getBool(t, "practice")) b.practice = *v;
  if (auto v = p.getBool(t, "repeat_aborted")) b.repeat_aborted = *v;
  if (auto v = p.getInt(t, "repetitions", 1, 1000)) {
    b.repetitions = *v;
  } else if (t.contains("repetitions")) {
    ok = false;
  }
  if (auto v = p.getString(t, "instructions", where, false, b.pos)) b.instructions = *v;
  if (auto v = p.getNumber(t, "break")) {
    if (*v < 0 || *v > 3600) {
      p.error(*t.get("break"),
              "break = " + std::to_string(*v) + " s is out of range: it must be in [0, 3600] s");
      ok = false;
    } else {
      b.break_s = *v;
    }
  }
  if (auto v = p.getString(t, "order", where, false, b.pos)) {
    if (*v == "fixed")
      b.order = BlockOrder::Fixed;
    else if (*v == "shuffled")
      b.order = BlockOrder::Shuffled;
    else if (*v == "latin_square")
      b.order = BlockOrder::LatinSquare;
    else {
      p.error(*t.get("order"),
              "order = '" + *v + "' is not accepted; accepted: fixed, shuffled, latin_square");
      ok = false;
    }
  }

  // The block's own defaults, on top of the protocol's, for all its conditions.
  TrialSpec block_defaults = defaults;
  Origins block_origins = default_origins;
  nlohmann::ordered_json block_overrides = nlohmann::ordered_json::object();
  if (const toml::node* n = t.get("defaults")) {
    if (const auto* bt = n->as_table()) {
      block_overrides = tomlToJson(*bt);
      p.applyTrialTable(*bt, block_defaults, block_origins, true, false, "",
                        "the defaults of " + where);
    } else {
      p.error(*n, "defaults must be a table ([blocks.defaults])");
      ok = false;
    }
  }

  // Conditions: an array of tables; none means the defaults as the only condition.
  std::vector<std::pair<const toml::table*, SourcePos>> tables;
  if (const toml::node* n = t.get("conditions")) {
    const auto* a = n->as_array();
    if (a == nullptr || (!a->empty() && !a->is_array_of_tables())) {
      p.error(*n, "conditions must be an array of tables ([[blocks.conditions]])");
      ok = false;
    } else {
      for (const auto& e : *a) tables.emplace_back(e.as_table(), posOf(e.source()));
    }
  }
  if (tables.empty()) tables.emplace_back(nullptr, b.pos);
  std::set<std::string> names;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    auto c = parseCondition(p, tables[i].first, tables[i].second, block_defaults, block_origins,
                            block_overrides, b.name, static_cast<int>(i) + 1, reported);
    if (!c) {
      ok = false;
      continue;
    }
    if (!names.insert(c->name).second) {
      p.error(c->pos, "condition name '" + c->name + "' is used twice in block '" + b.name + "'");
      ok = false;
    }
    b.conditions.push_back(std::move(*c));
  }

  if (const toml::node* n = t.get("staircase")) {
    const auto* st = n->as_table();
    if (st == nullptr) {
      p.error(*n, "staircase must be a table ([blocks.staircase])");
      return std::nullopt;
    }
    if (tables.size() > 1) {
      p.error(*n,
              "a staircase block has one condition (it has " + std::to_string(tables.size()) + ")");
      return std::nullopt;
    }
    for (const char* k : {"repetitions", "order"}) {
      if (t.contains(k)) {
        p.error(*t.get(k), std::string(k) +
                               " does not apply to a staircase block (its trials "
                               "follow the staircase)");
        ok = false;
      }
    }
    if (!ok || b.conditions.empty()) return std::nullopt;
    b.staircase = parseStaircase(p, *st, b.conditions.front().spec, "staircase of " + where);
    if (!b.staircase) return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return b;
}

}  // namespace

ProtocolLoad parseProtocol(std::string_view text, const std::string& path) {
  ProtocolLoad r;
  r.text = std::string(text);
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    r.diagnostics.push_back({posOf(e.source()), "TOML syntax: " + std::string(e.description())});
    return r;
  }
  Parser p(r.diagnostics);
  p.checkKeys(root, kTopKeys, "the protocol (top level)");
  Protocol proto;
  parseStudy(p, root, proto);
  parseSubject(p, root, proto);

  Origins default_origins;
  if (const toml::node* n = root.get("defaults")) {
    if (const auto* t = n->as_table()) {
      p.applyTrialTable(*t, proto.defaults, default_origins, false, false, "", "[defaults]");
    } else {
      p.error(*n, "defaults must be a table ([defaults])");
    }
  }

  const toml::node* blocks = root.get("blocks");
  if (blocks == nullptr) {
    p.error(SourcePos{1, 1}, "missing [[blocks]]: a protocol needs at least one block");
  } else if (const auto* a = blocks->as_array();
             a == nullptr || !a->is_array_of_tables() || a->empty()) {
    p.error(*blocks, "blocks must be an array of tables ([[blocks]]), at least one");
  } else {
    std::set<std::pair<std::pair<int, int>, std::string>> reported;
    int index = 0;
    std::set<std::string> names;
    for (const auto& e : *a) {
      ++index;
      auto b = parseBlock(p, *e.as_table(), index, proto.defaults, default_origins, reported);
      if (!b) continue;
      if (!names.insert(b->name).second) {
        p.error(b->pos, "block name '" + b->name + "' is used twice");
        continue;
      }
      proto.blocks.push_back(std::move(*b));
    }
  }
  r.diagnostics = sortedUnique(std::move(r.diagnostics));
  if (r.diagnostics.empty()) r.protocol = std::move(proto);
  return r;
}

ProtocolLoad loadProtocolFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    ProtocolLoad r;
    r.diagnostics.push_back({{}, "cannot read the file (does it exist? is it readable?)"});
    return r;
  }
  std::ostringstream s;
  s << f.rdbuf();
  return parseProtocol(s.str(), path);
}

Protocol loadProtocolOrThrow(const std::string& path, std::string* text) {
  ProtocolLoad r = loadProtocolFile(path);
  if (!r.protocol) throw InputError(path, r.diagnostics);
  if (text != nullptr) *text = r.text;
  return std::move(*r.protocol);
}

}  // namespace balance::protocols
