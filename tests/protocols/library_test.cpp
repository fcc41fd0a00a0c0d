// The bundled protocols (protocols/library/*.toml) are valid, cite their paper, and every
// key a protocol may contain is documented in protocols/README.md.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "protocols/protocol_parser.h"
#include "protocols/trial_keys.h"
#include "tests/temp_files.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

const std::string kLibrary = std::string(BALANCE_SOURCE_DIR) + "/protocols/library";

TEST(ProtocolLibrary, EveryBundledProtocolIsValidAndCitesItsPaper) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kLibrary)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    const auto r = loadProtocolFile(e.path().string());
    std::string errors;
    for (const auto& d : r.diagnostics) errors += formatDiagnostic(e.path().string(), d) + "\n";
    ASSERT_TRUE(r.protocol.has_value()) << errors;
    EXPECT_FALSE(r.protocol->study.citation.empty()) << e.path();
    EXPECT_EQ(r.protocol->study.name, e.path().stem().string()) << "name the file after its study";
    for (const auto& b : r.protocol->blocks) {
      if (b.reaction) continue;  // the reaction model has defaults (protocols/reaction.h)
      for (const auto& c : b.conditions) {
        EXPECT_TRUE(c.spec.model_declared) << e.path()
                                           << ": every bundled condition can be run "
                                              "by the model subject (CI does)";
      }
    }
  }
  EXPECT_EQ(n, 7);  // the six of issue 5 and issue 13's reaction-time.toml
}

TEST(ProtocolLibrary, EveryKeyIsDocumented) {
  const std::string doc =
      testing::readFile(std::string(BALANCE_SOURCE_DIR) + "/protocols/README.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& k : trialKeys()) {
    EXPECT_NE(doc.find("`" + std::string(k.path) + "`"), std::string::npos) << k.path;
  }
  for (const char* k : {"study.name",
                        "study.version",
                        "study.description",
                        "study.citation",
                        "subject.fields",
                        "blocks.name",
                        "blocks.practice",
                        "blocks.repetitions",
                        "blocks.order",
                        "blocks.instructions",
                        "blocks.break",
                        "blocks.repeat_aborted",
                        "blocks.defaults",
                        "blocks.conditions",
                        "blocks.staircase",
                        "blocks.task",
                        "blocks.reaction",
                        "reaction.kind",
                        "reaction.foreperiod",
                        "foreperiod.distribution",
                        "foreperiod.min",
                        "foreperiod.max",
                        "foreperiod.mean",
                        "reaction.catch_fraction",
                        "reaction.anticipation",
                        "reaction.miss",
                        "reaction.repeat_invalid",
                        "reaction.feedback",
                        "reaction.model",
                        "model.mu",
                        "model.sigma",
                        "model.tau",
                        "model.errors",
                        "staircase.parameter",
                        "staircase.start",
                        "staircase.steps",
                        "staircase.rule",
                        "staircase.harder",
                        "staircase.min",
                        "staircase.max",
                        "staircase.stop_reversals",
                        "staircase.max_trials",
                        "staircase.estimate_last"}) {
    EXPECT_NE(doc.find(std::string("`") + k + "`"), std::string::npos) << k;
  }
}

// The README's trial-key table is the one the declaration generates
// (protocols/trial_key_table.cpp): after changing a key, paste `balancelab check --keys-markdown`
// between the markers.
TEST(ProtocolLibrary, TheReadmeKeyTableIsGeneratedFromTheDeclaration) {
  const std::string doc =
      testing::readFile(std::string(BALANCE_SOURCE_DIR) + "/protocols/README.md");
  const std::string begin = "<!-- trial keys: `balancelab check --keys-markdown` -->\n";
  const std::string end = "<!-- end of trial keys -->";
  const std::size_t b = doc.find(begin);
  ASSERT_NE(b, std::string::npos) << "protocols/README.md lacks the marker " << begin;
  const std::size_t e = doc.find(end, b);
  ASSERT_NE(e, std::string::npos) << "protocols/README.md lacks the marker " << end;
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), trialKeysMarkdown());
}

TEST(ProtocolLibrary, TheEveryKeyExampleOfTheReadmeIsValid) {
  const std::string doc =
      testing::readFile(std::string(BALANCE_SOURCE_DIR) + "/protocols/README.md");
  const std::size_t marker = doc.find("<!-- every-key example -->");
  ASSERT_NE(marker, std::string::npos);
  const std::size_t begin = doc.find("```toml\n", marker);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const std::string example = doc.substr(begin + 8, end - begin - 8);
  const auto r = parseProtocol(example, "README example");
  std::string errors;
  for (const auto& d : r.diagnostics) errors += formatDiagnostic("README example", d) + "\n";
  ASSERT_TRUE(r.protocol.has_value()) << errors;
  const Protocol& p = *r.protocol;
  EXPECT_EQ(p.subject_fields.size(), 2u);
  ASSERT_EQ(p.blocks.size(), 3u);
  EXPECT_EQ(p.blocks[0].conditions[0].spec.success.mode, SuccessCriterion::Mode::Survive);
  EXPECT_EQ(p.blocks[1].conditions[0].spec.success.mode, SuccessCriterion::Mode::Hold);
  EXPECT_EQ(p.blocks[1].order, BlockOrder::LatinSquare);
  EXPECT_FALSE(p.blocks[1].repeat_aborted);
  ASSERT_TRUE(p.blocks[2].staircase.has_value());
  EXPECT_EQ(p.blocks[2].staircase->down, 2);
  EXPECT_DOUBLE_EQ(p.blocks[2].conditions[0].spec.config.duration, 20.0);
  EXPECT_DOUBLE_EQ(p.defaults.config.actuator.sampling_period, 0.002);
  // Every trial key of the table appears in the example.
  for (const auto& k : trialKeys()) {
    const std::string path(k.path);
    const std::string leaf =
        path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
    EXPECT_NE(example.find(leaf), std::string::npos) << path;
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
