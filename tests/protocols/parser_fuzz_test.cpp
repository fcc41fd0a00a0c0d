// A randomized fuzz test of the protocol parser: thousands of mutations of the bundled
// protocols (bytes deleted, inserted, replaced, lines swapped or duplicated, numbers
// replaced by extreme or malformed ones, the file truncated) and random byte strings. For
// every input the parser must return, never crash or throw, and give either a protocol or
// at least one diagnostic whose position lies inside the text. The seed is fixed (and
// printed on failure), so a failing input can be reproduced.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "protocols/protocol_parser.h"
#include "sim/rng.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

std::vector<std::string> corpus() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(BALANCE_SOURCE_DIR) +
                                                           "/protocols/library")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream f(e.path());
    std::stringstream s;
    s << f.rdbuf();
    out.push_back(s.str());
  }
  std::sort(out.begin(), out.end());  // directory order is not fixed
  return out;
}

std::size_t pick(sim::Rng& rng, std::size_t n) {
  return n == 0 ? 0
                : std::min(n - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)));
}

std::vector<std::string> splitLines(const std::string& s) {
  std::vector<std::string> lines;
  std::stringstream in(s);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string mutate(std::string s, sim::Rng& rng) {
  static const std::vector<std::string> tokens = {"=",
                                                  "[",
                                                  "]",
                                                  "[[",
                                                  "]]",
                                                  "{",
                                                  "}",
                                                  ",",
                                                  "\"",
                                                  "'",
                                                  "#",
                                                  "\n",
                                                  ".",
                                                  "-",
                                                  "1e999",
                                                  "-0",
                                                  "nan",
                                                  "inf",
                                                  "-inf",
                                                  "0x7fffffffffffffff",
                                                  "9223372036854775807",
                                                  "-1",
                                                  "1e-320",
                                                  "true",
                                                  "\"\"",
                                                  "\"\\u0000\"",
                                                  "\xff\xfe",
                                                  "\xc3\x28",
                                                  "model.gains.P",
                                                  "params.l",
                                                  "visual_delay",
                                                  "success.mode = \"hold\"",
                                                  "[[blocks]]",
                                                  "[blocks.staircase]",
                                                  "[[blocks.conditions]]",
                                                  "\"gamma:0\"",
                                                  "\"gamma:2\"",
                                                  "0.0000001",
                                                  "3600.0001",
                                                  "1979-05-27T07:32:00Z"};
  const int edits = 1 + static_cast<int>(pick(rng, 4));
  for (int e = 0; e < edits; ++e) {
    switch (pick(rng, 7)) {
      case 0: {  // delete a range
        if (s.empty()) break;
        const std::size_t a = pick(rng, s.size());
        s.erase(a, 1 + pick(rng, 20));
        break;
      }
      case 1:  // insert a token
        s.insert(pick(rng, s.size() + 1), tokens[pick(rng, tokens.size())]);
        break;
      case 2: {  // replace a byte with any byte
        if (s.empty()) break;
        s[pick(rng, s.size())] = static_cast<char>(rng.next() & 0xff);
        break;
      }
      case 3: {  // swap two lines
        auto lines = splitLines(s);
        if (lines.size() < 2) break;
        std::swap(lines[pick(rng, lines.size())], lines[pick(rng, lines.size())]);
        s = joinLines(lines);
        break;
      }
      case 4: {  // duplicate a line (redefined keys, repeated tables)
        auto lines = splitLines(s);
        if (lines.empty()) break;
        const std::size_t i = pick(rng, lines.size());
        lines.insert(lines.begin() + static_cast<long>(pick(rng, lines.size())), lines[i]);
        s = joinLines(lines);
        break;
      }
      case 5: {  // replace a number by a token
        const std::size_t at = s.find_first_of("0123456789", pick(rng, s.size()));
        if (at == std::string::npos) break;
        const std::size_t end = s.find_first_not_of("0123456789.e-", at);
        s.replace(at, (end == std::string::npos ? s.size() : end) - at,
                  tokens[pick(rng, tokens.size())]);
        break;
      }
      default:  // truncate
        s.resize(pick(rng, s.size() + 1));
        break;
    }
  }
  return s;
}

void checkOne(const std::string& text, std::uint64_t seed, int i) {
  ProtocolLoad r;
  ASSERT_NO_THROW(r = parseProtocol(text, "fuzz.toml")) << "seed " << seed << " case " << i;
  ASSERT_TRUE(r.protocol.has_value() != !r.diagnostics.empty()) << "seed " << seed << " case " << i;
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (const auto& d : r.diagnostics) {
    EXPECT_FALSE(d.message.empty());
    EXPECT_GE(d.pos.line, 0);
    EXPECT_LE(d.pos.line, lines) << "seed " << seed << " case " << i << ": " << d.message;
    EXPECT_EQ(d.message.find('\n'), std::string::npos) << "one line per message: " << d.message;
  }
}

TEST(ProtocolFuzz, MutatedProtocolsNeverCrashTheParser) {
  const auto base = corpus();
  ASSERT_FALSE(base.empty());
  constexpr std::uint64_t kSeed = 20261213;
  sim::Rng rng(kSeed);
  int valid = 0;
  constexpr int kCases = 3000;
  for (int i = 0; i < kCases; ++i) {
    const std::string text = mutate(base[pick(rng, base.size())], rng);
    checkOne(text, kSeed, i);
    if (parseProtocol(text, "fuzz.toml").protocol) ++valid;
  }
  // Some mutations (in comments, of numbers within range) leave a valid protocol; most do not.
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, kCases);
}

TEST(ProtocolFuzz, RandomBytesNeverCrashTheParser) {
  constexpr std::uint64_t kSeed = 7;
  sim::Rng rng(kSeed);
  for (int i = 0; i < 1000; ++i) {
    std::string s(pick(rng, 300), '\0');
    for (char& c : s) c = static_cast<char>(rng.next() & 0xff);
    checkOne(s, kSeed, i);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
