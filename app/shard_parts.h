#pragma once
// Work split into shards (--shard K/N) and joined again (`balancelab analyze merge`).
//
// A job's output is a CSV header line and U units of L lines each (a chart's rows: one unit
// per y value, one line per x value; a batch identification's trials: one unit and one line
// each). A "line" is a CSV record: a quoted field may hold commas and line breaks. Shard K of N
// computes the units u with u % N == K - 1 and writes a part file: six '#' lines naming the job (a
// SHA-256 of its identity, the identity itself: the command and every option that changes the
// result), the shard, U and L, then the CSV header and its units' lines in order. Merging checks
// that the parts are one job's N distinct shards, each complete, and writes the header and every
// unit in order: the file one process writes, bit for bit.

#include <cstdio>
#include <string>
#include <vector>

#include "app/trial_options.h"

namespace CLI {
class App;
}

namespace balance::app {

struct Shard {
  int k = 1, n = 1;  // shard k of n, 1 <= k <= n
  bool given = false;
  bool has(long long unit) const { return unit % n == k - 1; }
};

// "K/N" -> shard; throws UsageError naming `option` for anything else (0/3, 3/2, 1/0, x).
Shard parseShard(const std::string& text, const std::string& option = "--shard");

struct PartJob {
  std::string identity;  // one line: the command and its result-changing options
  long long units = 0;
  int lines_per_unit = 0;
};

// " --name=value" for every model option of `t` (app/trial_options.h) that is set: the part
// of a job's identity the model makes (a command adds its own options after it).
std::string modelIdentity(const TrialOptions& t);

// The part file's '#' lines (the caller then writes the CSV header and its units' lines).
void writePartHeader(std::FILE* f, const PartJob& job, const Shard& shard);

// `balancelab analyze merge PARTS... --out FILE`.
void addAnalyzeMerge(CLI::App& analyze, int& exit_code);

}  // namespace balance::app
