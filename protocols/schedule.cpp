#include "protocols/schedule.h"

#include <cctype>
#include <nlohmann/json.hpp>

#include "protocols/latin_square.h"
#include "sim/rng.h"

namespace balance::protocols {

namespace {

// splitmix64's finalizer: a bijection that scrambles every input bit into every output bit.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Separate streams for trial seeds and for block shuffles.
constexpr std::uint64_t kTrialStream = 0x243f6a8885a308d3ULL;
constexpr std::uint64_t kShuffleStream = 0x13198a2e03707344ULL;

std::vector<int> shuffled(std::vector<int> v, sim::Rng& rng) {
  // Fisher-Yates; uniform() is in (0, 1), so j is in [0, i].
  for (std::size_t i = v.size(); i > 1; --i) {
    auto j = static_cast<std::size_t>(rng.uniform() * static_cast<double>(i));
    if (j >= i) j = i - 1;
    std::swap(v[i - 1], v[j]);
  }
  return v;
}

}  // namespace

int subjectNumber(const std::string& subject) {
  std::size_t i = subject.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(subject[i - 1]))) --i;
  if (i == subject.size() || subject.size() - i > 9) return -1;
  return std::stoi(subject.substr(i));
}

std::uint64_t trialSeed(std::uint64_t session_seed, int block, int slot, int attempt) {
  std::uint64_t h = mix(session_seed ^ kTrialStream);
  h = mix(h ^ static_cast<std::uint64_t>(block));
  h = mix(h ^ static_cast<std::uint64_t>(slot));
  return mix(h ^ static_cast<std::uint64_t>(attempt));
}

Schedule makeSchedule(const Protocol& p, const std::string& subject, std::uint64_t seed,
                      std::optional<int> counterbalance) {
  Schedule s;
  s.subject = subject;
  s.seed = seed;
  bool latin = false;
  for (const auto& b : p.blocks)
    latin = latin || (!b.staircase && b.order == BlockOrder::LatinSquare);
  if (latin) {
    if (counterbalance) {
      if (*counterbalance < 0) throw ScheduleError("the counterbalancing index must be >= 0");
      s.counterbalance = *counterbalance;
    } else {
      const int n = subjectNumber(subject);
      if (n < 1) {
        throw ScheduleError("subject code '" + subject +
                            "' does not end in a number >= 1, which a latin_square block needs to "
                            "pick the subject's row: use codes like S01, S02, ... or give the "
                            "counterbalancing index explicitly");
      }
      s.counterbalance = n - 1;
    }
  }
  for (std::size_t bi = 0; bi < p.blocks.size(); ++bi) {
    const Block& b = p.blocks[bi];
    ScheduledBlock sb;
    sb.index = static_cast<int>(bi) + 1;
    if (!b.staircase) {
      const int n = static_cast<int>(b.conditions.size());
      std::vector<int> natural(n);
      for (int i = 0; i < n; ++i) natural[i] = i;
      sim::Rng rng(mix(mix(seed ^ kShuffleStream) ^ static_cast<std::uint64_t>(sb.index)));
      if (b.order == BlockOrder::LatinSquare) {
        sb.latin_row = s.counterbalance % latinSquareRows(n);
        sb.order = latinSquareRow(n, sb.latin_row);
      } else {
        sb.order = natural;
      }
      int slot = 0;
      for (int rep = 1; rep <= b.repetitions; ++rep) {
        const std::vector<int> order =
            b.order == BlockOrder::Shuffled ? shuffled(natural, rng) : sb.order;
        for (int c : order) {
          ++slot;
          sb.trials.push_back({sb.index, slot, rep, c, trialSeed(seed, sb.index, slot, 0)});
        }
      }
    }
    s.blocks.push_back(std::move(sb));
  }
  return s;
}

std::string scheduleJson(const Protocol& p, const Schedule& s) {
  nlohmann::ordered_json j;
  j["subject"] = s.subject;
  j["seed"] = s.seed;
  j["counterbalance"] = s.counterbalance;
  j["blocks"] = nlohmann::ordered_json::array();
  for (const auto& sb : s.blocks) {
    const Block& b = p.blocks[static_cast<std::size_t>(sb.index - 1)];
    nlohmann::ordered_json jb;
    jb["block"] = sb.index;
    jb["name"] = b.name;
    jb["practice"] = b.practice;
    if (b.staircase) {
      const StaircaseSpec& st = *b.staircase;
      jb["staircase"] = {{"parameter", st.parameter},
                         {"start", st.start},
                         {"steps", st.steps},
                         {"rule", staircaseRuleName(st)},
                         {"harder", st.harder_increases ? "increase" : "decrease"},
                         {"min", st.min},
                         {"max", st.max},
                         {"stop_reversals", st.stop_reversals},
                         {"max_trials", st.max_trials},
                         {"estimate_last", st.estimate_last}};
      jb["condition"] = b.conditions.front().name;
    } else {
      jb["order"] = blockOrderName(b.order);
      if (sb.latin_row >= 0) jb["latin_row"] = sb.latin_row;
      jb["repetitions"] = b.repetitions;
      jb["trials"] = nlohmann::ordered_json::array();
      for (const auto& t : sb.trials) {
        jb["trials"].push_back(
            {{"slot", t.slot},
             {"repetition", t.repetition},
             {"condition", b.conditions[static_cast<std::size_t>(t.condition)].name},
             {"seed", t.seed}});
      }
    }
    j["blocks"].push_back(std::move(jb));
  }
  return j.dump();
}

}  // namespace balance::protocols
