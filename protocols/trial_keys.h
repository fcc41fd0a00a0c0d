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

// What the entries of a named table are named after (checked against the plant).
enum class EntryNames { None, Parameter, State, Gain };

// One key, declared once (protocols/trial_key_table.cpp): the parser, setTrialKey,
// getTrialNumber, finalizeTrialSpec's name checks and the key table of protocols/README.md
// (trialKeysMarkdown) all read this declaration.
struct TrialKey {
  std::string_view path{};
  KeyKind kind = KeyKind::Number;
  std::string_view unit{};  // SI unit, "mv" for the manipulated variable's unit, "" if none
  std::string_view doc{};   // what it means (the README's "meaning" column)
  KeyRange range{};
  std::vector<std::string_view> choices{};  // Choice
  std::string_view forms{};                 // Text: the accepted forms, as the README says them
  std::string_view entry{};                 // NamedNumbers: what an entry is ("state name = bound")
  std::string_view example{};               // NamedNumbers: an example entry ("x = 0.05")
  std::string_view constraint{};        // checked on the merged trial, e.g. "a multiple of `dt`"
  EntryNames names = EntryNames::None;  // NamedNumbers
  // Where the value lives in a TrialSpec (one of them, by kind).
  double& (*number)(TrialSpec&) = nullptr;                            // Number
  sim::NamedValues& (*entries)(TrialSpec&) = nullptr;                 // NamedNumbers
  std::string (*set_text)(TrialSpec&, const std::string&) = nullptr;  // Choice, Text: "" or why not
  std::string (*get_text)(const TrialSpec&) = nullptr;  // Choice, Text: for the default shown
};

std::span<const TrialKey> trialKeys();

// "in (0, 3600]", ">= 0", "finite", "in [-1e9, 1e9] and not 0": what a value must be.
std::string rangeText(const KeyRange& r);
bool inRange(const KeyRange& r, double v);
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

// The README's table of trial keys (markdown, one row per key, defaults from TrialSpec{}),
// generated from the declaration; tests/protocols/library_test.cpp checks protocols/README.md
// holds it, and `balancelab check --keys-markdown` prints it.
std::string trialKeysMarkdown();

}  // namespace balance::protocols
