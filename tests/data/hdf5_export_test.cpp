// The HDF5 export read back with the HDF5 C API: every sample column equals what was logged,
// bit for bit, across chunk boundaries; a column equal to an earlier one over the whole trial
// is stored once (a hard link: two names, one dataset), and one that is equal only at first
// gets its own dataset at its first difference, the equal part copied (docs/data.md "HDF5").

#include "data/hdf5_export.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>

#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

// A dataset of `file` as doubles (step too: exact below 2^53), or empty if missing.
std::vector<double> readColumn(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return {};
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> v(n);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  return v;
}

// How many names the object at `path` has (hard links).
unsigned names(hid_t file, const std::string& path) {
  H5O_info_t info;
  if (H5Oget_info_by_name2(file, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return 0;
  return info.rc;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The filters a dataset declares, in order (what every reader runs to decode a chunk).
std::vector<H5Z_filter_t> filters(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(d);
  std::vector<H5Z_filter_t> out;
  for (int i = 0; i < H5Pget_nfilters(dcpl); ++i) {
    unsigned flags = 0;
    std::size_t n = 0;
    unsigned config = 0;
    out.push_back(
        H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &n, nullptr, 0, nullptr, &config));
  }
  H5Pclose(dcpl);
  H5Dclose(d);
  return out;
}

TEST(Hdf5Export, ColumnsComeBackBitForBitAndEqualColumnsAreStoredOnce) {
  // 150,000 steps: three chunks of 65,536. No visual delay: the displayed state equals the
  // state, except displayed x, changed from step 100,000 on (in the second chunk).
  const std::string db = testing::tempDb("hdf5_export");
  sim::TrialConfig c = testing::ballTorqueConfig(150.0);
  c.visual_delay = 0.0;
  std::vector<sim::StepRecord> fed;
  {
    StoreOptions so;
    so.block_when_full = true;  // faster than any disk: wait, do not drop
    auto store = openTrialStore(db, so);
    store->beginSession(testing::sessionInfo());
    store->beginTrial(testing::trialInfo(c, 1));
    const sim::ResolvedTrial r = sim::resolve(c);
    sim::Simulation s(r.plant, r.spec);
    for (long k = 0; k < 150000; ++k) {
      sim::StepRecord rec = s.stepModel();
      ASSERT_TRUE(sameBits(rec.displayed[0], rec.state[0]));
      if (k >= 100000) rec.displayed[0] += 1e-3;
      fed.push_back(rec);
      store->sample(rec);
    }
    store->endTrial({"timed_out", 150.0, "", "", std::nullopt});
    store->endSession("completed");
  }
  // Compressed by HDF5's own filters (0) and by two worker threads, whose chunks
  // HDF5 decodes with the filters the datasets declare: the same values each way.
  for (const int threads : {0, 2}) {
    SCOPED_TRACE("compress_threads " + std::to_string(threads));
    const std::string out =
        ::testing::TempDir() + "balancelab_hdf5_export_" + std::to_string(::getpid()) + ".h5";
    TrialReader reader(db);
    FileExportOptions o{out, {}, {}};
    o.compress_threads = threads;
    const ExportReport rep = exportHdf5(reader, db, o);
    EXPECT_EQ(rep.samples, 150000);

    const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const std::vector<std::pair<std::string, std::function<double(const sim::StepRecord&)>>> cols =
        {
            {"step", [](const sim::StepRecord& r) { return static_cast<double>(r.step); }},
            {"t", [](const sim::StepRecord& r) { return r.t; }},
            {"input", [](const sim::StepRecord& r) { return r.input; }},
            {"mv_cmd", [](const sim::StepRecord& r) { return r.mv_cmd; }},
            {"mv", [](const sim::StepRecord& r) { return r.mv; }},
            {"x", [](const sim::StepRecord& r) { return r.state[0]; }},
            {"psi", [](const sim::StepRecord& r) { return r.state[1]; }},
            {"x_dot", [](const sim::StepRecord& r) { return r.state[2]; }},
            {"psi_dot", [](const sim::StepRecord& r) { return r.state[3]; }},
            {"perceived_x", [](const sim::StepRecord& r) { return r.displayed[0]; }},
            {"perceived_psi", [](const sim::StepRecord& r) { return r.displayed[1]; }},
            {"perceived_x_dot", [](const sim::StepRecord& r) { return r.displayed[2]; }},
            {"perceived_psi_dot", [](const sim::StepRecord& r) { return r.displayed[3]; }},
        };
    for (const auto& [name, value] : cols) {
      const std::vector<double> got = readColumn(f, "/trial_1/" + name);
      ASSERT_EQ(got.size(), fed.size()) << name;
      for (std::size_t k = 0; k < fed.size(); ++k) {
        ASSERT_TRUE(sameBits(got[k], value(fed[k]))) << name << " at step " << k;
      }
    }
    EXPECT_TRUE(readColumn(f, "/trial_1/phi").empty()) << "the ball-beam has no phi";
    // equal throughout: one dataset under two names; equal only at first: a dataset of its own
    EXPECT_EQ(names(f, "/trial_1/psi"), 2u);
    EXPECT_EQ(names(f, "/trial_1/perceived_psi_dot"), 2u);
    EXPECT_EQ(names(f, "/trial_1/mv"), 2u) << "no actuator stage: mv = mv_cmd";
    EXPECT_EQ(names(f, "/trial_1/x"), 1u);
    EXPECT_EQ(names(f, "/trial_1/perceived_x"), 1u);
    EXPECT_EQ(names(f, "/trial_1/input"), 1u) << "input [1] and mv_cmd [N m]: units differ";
    EXPECT_EQ(filters(f, "/trial_1/x"),
              (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
    H5Fclose(f);
    std::filesystem::remove(out);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
