#include "app/shard_parts.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "app/cli_util.h"
#include "data/digest.h"

namespace balance::app {

namespace {

constexpr const char* kMagic = "# balancelab part";

struct Part {
  std::string path;
  std::string job, identity;
  Shard shard;
  long long units = 0;
  int lines_per_unit = 0;
  std::string header;
  std::vector<std::string> lines;
};

// The value after "# name: " on line `n` of `path`, or a one-line error naming the line.
std::string field(const std::string& path, std::istream& in, const std::string& name, int n) {
  std::string line;
  const std::string prefix = "# " + name + ": ";
  if (!std::getline(in, line) || line.compare(0, prefix.size(), prefix) != 0) {
    throw UsageError(path, "line " + std::to_string(n) + " is not '" + prefix +
                               "...': not a part file written by --shard");
  }
  return line.substr(prefix.size());
}

// The next CSV record of `in` into `record` (RFC 4180, as data/table_writer.h writes it: a
// quoted field may hold commas, doubled quotes and line breaks), its commas outside quotes,
// and whether it ended with a line break outside quotes; `line_no` counts the lines read.
// False at the end of the file.
bool readRecord(std::istream& in, std::string& record, int& line_no, long& commas, bool& complete) {
  std::string line;
  if (!std::getline(in, line)) return false;
  record.clear();
  commas = 0;
  bool quoted = false;
  for (;;) {
    ++line_no;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      commas += c == ',' && !quoted;
    }
    record += line;
    complete = !in.eof() && !quoted;
    if (!quoted || !std::getline(in, line)) return true;
    record += '\n';
  }
}

Part readPart(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path, "cannot read the part file");
  Part p;
  p.path = path;
  std::string line;
  if (!std::getline(in, line) || line != kMagic)
    throw UsageError(
        path, "not a part file written by --shard (no '" + std::string(kMagic) + "' first line)");
  p.job = field(path, in, "job", 2);
  p.identity = field(path, in, "identity", 3);
  p.shard = parseShard(field(path, in, "shard", 4), path);
  try {
    p.units = std::stoll(field(path, in, "units", 5));
    p.lines_per_unit = std::stoi(field(path, in, "lines per unit", 6));
  } catch (const std::logic_error&) {
    throw UsageError(path, "lines 5-6 (units, lines per unit) are not numbers");
  }
  if (data::sha256Hex(p.identity) != p.job)
    throw UsageError(path, "the job hash does not match its identity line (edited?)");
  int line_no = 6;
  long commas = 0;
  bool complete = false;
  if (!readRecord(in, p.header, line_no, commas, complete))
    throw UsageError(path, "no CSV header after the part header");
  const long header_commas = commas;
  while (readRecord(in, line, line_no, commas, complete)) {
    // A shard killed while writing leaves a record cut short, or no newline after the last.
    if (!complete || commas != header_commas) {
      throw UsageError(path, "line " + std::to_string(line_no) +
                                 " is cut short (the shard did not finish?); run it again");
    }
    p.lines.push_back(line);
  }
  long long mine = 0;
  for (long long u = 0; u < p.units; ++u) mine += p.shard.has(u);
  if (static_cast<long long>(p.lines.size()) != mine * p.lines_per_unit) {
    throw UsageError(path, "shard " + std::to_string(p.shard.k) + "/" + std::to_string(p.shard.n) +
                               " has " + std::to_string(p.lines.size()) + " lines, expected " +
                               std::to_string(mine * p.lines_per_unit) + " (incomplete?)");
  }
  return p;
}

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out;
};

int runMerge(const MergeArgs& a) {
  if (a.out.empty()) throw UsageError("--out", "name the merged file");
  std::vector<Part> parts;
  for (const auto& path : a.parts) parts.push_back(readPart(path));
  const Part& first = parts.front();
  std::map<int, const Part*> by_shard;
  for (const auto& p : parts) {
    if (p.job != first.job || p.shard.n != first.shard.n || p.header != first.header ||
        p.units != first.units || p.lines_per_unit != first.lines_per_unit) {
      throw UsageError(p.path, "is a part of another job than " + first.path + " (" + p.identity +
                                   " vs " + first.identity + ")");
    }
    if (!by_shard.emplace(p.shard.k, &p).second) {
      throw UsageError(p.path, "shard " + std::to_string(p.shard.k) + "/" +
                                   std::to_string(p.shard.n) + " given twice (also " +
                                   by_shard[p.shard.k]->path + ")");
    }
  }
  for (int k = 1; k <= first.shard.n; ++k) {
    if (by_shard.count(k) == 0) {
      throw UsageError("shard " + std::to_string(k) + "/" + std::to_string(first.shard.n) +
                       " of job " + first.job.substr(0, 12) + " is missing; give all " +
                       std::to_string(first.shard.n) + " parts");
    }
  }
  std::ofstream out(a.out, std::ios::binary);
  if (!out) throw UsageError("--out", "cannot write '" + a.out + "'");
  out << first.header << '\n';
  std::map<int, std::size_t> next;
  for (long long u = 0; u < first.units; ++u) {
    const int k = static_cast<int>(u % first.shard.n) + 1;
    const Part& p = *by_shard[k];
    std::size_t& at = next[k];
    for (int l = 0; l < first.lines_per_unit; ++l) out << p.lines[at++] << '\n';
  }
  out.close();
  if (!out) throw UsageError("--out", "writing '" + a.out + "' failed");
  std::cout << "merged " << parts.size() << " parts (" << first.units << " units) into " << a.out
            << '\n';
  return 0;
}

}  // namespace

Shard parseShard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  Shard s;
  s.given = true;
  const auto bad = [&](const std::string& why) {
    return UsageError(option, "'" + text + "': " + why + "; write K/N with 1 <= K <= N, e.g. 1/4");
  };
  if (slash == std::string::npos) throw bad("not K/N");
  try {
    std::size_t used = 0;
    s.k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw bad("K is not a whole number");
    const std::string n = text.substr(slash + 1);
    s.n = std::stoi(n, &used);
    if (used != n.size()) throw bad("N is not a whole number");
  } catch (const std::logic_error&) {
    throw bad("not K/N");
  }
  if (s.n < 1) throw bad("N must be >= 1");
  if (s.k < 1 || s.k > s.n) throw bad("shard K out of 1.." + std::to_string(s.n));
  return s;
}

std::string modelIdentity(const TrialOptions& t) {
  std::string id;
  const auto add = [&](const char* name, const std::string& v) {
    if (!v.empty()) id += std::string(" ") + name + "=" + v;
  };
  add("--model", t.model);
  add("--plant", t.plant);
  add("--actuation", t.actuation);
  add("--delay", t.delay);
  add("--visual-delay", t.visual_delay);
  add("--motor-delay", t.motor_delay);
  add("--kernel", t.kernel);
  add("--sampling", t.sampling);
  add("--quantum", t.quantum);
  add("--saturation", t.saturation);
  add("--duration", t.duration);
  add("--dt", t.dt);
  add("--seed", t.seed);
  add("--noise", t.noise);
  add("--noise-period", t.noise_period);
  add("--noise-interpolation", t.noise_interpolation);
  add("--servo", t.servo);
  add("--servo-wn", t.servo_wn);
  for (const auto& g : t.gains) add("--gains", g);
  for (const auto& p : t.params) add("--param", p);
  for (const auto& i : t.init) add("--init", i);
  for (const auto& th : t.thresholds) add("--threshold", th);
  return id;
}

void writePartHeader(std::FILE* f, const PartJob& job, const Shard& shard) {
  std::fprintf(f, "%s\n# job: %s\n# identity: %s\n# shard: %d/%d\n# units: %lld\n", kMagic,
               data::sha256Hex(job.identity).c_str(), job.identity.c_str(), shard.k, shard.n,
               job.units);
  std::fprintf(f, "# lines per unit: %d\n", job.lines_per_unit);
}

void addAnalyzeMerge(CLI::App& analyze, int& exit_code) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = analyze.add_subcommand(
      "merge",
      "Join the part files of a sharded job (--shard K/N) into the one file a single "
      "process writes");
  cmd->add_option("parts", args->parts, "the N part files, in any order")->required();
  cmd->add_option("--out", args->out, "the merged file")->required();
  cmd->callback([args, &exit_code] { exit_code = runMerge(*args); });
}

}  // namespace balance::app
