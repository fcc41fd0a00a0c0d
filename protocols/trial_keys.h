#pragma once
// The keys a protocol may set for a trial (in [defaults] and in each condition), with their
// units, ranges and meaning: one table, used by the parser, by staircases (which move one
// numeric key) and by the test that checks protocols/README.md documents every key.
//
// Keys are dotted paths: "visual_delay", "input.gain", "model.reaction_delay". A "named
// table" key holds name = number entries whose names come from the plant: "params" (plant
// parameters), "initial" (state components), "model.gains" (the papers' gain names), ...;
// its entries are addressed as "params.l", "model.gains.Ppsi".
//
// Checking happens in two stages: each value on its own when it is set (type, range,
// accepted words: setTrialKey), then the whole trial once defaults and a condition are
// merged (names against the plant, gains against the plant and actuation, multiples of the
// physics step: finalizeTrialSpec).

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "protocols/trial_spec.h"

namespace balance::protocols {

enum class KeyKind {
  Number,        // a finite number in `range`
  Choice,        // one of `choices`
  Text,          // free text checked by the key's own parser (plant, kernel)
  NamedNumbers,  // a table of name = number, entries in `range`
  Group,         // a table of further keys ("input", "model")
};

struct KeyRange {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;  // lo itself excluded
  bool hi_open = false;
  bool nonzero = false;  // 0 excluded (an input gain)
};

struct TrialKey {
  std::string_view path;
  KeyKind kind;
  std::string_view unit;  // SI unit, "mv" for the manipulated variable's unit, "" if none
  std::string_view doc;
  KeyRange range;
  std::vector<std::string_view> choices;  // Choice
};

std::span<const TrialKey> trialKeys();
// The key with exactly this path (a leaf, a group or a named table), or nullptr.
const TrialKey* findTrialKey(std::string_view path);
// The named table holding an entry path ("params.l" -> params), or nullptr.
const TrialKey* namedTableOf(std::string_view entry_path);

using KeyValue = std::variant<double, std::string>;

// Sets one value: a Number/Choice/Text key, or an entry of a named table ("params.l").
// Returns "" on success, else a one-line message (the spec is then unchanged). model.*
// keys also mark the model subject as declared.
std::string setTrialKey(TrialSpec& spec, std::string_view path, const KeyValue& value);

// Empties a named table (a condition's model.gains replaces the defaults' set as a whole:
// a gain set is designed together, and a condition that changes the actuation needs
// another one).
void clearNamedTable(TrialSpec& spec, std::string_view path);

// The numeric value of a Number key or a named entry, if it is set (a staircase's level
// is shown beside it).
bool getTrialNumber(const TrialSpec& spec, std::string_view path, double& value);

struct KeyProblem {
  std::string path;  // the key at fault ("model.gains.Dpsi"), "" for the whole trial
  std::string message;
  bool at_name = false;  // the entry's name is wrong (not its value)
};

// Cross-checks a merged trial: resolves the actuation name against the plant, checks every
// name (parameters, state components, gains) against the plant and actuation, the success
// criterion, multiples of the physics step, and finally builds the simulation once. Every
// problem found is returned (not only the first).
std::vector<KeyProblem> finalizeTrialSpec(TrialSpec& spec);

// Whether `parameter` names a numeric key a staircase can move for this trial; returns a
// message saying what would be accepted, or "".
std::string staircaseParameterProblem(const TrialSpec& spec, std::string_view parameter);

}  // namespace balance::protocols
