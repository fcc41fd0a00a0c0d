// The reaction-time task (protocols/reaction.h): its protocol keys and their diagnostics, the
// foreperiod laws and the ex-Gaussian against their closed-form moments, the outcome rules,
// and whole sessions run headless by the model subject and by a script, in memory and in a
// real SQLite database (read back and exported to CSV and JSON Lines).

#include "protocols/reaction.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "data/export.h"
#include "data/merge.h"
#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "protocols/headless_runner.h"
#include "protocols/memory_sink.h"
#include "protocols/protocol_parser.h"
#include "protocols/session.h"
#include "tests/temp_files.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

std::string text(const std::string& reaction, const std::string& block_keys = "") {
  return "[study]\nname = \"rt\"\nversion = \"1\"\n"
         "[defaults]\ncountdown = 0.5\nfeedback = 0.5\nrest = 0.25\n"
         "[[blocks]]\nname = \"rt\"\ntask = \"reaction\"\nrepetitions = 20\n" +
         block_keys + "[blocks.reaction]\n" + reaction;
}

ProtocolLoad load(const std::string& t) {
  return parseProtocol(t, "rt.toml");
}

std::string firstError(const ProtocolLoad& r) {
  return r.diagnostics.empty() ? "" : formatDiagnostic("rt.toml", r.diagnostics.front());
}

TEST(ReactionProtocol, ParsesEveryKey) {
  const auto r = load(text(
      "kind = \"choice\"\nforeperiod = { distribution = \"exponential\", min = 0.5, mean = 1.0, "
      "max = 4.0 }\ncatch_fraction = 0.1\nanticipation = 0.12\nmiss = 1.2\nrepeat_invalid = "
      "false\nfeedback = false\nmodel = { mu = 0.3, sigma = 0.04, tau = 0.1, errors = 0.05 }\n"));
  ASSERT_TRUE(r.protocol) << firstError(r);
  const auto& b = r.protocol->blocks.at(0);
  ASSERT_TRUE(b.reaction);
  EXPECT_EQ(b.reaction->kind, ReactionSpec::Kind::Choice);
  EXPECT_EQ(b.reaction->foreperiod.distribution, ForeperiodSpec::Distribution::Exponential);
  EXPECT_EQ(b.reaction->foreperiod.min, 0.5);
  EXPECT_EQ(b.reaction->foreperiod.mean, 1.0);
  EXPECT_EQ(b.reaction->foreperiod.max, 4.0);
  EXPECT_EQ(b.reaction->catch_fraction, 0.1);
  EXPECT_EQ(b.reaction->anticipation, 0.12);
  EXPECT_EQ(b.reaction->miss, 1.2);
  EXPECT_FALSE(b.reaction->repeat_invalid);
  EXPECT_FALSE(b.reaction->feedback);
  EXPECT_EQ(b.reaction->model.mu, 0.3);
  EXPECT_EQ(b.reaction->model.errors, 0.05);
  EXPECT_EQ(b.repetitions, 20);
}

TEST(ReactionProtocol, DefaultsWithoutATable) {
  const auto r = load("[study]\nname = \"rt\"\nversion = \"1\"\n[[blocks]]\ntask = \"reaction\"\n");
  ASSERT_TRUE(r.protocol) << firstError(r);
  const ReactionSpec& s = *r.protocol->blocks.at(0).reaction;
  EXPECT_EQ(s.kind, ReactionSpec::Kind::Simple);
  EXPECT_EQ(s.anticipation, 0.1);
  EXPECT_EQ(s.miss, 1.5);
  EXPECT_TRUE(s.repeat_invalid);
}

// Each bad block: its message and where (line:col of the offending value).
TEST(ReactionProtocol, InvalidBlocksNameLineAndColumn) {
  struct Case {
    std::string reaction, block_keys, where, words;
  };
  const std::vector<Case> cases = {
      {"kind = \"go-nogo\"\n", "", "rt.toml:13:8:", "accepted: simple, choice"},
      {"foreperiod = { distribution = \"uniform\", min = 2.0, max = 1.0 }\n", "",
       "rt.toml:13:59:", "max must be greater than min"},
      {"foreperiod = { distribution = \"gamma\", min = 1.0, max = 2.0 }\n", "",
       "rt.toml:13:31:", "accepted: uniform, exponential"},
      {"foreperiod = { distribution = \"exponential\", max = 3.0 }\n", "",
       "rt.toml:13:14:", "needs mean"},
      {"miss = 0.05\n", "", "rt.toml:13:8:", "greater than anticipation"},
      {"catch_fraction = 1.5\n", "", "rt.toml:13:18:", "out of range"},
      {"antcipation = 0.1\n", "", "rt.toml:13:1:", "did you mean 'anticipation'"},
      {"model = { mu = -0.1 }\n", "", "rt.toml:13:16:", "mu = -0.1 s is out of range"},
  };
  for (const auto& c : cases) {
    const auto r = load(text(c.reaction, c.block_keys));
    EXPECT_FALSE(r.protocol) << c.reaction;
    const std::string e = firstError(r);
    EXPECT_NE(e.find(c.where), std::string::npos) << e;
    EXPECT_NE(e.find(c.words), std::string::npos) << e;
  }
  const auto juggle =
      load("[study]\nname = \"x\"\nversion = \"1\"\n[[blocks]]\ntask = \"juggle\"\n");
  std::string all;
  for (const auto& d : juggle.diagnostics) all += formatDiagnostic("rt.toml", d) + "\n";
  EXPECT_NE(all.find("rt.toml:5:8: task = 'juggle' is not accepted; accepted: "
                     "balance, reaction"),
            std::string::npos)
      << all;
  const auto no_task = load(
      "[study]\nname = \"x\"\nversion = \"1\"\n[defaults]\nplant = \"stick-cart\"\n"
      "actuation = \"force\"\n[[blocks]]\n[blocks.reaction]\nkind = \"simple\"\n");
  EXPECT_NE(firstError(no_task).find("task = \"reaction\" only"), std::string::npos)
      << firstError(no_task);
}

// Uniform: mean (a + b) / 2, SD (b - a) / sqrt(12). Truncated exponential on [0, w] (after
// min): mean m - w e^{-w/m} / (1 - e^{-w/m}); CDF (1 - e^{-x/m}) / (1 - e^{-w/m}). Tolerance:
// 5 standard errors of the mean and 0.01 on the CDF (n = 40000: SE of a proportion <= 0.0025).
TEST(ReactionLaws, ForeperiodMomentsMatchTheirLaws) {
  const int n = 40000;
  {
    ForeperiodSpec f{ForeperiodSpec::Distribution::Uniform, 1.0, 3.0, 1.0};
    sim::Rng rng(11);
    double sum = 0, lo = 10, hi = 0;
    for (int i = 0; i < n; ++i) {
      const double x = sampleForeperiod(f, rng);
      sum += x, lo = std::min(lo, x), hi = std::max(hi, x);
    }
    EXPECT_NEAR(sum / n, 2.0, 5 * (2.0 / std::sqrt(12.0)) / std::sqrt(n));
    EXPECT_GE(lo, 1.0);
    EXPECT_LE(hi, 3.0);
  }
  {
    const double m = 1.0, a = 0.5, b = 4.0, w = b - a;
    ForeperiodSpec f{ForeperiodSpec::Distribution::Exponential, a, b, m};
    sim::Rng rng(12);
    double sum = 0, sum2 = 0, hi = 0;
    int below = 0;
    const double q = 1.0;  // CDF checked at min + 1 s
    for (int i = 0; i < n; ++i) {
      const double x = sampleForeperiod(f, rng);
      sum += x, sum2 += x * x, hi = std::max(hi, x);
      below += x - a <= q;
      EXPECT_GE(x, a);
    }
    const double mean = a + m - w * std::exp(-w / m) / (1 - std::exp(-w / m));
    const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sum / n, mean, 5 * sd / std::sqrt(n));
    EXPECT_LE(hi, b);
    EXPECT_NEAR(static_cast<double>(below) / n, (1 - std::exp(-q / m)) / (1 - std::exp(-w / m)),
                0.01);
  }
}

// Ex-Gaussian: mean mu + tau, variance sigma^2 + tau^2, third central moment 2 tau^3.
TEST(ReactionLaws, ExGaussianMoments) {
  const double mu = 0.25, sigma = 0.03, tau = 0.08;
  sim::Rng rng(13);
  const int n = 100000;
  std::vector<double> x(n);
  double sum = 0;
  for (auto& v : x) sum += (v = sampleExGaussian(mu, sigma, tau, rng));
  const double mean = sum / n;
  double m2 = 0, m3 = 0;
  for (double v : x) m2 += (v - mean) * (v - mean), m3 += std::pow(v - mean, 3);
  m2 /= n, m3 /= n;
  const double var = sigma * sigma + tau * tau;
  EXPECT_NEAR(mean, mu + tau, 5 * std::sqrt(var / n));
  EXPECT_NEAR(m2, var, 0.02 * var);
  EXPECT_NEAR(m3, 2 * tau * tau * tau, 0.08 * 2 * tau * tau * tau);
}

TEST(ReactionRules, OutcomesAtTheirBoundaries) {
  ReactionSpec s;  // anticipation 0.1, miss 1.5
  s.kind = ReactionSpec::Kind::Choice;
  ReactionPlan p;
  p.foreperiod = 1.0;
  p.stimulus = 1;
  const double on = 1.01;  // the frame after the due time
  const auto at = [&](double resp, int dir, double now) {
    const auto o = classifyReaction(s, p, on, resp, dir, now);
    return o ? reactionOutcomeName(*o) : std::string("open");
  };
  EXPECT_EQ(at(0.5, 1, 0.5), "anticipation");          // before the onset
  EXPECT_EQ(at(on + 0.0999, 1, 2.0), "anticipation");  // within 100 ms
  EXPECT_EQ(at(on + 0.1, 1, 2.0), "correct");          // at 100 ms it counts
  EXPECT_EQ(at(on + 0.3, -1, 2.0), "wrong");           // the other direction
  EXPECT_EQ(at(on + 1.4999, 1, 3.0), "correct");
  EXPECT_EQ(at(kNoTime, 0, on + 1.4999), "open");  // window still open
  EXPECT_EQ(at(kNoTime, 0, on + 1.5), "miss");
  EXPECT_EQ(at(on + 1.5, 1, on + 1.5), "miss");  // too late is no response
  EXPECT_EQ(classifyReaction(s, p, kNoTime, 0.9, 1, 0.9).value(), ReactionOutcome::Anticipation);
  p.catch_trial = true;
  p.stimulus = 0;
  EXPECT_EQ(at(0.99, 1, 1.0), "anticipation");
  EXPECT_EQ(at(1.2, 1, 1.2), "false_alarm");
  EXPECT_EQ(at(kNoTime, 0, 2.4999), "open");
  EXPECT_EQ(at(kNoTime, 0, 2.5), "correct_rejection");
}

SessionInfo info(std::uint64_t seed) {
  SessionInfo i;
  i.subject = "S01";
  i.seed = seed;
  i.input_source = "model";
  i.mode = "headless";
  i.started_utc = "2026-12-13T00:00:00Z";
  return i;
}

Protocol parsed(const std::string& t) {
  auto r = load(t);
  EXPECT_TRUE(r.protocol) << firstError(r);
  return r.protocol ? *r.protocol : Protocol{};
}

const EventRecord* find(const std::vector<EventRecord>& es, const std::string& kind) {
  for (const auto& e : es) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

// The model subject: onset on the 60 Hz headless frame clock, the first frame at or after the
// foreperiod's end; the response at onset + the plan's RT exactly (no frame quantization);
// anticipations and misses run again, so 20 valid trials are stored.
TEST(ReactionSession, ModelSubjectTimesAndRepeats) {
  const Protocol p = parsed(
      text("kind = \"choice\"\nforeperiod = { distribution = \"uniform\", min = 1.0, max = 2.0 }\n"
           "model = { mu = 0.15, sigma = 0.05, tau = 0.2, errors = 0.1 }\nmiss = 0.6\n"));
  MemorySink sink;
  SessionOptions o;
  o.model_subject = true;
  Session s(p, info(21), sink, o);
  runHeadless(s, {});
  ASSERT_EQ(s.status(), "completed");
  std::map<std::string, int> n;
  int valid = 0;
  for (const auto& t : sink.trials) {
    ASSERT_TRUE(t.result.reaction);
    const ReactionRecord& r = *t.result.reaction;
    const ReactionPlan plan = planReaction(*p.blocks[0].reaction, t.info.config.seed);
    EXPECT_EQ(r.foreperiod, plan.foreperiod);
    EXPECT_TRUE(t.samples.empty());
    ++n[r.outcome];
    EXPECT_EQ(t.result.outcome, r.outcome);
    const double k = std::ceil(plan.foreperiod * kHeadlessFrameHz - 1e-9);
    if (r.response_t < k / kHeadlessFrameHz) {  // before its stimulus frame: never shown
      EXPECT_EQ(r.outcome, "anticipation");
      EXPECT_EQ(r.onset_frame, -1);
      continue;
    }
    EXPECT_EQ(r.onset_frame, static_cast<std::int64_t>(k));
    EXPECT_NEAR(r.onset_t, k / kHeadlessFrameHz, 1e-12);
    EXPECT_GE(r.onset_t, r.foreperiod);
    EXPECT_LT(r.onset_t - r.foreperiod, 1.0 / kHeadlessFrameHz);
    if (r.outcome == "miss") {
      EXPECT_TRUE(std::isnan(r.rt));
      EXPECT_GE(plan.model_rt, 0.6);
      continue;
    }
    EXPECT_NEAR(r.rt, plan.model_rt, 1e-9);
    if (r.outcome == "correct" || r.outcome == "wrong") {
      ++valid;
      EXPECT_EQ(r.outcome == "correct", r.response == r.stimulus) << r.response << r.stimulus;
      const EventRecord* fb = find(t.events, "reaction");
      ASSERT_NE(fb, nullptr);
      EXPECT_NEAR(fb->t, r.response_t, 1e-12);  // the outcome is decided at the response
    }
  }
  EXPECT_EQ(valid, 20);  // every invalid trial was run again
  EXPECT_EQ(static_cast<int>(sink.trials.size()), 20 + n["anticipation"] + n["miss"]);
  EXPECT_GT(n["miss"], 0);  // tau = 0.2 s: P(RT > 0.6 s) ~ 0.1
  EXPECT_GT(n["wrong"], 0);
}

// A script responds 1.5 s after every running phase starts; with the foreperiod in [1, 2] s
// the RT is 1.5 - onset (anticipation when that is < 0.1 s), exactly, and with
// repeat_invalid = false nothing is repeated. Catch trials end as false alarms (a response in
// their window) or anticipations.
TEST(ReactionSession, ScriptedResponsesAndCatchTrials) {
  const Protocol p =
      parsed(text("foreperiod = { distribution = \"uniform\", min = 1.0, max = 2.0 }\n"
                  "catch_fraction = 0.25\nrepeat_invalid = false\n"));
  const InputScript script = InputScript::parse("t,u\n0.0,0.0\n1.5,1.0\n", "s.csv");
  MemorySink sink;
  Session s(p, info(4), sink, {});
  HeadlessOptions ho;
  ho.script = &script;
  runHeadless(s, ho);
  ASSERT_EQ(s.status(), "completed");
  ASSERT_EQ(sink.trials.size(), 20u);
  std::map<std::string, int> n;
  for (const auto& t : sink.trials) {
    const ReactionRecord& r = *t.result.reaction;
    ++n[r.outcome];
    EXPECT_EQ(r.response_t, 1.5);
    EXPECT_EQ(r.response, "button");
    if (r.catch_trial) {
      EXPECT_EQ(r.stimulus, "none");
      EXPECT_EQ(r.outcome, r.foreperiod <= 1.5 ? "false_alarm" : "anticipation");
      continue;
    }
    if (r.response_t < std::ceil(r.foreperiod * kHeadlessFrameHz - 1e-9) / kHeadlessFrameHz) {
      EXPECT_EQ(r.outcome, "anticipation");
      EXPECT_EQ(r.onset_frame, -1);  // the trial ended before its stimulus
      continue;
    }
    EXPECT_NEAR(r.rt, 1.5 - r.onset_t, 1e-12);
    EXPECT_EQ(r.outcome, r.rt < 0.1 ? "anticipation" : "correct");
  }
  EXPECT_GT(n["correct"], 0);
  EXPECT_GT(n["anticipation"], 0);
  EXPECT_GT(n["false_alarm"] + n["anticipation"], 0);
}

SessionOptions modelOptions() {
  SessionOptions o;
  o.model_subject = true;
  return o;
}

std::string dbPath(const std::string& name) {
  const std::string p =
      ::testing::TempDir() + "reaction_" + std::to_string(::getpid()) + "_" + name;
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((p + s).c_str());
  return p;
}

// The same session in a real database: one reaction_trials row per trial, equal to what the
// session produced, exported to reaction_trials.csv and .jsonl with one line per trial.
TEST(ReactionSession, StoredAndExported) {
  const Protocol p = parsed(text("kind = \"choice\"\ncatch_fraction = 0.2\n"));
  const std::string path = dbPath("store.db");
  MemorySink mem;
  {
    Session m(p, info(8), mem, modelOptions());
    runHeadless(m, {});
  }
  {
    auto store = data::openTrialStore(path);
    Session s(p, info(8), *store, modelOptions());
    runHeadless(s, {});
    ASSERT_EQ(s.status(), "completed");
    store->flush();
  }
  data::TrialReader reader(path);
  const auto trials = reader.trials();
  ASSERT_EQ(trials.size(), mem.trials.size());
  std::vector<std::int64_t> ids;
  for (const auto& t : trials) ids.push_back(t.id);
  const auto rows = reader.reactionTrials(ids);
  ASSERT_EQ(rows.size(), trials.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReactionRecord& r = *mem.trials[i].result.reaction;
    EXPECT_EQ(rows[i].trial_id, trials[i].id);
    EXPECT_EQ(trials[i].outcome.value_or(""), r.outcome);
    EXPECT_EQ(rows[i].outcome, r.outcome);
    EXPECT_EQ(rows[i].task, "choice");
    EXPECT_EQ(rows[i].stimulus, r.stimulus);
    EXPECT_EQ(rows[i].catch_trial, r.catch_trial);
    EXPECT_EQ(rows[i].foreperiod, r.foreperiod);
    EXPECT_EQ(rows[i].onset_t.has_value(), !std::isnan(r.onset_t));
    if (rows[i].rt) {
      EXPECT_EQ(*rows[i].rt, r.rt);
    }
    EXPECT_EQ(rows[i].miss, r.miss);
    EXPECT_EQ(rows[i].anticipation, r.anticipation);
    EXPECT_EQ(rows[i].correct, r.correct);
    EXPECT_EQ(trials[i].n_samples.value_or(-1), 0);
  }
  for (const auto format : {data::TableFormat::Csv, data::TableFormat::Jsonl}) {
    data::ExportOptions eo;
    eo.out_dir = dbPath(format == data::TableFormat::Csv ? "csv" : "jsonl");
    eo.format = format;
    const auto rep = data::exportDatabase(reader, path, eo);
    EXPECT_EQ(rep.reaction_trials, static_cast<std::int64_t>(rows.size()));
    const std::string file =
        eo.out_dir +
        (format == data::TableFormat::Csv ? "/reaction_trials.csv" : "/reaction_trials.jsonl");
    const std::string body = testing::readFile(file);
    const auto lines = std::count(body.begin(), body.end(), '\n');
    EXPECT_EQ(lines, static_cast<long>(rows.size()) + (format == data::TableFormat::Csv ? 1 : 0));
    if (format == data::TableFormat::Csv) {
      EXPECT_EQ(body.substr(0, body.find('\n')),
                "trial_id,task,stimulus,catch_trial,foreperiod,onset_t,onset_frame,response_t,"
                "response,rt,correct,anticipation,miss,outcome");
    } else {
      EXPECT_NE(body.find("\"outcome\":"), std::string::npos);
    }
  }
}

// A merged database keeps each reaction trial's row, under the trial's new id.
TEST(ReactionSession, MergeCarriesTheReactionRows) {
  const Protocol p = parsed(text("kind = \"simple\"\n"));
  const std::string a = dbPath("merge_a.db"), target = dbPath("merge_target.db");
  for (const auto& [path, seed] : {std::pair{a, 1}, std::pair{target, 2}}) {
    auto store = data::openTrialStore(path);
    Session s(p, info(static_cast<std::uint64_t>(seed)), *store, modelOptions());
    runHeadless(s, {});
    store->flush();
  }
  data::mergeDatabases({a}, target);
  data::TrialReader merged(target);
  const auto trials = merged.trials();
  std::vector<std::int64_t> ids;
  for (const auto& t : trials) ids.push_back(t.id);
  const auto rows = merged.reactionTrials(ids);
  ASSERT_EQ(rows.size(), trials.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].trial_id, trials[i].id);
    EXPECT_EQ(rows[i].outcome, trials[i].outcome.value_or(""));
  }
  EXPECT_EQ(merged.sessions().size(), 2u);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
