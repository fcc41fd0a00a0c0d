#pragma once
// One identified trial as the command reports and stores it: the estimator's result
// (sim/analysis/identify.h) with its place on the chart (identify_chart.h), as a JSON object
// (--json), as a row of the identifications table (data/identifications.h), and as the
// one-row-per-trial CSV of a session or subject (data/table_writer.h).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/identify_samples.h"
#include "data/identifications.h"
#include "data/table_writer.h"
#include "sim/analysis/identify.h"
#include "sim/analysis/identify_chart.h"

namespace balance::app {

struct IdentifiedTrial {
  StoredTrialSamples trial;
  std::string subject;  // the session's subject code
  sim::IdentifyOptions options;
  sim::IdentifyResult result;
  sim::ChartPlacement chart;
  std::int64_t stored_id = 0;  // identifications row, 0 when not stored
};

nlohmann::ordered_json optionsJson(const sim::IdentifyOptions& o);
nlohmann::ordered_json identifiedJson(const IdentifiedTrial& t);
data::IdentificationRow identificationRow(const IdentifiedTrial& t);

// The CSV of many trials: fixed columns, then per gain name its value, interval and margins.
// The names are the job's (the union over its trials' plants and schemes in first-seen order,
// sim::identifiedGainNames), not its results': a shard's part has the columns of the whole
// (app/shard_parts.h), and a trial that could not be identified has its gains' cells empty.
void writeIdentifiedTable(data::TableWriter& w, const std::vector<IdentifiedTrial>& trials,
                          const std::vector<std::string>& gain_names);
std::vector<std::string> identifiedTableColumns(const std::vector<std::string>& gain_names);

}  // namespace balance::app
