// Schedules: protocol + subject + seed -> the same trial list every time; shuffles are
// per-repetition permutations driven by the seed; Latin-square blocks counterbalance the
// order across subjects.

#include "protocols/schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "protocols/protocol_parser.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

std::string conditions(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    s += "[[blocks.conditions]]\nname = \"c" + std::to_string(i) +
         "\"\nvisual_delay = " + std::to_string(0.01 * i) + "\n";
  }
  return s;
}

Protocol protocol() {
  const std::string text =
      "[study]\nname = \"s\"\nversion = \"1\"\n"
      "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\nduration = 1.0\n"
      "model.gains = { P = 1.2, D = 0.2 }\n"
      "[[blocks]]\nname = \"fixed\"\nrepetitions = 2\n" +
      conditions(3) + "[[blocks]]\nname = \"shuffled\"\norder = \"shuffled\"\nrepetitions = 3\n" +
      conditions(5) + "[[blocks]]\nname = \"latin\"\norder = \"latin_square\"\nrepetitions = 2\n" +
      conditions(4) +
      "[[blocks]]\nname = \"stair\"\n[blocks.staircase]\nparameter = \"visual_delay\"\nstart = "
      "0.0\n"
      "steps = [0.02, 0.01]\nrule = \"1-up/1-down\"\nharder = \"increase\"\nmin = 0.0\nmax = 0.3\n"
      "stop_reversals = 6\nestimate_last = 4\n";
  const auto r = parseProtocol(text, "s.toml");
  std::string errors;
  for (const auto& d : r.diagnostics) errors += formatDiagnostic("s.toml", d) + "\n";
  EXPECT_TRUE(r.protocol.has_value()) << errors;
  return r.protocol ? *r.protocol : Protocol{};
}

std::vector<int> conditionsOf(const ScheduledBlock& b) {
  std::vector<int> v;
  for (const auto& t : b.trials) v.push_back(t.condition);
  return v;
}

TEST(Schedule, SameInputsGiveTheSameList) {
  const Protocol p = protocol();
  const Schedule a = makeSchedule(p, "S03", 42);
  const Schedule b = makeSchedule(p, "S03", 42);
  EXPECT_EQ(scheduleJson(p, a), scheduleJson(p, b));
  ASSERT_EQ(a.blocks.size(), 4u);
  EXPECT_EQ(a.blocks[0].trials.size(), 6u);
  EXPECT_EQ(a.blocks[1].trials.size(), 15u);
  EXPECT_EQ(a.blocks[2].trials.size(), 8u);
  EXPECT_TRUE(a.blocks[3].trials.empty());  // adaptive
  // Fixed blocks keep the written order, every repetition.
  EXPECT_EQ(conditionsOf(a.blocks[0]), (std::vector<int>{0, 1, 2, 0, 1, 2}));
}

TEST(Schedule, TheSeedDrivesShufflesAndTrialSeeds) {
  const Protocol p = protocol();
  const Schedule a = makeSchedule(p, "S03", 42);
  const Schedule b = makeSchedule(p, "S03", 43);
  EXPECT_NE(conditionsOf(a.blocks[1]), conditionsOf(b.blocks[1]));
  EXPECT_EQ(conditionsOf(a.blocks[0]), conditionsOf(b.blocks[0]));  // fixed
  EXPECT_EQ(conditionsOf(a.blocks[2]), conditionsOf(b.blocks[2]));  // latin: by subject only
  EXPECT_NE(a.blocks[0].trials[0].seed, b.blocks[0].trials[0].seed);
  // Each repetition of a shuffled block is a permutation of the conditions.
  for (const Schedule* s : {&a, &b}) {
    const auto c = conditionsOf(s->blocks[1]);
    for (int rep = 0; rep < 3; ++rep) {
      std::vector<int> r(c.begin() + 5 * rep, c.begin() + 5 * rep + 5);
      std::sort(r.begin(), r.end());
      EXPECT_EQ(r, (std::vector<int>{0, 1, 2, 3, 4}));
    }
    EXPECT_EQ(s->blocks[1].trials[5].repetition, 2);
  }
  // Over many seeds every condition comes first about equally often (a uniform shuffle).
  std::vector<int> first(5, 0);
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    ++first[static_cast<std::size_t>(makeSchedule(p, "S01", seed).blocks[1].trials[0].condition)];
  }
  for (int f : first) EXPECT_NEAR(f, 400, 80);  // binomial sd 18: 4.4 sd
}

TEST(Schedule, TrialSeedsAreDistinctAndDerivedFromTheSessionSeed) {
  const Protocol p = protocol();
  const Schedule s = makeSchedule(p, "S01", 9);
  std::set<std::uint64_t> seeds;
  for (const auto& b : s.blocks) {
    for (const auto& t : b.trials) {
      seeds.insert(t.seed);
      EXPECT_EQ(t.seed, trialSeed(9, t.block, t.slot, 0));
    }
  }
  EXPECT_EQ(seeds.size(), 29u);
  EXPECT_NE(trialSeed(9, 1, 1, 0), trialSeed(9, 1, 1, 1));  // a repeat gets a new seed
  EXPECT_NE(trialSeed(9, 1, 2, 0), trialSeed(9, 2, 1, 0));
}

TEST(Schedule, LatinSquareIsBalancedAcrossSubjects) {
  const Protocol p = protocol();
  // Four conditions: a Williams square of 4 rows; subjects S01..S04 take rows 0..3.
  std::vector<std::vector<int>> position(4, std::vector<int>(4, 0));
  std::vector<std::vector<int>> follows(4, std::vector<int>(4, 0));
  for (int subject = 1; subject <= 4; ++subject) {
    const Schedule s = makeSchedule(p, "S0" + std::to_string(subject), 1);
    const ScheduledBlock& b = s.blocks[2];
    EXPECT_EQ(b.latin_row, subject - 1);
    const auto c = conditionsOf(b);
    ASSERT_EQ(c.size(), 8u);
    // The row is repeated in each repetition.
    EXPECT_TRUE(std::equal(c.begin(), c.begin() + 4, c.begin() + 4));
    for (int j = 0; j < 4; ++j) ++position[c[j]][j];
    for (int j = 0; j + 1 < 4; ++j) ++follows[c[j]][c[j + 1]];
  }
  for (int a = 0; a < 4; ++a) {
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(position[a][j], 1) << "condition " << a << " position " << j;
    for (int b = 0; b < 4; ++b) {
      if (a != b) {
        EXPECT_EQ(follows[a][b], 1) << a << " -> " << b;
      }
    }
  }
  // S05 starts the square again.
  EXPECT_EQ(makeSchedule(p, "S05", 1).blocks[2].latin_row, 0);
}

TEST(Schedule, CounterbalancingNeedsASubjectNumber) {
  const Protocol p = protocol();
  EXPECT_THROW(makeSchedule(p, "anna", 1), ScheduleError);
  EXPECT_THROW(makeSchedule(p, "S00", 1), ScheduleError);
  EXPECT_EQ(makeSchedule(p, "anna", 1, 2).blocks[2].latin_row, 2);
  EXPECT_EQ(subjectNumber("S07"), 7);
  EXPECT_EQ(subjectNumber("lab2-P013"), 13);
  EXPECT_EQ(subjectNumber("P"), -1);
}

TEST(Schedule, JsonHoldsOrderAndSeed) {
  const Protocol p = protocol();
  const Schedule s = makeSchedule(p, "S02", 77);
  const auto j = nlohmann::json::parse(scheduleJson(p, s));
  EXPECT_EQ(j["subject"], "S02");
  EXPECT_EQ(j["seed"], 77);
  EXPECT_EQ(j["counterbalance"], 1);
  EXPECT_EQ(j["blocks"].size(), 4u);
  EXPECT_EQ(j["blocks"][1]["order"], "shuffled");
  EXPECT_EQ(j["blocks"][2]["latin_row"], 1);
  EXPECT_EQ(j["blocks"][1]["trials"].size(), 15u);
  EXPECT_EQ(j["blocks"][1]["trials"][0]["seed"].get<std::uint64_t>(), s.blocks[1].trials[0].seed);
  EXPECT_EQ(j["blocks"][3]["staircase"]["rule"], "1-down/1-up");
  EXPECT_EQ(j["blocks"][3]["staircase"]["parameter"], "visual_delay");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
