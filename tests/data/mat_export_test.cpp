// The MAT export read back with libmatio: the frames table as one struct of columns, every
// frame's values bit for bit; the trial struct's samples and units; a struct array of events
// (the readers scipy and Octave are run by tests/app/export_readers_test.cpp).

#include "data/mat_export.h"

#include <gtest/gtest.h>
#include <matio.h>

#include <cstring>
#include <filesystem>

#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(MatExport, FramesAreColumnsEventsAStructArrayAndTheTrialAStruct) {
  const std::string db = testing::tempDb("mat_export");
  std::vector<protocols::FrameRecord> frames;
  std::vector<sim::StepRecord> fed;
  {
    auto store = openTrialStore(db);
    store->beginSession(testing::sessionInfo());
    store->event({0, "countdown", "{\"seconds\":3}"});
    store->beginTrial(testing::trialInfo(testing::ballTorqueConfig(0.5), 1));
    fed = testing::runModel(testing::ballTorqueConfig(0.5), *store, 500);
    for (int i = 0; i < 30; ++i) {
      frames.push_back({i, i / 60.0 + 1e-4 * i, i / 60.0 - 0.0405, 1 / 60.0, i == 7});
      store->frame(frames.back());
    }
    store->event({0.25, "note", "{\"text\":\"caf\xc3\xa9\"}"});  // UTF-8 e-acute: UTF-16 chars
    store->endTrial({"timed_out", 0.5, "", "", std::nullopt});
    store->endSession("completed");
  }
  const std::string out =
      ::testing::TempDir() + "balancelab_mat_export_" + std::to_string(::getpid()) + ".mat";
  TrialReader reader(db);
  const ExportReport rep = exportMat(reader, db, {out, {}, {}});
  EXPECT_EQ(rep.frames, 30);
  EXPECT_EQ(rep.events, 2);

  mat_t* m = Mat_Open(out.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(m, nullptr);
  matvar_t* fr = Mat_VarRead(m, "frames");
  ASSERT_NE(fr, nullptr);
  EXPECT_EQ(fr->class_type, MAT_C_STRUCT);
  EXPECT_EQ(fr->dims[0] * fr->dims[1], 1u) << "one struct of columns";
  matvar_t* present = Mat_VarGetStructFieldByName(fr, "present_s", 0);
  ASSERT_NE(present, nullptr);
  ASSERT_EQ(present->dims[0], 30u);
  const auto* p = static_cast<const double*>(present->data);
  matvar_t* dropped = Mat_VarGetStructFieldByName(fr, "dropped", 0);
  ASSERT_EQ(dropped->class_type, MAT_C_INT64);
  const auto* d = static_cast<const std::int64_t*>(dropped->data);
  for (int i = 0; i < 30; ++i) {
    EXPECT_TRUE(sameBits(p[i], frames[static_cast<std::size_t>(i)].present_s)) << i;
    EXPECT_EQ(d[i], i == 7 ? 1 : 0) << i;
  }
  Mat_VarFree(fr);

  matvar_t* ev = Mat_VarRead(m, "events");
  ASSERT_NE(ev, nullptr);
  EXPECT_EQ(ev->dims[0] * ev->dims[1], 2u) << "a struct array, one element per event";
  matvar_t* kind = Mat_VarGetStructFieldByName(ev, "kind", 1);
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(std::string(static_cast<const char*>(kind->data), kind->nbytes), "note");
  matvar_t* payload = Mat_VarGetStructFieldByName(ev, "payload_json", 1);
  ASSERT_EQ(payload->data_type, MAT_T_UINT16) << "non-ASCII text as UTF-16";
  const auto* u = static_cast<const std::uint16_t*>(payload->data);
  const std::size_t len = payload->nbytes / 2;
  const std::u16string text(reinterpret_cast<const char16_t*>(u), len);
  EXPECT_EQ(text, u"{\"text\":\"caf\u00e9\"}");
  matvar_t* session_event = Mat_VarGetStructFieldByName(ev, "trial_id", 0);
  EXPECT_TRUE(std::isnan(*static_cast<const double*>(session_event->data)))
      << "a session event has no trial: NaN";
  Mat_VarFree(ev);

  matvar_t* t = Mat_VarRead(m, "trial_1");
  ASSERT_NE(t, nullptr);
  matvar_t* x = Mat_VarGetStructFieldByName(t, "x", 0);
  ASSERT_NE(x, nullptr);
  ASSERT_EQ(x->dims[0], fed.size());
  for (std::size_t k = 0; k < fed.size(); ++k) {
    ASSERT_TRUE(sameBits(static_cast<const double*>(x->data)[k], fed[k].state[0])) << k;
  }
  matvar_t* units = Mat_VarGetStructFieldByName(t, "units", 0);
  matvar_t* ux = Mat_VarGetStructFieldByName(units, "x_dot", 0);
  EXPECT_EQ(std::string(static_cast<const char*>(ux->data), ux->nbytes), "m/s");
  EXPECT_EQ(Mat_VarGetStructFieldByName(t, "phi", 0), nullptr) << "the ball-beam has no phi";
  Mat_VarFree(t);
  Mat_Close(m);
  std::filesystem::remove(out);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
