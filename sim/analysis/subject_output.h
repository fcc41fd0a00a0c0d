#pragma once
// The subject's output in mv units, as identification fits it (sim/analysis/identify.h,
// TrialSamples::mv_cmd), from one logged step: a model subject's command as logged; for a
// device or script, input_gain * u with u clamped to the device's [-1, 1], the map
// u -> mv_cmd inverted without its dead zone (the zone belongs to the plant's side of the
// loop: app/identify_samples.h gives the reasons). Shared by the stored trials' reader
// (app/identify_samples.cpp) and the console's live capture (lab/identify_worker.cpp).

#include <algorithm>

#include "sim/trial_config.h"

namespace balance::sim {

inline double subjectOutput(const TrialConfig& c, double input, double mv_cmd) {
  return c.model_subject ? mv_cmd : c.mapping.gain * std::clamp(input, -1.0, 1.0);
}

}  // namespace balance::sim
