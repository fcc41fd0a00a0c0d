#pragma once
// The simulate command lines that the command-line tests store their trials with (append
// --db, --duration, ...), one definition for every test that reads such a trial back.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace balance::testing {

// The ball on the see-saw (model 1.4.2) under a delayed PD that keeps it up, with noise.
inline const std::string kBall =
    "simulate --model 1.4.2 --delay 0.08 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 "
    "--init x=0.1 --noise 0.05 --seed 11";

// The bundled quickstart protocol run by its model subject: one session of five trials in
// five conditions, with events of every kind (append the database's path).
inline const std::string kQuickstartRun = "run " + std::string(BALANCE_SOURCE_DIR) +
                                          "/protocols/library/quickstart.toml --subject S01 "
                                          "--seed 7 --quiet --db ";

// A suite whose tests read one database that the suite's SetUpTestSuite writes once into db_
// (a pointer: no static string is destroyed after the test program's end); removed after
// the suite.
template <class Suite>
class SuiteDatabase : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    std::filesystem::remove(*db_);
    delete db_;
    db_ = nullptr;
  }
  const std::string& db() const { return *db_; }
  inline static std::string* db_ = nullptr;
};

}  // namespace balance::testing
