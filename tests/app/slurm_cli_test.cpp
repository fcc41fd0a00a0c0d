// scripts/slurm: a real single-node Slurm (scripts/slurm/local_cluster.sh: munged, slurmctld,
// slurmd on localhost, proctrack/linuxproc, task/none) runs a sharded chart and a sharded
// batch identification, each as a job array with a dependent merge job
// (scripts/slurm/submit.sh); each merged file is, bit for bit, the one a single process
// writes. Skips, saying why, only where Slurm cannot start (not
// root, slurm-wlm or munge missing, the node not coming up); scripts/deps.sh installs both.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::readFile;
using testing::runShell;

const std::string kScripts = std::string(BALANCE_SOURCE_DIR) + "/scripts/slurm/";

struct LocalSlurm {
  std::string dir;
  bool up = false;
  ~LocalSlurm() {
    if (up) runShell(kScripts + "local_cluster.sh stop " + dir);
  }
};

// Whole and merged files must be equal byte for byte.
void expectSameFile(const std::string& whole, const std::string& merged) {
  const std::string a = readFile(whole), b = readFile(merged);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the merged file " << merged << " differs from " << whole;
}

TEST(SlurmCli, ShardedChartAndIdentifyArraysAndMergesGiveTheSingleProcessFiles) {
  LocalSlurm slurm;
  slurm.dir = ::testing::TempDir() + "balancelab_slurm_" + std::to_string(::getpid());
  runShell("rm -rf " + slurm.dir);
  const auto start = runShell(kScripts + "local_cluster.sh start " + slurm.dir);
  if (start.exit_code == 3) GTEST_SKIP() << "Slurm cannot start here: " << start.err;
  ASSERT_EQ(start.exit_code, 0) << start.err;
  slurm.up = true;
  const std::string env = "SLURM_CONF=" + slurm.dir + "/slurm.conf ";
  const std::string chart =
      "--plant stick-cart --actuation force --delay 0.05 --x P:0.75:1.75:10 --y D:0:0.2:9";
  const std::string merged = slurm.dir + "/merged.csv";
  auto submit = runShell(env + kScripts + "submit.sh 3 " + BALANCELAB_BIN + " " + slurm.dir +
                         "/out " + merged + " chart " + chart);
  ASSERT_EQ(submit.exit_code, 0) << submit.err;
  EXPECT_NE(submit.out.find("3 shards"), std::string::npos) << submit.out;
  // A session of three short model trials, identified in two shards.
  const std::string protocol = slurm.dir + "/ids.toml", db = slurm.dir + "/ids.db";
  {
    std::ofstream(protocol) << "[study]\nname = \"slurm\"\nversion = \"1\"\n"
                               "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\n"
                               "params = { l = 1.0 }\nduration = 6.0\n"
                               "countdown = 0\nfeedback = 0\nrest = 0\n"
                               "[defaults.model]\ngains = { P = 1.5, D = 0.22 }\n"
                               "reaction_delay = 0.06\nnoise = 0.02\nnoise_tau = 0.1\n"
                               "[[blocks]]\nname = \"b\"\nrepetitions = 3\n"
                               "[[blocks.conditions]]\nname = \"c\"\n";
  }
  const auto run =
      testing::runBalancelab("run " + protocol + " --subject S01 --seed 5 --quiet --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string identify = db + " --session 1 --gains P,D --bootstrap 2 --no-store";
  const std::string merged_ids = slurm.dir + "/merged_ids.csv";
  submit = runShell(env + kScripts + "submit.sh 2 " + BALANCELAB_BIN + " " + slurm.dir + "/ids " +
                    merged_ids + " identify " + identify);
  ASSERT_EQ(submit.exit_code, 0) << submit.err;
  // Wait for the queue to empty (the arrays, then the merges that depend on them).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  for (;;) {
    const auto q = runShell(env + "squeue -h");
    ASSERT_EQ(q.exit_code, 0) << q.err;
    if (q.out.empty()) break;
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "jobs still queued:\n" << q.out;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  EXPECT_NE(readFile(slurm.dir + "/out/merge.log").find("merged 3 parts"), std::string::npos)
      << readFile(slurm.dir + "/out/merge.log") << readFile(slurm.dir + "/out/shard-2.log");
  EXPECT_NE(readFile(slurm.dir + "/ids/merge.log").find("merged 2 parts"), std::string::npos)
      << readFile(slurm.dir + "/ids/merge.log") << readFile(slurm.dir + "/ids/shard-2.log");
  const std::string whole = slurm.dir + "/whole.csv";
  const auto w = testing::runBalancelab("analyze chart " + chart + " --out " + whole);
  ASSERT_EQ(w.exit_code, 0) << w.err;
  expectSameFile(whole, merged);
  const std::string whole_ids = slurm.dir + "/whole_ids.csv";
  const auto wi = testing::runBalancelab("analyze identify " + identify + " --out " + whole_ids);
  ASSERT_EQ(wi.exit_code, 0) << wi.err;
  expectSameFile(whole_ids, merged_ids);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
