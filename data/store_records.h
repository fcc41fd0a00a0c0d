#pragma once
// What travels on the store's queue (data/record_ring.h): fixed-size samples and frames,
// copied without allocation on the real-time path, and rarer control records (session and
// trial boundaries, events) that carry strings on the heap.

#include <cstdint>
#include <future>
#include <memory>
#include <string>

#include "data/trial_row.h"
#include "protocols/trial_sink.h"
#include "sim/simulation.h"

namespace balance::data {

// sim::StepRecord flattened.
struct SampleRow {
  std::int64_t step = 0;
  double t = 0, input = 0, mv_cmd = 0, mv = 0;
  double state[sim::kMaxState] = {};
  double displayed[sim::kMaxState] = {};
  int width = 0;        // state components
  int shown_width = 0;  // displayed components (0: not given, stored as NULL)
};

// Samples and frames lost to a full queue since the previous notice.
struct OverflowNotice {
  std::int64_t samples = 0;
  std::int64_t frames = 0;
  std::int64_t first_step = -1, last_step = -1;  // dropped samples' steps
  double first_t = 0;                            // s, the event's time
};

struct Control {
  protocols::SessionInfo session;
  std::string session_uuid;
  TrialRow trial;
  protocols::TrialResult result;
  protocols::EventRecord event;
  OverflowNotice overflow;
  std::string status;  // endSession; the reason for Abandon
  std::promise<std::int64_t> reply;
  bool wants_reply = false;
};

struct Record {
  enum class Kind : std::uint8_t {
    Sample,
    Frame,
    Event,
    BeginSession,  // replies the session id
    BeginTrial,    // replies the trial id
    EndTrial,
    EndSession,    // replies 0 once committed
    Overflow,
    Flush,         // replies 0 once everything before it is committed
    Abandon,       // the store closes inside a session: mark what is open interrupted
  };
  Kind kind = Kind::Sample;
  SampleRow sample;
  protocols::FrameRecord frame;
  std::unique_ptr<Control> control;
};

inline SampleRow toSampleRow(const sim::StepRecord& r) {
  SampleRow s;
  s.step = r.step;
  s.t = r.t;
  s.input = r.input;
  s.mv_cmd = r.mv_cmd;
  s.mv = r.mv;
  s.width = static_cast<int>(r.state.size());
  for (int i = 0; i < s.width; ++i) s.state[i] = r.state[i];
  s.shown_width = static_cast<int>(r.displayed.size());
  for (int i = 0; i < s.shown_width; ++i) s.displayed[i] = r.displayed[i];
  return s;
}

}  // namespace balance::data
