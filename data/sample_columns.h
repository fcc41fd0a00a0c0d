#pragma once
// A trial's sample columns as the single-file exports (HDF5, MAT) and the trial plot hold
// them: step, t, input, mv_cmd, mv, the plant's state columns and their perceived_ copies,
// each with its unit. Only the plant's own state columns (from its config_json): another
// plant's coordinates are not stored as columns of NaN.

#include <cstdint>
#include <string>
#include <vector>

#include "data/trial_reader.h"

namespace balance::data {

struct SampleColumn {
  enum class Source { Step, T, Input, MvCmd, Mv, State, Perceived };
  std::string name;  // as in samples.csv
  std::string unit;  // "" for step; "1" for the normalized input
  Source source = Source::T;
  int state = 0;  // kStateColumns index, for State and Perceived
};

// The trial's columns in samples.csv's order. A config_json this balancelab cannot read
// gives every state column.
std::vector<SampleColumn> sampleColumnsOf(const TrialRecord& t);

// The column's value in a sample (NaN where SQLite held NULL: a NaN); Step as a double is
// exact below 2^53.
double sampleValue(const StoredSample& s, const SampleColumn& c);

// Unit of a state column (kStateColumns index): m, rad, m/s, rad/s.
std::string stateUnit(int state_column);

}  // namespace balance::data
