// balancelab run, as a user (and CI) runs it: every bundled protocol headless with the model
// subject into a real database, read back; scripted input; determinism; every bad input
// with its exit code.

#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "data/digest.h"
#include "data/trial_reader.h"
#include "tests/app/run_command.h"
#include "tests/data/stored_outcomes.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::readFile;
using testing::runBalancelab;

const std::string kSource = BALANCE_SOURCE_DIR;
const std::string kLibrary = kSource + "/protocols/library/";

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "run_" + std::to_string(::getpid()) + "_" + name;
}

void removeDb(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", ".lock"}) std::remove((path + suffix).c_str());
}

class BundledProtocol : public ::testing::TestWithParam<std::string> {};

// CI runs every bundled protocol headless with the model subject.
TEST_P(BundledProtocol, RunsHeadlessWithTheModelSubject) {
  const std::string name = GetParam();
  const std::string protocol = kLibrary + name + ".toml";
  const std::string db = tempPath(name + ".db");
  removeDb(db);
  const std::string fields =
      name == "seesaw-ball" ? " --field age=30 --field handedness=right" : "";
  const auto r =
      runBalancelab("run " + protocol + " --subject S02 --db " + db + " --seed 11 --json" + fields);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["samples_dropped"], 0);
  const auto& trials = j["trials"];
  ASSERT_FALSE(trials.empty());
  // Progress: one line per trial on stderr.
  int lines = 0;
  for (std::size_t p = r.err.find("\ntrial "); p != std::string::npos;
       p = r.err.find("\ntrial ", p + 1))
    ++lines;
  EXPECT_EQ(lines, static_cast<int>(trials.size())) << r.err;

  // Read back: the whole session, with its provenance, is in the database.
  data::TrialReader reader(db);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  const auto& s = sessions[0];
  EXPECT_EQ(s.status, "completed");
  EXPECT_EQ(s.study, name);
  EXPECT_EQ(s.subject, "S02");
  EXPECT_EQ(s.seed, "11");
  EXPECT_EQ(s.protocol_text, readFile(protocol));
  EXPECT_EQ(s.protocol_sha256, data::sha256Hex(readFile(protocol)));
  EXPECT_EQ(s.mode, "headless");
  EXPECT_EQ(s.input_source, "model");
  EXPECT_EQ(nlohmann::json::parse(s.schedule_json)["seed"], 11);
  const auto stored = reader.trials();
  ASSERT_EQ(stored.size(), trials.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const auto& t = stored[i];
    EXPECT_EQ(t.index, trials[i]["index"].get<int>());
    EXPECT_EQ(t.condition_name, trials[i]["condition"].get<std::string>());
    ASSERT_TRUE(t.outcome.has_value());
    EXPECT_EQ(*t.outcome, trials[i]["outcome"].get<std::string>());
    EXPECT_TRUE(t.model_subject);
    ASSERT_TRUE(t.n_samples.has_value());
    if (!reader.reactionTrials({t.id}).empty()) {
      EXPECT_EQ(*t.n_samples, 0);  // a reaction trial runs no physics
    } else {
      // One sample per physics step up to the end of the trial.
      EXPECT_EQ(*t.n_samples, std::llround(trials[i]["survival_s"].get<double>() / t.dt))
          << "trial " << i + 1;
    }
    EXPECT_EQ(t.seed, std::to_string(trials[i]["seed"].get<std::uint64_t>()));
  }
  removeDb(db);
}

INSTANTIATE_TEST_SUITE_P(Library, BundledProtocol,
                         ::testing::Values("quickstart", "seesaw-ball", "seesaw-pendulum-cart",
                                           "stick-critical-delay", "stick-length",
                                           "reaction-wheel-digital", "reaction-time"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

TEST(RunCli, SameSeedSameSession) {
  const std::string a = tempPath("a.db"), b = tempPath("b.db");
  removeDb(a);
  removeDb(b);
  const std::string cmd = "run " + kLibrary + "quickstart.toml --subject S01 --seed 7 --json --db ";
  const auto ra = runBalancelab(cmd + a);
  const auto rb = runBalancelab(cmd + b);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(nlohmann::json::parse(ra.out)["trials"], nlohmann::json::parse(rb.out)["trials"]);
  const auto rc =
      runBalancelab("run " + kLibrary + "quickstart.toml --subject S01 --seed 8 --json --db " + b);
  ASSERT_EQ(rc.exit_code, 0) << rc.err;
  EXPECT_NE(nlohmann::json::parse(ra.out)["trials"], nlohmann::json::parse(rc.out)["trials"]);
  // A second session goes into the same file.
  EXPECT_EQ(data::TrialReader(b).sessions().size(), 2u);
  removeDb(a);
  removeDb(b);
}

TEST(RunCli, WithoutASeedOneIsDrawnAndStored) {
  const std::string db = tempPath("seed.db");
  removeDb(db);
  const auto r =
      runBalancelab("run " + kLibrary + "quickstart.toml --subject S01 --json --quiet --db " + db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto seed = nlohmann::json::parse(r.out)["seed"].get<std::uint64_t>();
  EXPECT_EQ(data::TrialReader(db).sessions().at(0).seed, std::to_string(seed));
  removeDb(db);
}

TEST(RunCli, ScriptedInput) {
  const std::string db = tempPath("script.db");
  removeDb(db);
  const std::string script = kSource + "/data/scripts/sine-0.5hz.csv";
  const auto r =
      runBalancelab("run " + kLibrary + "quickstart.toml --subject S01 --seed 1 --json --db " + db +
                    " --input script:" + script);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  data::TrialReader reader(db);
  EXPECT_EQ(reader.sessions().at(0).input_source, "script:" + script);
  const auto trials = reader.trials();
  ASSERT_EQ(trials.size(), 5u);
  EXPECT_FALSE(trials[0].model_subject);
  // The first trial's inputs are the script's values, held: u at 0.05 s is 0.039109 until 0.1 s.
  std::vector<double> u;
  reader.forEachSample(trials[0].id, [&](const data::StoredSample& s) { u.push_back(s.input); });
  ASSERT_GT(u.size(), 150u);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[49], 0.0);
  EXPECT_EQ(u[50], 0.039109);
  EXPECT_EQ(u[99], 0.039109);
  EXPECT_EQ(u[100], 0.077254);
  removeDb(db);
}

TEST(RunCli, AnInterruptedSessionIsKeptAndMarkedAborted) {
  const std::string db = tempPath("interrupt.db");
  removeDb(db);
  // In real time, SIGINT after 2 s: during trial 1's 3 s countdown (or, on a slow machine,
  // before the session began: then it begins and is aborted at once, with the same record).
  const std::string cmd =
      "timeout --preserve-status -s INT 2 " + std::string(BALANCELAB_BIN) + " run " + kLibrary +
      "quickstart.toml --subject S01 --seed 1 --realtime --quiet --db " + db + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  data::TrialReader reader(db);
  EXPECT_EQ(testing::statusesOf(reader.sessions()), std::vector<std::string>{"aborted"});
  EXPECT_EQ(testing::outcomesOf(reader.trials()), std::vector<std::string>{"aborted"});
  removeDb(db);
}

TEST(RunCli, BadInputsAndTheirExitCodes) {
  const std::string db = tempPath("bad.db");
  removeDb(db);
  const std::string quick = kLibrary + "quickstart.toml";
  // A protocol with problems: each listed, exit 2, nothing written.
  const std::string bad = tempPath("bad.toml");
  std::ofstream(bad)
      << "[study]\nname = \"b\"\nversion = \"1\"\n[defaults]\nplant = \"nowhere\"\n[[blocks]]\n";
  auto r = runBalancelab("run " + bad + " --subject S01 --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":5:9: unknown plant 'nowhere'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(db));
  // The model subject on a protocol that declares none.
  std::ofstream(bad) << "[study]\nname = \"b\"\nversion = \"1\"\n[defaults]\nplant = "
                        "\"reaction-wheel\"\n[[blocks]]\n";
  r = runBalancelab("run " + bad + " --subject S01 --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--input model: the model subject cannot play"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(db));
  // Arguments.
  EXPECT_EQ(runBalancelab("run " + quick + " --subject 'Jane Doe' --db " + db).exit_code, 2);
  EXPECT_EQ(runBalancelab("run " + quick + " --db " + db).exit_code, 2);     // no subject
  EXPECT_EQ(runBalancelab("run " + quick + " --subject S01").exit_code, 2);  // no db
  r = runBalancelab("run " + quick + " --subject S01 --db " + db + " --input joystick");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("accepted: model, script:FILE"), std::string::npos) << r.err;
  r = runBalancelab("run " + quick + " --subject S01 --db " + db +
                    " --input script:/nonexistent.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(runBalancelab("run " + quick + " --subject S01 --db " + db + " --seed -3").exit_code,
            2);
  // Counterbalancing needs a subject number; subject fields are required when declared.
  const std::string ball = kLibrary + "seesaw-ball.toml";
  r = runBalancelab("run " + ball + " --subject anna --db " + db +
                    " --field age=30 --field handedness=left");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--subject: subject code 'anna' does not end in a number"),
            std::string::npos)
      << r.err;
  r = runBalancelab("run " + ball + " --subject S01 --db " + db + " --field age=30");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--field: the protocol asks for subject field(s) handedness"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(db));
  // An unusable database: exit 3.
  const std::string not_db = tempPath("not.db");
  std::ofstream(not_db)
      << "this is not a database, just some text that is long enough to have a header\n";
  r = runBalancelab("run " + quick + " --subject S01 --db " + not_db);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(runBalancelab("run " + quick + " --subject S01 --db /nonexistent/dir/x.db").exit_code,
            3);
  std::remove(not_db.c_str());
  std::remove(bad.c_str());
  EXPECT_EQ(runBalancelab("run --help").exit_code, 0);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
