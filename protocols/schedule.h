#pragma once
// Protocol + subject code + session seed -> the exact list of trials. The same inputs always
// give the same list (the order and the seed are stored with the session as JSON).
//
//   fixed blocks:        conditions as written, repeated `repetitions` times;
//   shuffled blocks:     each repetition an independent permutation, drawn from a generator
//                        seeded by (session seed, block);
//   latin_square blocks: row k of the balanced Latin square (protocols/latin_square.h), with
//                        k the subject's counterbalancing index: the number in the subject
//                        code minus one (S01 -> 0, S02 -> 1), unless given explicitly;
//   staircase blocks:    adaptive, so no list: their trials are made as the session runs.
//
// Every trial's seed (the model subject's noise, the initial-state jitter) is derived from
// (session seed, block, slot, attempt), so a trial keeps its seed whatever happens before
// it, and a repeated (aborted) trial gets a new one.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocols/protocol.h"

namespace balance::protocols {

struct ScheduledTrial {
  int block = 0;       // 1-based block index
  int slot = 0;        // 1-based position within the block as scheduled
  int repetition = 0;  // 1-based
  int condition = 0;   // index into Block::conditions
  std::uint64_t seed = 0;
};

struct ScheduledBlock {
  int index = 0;                       // 1-based
  std::vector<int> order;              // condition indices of one repetition (fixed, latin)
  int latin_row = -1;                  // the row used, for latin_square blocks
  std::vector<ScheduledTrial> trials;  // empty for a staircase block
};

struct Schedule {
  std::string subject;
  std::uint64_t seed = 0;
  int counterbalance = -1;  // the subject's 0-based counterbalancing index, -1 if unused
  std::vector<ScheduledBlock> blocks;
};

// A schedule that cannot be made (a latin_square block for a subject code without a
// number and no explicit index). The message says how to fix it.
class ScheduleError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

Schedule makeSchedule(const Protocol& p, const std::string& subject, std::uint64_t seed,
                      std::optional<int> counterbalance = std::nullopt);

// The number at the end of a subject code ("S07" -> 7), or -1.
int subjectNumber(const std::string& subject);

// Seed of the trial at `slot` of `block` (both 1-based), `attempt` 0 for the scheduled
// run and 1, 2, ... for repetitions after an abort.
std::uint64_t trialSeed(std::uint64_t session_seed, int block, int slot, int attempt);

// The schedule as JSON (SessionInfo::schedule_json): subject, seed, counterbalancing index,
// and per block its name, order, row, staircase rule, and the trials with their conditions
// and seeds.
std::string scheduleJson(const Protocol& p, const Schedule& s);

}  // namespace balance::protocols
