#pragma once
// A study's method section as data: what protocols/protocol_parser.h builds from a TOML
// file (every key documented in protocols/README.md). A Protocol is constant once loaded;
// a session (protocols/session.h) runs it for one subject.

#include <optional>
#include <string>
#include <vector>

#include "protocols/diagnostics.h"
#include "protocols/reaction.h"
#include "protocols/staircase.h"
#include "protocols/trial_spec.h"

namespace balance::protocols {

struct Study {
  std::string name;     // required
  std::string version;  // required: the protocol's own version, stored with every session
  std::string description;
  std::string citation;  // the paper the protocol follows
};

struct Condition {
  std::string name;            // unique within its block ("condition N" when not given)
  TrialSpec spec;              // the defaults with this condition's overrides applied
  std::string overrides_json;  // the condition's table as written, as JSON (for the record)
  SourcePos pos;
};

// How a block's conditions are ordered, per subject (protocols/schedule.h):
//   fixed:        as written, every repetition;
//   shuffled:     each repetition an independent random permutation (seeded per session);
//   latin_square: the subject's row of a balanced Latin square (Williams design,
//                 protocols/latin_square.h), the same row every repetition.
enum class BlockOrder { Fixed, Shuffled, LatinSquare };

struct Block {
  std::string name;       // "block N" when not given
  bool practice = false;  // practice trials are recorded and flagged
  int repetitions = 1;    // each condition this many times (not for staircase blocks)
  BlockOrder order = BlockOrder::Fixed;
  std::string instructions;           // shown before the block's first trial (may be empty)
  double break_s = 0.0;               // s, pause after the block (not after the last block)
  bool repeat_aborted = true;         // an aborted trial is run again at the end of its block
  std::vector<Condition> conditions;  // a staircase block has exactly one
  std::optional<StaircaseSpec> staircase;
  // task = "reaction": the block runs reaction-time trials (protocols/reaction.h), not
  // balancing; its conditions' physics is recorded but never simulated.
  std::optional<ReactionSpec> reaction;
  SourcePos pos;
};

struct Protocol {
  Study study;
  TrialSpec defaults;
  std::vector<Block> blocks;
  std::vector<std::string> subject_fields;  // [subject] fields: asked for at session start
};

std::string blockOrderName(BlockOrder o);

}  // namespace balance::protocols
