#include "protocols/protocol_parser.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "protocols/protocol_reader.h"
#include "protocols/text_file.h"
#include "protocols/toml_json.h"
#include "protocols/trial_keys.h"
#include "sim/enum_names.h"

namespace balance::protocols {

std::string blockOrderName(BlockOrder o) {
  static constexpr std::string_view kNames[] = {"fixed", "shuffled", "latin_square"};
  return std::string(sim::enumName(o, kNames));
}

namespace {

using detail::Origin;
using detail::Origins;
using detail::Parser;
using detail::posOf;

const std::vector<std::string_view> kTopKeys = {"study", "subject", "defaults", "blocks"};
const std::vector<std::string_view> kStudyKeys = {"name", "version", "description", "citation"};
const std::vector<std::string_view> kSubjectKeys = {"fields"};
const std::vector<std::string_view> kBlockKeys = {
    "name",           "practice", "repetitions", "order",     "instructions", "break",
    "repeat_aborted", "defaults", "conditions",  "staircase", "task",         "reaction"};
const std::vector<std::string_view> kReactionKeys = {"kind",         "foreperiod", "catch_fraction",
                                                     "anticipation", "miss",       "repeat_invalid",
                                                     "feedback",     "model"};
const std::vector<std::string_view> kForeperiodKeys = {"distribution", "min", "max", "mean"};
const std::vector<std::string_view> kReactionModelKeys = {"mu", "sigma", "tau", "errors"};
const std::vector<std::string_view> kStaircaseKeys = {
    "parameter", "start", "steps",          "rule",       "harder",
    "min",       "max",   "stop_reversals", "max_trials", "estimate_last"};

// A string value as a message shows it: on one line (a TOML string may hold a newline), at
// most 40 characters.
std::string shown(const std::string& v) {
  std::string s = v.size() > 40 ? v.substr(0, 40) + "..." : v;
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return s;
}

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
      p.error(*t.get("rule"), "rule '" + shown(*v) +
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
              "harder = '" + shown(*v) + "' is not accepted; accepted: increase, decrease");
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

// A number key of `t` in [lo, hi] (lo excluded when lo_open). False if given and refused.
bool numberIn(Parser& p, const toml::table& t, std::string_view key, double lo, double hi,
              bool lo_open, const char* unit, double& into) {
  const auto v = p.getNumber(t, key);
  if (!v) return !t.contains(key);
  if ((lo_open ? *v <= lo : *v < lo) || *v > hi) {
    std::ostringstream m;
    m << key << " = " << *v << unit << " is out of range: it must be in " << (lo_open ? "(" : "[")
      << lo << ", " << hi << "]" << unit;
    p.error(*t.get(key), m.str());
    return false;
  }
  into = *v;
  return true;
}

std::optional<ReactionSpec> parseReaction(Parser& p, const toml::table& block,
                                          const std::string& where) {
  ReactionSpec r;
  const toml::node* n = block.get("reaction");
  if (n == nullptr) return r;  // every key has a default
  const auto* t = n->as_table();
  if (t == nullptr) {
    p.error(*n, "reaction must be a table ([blocks.reaction])");
    return std::nullopt;
  }
  const std::string rwhere = "reaction of " + where;
  p.checkKeys(*t, kReactionKeys, rwhere);
  const SourcePos at = posOf(t->source());
  bool ok = true;
  if (auto v = p.getString(*t, "kind", rwhere, false, at)) {
    if (*v == "simple") {
      r.kind = ReactionSpec::Kind::Simple;
    } else if (*v == "choice") {
      r.kind = ReactionSpec::Kind::Choice;
    } else {
      p.error(*t->get("kind"),
              "kind = '" + shown(*v) + "' is not accepted; accepted: simple, choice");
      ok = false;
    }
  } else if (t->contains("kind")) {
    ok = false;
  }
  ok &= numberIn(p, *t, "catch_fraction", 0.0, 0.9, false, "", r.catch_fraction);
  ok &= numberIn(p, *t, "anticipation", 0.0, 1.0, false, " s", r.anticipation);
  ok &= numberIn(p, *t, "miss", 0.0, 10.0, true, " s", r.miss);
  if (auto v = p.getBool(*t, "repeat_invalid")) r.repeat_invalid = *v;
  if (auto v = p.getBool(*t, "feedback")) r.feedback = *v;
  if (ok && r.miss <= r.anticipation) {
    p.error(t->contains("miss") ? posOf(t->get("miss")->source()) : at,
            "miss = " + std::to_string(r.miss) + " s must be greater than anticipation = " +
                std::to_string(r.anticipation) + " s (no response could count)");
    ok = false;
  }
  if (const toml::node* fn = t->get("foreperiod")) {
    const auto* f = fn->as_table();
    if (f == nullptr) {
      p.error(*fn,
              "foreperiod must be a table, e.g. foreperiod = { distribution = \"uniform\", "
              "min = 1.0, max = 3.0 }");
      return std::nullopt;
    }
    const std::string fwhere = "foreperiod of " + where;
    p.checkKeys(*f, kForeperiodKeys, fwhere);
    const SourcePos fat = posOf(f->source());
    ForeperiodSpec& fp = r.foreperiod;
    const auto dist = p.getString(*f, "distribution", fwhere, true, fat);
    if (!dist) return std::nullopt;
    if (*dist == "uniform") {
      fp.distribution = ForeperiodSpec::Distribution::Uniform;
      if (f->contains("mean")) {
        p.error(*f->get("mean"), "mean applies to distribution = \"exponential\" only");
        ok = false;
      }
      for (const char* k : {"min", "max"}) {
        if (!f->contains(k)) {
          p.error(fat, fwhere + " needs " + k + " (s) for distribution = \"uniform\"");
          ok = false;
        }
      }
    } else if (*dist == "exponential") {
      fp.distribution = ForeperiodSpec::Distribution::Exponential;
      fp.min = 0.0;
      for (const char* k : {"mean", "max"}) {
        if (!f->contains(k)) {
          p.error(fat, fwhere + " needs " + k +
                           " (s) for distribution = \"exponential\" (max truncates it)");
          ok = false;
        }
      }
    } else {
      p.error(*f->get("distribution"), "distribution = '" + shown(*dist) +
                                           "' is not accepted; accepted: uniform, exponential");
      return std::nullopt;
    }
    ok &= numberIn(p, *f, "min", 0.0, 60.0, false, " s", fp.min);
    ok &= numberIn(p, *f, "max", 0.0, 60.0, true, " s", fp.max);
    ok &= numberIn(p, *f, "mean", 0.0, 60.0, true, " s", fp.mean);
    if (ok && fp.max <= fp.min) {
      p.error(f->contains("max") ? posOf(f->get("max")->source()) : fat,
              "foreperiod max must be greater than min");
      ok = false;
    }
  }
  if (const toml::node* mn = t->get("model")) {
    const auto* m = mn->as_table();
    if (m == nullptr) {
      p.error(*mn, "model must be a table, e.g. model = { mu = 0.25, sigma = 0.03, tau = 0.08 }");
      return std::nullopt;
    }
    p.checkKeys(*m, kReactionModelKeys, "model of the reaction of " + where);
    ok &= numberIn(p, *m, "mu", 0.0, 5.0, true, " s", r.model.mu);
    ok &= numberIn(p, *m, "sigma", 0.0, 1.0, true, " s", r.model.sigma);
    ok &= numberIn(p, *m, "tau", 0.0, 2.0, true, " s", r.model.tau);
    ok &= numberIn(p, *m, "errors", 0.0, 1.0, false, "", r.model.errors);
  }
  if (!ok) return std::nullopt;
  return r;
}

// The condition's spec: defaults + its table, checked as a whole.
std::optional<Condition> parseCondition(
    Parser& p, const toml::table* t, SourcePos at, const TrialSpec& defaults,
    const Origins& default_origins, const nlohmann::ordered_json& block_overrides,
    const std::string& block_name, int index,
    std::set<std::pair<std::pair<int, int>, std::string>>& reported, bool needs_plant) {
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
  // A reaction block simulates nothing: its trials record the (default) physics only.
  if (needs_plant && origins.count("plant") == 0 && origins.count("model_code") == 0) {
    p.error(at, "no plant for condition '" + c.name + "' of block '" + block_name +
                    "': set plant (or model_code) in [defaults] or in the condition");
    return std::nullopt;
  }
  // A reaction block without a plant: its trials' rows record the default stick-cart, force
  // actuation (physics that is never run), so every stored trial has a resolvable config.
  if (!needs_plant && origins.count("plant") == 0 && origins.count("model_code") == 0 &&
      origins.count("actuation") == 0) {
    c.spec.actuation = "force";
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
      p.error(*t.get("order"), "order = '" + shown(*v) +
                                   "' is not accepted; accepted: fixed, shuffled, latin_square");
      ok = false;
    }
  }

  bool is_reaction = false;
  if (auto v = p.getString(t, "task", where, false, b.pos)) {
    if (*v == "reaction") {
      is_reaction = true;
    } else if (*v != "balance") {
      p.error(*t.get("task"),
              "task = '" + shown(*v) + "' is not accepted; accepted: balance, reaction");
      ok = false;
    }
  } else if (t.contains("task")) {
    ok = false;
  }
  if (is_reaction) {
    b.reaction = parseReaction(p, t, where);
    if (!b.reaction) ok = false;
    if (const toml::node* st = t.get("staircase")) {
      p.error(*st, "a reaction block (task = \"reaction\") has no staircase");
      return std::nullopt;
    }
  } else if (const toml::node* rn = t.get("reaction")) {
    p.error(*rn, "reaction applies to a block with task = \"reaction\" only");
    ok = false;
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
    auto c =
        parseCondition(p, tables[i].first, tables[i].second, block_defaults, block_origins,
                       block_overrides, b.name, static_cast<int>(i) + 1, reported, !is_reaction);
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
    // The TOML parser's text may quote a newline it saw ("saw 't\n'"): one line, as every
    // diagnostic.
    std::string what(e.description());
    for (char& c : what) {
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    }
    r.diagnostics.push_back({posOf(e.source()), "TOML syntax: " + what});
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
  TextFile f = readTextFile(path, kMaxProtocolBytes, "protocol file");
  if (!f.problem.empty()) {
    ProtocolLoad r;
    r.diagnostics.push_back({{}, f.problem});
    return r;
  }
  return parseProtocol(f.text, path);
}

Protocol loadProtocolOrThrow(const std::string& path, std::string* text) {
  ProtocolLoad r = loadProtocolFile(path);
  if (!r.protocol) throw InputError(path, r.diagnostics);
  if (text != nullptr) *text = r.text;
  return std::move(*r.protocol);
}

}  // namespace balance::protocols
